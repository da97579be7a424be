// Compare the five models on Bernoulli's rectangular elastica: a unit flexure (L = EI = 1)
// clamped along +x with a compressive tip force fx = −K(1/√2)² ≈ −3.4376 EI/L² along its
// axis (vertical if the flexure stands upright) bends its tip to exactly 90°, at
// x/L = 2E/K − 1, y/L = 2k/K (k = 1/√2, K and E the complete elliptic integrals).
//
//   npm install flexlab      (or the tarball from `make package`)
//   node compare.mjs         prints the table; --json prints the rows as JSON
import { solve, version } from 'flexlab';

/** Complete elliptic integrals K(k), E(k) by the arithmetic-geometric mean. */
function ellipticKE(k) {
  let a = 1, b = Math.sqrt(1 - k * k), c = k, sum = (c * c) / 2, pow = 0.5;
  while (Math.abs(c) > 1e-16) {
    const an = (a + b) / 2;
    c = (a - b) / 2;
    b = Math.sqrt(a * b);
    a = an;
    pow *= 2;
    sum += pow * c * c;
  }
  const K = Math.PI / (2 * a);
  return { K, E: K * (1 - sum) };
}

const k = Math.SQRT1_2;
const { K, E } = ellipticKE(k);
const load = -K * K; // −3.43759291 EI/L²
const closed = { x: 2 * E / K - 1, y: (2 * k) / K, angle: Math.PI / 2 };

const MODELS = [
  { label: 'exact', model: 'exact' },
  { label: 'SCM-3', model: 'scm', options: { modes: 3 } },
  { label: 'SCM-8', model: 'scm', options: { modes: 8 } },
  { label: 'CC', model: 'cc' },
  { label: 'PRB', model: 'prb' },
  { label: 'FEM-16', model: 'fem', options: { elements: 16 } },
];

/** @param {{model: string, options?: object}} m */
function scenario(m) {
  return {
    model: m.model,
    options: m.options ?? null,
    segments: [{ flexure: { length: 1, ei: 1 } }],
    loads: [{ segment: 0, at: [0, 0], force: [load, 0], moment: 0 }],
    probes: [{ segment: 0, at: [0, 0] }],
  };
}

const rows = MODELS.map((m) => {
  const r = solve(scenario(m));
  const { x, y, angle } = r.tip;
  const err = Math.max(Math.abs(x - closed.x), Math.abs(y - closed.y));
  return {
    model: m.label,
    status: r.status,
    x,
    y,
    angle_deg: (angle * 180) / Math.PI,
    x_err_pct: 100 * (x / closed.x - 1),
    y_err_pct: 100 * (y / closed.y - 1),
    angle_err_deg: ((angle - closed.angle) * 180) / Math.PI,
    tip_error: err,
    max_compliance: r.probes[0].ellipse.major,
  };
});

if (process.argv.includes('--json')) {
  console.log(JSON.stringify({ version: version(), load, closed, rows }, null, 2));
} else {
  const f = (v, d) => (Math.abs(v) < 0.5 * 10 ** -d && v !== 0 ? v.toExponential(1) : v.toFixed(d));
  const sgn = (v, d) => (v >= 0 ? '+' : '') + f(v, d);
  console.log(`flexlab ${version()}: rectangular elastica, fx = ${load.toFixed(8)} EI/L², L = EI = 1`);
  console.log(`closed form: tip x = ${closed.x.toFixed(6)} L, y = ${closed.y.toFixed(6)} L, angle = 90°\n`);
  const head = ['model', 'tip x [L]', 'tip y [L]', 'angle [°]', 'x err [%]', 'y err [%]', 'angle err [°]', 'max compliance [L³/EI]'];
  const body = rows.map((r) => [
    r.model, r.x.toFixed(6), r.y.toFixed(6), r.angle_deg.toFixed(4), sgn(r.x_err_pct, 3), sgn(r.y_err_pct, 3),
    sgn(r.angle_err_deg, 3), r.max_compliance.toFixed(5),
  ]);
  const w = head.map((h, i) => Math.max(h.length, ...body.map((b) => b[i].length)));
  const line = (cells) => '| ' + cells.map((c, i) => (i === 0 ? c.padEnd(w[i]) : c.padStart(w[i]))).join(' | ') + ' |';
  console.log(line(head));
  console.log('|' + w.map((n, i) => (i === 0 ? ':' : '-') + '-'.repeat(n) + (i === 0 ? '-' : ':')).join('|') + '|');
  for (const b of body) console.log(line(b));
}
