// Browser test of the stages-and-pivots page (www/mechanisms.html): every preset converges and
// is drawn, a drag in force mode moves the stage, drive mode draws the reaction arrow and gives
// the parallelogram's 24 EI/L³ at a small displacement, the arrow keys step the handle, the
// force–displacement sweep, the one-coordinate models disabled, no console errors, 390 px wide.
// Debian chromium through playwright-core; no browser download.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, frames, centre, drag, mechanismsSolved } from './harness.mjs';

let h; // harness.mjs: the static server and chromium
let page;
const problems = [];

/** Wait until the page has solved its current drag and drawn it. */
const solved = (p = page, timeout = 30000) => mechanismsSolved(p, timeout);

/** The exact model's row data (numbers). */
const exactRow = async () => page.evaluate(() => {
  const d = /** @type {HTMLElement} */ (document.querySelector('#tbody tr[data-model="exact"]')).dataset;
  return Object.fromEntries(Object.entries(d).map(([k, v]) => [k, v !== '' && Number.isFinite(Number(v)) ? Number(v) : v]));
});

before(async () => {
  h = await openBrowser();
  ({ page } = await h.newPage({ viewport: { width: 1280, height: 900 } }, problems));
  const t0 = Date.now();
  await page.goto(`${h.url}mechanisms.html`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved();
  console.log(`# mechanisms page ready in ${Date.now() - t0} ms`);
});

after(async () => {
  await h?.close();
});

test('every preset converges in every model shown and is drawn (flexures of each model, bodies, ground)', async () => {
  const ids = await page.$$eval('#presets button', (bs) => bs.map((b) => b.dataset.preset));
  // (issue 29: 'compound', two parallelograms in series, is now labelled so; 'folded' is the
  // compound design whose parasitic motion cancels)
  assert.deepEqual(ids, ['fixed-guided', 'parallelogram', 'compound', 'folded', 'cross-axis', 'four-bar', 'bistable']);
  await page.check('#model-fem');
  // (the bistable beam: its own test below; not every model reaches it today)
  for (const id of ids.filter((i) => i !== 'bistable')) {
    await page.click(`[data-preset="${id}"]`);
    await solved();
    const rows = await page.$$eval('#tbody tr', (rs) => rs.map((r) => ({ model: r.dataset.model, error: r.dataset.error, stable: r.dataset.stable })));
    assert.deepEqual(rows.map((r) => r.model), ['exact', 'scm', 'prb3r', 'fem'], `${id}: the rows`);
    for (const r of rows) assert.equal(r.error, 'false', `${id} ${r.model}: converged`);
    const nFlex = await page.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.results.exact.result.flexures.length);
    for (const m of ['exact', 'scm', 'prb3r', 'fem']) {
      assert.equal(await page.locator(`#svg path.shape[data-model="${m}"]`).count(), nFlex, `${id}: ${m}'s flexures drawn`);
    }
    assert.ok(await page.locator('#svg rect.body.stage').count() === 1, `${id}: the stage drawn`);
    assert.ok(await page.locator('#svg rect.ground-block').count() >= 1, `${id}: the ground drawn`);
    assert.ok(await page.locator('#svg ellipse.ellipse').count() >= 1, `${id}: compliance ellipses`);
    assert.equal(await page.locator('#error').isHidden(), true, `${id}: no error shown`);
  }
  await page.uncheck('#model-fem');
  await page.click('[data-preset="parallelogram"]');
  await solved();
});

test('cc and prb are offered disabled, with the reason', async () => {
  for (const m of ['cc', 'prb']) {
    assert.equal(await page.locator(`#model-${m}`).isDisabled(), true);
    assert.match(await page.locator(`label[for="model-${m}"]`).innerText(), /one coordinate per flexure cannot close a loop/);
  }
});

test('a drag in force mode moves the stage and draws the force arrow', async () => {
  await page.click('[data-preset="parallelogram"]');
  await solved();
  const before = await exactRow();
  assert.ok(await page.locator('[data-testid="force-arrow"]').count() === 1, 'the force arrow');
  const c = await centre(page, '[data-testid="handle"]');
  await drag(page, c, { x: c.x, y: c.y + 80 }, 12);
  await solved();
  const after = await exactRow();
  assert.ok(after.dy < before.dy - 0.05, `the stage went down: ${before.dy} → ${after.dy}`);
  assert.equal(after.mode, 'force');
});

test('the arrow keys step the handle (0.01 L; Shift 0.05 L)', async () => {
  await page.click('#reset');
  await solved();
  await page.focus('#view');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Shift+ArrowRight');
  await solved();
  const d = await page.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.state.s.d);
  assert.ok(Math.abs(d[0] - 0.05) < 1e-12 && Math.abs(d[1] - 0.02) < 1e-12, `offset ${d}`);
  const r = await exactRow();
  assert.ok(r.dy > 0.015 && r.dy < 0.025, `the stage followed: dy = ${r.dy}`);
});

