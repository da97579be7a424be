// The wasm size row of `make bench`: the shipped module's raw and gzip size (www/pkg/flexlab_bg.wasm)
// and each feature's cost, from the function names of the module before wasm-bindgen and wasm-opt
// (cargo's target/**/wasm32-unknown-unknown/release/flexlab.wasm, which keeps its name section).
// Each function's code size is attributed to the feature its (demangled) path names — a layer of
// the crate (flexlab::models::elastica, flexlab::mechanism::graph, …) or a dependency (nalgebra,
// serde, wasm-bindgen, std) — and the shares are scaled to the shipped gzip size. Generic code is
// charged to the crate that defines it (a nalgebra solve monomorphised for the chain counts as
// nalgebra); the data segment (constants, strings) is its own row.
// Usage: node tools/bench-js-scipy/wasm-size.mjs [OUT.json] (default target/bench/wasm-size.json).
// Writes {"raw", "gzip", "source", "features": [{"name", "bytes", "share"}]} and prints a table.
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const out = path.resolve(process.argv[2] ?? path.join(root, 'target', 'bench', 'wasm-size.json'));
const shipped = path.join(root, 'www', 'pkg', 'flexlab_bg.wasm');

/** The newest cargo-built flexlab.wasm under target/ (the pkg build's own target dir). */
function unbound() {
  const found = [];
  const walk = (dir, depth) => {
    if (depth > 4) return;
    let entries;
    try {
      entries = fs.readdirSync(dir, { withFileTypes: true });
    } catch {
      return;
    }
    for (const e of entries) {
      const p = path.join(dir, e.name);
      if (e.isDirectory()) walk(p, depth + 1);
      else if (e.name === 'flexlab.wasm' && p.includes(`wasm32-unknown-unknown${path.sep}release`)) found.push(p);
    }
  };
  walk(path.join(root, 'target'), 0);
  return found.sort((a, b) => fs.statSync(b).mtimeMs - fs.statSync(a).mtimeMs)[0];
}

/** Sections of a wasm module, and its function names (the "name" custom section). */
function parse(buf) {
  let p = 8;
  const leb = () => {
    let r = 0;
    let s = 0;
    let x;
    do {
      x = buf[p++];
      r += (x & 0x7f) * 2 ** s;
      s += 7;
    } while (x & 0x80);
    return r;
  };
  const str = () => {
    const n = leb();
    const s = buf.subarray(p, p + n).toString('utf8');
    p += n;
    return s;
  };
  let imports = 0;
  const bodies = [];
  const names = new Map();
  let data = 0;
  let other = 0;
  while (p < buf.length) {
    const id = buf[p++];
    const size = leb();
    const end = p + size;
    if (id === 2) {
      // Function imports come first in the function index space.
      let n = leb();
      while (n--) {
        str();
        str();
        const kind = buf[p++];
        if (kind === 0) {
          leb();
          imports++;
        } else if (kind === 1) {
          p++;
          const f = buf[p++];
          leb();
          if (f & 1) leb();
        } else if (kind === 2) {
          const f = buf[p++];
          leb();
          if (f & 1) leb();
        } else {
          p += 2;
        }
      }
    } else if (id === 10) {
      let n = leb();
      while (n--) {
        const len = leb();
        bodies.push(len);
        p += len;
      }
    } else if (id === 11) {
      data += size;
    } else if (id === 0) {
      const name = str();
      if (name === 'name') {
        while (p < end) {
          const sub = buf[p++];
          const len = leb();
          const subEnd = p + len;
          if (sub === 1) {
            let n = leb();
            while (n--) {
              const idx = leb();
              names.set(idx, str());
            }
          }
          p = subEnd;
        }
      }
      // Other custom sections (wasm-bindgen's, producers) do not ship.
    } else {
      other += size;
    }
    p = end;
  }
  return { imports, bodies, names, data, other };
}

/** A Rust symbol's path, enough to name its crate and modules: legacy (`_ZN…E`) symbols are
 * demangled; for v0 (`_R…`) symbols the first crate root and the identifiers that follow it
 * (for a trait impl, the implementing type's path); other names pass through. */
