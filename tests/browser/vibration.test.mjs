// The vibration panel of the main page: the lowest natural frequencies of the discretised
// models (the package's `modes` of a chain whose flexures carry their own mass), the exact
// model's massless flexures, the first frequency against λ falling towards zero at Euler's
// buckling load (the compressed cantilever), and the mode animation (stopped by any input;
// reduced motion: still). Run: node --test vibration.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, sweepSettled, screenshot, frames } from './harness.mjs';

let h;
let page;
let problems;

before(async () => {
  h = await openBrowser();
  ({ page, problems } = await h.newPage({ viewport: { width: 1280, height: 900 } }));
  await page.goto(h.url);
  await ready(page);
  await sweepSettled(page);
});

after(async () => {
  await h?.close();
});

const DISCRETISED = ['scm', 'cc', 'prb', 'prb3r', 'fem'];
const OPTIONS = { scm: { modes: 3 }, fem: { elements: 16 } };
/** Paper 002's flexure in SI (30 × 0.4 mm stainless 301, 7880 kg/m³) under an axial tip force. */
const steel = (model, fx = 0) => ({
  model,
  options: OPTIONS[model],
  segments: [{ flexure: { length: 0.03, section: { width: 0.03, thickness: 0.0004 }, material: { E: 193e9, yield: 965e6, density: 7880 } } }],
  loads: [{ segment: 0, at: [0, 0], force: [fx, 0], moment: 0 }],
  probes: [],
});
/** The package's modes, called in the page directly. */
const apiModes = (sc) =>
  page.evaluate(async (s) => {
    const m = await import('./pkg/flexlab.js');
    await m.default();
    return Array.from(m.modes(s, { count: 3 }).frequencies);
  }, sc);
/** The load sweep and the modes worker done. */
const idle = async () => {
  await sweepSettled(page);
  await page.waitForFunction(() => window.flexlabDebug.vibrationIdle());
  await frames(page);
};
const f1Cell = (id) => page.getAttribute(`#vib-row-${id} td[data-col="f1"]`, 'data-value').then(Number);

test('closed by default; with EI only there is no mass and the page says so', async () => {
  assert.equal(await page.evaluate(() => window.flexlabDebug.getUiState().vibration), false);
  assert.equal(await page.locator('#vib-table').isVisible(), false);
  await page.click('#vib-title');
  await idle();
  assert.equal(await page.evaluate(() => window.flexlabDebug.getUiState().vibration), true);
  assert.match(await page.innerText('#vib-message'), /No flexure mass/);
  assert.match(await page.innerText('#vib-note'), /exact elastica treats flexures as massless/);
  assert.equal(await page.locator('#vib-row-exact').count(), 0, 'no row for the exact model');
  for (const id of DISCRETISED) assert.equal(await page.innerText(`#vib-row-${id} td[data-col="f1"]`), '—');
});

test('an unloaded steel cantilever in Hz: the API\'s modes, and SCM-3 at Euler–Bernoulli β₁ to 1e-3', async () => {
  await page.click('label:has(#units-steel)');
  await page.click('#stiff-section');
  await page.click('#preset-unloaded');
  await idle();
  assert.equal(await page.locator('#vib-message').isHidden(), true);
  assert.match(await page.innerText('#vib-unit'), /Hz/);
  for (const id of DISCRETISED) {
    const shown = await f1Cell(id);
    const api = await apiModes(steel(id));
    assert.ok(Math.abs(shown - api[0]) <= 1e-9 * api[0], `${id}: page ${shown} Hz vs API ${api[0]} Hz`);
  }
  // f1 = β₁²/2π √(EI/μL⁴), β₁ = 1.875104
  const EI = 193e9 * (0.03 * 0.0004 ** 3) / 12, mu = 7880 * 0.03 * 0.0004;
  const theory = (1.875104 ** 2 / (2 * Math.PI)) * Math.sqrt(EI / (mu * 0.03 ** 4));
  const scm = await f1Cell('scm');
  assert.ok(Math.abs(scm - theory) / theory < 1e-3, `SCM-3 ${scm} Hz vs Euler–Bernoulli ${theory} Hz`);
  assert.match(await page.innerText('#vib-row-scm td[data-col="f1"]'), /^355\./);
});

test('non-dimensional: the unloaded cantilever reads ω√(μL⁴/EI) = β₁² = 3.516', async () => {
  await page.click('label:has(#units-nondim)');
  await idle();
  const v = Number(await page.innerText('#vib-row-scm td[data-col="f1"]'));
  assert.ok(Math.abs(v - 3.516) < 0.002, `SCM-3 ${v}`);
  assert.match(await page.innerText('#vib-table thead'), /ω1 √\(μL⁴\/EI\)/);
});

