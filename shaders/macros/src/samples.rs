//! Whether a fragment stage's texture lookups take their coordinates
//! straight from its varyings, once per invocation: then the CPU backend
//! takes their derivatives from the quad's interpolated varyings instead of
//! running the stage three more times per quad to record them (the
//! `derivatives` module of `shaders`). Both give the same values: the
//! recorded coordinate of such a call is the varyings field itself.

use syn::visit::Visit;
use syn::{Expr, Member};

/// The texture slots and varyings fields of the `.sample(var.field)` calls
/// of `body`, in evaluation order, when those calls are the only uses of
/// the texture bindings `textures` and each runs exactly once per
/// invocation; `None` otherwise. "Exactly once" is conservative: no call
/// under a branch, a `match` arm, a loop, a closure or the right side of
/// `&&`/`||`, and no `return`, `?` or labelled `break` anywhere (after
/// which a later call might not run); no binding or `var` shadowed by a
/// `let`; no binding named inside a macro.
pub fn direct_samples(
    body: &syn::Block,
    var: &str,
    textures: &[String],
) -> Option<Vec<(usize, String)>> {
    let mut finder = Finder {
        var,
        textures,
        depth: 0,
        calls: Vec::new(),
        ok: true,
    };
    finder.visit_block(body);
    finder.ok.then_some(finder.calls)
}

struct Finder<'a> {
    var: &'a str,
    textures: &'a [String],
    /// How many conditional or repeated constructs enclose the visit.
    depth: usize,
    calls: Vec<(usize, String)>,
    ok: bool,
}

impl Finder<'_> {
    fn texture_slot(&self, e: &Expr) -> Option<usize> {
        match e {
            Expr::Path(p) => {
                let id = p.path.get_ident()?.to_string();
                self.textures.iter().position(|t| *t == id)
            }
            _ => None,
        }
    }

    /// The field of `var.field`.
    fn varyings_field(&self, e: &Expr) -> Option<String> {
        match e {
            Expr::Field(f) => match (&*f.base, &f.member) {
                (Expr::Path(p), Member::Named(field))
                    if p.path.get_ident().is_some_and(|i| i == self.var) =>
                {
                    Some(field.to_string())
                }
                _ => None,
            },
            _ => None,
        }
    }

    fn nested(&mut self, visit: impl FnOnce(&mut Self)) {
        self.depth += 1;
        visit(self);
        self.depth -= 1;
    }
}

impl<'ast> Visit<'ast> for Finder<'_> {
    fn visit_expr_method_call(&mut self, m: &'ast syn::ExprMethodCall) {
        if let Some(slot) = self.texture_slot(&m.receiver) {
            let field = (m.method == "sample" && m.args.len() == 1 && self.depth == 0)
                .then(|| self.varyings_field(&m.args[0]))
                .flatten();
            match field {
                Some(field) => self.calls.push((slot, field)),
                None => self.ok = false,
            }
            return;
        }
        syn::visit::visit_expr_method_call(self, m);
    }
    fn visit_expr_path(&mut self, p: &'ast syn::ExprPath) {
        // A binding used other than as `binding.sample(var.field)`.
        if self.texture_slot(&Expr::Path(p.clone())).is_some() {
            self.ok = false;
        }
        syn::visit::visit_expr_path(self, p);
    }
    fn visit_expr_if(&mut self, e: &'ast syn::ExprIf) {
        self.visit_expr(&e.cond);
        self.nested(|s| {
            s.visit_block(&e.then_branch);
            if let Some((_, other)) = &e.else_branch {
                s.visit_expr(other);
            }
        });
    }
    fn visit_expr_match(&mut self, e: &'ast syn::ExprMatch) {
        self.visit_expr(&e.expr);
        self.nested(|s| {
            for arm in &e.arms {
                s.visit_arm(arm);
            }
        });
    }
    fn visit_expr_binary(&mut self, e: &'ast syn::ExprBinary) {
        self.visit_expr(&e.left);
        if matches!(e.op, syn::BinOp::And(_) | syn::BinOp::Or(_)) {
            self.nested(|s| s.visit_expr(&e.right));
        } else {
            self.visit_expr(&e.right);
        }
    }
    fn visit_expr_while(&mut self, e: &'ast syn::ExprWhile) {
        self.nested(|s| syn::visit::visit_expr_while(s, e));
    }
    fn visit_expr_for_loop(&mut self, e: &'ast syn::ExprForLoop) {
        self.nested(|s| syn::visit::visit_expr_for_loop(s, e));
    }
    fn visit_expr_loop(&mut self, e: &'ast syn::ExprLoop) {
        self.nested(|s| syn::visit::visit_expr_loop(s, e));
    }
    fn visit_expr_closure(&mut self, e: &'ast syn::ExprClosure) {
        self.nested(|s| syn::visit::visit_expr_closure(s, e));
    }
    fn visit_expr_return(&mut self, _: &'ast syn::ExprReturn) {
        self.ok = false;
    }
    fn visit_expr_try(&mut self, _: &'ast syn::ExprTry) {
        self.ok = false;
    }
    fn visit_expr_break(&mut self, e: &'ast syn::ExprBreak) {
        if self.depth == 0 {
            // Out of a labelled block: what follows may not run.
            self.ok = false;
        }
        syn::visit::visit_expr_break(self, e);
    }
    fn visit_local(&mut self, l: &'ast syn::Local) {
        if l.init.as_ref().is_some_and(|i| i.diverge.is_some()) {
            // `let … else`: the else diverges.
            self.ok = false;
        }
        syn::visit::visit_local(self, l);
    }
    fn visit_pat_ident(&mut self, p: &'ast syn::PatIdent) {
        let name = p.ident.to_string();
        if name == self.var || self.textures.contains(&name) {
            self.ok = false;
        }
        syn::visit::visit_pat_ident(self, p);
    }
    fn visit_macro(&mut self, m: &'ast syn::Macro) {
        if names_any(m.tokens.clone(), self.textures) {
            self.ok = false;
        }
    }
}

