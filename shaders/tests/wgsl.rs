//! Every WGSL shader parses and validates with naga (the version wgpu 30
//! uses), and every struct shared with the host has, as naga lays it out,
//! exactly the Rust struct's field offsets and size.

use shaders::layout::{VertexLayout, WgslStruct};
/// The assembled WGSL module of a built-in model.
fn wgsl_source(shading: Shading) -> String {
    shading.program().wgsl()
}
use shaders::{FrameUniforms, InstanceUniforms, LightUniform, Shading, Vertex};

use shaders::program::validate_wgsl as parse_and_validate;

fn module(shading: Shading) -> naga::Module {
    let source = wgsl_source(shading);
    parse_and_validate(&source)
        .unwrap_or_else(|e| panic!("{shading:?} shader is invalid:\n{e}\n{source}"))
}

/// Compares the Rust layout of `T` with naga's layout of the WGSL struct of
/// the same name in `module`.
fn check_layout<T: WgslStruct>(module: &naga::Module) -> Result<(), String> {
    let (members, span) = module
        .types
        .iter()
        .find_map(|(_, ty)| match &ty.inner {
            naga::TypeInner::Struct { members, span } if ty.name.as_deref() == Some(T::NAME) => {
                Some((members, *span))
            }
            _ => None,
        })
        .ok_or_else(|| format!("struct {} not found in the shader", T::NAME))?;
    let rust = T::members();
    if rust.len() != members.len() {
        return Err(format!(
            "{}: Rust has {} fields, WGSL {}",
            T::NAME,
            rust.len(),
            members.len()
        ));
    }
    for (r, w) in rust.iter().zip(members) {
        let wname = w.name.as_deref().unwrap_or("?");
        if r.name != wname || r.offset as u32 != w.offset {
            return Err(format!(
                "{}: Rust field `{}` at offset {}, WGSL field `{wname}` at offset {}",
                T::NAME,
                r.name,
                r.offset,
                w.offset
            ));
        }
    }
    if <T as shaders::layout::WgslType>::SIZE as u32 != span {
        return Err(format!(
            "{}: the compile-time WGSL layout says size {}, naga {span}",
            T::NAME,
            <T as shaders::layout::WgslType>::SIZE
        ));
    }
    if size_of::<T>() as u32 != span {
        return Err(format!(
            "{}: Rust size {}, WGSL size {span}",
            T::NAME,
            size_of::<T>()
        ));
    }
    Ok(())
}

#[test]
fn every_shading_model_validates_with_both_entry_points() {
    for shading in Shading::ALL {
        let m = module(shading);
        let stages: Vec<_> = m
            .entry_points
            .iter()
            .map(|e| (e.name.as_str(), e.stage))
            .collect();
        assert!(
            stages.contains(&("vs_main", naga::ShaderStage::Vertex)),
            "{shading:?}: {stages:?}"
        );
        assert!(
            stages.contains(&("fs_main", naga::ShaderStage::Fragment)),
            "{shading:?}: {stages:?}"
        );
    }
}

#[test]
fn uniform_layouts_match_wgsl_in_every_shader() {
    for shading in Shading::ALL {
        let m = module(shading);
        check_layout::<LightUniform>(&m).unwrap();
        check_layout::<FrameUniforms>(&m).unwrap();
        check_layout::<InstanceUniforms>(&m).unwrap();
    }
}

