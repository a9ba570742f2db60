//! Rust types of the shader subset and their WGSL spelling.

use syn::{GenericArgument, PathArguments, Type};

/// How a type appears in WGSL.
pub enum WgslTy {
    /// A built-in WGSL type such as `vec3<f32>`.
    Builtin(String),
    /// A struct of the shader world (declared through `WgslStruct`).
    Struct(String),
}

impl WgslTy {
    pub fn text(&self) -> &str {
        match self {
            WgslTy::Builtin(s) | WgslTy::Struct(s) => s,
        }
    }
}

const SUPPORTED: &str = "supported types: f32, u32, i32, bool, Point2/Point3/Vec2/Vec3/Normal3/Dir3<F>, \
     ClipPoint, ClipPointOf<V>, Color<LinearRgb>, Color<LinearRgba>, Mat4<S, D>, GpuNormalMatrix<S, D>, \
     arrays [T; N], and structs declared with wgsl_struct!/varyings! or in a shader! module";

fn last_segment(ty: &Type) -> Option<&syn::PathSegment> {
    match ty {
        Type::Path(p) if p.qself.is_none() => p.path.segments.last(),
        _ => None,
    }
}

/// The first generic type argument's last path segment name, e.g. `LinearRgb`
/// in `Color<LinearRgb>`.
fn first_generic_name(seg: &syn::PathSegment) -> Option<String> {
    match &seg.arguments {
        PathArguments::AngleBracketed(args) => args.args.iter().find_map(|a| match a {
            GenericArgument::Type(t) => last_segment(t).map(|s| s.ident.to_string()),
            _ => None,
        }),
        _ => None,
    }
}

