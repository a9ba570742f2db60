//! The `shader!` macro of the `shaders` crate (use it as `shaders::shader!`;
//! the `writing_shaders` page of that crate documents the subset).
//!
//! `shader! { items }` keeps the items as Rust, so the CPU backend runs
//! exactly the code written and rustc checks its frames and colour spaces,
//! and adds beside them:
//!
//! - `pub const WGSL: &str`, the items translated to WGSL at compile time;
//! - `pub fn wgsl_functions()` and `pub fn wgsl_structs()`, the WGSL of the
//!   module with that of the modules it names in `#![uses(..)]`;
//! - with a `#[vertex]` and a `#[fragment]` function, `pub struct Shader`
//!   implementing `shaders::Program`;
//! - with `#![wide]`, `pub mod wide`: the functions on eight fragments at
//!   once in SIMD lanes, which `Program::fragment_lanes` runs (`wide.rs`);
//!   with `#![wide(per_lane)]`, the scalar functions called once per lane.
//!
//! A construct outside the subset is a compile error at its span that says
//! what is supported.

use proc_macro::TokenStream;
use proc_macro2::TokenStream as Tokens;
use quote::{format_ident, quote};
use syn::visit_mut::VisitMut;
use syn::{Expr, FnArg, Item, ItemFn, Pat, ReturnType, Type};

mod reads;
mod samples;
mod translate;
mod types;
mod wide;

use translate::{Binding, FnContext};
use types::{ident, reference_target, type_name, wgsl_type};

/// Shader modules written once: see the `shaders` crate's `writing_shaders`
/// page.
#[proc_macro]
pub fn shader(input: TokenStream) -> TokenStream {
    match expand(input.into()) {
        Ok(t) => t.into(),
        Err(e) => e.to_compile_error().into(),
    }
}

/// Struct names the generated WGSL declares itself.
const PRELUDE_STRUCTS: &[&str] = &["FragmentInput"];

struct EntryInfo {
    name: syn::Ident,
    /// The user's parameters in order: a binding name or a value.
    params: Vec<ParamKind>,
    takes_input: bool,
    varyings: Option<Type>,
    material: Option<Type>,
    textures: Vec<String>,
    /// Per texture: whether it is a cube map (`&CubeTexture`).
    cubes: Vec<bool>,
    /// The fields of the varyings parameter the body reads, `None` for
    /// all ([`reads::fields_read`]).
    fields_read: Option<Vec<String>>,
    /// The texture slots and varyings fields of the stage's lookups when
    /// each is `texture.sample(v.field)`, run once per invocation
    /// ([`samples::direct_samples`]).
    direct_samples: Option<Vec<(usize, String)>>,
}

enum ParamKind {
    Frame,
    Instance,
    Material,
    Texture(usize),
    /// The frame's shadow maps (`shadow_maps: &ShadowMaps`).
    Shadows,
    Value,
    Input,
}

