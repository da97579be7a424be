// Node benchmark of the built wasm package (www/pkg, from `make build`): how long one
// `solve` takes, cold and warm-started the way the page drags a load (each frame passes the
// previous frame's result), on the cases of tools/bench-js-scipy/cases.mjs, and the exact single-flexure
// elastica cases of tools/bench-js-scipy/elastica-cases.json (compared with SciPy by tools/bench-js-scipy/table.mjs),
// the page's load sweep on the finger preset (25 λ × 5 models), a 100-step `loadPath`, and the
// slowest single call of all of these.
// Run by `make bench`, or: node tools/bench-js-scipy/node-bench.mjs [--json FILE]
//
// Environment: BENCH_SECONDS (time budget per case, default 0.5).
import fs from 'node:fs';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { runSolveCases, runElasticaCases, runSweep, runLoadPath } from './cases.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '..', '..');
const pkgDir = path.join(root, 'www', 'pkg');
const { initSync, solve, loadPath, version } = await import(pathToFileURL(path.join(pkgDir, 'flexlab.js')).href);
initSync({ module: fs.readFileSync(path.join(pkgDir, 'flexlab_bg.wasm')) });

const budgetMs = 1000 * Number(process.env.BENCH_SECONDS ?? 0.5);
const jsonArg = process.argv.indexOf('--json');
const jsonOut = jsonArg >= 0 ? process.argv[jsonArg + 1] : null;
const now = () => performance.now();

const rows = runSolveCases(solve, budgetMs, now);
const spec = JSON.parse(fs.readFileSync(path.join(here, 'elastica-cases.json'), 'utf8'));
const elastica = runElasticaCases(solve, spec, budgetMs, now);

let sweep;
try {
  sweep = runSweep(solve, budgetMs, now);
} catch (e) {
  sweep = { error: String(e?.message ?? e) };
}
let path100;
try {
  path100 = runLoadPath(loadPath, budgetMs, now);
} catch (e) {
  path100 = { error: String(e?.message ?? e) };
}
// the slowest single call over every timed call above
const timedRows = [...rows, ...elastica].filter((r) => !r.error);
const slow = timedRows.flatMap((r) => [['cold', r.cold], ['warm', r.warm]].map(([k, m]) => ({ what: `solve ${r.case} (${k})`, ms: m.max_us / 1000 })));
if (!path100.error) slow.push({ what: `loadPath ${path100.case}`, ms: path100.max_ms });
const slowest = slow.reduce((a, b) => (b.ms > a.ms ? b : a), { what: '', ms: 0 });

const fmt = (x) => (x === undefined ? '-' : x < 100 ? x.toFixed(1) : x.toFixed(0));
console.log(`flexlab ${version()} node ${process.version}  (budget ${budgetMs} ms per case)`);
console.log(
  ['case'.padEnd(22), 'status'.padEnd(14), 'iters', 'cold med µs', 'cold p90', 'warm med µs', 'warm p90'].join('  '),
);
for (const r of [...rows, ...elastica]) {
  if (r.error) {
    console.log(`${r.case.padEnd(22)}  error: ${r.error}`);
    continue;
  }
  console.log(
    [
      r.case.padEnd(22),
      String(r.status).padEnd(14),
      String(r.iterations ?? '-').padStart(5),
      fmt(r.cold.median_us).padStart(11),
      fmt(r.cold.p90_us).padStart(8),
      fmt(r.warm.median_us).padStart(11),
      fmt(r.warm.p90_us).padStart(8),
    ].join('  '),
  );
}
if (sweep.error) console.log(`sweep: error ${sweep.error}`);
else console.log(`page load sweep, finger preset, ${sweep.points} λ × ${sweep.models.length} models: median ${sweep.median_ms.toFixed(1)} ms over ${sweep.runs} sweeps (${Object.entries(sweep.perModel_ms).map(([m, t]) => `${m} ${t.toFixed(1)}`).join(', ')} ms), ${sweep.failed_points} failed points`);
if (path100.error) console.log(`loadPath: error ${path100.error}`);
else console.log(`loadPath ${path100.case}: ${path100.points} points (${path100.method}), median ${path100.median_ms.toFixed(3)} ms over ${path100.calls} calls`);
console.log(`slowest single call of this bench: ${slowest.ms.toFixed(2)} ms (${slowest.what})`);
if (jsonOut) {
  fs.mkdirSync(path.dirname(path.resolve(jsonOut)), { recursive: true });
  fs.writeFileSync(jsonOut, JSON.stringify({ version: version(), node: process.version, rows, elastica, sweep, loadPath: path100, slowest }, null, 2));
  console.log(`wrote ${jsonOut}`);
}
// A case that errors is reported above; fail only when nothing at all could be measured.
if ([...rows, ...elastica].every((r) => r.error)) process.exit(1);
