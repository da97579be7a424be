// Node benchmark of the built wasm package (www/pkg, from `make build`): how long one
// `solve` takes, cold and warm-started the way the page drags a load (each frame passes the
// previous frame's result). Run by `make bench`, or: node bench/node-bench.mjs [--json FILE]
//
// Environment: BENCH_SECONDS (time budget per case, default 0.5).
import fs from 'node:fs';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const pkgDir = path.join(root, 'www', 'pkg');
const { initSync, solve, version } = await import(pathToFileURL(path.join(pkgDir, 'flexlab.js')).href);
initSync({ module: fs.readFileSync(path.join(pkgDir, 'flexlab_bg.wasm')) });

const budgetMs = 1000 * Number(process.env.BENCH_SECONDS ?? 0.5);
const jsonArg = process.argv.indexOf('--json');
const jsonOut = jsonArg >= 0 ? process.argv[jsonArg + 1] : null;

function scenario(model, fy, extra = {}) {
  return {
    model,
    segments: [{ flexure: { length: 1.0, ei: 1.0 } }],
    loads: [{ segment: 0, at: [0, 0], force: [0.0, fy], moment: 0.0 }],
    probes: [{ segment: 0, at: [0, 0] }],
    ...extra,
  };
}

const cases = [
  { name: 'exact, fy=1', model: 'exact', fy: 1 },
  { name: 'exact, fy=5', model: 'exact', fy: 5 },
  { name: 'scm modes=3, fy=1', model: 'scm', fy: 1, extra: { options: { modes: 3 } } },
  { name: 'scm modes=12, fy=5', model: 'scm', fy: 5, extra: { options: { modes: 12 } } },
  { name: 'cc, fy=1', model: 'cc', fy: 1 },
];

/** Runs fn repeatedly for the time budget (after a short warm-up); per-call stats in µs. */
function measure(fn) {
  for (let i = 0; i < 3; i++) fn(i);
  const times = [];
  const start = performance.now();
  let i = 0;
  while (performance.now() - start < budgetMs || times.length < 5) {
    const t = performance.now();
    fn(i++);
    times.push(1000 * (performance.now() - t));
  }
  times.sort((a, b) => a - b);
  const q = (p) => times[Math.min(times.length - 1, Math.floor(p * times.length))];
  return { calls: times.length, median_us: q(0.5), p90_us: q(0.9), min_us: times[0] };
}

function finger(model, pad) {
  return {
    model, options: { modes: 3, elements: 16 },
    segments: [{ flexure: { length: 1, ei: 1 } }, { rigid: { length: 3 } }, { flexure: { length: 1, ei: 1 } }, { rigid: { length: 2.5 } }],
    loads: [{ segment: 3, at: [-1.25, 0.3], force: [0, pad], moment: 0 }],
    tendon: { tension: 1.5, route: [{ segment: -1, at: [-0.2, 0.3] }, { segment: 1, at: [-2.9, 0.3] }, { segment: 1, at: [-0.1, 0.3] }, { segment: 3, at: [-2.4, 0.3] }] },
    probes: [{ segment: 1, at: [-1.5, 0.3] }, { segment: 3, at: [-1.25, 0.3] }],
  };
}

const rows = [];
for (const c of cases) {
  const row = { case: c.name };
  try {
    const s = scenario(c.model, c.fy, c.extra);
    const first = solve(s);
    row.status = first.status;
    row.iterations = first.iterations;
    row.cold = measure(() => solve(s));
    // Page-like drag: the load moves a little each frame, warm-started from the last result.
    const frames = 60;
    let prev = solve(scenario(c.model, 0.9 * c.fy, c.extra));
    row.warm = measure((i) => {
      const fy = c.fy * (0.9 + (0.1 * (i % frames)) / frames);
      prev = solve(scenario(c.model, fy, c.extra), prev);
    });
  } catch (e) {
    row.error = String(e && e.message ? e.message : e);
  }
  rows.push(row);
}

for (const model of ['exact', 'scm', 'cc', 'prb', 'fem']) {
  const row = { case: `finger ${model}` };
  try {
    const s = finger(model, -0.05);
    const first = solve(s);
    row.status = first.status;
    row.iterations = first.iterations;
    row.cold = measure(() => solve(s));
    let prev = first;
    row.warm = measure((i) => {
      prev = solve(finger(model, -0.05 * (0.9 + (0.1 * (i % 60)) / 60)), prev);
    });
  } catch (e) {
    row.error = String(e && e.message ? e.message : e);
  }
  rows.push(row);
}

const fmt = (x) => (x === undefined ? '-' : x < 100 ? x.toFixed(1) : x.toFixed(0));
console.log(`flexlab ${version()} node ${process.version}  (budget ${budgetMs} ms per case)`);
console.log(
  ['case'.padEnd(20), 'status'.padEnd(14), 'iters', 'cold med µs', 'cold p90', 'warm med µs', 'warm p90'].join('  '),
);
for (const r of rows) {
  if (r.error) {
    console.log(`${r.case.padEnd(20)}  error: ${r.error}`);
    continue;
  }
  console.log(
    [
      r.case.padEnd(20),
      String(r.status).padEnd(14),
      String(r.iterations ?? '-').padStart(5),
      fmt(r.cold.median_us).padStart(11),
      fmt(r.cold.p90_us).padStart(8),
      fmt(r.warm.median_us).padStart(11),
      fmt(r.warm.p90_us).padStart(8),
    ].join('  '),
  );
}
if (jsonOut) {
  fs.mkdirSync(path.dirname(path.resolve(jsonOut)), { recursive: true });
  fs.writeFileSync(jsonOut, JSON.stringify({ version: version(), node: process.version, rows }, null, 2));
  console.log(`wrote ${jsonOut}`);
}
// A case that errors is reported above (e.g. a model not implemented yet); fail only when
// nothing at all could be measured.
if (rows.every((r) => r.error)) process.exit(1);
