// The table of `make bench`: merges what the parts wrote into target/bench/ (native.json from
// benches/solve.rs, bvp.json from benches/bvp.rs, scipy.json from tools/bench-js-scipy/scipy.sh, node.json
// from tools/bench-js-scipy/node-bench.mjs, browser.json from tools/bench-js-scipy/browser-bench.mjs, scaling.json
// from benches/scaling.rs, hostile.json from tests/node/hostile.test.mjs, wasm-size.json from
// tools/bench-js-scipy/wasm-size.mjs, durations.tsv from the Makefile) with the issue-15 targets
// beside the figures (the earlier issue-6 ones after them), prints it (Markdown) and writes
// target/bench/table.md.
// A part that failed or did not run shows as "not available" with its reason.
// Usage: node tools/bench-js-scipy/table.mjs [DIR] (default target/bench).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const dir = path.resolve(process.argv[2] ?? path.join(root, 'target', 'bench'));
const read = (name) => {
  try {
    return JSON.parse(fs.readFileSync(path.join(dir, name), 'utf8'));
  } catch (e) {
    return { error: e.code === 'ENOENT' ? `${name} not written (that part failed or did not run)` : `${name}: ${e.message}` };
  }
};
const native = read('native.json');
const node = read('node.json');
const bvp = read('bvp.json');
const scipy = read('scipy.json');
const browser = read('browser.json');
const scaling = read('scaling.json');
const hostile = read('hostile.json');
const wasmSize = read('wasm-size.json');
const durations = (() => {
  try {
    return fs.readFileSync(path.join(dir, 'durations.tsv'), 'utf8').trim().split('\n').map((l) => l.split('\t'));
  } catch {
    return [];
  }
})();
const chromiumSolve = browser.error ? browser : browser.solve ?? { error: 'no solve part' };
const drag = browser.error ? browser : browser.drag ?? { error: 'no drag part' };
const startup = browser.error ? browser : browser.startup ?? { error: 'no startup part' };

// ---------------------------------------------------------------- formatting

const num = (x, d = 3) => {
  if (x === null || x === undefined || !Number.isFinite(x)) return '–';
  const a = Math.abs(x);
  if (a >= 1000) return x.toFixed(0);
  if (a >= 100) return x.toFixed(0);
  if (a >= 10) return x.toFixed(1);
  return x.toPrecision(d).replace(/\.?0+$/, (m) => (m.includes('.') ? '' : m));
};
const us = (x) => (x === undefined ? '–' : x < 10 ? x.toFixed(1) : x.toFixed(0));
const ms = (x) => (x === undefined || x === null ? '–' : x < 10 ? x.toFixed(2) : x.toFixed(1));
const sci = (x) => (x === null || x === undefined || !Number.isFinite(x) ? '–' : x === 0 ? '0' : x.toExponential(1).replace('e-', 'e−'));
const ratio = (x) => (Number.isFinite(x) ? `${x < 10 ? x.toFixed(2) : x.toFixed(0)}×` : '–');
const kb = (b) => `${(b / 1024).toFixed(0)} KB`;

/** "met, 3.2× headroom" / "not met, 1.4× over" for an upper bound (lower = ok). */
function atMost(value, target) {
  if (!Number.isFinite(value)) return 'not measured';
  const r = value / target;
  return value <= target ? `**met**, ${headroom(1 / r)}` : `**not met**, ${r.toFixed(r < 10 ? 2 : 0)}× over`;
}
/** For a lower bound (higher = ok). */
function atLeast(value, target) {
  if (!Number.isFinite(value)) return 'not measured';
  const r = value / target;
  return value >= target ? `**met**, ${headroom(r)}` : `**not met**, ${(1 / r).toFixed(1 / r < 10 ? 2 : 0)}× short`;
}
const headroom = (r) => (r === Infinity ? 'no cost' : `${r < 10 ? r.toFixed(2) : r.toFixed(0)}× headroom`);

const table = (head, rows) =>
  [`| ${head.join(' | ')} |`, `|${head.map(() => '---').join('|')}|`, ...rows.map((r) => `| ${r.join(' | ')} |`)].join('\n');
const na = (part, obj) => `${part}: not available (${obj.error ?? obj.reason ?? 'no data'})`;

