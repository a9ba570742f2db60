//! Shader programs written once: the [`Program`] trait that `#[shader]`
//! modules implement, the type-erased [`DynProgram`] the backends drive,
//! and the WGSL module assembled around a program's translated functions.
//!
//! A program's vertex and fragment stages are Rust functions over
//! typed-math types. The CPU backend calls them natively: its rasterizer
//! carries the varyings as a fixed [`VaryingBlock`] of `f32` lanes and calls
//! the fragment stage once per batch of fragments (of one triangle in one
//! tile, at most 64), so
//! the only dynamic dispatch is per draw and per batch, never per fragment;
//! inside a batch the calls are static and inline. The GPU backend gets the
//! WGSL that [`Program::wgsl`] assembles: the shared declarations and
//! bindings, the translation of the program's functions (and of the shader
//! libraries it uses), and generated entry points that copy the varyings
//! through the inter-stage interface.

use std::any::TypeId;
use std::fmt::Write as _;
use std::sync::Arc;

use typed_math::{Affine, ClipPoint, Color, Linear, LinearRgba, Point2, Screen};

use crate::Uv;
use crate::derivatives::{QuadNeighbours, quad_of, record_quad, replay};
use crate::layout::{GpuField, WgslMember, WgslStruct, WgslType, read_plain};
use crate::shadow::{MAX_SHADOW_MAPS, ShadowMaps, ShadowUniform};
use crate::texture::Texture;
use crate::uniforms::{
    FrameUniforms, InstanceUniforms, LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT, LightUniform,
    MAX_LIGHTS, Vertex,
};

/// Most `f32` lanes a program's varyings may occupy: 48 bytes, three
/// WGSL `vec4` locations' worth (a position, a normal, texture coordinates
/// and a colour). The CPU rasterizer carries this many lanes per vertex and
/// fragment whatever the program, so the limit is a cost: at 16 lanes the
/// vertex-bound benchmark (1M tiny triangles) ran about 8% slower than at
/// 12 (soft-raster/BENCHMARKS.md). Size classes per program would lift it.
pub const MAX_VARYING_FLOATS: usize = 12;

/// Largest uniform block a material may have, in bytes; also the stride of
/// material blocks in the GPU backend's uniform buffer.
pub const MAX_PARAMS_SIZE: usize = 256;

/// Most textures a program may bind.
pub const MAX_TEXTURES: usize = 4;

/// What a fragment stage may know about its fragment besides the varyings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentInput {
    /// The pixel centre in framebuffer pixels (origin top-left, +y down).
    pub position: Point2<Screen>,
    /// The fragment's depth in [0, 1], the value the depth test uses.
    pub depth: f32,
    /// Whether the triangle faces the camera.
    pub front_facing: bool,
}

/// The material uniform block of a program: a plain-bits struct with a WGSL
/// declaration (see [`wgsl_struct!`](crate::wgsl_struct)), or [`NoParams`].
pub trait Params: WgslStruct + GpuField + bytemuck::NoUninit + Send + Sync {}
impl<T: WgslStruct + GpuField + bytemuck::NoUninit + Send + Sync> Params for T {}

/// The parameter block of a program that has none: it binds nothing.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct NoParams;

// SAFETY: `NoParams` is `Pod` (a zero-sized `#[repr(C)]` struct), which is
// exactly the promise `GpuField` makes.
unsafe impl GpuField for NoParams {}

impl WgslType for NoParams {
    const ALIGN: usize = 16;
    const SIZE: usize = 0;
    fn wgsl_type() -> String {
        "NoParams".to_owned()
    }
}
impl WgslStruct for NoParams {
    const NAME: &'static str = "NoParams";
    fn members() -> Vec<WgslMember> {
        Vec::new()
    }
    fn declaration() -> String {
        String::new()
    }
}

/// The values a vertex stage hands to the fragment stage, interpolated
/// across each triangle. Declare them with [`varyings!`](crate::varyings):
/// every field is an interpolable typed-math value (points, vectors,
/// normals, linear colours, `f32`), at most [`MAX_VARYING_FLOATS`] lanes.
pub trait Varyings: WgslStruct + GpuField + bytemuck::NoUninit + Send + Sync {
    /// The value with its lanes in a block (the rest zero).
    #[inline(always)]
    fn to_block(&self) -> VaryingBlock {
        let mut block = VaryingBlock::ZERO;
        let bytes = bytemuck::bytes_of(self);
        bytemuck::bytes_of_mut(&mut block)[..bytes.len()].copy_from_slice(bytes);
        block
    }
    /// The value whose lanes `block` holds.
    #[inline(always)]
    fn from_block(block: &VaryingBlock) -> Self {
        // `varyings!` checks that the struct fits the block, so the read
        // always succeeds; a zeroed value is the fallback, not a panic.
        bytemuck::bytes_of(block)
            .get(..size_of::<Self>())
            .and_then(read_plain)
            .unwrap_or_else(bytemuck::Zeroable::zeroed)
    }
}

