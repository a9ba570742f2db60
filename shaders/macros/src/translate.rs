//! Rust statements and expressions of the shader subset to WGSL.
//!
//! The translation is syntactic: rustc type-checks the Rust as written
//! (frames, colour spaces), and the few operations whose WGSL form depends
//! on the operand types have names of their own in the subset
//! (`transform_point`, `transform_vector`, `project`), while `*` is checked
//! by the `ShaderMul` trait on the Rust side so that an unsupported product
//! (a matrix applied to a point with `*`) cannot compile.

use std::fmt::Write as _;

use syn::{BinOp, Expr, Lit, Pat, Stmt, UnOp};

use crate::types::{ident, reference_target, type_name, wgsl_type};

/// A binding parameter of the function being translated.
#[derive(Clone)]
pub struct Binding {
    pub name: String,
    /// Whether the binding is a texture (sampled with `.sample(uv)`).
    pub texture: bool,
    /// Whether the binding is the frame's shadow maps (looked up with
    /// `.compare(layer, uv, reference)`).
    pub shadow: bool,
}

/// What the translator knows while it walks one function.
pub struct FnContext {
    pub bindings: Vec<Binding>,
    /// Whether `(a, b)` in return position builds the vertex result.
    pub vertex: bool,
    /// Struct type names seen (declarations must reach the WGSL module).
    pub structs: Vec<String>,
    temp: usize,
}

impl FnContext {
    pub fn new(bindings: Vec<Binding>, vertex: bool) -> Self {
        Self {
            bindings,
            vertex,
            structs: Vec::new(),
            temp: 0,
        }
    }
    fn binding(&self, name: &str) -> Option<&Binding> {
        self.bindings.iter().find(|b| b.name == name)
    }
    fn fresh(&mut self) -> String {
        self.temp += 1;
        format!("tmp{}_", self.temp)
    }
    pub fn note_struct(&mut self, name: &str) {
        if !self.structs.iter().any(|s| s == name) {
            self.structs.push(name.to_owned());
        }
    }
}

fn err<T>(node: impl quote::ToTokens, msg: impl std::fmt::Display) -> syn::Result<T> {
    Err(syn::Error::new_spanned(node, msg.to_string()))
}

const EXPRESSIONS: &str = "supported: literals, locals and constants, field access, indexing, \
     arithmetic/comparison/logical operators, `as` casts between f32/u32/i32, calls of shader \
     functions and of the constructors and methods listed in the shaders crate's \
     `writing_shaders` page, struct literals, and `if c { a } else { b }` between two values";

/// Appends the statements of a block body, `indent` levels deep.
pub fn block(
    cx: &mut FnContext,
    stmts: &[Stmt],
    out: &mut String,
    indent: usize,
    tail_returns: bool,
) -> syn::Result<()> {
    let count = stmts.len();
    for (i, stmt) in stmts.iter().enumerate() {
        let last = i + 1 == count;
        statement(cx, stmt, out, indent, tail_returns && last)?;
    }
    Ok(())
}

fn pad(out: &mut String, indent: usize) {
    for _ in 0..indent {
        out.push_str("    ");
    }
}

fn statement(
    cx: &mut FnContext,
    stmt: &Stmt,
    out: &mut String,
    indent: usize,
    is_tail: bool,
) -> syn::Result<()> {
    match stmt {
        Stmt::Local(local) => {
            let (name, mutable, ty) = local_pattern(&local.pat)?;
            let init = local.init.as_ref().ok_or_else(|| {
                syn::Error::new_spanned(local, "a `let` in a shader needs an initial value")
            })?;
            if init.diverge.is_some() {
                return err(local, "`let ... else` is not supported in shaders");
            }
            if let Expr::Path(p) = &*init.expr
                && p.path
                    .get_ident()
                    .is_some_and(|i| cx.binding(&i.to_string()).is_some())
            {
                return err(
                    &init.expr,
                    "a binding (reference parameter) cannot be copied into a local; use its fields",
                );
            }
            let mut pre = String::new();
            let value = expr(cx, &init.expr, &mut pre, indent)?;
            out.push_str(&pre);
            pad(out, indent);
            let kw = if mutable { "var" } else { "let" };
            let ty = match ty {
                Some(t) => {
                    let w = wgsl_type(t)?;
                    if let crate::types::WgslTy::Struct(s) = &w {
                        cx.note_struct(s);
                    }
                    format!(": {}", w.text())
                }
                None => String::new(),
            };
            let _ = writeln!(out, "{kw} {}{ty} = {value};", ident(&name));
            Ok(())
        }
        Stmt::Item(item) => err(item, "items inside shader functions are not supported"),
        Stmt::Macro(m) => err(m, "macros are not supported inside shader functions"),
        Stmt::Expr(e, semi) => {
            if semi.is_none()
                && is_tail
                && let Expr::If(i) = e
                && i.else_branch.is_some()
            {
                // A tail `if`/`else` returns from each branch.
                return if_statement(cx, i, out, indent, true);
            }
            if semi.is_none() && is_tail && !is_statement_like(e) {
                let mut pre = String::new();
                let value = expr(cx, e, &mut pre, indent)?;
                out.push_str(&pre);
                pad(out, indent);
                let _ = writeln!(out, "return {value};");
                return Ok(());
            }
            expr_statement(cx, e, out, indent, is_tail && semi.is_none())
        }
    }
}