fn expand(input: Tokens) -> syn::Result<Tokens> {
    let file: syn::File = syn::parse2(input)?;
    let mut errors: Option<syn::Error> = None;
    let mut push_err = |e: syn::Error| match &mut errors {
        Some(all) => all.combine(e),
        None => errors = Some(e),
    };

    let mut uses: Vec<syn::Path> = Vec::new();
    let mut wide_mode: Option<wide::Mode> = None;
    for attr in &file.attrs {
        if attr.path().is_ident("wide") {
            wide_mode = Some(match &attr.meta {
                syn::Meta::Path(_) => wide::Mode::Translated,
                syn::Meta::List(l) if l.tokens.to_string() == "per_lane" => wide::Mode::PerLane,
                other => {
                    push_err(syn::Error::new_spanned(
                        other,
                        "`#![wide]` translates the module to eight lanes, `#![wide(per_lane)]` \
                         calls its scalar functions once per lane",
                    ));
                    continue;
                }
            });
        } else if attr.path().is_ident("uses") {
            let parsed = attr.parse_args_with(
                syn::punctuated::Punctuated::<syn::Path, syn::Token![,]>::parse_terminated,
            );
            match parsed {
                Ok(list) => uses.extend(list),
                Err(e) => push_err(e),
            }
        } else {
            push_err(syn::Error::new_spanned(
                attr,
                "the inner attributes of a shader! module are `#![uses(path::to::shader_module, ..)]` \
                 and `#![wide]` / `#![wide(per_lane)]`",
            ));
        }
    }

    let mut rust_items: Vec<Tokens> = Vec::new();
    let mut wgsl = String::new();
    let mut local_structs: Vec<syn::Ident> = Vec::new();
    let mut referenced: Vec<String> = Vec::new();
    let mut vertex: Option<EntryInfo> = None;
    let mut fragment: Option<EntryInfo> = None;

    let wide_module = match wide_mode {
        Some(mode) => match wide::module(mode, &file.items, &uses) {
            Ok(t) => t,
            Err(e) => {
                push_err(e);
                Tokens::new()
            }
        },
        None => Tokens::new(),
    };

    for item in file.items {
        match item {
            Item::Use(u) => rust_items.push(quote!(#u)),
            Item::Const(c) => {
                let mut cx = FnContext::new(Vec::new(), false);
                let mut pre = String::new();
                match (
                    wgsl_type(&c.ty),
                    translate::expr(&mut cx, &c.expr, &mut pre, 0),
                ) {
                    (Ok(ty), Ok(value)) if pre.is_empty() => {
                        wgsl.push_str(&format!(
                            "const {}: {} = {value};\n\n",
                            ident(&c.ident.to_string()),
                            ty.text()
                        ));
                    }
                    (Err(e), _) | (_, Err(e)) => push_err(e),
                    _ => push_err(syn::Error::new_spanned(
                        &c.expr,
                        "a shader constant must be a plain expression",
                    )),
                }
                rust_items.push(quote!(#c));
            }
            Item::Struct(s) => match plain_struct(&s) {
                Ok(tokens) => {
                    local_structs.push(s.ident.clone());
                    rust_items.push(tokens);
                }
                Err(e) => push_err(e),
            },
            Item::Macro(m) => {
                // `varyings!` / `wgsl_struct!` declarations: keep them and
                // declare their structs in the WGSL.
                let tokens = m.mac.tokens.clone().into_iter().collect::<Vec<_>>();
                for w in tokens.windows(2) {
                    if let (proc_macro2::TokenTree::Ident(kw), proc_macro2::TokenTree::Ident(name)) =
                        (&w[0], &w[1])
                        && kw == "struct"
                    {
                        local_structs.push(name.clone());
                    }
                }
                rust_items.push(quote!(#m));
            }
            Item::Fn(f) => match function(f, &mut wgsl, &mut referenced) {
                Ok((tokens, entry)) => {
                    rust_items.push(tokens);
                    match entry {
                        Some((true, info)) => {
                            if vertex.is_some() {
                                push_err(syn::Error::new_spanned(
                                    &info.name,
                                    "a second #[vertex] stage",
                                ));
                            }
                            vertex = Some(info);
                        }
                        Some((false, info)) => {
                            if fragment.is_some() {
                                push_err(syn::Error::new_spanned(
                                    &info.name,
                                    "a second #[fragment] stage",
                                ));
                            }
                            fragment = Some(info);
                        }
                        None => {}
                    }
                }
                Err(e) => push_err(e),
            },
            other => push_err(syn::Error::new_spanned(
                other,
                "shader! modules hold `use` items, constants, structs, `varyings!`/`wgsl_struct!` \
                 declarations and functions",
            )),
        }
    }

    let program = match (&vertex, &fragment) {
        (Some(v), Some(f)) => match program_impl(v, f, wide_mode == Some(wide::Mode::Translated)) {
            Ok(t) => t,
            Err(e) => {
                push_err(e);
                Tokens::new()
            }
        },
        (None, None) => Tokens::new(),
        (Some(v), None) => {
            push_err(syn::Error::new_spanned(
                &v.name,
                "a #[vertex] stage needs a #[fragment] stage in the same shader! module",
            ));
            Tokens::new()
        }
        (None, Some(f)) => {
            push_err(syn::Error::new_spanned(
                &f.name,
                "a #[fragment] stage needs a #[vertex] stage in the same shader! module",
            ));
            Tokens::new()
        }
    };
    if let Some(e) = errors {
        return Err(e);
    }

    let local_names: Vec<String> = local_structs.iter().map(|s| s.to_string()).collect();
    let referenced: Vec<syn::Ident> = referenced
        .iter()
        .filter(|n| !local_names.contains(n) && !PRELUDE_STRUCTS.contains(&n.as_str()))
        .map(|n| format_ident!("{}", n))
        .collect();
    let deps = &uses;
    Ok(quote! {
        #(#rust_items)*

        /// The WGSL translation of this shader module's functions and
        /// constants (generated by `shader!`).
        pub const WGSL: &str = #wgsl;

        /// The WGSL functions of this module, those of the modules it uses
        /// first.
        pub fn wgsl_functions() -> ::std::vec::Vec<&'static str> {
            let mut all = ::std::vec::Vec::new();
            #(all.extend(#deps::wgsl_functions());)*
            all.push(WGSL);
            all
        }

        /// The WGSL declarations of the structs this module and the modules
        /// it uses declare or name.
        pub fn wgsl_structs() -> ::std::vec::Vec<::std::string::String> {
            let mut all = ::std::vec::Vec::new();
            #(all.extend(#deps::wgsl_structs());)*
            #(all.push(<#local_structs as ::shaders::layout::WgslStruct>::declaration());)*
            #(all.push(<#referenced as ::shaders::layout::WgslStruct>::declaration());)*
            all
        }

        #program

        #wide_module
    })
}

/// A plain struct of a shader module, declared for both sides.
fn plain_struct(s: &syn::ItemStruct) -> syn::Result<Tokens> {
    if !s.generics.params.is_empty() {
        return Err(syn::Error::new_spanned(
            &s.generics,
            "shader structs are not generic",
        ));
    }
    let syn::Fields::Named(fields) = &s.fields else {
        return Err(syn::Error::new_spanned(
            s,
            "shader structs have named fields",
        ));
    };
    let attrs = &s.attrs;
    let name = &s.ident;
    let fields = fields.named.iter().map(|f| {
        let (fattrs, fname, fty) = (&f.attrs, &f.ident, &f.ty);
        quote!(#(#fattrs)* pub #fname: #fty)
    });
    Ok(quote! {
        // Function-local in WGSL, never shared with the host: no uniform
        // layout to match.
        ::shaders::__wgsl_struct! {
            false, false,
            #(#attrs)*
            pub struct #name { #(#fields),* }
        }
    })
}

/// Rewrites `a * b` to the `ShaderMul`-checked product on the Rust side.
struct CheckedProducts;

impl VisitMut for CheckedProducts {
    fn visit_expr_mut(&mut self, e: &mut Expr) {
        syn::visit_mut::visit_expr_mut(self, e);
        if let Expr::Binary(b) = e {
            let unparen = |x: &Expr| match x {
                Expr::Paren(p) => (*p.expr).clone(),
                other => other.clone(),
            };
            let (l, r) = (unparen(&b.left), unparen(&b.right));
            match b.op {
                syn::BinOp::Mul(_) => {
                    *e = syn::parse_quote_spanned!(syn::spanned::Spanned::span(&b.op) =>
                        ::shaders::shader_ops::mul(#l, #r));
                }
                syn::BinOp::MulAssign(_) => {
                    *e = syn::parse_quote_spanned!(syn::spanned::Spanned::span(&b.op) =>
                        #l = ::shaders::shader_ops::mul(#l, #r));
                }
                _ => {}
            }
        }
    }
}

type Entry = Option<(bool, EntryInfo)>;

fn function(
    mut f: ItemFn,
    wgsl: &mut String,
    referenced: &mut Vec<String>,
) -> syn::Result<(Tokens, Entry)> {
    let is_vertex = f.attrs.iter().any(|a| a.path().is_ident("vertex"));
    let is_fragment = f.attrs.iter().any(|a| a.path().is_ident("fragment"));
    f.attrs
        .retain(|a| !a.path().is_ident("vertex") && !a.path().is_ident("fragment"));
    if is_vertex && is_fragment {
        return Err(syn::Error::new_spanned(
            &f.sig.ident,
            "a function is one stage",
        ));
    }
    let sig = &f.sig;
    if !sig.generics.params.is_empty() {
        return Err(syn::Error::new_spanned(
            &sig.generics,
            "generic functions are not supported in shaders",
        ));
    }
    if let Some(t) = &sig.asyncness {
        return Err(syn::Error::new_spanned(
            t,
            "async is not supported in shaders",
        ));
    }
    if let Some(t) = &sig.unsafety {
        return Err(syn::Error::new_spanned(
            t,
            "unsafe is not supported in shaders",
        ));
    }

    let mut bindings = Vec::new();
    let mut value_params = Vec::new();
    let mut kinds = Vec::new();
    let mut material = None;
    let mut textures = Vec::new();
    let mut cubes = Vec::new();
    let mut takes_input = false;
    let mut cx_structs = Vec::new();
    let mut cx = FnContext::new(Vec::new(), is_vertex);
    for arg in &sig.inputs {
        let FnArg::Typed(pt) = arg else {
            return Err(syn::Error::new_spanned(
                arg,
                "shader functions are free functions",
            ));
        };
        let name = match &*pt.pat {
            Pat::Ident(p) if p.by_ref.is_none() && p.subpat.is_none() => p.ident.to_string(),
            other => {
                return Err(syn::Error::new_spanned(
                    other,
                    "shader parameters are plain names",
                ));
            }
        };
        if let Some(target) = reference_target(&pt.ty) {
            let tname = type_name(target);
            let kind = match (name.as_str(), tname.as_deref()) {
                (_, Some(kind @ ("Texture" | "CubeTexture"))) => {
                    textures.push(name.clone());
                    cubes.push(kind == "CubeTexture");
                    ParamKind::Texture(textures.len() - 1)
                }
                (_, Some("ShadowMaps")) => {
                    if name != "shadow_maps" {
                        return Err(syn::Error::new_spanned(
                            &pt.pat,
                            "the shadow-map binding is named `shadow_maps` (one per frame, \
                             a module-scope variable in WGSL)",
                        ));
                    }
                    ParamKind::Shadows
                }
                ("frame", _) => ParamKind::Frame,
                ("instance", _) => ParamKind::Instance,
                ("material", _) => {
                    material = Some((*target).clone());
                    ParamKind::Material
                }
                _ => {
                    return Err(syn::Error::new_spanned(
                        pt,
                        "a reference parameter is a binding: `frame: &FrameUniforms`, \
                         `instance: &InstanceUniforms`, `material: &YourParams` or a texture \
                         `name: &Texture` (2D) or `name: &CubeTexture` (cube map); pass other values by value",
                    ));
                }
            };
            bindings.push(Binding {
                name: ident(&name),
                texture: matches!(kind, ParamKind::Texture(_)),
                shadow: matches!(kind, ParamKind::Shadows),
            });
            kinds.push(kind);
        } else {
            let is_input = type_name(&pt.ty).as_deref() == Some("FragmentInput");
            if is_input {
                takes_input = true;
                kinds.push(ParamKind::Input);
            } else {
                kinds.push(ParamKind::Value);
            }
            value_params.push((pt.pat.clone(), pt.ty.clone()));
        }
    }
    cx.bindings = bindings;
    let mut params_wgsl = Vec::new();
    for (pat, ty) in &value_params {
        params_wgsl.push(translate::value_param(pat, ty, &mut cx)?);
    }
    let mut varyings = None;
    let ret = match &sig.output {
        ReturnType::Default => String::new(),
        ReturnType::Type(_, ty) => match &**ty {
            Type::Tuple(t) if t.elems.len() == 2 => {
                cx.vertex = true;
                varyings = Some(t.elems[1].clone());
                " -> VertexResult".to_owned()
            }
            Type::Tuple(t) => {
                return Err(syn::Error::new_spanned(
                    t,
                    "the only tuple a shader function returns is a vertex result, `(ClipPoint, YourVaryings)`",
                ));
            }
            other => {
                let w = wgsl_type(other)?;
                if let types::WgslTy::Struct(s) = &w {
                    cx_structs.push(s.clone());
                }
                format!(" -> {}", w.text())
            }
        },
    };
    if is_vertex && varyings.is_none() {
        return Err(syn::Error::new_spanned(
            &sig.output,
            "a #[vertex] stage returns `(ClipPoint, YourVaryings)`",
        ));
    }
    let mut body = String::new();
    translate::block(&mut cx, &f.block.stmts, &mut body, 1, true)?;
    let fname = ident(&sig.ident.to_string());
    wgsl.push_str(&format!(
        "fn {fname}({}){ret} {{\n{body}}}\n\n",
        params_wgsl.join(", ")
    ));
    for s in cx.structs.iter().chain(&cx_structs) {
        if !referenced.contains(s) {
            referenced.push(s.clone());
        }
    }

    // The varyings are the one value parameter that is not a `FragmentInput`.
    let varyings_var = kinds
        .iter()
        .zip(&sig.inputs)
        .find_map(|(kind, arg)| match (kind, arg) {
            (ParamKind::Value, FnArg::Typed(pt)) => match &*pt.pat {
                Pat::Ident(p) => Some(p.ident.to_string()),
                _ => None,
            },
            _ => None,
        });
    let fields_read = varyings_var.as_ref().and_then(|var| {
        let block = &f.block;
        reads::fields_read(quote!(#block), var)
    });
    // Only 2D textures take derivatives from their coordinates' quad.
    let direct_samples = varyings_var
        .as_ref()
        .and_then(|var| samples::direct_samples(&f.block, var, &textures))
        .filter(|calls| calls.iter().all(|(slot, _)| !cubes[*slot]));
    CheckedProducts.visit_block_mut(&mut f.block);
    let tokens = quote!(#[inline(always)] #f);
    let entry = if is_vertex || is_fragment {
        Some((
            is_vertex,
            EntryInfo {
                name: f.sig.ident.clone(),
                params: kinds,
                takes_input,
                varyings,
                material,
                textures,
                cubes,
                fields_read,
                direct_samples,
            },
        ))
    } else {
        None
    };
    Ok((tokens, entry))
}

fn program_impl(v: &EntryInfo, f: &EntryInfo, wide: bool) -> syn::Result<Tokens> {
    if !v.textures.is_empty() {
        return Err(syn::Error::new_spanned(
            &v.name,
            "vertex stages cannot sample textures (textureSample needs fragment derivatives)",
        ));
    }
    if v.params.iter().any(|k| matches!(k, ParamKind::Shadows)) {
        return Err(syn::Error::new_spanned(
            &v.name,
            "vertex stages cannot look up shadow maps (the CPU backend has them in fragment stages only)",
        ));
    }
    let values = v
        .params
        .iter()
        .filter(|k| matches!(k, ParamKind::Value))
        .count();
    if values != 1 || v.params.iter().any(|k| matches!(k, ParamKind::Input)) {
        return Err(syn::Error::new_spanned(
            &v.name,
            "a #[vertex] stage takes its bindings and one `Vertex` by value",
        ));
    }
    let fvalues = f
        .params
        .iter()
        .filter(|k| matches!(k, ParamKind::Value))
        .count();
    if fvalues != 1 {
        return Err(syn::Error::new_spanned(
            &f.name,
            "a #[fragment] stage takes its bindings, the varyings by value and optionally a `FragmentInput`",
        ));
    }
    let params_ty = match (&v.material, &f.material) {
        (Some(t), _) | (None, Some(t)) => quote!(#t),
        (None, None) => quote!(::shaders::NoParams),
    };
    let varyings = v.varyings.as_ref().expect("checked");
    let args = |info: &EntryInfo, value: Tokens, shadows: Tokens| -> Vec<Tokens> {
        info.params
            .iter()
            .map(|k| match k {
                ParamKind::Frame => quote!(frame),
                ParamKind::Instance => quote!(instance),
                ParamKind::Material => quote!(params),
                ParamKind::Texture(i) if info.cubes[*i] => {
                    quote!(::shaders::cubemap::cube_of(&textures[#i]))
                }
                ParamKind::Texture(i) => quote!(&textures[#i]),
                ParamKind::Shadows => shadows.clone(),
                ParamKind::Value => value.clone(),
                ParamKind::Input => quote!(*input),
            })
            .collect()
    };
    // Without the frame's maps (`Program::fragment`) a lookup finds no map
    // and is lit.
    let no_maps = quote!(&::shaders::shadow::ShadowMaps::NONE);
    let vargs = args(v, quote!(*vertex), no_maps.clone());
    let fargs = args(f, quote!(*varyings), no_maps);
    let uses_shadows = f.params.iter().any(|k| matches!(k, ParamKind::Shadows));
    let fname_tokens = &f.name;
    let with_shadows = if uses_shadows {
        let sargs = args(f, quote!(*varyings), quote!(shadow_maps));
        quote! {
            #[inline(always)]
            #[allow(unused_variables)]
            fn fragment_with_shadows(
                frame: &::shaders::FrameUniforms,
                instance: &::shaders::InstanceUniforms,
                params: &Self::Params,
                textures: &[::std::sync::Arc<::shaders::Texture>],
                shadow_maps: &::shaders::shadow::ShadowMaps,
                varyings: &Self::Varyings,
                input: &::shaders::FragmentInput,
            ) -> ::shaders::typed_math::Color<::shaders::typed_math::LinearRgba> {
                self::#fname_tokens(#(#sargs),*)
            }
        }
    } else {
        Tokens::new()
    };
    let lanes = if wide {
        if f.takes_input {
            return Err(syn::Error::new_spanned(
                &f.name,
                "a `#![wide]` fragment stage does not take a `FragmentInput` yet; \
                 leave the module scalar or drop the parameter",
            ));
        }
        let wargs = args(f, quote!(varyings), quote!(shadow_maps));
        quote! {
            const WIDE: bool = true;
            #[inline(always)]
            #[allow(unused_variables)]
            fn fragment_lanes(
                frame: &::shaders::FrameUniforms,
                instance: &::shaders::InstanceUniforms,
                params: &Self::Params,
                textures: &[::std::sync::Arc<::shaders::Texture>],
                shadow_maps: &::shaders::shadow::ShadowMaps,
                varyings: &[::shaders::VaryingBlock; ::shaders::wide::LANES],
                inputs: &[::shaders::FragmentInput; ::shaders::wide::LANES],
            ) -> [::shaders::typed_math::Color<::shaders::typed_math::LinearRgba>; ::shaders::wide::LANES] {
                let varyings = <<Self::Varyings as ::shaders::wide::ToWide>::Wide as ::shaders::wide::FromFloats>::from_floats(
                    &::shaders::wide::transpose_blocks(varyings),
                );
                ::shaders::wide::colors_of(::shaders::wide::widen(self::wide::#fname_tokens(#(#wargs),*)))
            }
        }
    } else {
        Tokens::new()
    };
    let (vname, fname) = (&v.name, &f.name);
    let (vwgsl, fwgsl) = (ident(&vname.to_string()), ident(&fname.to_string()));
    let textures = &f.textures;
    let kinds = f.cubes.iter().map(|&cube| {
        if cube {
            quote!(::shaders::cubemap::TextureKind::Cube)
        } else {
            quote!(::shaders::cubemap::TextureKind::D2)
        }
    });
    let takes_input = f.takes_input;
    let fragment_reads = match &f.fields_read {
        Some(fields) => quote!(::core::option::Option::Some(&[#(#fields),*])),
        None => quote!(::core::option::Option::None),
    };
    let direct_samples = match &f.direct_samples {
        Some(calls) if !calls.is_empty() => {
            let slots = calls.iter().map(|(slot, _)| slot);
            let arms = calls.iter().enumerate().map(|(k, (_, field))| {
                let field = format_ident!("{}", field);
                quote!(#k => varyings.#field,)
            });
            quote! {
                const DIRECT_SAMPLES: ::core::option::Option<&'static [usize]> =
                    ::core::option::Option::Some(&[#(#slots),*]);
                #[inline(always)]
                fn direct_sample_coordinate(
                    varyings: &Self::Varyings,
                    call: usize,
                ) -> ::shaders::typed_math::Point2<::shaders::Uv> {
                    match call {
                        #(#arms)*
                        _ => ::shaders::typed_math::Point2::new(0.0, 0.0),
                    }
                }
            }
        }
        _ => Tokens::new(),
    };
    Ok(quote! {
        /// The program of this shader module (generated by `shader!`).
        pub struct Shader;

        impl ::shaders::Program for Shader {
            type Params = #params_ty;
            type Varyings = #varyings;
            const NAME: &'static str = module_path!();
            const TEXTURES: &'static [&'static str] = &[#(#textures),*];
            const TEXTURE_KINDS: &'static [::shaders::cubemap::TextureKind] = &[#(#kinds),*];
            const VERTEX_FN: &'static str = #vwgsl;
            const FRAGMENT_FN: &'static str = #fwgsl;
            const FRAGMENT_TAKES_INPUT: bool = #takes_input;
            const FRAGMENT_READS: ::core::option::Option<&'static [&'static str]> = #fragment_reads;
            fn wgsl_functions() -> ::std::vec::Vec<&'static str> {
                wgsl_functions()
            }
            fn wgsl_structs() -> ::std::vec::Vec<::std::string::String> {
                wgsl_structs()
            }
            #[inline(always)]
            #[allow(unused_variables)]
            fn vertex(
                frame: &::shaders::FrameUniforms,
                instance: &::shaders::InstanceUniforms,
                params: &Self::Params,
                vertex: &::shaders::Vertex,
            ) -> (::shaders::typed_math::ClipPoint, Self::Varyings) {
                self::#vname(#(#vargs),*)
            }
            #[inline(always)]
            #[allow(unused_variables)]
            fn fragment(
                frame: &::shaders::FrameUniforms,
                instance: &::shaders::InstanceUniforms,
                params: &Self::Params,
                textures: &[::std::sync::Arc<::shaders::Texture>],
                varyings: &Self::Varyings,
                input: &::shaders::FragmentInput,
            ) -> ::shaders::typed_math::Color<::shaders::typed_math::LinearRgba> {
                self::#fname(#(#fargs),*)
            }
            #with_shadows
            #lanes
            #direct_samples
        }
    })
}