/// Varyings as the CPU rasterizer interpolates them: [`MAX_VARYING_FLOATS`]
/// `f32` lanes, added and scaled lane by lane. The lane-wise operations are
/// those of the typed fields they hold (`Point3 - Point3`, `Vec3 * f32`, …),
/// so interpolating a block gives the same bits as interpolating the typed
/// struct.
#[repr(C, align(16))]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct VaryingBlock(pub [glam::Vec4; MAX_VARYING_FLOATS / 4]);

impl VaryingBlock {
    /// All lanes zero.
    pub const ZERO: Self = Self([glam::Vec4::ZERO; MAX_VARYING_FLOATS / 4]);
}

impl Linear for VaryingBlock {
    const ZERO: Self = VaryingBlock::ZERO;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self(core::array::from_fn(|i| self.0[i] + o.0[i]))
    }
    #[inline(always)]
    fn scale(self, s: f32) -> Self {
        Self(self.0.map(|v| v * s))
    }
}

impl Affine for VaryingBlock {
    type Diff = VaryingBlock;
    #[inline(always)]
    fn diff(self, o: Self) -> Self {
        Self(core::array::from_fn(|i| self.0[i] - o.0[i]))
    }
    #[inline(always)]
    fn offset(self, d: Self) -> Self {
        Self(core::array::from_fn(|i| self.0[i] + d.0[i]))
    }
}

/// A shader program: a vertex and a fragment stage over typed-math values,
/// its material uniform block and its textures. Implemented by the
/// `#[shader]` attribute on a module (see the [`writing_shaders`](crate::writing_shaders)
/// page); both backends render any implementation unchanged.
pub trait Program: Send + Sync + 'static {
    /// The material's uniform block ([`NoParams`] for none).
    type Params: Params;
    /// What the vertex stage hands to the fragment stage.
    type Varyings: Varyings;
    /// A name for diagnostics and GPU labels.
    const NAME: &'static str;
    /// The names of the program's textures, in binding order.
    const TEXTURES: &'static [&'static str];
    /// What each texture slot samples; slots past the list are 2D (the
    /// default, empty, suits programs of 2D textures only).
    const TEXTURE_KINDS: &'static [crate::cubemap::TextureKind] = &[];
    /// The name of the WGSL function translated from the vertex stage.
    const VERTEX_FN: &'static str;
    /// The name of the WGSL function translated from the fragment stage.
    const FRAGMENT_FN: &'static str;
    /// Whether the fragment stage takes a [`FragmentInput`] after the varyings.
    const FRAGMENT_TAKES_INPUT: bool;
    /// The varyings fields the fragment stage reads, `None` (the default)
    /// for all of them. The GPU interface between the stages carries only
    /// these ([`assemble_wgsl`]): lavapipe pays for every vertex output in
    /// each vertex and triangle whether the fragment stage reads it or
    /// not. `shader!` finds them in the fragment stage's body; the CPU
    /// backend ignores it.
    const FRAGMENT_READS: Option<&'static [&'static str]> = None;
    /// The texture slots of the fragment stage's lookups, in call order,
    /// when each is `texture.sample(v.field)` of a 2D texture, run once per
    /// invocation; `None` (the default) otherwise. The CPU backend then
    /// takes the derivatives of a quad's lookups from the quad's varyings
    /// ([`direct_sample_coordinate`](Program::direct_sample_coordinate))
    /// instead of recording them by running the stage on three more pixels
    /// ([`derivatives`](crate::derivatives)): the same values, since the
    /// recorded coordinate is that field. `shader!` finds them in the
    /// stage's body.
    const DIRECT_SAMPLES: Option<&'static [usize]> = None;

    /// The coordinate of lookup `call` of [`DIRECT_SAMPLES`](Program::DIRECT_SAMPLES)
    /// in `varyings` (the origin past the last).
    #[inline(always)]
    fn direct_sample_coordinate(varyings: &Self::Varyings, call: usize) -> Point2<Uv> {
        let _ = (varyings, call);
        Point2::new(0.0, 0.0)
    }

    /// The translated WGSL functions, those of the libraries the program
    /// uses first, each source once.
    fn wgsl_functions() -> Vec<&'static str>;
    /// The WGSL declarations of the structs the translated functions use
    /// besides the shared ones (library structs such as `Lighting`).
    fn wgsl_structs() -> Vec<String>;

    /// The vertex stage.
    fn vertex(
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &Self::Params,
        vertex: &Vertex,
    ) -> (ClipPoint, Self::Varyings);

    /// The fragment stage: the linear colour of one fragment. `textures`
    /// holds [`Self::TEXTURES`](Program::TEXTURES)`.len()` textures (the scene
    /// checks the count before any backend runs).
    fn fragment(
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &Self::Params,
        textures: &[Arc<Texture>],
        varyings: &Self::Varyings,
        input: &FragmentInput,
    ) -> Color<LinearRgba>;

    /// The fragment stage with the frame's shadow maps, for programs that
    /// look shadows up (a `shadow_maps: &ShadowMaps` binding); the others
    /// keep this default, [`fragment`](Program::fragment). `shader!`
    /// implements both.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn fragment_with_shadows(
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &Self::Params,
        textures: &[Arc<Texture>],
        shadow_maps: &ShadowMaps,
        varyings: &Self::Varyings,
        input: &FragmentInput,
    ) -> Color<LinearRgba> {
        let _ = shadow_maps;
        Self::fragment(frame, instance, params, textures, varyings, input)
    }

    /// Whether [`fragment_lanes`](Program::fragment_lanes) shades its
    /// fragments in SIMD lanes: true for a `#![wide]` shader module, whose
    /// CPU fragments the backend then shades [`LANES`](crate::wide::LANES)
    /// at a time (see [`wide`](crate::wide)).
    const WIDE: bool = false;

    /// The fragment stage on [`LANES`](crate::wide::LANES) fragments at
    /// once, lane `k` exactly
    /// [`fragment_with_shadows`](Program::fragment_with_shadows) of the
    /// varyings in block `varyings[k]` and `inputs[k]`. `shader!` implements it for
    /// `#![wide]` modules from the same source; the default shades the
    /// lanes one by one.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn fragment_lanes(
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &Self::Params,
        textures: &[Arc<Texture>],
        shadow_maps: &ShadowMaps,
        varyings: &[VaryingBlock; crate::wide::LANES],
        inputs: &[FragmentInput; crate::wide::LANES],
    ) -> [Color<LinearRgba>; crate::wide::LANES] {
        core::array::from_fn(|k| {
            Self::fragment_with_shadows(
                frame,
                instance,
                params,
                textures,
                shadow_maps,
                &Self::Varyings::from_block(&varyings[k]),
                &inputs[k],
            )
        })
    }

    /// The complete WGSL module: declarations, bindings, the translated
    /// functions and the entry points `vs_main` and `fs_main`.
    fn wgsl() -> String {
        assemble_wgsl::<Self>()
    }
}