test('the compressed cantilever: f₁ against λ falls towards zero at Euler\'s P_cr, rises past it', async () => {
  await page.click('#vib-buckling');
  await idle();
  assert.equal(await page.inputValue('#in-fx'), '-2');
  const euler = page.locator('[data-testid="plot-f1"] .euler-mark');
  assert.equal(await euler.count(), 1);
  const lc = Number(await euler.getAttribute('data-lambda'));
  assert.ok(Math.abs(lc - Math.PI ** 2 / 8) < 1e-9, `λ_cr = ${lc}`);
  for (const id of DISCRETISED) {
    assert.equal(await page.locator(`[data-testid="plot-f1"] [data-series="${id}-f1"] .fl-series`).count(), 1, `${id} curve`);
  }
  const sw = await page.evaluate(() => {
    const d = window.flexlabDebug.sweep.data;
    return { lambdas: d.lambdas, scm: d.models.scm.map((p) => p?.freqs?.[0] ?? null) };
  });
  const f = sw.scm;
  const iMin = f.reduce((b, v, i) => (v != null && v < f[b] ? i : b), 0);
  assert.ok(Math.abs(sw.lambdas[iMin] - lc) <= 1 / 16 + 1e-12, `SCM-3's lowest f₁ at λ = ${sw.lambdas[iMin]}, P_cr at ${lc}`);
  assert.ok(f[iMin] < 0.25 * f[0], `f₁ falls to ${f[iMin]} from ${f[0]}`);
  assert.ok(f[0] > f[8] && f[8] > f[16], 'f₁ decreases with the compression');
  assert.ok(f[f.length - 1] > 2 * f[iMin], 'and rises again past P_cr');
  // a sweep point is the API's: SCM-3 at λ = 0.5 (fx = −1), non-dimensional SI-free scenario
  const SI = (193e9 * 1.6e-13) / 0.03 ** 4;
  const sc = { model: 'scm', options: { modes: 3 }, segments: [{ flexure: { length: 1, section: { width: 1, thickness: 0.4 / 30 }, material: { E: 193e9 / SI, yield: 965e6 / SI, density: 7880 } } }], loads: [{ segment: 0, at: [0, 0], force: [-1, 0], moment: 0 }], probes: [] };
  const api = await apiModes(sc);
  const i = sw.lambdas.indexOf(0.5);
  assert.ok(Math.abs(f[i] - api[0]) <= 1e-6 * api[0], `sweep ${f[i]} vs API ${api[0]}`);
  await page.locator('#vibration').evaluate((e) => e.scrollIntoView());
  await screenshot(page, 'vibration-buckling', { fullPage: false });
});

test('a mode animated about the equilibrium; any input stops it', async () => {
  await page.selectOption('#vib-model', 'fem');
  await page.click('#vib-animate');
  assert.equal(await page.getAttribute('#vib-animate', 'aria-pressed'), 'true');
  const path = page.locator('[data-testid="mode-moving"]');
  assert.equal(await path.count(), 1);
  const d1 = await path.getAttribute('d');
  // the next animation frames move it (awaited; a path that stands still times out)
  await page.waitForFunction((d) => document.querySelector('[data-testid="mode-moving"]')?.getAttribute('d') !== d, d1, { timeout: 5000 });
  const d2 = await path.getAttribute('d');
  assert.notEqual(d1, d2, 'the path moves');
  assert.match(await page.innerText('#vib-anim-status'), /FEM-16, mode 1/);
  await page.fill('#in-fx', '-1.5');
  await settled(page);
  assert.equal(await page.getAttribute('#vib-animate', 'aria-pressed'), 'false');
  assert.equal(await path.count(), 0, 'stopped by the input');
});

test('prefers-reduced-motion: the mode\'s two extremes, still', async () => {
  const ctx = await h.browser.newContext({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' });
  const p2 = await ctx.newPage();
  const errs = [];
  p2.on('pageerror', (e) => errs.push(e.message));
  const hash = await page.evaluate(() => window.flexlabDebug.linkHash());
  await p2.goto(`${h.url}#${hash}`);
  await ready(p2);
  await sweepSettled(p2);
  await p2.waitForFunction(() => window.flexlabDebug.vibrationIdle());
  assert.equal(await p2.evaluate(() => window.flexlabDebug.getUiState().vibration), true, 'the link keeps the panel open');
  await p2.click('#vib-animate');
  assert.equal(await p2.locator('[data-testid="mode-static"]').count(), 2);
  assert.equal(await p2.locator('[data-testid="mode-moving"]').count(), 0);
  assert.match(await p2.innerText('#vib-anim-status'), /reduced motion/);
  assert.deepEqual(errs, []);
  await ctx.close();
});

test('no console or page errors', async () => {
  assert.deepEqual(problems, []);
});