const errOf = (t, ref) => (t && ref ? Math.max(Math.abs(t.x - ref.x), Math.abs(t.y - ref.y), Math.abs(t.angle - ref.angle)) : null);
const byCase = (rows, name) => (rows ?? []).find((r) => r.case === name && !r.error);
const median = (xs) => {
  const s = xs.filter(Number.isFinite).sort((a, b) => a - b);
  return s.length ? s[Math.floor(s.length / 2)] : NaN;
};

// ---------------------------------------------------------------- machine

const cpu = (() => {
  try {
    return /model name\s*:\s*(.*)/.exec(fs.readFileSync('/proc/cpuinfo', 'utf8'))?.[1] ?? os.cpus()[0]?.model;
  } catch {
    return os.cpus()[0]?.model ?? 'unknown CPU';
  }
})();
const cores = os.availableParallelism?.() ?? os.cpus().length;
const date = new Date().toISOString().slice(0, 10);
const versions = [
  `node ${process.version}`,
  browser.browser ? `Chromium ${browser.browser}` : null,
  scipy.available ? `SciPy ${scipy.scipy}, NumPy ${scipy.numpy}, Python ${scipy.python}` : null,
].filter(Boolean).join(', ');
const out = [];
const load = os.loadavg()[0];
out.push(
  `Measured ${date} on ${cpu}, ${cores} cores (${os.arch()}, load average ${load.toFixed(1)} at the end); ${versions}. Figures are medians; ratios are from this one run, side by side.` +
    (load > 0.5 * cores ? ' **Absolute times are from a loaded machine** (other jobs shared the cores during the run): compare ratios, and read absolute figures as upper bounds.' : ''),
);
if (durations.length) out.push(`\nParts' durations: ${durations.map(([n, t]) => `${n} ${t} s`).join(', ')}.`);
out.push('');

// ---------------------------------------------------------------- summary rows

const summary = [];
const elasticaSpec = JSON.parse(fs.readFileSync(path.join(root, 'tools', 'bench-js-scipy', 'elastica-cases.json'), 'utf8'));
const refs = {};
for (const r of scipy.rows ?? []) if (r.reference) refs[r.name] = r.reference;
// without the mpmath reference: errors against Flexlab's native exact solve
const refFor = (name) => refs[name] ?? byCase(native.elastica, name)?.tip ?? null;
const refKind = Object.keys(refs).length ? 'first-integral quadrature (mpmath, 30 digits)' : "Flexlab's native exact solve";

// 0. issue 15
const summary15 = [];
const exactRows = [...['exact, fy=1', 'exact, fy=5'].map((n) => ({ n: byCase(native.rows, n), w: byCase(node.rows, n), name: n })), ...elasticaSpec.cases.map((c) => ({ n: byCase(native.elastica, c.name), w: byCase(node.elastica, c.name), name: c.name }))].filter((r) => r.n);
{
  const d = byCase(native.rows, 'exact, fy=1');
  summary15.push([
    'Exact single flexure, warm (a drag: tip force (0, 0.9…1.0), previous passed), native',
    d ? `${us(d.warm.median_us)} µs (p90 ${us(d.warm.p90_us)})` : na('native', native),
    '≈ 3 µs',
    d ? atMost(d.warm.median_us, 3) : 'not measured',
  ]);
  const rs = exactRows.filter((r) => r.w).flatMap((r) => ['cold', 'warm'].map((k) => ({ name: `${r.name}, ${k}`, x: r.w[k].median_us / r.n[k].median_us })));
  const worst = rs.reduce((a, b) => (b.x > a.x ? b : a), rs[0]);
  summary15.push([
    `Exact single flexure: Node / native, ${exactRows.length} cases cold and warm`,
    worst ? `median ${ratio(median(rs.map((r) => r.x)))}; worst ${ratio(worst.x)} (${worst.name})` : na('Node', node),
    '≤ 1.3×',
    worst ? atMost(worst.x, 1.3) : 'not measured',
  ]);
  const cw = exactRows
    .filter((r) => r.name !== 'axial post-buckled')
    .map((r) => ({ name: r.name, x: r.n.cold.median_us / r.n.warm.median_us }));
  const w2 = cw.reduce((a, b) => (b.x > a.x ? b : a), cw[0]);
  summary15.push([
    `Exact single flexure: cold / warm time, native, ${cw.length} cases (not the axial post-buckled one: past a bifurcation)`,
    w2 ? `median ${ratio(median(cw.map((r) => r.x)))}; worst ${ratio(w2.x)} (${w2.name})` : na('native', native),
    '≤ 2×',
    w2 ? atMost(w2.x, 2) : 'not measured',
  ]);
}