/// A [`Program`] with its type erased, as a [`Material`](crate::Material)
/// holds it and the backends drive it: one virtual call per batch of
/// vertices (the CPU backend's are 1024, shaded in parallel) and one per
/// batch of fragments, never one per vertex or fragment.
pub trait DynProgram: Send + Sync + 'static {
    /// The `TypeId` of the program type (the GPU backend's cache key).
    fn program_id(&self) -> TypeId;
    /// [`Program::NAME`].
    fn name(&self) -> &'static str;
    /// [`Program::wgsl`].
    fn wgsl(&self) -> String;
    /// How many textures the program binds.
    fn texture_count(&self) -> usize;
    /// [`Program::TEXTURE_KINDS`].
    fn texture_kinds(&self) -> &'static [crate::cubemap::TextureKind] {
        &[]
    }
    /// The size of the program's uniform block in bytes (0 for none).
    fn params_size(&self) -> usize;
    /// Runs the vertex stage on every vertex, appending to `out`. `params`
    /// holds [`params_size`](DynProgram::params_size) bytes.
    fn shade_vertices(
        &self,
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &[u8],
        vertices: &[Vertex],
        out: &mut Vec<(ClipPoint, VaryingBlock)>,
    );
    /// Runs the fragment stage on a batch: `out[i]` gets the colour of the
    /// fragment with `inputs[i]` and `varyings[i]` (the three slices have
    /// the same length).
    #[allow(clippy::too_many_arguments)]
    fn shade_fragments(
        &self,
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &[u8],
        textures: &[Arc<Texture>],
        inputs: &[FragmentInput],
        varyings: &[VaryingBlock],
        out: &mut [Color<LinearRgba>],
    ) {
        self.shade_fragments_with_shadows(
            frame,
            instance,
            params,
            textures,
            &ShadowMaps::NONE,
            inputs,
            varyings,
            out,
        );
    }
    /// [`shade_fragments`](DynProgram::shade_fragments) with the frame's
    /// shadow maps (those the frame's shadow uniforms refer to).
    #[allow(clippy::too_many_arguments)]
    fn shade_fragments_with_shadows(
        &self,
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &[u8],
        textures: &[Arc<Texture>],
        shadow_maps: &ShadowMaps,
        inputs: &[FragmentInput],
        varyings: &[VaryingBlock],
        out: &mut [Color<LinearRgba>],
    );
    /// Whether the fragment stage with `textures` bound needs the quad
    /// neighbours of its fragments ([`shade_fragments_quads`](DynProgram::shade_fragments_quads)):
    /// true when a texture reads mip levels, whose level of detail comes
    /// from derivatives (see [`derivatives`](crate::derivatives)). Other
    /// programs are shaded by [`shade_fragments`](DynProgram::shade_fragments)
    /// and pay nothing.
    fn needs_quads(&self, textures: &[Arc<Texture>]) -> bool {
        let _ = textures;
        false
    }
    /// [`shade_fragments`](DynProgram::shade_fragments) with `quads[i]`, the
    /// rest of fragment `i`'s 2 × 2 quad, so that texture samples get
    /// GPU-like derivatives (the record and replay steps of
    /// [`derivatives`](crate::derivatives)). The default ignores `quads`.
    #[allow(clippy::too_many_arguments)]
    fn shade_fragments_quads(
        &self,
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &[u8],
        textures: &[Arc<Texture>],
        shadow_maps: &ShadowMaps,
        inputs: &[FragmentInput],
        varyings: &[VaryingBlock],
        quads: &[QuadNeighbours<VaryingBlock>],
        out: &mut [Color<LinearRgba>],
    ) {
        let _ = quads;
        self.shade_fragments_with_shadows(
            frame,
            instance,
            params,
            textures,
            shadow_maps,
            inputs,
            varyings,
            out,
        );
    }
}

