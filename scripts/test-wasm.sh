#!/usr/bin/env bash
# Run the crate's tests compiled to wasm32-unknown-unknown under Node, with
# wasm-bindgen-test-runner as the cargo runner. Library and tests/ only: doctests and
# benches are native-only. Extra arguments go to cargo test.
# shellcheck source=scripts/lib.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$FLEXLAB_ROOT" || exit 1

flexlab_wasm_env
command -v wasm-bindgen-test-runner >/dev/null 2>&1 \
  || die "wasm-bindgen-test-runner not found; run scripts/setup.sh"
command -v node >/dev/null 2>&1 || die "node not found; run scripts/setup.sh"

export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner
echo "test-wasm: toolchain $WASM_MODE ($(rustc --version)), runner $(wasm-bindgen-test-runner --version), node $(node --version)"
# One binary for tests/ (tests/wasm.rs includes every file that runs here): each test binary
# costs a full link and a wasm-bindgen pass.
exec cargo test --target wasm32-unknown-unknown "${WASM_CARGO_ARGS[@]}" --lib --test wasm "$@"