function demangle(s) {
  const legacy = /^_?_ZN(.*)E$/.exec(s);
  if (legacy) {
    const parts = [];
    let rest = legacy[1];
    for (let d; (d = /^(\d+)/.exec(rest)); ) {
      const n = Number(d[1]);
      parts.push(rest.slice(d[1].length, d[1].length + n));
      rest = rest.slice(d[1].length + n);
    }
    if (parts.length && /^h[0-9a-f]{16}$/.test(parts[parts.length - 1])) parts.pop();
    return parts.join('::').replace(/\$LT\$/g, '<').replace(/\$GT\$/g, '>');
  }
  if (!s.startsWith('_R')) return s;
  const root = /C(?:s[0-9A-Za-z]*_)?(?=\d)/.exec(s);
  if (!root) return s;
  const parts = [];
  let p = root.index + root[0].length;
  for (;;) {
    const d = /^(?:s[0-9A-Za-z]*_)?(\d+)(_?)/.exec(s.slice(p));
    if (!d) break;
    const n = Number(d[1]);
    p += d[0].length;
    parts.push(s.slice(p, p + n));
    p += n;
  }
  return parts.join('::');
}

// The features, most specific first: a function's path (for a trait impl `<T as Trait>::f`, the
// type's path) picks the first pattern it starts with.
const FEATURES = [
  ['elastica (exact: shooting, closed forms, multiple shooting, collocation)', /^flexlab::models::elastica|^flexlab::math::(bvp|elliptic|ode)/],
  ['discretised models (SCM, CC, PRB, PRB-3R, FEM)', /^flexlab::models/],
  ['numerics (jets, Newton, quadrature)', /^flexlab::math/],
  ['flexure basics', /^flexlab::flexure/],
  ['chains (serial, tendon)', /^flexlab::mechanism::chain/],
  ['mechanism graphs', /^flexlab::mechanism::graph/],
  ['exact systems, masses', /^flexlab::mechanism/],
  ['analyses (paths, equilibria, modes)', /^flexlab::analysis/],
  ['paper-002 rig', /^flexlab::rig/],
  ['scenario format (validation, dispatch)', /^flexlab::scenario/],
  ['bindings', /^flexlab::bindings|^flexlab::error|^__wbg|^__wbindgen|^wasm_bindgen|^js_sys|^web_sys/],
  ['nalgebra (linear algebra)', /^nalgebra|^simba|^matrixmultiply|^num_/],
  ['serde (JSON ⇄ JS)', /^serde/],
  ['Rust std (alloc, fmt, float formatting)', /^(core|alloc|std|compiler_builtins|dlmalloc|memchr|hashbrown)|^(memcpy|memmove|memset|memcmp|__)/],
];

function feature(name) {
  const d = demangle(name);
  for (const [label, re] of FEATURES) if (re.test(d)) return label;
  return 'other';
}

function main() {
  if (!fs.existsSync(shipped)) throw new Error(`${shipped} missing: run make build`);
  const buf = fs.readFileSync(shipped);
  const raw = buf.length;
  const gzip = zlib.gzipSync(buf, { level: 9 }).length;
  const source = unbound();
  const result = { raw, gzip, source: source ? path.relative(root, source) : null, features: [] };
  if (source) {
    const m = parse(fs.readFileSync(source));
    const by = new Map();
    m.bodies.forEach((len, i) => {
      const name = m.names.get(m.imports + i) ?? `func${m.imports + i}`;
      // wasm-bindgen's type descriptors run once at build time and do not ship.
      if (/__wbindgen_describe|WasmDescribe|describe_closure/.test(name)) return;
      const f = feature(name);
      by.set(f, (by.get(f) ?? 0) + len);
    });
    by.set('data (constants, strings)', m.data);
    const total = [...by.values()].reduce((a, b) => a + b, 0);
    result.features = [...by.entries()]
      .map(([name, bytes]) => ({ name, bytes, share: bytes / total }))
      .sort((a, b) => b.bytes - a.bytes);
  }
  fs.mkdirSync(path.dirname(out), { recursive: true });
  fs.writeFileSync(out, JSON.stringify(result, null, 2) + '\n');
  console.log(`wasm: ${(raw / 1024).toFixed(0)} KB raw, ${(gzip / 1024).toFixed(0)} KB gzip (target 200 KB gzip)`);
  if (!source) console.log('(no cargo-built flexlab.wasm under target/: no per-feature split)');
  for (const f of result.features) {
    const est = (f.share * gzip) / 1024;
    console.log(`  ${f.name.padEnd(76)} ${(f.share * 100).toFixed(1).padStart(5)} %  ≈ ${est.toFixed(0).padStart(4)} KB gzip`);
  }
}

main();
