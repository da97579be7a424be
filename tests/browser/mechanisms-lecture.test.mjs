// Browser test of the mechanisms page (www/mechanisms.html) as a lecturer uses it (issue 29):
// the bistable beam under force control snaps through past its fold to the far stable state
// (and back, with hysteresis), the page says so and the force–displacement plot marks both
// folds; in drive mode the drag stops at the travel between the stable states (past them the
// inextensible beam stiffens without bound) and the whole travel converges.
// Debian chromium through playwright-core; no browser download.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, mechanismsSolved } from './harness.mjs';

let h; // harness.mjs: the static server and chromium
let page;
const problems = [];

const solved = (timeout = 60000) => mechanismsSolved(page, timeout);

/** A model's row data (numbers where numeric). */
const row = async (/** @type {string} */ id) => page.evaluate((id) => {
  const d = /** @type {HTMLElement} */ (document.querySelector(`#tbody tr[data-model="${id}"]`)).dataset;
  return Object.fromEntries(Object.entries(d).map(([k, v]) => [k, v !== '' && Number.isFinite(Number(v)) ? Number(v) : v]));
}, id);

/** Drag to offset d (L) as a pointer would, in steps of at most 0.05 L, each solved. */
async function dragTo(/** @type {number} */ dy) {
  const from = await page.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.state.s.d[1]);
  const n = Math.max(1, Math.ceil(Math.abs(dy - from) / 0.05));
  for (let i = 1; i <= n; i++) {
    await page.evaluate((y) => /** @type {any} */ (window).flexlabMechanisms.setDrag([0, y]), from + ((dy - from) * i) / n);
    await solved();
  }
}

const snapNote = async () => page.evaluate(() => {
  const b = /** @type {HTMLElement} */ (document.querySelector('#snap-note'));
  return { hidden: b.hidden, text: b.textContent ?? '', models: b.dataset.models ?? '' };
});

before(async () => {
  h = await openBrowser();
  ({ page } = await h.newPage({ viewport: { width: 1280, height: 900 } }, problems));
  await page.goto(`${h.url}mechanisms.html`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved();
  await page.click('[data-preset="bistable"]');
  await solved();
});

after(async () => {
  await h?.close();
});

test('bistable beam, force control: stays up below the fold, snaps down past it (and says so), stays down on the way back, snaps up past the upper fold', async () => {
  // gain 15 EI/L² per L: d = −0.45 is a push of 6.75 EI/L², below the exact fold (≈ 7.5)
  await dragTo(-0.45);
  let r = await row('exact');
  assert.equal(r.error, 'false');
  assert.ok(r.y > 0.2, `below the fold the beam stays up: y = ${r.y}`);
  // (PRB-3R's own fold is lower, ≈ 6.3: it may have snapped already)
  assert.doesNotMatch((await snapNote()).models, /exact|scm/);
  // past the fold (8.25 EI/L²): the far stable state, every model shown
  await dragTo(-0.55);
  for (const id of ['exact', 'scm', 'prb3r']) {
    const m = await row(id);
    assert.equal(m.error, 'false', `${id}: ${m.message}`);
    assert.ok(m.y < -0.25, `${id} snapped to the lower stable state: y = ${m.y}`);
    assert.equal(m.stable, 'true');
  }
  const note = await snapNote();
  assert.equal(note.hidden, false);
  assert.match(note.text, /Snapped through .*lower stable state/);
  assert.match(note.models, /exact/);
  assert.equal(await page.locator('#error').isHidden(), true, 'no error box');
  // back to no load: it stays down (hysteresis: an equilibrium is there), the note still
  // telling why
  await dragTo(0);
  r = await row('exact');
  assert.ok(r.y < -0.25, `unloaded, the beam stays in the lower state: y = ${r.y}`);
  assert.match((await snapNote()).text, /lower stable state/);
  // pulled up past the upper fold: back up
  await dragTo(0.55);
  r = await row('exact');
  assert.ok(r.y > 0.25, `snapped back up: y = ${r.y}`);
  assert.match((await snapNote()).text, /upper stable state/);
  // the force–displacement plot marks both folds: equal and opposite, between the stable states
  await page.waitForFunction(() => document.querySelector('#fd-plot')?.dataset.state === 'done', null, { timeout: 120000 });
  const folds = JSON.parse(await page.locator('#fd-plot').getAttribute('data-folds'));
  assert.equal(folds.length, 2, JSON.stringify(folds));
  const [hi, lo] = folds;
  assert.ok(hi.y > 6 && lo.y < -6 && Math.abs(hi.y + lo.y) < 0.05 * hi.y, `folds at f = ${hi.y}, ${lo.y}`);
  assert.ok(Math.abs(hi.x) < 0.28 && Math.abs(lo.x) < 0.28 && hi.x * lo.x < 0, `fold positions ${hi.x}, ${lo.x}`);
  // the exact fold brackets where it snapped: 6.75 held, 8.25 snapped
  assert.ok(hi.y > 6.75 && hi.y < 8.25, `the fold ${hi.y} lies between the loads held and snapped`);
  assert.ok(await page.locator('#fd-plot text', { hasText: 'fold: snaps' }).count() >= 2, 'fold labels drawn');
  await dragTo(0);
});

test('bistable beam, drive mode: the drag stops at the lower stable state; the whole travel solves in the exact model and SCM-3', async () => {
  await page.click('#reset');
  await solved();
  await page.check('#drive');
  await solved();
  // ask for the Δ = −0.60 (past the lower stable state at −2 × 0.2802)
  for (let d = -0.05; d >= -0.6001; d -= 0.05) {
    await page.evaluate((y) => /** @type {any} */ (window).flexlabMechanisms.setDrag([0, y]), d);
    await solved();
    for (const id of ['exact', 'scm']) {
      const m = await row(id);
      assert.equal(m.error, 'false', `${id} at d = ${d}: ${m.message}`);
    }
  }
  const d = await page.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.state.s.d);
  assert.ok(Math.abs(d[1] + 2 * 0.2802) < 1e-12, `the drag stops at the lower stable state: ${d[1]}`);
  const r = await row('exact');
  assert.ok(Math.abs(r.y + 0.2802) < 1e-9, `driven to the lower stable state: ${r.y}`);
  assert.match(await page.locator('#mode-hint').textContent(), /from the upper stable state to the lower one/);
  // a model whose own stable state lies inside the travel says why it cannot be driven there
  const p3 = await row('prb3r');
  if (p3.error === 'true') assert.match(await page.locator('#error').textContent(), /PRB-3R: the middle cannot be driven to y = −?0\.2802 L in this model: its stable states are at y = ±0\.26/);
  assert.deepEqual(problems, []);
});