test('drive mode: the reaction arrow, and the parallelogram\u2019s reaction ≈ 24 EI/L³ · δ at a small δ', async () => {
  await page.click('#reset');
  await page.check('#drive');
  await solved();
  await page.focus('#view');
  await page.keyboard.press('ArrowUp'); // δ = 0.01 L
  await solved();
  const r = await exactRow();
  assert.equal(r.mode, 'drive');
  assert.ok(Math.abs(r.dy - 0.01) < 1e-9, `the drive holds y: ${r.dy}`);
  const want = 24 * 0.01;
  assert.ok(Math.abs(r.fy - want) < 0.01 * want, `reaction ${r.fy} vs 24 δ = ${want}`);
  assert.ok(Math.abs(r.stiffness - 24) < 0.3, `stiffness along the drive ${r.stiffness}`);
  assert.equal(await page.locator('[data-testid="reaction-arrow"]').count(), 1, 'the reaction arrow');
  assert.equal(await page.locator('[data-testid="force-arrow"]').count(), 0);
  // a larger drive: the drop grows like (3/5) δ²/L per flexure pair
  for (let i = 0; i < 9; i++) await page.keyboard.press('ArrowUp');
  await solved();
  const r2 = await exactRow();
  assert.ok(Math.abs(r2.dy - 0.1) < 1e-9);
  assert.ok(Math.abs(r2.dx + 0.6 * 0.01) < 0.001, `drop ${r2.dx} vs −(3/5) δ² = −0.006`);
  await page.uncheck('#drive');
  await solved();
});

test('the force–displacement sweep: 25 steps of the exact model, solid where stable', async () => {
  await page.click('[data-preset="parallelogram"]');
  await solved();
  await page.waitForFunction(() => document.querySelector('#fd-plot')?.dataset.state === 'done', null, { timeout: 30000 });
  assert.equal(await page.locator('#fd-plot').getAttribute('data-points'), '26');
  assert.ok(await page.locator('#fd-plot path.fl-series').count() >= 1, 'a curve');
});

test('a solve that does not converge: the message next to the table, the last good picture kept', async () => {
  await page.click('[data-preset="parallelogram"]');
  await page.check('#drive');
  await solved();
  const before = await page.locator('#svg path.shape[data-model="exact"]').evaluateAll((ps) => ps.map((p) => p.getAttribute('d')));
  // a drive beyond reach (the stage 1.2 L up on flexures of length L; past the page's drag limit)
  await page.evaluate(() => {
    const m = /** @type {any} */ (window).flexlabMechanisms;
    m.state.s.d = [0, 1.2];
    m.request();
  });
  await solved(page, 60000);
  assert.equal(await page.locator('#error').isVisible(), true);
  assert.match(await page.locator('#error').innerText(), /Not converged — Exact: .+last equilibrium found/);
  const after = await page.locator('#svg path.shape[data-model="exact"]').evaluateAll((ps) => ps.map((p) => p.getAttribute('d')));
  assert.deepEqual(after, before, 'the exact shapes of the last good solve are still drawn');
  assert.match(await page.locator('#tbody tr[data-model="exact"]').innerText(), /not converged/);
  await page.click('#reset');
  await solved();
  assert.equal(await page.locator('#error').isHidden(), true, 'the message goes with a good solve');
  await page.uncheck('#drive');
  await solved();
});