fn is_statement_like(e: &Expr) -> bool {
    matches!(
        e,
        Expr::ForLoop(_) | Expr::While(_) | Expr::Return(_) | Expr::Assign(_) | Expr::Block(_)
    ) || matches!(e, Expr::If(i) if i.else_branch.is_none())
        || matches!(e, Expr::Binary(b) if is_compound(&b.op))
}

fn is_compound(op: &BinOp) -> bool {
    matches!(
        op,
        BinOp::AddAssign(_)
            | BinOp::SubAssign(_)
            | BinOp::MulAssign(_)
            | BinOp::DivAssign(_)
            | BinOp::RemAssign(_)
            | BinOp::BitAndAssign(_)
            | BinOp::BitOrAssign(_)
            | BinOp::BitXorAssign(_)
            | BinOp::ShlAssign(_)
            | BinOp::ShrAssign(_)
    )
}

fn local_pattern(pat: &Pat) -> syn::Result<(String, bool, Option<&syn::Type>)> {
    match pat {
        Pat::Ident(p) if p.by_ref.is_none() && p.subpat.is_none() => {
            Ok((p.ident.to_string(), p.mutability.is_some(), None))
        }
        Pat::Type(t) => {
            let (name, mutable, _) = local_pattern(&t.pat)?;
            Ok((name, mutable, Some(&t.ty)))
        }
        _ => err(
            pat,
            "only `let name = ..`, `let mut name = ..` and `let name: Type = ..` are supported in shaders",
        ),
    }
}