// 1. exact vs SciPy
const ex = [];
for (const c of elasticaSpec.cases) {
  const n = byCase(node.elastica, c.name);
  const s = (scipy.rows ?? []).find((r) => r.name === c.name && r.cold);
  ex.push({
    name: c.name,
    node: n,
    scipy: s,
    flexErr: n ? Math.max(errOf(n.tip, refFor(c.name)) ?? NaN, errOf(n.warm_tip, refFor(c.name)) ?? NaN) : null,
    nativeCold: s && byCase(native.elastica, c.name) ? (1000 * s.cold.median_ms) / byCase(native.elastica, c.name).cold.median_us : NaN,
    nativeWarm: s && byCase(native.elastica, c.name) ? (1000 * s.warm.median_ms) / byCase(native.elastica, c.name).warm.median_us : NaN,
    cold: n && s ? (1000 * s.cold.median_ms) / n.cold.median_us : NaN,
    warm: n && s ? (1000 * s.warm.median_ms) / n.warm.median_us : NaN,
  });
}
if (!scipy.available) {
  summary.push(['Exact solve vs SciPy solve_bvp (Node wasm)', `SciPy: not available (${scipy.reason ?? scipy.error})`, '≥ 1000× faster', 'not measured']);
} else if (node.error) {
  summary.push(['Exact solve vs SciPy solve_bvp (Node wasm)', na('Node', node), '≥ 1000× faster', 'not measured']);
} else {
  for (const kind of ['cold', 'warm']) {
    const rs = ex.filter((e) => Number.isFinite(e[kind]));
    const worst = rs.reduce((a, e) => (e[kind] < a[kind] ? e : a), rs[0]);
    const best = rs.reduce((a, e) => (e[kind] > a[kind] ? e : a), rs[0]);
    summary.push([
      `Exact solve, ${kind}${kind === 'warm' ? ' (previous = 0.99 × load)' : ''}: SciPy time / Flexlab time, ${rs.length} cases (Node wasm)`,
      worst ? `${ratio(worst[kind])} (worst, ${worst.name}) … ${ratio(best[kind])}; median ${ratio(median(rs.map((e) => e[kind])))}` : '–',
      '≥ 1000×',
      worst ? atLeast(worst[kind], 1000) : 'not measured',
    ]);
  }
  {
    const nc = ex.map((e) => e.nativeCold).filter(Number.isFinite);
    const nw = ex.map((e) => e.nativeWarm).filter(Number.isFinite);
    const tols = [...new Set(ex.filter((e) => e.scipy).map((e) => sci(e.scipy.tol)))].join(', ');
    summary15.push([
      `Exact single flexure vs SciPy solve_bvp at matched accuracy (SciPy at the largest tol reaching ${sci(elasticaSpec.target_error)}: ${tols}), SciPy time / Flexlab native time, ${nc.length} cases`,
      nc.length
        ? `cold median ${ratio(median(nc))} (${ratio(Math.min(...nc))} … ${ratio(Math.max(...nc))}); warm median ${ratio(median(nw))}; against Node: cold median ${ratio(median(ex.map((e) => e.cold)))}, warm ${ratio(median(ex.map((e) => e.warm)))}`
        : 'not measured',
      '> 1000× (was 418× median cold, Node)',
      nc.length ? atLeast(median(nc), 1000) : 'not measured',
    ]);
  }
  const fe = Math.max(...ex.map((e) => e.flexErr).filter(Number.isFinite));
  const se = Math.max(...ex.flatMap((e) => (e.scipy ? [e.scipy.cold.error, e.scipy.warm.error] : [])).filter(Number.isFinite));
  summary.push([
    'Accuracy of those solves: max tip error (x, y, θ) vs the reference',
    `Flexlab ${sci(fe)}, SciPy ${sci(se)}`,
    '≈ 1e−10 both (matched)',
    fe <= 1e-10 && se <= 2e-10 ? '**met**' : se > 2e-10 ? `**not met** (SciPy ${sci(se)})` : `**not met** (Flexlab ${sci(fe)})`,
  ]);
}

