//! Shader mistakes that must not compile, and a user shader that must.
//!
//! Each `ui/*.rs` file is one mistake inside a `shader!` module; its
//! `.stderr` snapshot is the message a user sees. Regenerate with
//! `TRYBUILD=overwrite cargo test -p shaders --test shader_ui` and review
//! every diff: the wording is part of the crate's interface.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
    t.pass("tests/ui_pass/*.rs");
}
