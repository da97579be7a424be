// modes() through the JS API of the built wasm package (www/pkg): the cantilever with a rigid
// tip body against its 2-DOF closed form, gravity stiffening a hanging flexure and softening
// a standing one, and errors naming their field.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const pkgDir = path.join(root, 'www', 'pkg');
const flexlab = await import(pathToFileURL(path.join(pkgDir, 'flexlab.js')).href);
flexlab.initSync({ module: fs.readFileSync(path.join(pkgDir, 'flexlab_bg.wasm')) });
const { modes, rigModes, rigDefaults, solve } = flexlab;

const L = 2, EI = 3, m = 0.7, J = 0.05;
/** A cantilever of length L leaving the ground at angle a, a tip body of mass m and inertia J. */
const tipBody = (a, extra = {}) => ({
  model: 'exact',
  bodies: [{ pose: { x: L * Math.cos(a), y: L * Math.sin(a), angle: a }, mass: m, inertia: J }],
  flexures: [{ length: L, ei: EI, base: { body: -1, at: [0, 0], angle: a }, tip: { body: 0 } }],
  ...extra,
});

test('tip body on a cantilever: the two frequencies of K = EI/L³ [[12, −6L], [−6L, 4L²]] with M = diag(m, J)', () => {
  const k = [12, -6 * L, 4 * L * L].map((v) => (v * EI) / L ** 3);
  // eigenvalues of M^-1/2 K M^-1/2
  const a = k[0] / m, b = k[1] / Math.sqrt(m * J), d = k[2] / J;
  const tr = a + d, det = a * d - b * b;
  const w2 = [(tr - Math.sqrt(tr * tr - 4 * det)) / 2, (tr + Math.sqrt(tr * tr - 4 * det)) / 2];
  const f = w2.map((v) => Math.sqrt(v) / (2 * Math.PI));
  const r = modes(tipBody(0), { count: 4 });
  assert.equal(r.status, 'converged', r.message);
  assert.ok(r.stable);
  assert.equal(r.frequencies.length, 2, 'the axial direction is infinitely stiff');
  for (let i = 0; i < 2; i++) assert.ok(Math.abs(r.frequencies[i] - f[i]) < 1e-7 * f[i], `${r.frequencies[i]} vs ${f[i]}`);
  assert.equal(r.modes[0].frequency, r.frequencies[0]);
  const s = r.modes[0].shape.bodies[0];
  assert.ok(Math.abs(s.x) < 1e-6 && s.y > 0, JSON.stringify(s));
  assert.match(r.message ?? '', /2 finite frequencies/);
});

test('gravity: hanging (tension) raises the first frequency, standing (compression) lowers it', () => {
  const g = { gravity: [0, -1] };
  const f0 = modes(tipBody(0)).frequencies[0];
  // rotated so the flexure hangs down / stands up; without gravity the same frequencies
  const hang0 = modes(tipBody(-Math.PI / 2)).frequencies[0];
  assert.ok(Math.abs(hang0 - f0) < 1e-9 * f0, `${hang0} vs ${f0}`);
  const hang = modes(tipBody(-Math.PI / 2, g));
  const stand = modes(tipBody(Math.PI / 2, g));
  assert.equal(hang.status, 'converged', hang.message);
  assert.equal(stand.status, 'converged', stand.message);
  assert.ok(hang.frequencies[0] > f0 && stand.frequencies[0] < f0, `${hang.frequencies[0]} > ${f0} > ${stand.frequencies[0]}`);
});

test('modes: errors name the field', () => {
  const field = (fn) => {
    try {
      fn();
    } catch (e) {
      return e.field;
    }
    return 'no error';
  };
  assert.equal(field(() => modes(tipBody(0), { count: 0 })), 'options.count');
  assert.equal(field(() => modes(tipBody(0), { count: 2.5 })), 'options.count');
  const bad = tipBody(0);
  bad.bodies[0].mass = -1;
  assert.equal(field(() => modes(bad)), 'bodies[0].mass');
  // a chain: the exact model's flexures are massless, so a flexure mass is an error there
  const massive = { segments: [{ flexure: { length: 1, ei: 1, mass_per_length: 1 } }] };
  assert.equal(field(() => modes(massive)), 'segments[0].flexure.mass_per_length');
  assert.equal(field(() => modes({ ...massive, model: 'scm', segments: [{ flexure: { length: 1, ei: 1, mass_per_length: -1 } }] })), 'segments[0].flexure.mass_per_length');
  assert.equal(field(() => modes(tipBody(0, { gravity: [0, NaN] }))), 'gravity[1]');
});