// 2. wasm vs native
const WASM_CASES = [
  ['SCM-3 equilibrium + compliance', 'scm modes=3, fy=1'],
  ['FEM-16', 'fem elements=16, fy=1'],
  ['finger, exact', 'finger exact'],
  ['finger, SCM-3', 'finger scm'],
  ['finger, CC', 'finger cc'],
  ['finger, PRB', 'finger prb'],
  ['finger, FEM-16', 'finger fem'],
];
const wasmRows = [];
for (const [label, name] of WASM_CASES) {
  const n = byCase(native.rows, name);
  const w = byCase(node.rows, name);
  const c = byCase(chromiumSolve.rows, name);
  const r = (x, k) => (n && x ? x[k].median_us / n[k].median_us : NaN);
  wasmRows.push({ label, name, n, w, c, nodeCold: r(w, 'cold'), nodeWarm: r(w, 'warm'), chrCold: r(c, 'cold'), chrWarm: r(c, 'warm') });
}
if (native.error) {
  summary.push(['wasm time / native time', na('native', native), '≤ 1.5×', 'not measured']);
} else {
  for (const r of wasmRows) {
    const worst = Math.max(...[r.nodeCold, r.nodeWarm, r.chrCold, r.chrWarm].filter(Number.isFinite));
    summary.push([
      `${r.label}: wasm / native (cold, warm)`,
      `Node ${ratio(r.nodeCold)}, ${ratio(r.nodeWarm)}; Chromium ${ratio(r.chrCold)}, ${ratio(r.chrWarm)}`,
      '≤ 1.5×',
      atMost(worst, 1.5),
    ]);
  }
}

// 3. interactive budget
if (drag.error) {
  summary.push(['Drag on the finger preset, headless Chromium', `not available (${drag.error})`, '', 'not measured']);
} else {
  summary.push([
    `Drag, finger preset, all 5 models + ellipses: solve per frame (worker, all models), median / p99 over ${drag.solve.n} frames`,
    `${ms(drag.solve.median)} / ${ms(drag.solve.p99)} ms`,
    'p99 ≤ 1 ms',
    atMost(drag.solve.p99, 1),
  ]);
  summary.push([
    'Drag: frame = solve + result handling + draw (JS, style, layout, paint), median / p99',
    `${ms(drag.frame.median)} / ${ms(drag.frame.p99)} ms`,
    'p99 ≤ 4 ms',
    atMost(drag.frame.p99, 4),
  ]);
  summary.push([
    'Drag: dropped frames (page frames > 1.5 × 16.7 ms apart)',
    `${drag.dropped} of ${drag.intervals} (${((100 * drag.dropped) / Math.max(1, drag.intervals)).toFixed(1)} %)`,
    '0 (60 Hz holds)',
    drag.dropped === 0 ? '**met**' : `**not met**`,
  ]);
}

