// Native vs Node (wasm) side by side: reads the JSON written by `cargo bench --bench solve`
// (BENCH_JSON) and by `node bench/node-bench.mjs --json`, prints each case with the ratio
// wasm / native, measured in the same `make bench` run.
import fs from 'node:fs';

const [nativePath, nodePath] = process.argv.slice(2);
const native = JSON.parse(fs.readFileSync(nativePath, 'utf8')).rows;
const node = JSON.parse(fs.readFileSync(nodePath, 'utf8')).rows;
const fmt = (x) => (x === undefined ? '-' : x < 100 ? x.toFixed(1) : x.toFixed(0));
console.log('\nnative vs Node (wasm), median µs per solve (ratio = wasm / native)');
console.log(['case'.padEnd(20), 'native cold', 'wasm cold', 'ratio', 'native warm', 'wasm warm', 'ratio'].join('  '));
for (const n of native) {
  const w = node.find((r) => r.case === n.case);
  if (!w || w.error) {
    console.log(`${n.case.padEnd(20)}  (no wasm figure: ${w ? w.error : 'missing'})`);
    continue;
  }
  const rc = w.cold.median_us / n.cold.median_us;
  const rw = w.warm.median_us / n.warm.median_us;
  console.log([
    n.case.padEnd(20),
    fmt(n.cold.median_us).padStart(11), fmt(w.cold.median_us).padStart(9), rc.toFixed(2).padStart(5),
    fmt(n.warm.median_us).padStart(11), fmt(w.warm.median_us).padStart(9), rw.toFixed(2).padStart(5),
  ].join('  '));
}