fn expr_statement(
    cx: &mut FnContext,
    e: &Expr,
    out: &mut String,
    indent: usize,
    tail_returns: bool,
) -> syn::Result<()> {
    match e {
        Expr::Assign(a) => {
            let mut pre = String::new();
            let lhs = place(cx, &a.left)?;
            let rhs = expr(cx, &a.right, &mut pre, indent)?;
            out.push_str(&pre);
            pad(out, indent);
            let _ = writeln!(out, "{lhs} = {rhs};");
            Ok(())
        }
        Expr::Binary(b) if is_compound(&b.op) => {
            let mut pre = String::new();
            let lhs = place(cx, &b.left)?;
            let rhs = expr(cx, &b.right, &mut pre, indent)?;
            out.push_str(&pre);
            pad(out, indent);
            let op = quote::quote!(#b.op).to_string();
            let op = binop_token(&b.op).unwrap_or(op);
            let _ = writeln!(out, "{lhs} {op} {rhs};");
            Ok(())
        }
        Expr::Return(r) => {
            let mut pre = String::new();
            let text = match &r.expr {
                Some(v) => format!("return {};", expr(cx, v, &mut pre, indent)?),
                None => "return;".to_owned(),
            };
            out.push_str(&pre);
            pad(out, indent);
            out.push_str(&text);
            out.push('\n');
            Ok(())
        }
        Expr::If(i) => if_statement(cx, i, out, indent, tail_returns),
        Expr::ForLoop(f) => {
            let name = match &*f.pat {
                Pat::Ident(p) if p.mutability.is_none() && p.by_ref.is_none() => {
                    ident(&p.ident.to_string())
                }
                _ => return err(&f.pat, "a shader `for` loop binds one plain name"),
            };
            let Expr::Range(range) = &*f.expr else {
                return err(
                    &f.expr,
                    "shader `for` loops run over an index range `a..b`; iterate by index",
                );
            };
            if matches!(range.limits, syn::RangeLimits::Closed(_)) {
                return err(range, "use a half-open range `a..b` in shader loops");
            }
            let (Some(start), Some(end)) = (&range.start, &range.end) else {
                return err(range, "shader loop ranges need both bounds: `a..b`");
            };
            if let Some(label) = &f.label {
                return err(label, "loop labels are not supported in shaders");
            }
            let mut pre = String::new();
            let end_name = cx.fresh();
            let start_text = expr(cx, start, &mut pre, indent + 1)?;
            let end_text = expr(cx, end, &mut pre, indent + 1)?;
            pad(out, indent);
            out.push_str("{\n");
            out.push_str(&pre);
            // `var i = end; i = start;` gives the loop variable the type of
            // the end bound, as Rust infers it, even for a literal start.
            pad(out, indent + 1);
            let _ = writeln!(out, "let {end_name} = {end_text};");
            pad(out, indent + 1);
            let _ = writeln!(out, "var {name} = {end_name};");
            pad(out, indent + 1);
            let _ = writeln!(out, "{name} = {start_text};");
            pad(out, indent + 1);
            out.push_str("loop {\n");
            pad(out, indent + 2);
            let _ = writeln!(out, "if !({name} < {end_name}) {{");
            pad(out, indent + 3);
            out.push_str("break;\n");
            pad(out, indent + 2);
            out.push_str("}\n");
            block(cx, &f.body.stmts, out, indent + 2, false)?;
            pad(out, indent + 2);
            let _ = writeln!(out, "continuing {{");
            pad(out, indent + 3);
            let _ = writeln!(out, "{name} = {name} + 1;");
            pad(out, indent + 2);
            out.push_str("}\n");
            pad(out, indent + 1);
            out.push_str("}\n");
            pad(out, indent);
            out.push_str("}\n");
            Ok(())
        }
        Expr::While(w) => {
            if let Some(label) = &w.label {
                return err(label, "loop labels are not supported in shaders");
            }
            let mut pre = String::new();
            let cond = expr(cx, &w.cond, &mut pre, indent)?;
            if !pre.is_empty() {
                return err(&w.cond, "a `while` condition must be a plain expression");
            }
            pad(out, indent);
            let _ = writeln!(out, "while {cond} {{");
            block(cx, &w.body.stmts, out, indent + 1, false)?;
            pad(out, indent);
            out.push_str("}\n");
            Ok(())
        }
        Expr::Break(b) => {
            if b.label.is_some() || b.expr.is_some() {
                return err(b, "only a plain `break` is supported in shaders");
            }
            pad(out, indent);
            out.push_str("break;\n");
            Ok(())
        }
        Expr::Continue(c) => {
            if c.label.is_some() {
                return err(c, "loop labels are not supported in shaders");
            }
            pad(out, indent);
            out.push_str("continue;\n");
            Ok(())
        }
        Expr::Block(b) => {
            if b.label.is_some() {
                return err(b, "labelled blocks are not supported in shaders");
            }
            pad(out, indent);
            out.push_str("{\n");
            block(cx, &b.block.stmts, out, indent + 1, tail_returns)?;
            pad(out, indent);
            out.push_str("}\n");
            Ok(())
        }
        _ => err(
            e,
            "this statement has no effect in a shader (shader functions have no side effects \
             besides assignments to locals)",
        ),
    }
}

fn if_statement(
    cx: &mut FnContext,
    i: &syn::ExprIf,
    out: &mut String,
    indent: usize,
    tail_returns: bool,
) -> syn::Result<()> {
    if matches!(&*i.cond, Expr::Let(_)) {
        return err(&i.cond, "`if let` is not supported in shaders");
    }
    let mut pre = String::new();
    let cond = expr(cx, &i.cond, &mut pre, indent)?;
    out.push_str(&pre);
    pad(out, indent);
    let _ = writeln!(out, "if {cond} {{");
    block(cx, &i.then_branch.stmts, out, indent + 1, tail_returns)?;
    pad(out, indent);
    match &i.else_branch {
        None => out.push_str("}\n"),
        Some((_, e)) => match &**e {
            Expr::If(inner) => {
                out.push_str("} else {\n");
                if_statement(cx, inner, out, indent + 1, tail_returns)?;
                pad(out, indent);
                out.push_str("}\n");
            }
            Expr::Block(b) => {
                out.push_str("} else {\n");
                block(cx, &b.block.stmts, out, indent + 1, tail_returns)?;
                pad(out, indent);
                out.push_str("}\n");
            }
            other => return err(other, "unexpected `else` branch"),
        },
    }
    Ok(())
}

/// An assignable place: a local, or fields/indices of one.
fn place(cx: &mut FnContext, e: &Expr) -> syn::Result<String> {
    match e {
        Expr::Path(p) => {
            let name = p
                .path
                .get_ident()
                .ok_or_else(|| syn::Error::new_spanned(p, "assign to a local variable"))?
                .to_string();
            if cx.binding(&name).is_some() {
                return err(p, "bindings are read-only in shaders");
            }
            Ok(ident(&name))
        }
        Expr::Field(f) => {
            let base = place(cx, &f.base)?;
            match &f.member {
                syn::Member::Named(n) => Ok(format!("{base}.{}", ident(&n.to_string()))),
                syn::Member::Unnamed(_) => err(f, "tuple fields are not supported in shaders"),
            }
        }
        Expr::Index(i) => {
            let base = place(cx, &i.expr)?;
            let mut pre = String::new();
            let index = expr(cx, &i.index, &mut pre, 0)?;
            if !pre.is_empty() {
                return err(&i.index, "an index must be a plain expression");
            }
            Ok(format!("{base}[{index}]"))
        }
        Expr::Paren(p) => place(cx, &p.expr),
        _ => err(
            e,
            "only locals, their fields and their elements can be assigned",
        ),
    }
}

fn binop_token(op: &BinOp) -> Option<String> {
    Some(
        match op {
            BinOp::Add(_) => "+",
            BinOp::Sub(_) => "-",
            BinOp::Mul(_) => "*",
            BinOp::Div(_) => "/",
            BinOp::Rem(_) => "%",
            BinOp::And(_) => "&&",
            BinOp::Or(_) => "||",
            BinOp::BitXor(_) => "^",
            BinOp::BitAnd(_) => "&",
            BinOp::BitOr(_) => "|",
            BinOp::Shl(_) => "<<",
            BinOp::Shr(_) => ">>",
            BinOp::Eq(_) => "==",
            BinOp::Lt(_) => "<",
            BinOp::Le(_) => "<=",
            BinOp::Ne(_) => "!=",
            BinOp::Ge(_) => ">=",
            BinOp::Gt(_) => ">",
            BinOp::AddAssign(_) => "+=",
            BinOp::SubAssign(_) => "-=",
            BinOp::MulAssign(_) => "*=",
            BinOp::DivAssign(_) => "/=",
            BinOp::RemAssign(_) => "%=",
            BinOp::BitXorAssign(_) => "^=",
            BinOp::BitAndAssign(_) => "&=",
            BinOp::BitOrAssign(_) => "|=",
            BinOp::ShlAssign(_) => "<<=",
            BinOp::ShrAssign(_) => ">>=",
            _ => return None,
        }
        .to_owned(),
    )
}

fn lit(l: &Lit) -> syn::Result<String> {
    match l {
        Lit::Float(f) => {
            let digits = f.base10_digits();
            match f.suffix() {
                "" | "f32" => Ok(if digits.contains(['.', 'e', 'E']) {
                    digits.to_owned()
                } else {
                    format!("{digits}.0")
                }),
                _ => err(f, "only f32 float literals are supported in shaders"),
            }
        }
        Lit::Int(i) => {
            let digits = i.base10_digits();
            match i.suffix() {
                "" => Ok(digits.to_owned()),
                "u32" | "usize" => Ok(format!("{digits}u")),
                "i32" => Ok(format!("{digits}i")),
                "f32" => Ok(format!("{digits}.0")),
                _ => err(i, "integer literals in shaders are u32, i32 or untyped"),
            }
        }
        Lit::Bool(b) => Ok(b.value.to_string()),
        other => err(other, "this literal is not supported in shaders"),
    }
}

/// The WGSL of a constant path such as `Vec3::ZERO` or `Color::<LinearRgb>::WHITE`,
/// `None` if the path is not one.
fn constant(path: &syn::Path) -> syn::Result<Option<String>> {
    let segs: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
    if segs.len() < 2 {
        return Ok(None);
    }
    let ty = &segs[segs.len() - 2];
    let name = segs[segs.len() - 1].as_str();
    let ty_seg = &path.segments[segs.len() - 2];
    let vec = |n: usize, parts: &[&str]| format!("vec{n}<f32>({})", parts.join(", "));
    let text = match (ty.as_str(), name) {
        ("consts", "PI") => "3.14159265358979323846".to_owned(),
        ("consts", "TAU") => "6.28318530717958647692".to_owned(),
        ("consts", "FRAC_PI_2") => "1.57079632679489661923".to_owned(),
        ("consts", "E") => "2.71828182845904523536".to_owned(),
        ("f32", "MAX") => "3.40282347e+38".to_owned(),
        ("f32", "MIN") => "-3.40282347e+38".to_owned(),
        ("f32", "EPSILON") => "1.1920929e-7".to_owned(),
        ("u32", "MAX") => "4294967295u".to_owned(),
        ("Vec3" | "Point3", "ZERO" | "ORIGIN") => vec(3, &["0.0"]),
        ("Vec2" | "Point2", "ZERO" | "ORIGIN") => vec(2, &["0.0"]),
        ("Vec3" | "Dir3", "X") => vec(3, &["1.0", "0.0", "0.0"]),
        ("Vec3" | "Dir3", "Y") => vec(3, &["0.0", "1.0", "0.0"]),
        ("Vec3" | "Dir3", "Z") => vec(3, &["0.0", "0.0", "1.0"]),
        ("Dir3", "NEG_X") => vec(3, &["-1.0", "0.0", "0.0"]),
        ("Dir3", "NEG_Y") => vec(3, &["0.0", "-1.0", "0.0"]),
        ("Dir3", "NEG_Z") => vec(3, &["0.0", "0.0", "-1.0"]),
        ("Color", c) => {
            let space = match &ty_seg.arguments {
                syn::PathArguments::AngleBracketed(a) => a.args.iter().find_map(|a| match a {
                    syn::GenericArgument::Type(t) => type_name(t),
                    _ => None,
                }),
                _ => None,
            };
            let four = match space.as_deref() {
                Some("LinearRgb") => false,
                Some("LinearRgba") | Some("PremultipliedRgba") => true,
                _ => {
                    return err(
                        path,
                        "name the colour space of a colour constant in shaders: \
                         `Color::<LinearRgb>::WHITE` or `Color::<LinearRgba>::WHITE`",
                    );
                }
            };
            match (c, four) {
                ("BLACK", false) => vec(3, &["0.0"]),
                ("WHITE", false) => vec(3, &["1.0"]),
                ("BLACK", true) => vec(4, &["0.0", "0.0", "0.0", "1.0"]),
                ("WHITE", true) => vec(4, &["1.0"]),
                ("TRANSPARENT", true) => vec(4, &["0.0"]),
                _ => return err(path, "unknown colour constant in a shader"),
            }
        }
        _ => return Ok(None),
    };
    Ok(Some(text))
}

/// The WGSL constructor of a `Type::new(..)` path, if it is one.
fn constructor(path: &syn::Path) -> syn::Result<Option<&'static str>> {
    let segs: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
    if segs.len() == 1 {
        return Ok(match segs[0].as_str() {
            "linear_rgb" => Some("vec3<f32>"),
            "linear_rgba" => Some("vec4<f32>"),
            _ => None,
        });
    }
    let (ty, name) = (&segs[segs.len() - 2], &segs[segs.len() - 1]);
    if name != "new" {
        return Ok(None);
    }
    Ok(match ty.as_str() {
        "Vec3" | "Point3" | "Normal3" => Some("vec3<f32>"),
        "Vec2" | "Point2" => Some("vec2<f32>"),
        "ClipPoint" => Some("vec4<f32>"),
        "Color" => {
            let seg = &path.segments[segs.len() - 2];
            let space = match &seg.arguments {
                syn::PathArguments::AngleBracketed(a) => a.args.iter().find_map(|a| match a {
                    syn::GenericArgument::Type(t) => type_name(t),
                    _ => None,
                }),
                _ => None,
            };
            match space.as_deref() {
                Some("LinearRgb") => Some("vec3<f32>"),
                Some("LinearRgba") => Some("vec4<f32>"),
                _ => {
                    return err(
                        path,
                        "name the colour space when constructing a colour in a shader: \
                         `Color::<LinearRgb>::new(..)`, or use `linear_rgb(..)`",
                    );
                }
            }
        }
        _ => None,
    })
}

