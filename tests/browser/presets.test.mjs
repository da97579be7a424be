// Every preset of the page (www/presets.js) converges to a stable equilibrium for all five
// models, in Node against the built package (www/pkg), with the exact scenarios the page sends.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const www = path.resolve(here, '..', '..', 'www');
const imp = (f) => import(pathToFileURL(path.join(www, f)).href);
const { initSync, solve } = await imp('pkg/flexlab.js');
initSync({ module: fs.readFileSync(path.join(www, 'pkg', 'flexlab_bg.wasm')) });
const { PRESETS } = await imp('presets.js');
const { MODELS } = await imp('models.js');
const { SYSTEMS, mechToSolver, resultToNondim } = await imp('units.js');
const { normaliseMech, formatJSON, parseMechJSON, padList, removeSegment, pointWorld, bbox, contains } = await imp('mechanism.js');

for (const preset of PRESETS) {
  test(`preset ${preset.id}: all five models converge, stable, inside the preset window`, () => {
    const mech = preset.mech();
    // the preset survives the page's own JSON round trip unchanged
    assert.deepEqual(parseMechJSON(formatJSON(mech)).mech, mech, 'JSON round trip');
    const report = [];
    for (const m of MODELS) {
      for (const sys of Object.values(SYSTEMS)) {
        const r = solve(mechToSolver(sys, mech, m.id, m.options));
        assert.equal(r.status, 'converged', `${preset.id} ${m.id} ${sys.id}: ${r.message}`);
        assert.equal(r.stable, true, `${preset.id} ${m.id} ${sys.id} stable`);
        const nd = resultToNondim(sys, r);
        if (sys.id === 'nondim') {
          const pts = nd.segments.flatMap((s) => s.shape.x.map((x, i) => [x, s.shape.y[i]]));
          const box = bbox(pts);
          if (preset.family !== 'single' && m.id !== 'prb') {
            assert.ok(contains(preset.view.world, box), `${preset.id} ${m.id}: shape ${JSON.stringify(box)} inside the window`);
          }
          const maj = Math.max(...nd.probes.map((p) => p.ellipse.major));
          report.push(`${m.id}: tip (${nd.tip.x.toFixed(2)}, ${nd.tip.y.toFixed(2)}) max major ${maj.toFixed(3)} → ${(maj * preset.view.ellipseScale).toFixed(2)} L`);
          // probe positions = end frame of the segment + (u, v)
          mech.probes.forEach((p, j) => {
            const w = pointWorld(mech, nd.segments, p);
            assert.ok(Math.hypot(w[0] - nd.probes[j].position[0], w[1] - nd.probes[j].position[1]) < 1e-9, 'probe position');
          });
        } else {
          // the same picture in any unit system
          const ref = resultToNondim(SYSTEMS.nondim, solve(mechToSolver(SYSTEMS.nondim, mech, m.id, m.options)));
          assert.ok(Math.abs(nd.tip.x - ref.tip.x) < 1e-6 && Math.abs(nd.tip.y - ref.tip.y) < 1e-6, `${m.id} units`);
          assert.ok(Math.abs(nd.probes[0].ellipse.major / ref.probes[0].ellipse.major - 1) < 1e-6, `${m.id} compliance units`);
        }
      }
    }
    console.log(`# ${preset.id}\n#   ${report.join('\n#   ')}`);
  });
}

test('mechanism helpers: pads, segment removal, structure errors', () => {
  const mech = PRESETS.find((p) => p.id === 'finger-closing').mech();
  const pads = padList(mech);
  assert.deepEqual(pads.map((p) => [p.probe, p.load]), [[0, 0], [1, 1]]);
  mech.loads.push({ segment: 3, at: [0, 0], force: [1, 0], moment: 0 });
  assert.deepEqual(padList(mech).map((p) => [p.probe, p.load]), [[0, 0], [1, 1], [null, 2]]);
  const { mech: m2, removed } = removeSegment(mech, 3);
  assert.deepEqual(removed, { loads: 2, probes: 1, route: 1, tendon: false });
  assert.equal(m2.segments.length, 3);
  assert.equal(m2.tendon.route.length, 3);
  assert.throws(() => parseMechJSON('{"segments": [ {"flexure": {"length": 1, "ei": 1}} '), /JSON syntax error.*line 1/);
  assert.throws(() => normaliseMech({ segments: [{ flexure: { length: 1, ei: 1 } }], probes: [{ segment: 2 }] }), /probes\[0\]\.segment: segment index 2 is out of range/);
  assert.throws(() => normaliseMech({ segments: [{ beam: {} }] }), /segments\[0\]: must have exactly one key/);
  const { notes } = normaliseMech({ model: 'scm', segments: [{ flexure: { length: 1, ei: 1 } }], colour: 'red' });
  assert.equal(notes.length, 2);
});