test('parallelogram pushed along its flexures: the stiffness along the drag reads "inextensible (∞)" in every model, never a rounding residue or a negative stiffness', async () => {
  await page.uncheck('#drive');
  await page.click('[data-preset="parallelogram"]');
  await solved();
  await page.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.setDrag([-0.2, 0]));
  await solved();
  for (const id of ['exact', 'scm', 'prb3r']) {
    const m = await row(id);
    assert.equal(m.error, 'false');
    assert.equal(m.stiffness, 'Infinity', `${id}: ${m.stiffness}`);
    const cell = await page.locator(`#tbody tr[data-model="${id}"] td`).nth(3).textContent();
    assert.match(cell, /^inextensible \(∞\) along \(−1(\.0+)?, 0\)/, `${id}: ${cell}`);
  }
  // dragged across the flexures: a finite stiffness near the small-deflection 24 EI/L³
  await page.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.setDrag([0, 0.05]));
  await solved();
  const r = await row('exact');
  assert.ok(Number.isFinite(r.stiffness) && r.stiffness > 20 && r.stiffness < 30, `${r.stiffness}`);
  assert.deepEqual(problems, []);
});

test('axial preload on the parallelogram: the stiffness-against-preload plot follows the closed form (falls with compression to the sway load 2π², rises with tension); the field moves the readout and refuses a load past the sway load beside it', async () => {
  await page.click('[data-preset="parallelogram"]');
  await solved();
  assert.equal(await page.locator('#preload-box').isVisible(), true);
  await page.waitForFunction(() => document.querySelector('#preload-plot')?.dataset.state === 'done', null, { timeout: 120000 });
  const c = JSON.parse(await page.locator('#preload-plot').getAttribute('data-curve'));
  assert.equal(c.P.length, 21);
  const sway = 2 * Math.PI ** 2;
  assert.ok(Math.abs(c.P[0] + 0.9 * sway) < 1e-9 && Math.abs(c.P[20] - 0.9 * sway) < 1e-9);
  for (let i = 0; i < c.P.length; i++) {
    assert.ok(Math.abs(c.k[i] - c.closed[i]) < 1e-5 * c.closed[i], `P = ${c.P[i]}: exact ${c.k[i]} vs closed form ${c.closed[i]}`);
    if (i) assert.ok(c.k[i] > c.k[i - 1], 'rises with the preload');
  }
  assert.ok(Math.abs(c.k[10] - 24) < 1e-4, `unloaded: 24 EI/L³ (${c.k[10]})`);
  assert.ok(c.k[0] < 0.25 * 24, `at 0.9 of the sway load: ${c.k[0]}`);
  // the field: a compression of 10 EI/L² softens the stage's readout
  await page.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.setDrag([0, 0.02]));
  await solved();
  const k0 = (await row('exact')).stiffness;
  await page.fill('#preload', '-10');
  await page.locator('#preload').dispatchEvent('change');
  await solved();
  const k1 = (await row('exact')).stiffness;
  assert.ok(k1 < 0.6 * k0 && k1 > 0.3 * k0, `preload −10: ${k1} against ${k0} unloaded`);
  // past the sway load: an error beside the field, the last preload kept
  await page.fill('#preload', '-25');
  await page.locator('#preload').dispatchEvent('change');
  assert.equal(await page.locator('#preload-msg').isVisible(), true);
  assert.match(await page.locator('#preload-msg').textContent(), /past the sway load 19\.74/);
  assert.equal(await page.locator('#preload').getAttribute('aria-invalid'), 'true');
  assert.equal(await page.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.state.s.preload), -10);
  assert.deepEqual(problems, []);
});