/// The [`DynProgram`] of `P`.
pub struct Erased<P>(core::marker::PhantomData<fn() -> P>);

impl<P: Program> Erased<P> {
    /// The erased program, shared.
    pub fn shared() -> Arc<dyn DynProgram> {
        Arc::new(Erased::<P>(core::marker::PhantomData))
    }
}

/// Exposure and tone curve over a shaded batch, as the WGSL `fs_main`
/// applies them to every fragment (skipped when both are the identity,
/// so untoned scenes keep their bits), eight fragments at a time
/// ([`tone::wide`](crate::tone::wide)).
fn tone_map_batch(frame: &FrameUniforms, out: &mut [Color<LinearRgba>]) {
    if frame.tone_mapping != crate::tone::TONE_NONE || frame.exposure_scale != 1.0 {
        crate::cpu::run_wide(ToneLanes { frame, out });
    }
}

/// [`tone_map_batch`]'s loop as a [`Kernel`](crate::cpu::Kernel): whole
/// groups of [`LANES`](crate::wide::LANES) in lanes, the rest one by one
/// (the same bits either way).
struct ToneLanes<'a> {
    frame: &'a FrameUniforms,
    out: &'a mut [Color<LinearRgba>],
}

impl crate::cpu::Kernel for ToneLanes<'_> {
    type Output = ();
    #[inline(always)]
    fn run<A: crate::cpu::Arithmetic>(self) {
        use crate::wide::LANES;
        let mut groups = self.out.chunks_exact_mut(LANES);
        for group in &mut groups {
            if let Ok(group) = <&mut [Color<LinearRgba>; LANES]>::try_from(group) {
                let toned =
                    crate::tone::wide::tone_map(self.frame, crate::wide::wide_colors(group));
                *group = crate::wide::colors_of(toned);
            }
        }
        for o in groups.into_remainder() {
            *o = crate::tone::tone_map(self.frame, *o);
        }
    }
}

fn read_params<P: Program>(bytes: &[u8]) -> P::Params {
    // A `Material` always stores exactly the block's size; anything else is
    // a zeroed block rather than a panic.
    read_plain(bytes).unwrap_or_else(bytemuck::Zeroable::zeroed)
}

impl<P: Program> DynProgram for Erased<P> {
    fn program_id(&self) -> TypeId {
        TypeId::of::<P>()
    }
    fn name(&self) -> &'static str {
        P::NAME
    }
    fn wgsl(&self) -> String {
        P::wgsl()
    }
    fn texture_count(&self) -> usize {
        P::TEXTURES.len()
    }
    fn texture_kinds(&self) -> &'static [crate::cubemap::TextureKind] {
        P::TEXTURE_KINDS
    }
    fn params_size(&self) -> usize {
        size_of::<P::Params>()
    }
    fn shade_vertices(
        &self,
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &[u8],
        vertices: &[Vertex],
        out: &mut Vec<(ClipPoint, VaryingBlock)>,
    ) {
        let params = read_params::<P>(params);
        out.extend(vertices.iter().map(|v| {
            let (clip, varyings) = P::vertex(frame, instance, &params, v);
            (clip, varyings.to_block())
        }));
    }
    fn shade_fragments_with_shadows(
        &self,
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &[u8],
        textures: &[Arc<Texture>],
        shadow_maps: &ShadowMaps,
        inputs: &[FragmentInput],
        varyings: &[VaryingBlock],
        out: &mut [Color<LinearRgba>],
    ) {
        if textures.len() < P::TEXTURES.len()
            || !crate::cubemap::kinds_match(P::TEXTURE_KINDS, textures)
        {
            // `Scene::validate` refuses such a material before any backend
            // runs; never index out of bounds here.
            out.fill(Color::<LinearRgba>::TRANSPARENT);
            return;
        }
        let params = read_params::<P>(params);
        if P::WIDE {
            crate::cpu::run_wide(ShadeLanes::<P> {
                frame,
                instance,
                params: &params,
                textures,
                shadow_maps,
                inputs,
                varyings,
                out: &mut *out,
                quads: None,
            });
        } else {
            for ((o, input), v) in out.iter_mut().zip(inputs).zip(varyings) {
                let v = P::Varyings::from_block(v);
                *o = P::fragment_with_shadows(
                    frame,
                    instance,
                    &params,
                    textures,
                    shadow_maps,
                    &v,
                    input,
                );
            }
        }
        tone_map_batch(frame, out);
    }
    fn needs_quads(&self, textures: &[Arc<Texture>]) -> bool {
        !P::TEXTURES.is_empty() && textures.iter().any(|t| t.uses_mipmaps())
    }
    fn shade_fragments_quads(
        &self,
        frame: &FrameUniforms,
        instance: &InstanceUniforms,
        params: &[u8],
        textures: &[Arc<Texture>],
        shadow_maps: &ShadowMaps,
        inputs: &[FragmentInput],
        varyings: &[VaryingBlock],
        quads: &[QuadNeighbours<VaryingBlock>],
        out: &mut [Color<LinearRgba>],
    ) {
        if textures.len() < P::TEXTURES.len()
            || quads.len() != inputs.len()
            || !crate::cubemap::kinds_match(P::TEXTURE_KINDS, textures)
        {
            self.shade_fragments_with_shadows(
                frame,
                instance,
                params,
                textures,
                shadow_maps,
                inputs,
                varyings,
                out,
            );
            return;
        }
        let params = read_params::<P>(params);
        if let Some((calls, count)) = P::DIRECT_SAMPLES.and_then(|s| trilinear_calls(s, textures)) {
            let trilinear = &calls[..count];
            if P::WIDE {
                crate::cpu::run_wide(ShadeLanes::<P> {
                    frame,
                    instance,
                    params: &params,
                    textures,
                    shadow_maps,
                    inputs,
                    varyings,
                    out: &mut *out,
                    quads: Some(DirectQuads { quads, trilinear }),
                });
            } else {
                shade_direct_quads::<P>(
                    frame,
                    instance,
                    &params,
                    textures,
                    shadow_maps,
                    trilinear,
                    inputs,
                    varyings,
                    quads,
                    out,
                );
            }
            tone_map_batch(frame, out);
            return;
        }
        // Consecutive fragments of one quad (the CPU rasterizer hands
        // them out in quad order) share its recorded derivatives. The
        // record step runs without shadow maps, every light lit: its
        // lighting is thrown away, and only a texture coordinate computed
        // from a shadow lookup would differ (as a dependent read does).
        let mut recorded = None;
        let unshadowed = ShadowMaps::NONE;
        for (((o, input), v), quad) in out.iter_mut().zip(inputs).zip(varyings).zip(quads) {
            let key = quad_of(input.position);
            if recorded != Some(key) {
                record_quad(|lane| {
                    let v = P::Varyings::from_block(&quad.varyings[lane]);
                    let lane_input = &quad.inputs[lane];
                    let _ = P::fragment_with_shadows(
                        frame,
                        instance,
                        &params,
                        textures,
                        &unshadowed,
                        &v,
                        lane_input,
                    );
                });
                recorded = Some(key);
            }
            let v = P::Varyings::from_block(v);
            *o = replay(|| {
                P::fragment_with_shadows(frame, instance, &params, textures, shadow_maps, &v, input)
            });
        }
        tone_map_batch(frame, out);
    }
}

