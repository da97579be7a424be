// The work–precision figure of `make bench` (SciML benchmark format: time per solve against
// achieved error), as a dependency-free SVG: one panel per case marked work_precision in
// tools/bench-js-scipy/elastica-cases.json, log–log axes; Flexlab's collocation and SciPy's
// solve_bvp over tol 1e-3 … 1e-12 (one marker per tol, joined), Flexlab's exact shooting at its
// fixed settings (single and multiple shooting: one marker each). Error = max(|Δx|, |Δy|, |Δθ|)
// of the tip against the mpmath first-integral reference (scipy.json); errors below 1e-16 are
// drawn at 1e-16. A hollow marker: the solver reported no convergence (mesh cap).
// Inputs: DIR/bvp.json (benches/bvp.rs), DIR/scipy.json (scipy_bvp.py).
// Usage: node tools/bench-js-scipy/work-precision.mjs [DIR] [--out FILE] (default DIR/work-precision.svg).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const args = process.argv.slice(2);
const outArg = args.indexOf('--out');
const outFile = outArg >= 0 ? args.splice(outArg, 2)[1] : null;
const dir = path.resolve(args[0] ?? path.join(root, 'target', 'bench'));
const out = path.resolve(outFile ?? path.join(dir, 'work-precision.svg'));
const read = (name) => JSON.parse(fs.readFileSync(path.join(dir, name), 'utf8'));

let bvp;
let scipy;
try {
  bvp = read('bvp.json');
} catch (e) {
  console.error(`work-precision: no bvp.json (${e.message}); nothing drawn`);
  process.exit(1);
}
try {
  scipy = read('scipy.json');
} catch {
  scipy = { rows: [] };
}
const FLOOR = 1e-16;
const err = (t, ref) => Math.max(FLOOR, Math.abs(t.x - ref.x), Math.abs(t.y - ref.y), Math.abs(t.angle - ref.angle));

/** Per case: { name, refKind, series: [{ solver, points: [{ err, us, ok, tol }] }] }. */
export function panels(bvpDoc, scipyDoc) {
  const res = [];
  for (const wp of bvpDoc.work_precision ?? []) {
    const s = (scipyDoc.rows ?? []).find((r) => r.name === wp.case);
    // without the mpmath reference, errors are against Flexlab's multiple shooting (said in the title)
    const ref = s?.reference ?? wp.multiple_shooting.tip;
    const series = [
      { solver: 'colloc', points: wp.collocation.map((p) => ({ err: err(p.tip, ref), us: p.us, ok: p.converged, tol: p.tol })) },
      { solver: 'shoot', points: [{ err: err(wp.shooting.tip, ref), us: wp.shooting.us, ok: wp.shooting.status === 'Converged' }] },
      { solver: 'multi', points: [{ err: err(wp.multiple_shooting.tip, ref), us: wp.multiple_shooting.us, ok: wp.multiple_shooting.status === 'Converged' }] },
    ];
    if (s?.work_precision) {
      series.push({ solver: 'scipy', points: s.work_precision.map((p) => ({ err: err(p.tip, ref), us: 1000 * p.ms, ok: p.status === 0, tol: p.tol })) });
    }
    res.push({ name: wp.case, refKind: s?.reference ? 'mpmath' : 'multiple shooting', series });
  }
  return res;
}

const STYLE = {
  colloc: { label: 'Flexlab collocation (tol 1e−3 … 1e−12)', color: '#e07b00', marker: 'circle', dash: '' },
  scipy: { label: 'SciPy solve_bvp (tol 1e−3 … 1e−12, analytic Jacobians)', color: '#1f77b4', marker: 'square', dash: '6 3' },
  shoot: { label: 'Flexlab exact shooting (fixed settings: DOPRI5 1e−12)', color: '#d62728', marker: 'diamond', dash: '' },
  multi: { label: 'Flexlab multiple shooting (fixed settings)', color: '#2ca02c', marker: 'triangle', dash: '' },
};

const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;');
const sup = (k) => String(k).replace(/-/g, '−');

function marker(kind, x, y, color, filled) {
  const f = filled ? color : 'white';
  const a = `fill="${f}" stroke="${color}" stroke-width="1.5"`;
  const r = 4.5;
  if (kind === 'circle') return `<circle cx="${x.toFixed(1)}" cy="${y.toFixed(1)}" r="${r}" ${a}/>`;
  if (kind === 'square') return `<rect x="${(x - r).toFixed(1)}" y="${(y - r).toFixed(1)}" width="${2 * r}" height="${2 * r}" ${a}/>`;
  if (kind === 'diamond') return `<path d="M${x.toFixed(1)} ${(y - 6).toFixed(1)}l6 6l-6 6l-6 -6z" ${a}/>`;
  return `<path d="M${x.toFixed(1)} ${(y - 6).toFixed(1)}l6 10.4h-12z" ${a}/>`;
}

