// Browser test of the Flexlab page (www/) against the wasm package in www/pkg.
// Debian chromium through playwright-core; no browser download. Run: npm test (here).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openBrowser, ready, settled as settledOn, numbersIn, artifacts, MODELS, framesWhileSolving, responsive } from './harness.mjs';

let h;
let page;
let problems; // console errors and page errors

before(async () => {
  h = await openBrowser();
  ({ page, problems } = await h.newPage({ viewport: { width: 1280, height: 900 } }));
  await page.goto(h.url);
  await ready(page);
});

after(async () => {
  await h?.close();
});

// ---------------------------------------------------------------- helpers

const attr = (sel, name) => page.locator(sel).getAttribute(name);
const text = (sel) => page.locator(sel).innerText();
const tableText = () => text('#table-body');
/** The pose and error columns of the table (without the state column). */
const tablePoses = () =>
  page.$$eval('#table-body tr', (rows) =>
    rows.map((r) => [...r.querySelectorAll('td:not([data-col="state"])')].map((td) => td.textContent).join(' ')));
const shapeD = (m) => attr(`#shape-${m}`, 'd');

/** Wait until the page has no pending solve and no drag tracking (then one more frame). */
const settled = () => settledOn(page, 10000);

async function handleCenter() {
  const box = await page.locator('#tip-handle').boundingBox();
  assert.ok(box, 'tip handle has a bounding box');
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

async function exactTipX() {
  return Number((await text('#row-exact td[data-col="x"]')).replace('−', '-'));
}

// ---------------------------------------------------------------- tests

test('page loads without console or page errors, version shown', async () => {
  const v = await text('#version');
  assert.match(v, /\d+\.\d+\.\d+/, `version readout: "${v}"`);
  assert.equal(await page.evaluate(() => window.flexlabDebug.solver.inWorker), true, 'solver runs in a worker');
  assert.deepEqual(problems, []);
});

test('the five model shapes, clamp, force arrow and handle are drawn; legend and table present', async () => {
  for (const m of MODELS) {
    const d = await shapeD(m);
    assert.ok(d && d.length > (m.startsWith('prb') ? 15 : 50) && /^M[\d.]+ [\d.]+L/.test(d), `shape-${m} has a path, got ${d?.slice(0, 40)}`);
    const box = await page.locator(`#shape-${m}`).boundingBox();
    assert.ok(box && box.width > 50, `shape-${m} is visible with a width, got ${JSON.stringify(box)}`);
    assert.ok(await page.locator(`#toggle-${m}`).isChecked(), `legend toggle for ${m} checked`);
    const row = await text(`#row-${m}`);
    assert.ok(numbersIn(row).length >= 3, `row-${m} shows numbers: "${row}"`);
    const ell = page.locator(`#ellipse-${m}`);
    assert.ok(await ell.isVisible(), `ellipse-${m} visible`);
  }
  // three distinct curves
  const ds = await Promise.all(MODELS.map(shapeD));
  assert.notEqual(ds[0], ds[2], 'exact and cc shapes differ for the default load');
  assert.ok(await page.locator('[data-testid="clamp"]').isVisible(), 'clamp drawn');
  assert.ok(await page.locator('#force-0').isVisible(), 'force arrow drawn');
  assert.match(await text('[data-testid="alpha"]'), /α = \|F\|L²\/EI = 2\.000/);
  assert.match(await text('#badges'), /stable/i);
  // the default preset is fy = 2 EI/L²: exact elastica tip near (0.8394, 0.4935)
  const row = numbersIn(await text('#row-exact'));
  assert.ok(Math.abs(row[0] - 0.8394) < 2e-3 && Math.abs(row[1] - 0.4935) < 2e-3, `exact tip ${row}`);
});

test('dragging the tip handle changes the load, the drawn shape and the table, at most one solve per frame', async () => {
  await settled();
  const d0 = await shapeD('exact');
  const t0 = await tableText();
  const fx0 = await page.inputValue('#in-fx');
  const stats0 = await page.evaluate(() => ({ ...window.flexlabDebug.stats }));
  const c = await handleCenter();
  const target = { x: c.x - 140, y: c.y - 60 };
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) {
    await page.mouse.move(c.x + ((target.x - c.x) * i) / 20, c.y + ((target.y - c.y) * i) / 20);
  }
  await page.mouse.up();
  await settled();
  const stats1 = await page.evaluate(() => ({ ...window.flexlabDebug.stats }));
  const d1 = await shapeD('exact');
  assert.notEqual(d1, d0, 'exact shape path changed after the drag');
  assert.notEqual(await shapeD('cc'), null);
  assert.notEqual(await tableText(), t0, 'table changed after the drag');
  assert.notEqual(await page.inputValue('#in-fx'), fx0, 'fx input follows the drag');
  const rounds = stats1.solveRounds - stats0.solveRounds;
  const frames = stats1.frames - stats0.frames;
  assert.ok(rounds > 0, 'the drag triggered solves');
  assert.ok(rounds <= frames, `solve rounds (${rounds}) never exceed animation frames (${frames})`);
  // the arrow head (handle) ends under the pointer
  const h = await handleCenter();
  const miss = Math.hypot(h.x - target.x, h.y - target.y);
  assert.ok(miss < 6, `handle ended ${miss.toFixed(1)} px from the pointer`);
  assert.equal(await page.locator('#message').isVisible(), false, 'no error message after a normal drag');
});