test('bistable beam: pre-compressed and buckled up, its force–displacement S-curve with the negative-stiffness part dashed', async () => {
  await page.click('[data-preset="bistable"]');
  await page.check('#drive');
  await solved(page, 60000);
  // the upper stable state: the exact beam's middle at y ≈ 0.2802 L with (almost) no drive force
  // (the preset's home; small-deflection theory: sqrt(8 δ L)/π = 0.2847 L), the axial force just
  // above the clamped–clamped Euler load 4π² EI/(2L)² = π²
  const r = await exactRow();
  assert.equal(r.error, 'false');
  assert.equal(r.stable, 'true');
  assert.ok(Math.abs(r.y - 0.2802) < 1e-9, `the middle is driven to 0.2802: ${r.y}`);
  assert.ok(Math.abs(r.fy) < 0.1, `no force at the stable state: ${r.fy}`);
  const axial = await page.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.results.exact.readout.axial);
  assert.ok(axial > Math.PI ** 2 && axial < 1.05 * Math.PI ** 2, `axial force ${axial} just above π²`);
  await page.waitForFunction(() => document.querySelector('#fd-plot')?.dataset.state === 'done', null, { timeout: 90000 });
  const c = JSON.parse(await page.locator('#fd-plot').getAttribute('data-curve'));
  const fem = c.fem, ex = c.exact;
  assert.equal(fem.x.filter((v) => v !== null).length, 49, 'FEM-16 follows every step');
  assert.equal(ex.x.filter((v) => v !== null).length, 49, 'the exact elastica follows every step');
  // S-shape: zero at the middle, a negative-stiffness stretch through it, peaks of opposite sign
  const mid = fem.x.findIndex((x) => x !== null && Math.abs(x) < 1e-9);
  assert.ok(mid > 0 && Math.abs(fem.y[mid]) < 1e-6, `zero force at y = 0: ${fem.y[mid]}`);
  assert.equal(fem.stable[mid], true, 'stable under the drive (the solver)');
  assert.equal(fem.solid[mid], false, 'the middle is dashed (negative stiffness)');
  assert.ok(fem.y[mid - 4] < 0 && fem.y[mid + 4] > 0, 'the force falls through zero as the middle goes down');
  const lo = Math.min(...fem.y), hi = Math.max(...fem.y);
  assert.ok(lo < -6 && hi > 6 && Math.abs(lo + hi) < 0.3, `peaks ${lo}, ${hi}: opposite and equal`);
  // near the stable states the stiffness is positive (solid)
  assert.equal(fem.solid[1], true);
  assert.equal(fem.solid[fem.solid.length - 2], true);
  // the exact elastica: through zero at the middle on the same line as FEM-16
  const k = ex.x.findIndex((x) => x !== null && Math.abs(x) < 1e-9);
  assert.ok(k > 0 && Math.abs(ex.y[k]) < 1e-6, 'the exact curve through zero at the middle');
  for (let i = 0; i < ex.x.length; i++) {
    if (ex.y[i] === null || fem.y[i] === null || Math.abs(ex.x[i]) > 0.2) continue;
    assert.ok(Math.abs(ex.y[i] - fem.y[i]) < 0.03 * Math.abs(fem.y[i]) + 0.02, `exact ${ex.y[i]} vs FEM-16 ${fem.y[i]} at y = ${ex.x[i]}`);
  }
  assert.ok(Number(await page.locator('#fd-plot').getAttribute('data-unstable')) > 5, 'dashed points');
  assert.ok(await page.locator('#fd-plot path.fl-series').count() >= 3, 'curves drawn');
  // a drag down by the keyboard: the drive now pulls the middle down against the beam (f_y < 0),
  // past the bifurcation (d ≈ −0.007 L) in FEM-16 and in the exact elastica
  await page.check('#model-fem');
  await solved(page, 60000);
  await page.focus('#view');
  for (let i = 0; i < 2; i++) await page.keyboard.press('ArrowDown');
  await solved(page, 60000);
  const fr = await page.evaluate(() => Object.fromEntries(Object.entries(/** @type {HTMLElement} */ (document.querySelector('#tbody tr[data-model="fem"]')).dataset)));
  assert.equal(fr.error, 'false');
  assert.ok(Math.abs(Number(fr.y) - 0.2602) < 1e-9 && Number(fr.fy) < -6, `FEM-16 driven to 0.2602, reaction ${fr.fy}`);
  // on the second-mode branch: negative stiffness, the slope of the S-curve's middle (≈ −27 EI/L³)
  const slope = (fem.y[mid + 4] - fem.y[mid - 4]) / (fem.x[mid + 4] - fem.x[mid - 4]);
  assert.ok(slope < -20 && Math.abs(Number(fr.stiffness) - slope) < 0.1 * Math.abs(slope), `stiffness ${fr.stiffness} vs the curve's slope ${slope}`);
  const r2 = await exactRow();
  assert.equal(r2.error, 'false');
  assert.ok(Math.abs(r2.y - 0.2602) < 1e-9 && r2.fy < -6, `exact driven to 0.2602, reaction ${r2.fy}`);
  await page.uncheck('#model-fem');
  // force mode: no load, the beam stays up (the preset's warm start picks the upper branch)
  await page.click('#reset');
  await page.uncheck('#drive');
  await solved(page, 60000);
  const r3 = await exactRow();
  assert.equal(r3.error, 'false');
  assert.ok(Math.abs(r3.y - 0.2802) < 1e-3, `force mode, no load: the upper stable state ${r3.y}`);
  await page.click('[data-preset="parallelogram"]');
  await solved();
});

test('no console errors; 390 px wide: no horizontal scroll', async () => {
  assert.deepEqual(problems, []);
  const { context, page: p, problems: pr } = await h.newPage({ viewport: { width: 390, height: 844 } });
  await p.goto(`${h.url}mechanisms.html`);
  await p.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved(p);
  const sw = await p.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(sw <= 390, `scrollWidth ${sw}`);
  assert.deepEqual(pr, []);
  await context.close();
});