export function svg(ps) {
  const W = 340;
  const H = 300;
  const m = { l: 62, r: 14, t: 34, b: 46 };
  const legendH = 64;
  const width = ps.length * W + 20;
  const height = H + legendH + 10;
  // shared axes: error decades 1e-16 … 1e-2, time decades over all points
  const all = ps.flatMap((p) => p.series.flatMap((s) => s.points));
  const ex0 = -16;
  const ex1 = Math.max(-2, Math.ceil(Math.log10(Math.max(...all.map((p) => p.err)))));
  const ty0 = Math.floor(Math.log10(Math.min(...all.map((p) => p.us))));
  const ty1 = Math.ceil(Math.log10(Math.max(...all.map((p) => p.us))));
  const o = [];
  o.push(`<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-family="sans-serif" font-size="11">`);
  o.push(`<rect width="100%" height="100%" fill="white"/>`);
  ps.forEach((p, i) => {
    const x0 = 10 + i * W + m.l;
    const x1 = 10 + (i + 1) * W - m.r;
    const y0 = m.t;
    const y1 = H - m.b;
    const X = (e) => x0 + ((Math.log10(e) - ex0) / (ex1 - ex0)) * (x1 - x0);
    const Y = (t) => y1 - ((Math.log10(t) - ty0) / (ty1 - ty0)) * (y1 - y0);
    o.push(`<text x="${(x0 + x1) / 2}" y="18" text-anchor="middle" font-size="13" font-weight="bold">${esc(p.name)}</text>`);
    for (let k = ex0; k <= ex1; k += 2) {
      const x = X(10 ** k);
      o.push(`<line x1="${x.toFixed(1)}" y1="${y0}" x2="${x.toFixed(1)}" y2="${y1}" stroke="#e4e4e4"/>`);
      o.push(`<text x="${x.toFixed(1)}" y="${y1 + 14}" text-anchor="middle">10<tspan dy="-4" font-size="8">${sup(k)}</tspan></text>`);
    }
    for (let k = ty0; k <= ty1; k++) {
      const y = Y(10 ** k);
      o.push(`<line x1="${x0}" y1="${y.toFixed(1)}" x2="${x1}" y2="${y.toFixed(1)}" stroke="#e4e4e4"/>`);
      o.push(`<text x="${x0 - 5}" y="${(y + 4).toFixed(1)}" text-anchor="end">10<tspan dy="-4" font-size="8">${sup(k)}</tspan></text>`);
    }
    o.push(`<rect x="${x0}" y="${y0}" width="${x1 - x0}" height="${y1 - y0}" fill="none" stroke="#444"/>`);
    o.push(`<text x="${(x0 + x1) / 2}" y="${y1 + 32}" text-anchor="middle">tip error max(|Δx|, |Δy|, |Δθ|) vs ${esc(p.refKind)} [L, rad]</text>`);
    if (i === 0) o.push(`<text transform="translate(${x0 - 44} ${(y0 + y1) / 2}) rotate(-90)" text-anchor="middle">time per solve [µs]</text>`);
    for (const s of p.series) {
      const st = STYLE[s.solver];
      if (s.points.length > 1) {
        const d = s.points.map((q, j) => `${j ? 'L' : 'M'}${X(q.err).toFixed(1)} ${Y(q.us).toFixed(1)}`).join(' ');
        o.push(`<path d="${d}" fill="none" stroke="${st.color}" stroke-width="1.5"${st.dash ? ` stroke-dasharray="${st.dash}"` : ''}/>`);
      }
      for (const q of s.points) o.push(marker(st.marker, X(q.err), Y(q.us), st.color, q.ok));
    }
  });
  // legend
  const ly = H + 8;
  Object.values(STYLE).forEach((st, j) => {
    const lx = 20 + (j % 2) * 520;
    const y = ly + 8 + Math.floor(j / 2) * 20;
    o.push(`<line x1="${lx}" y1="${y}" x2="${lx + 30}" y2="${y}" stroke="${st.color}" stroke-width="1.5"${st.dash ? ` stroke-dasharray="${st.dash}"` : ''}/>`);
    o.push(marker(st.marker, lx + 15, y, st.color, true));
    o.push(`<text x="${lx + 38}" y="${y + 4}">${esc(st.label)}</text>`);
  });
  o.push(`<text x="20" y="${ly + 56}" fill="#555">Non-dimensional (L = EI = 1); hollow marker: not converged (mesh cap 10 000 nodes); errors below 1e−16 drawn at 1e−16.</text>`);
  o.push('</svg>');
  return o.join('\n') + '\n';
}

const ps = panels(bvp, scipy);
if (!ps.length) {
  console.error('work-precision: bvp.json has no work_precision cases; nothing drawn');
  process.exit(1);
}
fs.mkdirSync(path.dirname(out), { recursive: true });
fs.writeFileSync(out, svg(ps));
for (const p of ps) {
  for (const s of p.series) {
    console.log(`work-precision ${p.name.padEnd(20)} ${s.solver.padEnd(7)} ${s.points.map((q) => `${q.err.toExponential(1)}@${q.us < 100 ? q.us.toFixed(1) : q.us.toFixed(0)}µs`).join(' ')}`);
  }
}
console.log(`wrote ${path.relative(process.cwd(), out)}`);