// 3b. issue 15: sweeps, scaling, slowest call, work-precision
if (node.error || !node.sweep) summary15.push(['Page load sweep, finger preset (25 λ × 5 models: exact, SCM-3, CC, PRB, FEM-16), Node', na('Node', node.error ? node : { error: 'no sweep in node.json' }), '≤ 50 ms', 'not measured']);
else if (node.sweep.error) summary15.push(['Page load sweep, finger preset, Node', `error: ${node.sweep.error}`, '≤ 50 ms', 'not measured']);
else {
  const sw = node.sweep;
  summary15.push([
    `Page load sweep, finger preset (${sw.points} λ × ${sw.models.length} models, warm along the sweep), Node`,
    `${ms(sw.median_ms)} ms (${Object.entries(sw.perModel_ms).map(([m, t]) => `${m} ${ms(t)}`).join(', ')})${sw.failed_points ? `, ${sw.failed_points} points failed` : ''}`,
    '≤ 50 ms',
    atMost(sw.median_ms, 50),
  ]);
}
const lp = node.loadPath;
summary15.push([
  `loadPath of one flexure, ${lp && !lp.error ? `${lp.points} points (${lp.case})` : '100 points'}, Node`,
  lp && !lp.error ? `${ms(lp.median_ms)} ms` : `not available (${lp?.error ?? node.error ?? 'no loadPath in node.json'})`,
  '≤ 1 ms',
  lp && !lp.error ? atMost(lp.median_ms, 1) : 'not measured',
]);
const chainOf = (label) => (scaling.chains ?? []).find((c) => c.series === label);
const at64 = (label) => chainOf(label)?.points.find((p) => p.n === 64);
for (const [label, target] of [['SCM-3', 1], ['exact', 5]]) {
  const p = at64(label);
  const shown = !p ? na('scaling', scaling.error ? scaling : { error: 'no N = 64 point' }) : p.refused ? 'refused (cap)' : p.skipped ? 'skipped (> 2 s a solve)' : `${ms(p.warm_us / 1000)} ms warm (cold ${ms(p.cold_us / 1000)} ms, ${p.status})`;
  summary15.push([`64-flexure chain (each 1/64 long, tip force (0, −3)), ${label}, warm, native`, shown, `≤ ${target} ms`, p && Number.isFinite(p.warm_us) ? atMost(p.warm_us / 1000, target) : 'not measured']);
}
if (!scaling.error) {
  const fmtE = (c) => `${c.series} ${c.exponent_cold ?? '–'}/${c.exponent_warm ?? '–'}`;
  summary15.push([
    'Scaling: fitted exponent p of t ∝ Nᵖ (least squares of log t on log N, cold/warm), chain N = 1…64; one flexure vs SCM modes, FEM elements',
    `${(scaling.chains ?? []).map(fmtE).join('; ')}; ${scaling.scm_modes ? fmtE(scaling.scm_modes) : ''}; ${scaling.fem_elements ? fmtE(scaling.fem_elements) : ''}`,
    '–',
    'info (table below)',
  ]);
}
if (hostile.error) summary15.push(['Slowest single call, hostile Node run (tests/node/hostile.test.mjs)', na('hostile', hostile), '≤ 100 ms', 'not measured']);
else {
  const h = hostile.slowest;
  summary15.push([
    `Slowest single call over ${hostile.calls} hostile Node calls (seed ${hostile.seed}; the 5 slowest re-timed, least of 3)`,
    `${ms(h.ms)} ms: ${h.what}, ${h.kind}, ${h.scenario}`,
    '≤ 100 ms',
    atMost(h.ms, 100),
  ]);
}
if (node.slowest) summary15.push([`Slowest single timed call of the Node bench (one run, machine pauses included)`, `${ms(node.slowest.ms)} ms: ${node.slowest.what}`, '≤ 100 ms', atMost(node.slowest.ms, 100)]);
{
  const wp = (bvp.work_precision ?? []).map((w) => w.case);
  summary15.push([
    'Work–precision (time per solve vs tip error; collocation and SciPy over tol 1e−3…1e−12, shooting at its settings)',
    wp.length ? `figure: work-precision.svg (${wp.join(', ')}); table below` : na('bvp', bvp.error ? bvp : { error: 'no work_precision in bvp.json' }),
    '–',
    'info',
  ]);
}

// 4. size and start-up
const wasmPath = path.join(root, 'www', 'pkg', 'flexlab_bg.wasm');
let wasmRaw = NaN;
let wasmGz = NaN;
if (fs.existsSync(wasmPath)) {
  const buf = fs.readFileSync(wasmPath);
  wasmRaw = buf.length;
  wasmGz = zlib.gzipSync(buf, { level: 9 }).length;
}
if (!wasmSize.error && Number.isFinite(wasmSize.gzip)) {
  const top = [...(wasmSize.features ?? [])].sort((a, b) => b.bytes - a.bytes);
  summary15.push([
    'wasm size, raw / gzip (tools/bench-js-scipy/wasm-size.mjs), each feature\'s cost below',
    `${kb(wasmSize.raw)} / ${kb(wasmSize.gzip)}; largest: ${top.slice(0, 3).map((f) => `${f.name} ${(100 * f.share).toFixed(0)} %`).join(', ')}`,
    'gzip ≤ 200 KB',
    atMost(wasmSize.gzip / 1024, 200),
  ]);
} else {
  summary15.push(['wasm size, raw / gzip −9 (www/pkg/flexlab_bg.wasm)', `${kb(wasmRaw)} / ${kb(wasmGz)}`, 'gzip ≤ 200 KB', atMost(wasmGz / 1024, 200)]);
}
if (startup.error) {
  summary.push(['First drawn shape (localhost)', `not available (${startup.error})`, '≤ 250 ms', 'not measured']);
} else {
  summary.push([
    `Page transfer on first load (www/index.html, ${startup.requests} requests, uncompressed / gzip −9)`,
    `${kb(startup.bytes)} / ${kb(startup.gzipBytes)}`,
    '–',
    'info',
  ]);
  summary.push([
    `Time to first drawn shape (navigation start → end of the frame that draws the exact shape), median of ${startup.runs.length} cold loads`,
    `${startup.firstShapeMs.median.toFixed(0)} ms`,
    '≤ 250 ms',
    atMost(startup.firstShapeMs.median, 250),
  ]);
}

