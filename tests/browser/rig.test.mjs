// Browser test of the flexure-rig page (www/rig.html): statics drawing and readouts, the l01
// slider by keyboard, a circle-trajectory run in the worker (progress, error table and plots,
// hinge vs flexure feedforward), playback, cancel, and the 360 px layout.
// Debian chromium through playwright-core; no browser download.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { openBrowser, artifacts, repo } from './harness.mjs';

// The rig's statics through the JS API in Node (the page's numbers must be what the API
// computes) and its Table 1 parameters (paper 002), from the same www/pkg the page loads.
const api = await import(path.join(repo, 'www', 'pkg', 'flexlab.js'));
api.initSync({ module: fs.readFileSync(path.join(repo, 'www', 'pkg', 'flexlab_bg.wasm')) });
const DEFAULTS = api.rigDefaults();
const NOMINAL = api.rigStatics(DEFAULTS.params, DEFAULTS.nominal_rods);

let h; // harness.mjs: the static server and chromium
let context;
let page;
const problems = [];

before(async () => {
  h = await openBrowser();
  ({ context, page } = await h.newPage({ viewport: { width: 1280, height: 900 } }, problems));
  const t0 = Date.now();
  await page.goto(`${h.url}rig.html`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  console.log(`# rig page ready in ${Date.now() - t0} ms`);
});

after(async () => {
  await h?.close();
});

const num = async (sel) => Number((await page.locator(sel).innerText()).replace('−', '-'));

test('the arm is drawn to scale with its parts and readouts', async () => {
  const svg = page.locator('#rig');
  assert.equal(await svg.locator('polyline.flexure').count(), 2, 'two flexure centre lines');
  assert.ok(await svg.locator('polygon.body').count() >= 2, 'two rigid bodies');
  assert.ok(await svg.locator('polygon.housing').count() >= 2, 'two actuator housings');
  assert.equal(await svg.locator('line.link').count(), 2, 'two links');
  assert.equal(await svg.locator('.com').count(), 2, 'two centres of mass');
  assert.equal(await svg.locator('[data-testid="end-mark"]').count(), 1, 'end point');
  assert.equal(await svg.locator('[data-testid="scale-bar"]').count(), 1, 'scale bar');
  assert.ok(Number(await svg.locator('[data-testid="scale-bar"]').getAttribute('data-mm')) > 0);
  assert.ok(await page.locator('#inset-1 polyline.flexure').count() >= 1, 'close-up of flexure 1');
  // Fig. 7: the single-flexure linkage curves are plotted.
  assert.ok(await page.locator('#plot-link-angle svg').count() >= 1, 'θf(l0) plot');
  assert.ok(await page.locator('#plot-link-force svg').count() >= 1, 'FA(l0) plot');
  // Nominal rods: a nearly straight arm. Its end lies within 1 mm of the straight arm's
  // length, flexure + clamp + body twice (Table 1: 30 + 34.6 + 500 + 30 + 34.6 + 450 =
  // 1079.2 mm), just below the axis, and the readouts are rigStatics' end point in mm at
  // the digits shown (1079.13, −1.54).
  const p = DEFAULTS.params;
  const straight = 1e3 * (2 * p.flexure_length + p.clamp[0] + p.clamp[1] + p.body_length[0] + p.body_length[1]);
  const x = await num('#out-x');
  const y = await num('#out-y');
  assert.ok(Math.abs(x - straight) < 1 && x < straight, `end x ${x} vs the straight arm ${straight}`);
  assert.ok(y < 0 && y > -5, `end y ${y}: nearly straight, sagging under gravity`);
  assert.ok(Math.abs(x - 1e3 * NOMINAL.end[0]) <= 0.005 + 1e-9, `end x ${x} vs rigStatics ${1e3 * NOMINAL.end[0]}`);
  assert.ok(Math.abs(y - 1e3 * NOMINAL.end[1]) <= 0.005 + 1e-9, `end y ${y} vs rigStatics ${1e3 * NOMINAL.end[1]}`);
  assert.equal(await page.locator('#out-stable').innerText(), 'stable');
  assert.ok(await num('#out-f1') > 100, 'FA1 carries the arm');
  assert.equal(await page.locator('#rig-error').isHidden(), true);
  // the natural frequencies with the rods locked, once the rods rest: rigModes at the nominal
  // rods (14.52, 25.76 Hz: tests/rig_modes.rs, where a free vibration confirms the method)
  await page.waitForFunction(() => /^\d+\.\d\d, \d+\.\d\d$/.test(document.querySelector('#out-modes')?.textContent ?? ''));
  const [f1, f2] = (await page.locator('#out-modes').innerText()).split(', ').map(Number);
  assert.ok(Math.abs(f1 - 14.52) < 0.006 && Math.abs(f2 - 25.76) < 0.006, `${f1}, ${f2} Hz`);
});

test('moving the l01 slider with the keyboard re-solves and redraws', async () => {
  const before = {
    y: await num('#out-y'),
    t1: await num('#out-t1'),
    end: await page.locator('[data-testid="end-mark"]').getAttribute('data-y'),
    flex: await page.locator('#rig polyline.flexure').first().getAttribute('points'),
  };
  await page.focus('#l01-range');
  for (let i = 0; i < 30; i++) await page.keyboard.press('ArrowRight'); // +3 mm
  // the last of the 30 key steps solved and shown: the box at 137.1 and the readout moved
  await page.waitForFunction((y0) => document.querySelector('#out-y').textContent.replace('−', '-') !== y0
    && Math.abs(Number(document.querySelector('#l01-num').value) - 137.1) < 0.05, String(before.y));
  const l01 = Number(await page.locator('#l01-num').inputValue());
  assert.ok(Math.abs(l01 - 137.1) < 0.05, `l01 box follows the slider: ${l01}`);
  const y = await num('#out-y');
  const t1 = await num('#out-t1');
  assert.ok(y - before.y > 20, `end rises when rod 1 extends: ${before.y} -> ${y}`);
  assert.ok(t1 > before.t1, `θf1 grows: ${before.t1} -> ${t1}`);
  assert.notEqual(await page.locator('[data-testid="end-mark"]').getAttribute('data-y'), before.end, 'end mark moved');
  assert.notEqual(await page.locator('#rig polyline.flexure').first().getAttribute('points'), before.flex, 'flexure 1 redrawn');
  // The number box drives the slider too.
  await page.fill('#l02-num', '120');
  await page.waitForFunction(() => document.querySelector('#l02-range').value === '120');
  await page.waitForFunction((y1) => Number(document.querySelector('#out-y').textContent.replace('−', '-')) > y1 + 50, y);
  await page.click('#nominal');
  // back at the nominal rods: rigStatics' end point again (−1.54 mm)
  const yNominal = (1e3 * NOMINAL.end[1]).toFixed(2);
  await page.waitForFunction((yn) => document.querySelector('#out-y').textContent.replace('−', '-') === yn, yNominal);
  assert.equal(await num('#out-y'), Number(yNominal), 'nominal rods restore the straight arm');
});

test('circle trajectory: progress, then hinge errors of mm and flexure errors far smaller', async () => {
  await page.check('#traj-circle');
  await page.check('#ff-hinge');
  await page.check('#ff-flexure');
  await page.uncheck('#ff-flexure-dynamic');
  await page.selectOption('#sim', 'dynamic');
  const t0 = Date.now();
  await page.click('#run');
  // The progress state is shown at once (the run lives in a worker).
  assert.equal(await page.locator('#progress').isVisible(), true, 'progress bar shown');
  assert.equal(await page.locator('#cancel').isEnabled(), true, 'cancel enabled while running');
  assert.equal(await page.locator('#run').isEnabled(), false, 'run disabled while running');
  // The page keeps responding while the worker runs.
  const tick = await page.evaluate(() => new Promise((r) => { const t = performance.now(); requestAnimationFrame(() => r(performance.now() - t)); }));
  assert.ok(tick < 500, `animation frame within ${tick} ms during the run`);
  await page.waitForFunction(() => document.querySelector('#run-status').textContent.startsWith('Done'), null, { timeout: 60000 });
  console.log(`# circle run (hinge + flexure, 2 × 500 steps) in ${Date.now() - t0} ms: ${await page.locator('#run-status').innerText()}`);
  assert.equal(await page.locator('#progress').isHidden(), true, 'progress hidden when done');

  const cell = async (ff, col) => Number(await page.locator(`#err-table tr[data-ff="${ff}"] td[data-col="${col}"]`).getAttribute('data-m'));
  const h = { dx: await cell('hinge', 'max-dx'), dy: await cell('hinge', 'max-dy') };
  const f = { dx: await cell('flexure', 'max-dx'), dy: await cell('flexure', 'max-dy') };
  console.log(`# max errors: hinge ${h.dx * 1e3} / ${h.dy * 1e3} mm, flexure ${f.dx * 1e6} / ${f.dy * 1e6} µm`);
  assert.ok(h.dx > 3e-3 && h.dx < 20e-3, `hinge max |Δx| of several mm: ${h.dx}`);
  assert.ok(h.dy > 8e-3 && h.dy < 40e-3, `hinge max |Δy| of several mm: ${h.dy}`);
  assert.ok(Math.max(f.dx, f.dy) < 1e-4, `flexure feedforward within 0.1 mm: ${f.dx}, ${f.dy}`);
  assert.ok(Math.max(f.dx, f.dy) < Math.max(h.dx, h.dy) / 100, 'flexure model far better than hinges');
  assert.match(await page.locator('#err-table tr[data-ff="hinge"] td[data-col="max-dy"]').innerText(), /mm/);

  for (const id of ['plot-dx', 'plot-dy', 'plot-path', 'plot-l01', 'plot-l02']) {
    const n = await page.locator(`#${id} svg path.fl-series`).count();
    assert.ok(n >= 2, `${id}: ${n} series drawn`);
  }
  assert.equal(await page.locator('#plot-dx .fl-legend li').count(), 2, 'Δx legend: hinge and flexure');
  assert.ok(await page.locator('#rig [data-testid="demand-path"]').count() === 1, 'demand path overlaid on the arm');

  // Log scale of |Δ| redraws.
  await page.check('#log-err');
  assert.ok((await page.locator('#plot-dy svg text.fl-tick').allTextContents()).some((t) => t.startsWith('10')), 'log ticks');
  await page.uncheck('#log-err');
});

test('play animates the arm along the computed motion and the time slider scrubs', async () => {
  const y0 = await num('#out-y');
  await page.click('#play');
  assert.equal(await page.locator('#play').getAttribute('aria-pressed'), 'true');
  await page.waitForFunction(() => Number(document.querySelector('#time').value) > 30, null, { timeout: 10000 });
  await page.click('#play'); // pause
  assert.equal(await page.locator('#play').getAttribute('aria-pressed'), 'false');
  const i = Number(await page.locator('#time').inputValue());
  assert.ok(i > 30, `time index advanced: ${i}`);
  assert.match(await page.locator('#time-out').innerText(), /t = \d+\.\d\d s/);
  assert.notEqual(await num('#out-y'), y0, 'arm moved with the recorded rods');
  assert.ok(Math.abs(await num('#out-x') - 1000) < 40, 'end on the circle around x = 1000 mm');
  assert.equal(await page.locator('#rig .achieved-dot').count(), 1, 'simulated end point marked');
  assert.equal(await page.locator('#plot-dx .t-cursor').count(), 1, 'time cursor on the error plot');
  await page.screenshot({ path: path.join(artifacts, 'rig.png'), fullPage: true });
  // Scrub with the keyboard.
  await page.focus('#time');
  await page.keyboard.press('Home');
  await page.waitForFunction(() => document.querySelector('#time-out').textContent === 't = 0.00 s');
  assert.ok(Math.abs(await num('#out-y') + 25) < 25, `t = 0: bottom of the circle, y ${await num('#out-y')}`);
});

test('a long run can be cancelled', async () => {
  await page.check('#traj-line');
  await page.check('#ff-flexure-dynamic');
  await page.click('#run');
  await page.waitForFunction(() => document.querySelector('#run-status').textContent.startsWith('Running'), null, { timeout: 10000 });
  await page.click('#cancel');
  await page.waitForFunction(() => document.querySelector('#run-status').textContent === 'Cancelled.', null, { timeout: 15000 });
  assert.equal(await page.locator('#run').isEnabled(), true, 'run enabled again');
  assert.equal(await page.locator('#progress').isHidden(), true);
  await page.check('#traj-circle');
  await page.uncheck('#ff-flexure-dynamic');
});

test('no console errors or uncaught exceptions', () => {
  assert.deepEqual(problems, []);
});

test('360 px wide: no horizontal scroll, dark scheme renders', async () => {
  const ctx = await h.browser.newContext({ viewport: { width: 360, height: 780 }, colorScheme: 'dark' });
  const p = await ctx.newPage();
  const local = [];
  p.on('pageerror', (e) => local.push(e.message));
  p.on('console', (m) => { if (m.type() === 'error') local.push(m.text()); });
  await p.goto(`${h.url}rig.html`);
  await p.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  const [sw, cw] = await p.evaluate(() => [document.documentElement.scrollWidth, document.documentElement.clientWidth]);
  assert.ok(sw <= cw, `no horizontal scroll at 360 px: ${sw} > ${cw}`);
  const bg = await p.evaluate(() => getComputedStyle(document.body).backgroundColor);
  assert.notEqual(bg, 'rgb(246, 247, 249)', 'dark background');
  assert.equal(await p.locator('#rig polyline.flexure').count(), 2);
  assert.ok(await p.locator('a[href="index.html"]').isVisible(), 'link back to the main view');
  assert.ok(await p.locator('a[href="analysis.html"]').isVisible(), 'link to the analysis page');
  assert.deepEqual(local, []);
  await ctx.close();
});
