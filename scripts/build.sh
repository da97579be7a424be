#!/usr/bin/env bash
# Build the wasm package into www/pkg/ (www/pkg/flexlab.js + www/pkg/flexlab_bg.wasm)
# with wasm-pack --target web. Run scripts/setup.sh first (make build does).
# shellcheck source=scripts/lib.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$FLEXLAB_ROOT" || exit 1

flexlab_wasm_env
command -v wasm-pack >/dev/null 2>&1 || die "wasm-pack not found; run scripts/setup.sh"

echo "build: wasm-pack (toolchain: $WASM_MODE, $(rustc --version))"
wasm-pack build "${WASM_PACK_MODE[@]}" --release --target web \
  --out-dir www/pkg --out-name flexlab . "${WASM_CARGO_ARGS[@]}"

for f in www/pkg/flexlab.js www/pkg/flexlab_bg.wasm; do
  [ -s "$f" ] || die "build did not produce $f"
done
echo "build: www/pkg/flexlab.js, www/pkg/flexlab_bg.wasm ($(wc -c <www/pkg/flexlab_bg.wasm) bytes)"