// 5. collocation vs shooting vs SciPy
const bv = (bvp.rows ?? []).map((r) => {
  const s = (scipy.rows ?? []).find((x) => x.name === r.case && x.cold);
  return {
    ...r,
    scipy: s,
    collShoot: r.collocation.cold_us / r.shooting.cold_us,
    collShootWarm: r.collocation.warm_us / r.shooting.warm_us,
    scipyColl: s ? (1000 * s.cold.median_ms) / r.collocation.cold_us : NaN,
  };
});
if (bvp.error) summary.push(['Collocation vs shooting vs SciPy (native)', na('bvp', bvp), '–', 'info']);
else {
  summary.push([
    `Collocation / shooting time (native, matched accuracy), cold; warm`,
    `median ${ratio(median(bv.map((r) => r.collShoot)))}; ${ratio(median(bv.map((r) => r.collShootWarm)))}`,
    '–',
    'info',
  ]);
  if (scipy.available) {
    summary.push([
      'SciPy / Flexlab collocation time (same guesses and accuracy), cold',
      `median ${ratio(median(bv.map((r) => r.scipyColl)))} (${ratio(Math.min(...bv.map((r) => r.scipyColl)))} … ${ratio(Math.max(...bv.map((r) => r.scipyColl)))})`,
      '–',
      'info',
    ]);
  }
}

// the page rows of issue 15 (drag frame, dropped frames, first shape) move up beside the others
const PAGE15 = [/^Drag: frame/, /^Drag: dropped/, /^Time to first drawn shape/, /^First drawn shape/];
const page15 = summary.filter((r) => PAGE15.some((re) => re.test(r[0])));
out.push('**Issue 15 targets**');
out.push('');
out.push(table(['measurement', 'measured', 'target', 'met?'], [...summary15, ...page15]));
out.push('');
out.push('**Earlier targets (issue 6) and other figures**');
out.push('');
out.push(table(['measurement', 'measured', 'target', 'met?'], summary.filter((r) => !page15.includes(r))));

// ---------------------------------------------------------------- detail tables

out.push('');
out.push(`**Exact single-flexure solve vs SciPy** (non-dimensional, tip pose error vs the ${refKind}; SciPy at the largest tol in 1e−3…1e−10 that reaches 1e−10, analytic Jacobians, 11-node straight-beam guess or the bent one where marked; warm = from the solution at ${elasticaSpec.warm_factor} × the load).`);
out.push('');
out.push(
  table(
    ['case', 'Flexlab cold µs', 'warm µs', 'error', 'SciPy tol', 'nodes', 'cold ms', 'warm ms', 'error', 'SciPy/Flexlab cold', 'warm'],
    ex.map((e) => [
      e.name,
      us(e.node?.cold.median_us),
      us(e.node?.warm.median_us),
      sci(e.flexErr),
      e.scipy ? sci(e.scipy.tol) + (e.scipy.guess === 'bent' ? ' (bent)' : '') : '–',
      e.scipy ? String(e.scipy.cold.nodes) : '–',
      ms(e.scipy?.cold.median_ms),
      ms(e.scipy?.warm.median_ms),
      e.scipy ? sci(Math.max(e.scipy.cold.error, e.scipy.warm.error)) : '–',
      ratio(e.cold),
      ratio(e.warm),
    ]),
  ),
);

