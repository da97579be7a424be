// Strict input through the built package under Node (issue 32): every argument of the JS API
// rejects an unknown field with an Error whose `field` is its full path and whose message
// suggests the nearest known name. Run: node --test tests/node/strict.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const pkgDir = path.join(root, 'www', 'pkg');
const flexlab = await import(pathToFileURL(path.join(pkgDir, 'flexlab.js')).href);
flexlab.initSync({ module: fs.readFileSync(path.join(pkgDir, 'flexlab_bg.wasm')) });
const { solve, modes, loadPath, equilibria, rigStatics, RigTracker, linkageCurve } = flexlab;

/** fn() throws an Error whose message is `message` and whose field starts it. */
function rejects(fn, message) {
  let err;
  try {
    fn();
  } catch (e) {
    err = e;
  }
  assert.ok(err instanceof Error, `rejected: ${message}`);
  assert.equal(err.message, message);
  assert.equal(err.field, message.split(': ')[0]);
}

const flexure = { flexure: { length: 1, ei: 1 } };

test('the typos of issue 32', () => {
  rejects(() => solve({ segments: [flexure], laods: [{ segment: 0, at: [0, 0], force: [0, 1], moment: 0 }] }), 'laods: unknown field; did you mean loads?');
  rejects(() => solve({ segments: [{ flexure: { length: 1, ei: 1, EI: 5 } }] }), 'segments[0].flexure.EI: unknown field; did you mean ei?');
  rejects(() => solve({ modle: 'scm', segments: [flexure] }), 'modle: unknown field; did you mean model?');
  rejects(() => solve({ segments: [flexure], loads: [{ segment: 0, force: [0, 1], momnet: 3 }] }), 'loads[0].momnet: unknown field; did you mean moment?');
  // an undefined-valued field is absent, as in JS
  assert.equal(solve({ segments: [flexure], loads: undefined, typo: undefined }).status, 'converged');
});

test('one typo per object kind, both formats', () => {
  const chain = (extra) => ({ segments: [flexure], ...extra });
  rejects(() => solve(chain({ options: { mode: 3 } })), 'options.mode: unknown field; did you mean modes?');
  rejects(() => solve(chain({ base: { x: 0, angel: 1 } })), 'base.angel: unknown field; did you mean angle?');
  rejects(() => solve({ segments: [{ rigid: { length: 1, lenght: 2 } }, flexure] }), 'segments[0].rigid.lenght: unknown field; did you mean length?');
  rejects(() => solve({ segments: [{ flexure: { length: 1, section: { width: 1, thickness: 1 }, material: { E: 1, densty: 1 } } }] }), 'segments[0].flexure.material.densty: unknown field; did you mean density?');
  rejects(() => solve({ segments: [{ flexure: { length: 1, section: { widht: 1, thickness: 1 }, material: { E: 1 } } }] }), 'segments[0].flexure.section.widht: unknown field; did you mean width?');
  rejects(() => solve(chain({ probes: [{ segmetn: 0 }] })), 'probes[0].segmetn: unknown field; did you mean segment?');
  rejects(() => solve(chain({ tendon: { tension: 1, route: [{ segment: -1 }, { segment: 0, At: [0, 0] }] } })), 'tendon.route[1].At: unknown field; did you mean at?');
  rejects(() => solve(chain({ tendon: { tension: 1, route: [], anchor: 0 } })), 'tendon.anchor: unknown field; expected one of tension, route');
  const mech = (extra) => ({ bodies: [{ pose: { x: 1 } }], flexures: [{ length: 1, ei: 1, base: { body: -1 }, tip: { body: 0 } }], ...extra });
  rejects(() => solve(mech({ drivers: [] })), 'drivers: unknown field; did you mean drives?');
  rejects(() => solve(mech({ bodies: [{ pose: { x: 1, y: 0, theta: 0 } }] })), 'bodies[0].pose.theta: unknown field; expected one of x, y, angle');
  rejects(() => solve(mech({ flexures: [{ length: 1, ei: 1, base: { body: -1 }, tip: { body: 0, at: [0, 0] } }] })), 'flexures[0].tip.at: unknown field; expected body');
  rejects(() => solve(mech({ loads: [{ body: 0, momnet: 1 }] })), 'loads[0].momnet: unknown field; did you mean moment?');
});

test('options, previous results and the rig parameters', () => {
  const sc = { model: 'scm', segments: [flexure], loads: [{ segment: 0, force: [0, 0.5] }] };
  const r = solve(sc);
  assert.equal(solve(sc, r).status, 'converged', 'a whole previous result is fine');
  rejects(() => solve(sc, { model: 'scm', stat: r.state }), 'previous.stat: unknown field; did you mean state?');
  rejects(() => solve(sc, { model: 'scm', state: { q: r.state.q, Q: 1 } }), 'previous.state.Q: unknown field; did you mean q?');
  rejects(() => modes(sc, { counts: 2 }), 'options.counts: unknown field; did you mean count?');
  rejects(() => loadPath(sc, { max: 1, stpes: 5 }), 'options.stpes: unknown field; did you mean steps?');
  rejects(() => equilibria({ segments: [flexure] }, { maxAngle: 3 }), 'options.maxAngle: unknown field; did you mean max_angle?');
  rejects(() => rigStatics({ gravty: 9.8 }, [0.1, 0.1]), 'params.gravty: unknown field; did you mean gravity?');
  rejects(() => new RigTracker(null, { trajectory: { kind: 'circle', centre: [1, 0], radius: 0.02, period: 5 }, feedforward: 'hinge', dT: 0.01 }), 'options.dT: unknown field; did you mean dt?');
  rejects(() => linkageCurve({ lv: 0.1, link2: 1 }, null), 'params.link2: unknown field; did you mean link?');
});