/// [`DynProgram::shade_fragments_quads`] of a scalar program whose lookups
/// are [`DIRECT_SAMPLES`](Program::DIRECT_SAMPLES), `trilinear` the calls
/// among them that take derivatives ([`trilinear_calls`]): each quad's
/// derivatives from its varyings, then the fragments replayed with them
/// (consecutive fragments of one quad share them, as recorded ones).
#[allow(clippy::too_many_arguments)]
fn shade_direct_quads<P: Program>(
    frame: &FrameUniforms,
    instance: &InstanceUniforms,
    params: &P::Params,
    textures: &[Arc<Texture>],
    shadow_maps: &ShadowMaps,
    trilinear: &[usize],
    inputs: &[FragmentInput],
    varyings: &[VaryingBlock],
    quads: &[QuadNeighbours<VaryingBlock>],
    out: &mut [Color<LinearRgba>],
) {
    let mut current = None;
    for (((o, input), v), quad) in out.iter_mut().zip(inputs).zip(varyings).zip(quads) {
        let key = quad_of(input.position);
        if current != Some(key) {
            crate::derivatives::set_quad(
                trilinear
                    .iter()
                    .map(|&call| direct_derivatives::<P>(&quad.varyings, call)),
            );
            current = Some(key);
        }
        let v = P::Varyings::from_block(v);
        *o = replay(|| {
            P::fragment_with_shadows(frame, instance, params, textures, shadow_maps, &v, input)
        });
    }
}

/// A fragment batch of a [`WIDE`](Program::WIDE) program as a
/// [`Kernel`](crate::cpu::Kernel): [`LANES`](crate::wide::LANES) fragments
/// per call of [`fragment_lanes`](Program::fragment_lanes), the last group
/// padded with copies of its last fragment (shaded and dropped).
struct ShadeLanes<'a, P: Program> {
    frame: &'a FrameUniforms,
    instance: &'a InstanceUniforms,
    params: &'a P::Params,
    textures: &'a [Arc<Texture>],
    shadow_maps: &'a ShadowMaps,
    inputs: &'a [FragmentInput],
    varyings: &'a [VaryingBlock],
    out: &'a mut [Color<LinearRgba>],
    /// For a program of [`DIRECT_SAMPLES`](Program::DIRECT_SAMPLES) with
    /// mipmapped textures: each fragment's quad, and which of its lookups
    /// are trilinear (those take derivatives).
    quads: Option<DirectQuads<'a>>,
}

/// The quads of a batch whose lookups take derivatives from varyings.
struct DirectQuads<'a> {
    quads: &'a [QuadNeighbours<VaryingBlock>],
    /// The calls of `DIRECT_SAMPLES` whose texture is trilinear.
    trilinear: &'a [usize],
}