#[test]
fn vertex_attributes_match_the_vertex_stage_inputs() {
    let m = module(Shading::Lambert);
    let vs = m.entry_points.iter().find(|e| e.name == "vs_main").unwrap();
    let arg_ty = &m.types[vs.function.arguments[0].ty];
    let naga::TypeInner::Struct { members, .. } = &arg_ty.inner else {
        panic!("vs_main takes a struct");
    };
    let attributes = Vertex::attributes();
    assert_eq!(attributes.len(), members.len());
    for (a, w) in attributes.iter().zip(members) {
        let Some(naga::Binding::Location { location, .. }) = w.binding else {
            panic!("vertex input {:?} has no location", w.name);
        };
        assert_eq!(a.location, location, "{:?}", w.name);
        let components = match m.types[w.ty].inner {
            naga::TypeInner::Vector { size, scalar } => {
                assert_eq!(scalar, naga::Scalar::F32);
                size as u32
            }
            ref other => panic!("unexpected vertex input type {other:?}"),
        };
        let expected = match a.format {
            shaders::layout::VertexFormat::Float32x2 => 2,
            shaders::layout::VertexFormat::Float32x3 => 3,
            shaders::layout::VertexFormat::Float32x4 => 4,
        };
        assert_eq!(components, expected, "{:?}", w.name);
    }
    assert_eq!(Vertex::stride(), 48);
}

// `wgsl_struct!` refuses this layout at compile time (see
// `tests/ui/misaligned_uniform.rs`); declared here without that check, it
// shows that the naga comparison catches the same mistake independently.
shaders::__wgsl_struct! {
    false, false,
    /// A struct whose Rust layout (vec3 at offset 4) differs from WGSL's
    /// (vec3 aligned to 16): the check must catch it.
    pub struct Misaligned {
        /// A scalar first.
        pub a: f32,
        /// Then a vec3, which WGSL aligns to 16 bytes.
        pub b: glam::Vec3,
    }
}

#[test]
fn a_mismatched_struct_is_caught() {
    let source = format!(
        "{}\n@group(0) @binding(0) var<uniform> m: Misaligned;\n\
         @fragment fn fs_main() -> @location(0) vec4<f32> {{ return vec4<f32>(m.b, m.a); }}",
        Misaligned::declaration()
    );
    let module = parse_and_validate(&source).unwrap();
    let err = check_layout::<Misaligned>(&module).unwrap_err();
    assert!(
        err.contains("`b` at offset 4") && err.contains("offset 16"),
        "{err}"
    );
}

#[test]
fn hand_written_wgsl_referring_to_a_missing_field_fails_validation() {
    // What happens when someone renames a Rust field but not its uses in a
    // .wgsl file: the generated declaration changes, the shader stops parsing.
    let source = wgsl_source(Shading::Unlit).replace("instance.base_color", "instance.albedo");
    assert!(parse_and_validate(&source).is_err());
}

#[test]
fn generated_declarations_are_what_the_shaders_see() {
    let decl = shaders::program::wgsl_declarations();
    assert!(
        decl.contains("struct InstanceUniforms {\n    model_to_clip: mat4x4<f32>,"),
        "{decl}"
    );
    assert!(decl.contains("normal_matrix: mat3x3<f32>,"), "{decl}");
    assert!(decl.contains("lights: array<LightUniform, 8>,"), "{decl}");
    assert!(decl.contains("@location(0) position: vec3<f32>,"), "{decl}");
    assert!(decl.contains("const MAX_LIGHTS: u32 = 8u;"), "{decl}");
}

/// The `@location` members of the stage interface of `source`.
fn stage_io_members(source: &str) -> Vec<String> {
    let start = source.find("struct StageIo {").expect("a StageIo struct");
    let end = start + source[start..].find('}').expect("its end");
    source[start..end]
        .lines()
        .filter_map(|l| l.trim().strip_prefix("@location("))
        .map(|l| l.split([')', ':']).nth(1).unwrap_or("").trim().to_string())
        .collect()
}

#[test]
fn only_the_varyings_the_fragment_stage_reads_cross_to_it() {
    // Lambert reads the normal, the position (point lights, shadows) and
    // the vertex colour, never the uv.
    assert_eq!(
        stage_io_members(&wgsl_source(Shading::Lambert)),
        ["world_position", "world_normal", "color"]
    );
    assert_eq!(stage_io_members(&wgsl_source(Shading::Unlit)), ["color"]);
    assert!(stage_io_members(&wgsl_source(Shading::Depth)).is_empty());
    // A textured model reads its uv.
    assert!(stage_io_members(&wgsl_source(Shading::Textured)).contains(&"uv".to_string()));
}
