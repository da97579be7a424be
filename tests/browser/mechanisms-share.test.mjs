// Browser test of mechanisms.html's link and exports: the state (preset, drag, mode, models)
// follows into the URL hash and a fresh tab opens the same equilibrium; hostile links are
// refused with a message naming what is wrong and the default preset shown; the CSV of the
// readouts (every model) and the JSON of scenarios and results hold the numbers on the page.
// Debian chromium through playwright-core; no browser download.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { openBrowser, mechanismsSolved } from './harness.mjs';

let h;
let page;
const problems = [];

/** Wait until the page has solved its current drag and drawn it. */
const solved = (p = page, timeout = 30000) => mechanismsSolved(p, timeout);

const rowOf = (p, model) => p.evaluate((id) => ({ ...(/** @type {HTMLElement} */ (document.querySelector(`#tbody tr[data-model="${id}"]`)).dataset) }), model);
const b64 = (obj) => Buffer.from(JSON.stringify(obj)).toString('base64url');

before(async () => {
  h = await openBrowser();
  ({ page } = await h.newPage({ viewport: { width: 1280, height: 900 }, acceptDownloads: true }, problems));
  await page.goto(`${h.url}mechanisms.html`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved();
});

after(async () => {
  await h?.close();
});

test('the link holds preset, drive mode, drag and models; a fresh tab opens the same equilibrium', async () => {
  await page.click('[data-preset="cross-axis"]');
  await page.check('#drive');
  await page.check('#model-fem');
  await solved();
  await page.focus('#view');
  await page.keyboard.press('Shift+ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await solved();
  await page.waitForFunction(() => {
    const hs = location.hash;
    if (!hs.startsWith('#m1=')) return false;
    const o = JSON.parse(atob(hs.slice(4).replace(/-/g, '+').replace(/_/g, '/')));
    return o.preset === 'cross-axis' && o.mode === 'drive' && Math.abs(o.d[0] - -0.16) < 1e-9 && o.on.fem === true;
  });
  const url = page.url();
  const want = await rowOf(page, 'exact');
  const { context, page: p2, problems: pr } = await h.newPage({ viewport: { width: 1280, height: 900 } });
  await p2.goto(url);
  await p2.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved(p2);
  assert.equal(await p2.locator('[data-preset="cross-axis"]').getAttribute('aria-pressed'), 'true');
  assert.equal(await p2.locator('#drive').isChecked(), true);
  assert.equal(await p2.locator('#model-fem').isChecked(), true);
  assert.equal(await p2.locator('#tbody tr[data-model="fem"]').count(), 1);
  const got = await rowOf(p2, 'exact');
  for (const k of ['x', 'y', 'angle', 'fx', 'fy']) assert.ok(Math.abs(Number(got[k]) - Number(want[k])) < 1e-9, `${k}: ${got[k]} vs ${want[k]}`);
  assert.equal(await p2.locator('#link-message').isHidden(), true);
  assert.deepEqual(pr, []);
  await context.close();
});

test('the Copy link field shows the page URL with the state', async () => {
  await page.click('#copy-link');
  await page.waitForSelector('#link-box:not([hidden])');
  const v = await page.locator('#link-field').inputValue();
  assert.match(v, /mechanisms\.html#m1=[A-Za-z0-9_-]+$/);
  assert.equal(v, page.url());
});

test('hostile links: refused with the reason, the default preset shown, no console errors', async () => {
  const cases = [
    ['m1=@@@', /not base64url/],
    ['m1=' + b64({ v: 1, preset: 'nope', mode: 'force', d: [0, 0] }), /preset: unknown preset "nope"/],
    ['m1=' + b64({ v: 2, preset: 'parallelogram', mode: 'force', d: [0, 0] }), /version 2/],
    ['m1=' + b64({ v: 1, preset: 'parallelogram', mode: 'fly', d: [0, 0] }), /mode: must be/],
    ['m1=' + b64({ v: 1, preset: 'parallelogram', mode: 'force', d: [0, 1e999] }), /d: must be a pair of finite numbers/],
    ['m1=' + b64({ v: 1, preset: 'parallelogram', mode: 'force', d: [0, 0], on: { fem: 'yes' } }), /on\.fem: must be true or false/],
    ['m1=' + Buffer.from('{"v":1,').toString('base64url'), /damaged/],
    ['s1=abc', /different page or version/],
    ['hello', /does not hold a state of this page/],
  ];
  for (const [hash, re] of cases) {
    const { context, page: p, problems: pr } = await h.newPage({ viewport: { width: 1000, height: 800 } });
    await p.goto(`${h.url}mechanisms.html#${hash}`);
    await p.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
    await solved(p);
    const msg = await p.locator('#link-message').innerText();
    assert.match(msg, re, `${hash}: ${msg}`);
    assert.match(msg, /Showing the default preset instead/);
    assert.equal(await p.locator('[data-preset="parallelogram"]').getAttribute('aria-pressed'), 'true', hash);
    assert.equal((await rowOf(p, 'exact')).error, 'false');
    assert.deepEqual(pr, [], hash);
    await context.close();
  }
  // a drag beyond the preset's limit is cut to it, with a note
  const { context, page: p } = await h.newPage({ viewport: { width: 1000, height: 800 } });
  await p.goto(`${h.url}mechanisms.html#m1=${b64({ v: 1, preset: 'parallelogram', mode: 'drive', d: [0, 9], extra: 1 })}`);
  await p.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved(p);
  assert.match(await p.locator('#link-message').innerText(), /unknown field "extra" ignored; the drag offset was cut to the preset's limit \(0\.450 L\)/);
  const d = await p.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.state.s.d);
  assert.ok(Math.abs(d[1] - 0.45) < 1e-12, `d ${d}`);
  await context.close();
});

test('CSV: the readouts of every model shown, the numbers of the table; JSON: scenarios and results', async () => {
  await page.click('[data-preset="parallelogram"]');
  await page.check('#model-fem');
  await solved();
  await page.waitForFunction(() => document.querySelector('#fd-plot')?.dataset.state === 'done', null, { timeout: 30000 });
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  assert.equal(dl.suggestedFilename(), 'flexlab-parallelogram.csv');
  const csv = fs.readFileSync(await dl.path(), 'utf8');
  const lines = csv.split('\n');
  const head = lines.indexOf('# Readouts (one row per model)');
  assert.ok(head > 0, 'the readouts section');
  assert.match(lines[head + 1], /^model,status,stable,handle_x_L,handle_y_L/);
  const rows = await page.$$eval('#tbody tr', (rs) => rs.map((r) => ({ ...r.dataset })));
  assert.equal(rows.length, 4, 'exact, SCM-3, PRB-3R and FEM-16 shown');
  rows.forEach((r, i) => {
    const cells = lines[head + 2 + i].split(',');
    assert.equal(cells[0], r.model);
    assert.equal(cells[1], 'converged');
    assert.ok(Math.abs(Number(cells[4]) - Number(r.y)) < 1e-9, `${r.model} y`);
    assert.ok(Math.abs(Number(cells[11]) - Number(r.stiffness)) < 1e-6 * Math.abs(Number(r.stiffness)), `${r.model} stiffness`);
  });
  assert.ok(lines.some((l) => l.startsWith('# Force–displacement, exact')), 'the curve section');
  assert.match(csv, /^# link #m1=/m);
  const [dj] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
  const j = JSON.parse(fs.readFileSync(await dj.path(), 'utf8'));
  assert.equal(j.state.preset, 'parallelogram');
  assert.deepEqual(Object.keys(j.models), rows.map((r) => r.model));
  assert.equal(j.models.exact.scenario.flexures.length, 2);
  assert.equal(j.models.exact.result.status, 'converged');
  assert.ok(Math.abs(j.models.exact.readout.y - Number(rows[0].y)) < 1e-12);
  assert.equal(j.curve.x.length, 26);
  assert.deepEqual(problems, []);
});

test('units: the steel flexure of the main page (L = 30 mm, EI = 0.03088 N·m²) in the table, the plot and the link', async () => {
  await page.click('[data-preset="parallelogram"]');
  await page.check('#drive');
  await page.click('#reset');
  await solved();
  await page.focus('#view');
  await page.keyboard.press('ArrowUp'); // δ = 0.01 L = 0.3 mm
  await solved();
  await page.check('#units-steel');
  await page.waitForFunction(() => /mm/.test(document.querySelector('#table-units')?.textContent ?? ''));
  const cells = await page.$$eval('#tbody tr[data-model="exact"] td', (tds) => tds.map((t) => t.textContent));
  const r = await page.evaluate(() => ({ ...(/** @type {HTMLElement} */ (document.querySelector('#tbody tr[data-model="exact"]')).dataset) }));
  const F = (193e9 * 1.6e-13) / 0.03 ** 2; // N per EI/L²
  const want = Number(r.fy) * F; // ≈ 24 · 0.01 · 34.31 N = 8.23 N
  assert.ok(Math.abs(want - 8.235) < 0.05, `reaction in N ${want}`);
  assert.match(cells[2], new RegExp(`\\(0, ${want.toPrecision(4)}\\) N reaction`), cells[2]);
  assert.match(cells[0], /\(\d+\.\d+, 7\.8\d*\) mm/, `handle in mm: ${cells[0]}`); // y = 0.26 L = 7.8 mm
  const k = (Number(r.stiffness) * F) / 30; // N/mm
  assert.match(cells[3], new RegExp(`^${k.toPrecision(4)} N/mm along`), cells[3]);
  await page.waitForFunction(() => document.querySelector('#fd-plot')?.dataset.state === 'done', null, { timeout: 30000 });
  assert.match(await page.locator('#fd-plot').innerText(), /\(mm\)[\s\S]*\(N\)|\(N\)[\s\S]*\(mm\)/, 'the plot axes in mm and N');
  await page.waitForFunction(() => {
    try { return JSON.parse(atob(location.hash.slice(4).replace(/-/g, '+').replace(/_/g, '/'))).units === 'steel'; } catch { return false; }
  });
  const { context, page: p2 } = await h.newPage({ viewport: { width: 1000, height: 800 } });
  await p2.goto(page.url());
  await p2.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved(p2);
  assert.equal(await p2.locator('#units-steel').isChecked(), true);
  await context.close();
  await page.check('#units-nondim');
  await page.uncheck('#drive');
  await solved();
  assert.deepEqual(problems, []);
});
