//! The `wide` submodule of a `#![wide]` shader module: the same functions
//! on eight fragments at once (see `shaders::wide` for the principles).
//!
//! Translated mode (`#![wide]`) rewrites each function body: operators and
//! comparisons become the `shaders::wide` functions (uniform between
//! uniform operands, wide when either is wide), `if` statements on a
//! condition run their body when any lane takes it and blend each
//! assignment under the condition, `if` expressions become `select`, and
//! `let mut` locals, call arguments, struct fields and results are
//! widened; associated functions of other types (constructors such as
//! `Point2::new(u, v)`) and methods of bindings (`texture.sample(uv)`) run
//! once per lane. Per-lane mode (`#![wide(per_lane)]`) wraps each scalar
//! function in a loop over the lanes: any scalar code, at scalar speed.

use proc_macro2::TokenStream as Tokens;
use quote::{format_ident, quote, quote_spanned};
use syn::spanned::Spanned;
use syn::{BinOp, Block, Expr, FnArg, Item, ItemFn, Lit, Pat, ReturnType, Stmt, Type, UseTree};

/// How a module's wide form is made.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Each body translated to lanes.
    Translated,
    /// Each scalar function called once per lane.
    PerLane,
}

fn err<T>(span: impl Spanned, msg: &str) -> syn::Result<T> {
    Err(syn::Error::new(
        span.span(),
        format!("{msg} (in a `#![wide]` shader module)"),
    ))
}

fn path_string(p: &syn::Path) -> String {
    p.segments
        .iter()
        .map(|s| s.ident.to_string())
        .collect::<Vec<_>>()
        .join("::")
}

/// The struct of a `varyings!` declaration, if `m` is one.
pub fn varyings_struct(m: &syn::ItemMacro) -> Option<syn::ItemStruct> {
    let last = m.mac.path.segments.last()?;
    (last.ident == "varyings")
        .then(|| syn::parse2(m.mac.tokens.clone()).ok())
        .flatten()
}

/// Whether `f` is left scalar in the wide module: vertex stages (their
/// input is one vertex) and functions returning tuples.
fn stays_scalar(f: &ItemFn) -> bool {
    f.attrs.iter().any(|a| a.path().is_ident("vertex"))
        || matches!(&f.sig.output, ReturnType::Type(_, t) if matches!(**t, Type::Tuple(_)))
        || uniform_signature(f)
}

/// Whether `f` takes only bindings and integers or `bool`s and returns an
/// integer or `bool`: the same for every lane, so wide code calls the
/// scalar function itself (a mask would be a `bool` widened for nothing).
fn uniform_signature(f: &ItemFn) -> bool {
    let uniform = |t: &Type| {
        matches!(t, Type::Path(p) if p.qself.is_none()
            && p.path.get_ident().is_some_and(|i| ["u32", "i32", "usize", "bool"].contains(&i.to_string().as_str())))
    };
    let params = f.sig.inputs.iter().all(|a| match a {
        FnArg::Typed(pt) => matches!(*pt.ty, Type::Reference(_)) || uniform(&pt.ty),
        FnArg::Receiver(_) => false,
    });
    params && matches!(&f.sig.output, ReturnType::Type(_, t) if uniform(t))
}