/// The calls of `P::DIRECT_SAMPLES` (`slots`) whose texture is trilinear,
/// the only ones that ask for derivatives (as when recorded); `None` past
/// [`MAX_DIRECT_CALLS`] of them (such a stage is recorded instead).
fn trilinear_calls(
    slots: &[usize],
    textures: &[Arc<Texture>],
) -> Option<([usize; MAX_DIRECT_CALLS], usize)> {
    let mut calls = [0; MAX_DIRECT_CALLS];
    let mut n = 0;
    for (call, slot) in slots.iter().enumerate() {
        if textures
            .get(*slot)
            .is_some_and(|t| t.filter() == crate::FilterMode::Trilinear)
        {
            *calls.get_mut(n)? = call;
            n += 1;
        }
    }
    Some((calls, n))
}

/// The most trilinear lookups per fragment whose derivatives are taken
/// from the varyings.
const MAX_DIRECT_CALLS: usize = 8;

/// The derivatives of lookup `call` of `P::DIRECT_SAMPLES` across `quad`:
/// top right minus top left, bottom left minus top left (what recording
/// gives: the coordinate is that varyings field at each pixel).
#[inline(always)]
fn direct_derivatives<P: Program>(
    quad: &[VaryingBlock; 3],
    call: usize,
) -> (glam::Vec2, glam::Vec2, glam::Vec2) {
    let at = |lane: usize| {
        P::direct_sample_coordinate(&P::Varyings::from_block(&quad[lane]), call).to_glam()
    };
    (at(1), at(2), at(0))
}

impl<P: Program> ShadeLanes<'_, P> {
    /// The group of fragments `first ..` (of `n`; `varyings` and `inputs`
    /// padded past the last) in lanes. With quads, each lane's lookups get
    /// its quad's derivatives: call `c` of lane `k` is the `LANES · c + k`-th
    /// `sample` of the group (a `DIRECT_SAMPLES` stage runs each lookup
    /// once, for the lanes in order); a group whose count differs is
    /// shaded again one fragment at a time.
    #[inline(always)]
    fn shade_group(
        &self,
        n: usize,
        first: usize,
        varyings: &[VaryingBlock; crate::wide::LANES],
        inputs: &[FragmentInput; crate::wide::LANES],
    ) -> [Color<LinearRgba>; crate::wide::LANES] {
        use crate::wide::LANES;
        let shade = || {
            P::fragment_lanes(
                self.frame,
                self.instance,
                self.params,
                self.textures,
                self.shadow_maps,
                varyings,
                inputs,
            )
        };
        let Some(d) = self.quads.as_ref().filter(|d| d.quads.len() >= n) else {
            return shade();
        };
        let quad = |k: usize| &d.quads[(first + k).min(n - 1)].varyings;
        crate::derivatives::set_quad(
            d.trilinear
                .iter()
                .flat_map(|&call| (0..LANES).map(move |k| direct_derivatives::<P>(quad(k), call))),
        );
        let (colors, calls) = crate::derivatives::replay_counted(shade);
        if calls == d.trilinear.len() * LANES {
            return colors;
        }
        self.shade_one_by_one(d, n, first, varyings, inputs)
    }

    /// [`shade_group`](Self::shade_group)'s fallback: the lanes one at a
    /// time, each with its quad's derivatives.
    #[cold]
    #[inline(never)]
    fn shade_one_by_one(
        &self,
        d: &DirectQuads<'_>,
        n: usize,
        first: usize,
        varyings: &[VaryingBlock; crate::wide::LANES],
        inputs: &[FragmentInput; crate::wide::LANES],
    ) -> [Color<LinearRgba>; crate::wide::LANES] {
        core::array::from_fn(|k| {
            let quad = &d.quads[(first + k).min(n - 1)].varyings;
            crate::derivatives::set_quad(
                d.trilinear
                    .iter()
                    .map(|&call| direct_derivatives::<P>(quad, call)),
            );
            let v = P::Varyings::from_block(&varyings[k]);
            replay(|| {
                P::fragment_with_shadows(
                    self.frame,
                    self.instance,
                    self.params,
                    self.textures,
                    self.shadow_maps,
                    &v,
                    &inputs[k],
                )
            })
        })
    }
}

impl<P: Program> crate::cpu::Kernel for ShadeLanes<'_, P> {
    type Output = ();
    #[inline(always)]
    fn run<A: crate::cpu::Arithmetic>(mut self) {
        use crate::wide::LANES;
        // Out of `self`, which the groups borrow meanwhile.
        let all = core::mem::take(&mut self.out);
        let n = all.len().min(self.inputs.len()).min(self.varyings.len());
        let full = n / LANES * LANES;
        let groups = all[..full]
            .chunks_exact_mut(LANES)
            .zip(self.varyings[..full].chunks_exact(LANES))
            .zip(self.inputs[..full].chunks_exact(LANES));
        for (g, ((out, varyings), inputs)) in groups.enumerate() {
            // Fixed-size groups (chunks of exactly LANES, so the conversions
            // always succeed): no copies, no variable-length `memcpy`.
            let (Ok(varyings), Ok(inputs)) = (varyings.try_into(), inputs.try_into()) else {
                continue;
            };
            let colors = self.shade_group(n, g * LANES, varyings, inputs);
            for (o, c) in out.iter_mut().zip(colors) {
                *o = c;
            }
        }
        if full < n {
            // The last group, padded with copies of its last fragment.
            let pick = |k: usize| (full + k).min(n - 1);
            let varyings: [VaryingBlock; LANES] = core::array::from_fn(|k| self.varyings[pick(k)]);
            let inputs: [FragmentInput; LANES] = core::array::from_fn(|k| self.inputs[pick(k)]);
            let colors = self.shade_group(n, full, &varyings, &inputs);
            for (o, c) in all[full..n].iter_mut().zip(colors) {
                *o = c;
            }
        }
    }
}

