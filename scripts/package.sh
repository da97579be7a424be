#!/usr/bin/env bash
# Build the npm package "flexlab" from the wasm-pack output in www/pkg (make build):
#   target/npm/flexlab/        the package directory (package.json, glue, wasm, .d.ts, README)
#   target/npm/flexlab-<version>.tgz   `npm pack` of it (npm install ./flexlab-<version>.tgz)
# The package's "node" entry (node.js) loads the wasm next to it with initSync, so Node users
# import and call; bundlers and browsers get the web glue (default export init).
# shellcheck source=scripts/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$FLEXLAB_ROOT" || exit 1

for f in www/pkg/flexlab.js www/pkg/flexlab_bg.wasm www/pkg/flexlab.d.ts; do
  [ -s "$f" ] || die "$f not found: run make build first"
done
version="$(awk -F'"' '/^\[package\]/ { p = 1 } p && /^version *=/ { print $2; exit }' Cargo.toml)"
[ -n "$version" ] || die "no version in Cargo.toml"

out=target/npm/flexlab
rm -rf "$out"
mkdir -p "$out"
cp www/pkg/flexlab.js www/pkg/flexlab_bg.wasm www/pkg/flexlab.d.ts npm/node.js npm/README.md "$out/"
# wasm-bindgen's inline JS snippets (imported by flexlab.js)
[ -d www/pkg/snippets ] && cp -r www/pkg/snippets "$out/"
[ -f LICENSE ] && cp LICENSE "$out/"
# package.json: the version and description from Cargo.toml
node - "$version" "$out/package.json" <<'JS'
const [version, dest] = process.argv.slice(2);
const fs = require('node:fs');
const pkg = {
  name: 'flexlab',
  version,
  description: 'Large-deflection planar flexures (exact elastica, smooth curvature model, constant curvature, pseudo-rigid-body, many-element) in WebAssembly, for Node and bundlers',
  license: 'MIT OR Apache-2.0',
  type: 'module',
  main: './node.js',
  types: './flexlab.d.ts',
  exports: {
    '.': {
      types: './flexlab.d.ts',
      node: './node.js',
      default: './flexlab.js',
    },
    './web': { types: './flexlab.d.ts', default: './flexlab.js' },
    './flexlab_bg.wasm': './flexlab_bg.wasm',
    './package.json': './package.json',
  },
  files: ['flexlab.js', 'flexlab.d.ts', 'flexlab_bg.wasm', 'node.js', 'README.md', 'snippets'],
  sideEffects: ['./node.js'],
  engines: { node: '>=18' },
  keywords: ['flexure', 'elastica', 'compliant mechanism', 'wasm'],
};
fs.writeFileSync(dest, JSON.stringify(pkg, null, 2) + '\n');
JS
rm -f target/npm/flexlab-*.tgz
(cd "$out" && npm pack --silent --pack-destination .. >/dev/null)
tgz="target/npm/flexlab-$version.tgz"
[ -s "$tgz" ] || die "npm pack did not produce $tgz"
echo "package: $out/ and $tgz ($(wc -c <"$tgz") bytes)"
