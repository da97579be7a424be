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
const { modes, rigModes, rigDefaults } = flexlab;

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
  assert.equal(field(() => modes({ segments: [{ flexure: { length: 1, ei: 1 } }] })), 'scenario');
  assert.equal(field(() => modes(tipBody(0, { gravity: [0, NaN] }))), 'gravity[1]');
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
