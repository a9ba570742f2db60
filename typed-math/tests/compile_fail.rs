//! Geometry bugs that must not compile, and the idioms that must.
//!
//! Each `ui/*.rs` file demonstrates one class of geometric error; its
//! `.stderr` snapshot is the message a user sees. Regenerate the snapshots
//! with `TRYBUILD=overwrite cargo test -p typed-math --test compile_fail`
//! and review every diff: the wording is part of the crate's interface.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
    t.pass("tests/ui_pass/*.rs");
    #[cfg(feature = "mint")]
    t.compile_fail("tests/ui_mint/*.rs");
}
