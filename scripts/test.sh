#!/usr/bin/env bash
# The project's whole test suite: the command the README names and CI runs.
# Installs what is missing on a fresh machine, then runs formatting, lints,
# every test in the workspace, and the no_std build of typed-math.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s\n' "$*"; }

step "toolchain"
cargo --version
if ! cargo fmt --version >/dev/null 2>&1 || ! cargo clippy --version >/dev/null 2>&1; then
    rustup component add rustfmt clippy
fi

step "cargo fmt --check"
cargo fmt --all --check

step "cargo clippy (all targets, warnings are errors)"
cargo clippy --workspace --all-targets --all-features -- -D warnings

step "cargo test --workspace"
cargo test --workspace --all-features

step "typed-math without std (libm float functions)"
cargo build -p typed-math --no-default-features --features libm

step "all checks passed"