/// The generated part of every shader: constants and the shared structs,
/// from the Rust declarations.
pub fn wgsl_declarations() -> String {
    format!(
        "// Generated from the Rust declarations in shaders/src; do not edit.\n\
         const MAX_LIGHTS: u32 = {MAX_LIGHTS}u;\n\
         const MAX_SHADOW_MAPS: u32 = {MAX_SHADOW_MAPS}u;\n\
         const LIGHT_DIRECTIONAL: u32 = {LIGHT_DIRECTIONAL}u;\n\
         const LIGHT_POINT: u32 = {LIGHT_POINT}u;\n\
         const LIGHT_SPOT: u32 = {LIGHT_SPOT}u;\n\n{}\n{}\n{}\n{}\n{}\n\
         struct FragmentInput {{\n    position: vec2<f32>,\n    depth: f32,\n    front_facing: bool,\n}}\n",
        Vertex::declaration(),
        LightUniform::declaration(),
        ShadowUniform::declaration(),
        FrameUniforms::declaration(),
        InstanceUniforms::declaration(),
    )
}

/// The whole WGSL module of `P` (what [`Program::wgsl`] returns).
pub fn assemble_wgsl<P: Program + ?Sized>() -> String {
    let mut s = wgsl_declarations();
    let mut declared: Vec<String> = [
        Vertex::declaration(),
        LightUniform::declaration(),
        ShadowUniform::declaration(),
        FrameUniforms::declaration(),
        InstanceUniforms::declaration(),
    ]
    .into();
    let mut declare = |s: &mut String, decl: String| {
        if !decl.is_empty() && !declared.contains(&decl) {
            s.push_str(&decl);
            s.push('\n');
            declared.push(decl);
        }
    };
    declare(&mut s, P::Params::declaration());
    declare(&mut s, P::Varyings::declaration());
    for decl in P::wgsl_structs() {
        declare(&mut s, decl);
    }
    let varyings = P::Varyings::NAME;
    let _ = writeln!(
        s,
        "struct VertexResult {{\n    clip: vec4<f32>,\n    varyings: {varyings},\n}}\n"
    );
    // The scene values pipelines are specialized on (`shader_ops::
    // scene_light_count`, `scene_shadow_count`, `scene_has_light_kind`,
    // `scene_tone_mapping`); the defaults are the maxima and the frame's
    // own values (`SPEC_EXACT` false), so a module used without constants
    // is general. `SPEC_EXACT` says the constants are the frame's values,
    // which the shaders then use in place of the frame's.
    let _ = writeln!(
        s,
        "override SPEC_LIGHT_COUNT: u32 = {MAX_LIGHTS}u;\n\
         override SPEC_SHADOW_COUNT: u32 = {MAX_SHADOW_MAPS}u;\n\
         override SPEC_LIGHT_KINDS: u32 = {}u;\n\
         override SPEC_TONE_MAPPING: u32 = 0u;\n\
         override SPEC_EXACT: bool = false;",
        u32::MAX
    );
    s.push_str("@group(0) @binding(0) var<uniform> frame: FrameUniforms;\n");
    s.push_str(
        "@group(0) @binding(1) var shadow_maps: texture_depth_2d_array;\n\
         @group(0) @binding(2) var shadow_sampler: sampler_comparison;\n",
    );
    s.push_str("@group(1) @binding(0) var<uniform> instance: InstanceUniforms;\n");
    if size_of::<P::Params>() > 0 {
        let _ = writeln!(
            s,
            "@group(1) @binding(1) var<uniform> material: {};",
            P::Params::NAME
        );
    }
    for (i, name) in P::TEXTURES.iter().enumerate() {
        let ty = match crate::cubemap::slot_kind(P::TEXTURE_KINDS, i) {
            crate::cubemap::TextureKind::D2 => "texture_2d<f32>",
            crate::cubemap::TextureKind::Cube => "texture_cube<f32>",
        };
        let _ = writeln!(
            s,
            "@group(2) @binding({}) var {name}: {ty};\n\
             @group(2) @binding({}) var {name}_sampler: sampler;",
            2 * i,
            2 * i + 1
        );
    }
    s.push('\n');
    let mut sources: Vec<&str> = Vec::new();
    for f in std::iter::once(crate::tone::WGSL).chain(P::wgsl_functions()) {
        if !sources.contains(&f) {
            sources.push(f);
        }
    }
    for f in sources {
        s.push_str(f);
        s.push('\n');
    }

    // The inter-stage interface: the varyings' fields at consecutive
    // locations (WGSL has no nested structs at stage boundaries).
    // Fields the fragment stage never reads do not cross: the fragment's
    // `v` keeps them zero.
    let mut members = P::Varyings::members();
    if let Some(read) = P::FRAGMENT_READS {
        members.retain(|m| read.contains(&m.name));
    }
    s.push_str("struct StageIo {\n    @builtin(position) clip_position: vec4<f32>,\n");
    for (i, m) in members.iter().enumerate() {
        let _ = writeln!(s, "    @location({i}) {}: {},", m.name, m.wgsl_type);
    }
    s.push_str("}\n\n@vertex\nfn vs_main(v: Vertex) -> StageIo {\n");
    let _ = writeln!(s, "    let r = {}(v);", P::VERTEX_FN);
    s.push_str("    var io: StageIo;\n    io.clip_position = r.clip;\n");
    for m in &members {
        let _ = writeln!(s, "    io.{0} = r.varyings.{0};", m.name);
    }
    s.push_str("    return io;\n}\n\n@fragment\n");
    s.push_str(
        "fn fs_main(io: StageIo, @builtin(front_facing) front_facing: bool) -> @location(0) vec4<f32> {\n",
    );
    let _ = writeln!(s, "    var v: {varyings};");
    for m in &members {
        let _ = writeln!(s, "    v.{0} = io.{0};", m.name);
    }
    if P::FRAGMENT_TAKES_INPUT {
        s.push_str(
            "    let input = FragmentInput(io.clip_position.xy, io.clip_position.z, front_facing);\n",
        );
        let _ = writeln!(s, "    return tone_map({}(v, input));\n}}", P::FRAGMENT_FN);
    } else {
        let _ = writeln!(s, "    return tone_map({}(v));\n}}", P::FRAGMENT_FN);
    }
    s
}