test('the focused handle moves the force with the arrow keys; the focus ring is visible', async () => {
  await page.click('#preset-vertical-load');
  await settled();
  await page.focus('#tip-handle');
  const ringOpacity = await page.evaluate(() => getComputedStyle(document.querySelector('#tip-handle .handle-ring')).opacity);
  assert.ok(Number(ringOpacity) > 0.5, `focus ring visible (opacity ${ringOpacity})`);
  const fy0 = Number(await page.inputValue('#in-fy'));
  const d0 = await shapeD('exact');
  const t0 = await tableText();
  await page.keyboard.press('ArrowUp');
  await settled();
  const fy1 = Number(await page.inputValue('#in-fy'));
  assert.ok(Math.abs(fy1 - fy0 - 0.1) < 1e-9, `ArrowUp raised fy by 0.1: ${fy0} -> ${fy1}`);
  assert.notEqual(await shapeD('exact'), d0, 'shape changed after ArrowUp');
  assert.notEqual(await tableText(), t0, 'table changed after ArrowUp');
  // PageUp turns the moment
  await page.keyboard.press('PageUp');
  await settled();
  assert.ok(Number(await page.inputValue('#in-m')) > 0, 'PageUp raised the moment');
  assert.ok(await page.locator('#moment-0').isVisible(), 'moment indication drawn');
  assert.deepEqual(problems, []);
});

test('a load the solver rejects shows the message and keeps the last good picture', async () => {
  await page.click('#preset-vertical-load');
  await settled();
  const ds0 = await Promise.all(MODELS.map(shapeD));
  const t0 = await tablePoses();
  await page.fill('#in-fx', '1e999'); // parses to Infinity: the solver must throw
  await page.press('#in-fx', 'Enter');
  await settled();
  const msg = page.locator('#message');
  await msg.waitFor({ state: 'visible', timeout: 5000 });
  const m = await msg.innerText();
  assert.match(m, /last good picture/i, `message: ${m}`);
  assert.match(m, /loads\[0\]\.force\[0\]/, `solver message names the field: ${m}`);
  assert.equal(await attr('#in-fx', 'aria-invalid'), 'true', 'fx input flagged invalid');
  assert.deepEqual(await Promise.all(MODELS.map(shapeD)), ds0, 'shapes unchanged');
  assert.deepEqual(await tablePoses(), t0, 'tip poses in the table unchanged');
  assert.match(await text('#row-exact'), /input rejected, last good shown/, 'rows flagged as stale');

  // text that is not a number: the page's own message, picture kept
  await page.fill('#in-fy', 'abc');
  await page.press('#in-fy', 'Enter');
  assert.match(await msg.innerText(), /fy is not a number/);
  assert.deepEqual(await Promise.all(MODELS.map(shapeD)), ds0, 'shapes unchanged after a non-number');

  // a preset recovers
  await page.click('#preset-pure-moment');
  await settled();
  assert.equal(await msg.isVisible(), false, 'message cleared after a good load');
  assert.notEqual(await shapeD('exact'), ds0[0], 'picture updated after recovery');
  const row = numbersIn(await text('#row-exact'));
  assert.ok(Math.abs(row[2] - 90) < 0.05, `pure moment π/2 bends the tip to 90°, got ${row[2]}`);
});