/// The `pub mod wide { .. }` of a module with these items.
pub fn module(mode: Mode, items: &[Item], uses: &[syn::Path]) -> syn::Result<Tokens> {
    let uses: Vec<String> = uses.iter().map(path_string).collect();
    let mut imports = Vec::new();
    let mut imported_names = Vec::new();
    let mut structs = Vec::new();
    let mut fns = Vec::new();
    let mut local_fns: Vec<String> = Vec::new();
    let mut struct_names: Vec<String> = Vec::new();
    for item in items {
        match item {
            Item::Fn(f) if !stays_scalar(f) => local_fns.push(f.sig.ident.to_string()),
            Item::Struct(s) => struct_names.push(s.ident.to_string()),
            Item::Macro(m) => {
                if let Some(s) = varyings_struct(m) {
                    struct_names.push(s.ident.to_string());
                }
            }
            _ => {}
        }
    }
    // Imports first, so that every function knows the wide names
    // whatever the order of the items.
    for item in items {
        let Item::Use(u) = item else { continue };
        let mut flat = Vec::new();
        flatten(&u.tree, &mut Vec::new(), &mut flat);
        for (prefix, leaf) in flat {
            if !uses.contains(&prefix.join("::")) {
                continue;
            }
            let mut segs: Vec<syn::Ident> = Vec::new();
            for (i, s) in prefix.iter().enumerate() {
                match (i, s.as_str()) {
                    (0, "super") => {
                        segs.push(format_ident!("super"));
                        segs.push(format_ident!("super"));
                    }
                    (0, "self") => segs.push(format_ident!("super")),
                    _ => segs.push(format_ident!("{}", s)),
                }
            }
            match leaf {
                Leaf::Name(n) => {
                    imported_names.push(n.to_string());
                    imports.push(quote!(use #(#segs::)*wide::#n;));
                }
                Leaf::Rename(n, r) => {
                    imported_names.push(r.to_string());
                    imports.push(quote!(use #(#segs::)*wide::#n as #r;));
                }
                Leaf::Glob => imports.push(quote!(use #(#segs::)*wide::*;)),
            }
        }
    }
    let wide_fns: Vec<String> = local_fns.iter().chain(&imported_names).cloned().collect();
    let wide_structs: Vec<String> = struct_names
        .iter()
        .chain(
            imported_names
                .iter()
                .filter(|n| n.chars().next().is_some_and(char::is_uppercase)),
        )
        .cloned()
        .collect();
    for item in items {
        match item {
            Item::Struct(s) => structs.push(wide_struct(s, false)?),
            Item::Macro(m) => {
                if let Some(s) = varyings_struct(m) {
                    structs.push(wide_struct(&s, true)?);
                }
            }
            Item::Fn(f) if !stays_scalar(f) => fns.push(match mode {
                Mode::Translated => translated_fn(f, &wide_fns, &wide_structs)?,
                Mode::PerLane => per_lane_fn(f)?,
            }),
            _ => {}
        }
    }
    Ok(quote! {
        /// This module's shader code on eight fragments at once, made by
        /// `shader!` (see [`shaders::wide`](::shaders::wide)); the CPU
        /// backend's fragment batches run it.
        #[allow(
            unused_imports,
            unused_mut,
            unused_variables,
            unused_parens,
            unused_braces,
            clippy::all
        )]
        pub mod wide {
            pub use super::*;
            #(#imports)*
            #(#structs)*
            #(#fns)*
        }
    })
}

enum Leaf {
    Name(syn::Ident),
    Rename(syn::Ident, syn::Ident),
    Glob,
}

fn flatten(tree: &UseTree, prefix: &mut Vec<String>, out: &mut Vec<(Vec<String>, Leaf)>) {
    match tree {
        UseTree::Path(p) => {
            prefix.push(p.ident.to_string());
            flatten(&p.tree, prefix, out);
            prefix.pop();
        }
        UseTree::Name(n) => out.push((prefix.clone(), Leaf::Name(n.ident.clone()))),
        UseTree::Rename(r) => out.push((
            prefix.clone(),
            Leaf::Rename(r.ident.clone(), r.rename.clone()),
        )),
        UseTree::Glob(_) => out.push((prefix.clone(), Leaf::Glob)),
        UseTree::Group(g) => {
            for t in &g.items {
                flatten(t, prefix, out);
            }
        }
    }
}

fn wide_type(ty: &Type) -> Tokens {
    match ty {
        Type::Reference(_) => quote!(#ty),
        _ => quote!(<#ty as ::shaders::wide::ToWide>::Wide),
    }
}

/// The wide struct of `s` with its lane, widening, gathering and blending
/// impls.
fn wide_struct(s: &syn::ItemStruct, varyings: bool) -> syn::Result<Tokens> {
    let syn::Fields::Named(fields) = &s.fields else {
        return err(s, "shader structs have named fields");
    };
    let name = &s.ident;
    let docs = s.attrs.iter().filter(|a| a.path().is_ident("doc"));
    let names: Vec<_> = fields.named.iter().map(|f| f.ident.clone()).collect();
    let decls = fields.named.iter().map(|f| {
        let (fname, fty) = (&f.ident, &f.ty);
        let fdocs = f.attrs.iter().filter(|a| a.path().is_ident("doc"));
        let wty = wide_type(fty);
        quote!(#(#fdocs)* pub #fname: #wty)
    });
    let doc = format!(" The eight-lane form of [`super::{name}`].");
    let from_floats = if varyings {
        let tys = fields.named.iter().map(|f| wide_type(&f.ty));
        quote! {
            impl ::shaders::wide::FromFloats for #name {
                #[inline(always)]
                fn from_floats(floats: &[::shaders::wide::F32x8]) -> Self {
                    #name {
                        #(#names: <#tys as ::shaders::wide::FromFloats>::from_floats(
                            floats.get(::core::mem::offset_of!(super::#name, #names) / 4..).unwrap_or(&[]),
                        )),*
                    }
                }
            }
        }
    } else {
        quote!()
    };
    Ok(quote! {
        #from_floats

        #(#docs)*
        #[doc = ""]
        #[doc = #doc]
        #[derive(Clone, Copy)]
        pub struct #name { #(#decls),* }

        impl ::shaders::wide::ToWide for #name {
            type Wide = Self;
            #[inline(always)]
            fn to_wide(self) -> Self {
                self
            }
        }
        impl ::shaders::wide::ToWide for super::#name {
            type Wide = #name;
            #[inline(always)]
            fn to_wide(self) -> #name {
                #name { #(#names: ::shaders::wide::ToWide::to_wide(self.#names)),* }
            }
        }
        impl ::shaders::wide::Collect for super::#name {
            #[inline(always)]
            fn collect(mut f: impl FnMut(usize) -> Self) -> #name {
                let all: [Self; ::shaders::wide::LANES] = ::core::array::from_fn(|k| f(k));
                #name { #(#names: ::shaders::wide::Collect::collect(|k| all[k % ::shaders::wide::LANES].#names)),* }
            }
        }
        impl ::shaders::wide::Blend<::shaders::wide::Mask> for #name {
            #[inline(always)]
            fn blend(mask: ::shaders::wide::Mask, new: Self, old: Self) -> Self {
                #name { #(#names: ::shaders::wide::Blend::blend(mask, new.#names, old.#names)),* }
            }
        }
        impl ::shaders::wide::Lanes for #name {
            type Item = super::#name;
            #[inline(always)]
            fn lane(&self, k: usize) -> super::#name {
                super::#name { #(#names: ::shaders::wide::Lanes::lane(&self.#names, k)),* }
            }
        }
    })
}