out.push('');
out.push('**native vs Node vs Chromium (wasm)**, median µs per `solve` including the probe compliances; warm = a drag (the load moves 0.9…1.0× over 60 calls, the previous result passed each call). Chromium: the page\'s main thread, cross-origin isolated.');
out.push('');
const allCases = (native.rows ?? []).map((r) => r.case);
const nRows = [...allCases, ...elasticaSpec.cases.map((c) => c.name)].map((name) => {
  const n = byCase(native.rows, name) ?? byCase(native.elastica, name);
  const w = byCase(node.rows, name) ?? byCase(node.elastica, name);
  const c = byCase(chromiumSolve.rows, name) ?? byCase(chromiumSolve.elastica, name);
  const r = (x, k) => ratio(n && x ? x[k].median_us / n[k].median_us : NaN);
  return [name, us(n?.cold.median_us), us(w?.cold.median_us), us(c?.cold.median_us), r(w, 'cold'), r(c, 'cold'), us(n?.warm.median_us), us(w?.warm.median_us), us(c?.warm.median_us), r(w, 'warm'), r(c, 'warm')];
});
out.push(table(['case', 'native cold', 'Node', 'Chromium', 'Node/native', 'Chr/native', 'native warm', 'Node', 'Chromium', 'Node/native', 'Chr/native'], nRows));
if (chromiumSolve.error) out.push(`\nChromium: not available (${chromiumSolve.error})`);
if (node.error) out.push(`\nNode: not available (${node.error})`);
if (native.error) out.push(`\nnative: not available (${native.error})`);

out.push('');
out.push('**BVP collocation vs shooting vs SciPy** (native Flexlab; collocation at the largest tol reaching 1e−10 against shooting, the same guesses as SciPy; errors vs the reference).');
out.push('');
if (bvp.error) out.push(na('bvp', bvp));
else {
  out.push(
    table(
      ['case', 'shooting cold µs', 'warm µs', 'error', 'colloc. tol', 'nodes', 'cold µs', 'warm µs', 'error', 'SciPy cold µs', 'colloc./shooting', 'SciPy/colloc.'],
      bv.map((r) => [
        r.case,
        us(r.shooting.cold_us),
        us(r.shooting.warm_us),
        sci(errOf(r.shooting.tip, refs[r.case])),
        sci(r.collocation.tol) + (r.collocation.guess === 'bent' ? ' (bent)' : ''),
        String(r.collocation.nodes),
        us(r.collocation.cold_us),
        us(r.collocation.warm_us),
        sci(Math.max(errOf(r.collocation.tip, refFor(r.case)) ?? NaN, errOf(r.collocation.warm_tip, refFor(r.case)) ?? NaN)),
        r.scipy ? us(1000 * r.scipy.cold.median_ms) : '–',
        ratio(r.collShoot),
        ratio(r.scipyColl),
      ]),
    ),
  );
}