test('a huge load never freezes the page: message (not converged / timed out) or a converged picture', async () => {
  await page.click('#preset-vertical-load');
  await settled();
  const ds0 = await Promise.all(MODELS.map(shapeD));
  const t0 = await tablePoses();
  await page.fill('#in-fy', '1e6');
  await page.press('#in-fy', 'Enter');
  // the page keeps animating while the solver works (it runs in a worker)
  const frames = await framesWhileSolving(page);
  assert.ok(responsive(frames), `main thread stays responsive during the solve (${JSON.stringify(frames)}: frames drawn while it was in flight)`);
  await page.waitForFunction(() => !window.flexlabDebug.state.inFlight, null, { timeout: 20000 });
  await settled();
  const msg = page.locator('#message');
  if (await msg.isVisible()) {
    assert.match(await msg.innerText(), /last good picture/i);
    assert.deepEqual(await Promise.all(MODELS.map(shapeD)), ds0, 'shapes unchanged');
    assert.deepEqual(await tablePoses(), t0, 'tip poses unchanged');
    assert.match(await text('#badges'), /last good/i, 'the drawing is flagged');
  } else {
    // the core solved it: then the picture must have moved on, flagged stable
    assert.notDeepEqual(await Promise.all(MODELS.map(shapeD)), ds0);
    assert.match(await text('#row-exact'), /stable/);
  }
  // the page recovers
  await page.click('#preset-pure-moment');
  await settled();
  assert.equal(await msg.isVisible(), false, 'message cleared');
  const row = numbersIn(await text('#row-exact'));
  assert.ok(Math.abs(row[2] - 90) < 0.05, `solving again after the huge load (tip angle ${row[2]})`);
});

test('watchdog: a solver worker that hangs is terminated and restarted; the page says so, keeps its picture and solves again', async () => {
  await page.click('#preset-vertical-load');
  await settled();
  const ds0 = await Promise.all(MODELS.map(shapeD));
  const t0 = await tablePoses();
  // the next round the page sends carries a job that keeps the worker busy for 60 s without an
  // answer (the test hook of solver-worker.js), as a solve that hangs would
  const before = await page.evaluate(() => {
    const s = window.flexlabDebug.solver;
    const run = s.run.bind(s);
    window.__hangOnce = true;
    s.run = (jobs, o) => {
      if (!window.__hangOnce) return run(jobs, o);
      window.__hangOnce = false;
      return run([{ id: 'hang', hangMs: 60000 }, ...jobs], { ...o, inPage: false });
    };
    return { restarts: s.restarts, inWorker: s.inWorker };
  });
  assert.equal(before.inWorker, true, 'solving in a worker');
  const t = Date.now();
  await page.fill('#in-fy', '2.5');
  await page.press('#in-fy', 'Enter');
  // the page stays responsive while its worker hangs
  const frames = await framesWhileSolving(page);
  assert.ok(responsive(frames), `main thread responsive while the worker hangs (${JSON.stringify(frames)}: frames drawn while it was in flight)`);
  await page.waitForFunction((r) => window.flexlabDebug.solver.restarts === r + 1 && !window.flexlabDebug.state.inFlight, before.restarts, { timeout: 20000 });
  const waited = Date.now() - t;
  assert.ok(waited < 30000, `cut off by the watchdog, not by the hang's end (${waited} ms)`);
  const msg = page.locator('#message');
  await msg.waitFor({ state: 'visible' });
  assert.match(await msg.innerText(), /did not answer within 5 s/);
  assert.match(await text('#badges'), /solver timed out: last good picture shown/);
  assert.deepEqual(await Promise.all(MODELS.map(shapeD)), ds0, 'the last good shapes kept');
  assert.deepEqual(await tablePoses(), t0, 'and the numbers');
  assert.match(await text('#row-exact'), /timed out, last good shown/);
  // the new worker solves the next input
  await page.fill('#in-fy', '3');
  await page.press('#in-fy', 'Enter');
  await settled();
  assert.equal(await msg.isVisible(), false, 'message cleared');
  assert.equal(await page.evaluate(() => window.flexlabDebug.solver.restarts), before.restarts + 1, 'one restart');
  assert.equal(await page.evaluate(() => window.flexlabDebug.solver.inWorker), true, 'still in a worker');
  assert.notDeepEqual(await tablePoses(), t0, 'a new picture');
  assert.match(await text('#row-exact'), /stable/);
  const alpha = Number(await text('#alpha'));
  assert.equal(alpha, 3, 'at the load typed');
});