test('a chain with its flexures\' own mass: the Euler–Bernoulli cantilever (β₁L = 1.875104, β₂L = 4.694091), falling to zero frequency at buckling', () => {
  const beta = [1.875104068711961, 4.694091132974174];
  const eb = beta.map((b) => (b * b) / (2 * Math.PI));
  const beam = (fx) => ({
    model: 'scm',
    options: { modes: 9 },
    segments: [{ flexure: { length: 1, ei: 1, mass_per_length: 1 } }],
    loads: [{ segment: 0, force: [fx, 0] }],
  });
  const s = beam(0);
  const r = modes(s, { count: 2 }, solve(s));
  assert.equal(r.status, 'converged', r.message);
  assert.ok(r.stable);
  for (let i = 0; i < 2; i++) assert.ok(Math.abs(r.frequencies[i] / eb[i] - 1) < 1e-8, `${r.frequencies[i]} vs ${eb[i]}`);
  // the first mode's shape: at the points of solve's shape, the base fixed, the tip moving most
  const shape = r.modes[0].shape.segments[0];
  assert.equal(shape.x.length, solve(s).segments[0].shape.x.length);
  assert.equal(shape.y[0], 0);
  assert.ok(Math.abs(shape.y.at(-1) - 1) < 1e-9);
  assert.deepEqual(r.modes[0].shape.bodies, []);
  // FEM-32 is within its second-order error; compression softens, towards zero at π²/4
  const fem = modes({ ...s, model: 'fem', options: { elements: 32 } }, { count: 1 });
  assert.ok(Math.abs(fem.frequencies[0] / eb[0] - 1) < 3e-4, String(fem.frequencies));
  const pcr = Math.PI ** 2 / 4;
  const f = [0.5, 0.9, 0.99].map((k) => modes(beam(-k * pcr), { count: 1 }).frequencies[0]);
  assert.ok(f[0] < eb[0] && f[1] < f[0] && f[2] < f[1] && f[2] < 0.11 * eb[0], String(f));
  // a section and a density instead of mass_per_length: μ = ρ w t
  const steel = {
    model: 'fem',
    options: { elements: 16 },
    segments: [{ flexure: { length: 0.05, section: { width: 0.03, thickness: 4e-4 }, material: { E: 193e9, density: 7880 } } }],
  };
  const hz = modes(steel, { count: 1 }).frequencies[0];
  const mu = 7880 * 0.03 * 4e-4, ei = (193e9 * 0.03 * 4e-4 ** 3) / 12;
  const want = eb[0] * Math.sqrt(ei / (mu * 0.05 ** 4));
  assert.ok(Math.abs(hz / want - 1) < 2e-3, `${hz} Hz vs ${want} Hz`);
  // no mass at all: no frequencies and a reason
  const none = modes({ model: 'fem', segments: [{ flexure: { length: 1, ei: 1 } }] });
  assert.deepEqual(none.frequencies, []);
  assert.match(none.message ?? '', /no flexure has mass/);
});

test('a mechanism whose flexures carry their own mass: a clamped–clamped flexure (1 − cos βL cosh βL = 0, β₁L = 4.730041) with its pattern, and the exact model refusing the mass', () => {
  const beta = 4.730040744862704;
  const want = (beta * beta) / (2 * Math.PI); // L = EI = μ = 1
  const m = {
    model: 'scm',
    options: { modes: 9 },
    bodies: [{ pose: { x: 1, y: 0 } }],
    flexures: [{ length: 1, ei: 1, mass_per_length: 1, base: { body: -1 }, tip: { body: 0 } }],
    drives: [{ body: 0, x: 1, y: 0, angle: 0 }],
  };
  const r = modes(m, { count: 2 });
  assert.equal(r.status, 'converged', r.message);
  assert.ok(Math.abs(r.frequencies[0] / want - 1) < 1e-8, `${r.frequencies[0]} vs ${want}`);
  const f = r.modes[0].shape.flexures[0];
  assert.equal(f.y.length, solve(m).flexures[0].shape.x.length);
  // symmetric first mode: both ends still, the middle moving most
  assert.ok(Math.abs(f.y[0]) < 1e-12 && Math.abs(f.y.at(-1)) < 1e-9);
  const mid = f.y[(f.y.length - 1) / 2];
  assert.ok(Math.abs(Math.abs(mid) - 1) < 1e-6, String(mid));
  let e;
  try {
    modes({ ...m, model: 'exact', options: undefined });
  } catch (err) {
    e = err;
  }
  assert.equal(e?.field, 'flexures[0].mass_per_length');
});

test('a chain under its own weight: the sag μgL⁴/8EI, Greenhill\'s standing column (f₁ → 0 at 7.837 EI/μgL³), gravity refused by the exact model', () => {
  const column = (angle, g, model = 'scm') => ({
    model,
    options: { modes: 10 },
    base: { x: 0, y: 0, angle },
    segments: [{ flexure: { length: 1, ei: 1, mass_per_length: 1 } }],
    gravity: [0, g],
  });
  const sag = solve(column(0, -0.01));
  assert.equal(sag.status, 'converged');
  assert.ok(Math.abs(sag.tip.y / (-0.01 / 8) - 1) < 1e-5, String(sag.tip.y));
  const pcr = 2.25 * 1.866350858873895 ** 2;
  const f = (k) => modes(column(Math.PI / 2, -k * pcr), { count: 1 }).frequencies[0];
  const [a, b] = [f(0.98), f(0.99)];
  const zero = 0.98 + (0.01 * a * a) / (a * a - b * b);
  assert.ok(Math.abs(zero - 1) < 1e-3, `f₁² vanishes at ${zero} P_cr`);
  let e;
  try {
    solve(column(0, -1, 'exact'));
  } catch (err) {
    e = err;
  }
  assert.equal(e?.field, 'gravity');
});

test('rigModes: the rig with its rods locked, the same frequencies as the native linearisation (paper 002 §6: 13–14 Hz measured)', () => {
  const { nominal_rods: nom } = rigDefaults();
  const bent = rigModes(null, [nom[0] + 0.01, nom[1] - 0.01]);
  const straight = rigModes(null, nom);
  // tests/rig_modes.rs: 13.699 Hz (bent, confirmed by a free vibration's spectrum), 14.5235 Hz (nominal)
  assert.ok(Math.abs(bent.frequencies[0] - 13.699) < 1e-3, `${bent.frequencies}`);
  assert.ok(Math.abs(straight.frequencies[0] - 14.5235) < 1e-3, `${straight.frequencies}`);
  assert.ok(bent.frequencies.every((f, i, a) => i === 0 || f >= a[i - 1]));
  assert.throws(() => rigModes(null, [NaN, 0.1]), (e) => e.field === 'rods[0]');
});
