// Mechanism graphs through the JS API of the built wasm package (www/pkg): the bistable beam
// traced under displacement control with warm starts that carry over a change of drives, and
// the parallelogram loaded off centre past its compressed flexure's cantilever critical load,
// exact against FEM. The same physics as tests/graph.rs, here through the codec.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const pkgDir = path.join(root, 'www', 'pkg');
const flexlab = await import(pathToFileURL(path.join(pkgDir, 'flexlab.js')).href);
flexlab.initSync({ module: fs.readFileSync(path.join(pkgDir, 'flexlab_bg.wasm')) });
const { solve } = flexlab;

const beam = (model, loads, drives) => ({
  model,
  ...(model === 'fem' ? { options: { elements: 64 } } : {}),
  bodies: [{ pose: { x: 1, y: 0, angle: 0 } }, { pose: { x: 2, y: 0, angle: 0 } }],
  flexures: [
    { length: 1, ei: 1, base: { body: -1, at: [0, 0], angle: 0 }, tip: { body: 0 } },
    { length: 1, ei: 1, base: { body: 0, at: [0, 0], angle: 0 }, tip: { body: 1 } },
  ],
  loads,
  drives,
  probes: [],
});
const clamp = { body: 1, at: [0, 0], x: 1.9, y: 0, angle: 0 };

/** The bistable beam's push-down force at n + 1 mid heights from the upper state to the lower. */
function curve(model, n) {
  const up = solve(beam(model, [{ body: 0, at: [0, 0], force: [0, 0.01], moment: 0 }], [clamp]));
  assert.equal(up.status, 'converged', up.message);
  assert.ok(up.stable);
  const y0 = up.bodies[0].pose.y;
  let previous = { model, state: up.state };
  let y = y0;
  const out = [];
  let stable = true;
  for (let k = 0; k <= n; k++) {
    // to the next grid point, in shorter steps where Newton from the last point fails or lands
    // on an equilibrium of other stability without stepping off it (a bifurcation passed)
    const target = y0 * (1 - (2 * k) / n);
    let h = target - y;
    for (;;) {
      const r = solve(beam(model, [], [clamp, { body: 0, at: [0, 0], y: y + h }]), { ...previous, warm_only: true });
      const steppedOff = (r.message ?? '').includes('stepped off');
      if (r.status === 'converged' && (r.stable === stable || steppedOff || Math.abs(h) < 1e-4 * y0)) {
        previous = { model, state: r.state };
        stable = r.stable;
        y += h;
        if (Math.abs(y - target) < 1e-15) {
          out.push({ y, force: -r.reactions[1].force[1], stable: r.stable, angle: r.bodies[0].pose.angle });
          break;
        }
        h = target - y;
      } else {
        h /= 2;
        assert.ok(Math.abs(h) > 1e-6 * y0, `${model}: stuck at y = ${y}: ${r.message}`);
      }
    }
  }
  return { y0, out };
}

test('bistable beam: S curve under displacement control, odd in y, stable with the drive held; FEM-64 agrees', () => {
  const n = 20;
  const { y0, out } = curve('exact', n);
  const fmax = Math.max(...out.map((p) => Math.abs(p.force)));
  assert.ok(y0 > 0.27 && y0 < 0.29, `${y0}`);
  assert.ok(Math.abs(out[0].force + 0.01) < 1e-6, `${out[0].force}`);
  assert.ok(Math.abs(out[n / 2].force) < 1e-6 * fmax, `${out[n / 2].force}`);
  for (let k = 0; k <= n; k++) assert.ok(Math.abs(out[k].force + out[n - k].force) < 1e-6 * fmax, `${k}`);
  assert.ok(out.every((p) => p.stable));
  assert.ok(Math.abs(out[n / 2].angle) > 0.1, `${out[n / 2].angle}`);
  assert.ok(out[n / 2 + 1].force < out[n / 2 - 1].force, 'negative stiffness in the middle');
  const fem = curve('fem', n).out;
  const dev = Math.max(...out.map((p, k) => Math.abs(p.force - fem[k].force)));
  assert.ok(dev < 1e-2 * fmax, `${dev} of ${fmax}`);
});

test('parallelogram loaded off centre past the cantilever critical load: exact converges, FEM-32 within 2e-4', () => {
  const scenario = (model) => ({
    model,
    ...(model === 'fem' ? { options: { elements: 32 } } : {}),
    bodies: [{ pose: { x: 1, y: 0.25, angle: 0 } }],
    flexures: [
      { length: 1, ei: 1, base: { body: -1, at: [0, 0], angle: 0 }, tip: { body: 0 } },
      { length: 1, ei: 1, base: { body: -1, at: [0, 0.5], angle: 0 }, tip: { body: 0 } },
    ],
    loads: [{ body: 0, at: [0.08, 0], force: [0, 2.448], moment: 0 }],
    probes: [{ body: 0, at: [0, 0] }],
  });
  const ex = solve(scenario('exact'));
  assert.equal(ex.status, 'converged', ex.message);
  assert.ok(ex.stable);
  const fe = solve(scenario('fem'));
  assert.equal(fe.status, 'converged', fe.message);
  const [a, b] = [ex.bodies[0].pose, fe.bodies[0].pose];
  assert.ok(Math.hypot(a.x - b.x, a.y - b.y) < 2e-4, `${JSON.stringify(a)} vs ${JSON.stringify(b)}`);
});
