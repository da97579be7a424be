// Browser test of the mechanism side of the page: the finger presets, the tendon slider,
// pad load handles, the editor and the scenario JSON. Debian chromium via playwright-core.
// Screenshots go to artifacts/browser/finger*.png. Run: npm test (here).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { openBrowser, watch, artifacts, frames, MODELS, repo, settled as pageSettled } from './harness.mjs';

/** One animation frame of the page: it has handled the input so far (pointer moves are paced
 * by the page's frames, not by a fixed sleep). */
const nextFrame = (p) => p.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(undefined))));

let h; // harness.mjs: the static server and chromium
let context;
let page;
const problems = [];

before(async () => {
  h = await openBrowser();
  ({ context, page } = await h.newPage({ viewport: { width: 1280, height: 900 } }, problems));
  await page.goto(h.url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
});

after(async () => {
  await h?.close();
});

// ---------------------------------------------------------------- helpers

const attr = (sel, name) => page.locator(sel).getAttribute(name);
const text = (sel) => page.locator(sel).innerText();
const shapes = () => Promise.all(MODELS.map((m) => attr(`#shape-${m}`, 'd')));
const ellipses = () =>
  page.$$eval('.model-ellipses ellipse', (es) => es.map((e) => `${e.id} ${e.getAttribute('rx')} ${e.getAttribute('ry')} ${e.getAttribute('transform')}`));
const complianceTable = () => text('#compliance-body');
const tipTable = () =>
  page.$$eval('#table-body tr', (rows) =>
    rows.map((r) => [...r.querySelectorAll('td:not([data-col="state"])')].map((td) => td.textContent).join(' ')));
const ui = () => page.evaluate(() => window.flexlabDebug.getUiState());
const stats = () => page.evaluate(() => ({ ...window.flexlabDebug.stats }));

/** The harness's settled (no pending solve, JSON check, tracking or drag) on this page. */
const settled = () => pageSettled(page);

async function loadPreset(id) {
  await page.click(`#preset-${id}`);
  await settled();
}

async function center(sel) {
  await page.locator(sel).scrollIntoViewIfNeeded();
  const box = await page.locator(sel).boundingBox();
  assert.ok(box, `${sel} has a bounding box`);
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** Every model row of the tip table says "stable". */
async function assertAllStable(what) {
  for (const m of MODELS) {
    const st = await text(`#row-${m} td[data-col="state"]`);
    assert.match(st, /stable/, `${what}: ${m} state "${st}"`);
    assert.doesNotMatch(st, /UNSTABLE|last good/, `${what}: ${m} state "${st}"`);
  }
}

async function shot(name) {
  await page.screenshot({ path: path.join(artifacts, name), fullPage: true });
}

// ---------------------------------------------------------------- tests

test('finger preset: a shape for every model, ellipses at both pads, tendon, table; no console errors', async () => {
  await loadPreset('finger-closing');
  const ds = await shapes();
  for (const [i, m] of MODELS.entries()) {
    assert.ok(ds[i] && ds[i].split('L').length > 3, `shape-${m} drawn: ${ds[i]?.slice(0, 40)}`);
    assert.ok(await page.locator(`#shape-${m}`).isVisible(), `shape-${m} visible`);
    for (const j of [0, 1]) {
      assert.ok(await page.locator(`#ellipse-${m}-${j}`).isVisible(), `ellipse ${m} at pad ${j + 1} visible`);
      const row = await text(`#c-${j}-${m}`);
      assert.match(row, /\d\.\d/, `compliance row probe ${j + 1} ${m}: "${row}"`);
    }
  }
  assert.equal(new Set(ds).size, MODELS.length, 'a different shape for every model');
  assert.ok(await page.locator('#tendon').isVisible(), 'tendon drawn');
  assert.ok(await page.locator('#pad-handle-0').isVisible() && await page.locator('#pad-handle-1').isVisible(), 'two pad handles');
  await assertAllStable('closing finger');
  // the finger curls toward +y: exact tip well above the base, tip angle past 90°
  const tip = (await text('#row-exact')).replace(/−/g, '-').match(/-?\d+\.\d+/g).map(Number);
  assert.ok(tip[1] > 5 && tip[2] > 90, `closing finger tip (${tip})`);
  // the view is fitted to the finger, not the 1.2 L window of the single flexure
  const u = await ui();
  assert.ok(u.world.x1 - u.world.x0 > 8, `world window ${JSON.stringify(u.world)}`);
  // rank-1 ellipses of the one-DOF-per-flexure models at the proximal pad are shown as such
  assert.match(await text('#c-0-cc td[data-col="min"]'), /rank 1/);
  assert.match(await text('#c-0-prb td[data-col="min"]'), /rank 1/);
  assert.match(await text('#c-0-exact td[data-col="max"]'), /ref\./);
  assert.match(await text('#c-1-scm td[data-col="max"]'), /%/);
  await shot('finger.png');
  assert.deepEqual(problems, []);
});

test('moving the tension slider (keyboard) changes shapes, ellipses and table; one solve round per frame at most', async () => {
  await loadPreset('finger-closing');
  // the slider reaches past full closure (both joints closed near T = 8.8, examples/closure.rs)
  assert.equal(await page.getAttribute('#tension-slider', 'max'), '10');
  const d0 = await shapes();
  const e0 = await ellipses();
  const c0 = await complianceTable();
  const t0 = await tipTable();
  const s0 = await stats();
  await page.focus('#tension-slider');
  for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowLeft'); // −0.30
  await settled();
  const s1 = await stats();
  const u = await ui();
  assert.ok(Math.abs(u.mech.tendon.tension - 2.2) < 1e-9, `tension 2.5 → 2.2, got ${u.mech.tendon.tension}`);
  assert.equal(await page.inputValue('#in-tension'), '2.2', 'number input follows the slider');
  const d1 = await shapes();
  for (const [i, m] of MODELS.entries()) assert.notEqual(d1[i], d0[i], `shape-${m} changed`);
  assert.notDeepEqual(await ellipses(), e0, 'ellipses changed');
  assert.notEqual(await complianceTable(), c0, 'compliance table changed');
  assert.notDeepEqual(await tipTable(), t0, 'tip table changed');
  const rounds = s1.solveRounds - s0.solveRounds;
  assert.ok(rounds > 0 && rounds <= s1.frames - s0.frames, `solve rounds ${rounds} ≤ frames ${s1.frames - s0.frames}`);
  assert.equal(s1.lastRoundModels, MODELS.length, 'every model solved in each round');
  // the number input drives the slider too
  await page.fill('#in-tension', '2.5');
  await page.press('#in-tension', 'Enter');
  await settled();
  assert.equal(await page.inputValue('#tension-slider'), '2.5');
  assert.deepEqual(await shapes(), d0, 'back to the preset picture');
  assert.deepEqual(problems, []);
});

test('dragging the distal pad handle with the mouse sets its load; live, warm-started, arrow head under the pointer', async () => {
  await loadPreset('finger-closing');
  const d0 = await shapes();
  const e0 = await ellipses();
  const c0 = await complianceTable();
  const f0 = (await ui()).mech.loads[1].force;
  const s0 = await stats();
  const c = await center('#pad-handle-1');
  const target = { x: c.x + 70, y: c.y + 40 };
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  const steps = 25;
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(c.x + ((target.x - c.x) * i) / steps, c.y + ((target.y - c.y) * i) / steps);
    await nextFrame(page);
  }
  // during the drag: the picture is live (solves happen while the button is still down)
  const mid = await stats();
  assert.ok(mid.solveRounds - s0.solveRounds >= 3, `solves during the drag (${mid.solveRounds - s0.solveRounds})`);
  await page.mouse.up();
  await settled();
  const s1 = await stats();
  const f1 = (await ui()).mech.loads[1].force;
  assert.notDeepEqual(f1, f0, `distal pad load changed: ${f0} → ${f1}`);
  assert.ok(f1[0] > f0[0], `dragged right: fx ${f1[0]}`);
  const d1 = await shapes();
  for (const [i, m] of MODELS.entries()) assert.notEqual(d1[i], d0[i], `shape-${m} changed`);
  assert.notDeepEqual(await ellipses(), e0, 'ellipses changed');
  assert.notEqual(await complianceTable(), c0, 'compliance table changed');
  assert.equal(await page.textContent('#load-title'), 'Load at pad 2', 'the load panel shows the dragged pad');
  const fxIn = Number(await page.inputValue('#in-fx'));
  assert.ok(Math.abs(fxIn - f1[0]) < 1e-8, `fx input shows the dragged load (${fxIn} vs ${f1[0]})`);
  const rounds = s1.solveRounds - s0.solveRounds;
  assert.ok(rounds <= s1.frames - s0.frames, `solve rounds ${rounds} ≤ frames ${s1.frames - s0.frames}`);
  const h = await center('#pad-handle-1');
  const miss = Math.hypot(h.x - target.x, h.y - target.y);
  assert.ok(miss < 6, `handle ended ${miss.toFixed(1)} px from the pointer`);
  assert.equal(await page.locator('#message').isVisible(), false, 'no error after the drag');
  // the window did not move during the drag
  assert.ok((await stats()).maxSolveMs < 4000, 'no solve round near the watchdog');
  await shot('finger-dragged.png');
  // keyboard on the focused handle, with a visible focus ring
  await page.focus('#pad-handle-0');
  const ring = await page.evaluate(() => getComputedStyle(document.querySelector('#pad-handle-0 .handle-ring')).opacity);
  assert.ok(Number(ring) > 0.5, `focus ring visible (${ring})`);
  assert.equal(await page.textContent('#load-title'), 'Load at pad 1', 'focus selects the pad');
  const fy0 = (await ui()).mech.loads[0].force[1];
  await page.keyboard.press('ArrowDown');
  await settled();
  const step = (await ui()).forceStep;
  assert.ok(Math.abs((await ui()).mech.loads[0].force[1] - (fy0 - step)) < 1e-12, 'ArrowDown lowers fy by one step');
  assert.match(await attr('#pad-handle-0', 'aria-label'), /Pad 1 force handle .*fy/);
  assert.deepEqual(problems, []);
});

test('a probe without a load gets one when its handle is dragged', async () => {
  await loadPreset('finger-closing');
  await page.click('#add-probe');
  await settled();
  const u0 = await ui();
  assert.equal(u0.mech.probes.length, 3);
  assert.equal(u0.mech.loads.length, 2, 'no load at the new probe yet');
  assert.ok(await page.locator('#ellipse-exact-2').isVisible(), 'ellipse at the new probe');
  assert.match(await text('#compliance-body'), /Probe 3/);
  const c = await center('#pad-handle-2');
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(c.x - 4 * i, c.y + 3 * i);
  await page.mouse.up();
  await settled();
  const u1 = await ui();
  assert.equal(u1.mech.loads.length, 3, 'a load was created at the probe');
  assert.deepEqual(u1.mech.loads[2].at, u1.mech.probes[2].at, 'at the probe point');
  assert.ok(u1.mech.loads[2].force[1] < 0, `dragged down: ${u1.mech.loads[2].force}`);
});

test('editing a segment length in the editor changes the picture; add and remove segments', async () => {
  await loadPreset('finger-closing');
  const d0 = await shapes();
  const t0 = await tipTable();
  const und0 = await attr('#view .undeformed', 'd');
  const inp = page.locator('[data-path="segments[3].rigid.length"]');
  assert.equal(await inp.inputValue(), '2.5');
  await inp.fill('3.5');
  await inp.press('Enter');
  await settled();
  assert.equal((await ui()).mech.segments[3].rigid.length, 3.5);
  const d1 = await shapes();
  for (const [i, m] of MODELS.entries()) assert.notEqual(d1[i], d0[i], `shape-${m} changed`);
  assert.notDeepEqual(await tipTable(), t0, 'tip table changed');
  assert.notEqual(await attr('#view .undeformed', 'd'), und0, 'undeformed chain changed');
  // EI of the first flexure, then a nudge with the arrow key
  const ei = page.locator('[data-path="segments[0].flexure.ei"]');
  await ei.fill('2');
  await settled();
  assert.equal((await ui()).mech.segments[0].flexure.ei, 2);
  await ei.press('ArrowUp');
  await settled();
  assert.ok(Math.abs((await ui()).mech.segments[0].flexure.ei - 2.1) < 1e-12, 'ArrowUp nudges EI');
  // add a flexure and a link: six segments, five models still converge
  await page.click('#add-flexure');
  await page.click('#add-rigid');
  await settled();
  assert.equal((await ui()).mech.segments.length, 6);
  assert.equal(await page.locator('#seg-list li').count(), 6);
  await assertAllStable('six segments');
  // remove the last one again
  await page.click('#seg-list li:last-child .remove');
  await settled();
  assert.equal((await ui()).mech.segments.length, 5);
  assert.equal(await page.locator('#message').isVisible(), false);
  // an invalid length: the solver names the field, the input is flagged, the picture kept
  const dBefore = await shapes();
  const len = page.locator('[data-path="segments[1].rigid.length"]');
  await len.fill('-1');
  await settled();
  const msg = await text('#message');
  assert.match(msg, /segments\[1\]\.rigid\.length/, `message names the field: ${msg}`);
  assert.match(msg, /last good picture/);
  assert.equal(await len.getAttribute('aria-invalid'), 'true', 'length input flagged');
  assert.deepEqual(await shapes(), dBefore, 'picture kept');
  await len.fill('3');
  await settled();
  assert.equal(await page.locator('#message').isVisible(), false, 'recovered');
  assert.deepEqual(problems, []);
});

test('routing points and probes: numeric edits and dragging on the drawing', async () => {
  await loadPreset('finger-closing');
  const tendon0 = await attr('#tendon', 'd');
  const d0 = await shapes();
  // numeric: move the base routing point further from the centre line (a longer moment arm)
  const v = page.locator('[data-path="tendon.route[0].at[1]"]');
  await v.fill('0.5');
  await settled();
  assert.notEqual(await attr('#tendon', 'd'), tendon0, 'tendon path changed');
  assert.notDeepEqual(await shapes(), d0, 'more curl with a longer moment arm');
  // drag mode
  await page.check('#edit-points');
  assert.ok(await page.locator('#route-handle-1').isVisible(), 'routing point handles shown');
  assert.equal(await page.locator('#pad-handle-0').isVisible(), false, 'force handles hidden while editing points');
  const route0 = (await ui()).mech.tendon.route[1].at;
  const c = await center('#route-handle-1');
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(c.x - 2 * i, c.y - 2 * i);
  await page.mouse.up();
  await settled();
  const route1 = (await ui()).mech.tendon.route[1].at;
  assert.notDeepEqual(route1, route0, `routing point moved: ${route0} → ${route1}`);
  assert.equal(await page.inputValue('[data-path="tendon.route[1].at[1]"]'), String(route1[1]), 'editor follows the drag');
  // a probe drag moves its pad load with it
  const p0 = (await ui()).mech.probes[1].at;
  const pc = await center('#probe-handle-1');
  await page.mouse.move(pc.x, pc.y);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) await page.mouse.move(pc.x + 3 * i, pc.y);
  await page.mouse.up();
  await settled();
  const u = await ui();
  assert.notDeepEqual(u.mech.probes[1].at, p0, 'probe moved');
  assert.deepEqual(u.mech.loads[1].at, u.mech.probes[1].at, 'its load moved with it');
  // keyboard on a focused routing point
  const r2 = (await ui()).mech.tendon.route[2].at;
  await page.focus('#route-handle-2');
  assert.match(await attr('#route-handle-2', 'aria-label'), /Tendon routing point 3/);
  await page.keyboard.press('ArrowUp');
  await settled();
  assert.notDeepEqual((await ui()).mech.tendon.route[2].at, r2, 'ArrowUp moved the routing point');
  await page.uncheck('#edit-points');
  assert.deepEqual(problems, []);
});

