// Bending stress through the wasm JS API (issue 14): flexures given by `section` and
// `material` instead of `ei`, `stress: {max, at, safety_factor}` and `profile: {s, curvature,
// moment, stress}` on chain segments and mechanism flexures, the fast path and the generic
// path agreeing, and errors naming the field. The paper-002 flexure in SI: 30 mm long and
// wide, 0.4 mm thick, E = 193 GPa (grade 301 full-hard stainless), I = 1.6e-13 m⁴.
// Run: node --test tests/node/ (www/pkg from `make build`).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const jsPath = path.join(root, 'www', 'pkg', 'flexlab.js');
const wasmPath = path.join(root, 'www', 'pkg', 'flexlab_bg.wasm');
for (const f of [jsPath, wasmPath]) {
  if (!fs.existsSync(f)) throw new Error(`${f} not found: run \`make build\` first`);
}
const { initSync, solve } = await import(pathToFileURL(jsPath).href);
initSync({ module: fs.readFileSync(wasmPath) });

const L = 0.03, W = 0.03, T = 0.4e-3, E = 193e9, YIELD = 965e6;
const I = (W * T ** 3) / 12;
const EI = E * I;
const C = T / 2;
const paper = () => ({ length: L, section: { width: W, thickness: T }, material: { E, yield: YIELD } });

const close = (a, b, rel, what) => assert.ok(Math.abs(a - b) <= rel * Math.abs(b), `${what}: ${a} vs ${b}`);

test('a pure tip moment gives the uniform stress M c / I, with the safety factor', () => {
  const m = EI / L; // 1 rad at the tip
  for (const model of ['exact', 'scm', 'fem', 'prb']) {
    const r = solve({ model, segments: [{ flexure: paper() }], loads: [{ segment: 0, moment: m }] });
    assert.equal(r.status, 'converged');
    const seg = r.segments[0];
    const sigma = (m * C) / I;
    close(seg.stress.max, sigma, 1e-9, `${model} max`);
    close(seg.stress.safety_factor, YIELD / sigma, 1e-9, `${model} safety`);
    const p = seg.profile;
    assert.equal(p.s.length, seg.shape.x.length);
    for (const k of ['curvature', 'moment', 'stress']) assert.equal(p[k].length, p.s.length, k);
    for (const s of p.stress) close(s, sigma, 1e-9, `${model} stress`);
    close(p.s[p.s.length - 1], L, 1e-12, `${model} s at the tip`);
  }
});

test('a tip force: largest at the base, F L c / I at small load, |base moment| c / I at large', () => {
  const small = 1e-4 * EI / (L * L);
  let r = solve({ segments: [{ flexure: paper() }], loads: [{ segment: 0, force: [0, small] }] });
  assert.equal(r.segments[0].stress.at, 0);
  close(r.segments[0].stress.max, (small * L * C) / I, 1e-8, 'small load');
  const big = 5 * EI / (L * L);
  r = solve({ segments: [{ flexure: paper() }], loads: [{ segment: 0, force: [0, big] }] });
  assert.equal(r.segments[0].stress.at, 0);
  close(r.segments[0].stress.max, (Math.abs(r.base_moment) * C) / I, 1e-10, 'large load');
});

test('ei alone: curvature and moment, no stress; fast and generic paths agree', () => {
  const byEi = solve({ segments: [{ flexure: { length: L, ei: EI } }, { rigid: { length: 0.01 } }], loads: [{ segment: 1, force: [0, 1] }] });
  assert.equal(byEi.segments[0].stress, null);
  assert.equal(byEi.segments[0].profile.stress, null);
  assert.equal(byEi.segments[1].profile, null);
  close(byEi.segments[0].profile.moment[0], byEi.base_moment, 1e-9, 'base moment');
  // The section form takes the generic path; the same tip and moments.
  const bySection = solve({ segments: [{ flexure: paper() }, { rigid: { length: 0.01 } }], loads: [{ segment: 1, force: [0, 1] }] });
  close(bySection.tip.y, byEi.tip.y, 1e-12, 'tip');
  close(bySection.segments[0].profile.moment[0], byEi.segments[0].profile.moment[0], 1e-9, 'moment');
  // A chain (two flexures: the chain solver), as numbers through the fast codec.
  const chain = solve({ segments: [{ flexure: paper() }, { flexure: paper() }], loads: [{ segment: 1, force: [0, -0.5] }] });
  assert.equal(chain.status, 'converged');
  const p0 = chain.segments[0].profile, p1 = chain.segments[1].profile;
  close(p0.moment[p0.moment.length - 1], p1.moment[0], 1e-6, 'moment continuous at the joint');
  assert.ok(chain.segments[0].stress.max >= chain.segments[1].stress.max);
});

test('mechanism flexures carry stress and profiles', () => {
  const delta = 1e-5;
  const r = solve({
    model: 'exact',
    bodies: [{ pose: { x: L, y: 0, angle: 0 } }],
    flexures: [{ ...paper(), base: { body: -1 }, tip: { body: 0 } }],
    drives: [{ body: 0, y: delta, angle: 0 }],
  });
  assert.equal(r.status, 'converged');
  const f = r.flexures[0];
  close(f.stress.max, ((6 * EI * delta) / (L * L) * C) / I, 1e-4, 'guided beam end stress');
  assert.equal(f.profile.s.length, f.shape.x.length);
});

test('bad stiffness input names its field', () => {
  const cases = [
    [{ length: 1, ei: 1, section: { width: 1, thickness: 0.1 }, material: { E: 1 } }, 'segments[0].flexure.section'],
    [{ length: 1, section: { width: 1, thickness: 0.1 } }, 'segments[0].flexure.material'],
    [{ length: 1, material: { E: 1 } }, 'segments[0].flexure.section'],
    [{ length: 1, section: { width: 1, thickness: -0.1 }, material: { E: 1 } }, 'segments[0].flexure.section.thickness'],
    [{ length: 1, section: { width: 1, thickness: 0.1 }, material: { E: 0 } }, 'segments[0].flexure.material.E'],
  ];
  for (const [flexure, field] of cases) {
    assert.throws(() => solve({ segments: [{ flexure }] }), (e) => e.field === field && e.message.startsWith(`${field}:`), field);
  }
  assert.throws(
    () => solve({ bodies: [{ pose: { x: 1, y: 0, angle: 0 } }], flexures: [{ length: 1, ei: 1, material: { E: 1 }, base: { body: -1 }, tip: { body: 0 } }] }),
    (e) => e.field === 'flexures[0].material',
  );
});
