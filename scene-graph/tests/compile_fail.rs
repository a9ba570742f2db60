//! Hierarchy mistakes that must not compile. Each `ui/*.rs` file shows one;
//! its `.stderr` snapshot is the message a user sees. Regenerate with
//! `TRYBUILD=overwrite cargo test -p scene-graph --test compile_fail` and
//! review every diff: the wording is part of the crate's interface.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
