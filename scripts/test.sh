#!/usr/bin/env bash
# The project's whole test suite: the command the README names and CI runs.
# Installs what is missing on a fresh machine (Mesa's Vulkan driver for the
# GPU tests, Xvfb and xwd (x11-apps) for the viewer test), then runs
# formatting, lints, every test in the workspace with every feature (CPU and
# GPU backends, the viewer), and the no_std build of typed-math.
#
# GPU tests never skip silently: without a Vulkan adapter they fail with
# instructions. Set TYPED3D_SKIP_GPU_TESTS=1 to skip them explicitly.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s\n' "$*"; }

step "system packages (mesa-vulkan-drivers, xvfb, x11-apps, libxkbcommon-x11-0)"
missing=()
# libxkbcommon-x11-0: winit loads it to open the viewer's X11 window.
for pkg in mesa-vulkan-drivers xvfb x11-apps libxkbcommon-x11-0; do
    dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
    if [ "${TYPED3D_SKIP_GPU_TESTS:-0}" = 1 ]; then
        echo "missing ${missing[*]}, not installing: TYPED3D_SKIP_GPU_TESTS=1"
    elif command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
    elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
        sudo -n apt-get update -qq
        sudo -n DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
    else
        echo "cannot install ${missing[*]}: install them, or set TYPED3D_SKIP_GPU_TESTS=1" >&2
        exit 1
    fi
else
    echo "all present"
fi
# Mesa's device-select layer complains without a runtime dir; it is noise.
export NODEVICE_SELECT=1
# Property tests use a fixed seed so that a run is reproducible; set
# PROPTEST_RNG_SEED to explore other inputs (failures are saved to
# tests/*.proptest-regressions and replayed on every run).
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261213}"

step "toolchain"
cargo --version
if ! cargo fmt --version >/dev/null 2>&1 || ! cargo clippy --version >/dev/null 2>&1; then
    rustup component add rustfmt clippy
fi

step "cargo fmt --check"
cargo fmt --all --check

step "cargo clippy (all targets, all features, warnings are errors)"
cargo clippy --workspace --all-targets --all-features -- -D warnings

step "cargo test --workspace --all-features"
cargo test --workspace --all-features

step "cargo doc (warnings are errors: broken links, missing docs)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --all-features

step "typed-math without std (libm float functions)"
cargo build -p typed-math --no-default-features --features libm

step "all checks passed"