struct Signature {
    tokens: Tokens,
    args: Vec<(syn::Ident, bool)>,
}

/// The wide signature of `f`: references kept, values and the result
/// widened. `args` names each parameter and whether it is a reference.
fn signature(f: &ItemFn) -> syn::Result<Signature> {
    let name = &f.sig.ident;
    let mut params = Vec::new();
    let mut args = Vec::new();
    for arg in &f.sig.inputs {
        let FnArg::Typed(pt) = arg else {
            return err(arg, "shader functions are free functions");
        };
        let Pat::Ident(p) = &*pt.pat else {
            return err(&pt.pat, "shader parameters are plain names");
        };
        let ident = &p.ident;
        let ty = wide_type(&pt.ty);
        params.push(quote!(#ident: #ty));
        args.push((ident.clone(), matches!(*pt.ty, Type::Reference(_))));
    }
    let ret = match &f.sig.output {
        ReturnType::Default => quote!(),
        ReturnType::Type(_, t) => {
            let w = wide_type(t);
            quote!(-> #w)
        }
    };
    let docs = f.attrs.iter().filter(|a| a.path().is_ident("doc"));
    let vis = &f.vis;
    Ok(Signature {
        tokens: quote! {
            #(#docs)*
            #[inline(always)]
            #vis fn #name(#(#params),*) #ret
        },
        args,
    })
}

fn per_lane_fn(f: &ItemFn) -> syn::Result<Tokens> {
    let sig = signature(f)?;
    let name = &f.sig.ident;
    let head = sig.tokens;
    let args = sig.args.iter().map(|(a, by_ref)| {
        if *by_ref {
            quote!(#a)
        } else {
            quote!(::shaders::wide::Lanes::lane(&#a, k))
        }
    });
    let ReturnType::Type(_, ret) = &f.sig.output else {
        return err(&f.sig, "a per-lane shader function returns a value");
    };
    Ok(quote! {
        #head {
            <#ret as ::shaders::wide::Collect>::collect(|k| super::#name(#(#args),*))
        }
    })
}

fn translated_fn(f: &ItemFn, wide_fns: &[String], wide_structs: &[String]) -> syn::Result<Tokens> {
    let sig = signature(f)?;
    let head = sig.tokens.clone();
    let bindings = sig
        .args
        .iter()
        .filter(|(_, by_ref)| *by_ref)
        .map(|(name, _)| name.to_string())
        .collect();
    let mut cx = Cx {
        wide_fns,
        wide_structs,
        bindings,
        next: 0,
    };
    let body = cx.block(&f.block, &Ctx::Top, true)?;
    Ok(quote!(#head { #body }))
}

struct Cx<'a> {
    wide_fns: &'a [String],
    wide_structs: &'a [String],
    /// The function's reference parameters: bindings, the same for every
    /// lane (textures, shadow maps, uniform blocks).
    bindings: Vec<String>,
    next: usize,
}

/// Where a statement runs.
enum Ctx<'a> {
    /// Unconditionally.
    Top,
    /// Under the mask variable: assignments to values declared outside
    /// the masked block are blended.
    Masked(&'a syn::Ident),
    /// Inside an `if` expression's branch: no assignments to outer values.
    Pure,
}

impl Cx<'_> {
    fn fresh(&mut self, what: &str) -> syn::Ident {
        self.next += 1;
        format_ident!("__{}{}", what, self.next)
    }

    fn block(&mut self, b: &Block, ctx: &Ctx, value: bool) -> syn::Result<Tokens> {
        let mut locals = Vec::new();
        let mut out = Vec::new();
        let n = b.stmts.len();
        for (i, stmt) in b.stmts.iter().enumerate() {
            let last = i + 1 == n;
            out.push(self.statement(stmt, ctx, value && last, &mut locals)?);
        }
        Ok(quote!(#(#out)*))
    }

    fn statement(
        &mut self,
        stmt: &Stmt,
        ctx: &Ctx,
        tail: bool,
        locals: &mut Vec<String>,
    ) -> syn::Result<Tokens> {
        match stmt {
            Stmt::Local(local) => {
                let (pat, ty) = match &local.pat {
                    Pat::Type(t) => (&*t.pat, Some(&*t.ty)),
                    p => (p, None),
                };
                let Pat::Ident(p) = pat else {
                    return err(pat, "a `let` binds one name");
                };
                let Some(init) = &local.init else {
                    return err(local, "a `let` needs an initial value");
                };
                locals.push(p.ident.to_string());
                let value = self.expr(&init.expr)?;
                let (mutability, name) = (&p.mutability, &p.ident);
                Ok(match (ty, mutability.is_some()) {
                    (Some(t), _) => {
                        let w = wide_type(t);
                        quote!(let #mutability #name: #w = ::shaders::wide::widen(#value);)
                    }
                    (None, true) => quote!(let mut #name = ::shaders::wide::widen(#value);),
                    (None, false) => quote!(let #name = #value;),
                })
            }
            Stmt::Item(i) => err(i, "items inside shader functions are not supported"),
            Stmt::Macro(m) => err(m, "macros are not supported inside shader functions"),
            Stmt::Expr(e, semi) => {
                let tail = tail && semi.is_none();
                match e {
                    Expr::If(i) if !tail => self.if_statement(i, ctx),
                    Expr::Assign(a) => {
                        let value = self.expr(&a.right)?;
                        self.assign(&a.left, value, ctx, locals)
                    }
                    Expr::Binary(b) if compound(&b.op).is_some() => {
                        let f = compound(&b.op).expect("checked");
                        let (l, r) = (self.expr(&b.left)?, self.expr(&b.right)?);
                        let value = quote!(::shaders::wide::#f(#l, #r));
                        self.assign(&b.left, value, ctx, locals)
                    }
                    Expr::ForLoop(fl) => {
                        let pat = &fl.pat;
                        let range = self.expr(&fl.expr)?;
                        let body = self.block(&fl.body, ctx, false)?;
                        Ok(quote!(for #pat in #range { #body }))
                    }
                    Expr::Block(b) => {
                        let inner = self.block(&b.block, ctx, tail)?;
                        Ok(quote!({ #inner }))
                    }
                    Expr::While(_) | Expr::Loop(_) => {
                        err(e, "loops other than `for` over a range are not supported")
                    }
                    Expr::Break(_) | Expr::Continue(_) | Expr::Return(_) => err(
                        e,
                        "`break`, `continue` and `return` are not supported; end the function with its value",
                    ),
                    _ => {
                        let v = self.expr(e)?;
                        Ok(if tail {
                            quote!(::shaders::wide::widen(#v))
                        } else {
                            quote!(#v;)
                        })
                    }
                }
            }
        }
    }

    fn assign(
        &mut self,
        place: &Expr,
        value: Tokens,
        ctx: &Ctx,
        locals: &[String],
    ) -> syn::Result<Tokens> {
        let root = root_name(place)
            .ok_or_else(|| syn::Error::new(place.span(), "assign to a local or its fields"))?;
        let p = self.expr(place)?;
        let local = locals.contains(&root);
        Ok(match ctx {
            Ctx::Masked(m) if !local => quote! {
                #p = ::shaders::wide::blend(#m, ::shaders::wide::widen(#value), #p);
            },
            Ctx::Pure if !local => {
                return err(
                    place,
                    "an `if` expression's branches cannot assign to outer values",
                );
            }
            _ => quote!(#p = ::shaders::wide::widen(#value);),
        })
    }

    fn if_statement(&mut self, i: &syn::ExprIf, ctx: &Ctx) -> syn::Result<Tokens> {
        if matches!(ctx, Ctx::Pure) {
            return err(
                i,
                "an `if` statement inside an `if` expression is not supported",
            );
        }
        let cond = self.expr(&i.cond)?;
        let (c, m, e) = (self.fresh("c"), self.fresh("m"), self.fresh("e"));
        let under = |x: Tokens| match ctx {
            Ctx::Masked(outer) => quote!(::shaders::wide::and(#outer, #x)),
            _ => x,
        };
        let (take, skip) = (under(quote!(#c)), under(quote!(!#c)));
        let then = self.block(&i.then_branch, &Ctx::Masked(&m), false)?;
        let otherwise = match &i.else_branch {
            None => quote!(),
            Some((_, else_expr)) => {
                let body = match &**else_expr {
                    Expr::Block(b) => self.block(&b.block, &Ctx::Masked(&e), false)?,
                    Expr::If(inner) => self.if_statement(inner, &Ctx::Masked(&e))?,
                    other => return err(other, "an `else` takes a block"),
                };
                quote! {
                    let #e = #skip;
                    if ::shaders::wide::any(#e) { #body }
                }
            }
        };
        Ok(quote! {
            {
                let #c = #cond;
                let #m = #take;
                if ::shaders::wide::any(#m) { #then }
                #otherwise
            }
        })
    }

    fn exprs<'e>(&mut self, es: impl IntoIterator<Item = &'e Expr>) -> syn::Result<Vec<Tokens>> {
        es.into_iter().map(|e| self.expr(e)).collect()
    }

    fn expr(&mut self, e: &Expr) -> syn::Result<Tokens> {
        Ok(match e {
            Expr::Lit(l) => match &l.lit {
                Lit::Float(f) if f.suffix().is_empty() => {
                    let v = syn::LitFloat::new(&format!("{}f32", f.base10_digits()), f.span());
                    quote!(#v)
                }
                _ => quote!(#l),
            },
            Expr::Path(p) => quote!(#p),
            Expr::Paren(p) => {
                let inner = self.expr(&p.expr)?;
                quote!((#inner))
            }
            Expr::Group(g) => self.expr(&g.expr)?,
            Expr::Unary(u) => {
                let (op, inner) = (&u.op, self.expr(&u.expr)?);
                quote!(#op (#inner))
            }
            Expr::Binary(b) => {
                let (l, r) = (self.expr(&b.left)?, self.expr(&b.right)?);
                let span = b.op.span();
                let f = match b.op {
                    BinOp::Add(_) => "add",
                    BinOp::Sub(_) => "sub",
                    BinOp::Mul(_) => "mul",
                    BinOp::Div(_) => "div",
                    BinOp::Lt(_) => "lt",
                    BinOp::Le(_) => "le",
                    BinOp::Gt(_) => "gt",
                    BinOp::Ge(_) => "ge",
                    BinOp::Eq(_) => "eq",
                    BinOp::Ne(_) => "ne",
                    BinOp::And(_) => "and",
                    BinOp::Or(_) => "or",
                    _ if compound(&b.op).is_some() => {
                        return err(b, "compound assignment is a statement");
                    }
                    _ => {
                        // Integer operators (`%`, bit operations) on
                        // uniform values.
                        let op = &b.op;
                        return Ok(quote!((#l #op #r)));
                    }
                };
                let f = format_ident!("{}", f, span = span);
                quote_spanned!(span=> ::shaders::wide::#f(#l, #r))
            }
            Expr::Field(f) => {
                let (base, member) = (self.expr(&f.base)?, &f.member);
                quote!(#base.#member)
            }
            Expr::Index(i) => {
                let (base, index) = (self.expr(&i.expr)?, self.expr(&i.index)?);
                quote!(#base[#index])
            }
            Expr::Cast(c) => {
                let (inner, ty) = (self.expr(&c.expr)?, &c.ty);
                quote!((#inner) as #ty)
            }
            Expr::Call(call) => {
                let args = self.exprs(&call.args)?;
                let func = &call.func;
                let wide = matches!(&*call.func, Expr::Path(p)
                    if p.path.get_ident().is_some_and(|i| self.wide_fns.contains(&i.to_string())));
                let associated = matches!(&*call.func, Expr::Path(p)
                    if p.qself.is_none() && p.path.segments.len() >= 2);
                if wide {
                    quote!(#func(#(::shaders::wide::widen(#args)),*))
                } else if associated && !args.is_empty() {
                    // A constructor such as `Point2::new(u, v)` or
                    // `Color::<LinearRgb>::new(r, g, b)`: run on each lane
                    // (the arguments evaluated once, uniform ones repeated).
                    let names: Vec<_> = (0..args.len())
                        .map(|i| format_ident!("__arg{}", i))
                        .collect();
                    quote!({
                        let (#(#names,)*) = (#(#args,)*);
                        ::shaders::wide::Collect::collect(|__k| {
                            #func(#(::shaders::wide::Lanes::lane(&#names, __k)),*)
                        })
                    })
                } else {
                    quote!(#func(#(#args),*))
                }
            }
            Expr::MethodCall(m) => {
                let recv = self.expr(&m.receiver)?;
                let args = self.exprs(&m.args)?;
                let (method, turbofish) = (&m.method, &m.turbofish);
                let on_binding = matches!(&*m.receiver, Expr::Path(p)
                    if p.path.get_ident().is_some_and(|i| self.bindings.contains(&i.to_string())));
                if on_binding && !args.is_empty() {
                    // A lookup in a binding (`texture.sample(uv)`,
                    // `shadow_maps.compare(..)`): the scalar lookup on each
                    // lane, the arguments evaluated once.
                    let names: Vec<_> = (0..args.len())
                        .map(|i| format_ident!("__arg{}", i))
                        .collect();
                    quote!({
                        let (#(#names,)*) = (#(#args,)*);
                        ::shaders::wide::Collect::collect(|__k| {
                            #recv.#method #turbofish (#(::shaders::wide::Lanes::lane(&#names, __k)),*)
                        })
                    })
                } else {
                    quote!(#recv.#method #turbofish (#(#args),*))
                }
            }
            Expr::Struct(s) => {
                let wide = s
                    .path
                    .segments
                    .last()
                    .is_some_and(|seg| self.wide_structs.contains(&seg.ident.to_string()));
                let path = &s.path;
                let mut fields = Vec::new();
                for fv in &s.fields {
                    let member = &fv.member;
                    let v = self.expr(&fv.expr)?;
                    fields.push(if wide {
                        quote!(#member: ::shaders::wide::widen(#v))
                    } else {
                        quote!(#member: #v)
                    });
                }
                if s.rest.is_some() {
                    return err(s, "struct update syntax is not supported");
                }
                quote!(#path { #(#fields),* })
            }
            Expr::Tuple(t) => {
                let elems = self.exprs(&t.elems)?;
                quote!((#(#elems,)*))
            }
            Expr::Array(a) => {
                let elems = self.exprs(&a.elems)?;
                quote!([#(#elems),*])
            }
            Expr::Block(b) => {
                let inner = self.block(&b.block, &Ctx::Pure, true)?;
                quote!({ #inner })
            }
            Expr::If(i) => self.if_expr(i)?,
            Expr::Range(r) => {
                let start = r.start.as_deref().map(|s| self.expr(s)).transpose()?;
                let end = r.end.as_deref().map(|s| self.expr(s)).transpose()?;
                let limits = &r.limits;
                quote!(#start #limits #end)
            }
            other => return err(other, "this expression is not supported"),
        })
    }

    fn if_expr(&mut self, i: &syn::ExprIf) -> syn::Result<Tokens> {
        let cond = self.expr(&i.cond)?;
        let then = self.block(&i.then_branch, &Ctx::Pure, true)?;
        let Some((_, otherwise)) = &i.else_branch else {
            return err(i, "an `if` used as a value needs an `else`");
        };
        let otherwise = match &**otherwise {
            Expr::Block(b) => self.block(&b.block, &Ctx::Pure, true)?,
            Expr::If(inner) => self.if_expr(inner)?,
            other => return err(other, "an `else` takes a block"),
        };
        Ok(quote! {
            ::shaders::wide::select(#cond, || { #then }, || { #otherwise })
        })
    }
}

fn compound(op: &BinOp) -> Option<syn::Ident> {
    let name = match op {
        BinOp::AddAssign(_) => "add",
        BinOp::SubAssign(_) => "sub",
        BinOp::MulAssign(_) => "mul",
        BinOp::DivAssign(_) => "div",
        _ => return None,
    };
    Some(format_ident!("{}", name))
}

/// The variable an assignment's place starts from (`a` of `a.b[i].c`).
fn root_name(e: &Expr) -> Option<String> {
    match e {
        Expr::Path(p) => p.path.get_ident().map(|i| i.to_string()),
        Expr::Field(f) => root_name(&f.base),
        Expr::Index(i) => root_name(&i.expr),
        Expr::Paren(p) => root_name(&p.expr),
        _ => None,
    }
}
