//! Which fields of its varyings a fragment stage reads, found in its body:
//! the GPU's inter-stage interface then carries those alone.

use proc_macro2::{Delimiter, TokenStream, TokenTree};

/// The fields of `var` that `body` reads as `var.field`, or `None` when
/// `var` is used in any other way (passed whole, destructured, a method
/// called on it): then every field counts as read. Over-approximates, never
/// under: a field named here may still be unused, one left out never is.
pub fn fields_read(body: TokenStream, var: &str) -> Option<Vec<String>> {
    let mut fields = Vec::new();
    walk(body, var, &mut fields).then_some(fields)
}

/// Adds the fields `tokens` reads to `fields`; false on a whole use.
fn walk(tokens: TokenStream, var: &str, fields: &mut Vec<String>) -> bool {
    let tokens: Vec<TokenTree> = tokens.into_iter().collect();
    let is_dot =
        |t: Option<&TokenTree>| matches!(t, Some(TokenTree::Punct(p)) if p.as_char() == '.');
    for (i, t) in tokens.iter().enumerate() {
        match t {
            TokenTree::Group(g) if !walk(g.stream(), var, fields) => return false,
            TokenTree::Ident(id) if id == var => {
                // `x.var` is a field of something else, not the variable.
                if i > 0 && is_dot(tokens.get(i - 1)) {
                    continue;
                }
                let field = match (tokens.get(i + 1), tokens.get(i + 2), tokens.get(i + 3)) {
                    (dot, Some(TokenTree::Ident(field)), next)
                        if is_dot(dot)
                            && !matches!(next, Some(TokenTree::Group(g)) if g.delimiter() == Delimiter::Parenthesis) =>
                    {
                        field.to_string()
                    }
                    _ => return false,
                };
                if !fields.contains(&field) {
                    fields.push(field);
                }
            }
            _ => {}
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::fields_read;
    use quote::quote;

    #[test]
    fn field_reads_are_found() {
        let body = quote!({
            let n = v.normal.to_vec();
            let c = f(v.color, x.v);
            n * c
        });
        assert_eq!(
            fields_read(body, "v"),
            Some(vec!["normal".to_string(), "color".to_string()])
        );
    }

    #[test]
    fn other_uses_read_everything() {
        assert_eq!(fields_read(quote!({ helper(v) }), "v"), None);
        assert_eq!(fields_read(quote!({ v.method() }), "v"), None);
        assert_eq!(
            fields_read(
                quote!({
                    let S { a, .. } = v;
                    a
                }),
                "v"
            ),
            None
        );
        assert_eq!(fields_read(quote!({ v.0 }), "v"), None);
    }

    #[test]
    fn an_unused_variable_reads_nothing() {
        assert_eq!(fields_read(quote!({ 1.0 }), "v"), Some(Vec::new()));
    }
}