/// Free functions of `f32` called by path (`f32::max(a, b)`) and their
/// WGSL names, with their argument counts.
fn scalar_function(name: &str) -> Option<(&'static str, usize)> {
    method_builtin(name)
}

/// Methods that map to a WGSL built-in called with the receiver first.
fn method_builtin(name: &str) -> Option<(&'static str, usize)> {
    Some(match name {
        "dot" => ("dot", 2),
        "cross" => ("cross", 2),
        "length" => ("length", 1),
        "distance" => ("distance", 2),
        "max" => ("max", 2),
        "min" => ("min", 2),
        "clamp" => ("clamp", 3),
        "abs" => ("abs", 1),
        "sqrt" => ("sqrt", 1),
        "powf" => ("pow", 2),
        "exp" => ("exp", 1),
        "exp2" => ("exp2", 1),
        "ln" => ("log", 1),
        "log2" => ("log2", 1),
        "sin" => ("sin", 1),
        "cos" => ("cos", 1),
        "tan" => ("tan", 1),
        "asin" => ("asin", 1),
        "acos" => ("acos", 1),
        "atan" => ("atan", 1),
        "atan2" => ("atan2", 2),
        "floor" => ("floor", 1),
        "ceil" => ("ceil", 1),
        "trunc" => ("trunc", 1),
        "saturate" => ("saturate", 1),
        _ => return None,
    })
}