/// A value that may be a varyings field: made of `f32` lanes that
/// interpolate lane by lane (points, vectors, normals, linear colours).
#[diagnostic::on_unimplemented(
    message = "`{Self}` cannot be a varying",
    label = "not interpolable lane by lane",
    note = "varyings are points, vectors, normals, linear colours or `f32`; \
            sRGB colours, integers, booleans and unit directions do not interpolate"
)]
pub trait Interpolable: WgslType {}

impl Interpolable for f32 {}
impl<F: 'static> Interpolable for typed_math::Point2<F> {}
impl<F: 'static> Interpolable for typed_math::Point3<F> {}
impl<F: 'static> Interpolable for typed_math::Vec3<F> {}
impl<F: 'static> Interpolable for typed_math::Normal3<F> {}
impl Interpolable for Color<typed_math::LinearRgb> {}
impl Interpolable for Color<LinearRgba> {}

/// Declares the varyings of a program: a `#[repr(C)]` plain-bits struct with
/// its WGSL declaration and a [`Varyings`] implementation. Every field must
/// be [`Interpolable`], and all of them together at most
/// [`MAX_VARYING_FLOATS`] lanes; both are checked at compile time.
///
/// ```
/// use typed_math::{Normal3, Point3, World};
/// shaders::varyings! {
///     /// What a lit surface needs.
///     pub struct Surface {
///         pub world_position: Point3<World>,
///         pub world_normal: Normal3<World>,
///     }
/// }
/// use shaders::layout::WgslStruct;
/// assert!(Surface::declaration().contains("world_normal: vec3<f32>"));
/// ```
///
/// A field that does not interpolate is an error:
///
/// ```compile_fail
/// shaders::varyings! {
///     /// Not varyings: an integer id.
///     pub struct Bad { pub id: u32 }
/// }
/// ```
#[macro_export]
macro_rules! varyings {
    ($(#[$meta:meta])* pub struct $name:ident {
        $($(#[$fmeta:meta])* pub $field:ident : $ty:ty),* $(,)?
    }) => {
        $crate::__wgsl_struct!(false, false, $(#[$meta])* pub struct $name { $($(#[$fmeta])* pub $field: $ty),* });
        impl $crate::program::Varyings for $name {}
        const _: () = {
            fn interpolable<T: $crate::program::Interpolable>() {}
            #[allow(dead_code)]
            fn fields() { $(interpolable::<$ty>();)* }
            assert!(
                core::mem::size_of::<$name>() <= 4 * $crate::program::MAX_VARYING_FLOATS,
                concat!("the varyings `", stringify!($name), "` have more than MAX_VARYING_FLOATS lanes")
            );
        };
    };
}

/// Parses and validates a WGSL module with naga 30 (the version wgpu 30
/// uses), the way a GPU backend will: `Err` holds naga's report, rendered
/// against the source.
#[cfg(feature = "validate")]
pub fn validate_wgsl(source: &str) -> Result<naga::Module, String> {
    use naga::valid::{Capabilities, ValidationFlags, Validator};
    let module = naga::front::wgsl::parse_str(source).map_err(|e| e.emit_to_string(source))?;
    Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .map_err(|e| e.emit_to_string(source))?;
    Ok(module)
}