if (!scaling.error) {
  out.push('');
  out.push('**Scaling** (native; chain of N flexures each 1/N long, EI 1, tip force (0, −3); warm = a drag over 0.9…1.0 × the load; µs, cold / warm; p = fitted exponent of t ∝ Nᵖ).');
  out.push('');
  const cell = (p) => (!p ? '–' : p.refused ? 'refused (cap)' : p.skipped ? 'skipped' : p.error ? 'error' : `${us(p.cold_us)} / ${us(p.warm_us)}${p.status === 'converged' ? '' : ' (' + p.status + ')'}`);
  const sizes = [...new Set((scaling.chains ?? []).flatMap((c) => c.points.map((p) => p.n)))];
  out.push(table(['model', ...sizes.map((n) => `N = ${n}`), 'p cold', 'p warm'], (scaling.chains ?? []).map((c) => [c.series, ...sizes.map((n) => cell(c.points.find((p) => p.n === n))), String(c.exponent_cold ?? '–'), String(c.exponent_warm ?? '–')])));
  for (const c of [scaling.scm_modes, scaling.fem_elements].filter(Boolean)) {
    out.push('');
    out.push(`One unit flexure, ${c.series} (µs cold / warm): ${c.points.map((p) => `${p.n}: ${p.error && !p.refused ? 'refused (' + p.error + ')' : cell(p)}`).join('; ')}; p = ${c.exponent_cold ?? '–'} / ${c.exponent_warm ?? '–'}.`);
  }
}
if ((bvp.work_precision ?? []).length) {
  out.push('');
  out.push(`**Work–precision** (native Flexlab, SciPy in Python; tip error vs the ${refKind}, time per solve in µs; figure: work-precision.svg).`);
  out.push('');
  const rows = [];
  for (const w of bvp.work_precision) {
    const ref = refs[w.case] ?? w.multiple_shooting.tip;
    const s = (scipy.rows ?? []).find((r) => r.name === w.case);
    rows.push([w.case, 'shooting (fixed settings)', '–', sci(errOf(w.shooting.tip, ref)), us(w.shooting.us)]);
    rows.push([w.case, 'multiple shooting (fixed settings)', '–', sci(errOf(w.multiple_shooting.tip, ref)), us(w.multiple_shooting.us)]);
    for (const p of w.collocation) rows.push([w.case, 'Flexlab collocation', sci(p.tol), sci(errOf(p.tip, ref)) + (p.converged ? '' : ' (not converged)'), us(p.us)]);
    for (const p of s?.work_precision ?? []) rows.push([w.case, 'SciPy solve_bvp', sci(p.tol), sci(errOf(p.tip, ref)) + (p.status === 0 ? '' : ' (not converged)'), us(1000 * p.ms)]);
  }
  out.push(table(['case', 'solver', 'tol', 'tip error', 'µs'], rows));
  const checks = (scipy.rows ?? []).map((r) => r.reference_check).filter(Number.isFinite);
  if (checks.length) out.push(`\nReferences: the 30-digit mpmath tip poses agree with a 45-digit re-solve to ${sci(Math.max(...checks))} (in double precision) on all ${checks.length} cases.`);
}
if (!wasmSize.error && Array.isArray(wasmSize.features)) {
  out.push('');
  out.push(`**wasm size by feature** (raw ${kb(wasmSize.raw)}, gzip ${kb(wasmSize.gzip)}; tools/bench-js-scipy/wasm-size.mjs):`);
  out.push('');
  out.push(table(['feature', 'bytes', 'share'], [...wasmSize.features].sort((a, b) => b.bytes - a.bytes).map((f) => [f.name, kb(f.bytes), `${(100 * f.share).toFixed(1)} %`])));
}
if (!drag.error) {
  out.push('');
  out.push(
    `**Drag** (finger preset, ${Object.keys(drag.setup.visible).filter((k) => drag.setup.visible[k]).length} models shown, ${drag.setup.ellipses} ellipses; ${drag.moves} pointer moves at ≤ 60 Hz over ${drag.seconds.toFixed(1)} s, ${drag.rounds} solve rounds in ${drag.appFrames} page frames, ${drag.failedRounds} failed; solving ${drag.inWorker ? 'in the worker' : 'in the page'}), ms per frame:`,
  );
  out.push('');
  const line = (label, s) => [label, ms(s.median), ms(s.p99), ms(s.max)];
  out.push(
    table(['per frame', 'median', 'p99', 'max'], [
      line('solve (worker, sum of the 5 models\' job times)', drag.solve),
      ...Object.entries(drag.models).map(([id, s]) => line(`  of which ${id}`, s)),
      line('result handling (main thread: outcomes, tables, panel)', drag.handling),
      line('draw: page frame callback (JS)', drag.drawApp),
      line('draw: other rAF callbacks in the frame (plots)', drag.drawOther),
      line('draw: style, layout, paint', drag.drawRender),
      line('draw, total', drag.draw),
      line('main thread = handling + draw', drag.main),
      line('frame = solve + handling + draw', drag.frame),
      line('round trip (solve posted → result handled)', drag.roundTrip),
      line('interval between page frames', drag.interval),
    ]),
  );
}
if (!startup.error) {
  out.push('');
  out.push(
    `**Start-up** (${startup.runs.length} loads, fresh context each): first shape ${startup.runs.map((r) => r.firstShapeMs.toFixed(0)).join(', ')} ms; first contentful paint ${startup.runs.map((r) => (r.fcpMs ?? NaN).toFixed(0)).join(', ')} ms; DOMContentLoaded ${startup.runs.map((r) => (r.domContentLoadedMs ?? NaN).toFixed(0)).join(', ')} ms. Served: ${startup.files.length} files (${startup.requests} requests), ${kb(startup.bytes)}.`,
  );
}

const text = out.join('\n') + '\n';
console.log(text);
fs.mkdirSync(dir, { recursive: true });
fs.writeFileSync(path.join(dir, 'table.md'), text);
console.log(`wrote ${path.relative(process.cwd(), path.join(dir, 'table.md'))}`);