const METHODS: &str = "supported methods: dot, cross, length, length_squared, distance, \
     distance_squared, max, min, clamp, abs, sqrt, powf, exp, exp2, ln, log2, sin, cos, tan, \
     asin, acos, atan, atan2, floor, ceil, trunc, fract, recip, saturate, mul_elements, to_vec, \
     to_normal, truncate, with_alpha, without_alpha, r, g, b, a, x, y, z, w, transform_point, \
     transform_vector, project, and `.sample(uv)` on a texture binding";

/// Translates an expression; statements it needs first (struct literals)
/// are appended to `pre`.
pub fn expr(cx: &mut FnContext, e: &Expr, pre: &mut String, indent: usize) -> syn::Result<String> {
    match e {
        Expr::Lit(l) => lit(&l.lit),
        Expr::Paren(p) => Ok(format!("({})", expr(cx, &p.expr, pre, indent)?)),
        Expr::Group(g) => expr(cx, &g.expr, pre, indent),
        Expr::Path(p) => {
            if p.qself.is_some() {
                return err(p, "qualified paths are not supported in shaders");
            }
            if let Some(c) = constant(&p.path)? {
                return Ok(c);
            }
            if let Some(id) = p.path.get_ident() {
                let name = id.to_string();
                if cx.binding(&name).is_some() {
                    return err(
                        p,
                        "a binding can only be used through its fields or passed on to a shader function",
                    );
                }
                return Ok(ident(&name));
            }
            // A constant of another module: its last segment (the WGSL
            // module has one namespace).
            let last = p.path.segments.last().expect("non-empty path");
            if !last.arguments.is_none() {
                return err(p, "generic paths are not supported in shaders");
            }
            Ok(ident(&last.ident.to_string()))
        }
        Expr::Unary(u) => {
            let inner = expr(cx, &u.expr, pre, indent)?;
            match u.op {
                UnOp::Neg(_) => Ok(format!("-{inner}")),
                UnOp::Not(_) => Ok(format!("!{inner}")),
                UnOp::Deref(_) => err(u, "dereferencing is not supported in shaders"),
                _ => err(u, "this operator is not supported in shaders"),
            }
        }
        Expr::Binary(b) => {
            let op = binop_token(&b.op)
                .filter(|_| !is_compound(&b.op))
                .ok_or_else(|| {
                    syn::Error::new_spanned(b.op, "compound assignment is a statement")
                })?;
            let l = expr(cx, &b.left, pre, indent)?;
            let r = expr(cx, &b.right, pre, indent)?;
            Ok(format!("{l} {op} {r}"))
        }
        Expr::Field(f) => {
            let member = match &f.member {
                syn::Member::Named(n) => ident(&n.to_string()),
                syn::Member::Unnamed(_) => {
                    return err(f, "tuple fields are not supported in shaders");
                }
            };
            // A binding's field reads the module-scope variable.
            if let Expr::Path(p) = &*f.base
                && let Some(id) = p.path.get_ident()
                && let Some(b) = cx.binding(&id.to_string())
            {
                if b.texture {
                    return err(f, "textures have no fields; sample them with `.sample(uv)`");
                }
                return Ok(format!("{}.{member}", b.name));
            }
            Ok(format!("{}.{member}", expr(cx, &f.base, pre, indent)?))
        }
        Expr::Index(i) => {
            let base = match &*i.expr {
                Expr::Field(_) | Expr::Path(_) | Expr::Index(_) | Expr::Paren(_) => {
                    expr(cx, &i.expr, pre, indent)?
                }
                other => return err(other, "index a local, a field or a binding's field"),
            };
            if matches!(&*i.index, Expr::Range(_)) {
                return err(
                    &i.index,
                    "slices are not supported in shaders; index elements",
                );
            }
            Ok(format!("{base}[{}]", expr(cx, &i.index, pre, indent)?))
        }
        Expr::Cast(c) => {
            let inner = expr(cx, &c.expr, pre, indent)?;
            let to = match type_name(&c.ty).as_deref() {
                Some("f32") => "f32",
                Some("u32") | Some("usize") => "u32",
                Some("i32") => "i32",
                _ => return err(&c.ty, "shader casts go to f32, u32, usize (as u32) or i32"),
            };
            Ok(format!("{to}({inner})"))
        }
        Expr::Call(call) => {
            let Expr::Path(p) = &*call.func else {
                return err(&call.func, "call shader functions by name");
            };
            let path = &p.path;
            if let Some(ctor) = constructor(path)? {
                let args = args(cx, call.args.iter(), pre, indent)?;
                return Ok(format!("{ctor}({})", args.join(", ")));
            }
            let segs: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
            let last = segs.last().expect("non-empty path").as_str();
            if segs.len() == 2 && segs[0] == "f32" {
                let (name, arity) = scalar_function(last).ok_or_else(|| {
                    syn::Error::new_spanned(
                        path,
                        format!("`f32::{last}` is not supported in shaders; {METHODS}"),
                    )
                })?;
                if call.args.len() != arity {
                    return err(call, "wrong number of arguments");
                }
                let args = args(cx, call.args.iter(), pre, indent)?;
                return Ok(format!("{name}({})", args.join(", ")));
            }
            if let Some((field, constant)) = match last {
                "scene_light_count" => Some(("light_count", "SPEC_LIGHT_COUNT")),
                "scene_shadow_count" => Some(("shadow_count", "SPEC_SHADOW_COUNT")),
                _ => None,
            } {
                // The scene counts the GPU backend specializes pipelines on
                // (`shaders::shader_ops`): bounded by a pipeline constant.
                if call.args.len() != 1 || !call.args.iter().all(is_frame_binding) {
                    return err(
                        call,
                        format!("`{last}` takes the frame binding: `{last}(frame)`"),
                    );
                }
                // With `SPEC_EXACT` (the backend compiled the pipeline
                // for this frame's count) the constant itself, so that the
                // driver sees a loop of fixed length and unrolls it.
                return Ok(format!(
                    "select(min(frame.{field}, {constant}), {constant}, SPEC_EXACT)"
                ));
            }
            if last == "scene_tone_mapping" {
                if call.args.len() != 1 || !call.args.iter().all(is_frame_binding) {
                    return err(
                        call,
                        "`scene_tone_mapping` takes the frame binding: `scene_tone_mapping(frame)`",
                    );
                }
                // The frame's curve, or with `SPEC_EXACT` the constant the
                // pipeline was compiled for: the other curves fold away.
                return Ok("select(frame.tone_mapping, SPEC_TONE_MAPPING, SPEC_EXACT)".to_string());
            }
            if last == "scene_has_light_kind" {
                if call.args.len() != 2 || !is_frame_binding(&call.args[0]) {
                    return err(
                        call,
                        "`scene_has_light_kind` takes the frame binding and a kind: `scene_has_light_kind(frame, LIGHT_SPOT)`",
                    );
                }
                let kind = expr(cx, &call.args[1], pre, indent)?;
                // WGSL's shift takes the amount modulo 32; Rust's
                // `checked_shr` gives 0 past 31: the same for kinds < 32.
                // The constant's bit first, so that a kind the pipeline
                // was not compiled for folds to `false` before the driver
                // sees it; with `SPEC_EXACT` the frame's mask is the
                // constant and is not read. `kind` is a constant in
                // practice: evaluating it twice costs nothing.
                return Ok(format!(
                    "((((SPEC_LIGHT_KINDS >> ({kind})) & 1u) != 0u) && \
                     (SPEC_EXACT || (((frame.light_kinds >> ({kind})) & 1u) != 0u)))"
                ));
            }
            if last == "lerp" && segs.len() <= 2 {
                // typed-math's lerp, a + (b - a) · t, in the same order.
                if call.args.len() != 3 {
                    return err(call, "lerp takes (a, b, t)");
                }
                let a = args(cx, call.args.iter(), pre, indent)?;
                return Ok(format!("({0} + ({1} - {0}) * {2})", a[0], a[1], a[2]));
            }
            if path.segments.iter().any(|s| !s.arguments.is_none()) {
                return err(path, "generic functions are not supported in shaders");
            }
            // A shader function: bindings passed on are module-scope in WGSL.
            let mut kept = Vec::new();
            for a in &call.args {
                if let Expr::Path(ap) = a
                    && let Some(id) = ap.path.get_ident()
                    && cx.binding(&id.to_string()).is_some()
                {
                    continue;
                }
                kept.push(expr(cx, a, pre, indent)?);
            }
            Ok(format!("{}({})", ident(last), kept.join(", ")))
        }
        Expr::MethodCall(m) => method(cx, m, pre, indent),
        Expr::Struct(s) => {
            if s.rest.is_some() {
                return err(s, "`..base` is not supported in shader struct literals");
            }
            let name = s
                .path
                .segments
                .last()
                .map(|l| l.ident.to_string())
                .expect("non-empty path");
            cx.note_struct(&name);
            let temp = cx.fresh();
            let mut fields = Vec::new();
            for f in &s.fields {
                let member = match &f.member {
                    syn::Member::Named(n) => ident(&n.to_string()),
                    syn::Member::Unnamed(_) => return err(f, "tuple structs are not supported"),
                };
                let value = expr(cx, &f.expr, pre, indent)?;
                fields.push((member, value));
            }
            pad(pre, indent);
            let _ = writeln!(pre, "var {temp}: {name};");
            for (member, value) in fields {
                pad(pre, indent);
                let _ = writeln!(pre, "{temp}.{member} = {value};");
            }
            Ok(temp)
        }
        Expr::Tuple(t) => {
            if !cx.vertex || t.elems.len() != 2 {
                return err(
                    t,
                    "tuples are only supported as the `(clip, varyings)` result of a vertex stage",
                );
            }
            let a = args(cx, t.elems.iter(), pre, indent)?;
            Ok(format!("VertexResult({}, {})", a[0], a[1]))
        }
        Expr::If(i) => {
            // `if c { a } else { b }` between two plain values: `select`.
            let simple = |b: &syn::Block| match b.stmts.as_slice() {
                [Stmt::Expr(e, None)] => Some(e.clone()),
                _ => None,
            };
            let then = simple(&i.then_branch);
            let other = match &i.else_branch {
                Some((_, e)) => match &**e {
                    Expr::Block(b) => simple(&b.block),
                    other => Some(other.clone()),
                },
                None => None,
            };
            let (Some(then), Some(other)) = (then, other) else {
                return err(
                    i,
                    "an `if` used as a value must be `if c { a } else { b }` with plain values; \
                     otherwise assign to a `let mut` in an if statement",
                );
            };
            let c = expr(cx, &i.cond, pre, indent)?;
            let a = expr(cx, &then, pre, indent)?;
            let b = expr(cx, &other, pre, indent)?;
            Ok(format!("select({b}, {a}, {c})"))
        }
        Expr::Reference(r) => err(
            r,
            "references are not supported in shader expressions (bindings are passed by name)",
        ),
        Expr::Match(m) => err(
            m.match_token,
            format!("`match` is not supported in shaders; use `if`/`else`. {EXPRESSIONS}"),
        ),
        Expr::Closure(c) => err(
            c.or1_token,
            format!("closures are not supported in shaders. {EXPRESSIONS}"),
        ),
        Expr::Macro(m) => err(
            m,
            format!("macros are not supported in shader expressions. {EXPRESSIONS}"),
        ),
        Expr::Loop(l) => err(
            l.loop_token,
            "`loop` is not supported in shaders; use `for i in a..b` or `while`",
        ),
        other => err(
            other,
            format!("this expression is not supported in shaders; {EXPRESSIONS}"),
        ),
    }
}