/// The WGSL type of a Rust type of the subset.
pub fn wgsl_type(ty: &Type) -> syn::Result<WgslTy> {
    match ty {
        Type::Paren(p) => return wgsl_type(&p.elem),
        Type::Group(g) => return wgsl_type(&g.elem),
        Type::Array(a) => {
            let elem = wgsl_type(&a.elem)?;
            let len = &a.len;
            let len = quote::quote!(#len).to_string().replace(' ', "");
            return Ok(WgslTy::Builtin(format!("array<{}, {len}>", elem.text())));
        }
        _ => {}
    }
    let seg = last_segment(ty).ok_or_else(|| {
        syn::Error::new_spanned(
            ty,
            format!("this type is not supported in shaders; {SUPPORTED}"),
        )
    })?;
    let name = seg.ident.to_string();
    let builtin = |s: &str| Ok(WgslTy::Builtin(s.to_owned()));
    match name.as_str() {
        "f32" | "u32" | "i32" | "bool" => builtin(&name),
        "Point3" | "Vec3" | "Normal3" | "Dir3" => builtin("vec3<f32>"),
        "Point2" | "Vec2" => builtin("vec2<f32>"),
        "ClipPoint" | "ClipPointOf" => builtin("vec4<f32>"),
        "Mat4" => builtin("mat4x4<f32>"),
        "GpuNormalMatrix" => builtin("mat3x3<f32>"),
        "Color" => match first_generic_name(seg).as_deref() {
            Some("LinearRgb") => builtin("vec3<f32>"),
            Some("LinearRgba") | Some("PremultipliedRgba") => builtin("vec4<f32>"),
            Some(other) => Err(syn::Error::new_spanned(
                ty,
                format!(
                    "`Color<{other}>` cannot be used in a shader: shading happens in linear light; \
                     use Color<LinearRgb> or Color<LinearRgba> (convert encoded colours on the host)"
                ),
            )),
            None => Err(syn::Error::new_spanned(
                ty,
                "name the colour space in shaders: Color<LinearRgb> or Color<LinearRgba>",
            )),
        },
        "usize" | "u8" | "u16" | "u64" | "i8" | "i16" | "i64" | "f64" | "isize" => Err(
            syn::Error::new_spanned(ty, format!("`{name}` has no WGSL counterpart; {SUPPORTED}")),
        ),
        "Mat3" | "Rigid" | "Rotation" | "Orientation" | "NormalMatrix" | "Angle" | "Ray"
        | "Plane" | "Aabb" | "Sphere" | "Triangle" | "Texture" | "Option" | "Vec" | "String"
        | "Box" | "Arc" => Err(syn::Error::new_spanned(
            ty,
            format!("`{name}` is not supported in shaders; {SUPPORTED}"),
        )),
        _ => {
            if !matches!(seg.arguments, PathArguments::None) {
                return Err(syn::Error::new_spanned(
                    ty,
                    format!("generic type `{name}<..>` is not supported in shaders; {SUPPORTED}"),
                ));
            }
            Ok(WgslTy::Struct(name))
        }
    }
}

/// Whether `ty` is `&T` (a binding) and, if so, `T`.
pub fn reference_target(ty: &Type) -> Option<&Type> {
    match ty {
        Type::Reference(r) if r.mutability.is_none() => Some(&r.elem),
        _ => None,
    }
}

/// The last path segment name of a type, if it is a path.
pub fn type_name(ty: &Type) -> Option<String> {
    last_segment(ty).map(|s| s.ident.to_string())
}

/// WGSL keywords and reserved words that are valid Rust identifiers: a
/// shader identifier spelled like one gets a trailing underscore.
pub const RESERVED: &[&str] = &[
    "alias",
    "const_assert",
    "continuing",
    "diagnostic",
    "discard",
    "enable",
    "fallthrough",
    "override",
    "requires",
    "switch",
    "var",
    "NULL",
    "abstract",
    "active",
    "alignas",
    "alignof",
    "asm",
    "asm_fragment",
    "attribute",
    "auto",
    "binding_array",
    "cast",
    "catch",
    "class",
    "co_await",
    "co_return",
    "co_yield",
    "coherent",
    "column_major",
    "common",
    "compile",
    "compile_fragment",
    "concept",
    "const_cast",
    "consteval",
    "constexpr",
    "constinit",
    "debugger",
    "decltype",
    "delete",
    "demote",
    "demote_to_helper",
    "do",
    "dynamic_cast",
    "explicit",
    "export",
    "extends",
    "extern",
    "external",
    "filter",
    "finally",
    "friend",
    "from",
    "fxgroup",
    "get",
    "goto",
    "groupshared",
    "highp",
    "implements",
    "import",
    "inline",
    "instanceof",
    "interface",
    "layout",
    "lowp",
    "meta",
    "mediump",
    "module",
    "mutable",
    "namespace",
    "new",
    "nil",
    "noexcept",
    "noinline",
    "nointerpolation",
    "noperspective",
    "null",
    "nullptr",
    "of",
    "operator",
    "package",
    "packoffset",
    "partition",
    "pass",
    "patch",
    "pixelfragment",
    "precise",
    "precision",
    "premerge",
    "private",
    "protected",
    "public",
    "readonly",
    "regardless",
    "register",
    "reinterpret_cast",
    "require",
    "resource",
    "restrict",
    "set",
    "shared",
    "sizeof",
    "smooth",
    "snorm",
    "static_assert",
    "static_cast",
    "std",
    "subroutine",
    "target",
    "template",
    "this",
    "thread_local",
    "throw",
    "typedef",
    "typeid",
    "typename",
    "typeof",
    "union",
    "unless",
    "unorm",
    "unsized",
    "using",
    "varying",
    "virtual",
    "volatile",
    "wgsl",
    "with",
    "writeonly",
    "handle",
    "storage",
    "uniform",
    "workgroup",
    "function",
    "sampler",
    "array",
    "atomic",
    "mat2x2",
    "mat3x3",
    "mat4x4",
    "vec2",
    "vec3",
    "vec4",
    "ptr",
    "texture_2d",
    "vertex",
    "fragment",
    "compute",
    "bitcast",
    "select",
];

/// The WGSL spelling of a Rust identifier.
pub fn ident(name: &str) -> String {
    let name = name.strip_prefix("r#").unwrap_or(name);
    if RESERVED.contains(&name) {
        format!("{name}_")
    } else {
        name.to_owned()
    }
}