test('scenario JSON: broken JSON gives a clear message and keeps the picture; valid JSON applies', async () => {
  await loadPreset('finger-closing');
  await page.click('#json-details summary');
  const box = page.locator('#scenario-json');
  const json = await box.inputValue();
  assert.match(json, /"tendon": \{/);
  assert.deepEqual(JSON.parse(json).segments.length, 4, 'the JSON is the mechanism');
  const d0 = await shapes();
  const u0 = await ui();
  const broken = json.replace('"segments": [', '"segments": [ {"flexure": {"length": 1 ');
  await box.fill(broken);
  await page.click('#json-apply');
  const err = page.locator('#json-error');
  await err.waitFor({ state: 'visible', timeout: 3000 });
  const m = await err.innerText();
  assert.match(m, /JSON syntax error/, m);
  assert.match(m, /line \d+/, `says where: ${m}`);
  assert.match(m, /unchanged/, m);
  assert.equal(await box.getAttribute('aria-invalid'), 'true');
  await settled();
  assert.deepEqual(await shapes(), d0, 'picture unchanged');
  assert.deepEqual((await ui()).mech, u0.mech, 'mechanism unchanged');
  await shot('finger-json-error.png');
  // structurally wrong JSON: named by the page
  await box.fill('{"segments": [{"beam": {"length": 1}}]}');
  await page.click('#json-apply');
  assert.match(await err.innerText(), /segments\[0\]: must have exactly one key/);
  assert.deepEqual(await shapes(), d0, 'picture unchanged');
  // valid JSON that the solver rejects: its message, field named, picture kept
  const bad = JSON.parse(json);
  bad.tendon.tension = -1;
  await box.fill(JSON.stringify(bad, null, 2));
  await page.click('#json-apply');
  await settled();
  assert.match(await text('#message'), /tendon\.tension: must be >= 0/);
  assert.match(await err.innerText(), /solver rejected/);
  assert.deepEqual(await shapes(), d0, 'picture unchanged');
  // a good scenario: a single flexure with a tip moment, applied; the view re-fits
  await box.fill(JSON.stringify({ segments: [{ flexure: { length: 2, ei: 1 } }], loads: [{ segment: 0, moment: 0.5 }], probes: [{ segment: 0 }] }));
  await page.click('#json-apply');
  await settled();
  assert.equal(await err.isVisible(), false, 'no error');
  assert.equal(await page.locator('#message').isVisible(), false, 'no solver error');
  const u = await ui();
  assert.equal(u.mech.segments.length, 1);
  assert.ok(u.world.x1 - u.world.x0 < 6, `window fitted to the 2 L flexure: ${JSON.stringify(u.world)}`);
  assert.notDeepEqual(await shapes(), d0);
  assert.deepEqual(problems, []);
});

test('a tension with no equilibrium: clear message, last good picture kept, page responsive, recovers', async () => {
  await loadPreset('finger-closing');
  const d0 = await shapes();
  const c0 = await complianceTable();
  await page.fill('#in-tension', '10');
  await page.press('#in-tension', 'Enter');
  const frames = await page.evaluate(async () => {
    let n = 0;
    const t = performance.now();
    while (performance.now() - t < 500) {
      await new Promise((r) => requestAnimationFrame(r));
      n++;
    }
    return n;
  });
  assert.ok(frames >= 10, `the page keeps animating while the worker solves (${frames} frames in 500 ms)`);
  await page.waitForFunction(() => !window.flexlabDebug.state.inFlight && !window.flexlabDebug.state.dirty, null, { timeout: 30000 });
  await settled();
  const msg = await text('#message');
  if (await page.locator('#message').isVisible()) {
    assert.match(msg, /last good picture/, msg);
    assert.match(msg, /no exact equilibrium|took too long/, msg);
    assert.deepEqual(await shapes(), d0, 'shapes unchanged');
    assert.equal(await complianceTable(), c0, 'table unchanged');
    assert.match(await text('#badges'), /last good picture/);
  } else {
    await assertAllStable('a core that solves T = 10');
  }
  await page.fill('#in-tension', '2.5');
  await page.press('#in-tension', 'Enter');
  await settled();
  assert.equal(await page.locator('#message').isVisible(), false, 'recovered');
  assert.deepEqual(await shapes(), d0, 'the preset picture again');
  assert.deepEqual(problems, []);
});

test('slack and three-link presets: converge, stable, drawn; the view is fitted to each', async () => {
  await loadPreset('finger-slack');
  await assertAllStable('slack finger');
  const tip = (await text('#row-exact')).replace(/−/g, '-').match(/-?\d+\.\d+/g).map(Number);
  assert.ok(tip[1] < -3, `the slack finger hangs down (tip y ${tip[1]})`);
  assert.equal(await page.locator('#tendon').getAttribute('class'), 'tendon slack');
  await shot('finger-slack.png');
  await loadPreset('finger-three');
  await assertAllStable('three-link finger');
  assert.equal(await page.locator('#compliance-body tr.probe-head').count(), 3, 'three probes in the table');
  for (const m of MODELS) for (const j of [0, 1, 2]) assert.ok(await page.locator(`#ellipse-${m}-${j}`).isVisible());
  await shot('finger-three.png');
  // switching models off and on
  await page.uncheck('#toggle-prb');
  await page.uncheck('#toggle-fem');
  assert.equal(await page.locator('#shape-prb').isVisible(), false);
  assert.equal(await page.locator('#ellipse-prb-0').isVisible(), false);
  await page.focus('#tension-slider');
  await page.keyboard.press('ArrowRight');
  await settled();
  assert.equal((await stats()).lastRoundModels, MODELS.length - 2, 'hidden models are not solved');
  await page.check('#toggle-prb');
  await page.check('#toggle-fem');
  await settled();
  assert.equal((await stats()).lastRoundModels, MODELS.length);
  await assertAllStable('three-link finger, all models back');
  assert.deepEqual(problems, []);
});

test('the view stays fixed while dragging, grows after an interaction that left it, fits on demand', async () => {
  await loadPreset('finger-slack');
  const w0 = (await ui()).world;
  // drag the slider with the mouse from 0 to its far right: no re-fit while the button is down
  const sl = await page.locator('#tension-slider').boundingBox();
  await page.mouse.move(sl.x + 4, sl.y + sl.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 15; i++) {
    await page.mouse.move(sl.x + 4 + ((sl.width - 8) * i) / 15, sl.y + sl.height / 2);
    await nextFrame(page);
    assert.deepEqual((await ui()).world, w0, 'window fixed during the slider drag');
  }
  await page.mouse.up();
  await settled();
  const u1 = await ui();
  assert.ok(u1.mech.tendon.tension > 3.9, `tension at the slider's end: ${u1.mech.tendon.tension}`);
  assert.ok(u1.world.x0 < w0.x0 && u1.world.x0 < -3, `window grew to the curled finger: ${JSON.stringify(u1.world)}`);
  assert.ok(u1.world.x1 >= w0.x1 && u1.world.y0 <= w0.y0, 'grown, never shrunk');
  // Fit view: a window around everything drawn (shapes of all shown models, undeformed chain), padded
  await page.click('#fit-view');
  const u2 = await ui();
  const box = await page.evaluate(() => {
    const pts = Object.values(window.flexlabDebug.state.models).flatMap((e) => e.nd.segments.flatMap((s) => s.shape.x.map((x, i) => [x, s.shape.y[i]])));
    return { x0: Math.min(...pts.map((p) => p[0])), x1: Math.max(...pts.map((p) => p[0])), y0: Math.min(...pts.map((p) => p[1])), y1: Math.max(...pts.map((p) => p[1])) };
  });
  const w = u2.world;
  assert.ok(w.x0 < box.x0 && w.x1 > box.x1 && w.y0 < box.y0 && w.y1 > box.y1, `fitted window ${JSON.stringify(w)} contains ${JSON.stringify(box)}`);
  assert.ok(w.x1 - w.x0 < 1.5 * Math.max(box.x1 - box.x0, box.y1 - box.y0), 'and is not much larger');
  await settled();
  await assertAllStable('curled slack finger');
});

test('the whole UI state is one serialisable object: get, JSON round trip, set restores the picture', async () => {
  await loadPreset('finger-three');
  await page.uncheck('#toggle-cc');
  await page.focus('#tension-slider');
  await page.keyboard.press('ArrowLeft');
  await settled();
  const d0 = await shapes();
  const saved = JSON.stringify(await ui());
  await loadPreset('vertical-load');
  assert.notDeepEqual(await shapes(), d0);
  await page.evaluate((s) => window.flexlabDebug.setUiState(JSON.parse(s)), saved);
  await settled();
  assert.deepEqual(await shapes(), d0, 'same picture after restoring the state');
  assert.equal(await page.locator('#toggle-cc').isChecked(), false, 'toggles restored');
  assert.equal(JSON.stringify(await ui()), saved, 'same state');
  await page.check('#toggle-cc');
  await settled();
});

test("README's finger figures: the preset's 8.354 and, with the test's load typed (T = 1.5, middle pad unloaded), the Checks table's 6.1741 / 6.1831 / 6.1742", async () => {
  const readme = fs.readFileSync(path.join(repo, 'README.md'), 'utf8');
  const row = readme.split('\n').find((l) => l.startsWith('| finger, tendon pulled: SCM-3 / FEM-16 / exact, middle pad max compliance |'));
  assert.ok(row, 'the Checks row of the finger');
  const [scmR, femR, exactR] = row.split('|')[2].trim().split(' / ').slice(0, 3).map((t) => t.trim().split(' ')[0]);
  const prose = readme.match(/exact middle pad's max compliance is ([\d.]+) L³\/EI\s+\(SCM-3 ([\d.]+)\)/);
  assert.ok(prose, "the README says which load the preset is and quotes its figure");
  const major = () => page.evaluate(() => Object.fromEntries(Object.entries(window.flexlabDebug.state.models).map(([k, v]) => [k, v.nd.probes[0].ellipse.major])));
  // as shown at the README's digits
  const at = (v, shown) => v.toFixed(shown.split('.')[1].length);
  await loadPreset('finger-closing');
  let c = await major();
  assert.equal(at(c.exact, prose[1]), prose[1], `preset, exact middle pad: ${c.exact}`);
  assert.equal(at(c.scm, prose[2]), prose[2], `preset, SCM-3 middle pad: ${c.scm}`);
  assert.ok((await page.locator('#c-0-exact td').first().innerText()).startsWith(prose[1]), 'the table shows it');
  // the test's load (tests/chain.rs finger: tension 1.5, one pad load (0, −0.05) at the distal pad)
  await page.fill('#in-tension', '1.5');
  await page.press('#in-tension', 'Enter');
  await settled();
  await page.selectOption('#load-target', '0');
  await page.fill('#in-fy', '0');
  await page.press('#in-fy', 'Enter');
  await settled();
  const mm = await page.evaluate(() => window.flexlabDebug.state.shownMech);
  assert.equal(mm.tendon.tension, 1.5);
  assert.deepEqual(mm.loads.map((l) => l.force), [[0, 0], [0, -0.05]]);
  c = await major();
  assert.equal(at(c.scm, scmR), scmR, `SCM-3: ${c.scm} vs README ${scmR}`);
  assert.equal(at(c.fem, femR), femR, `FEM-16: ${c.fem} vs README ${femR}`);
  assert.equal(at(c.exact, exactR), exactR, `exact: ${c.exact} vs README ${exactR}`);
  assert.deepEqual(problems, []);
});

test('steel units on the finger; dark theme and 360 px screenshots; no horizontal scroll', async () => {
  await loadPreset('finger-closing');
  const x0 = Number((await text('#row-exact td[data-col="x"]')).replace('−', '-'));
  await page.check('#units-steel');
  await settled();
  const x1 = Number((await text('#row-exact td[data-col="x"]')).replace('−', '-'));
  assert.ok(Math.abs(x1 - 30 * x0) < 0.01, `tip x in mm ${x1} = 30 × ${x0}`);
  assert.equal(await page.inputValue('[data-path="segments[1].rigid.length"]'), '90', 'link length 3 L = 90 mm');
  assert.match(await text('#unit-tension'), /^N$/);
  await page.check('#units-nondim');
  await settled();
  await page.setViewportSize({ width: 360, height: 780 });
  await settled();
  const [sw, cw] = await page.evaluate(() => [document.documentElement.scrollWidth, document.documentElement.clientWidth]);
  assert.ok(sw <= cw, `no horizontal scroll at 360 px (scrollWidth ${sw} > ${cw})`);
  await shot('finger-360.png');
  await page.setViewportSize({ width: 1280, height: 900 });
  const dark = await h.browser.newContext({ viewport: { width: 1280, height: 900 }, colorScheme: 'dark' });
  const p2 = await dark.newPage();
  watch(p2, problems);
  await p2.goto(h.url);
  await p2.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  await p2.click('#preset-finger-closing');
  await p2.waitForFunction(() => !window.flexlabDebug.state.inFlight && !window.flexlabDebug.state.dirty);
  await frames(p2); // the settled state drawn
  await p2.screenshot({ path: path.join(artifacts, 'finger-dark.png'), fullPage: false });
  await dark.close();
  assert.deepEqual(problems, [], 'no console/page errors during the whole run');
});