test('rectangular elastica preset: tip at 90°, note about leaving the unstable straight state', async () => {
  await page.click('#preset-rect-elastica');
  await settled();
  const row = numbersIn(await text('#row-exact'));
  assert.ok(Math.abs(row[2] - 90) < 0.05, `tip angle 90°, got ${row[2]}`);
  assert.ok(row[1] > 0.7, `stepped off toward +y (tip y ${row[1]})`);
  assert.match(await text('[data-testid="alpha"]'), /3\.438/);
  // the note: the straight branch loaded from rest ends at Euler's load π²/4, i.e. at
  // λ = (π²/4) / K(1/√2)² = 2.4674 / 3.4376 = 0.7178 of Bernoulli's load, and the solve
  // continued from the stable equilibrium reached by descent there
  const euler = Math.PI ** 2 / 4 / 3.4375929;
  const note = page.locator('#note details.model-note').filter({ hasText: 'fold or bifurcation' }).first();
  await note.waitFor({ state: 'attached' });
  const full = await note.evaluate((d) => d.textContent);
  assert.match(full, /Exact/, 'the exact model says so');
  assert.match(full, /descent/, 'says how it left the unstable straight state');
  const lam = Number(/λ = ([\d.]+)/.exec(full)?.[1]);
  assert.ok(Math.abs(lam - euler) < 5e-5, `note at λ = ${lam}, Euler's load at ${euler.toFixed(4)}`);
});

test('model toggles hide and show shapes', async () => {
  await page.uncheck('#toggle-cc');
  assert.equal(await page.locator('#shape-cc').isVisible(), false, 'cc hidden');
  assert.equal(await page.locator('#ellipse-cc').isVisible(), false, 'cc ellipse hidden');
  assert.ok(await page.locator('#shape-exact').isVisible(), 'exact still visible');
  await page.check('#toggle-cc');
  assert.ok(await page.locator('#shape-cc').isVisible(), 'cc visible again');
});

test('steel units: same picture in mm, N', async () => {
  await page.click('#preset-vertical-load');
  await settled();
  const xNondim = await exactTipX();
  await page.check('#units-steel');
  await settled();
  assert.match(await text('#unit-force-y'), /^N$/);
  assert.match(await text('#unit-moment'), /N·mm/);
  const fy = Number(await page.inputValue('#in-fy'));
  assert.ok(Math.abs(fy - (2 * 0.03088) / 0.03 ** 2) < 1e-3, `fy = 2 EI/L² in N, got ${fy}`);
  const xSteel = await exactTipX();
  assert.ok(Math.abs(xSteel - 30 * xNondim) < 2e-3, `tip x in mm ${xSteel} = 30 × ${xNondim}`);
  assert.match(await text('[data-testid="alpha"]'), /2\.000/);
  await page.check('#units-nondim');
  await settled();
});

test('no horizontal scroll at 360 px width; screenshots saved', async () => {
  await page.click('#preset-vertical-load');
  await settled();
  await page.locator('#tip-handle').blur();
  await page.screenshot({ path: path.join(artifacts, 'page.png'), fullPage: true });
  await page.setViewportSize({ width: 360, height: 780 });
  await settled();
  const [sw, cw] = await page.evaluate(() => [document.documentElement.scrollWidth, document.documentElement.clientWidth]);
  assert.ok(sw <= cw, `no horizontal scroll at 360 px (scrollWidth ${sw} > ${cw})`);
  await page.screenshot({ path: path.join(artifacts, 'page-360.png'), fullPage: true });
  await page.setViewportSize({ width: 1280, height: 900 });
  assert.deepEqual(problems, [], 'no console/page errors during the whole run');
});