fn args<'a>(
    cx: &mut FnContext,
    list: impl Iterator<Item = &'a Expr>,
    pre: &mut String,
    indent: usize,
) -> syn::Result<Vec<String>> {
    list.map(|a| expr(cx, a, pre, indent)).collect()
}

fn method(
    cx: &mut FnContext,
    m: &syn::ExprMethodCall,
    pre: &mut String,
    indent: usize,
) -> syn::Result<String> {
    let name = m.method.to_string();
    if m.turbofish.is_some() {
        return err(m, "turbofish method calls are not supported in shaders");
    }
    // `.sample(uv)` on a texture binding.
    if name == "sample"
        && let Expr::Path(p) = &*m.receiver
        && let Some(id) = p.path.get_ident()
        && let Some(b) = cx.binding(&id.to_string()).cloned()
        && b.texture
    {
        if m.args.len() != 1 {
            return err(
                m,
                "`.sample(uv)` takes the texture coordinates (a direction for a cube map)",
            );
        }
        let uv = expr(cx, &m.args[0], pre, indent)?;
        let t = &b.name;
        return Ok(format!("textureSample({t}, {t}_sampler, {uv})"));
    }
    // `.compare(layer, uv, reference)` on the shadow maps: 2×2 PCF by the
    // comparison sampler (the `Level` form is allowed in non-uniform
    // control flow).
    if name == "compare"
        && let Expr::Path(p) = &*m.receiver
        && let Some(id) = p.path.get_ident()
        && let Some(b) = cx.binding(&id.to_string()).cloned()
        && b.shadow
    {
        if m.args.len() != 3 {
            return err(
                m,
                "`.compare(layer, uv, reference)` takes a map index, texture coordinates and a reference depth",
            );
        }
        let a = args(cx, m.args.iter(), pre, indent)?;
        return Ok(format!(
            "textureSampleCompareLevel({}, shadow_sampler, {}, {}, {})",
            b.name, a[1], a[0], a[2]
        ));
    }
    let recv = expr(cx, &m.receiver, pre, indent)?;
    let a = args(cx, m.args.iter(), pre, indent)?;
    let want = |n: usize| -> syn::Result<()> {
        if a.len() == n {
            Ok(())
        } else {
            err(m, format!("`.{name}` takes {n} argument(s) in shaders"))
        }
    };
    if let Some((builtin, arity)) = method_builtin(&name) {
        want(arity - 1)?;
        let mut all = vec![recv];
        all.extend(a);
        return Ok(format!("{builtin}({})", all.join(", ")));
    }
    let text = match name.as_str() {
        "length_squared" => {
            want(0)?;
            format!("dot({recv}, {recv})")
        }
        "distance_squared" => {
            want(1)?;
            format!("dot(({recv} - {0}), ({recv} - {0}))", a[0])
        }
        "fract" => {
            // Rust's fract keeps the sign (x - trunc(x)); WGSL's is x - floor(x).
            want(0)?;
            format!("({recv} - trunc({recv}))")
        }
        "recip" => {
            want(0)?;
            format!("(1.0 / {recv})")
        }
        "mul_elements" => {
            want(1)?;
            format!("({recv} * {})", a[0])
        }
        "to_vec" | "to_normal" => {
            want(0)?;
            recv
        }
        "truncate" => {
            want(0)?;
            format!("{recv}.xy")
        }
        "without_alpha" => {
            want(0)?;
            format!("{recv}.rgb")
        }
        "with_alpha" => {
            want(1)?;
            // `.rgb` of a vec3 is itself: one form for `Color<LinearRgb>` and
            // `Color<LinearRgba>` receivers.
            format!("vec4<f32>(({recv}).rgb, {})", a[0])
        }
        "r" | "g" | "b" | "a" | "x" | "y" | "z" | "w" => {
            want(0)?;
            format!("{recv}.{name}")
        }
        "transform_point" => {
            want(1)?;
            format!("({recv} * vec4<f32>({}, 1.0)).xyz", a[0])
        }
        "transform_vector" => {
            want(1)?;
            format!("({recv} * vec4<f32>({}, 0.0)).xyz", a[0])
        }
        "project" => {
            want(1)?;
            format!("({recv} * vec4<f32>({}, 1.0))", a[0])
        }
        _ => {
            return err(
                &m.method,
                format!("method `{name}` is not supported in shaders; {METHODS}"),
            );
        }
    };
    Ok(text)
}

/// The WGSL parameter list entry of a value parameter.
pub fn value_param(pat: &Pat, ty: &syn::Type, cx: &mut FnContext) -> syn::Result<String> {
    let name = match pat {
        Pat::Ident(p) if p.by_ref.is_none() && p.subpat.is_none() => p.ident.to_string(),
        _ => return err(pat, "shader parameters are plain names"),
    };
    if reference_target(ty).is_some() {
        unreachable!("references are bindings");
    }
    let w = wgsl_type(ty)?;
    if let crate::types::WgslTy::Struct(s) = &w {
        cx.note_struct(s);
    }
    Ok(format!("{}: {}", ident(&name), w.text()))
}

/// Whether `a` names the frame binding (`frame` or `&frame`), the argument
/// of the scene-value calls of `shader_ops` (`scene_light_count(frame)`).
fn is_frame_binding(a: &Expr) -> bool {
    let frame = |e: &Expr| matches!(e, Expr::Path(p) if p.path.is_ident("frame"));
    frame(a) || matches!(a, Expr::Reference(r) if frame(&r.expr))
}