/// Whether `tokens` name any of `names` (a macro's tokens are not parsed).
fn names_any(tokens: proc_macro2::TokenStream, names: &[String]) -> bool {
    tokens.into_iter().any(|t| match t {
        proc_macro2::TokenTree::Ident(i) => names.contains(&i.to_string()),
        proc_macro2::TokenTree::Group(g) => names_any(g.stream(), names),
        _ => false,
    })
}

#[cfg(test)]
mod tests {
    use super::direct_samples;

    fn calls(body: proc_macro2::TokenStream) -> Option<Vec<(usize, String)>> {
        let block: syn::Block = syn::parse2(body).expect("a block");
        direct_samples(&block, "v", &["albedo".to_string(), "detail".to_string()])
    }

    fn found(list: &[(usize, &str)]) -> Option<Vec<(usize, String)>> {
        Some(list.iter().map(|(s, f)| (*s, f.to_string())).collect())
    }

    #[test]
    fn top_level_samples_of_varyings_fields_are_found_in_order() {
        let body = quote::quote!({
            let a = albedo.sample(v.uv) * detail.sample(v.uv2);
            let n = v.normal;
            a * albedo.sample(v.uv2) + n.x
        });
        assert_eq!(calls(body), found(&[(0, "uv"), (1, "uv2"), (0, "uv2")]));
        assert_eq!(calls(quote::quote!({ 1.0 })), found(&[]));
    }

    #[test]
    fn anything_that_may_skip_or_repeat_a_sample_is_refused() {
        for body in [
            quote::quote!({ if c { albedo.sample(v.uv) } else { x } }),
            quote::quote!({
                let c = m && albedo.sample(v.uv).r > 0.5;
                c
            }),
            quote::quote!({
                for i in 0..2 {
                    albedo.sample(v.uv);
                }
            }),
            quote::quote!({
                let f = || albedo.sample(v.uv);
                f()
            }),
            quote::quote!({
                match k {
                    _ => albedo.sample(v.uv),
                }
            }),
            quote::quote!({
                if c {
                    return x;
                }
                albedo.sample(v.uv)
            }),
            quote::quote!({
                let Some(y) = o else { return x };
                albedo.sample(v.uv)
            }),
            // Not a varyings field, or not `sample`, or the binding passed.
            quote::quote!({ albedo.sample(v.uv * 2.0) }),
            quote::quote!({ albedo.sample(w.uv) }),
            quote::quote!({ albedo.sample_grad(v.uv, a, b) }),
            quote::quote!({ helper(albedo, v.uv) }),
            quote::quote!({
                let v = other;
                albedo.sample(v.uv)
            }),
            quote::quote!({ dbg!(albedo.sample(v.uv)) }),
        ] {
            assert_eq!(calls(body.clone()), None, "{body}");
        }
    }
}
