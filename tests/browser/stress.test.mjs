// Stress on the main page (issue 14, "What a designer checks"): stiffness from a section and a
// material, the shapes coloured by bending stress with a legend, the stress table (σ_max, safety
// factor = the API's yield / max, a yield warning), the first yield in the load sweep (where the
// API's max stress crosses the yield stress), the curvature / moment / stress plot along s, the
// CSV columns, field errors and the link. Run: node --test stress.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, sweepSettled, screenshot, MODELS } from './harness.mjs';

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

const uiState = () => page.evaluate(() => window.flexlabDebug.getUiState());
/** The API's result for a scenario, solved in the page by the package itself (not the page's code). */
const apiSolve = (scenario) =>
  page.evaluate(async (sc) => {
    const m = await import('./pkg/flexlab.js');
    await m.default();
    const r = m.solve(sc);
    return { status: r.status, segments: r.segments.map((s) => ({ kind: s.kind, stress: s.stress, profile: s.profile && { s: [...s.profile.s], stress: s.profile.stress && [...s.profile.stress] } })) };
  }, scenario);
/** Paper 002's flexure in SI, stainless 301: the default section and material. */
const steelFlexure = (fy, model = 'exact', extra = {}) => ({
  model,
  ...extra,
  segments: [{ flexure: { length: 0.03, section: { width: 0.03, thickness: 0.0004 }, material: { E: 193e9, yield: 965e6, density: 7880 } } }],
  loads: [{ segment: 0, at: [0, 0], force: [0, fy], moment: 0 }],
  probes: [{ segment: 0, at: [0, 0] }],
});
const EI_STEEL = 193e9 * 1.6e-13;

async function typeInto(sel, value) {
  await page.fill(sel, value);
  await page.locator(sel).press('Enter');
  await settled(page);
}

test('defaults: stiffness from EI, no stress table, colouring needs a section', async () => {
  const u = await uiState();
  assert.equal(u.stiffness.from, 'ei', 'EI stays the default (existing presets and links)');
  assert.equal(await page.locator('#stiff-fields').isHidden(), true);
  assert.equal(await page.locator('#stress-empty').isVisible(), true);
  await page.check('#stress-colour');
  await settled(page);
  assert.match(await page.locator('#stress-colour-help').innerText(), /section \+ material/);
  assert.equal(await page.locator('#stress-legend').isHidden(), true, 'no legend without a stress');
  await page.uncheck('#stress-colour');
  // the materials of the package, plus custom
  const opts = await page.$$eval('#material option', (os) => os.map((o) => o.value));
  const keys = await page.evaluate(async () => {
    const m = await import('./pkg/flexlab.js');
    await m.default();
    return m.materials().map((x) => x.key);
  });
  assert.deepEqual(opts, [...keys, 'custom']);
});

test('section + material in SI: the safety factor readout is the API yield / max, σ_max in MPa', async () => {
  await page.click('label:has(#units-steel)');
  await page.click('#stiff-section');
  await sweepSettled(page);
  assert.equal(await page.locator('#stiff-fields').isVisible(), true);
  assert.equal(await page.inputValue('#in-width'), '30');
  assert.equal(await page.inputValue('#in-thickness'), '0.4');
  assert.equal(await page.inputValue('#in-E'), '193');
  assert.equal(await page.inputValue('#in-yield'), '965');
  // the page's solve sends the section and material
  const raw = await page.evaluate(() => window.flexlabDebug.state.models.exact.raw.segments[0].stress);
  assert.ok(raw && raw.max > 0, 'the exact result has a stress');
  // the vertical tip load α = 2 of the default preset, solved by the API directly
  const fy = (2 * EI_STEEL) / 0.03 ** 2;
  const api = await apiSolve(steelFlexure(fy));
  const s = api.segments[0].stress;
  assert.ok(Math.abs(raw.max - s.max) <= 1e-6 * s.max, `page ${raw.max} vs API ${s.max}`);
  const sf = Number(await page.getAttribute('#stress-row-exact td[data-col="sf"]', 'data-value'));
  assert.ok(Math.abs(sf - 965e6 / s.max) <= 1e-9 * sf, `safety factor ${sf} vs yield/max ${965e6 / s.max}`);
  assert.ok(Math.abs(sf - s.safety_factor) <= 1e-9 * sf);
  const shown = Number((await page.innerText('#stress-row-exact td[data-col="max"]')).replace('−', '-'));
  assert.ok(Math.abs(shown - s.max / 1e6) <= 5e-4 * shown, `σ_max shown ${shown} MPa vs ${s.max / 1e6}`);
  assert.match(await page.innerText('#stress-row-exact td[data-col="sf"]'), /0\.45 yielded/);
  // every visible model has its row
  for (const m of MODELS) assert.equal(await page.locator(`#stress-row-${m}`).isVisible(), true, m);
});

test('below 1 the page warns: a badge on the drawing and an alert over the table; not at a small load', async () => {
  assert.equal(await page.locator('[data-testid="yield-badge"]').isVisible(), true);
  assert.match(await page.innerText('[data-testid="yield-badge"]'), /yielded: Exact safety factor 0\.45 < 1/);
  assert.equal(await page.locator('#stress-warning').isVisible(), true);
  assert.match(await page.innerText('#stress-warning'), /Yielded: Exact/);
  await typeInto('#in-fy', '10');
  await sweepSettled(page);
  assert.equal(await page.locator('[data-testid="yield-badge"]').count(), 0, 'no yield badge at 10 N');
  assert.equal(await page.locator('#stress-warning').isHidden(), true);
  const sf = Number(await page.getAttribute('#stress-row-exact td[data-col="sf"]', 'data-value'));
  assert.ok(sf > 1, `safety factor ${sf} at 10 N`);
  await typeInto('#in-fy', String((2 * EI_STEEL) / 0.03 ** 2 / 1)); // α = 2 again
  await sweepSettled(page);
});

test('stress colouring: viridis bins along every shape, a legend in σ/σy with the yield marked', async () => {
  await page.check('#stress-colour');
  await settled(page);
  for (const m of MODELS) {
    const g = page.locator(`[data-testid="stress-${m}"]`);
    assert.equal(await g.isVisible(), true, `stress colouring of ${m}`);
    const used = await g.evaluate((e) => [...e.querySelectorAll('path')].filter((p) => p.getAttribute('d') !== 'M0 0').map((p) => p.style.stroke));
    // (constant curvature: one stress along the whole flexure; PRB: a pin, a few points)
    assert.ok(used.length >= ({ cc: 1, prb: 2, prb3r: 3 }[m] ?? 5), `${m}: ${used.length} colours used along the shape`);
    assert.match(await g.getAttribute('mask'), new RegExp(`stress-mask-${m}`), 'masked by the model\'s own dashes');
  }
  // the exact model's highest colour bin is that of its first interval at the clamp, where the
  // API's stress is largest: bin = ⌊mean σ/σy of that interval / top of the scale × 32⌋
  const bins = await page.evaluate(() => {
    const g = document.querySelector('[data-testid="stress-exact"]');
    const used = [...g.querySelectorAll('path')].map((p, i) => (p.getAttribute('d') !== 'M0 0' ? i : -1)).filter((i) => i >= 0);
    const st = window.flexlabDebug.state.models.exact.raw.segments[0].profile.stress;
    const ticks = [...document.querySelectorAll('#stress-legend .stress-ticks span')].map((t) => parseFloat(t.textContent));
    return { hi: Math.max(...used), first: (st[0] + st[1]) / 2 / 965e6, top: ticks[ticks.length - 1], n: g.querySelectorAll('path').length };
  });
  assert.equal(bins.top, 2.5, 'the scale ends at a round number above the largest σ/σy (2.24)');
  assert.equal(bins.hi, Math.floor((bins.first / bins.top) * bins.n), `top bin used ${bins.hi}`);
  const legend = page.locator('#stress-legend');
  assert.equal(await legend.isVisible(), true);
  const lt = await legend.innerText();
  assert.match(lt, /σ/);
  assert.match(lt, /1 = yield/);
  assert.equal(await page.locator('#stress-legend .stress-yield').count(), 1);
  await screenshot(page, 'stress-colouring', { fullPage: false });
  // the exported SVG keeps the colouring (its masks carry their dashes as attributes) and its scale
  const svg = await page.evaluate(() => window.flexlabDebug.exportSvgText());
  assert.match(svg, /<mask id="stress-mask-scm"[^>]*><path[^>]*stroke="#fff"[^>]*stroke-dasharray="9 7"/);
  assert.match(svg, /id="export-stress-scale"/);
  assert.match(svg, /\|σ\|\/σy: 0 to 2\.5 \(yield = 1\)/);
  // without a yield stress: the legend is in MPa
  await page.fill('#in-yield', '');
  await settled(page);
  assert.match(await legend.innerText(), /\[MPa\]/);
  assert.equal(await page.locator('#stress-legend .stress-yield').count(), 0);
  assert.match(await page.innerText('#stress-row-exact td[data-col="sf"]'), /no σy/);
  assert.equal(await page.inputValue('#material'), 'custom');
  await page.selectOption('#material', 'steel301');
  await sweepSettled(page);
  assert.equal(await page.inputValue('#in-yield'), '965');
  await page.uncheck('#stress-colour');
  await settled(page);
  assert.equal(await page.locator('[data-testid="stress-exact"]').isHidden(), true);
});

test('first yield in the sweep: where the API\'s max stress reaches the yield stress; marked on the plot', async () => {
  await sweepSettled(page);
  const cell = page.locator('#stress-row-exact td[data-col="yield"]');
  const lam = Number(await cell.getAttribute('data-lambda'));
  assert.ok(lam > 0 && lam < 1, `first yield at λ = ${lam}`);
  const fy = (2 * EI_STEEL) / 0.03 ** 2;
  // the API at λ* (the sweep interpolates between points 1/16 apart): max stress = yield to 1e-3
  const at = await apiSolve(steelFlexure(fy * lam));
  const ratio = at.segments[0].stress.max / 965e6;
  assert.ok(Math.abs(ratio - 1) < 2e-3, `σ_max/σ_y at the first yield: ${ratio}`);
  // bracketed by the sweep's own points: below at the point before, at or above at the point after
  const lo = Math.floor(lam * 16) / 16, hi = lo + 1 / 16;
  const [a, b] = await Promise.all([apiSolve(steelFlexure(fy * lo)), apiSolve(steelFlexure(fy * hi))]);
  assert.ok(a.segments[0].stress.max < 965e6 && b.segments[0].stress.max >= 965e6, 'the crossing lies between the sweep points around it');
  // the load shown is λ* × |F|
  assert.ok(Math.abs(Number(await cell.getAttribute('data-load')) - lam * fy) < 1e-9 * fy);
  assert.match(await cell.innerText(), /λ = 0\.389/);
  // a triangle on the deflection plot at that load, one per yielding model
  const mark = page.locator('#plot-defl .yield-mark[data-model="exact"]');
  assert.equal(await mark.count(), 1);
  assert.ok(Math.abs(Number(await mark.getAttribute('data-lambda')) - lam) < 1e-12);
  assert.ok((await page.locator('#plot-defl .yield-mark').count()) >= 5);
  assert.match(await page.innerText('#sweep-notes'), /first yield/);
});

test('curvature, moment and stress along s: every model overlaid; the profile is the API\'s', async () => {
  for (const k of ['curvature', 'moment', 'stress']) {
    const n = await page.locator(`[data-testid="plot-${k}"] .fl-series`).count();
    assert.ok(n >= MODELS.length, `${k}: ${n} curves`);
  }
  assert.equal(await page.locator('#profile-flexure-field').isHidden(), true, 'one flexure: no selector');
  // the stress plot's exact curve ends at 0 at the tip and starts at σ_max (the API's profile)
  const fy = (2 * EI_STEEL) / 0.03 ** 2;
  const api = await apiSolve(steelFlexure(fy));
  const page0 = await page.evaluate(() => {
    const p = window.flexlabDebug.state.models.exact.raw.segments[0].profile;
    return { s: [...p.s], stress: [...p.stress] };
  });
  assert.equal(page0.stress.length, api.segments[0].profile.stress.length);
  page0.stress.forEach((v, i) => assert.ok(Math.abs(v - api.segments[0].profile.stress[i]) <= 1e-6 * api.segments[0].stress.max));
  // the yield line
  assert.equal(await page.locator('[data-testid="plot-stress"] .fl-annotation').count(), 1);
});

test('CSV: a profile section per flexure with s, curvature, moment and stress columns per model', async () => {
  const csv = await page.evaluate(() => window.flexlabDebug.exportCsvText());
  const lines = csv.split('\n');
  const i = lines.findIndex((l) => l.startsWith('# Profile along flexure 1'));
  assert.ok(i >= 0, 'a profile section');
  const header = lines[i + 1].split(',');
  for (const m of MODELS) {
    for (const c of [`s_${m} [mm]`, `curvature_${m} [1/mm]`, `moment_${m} [N·mm]`, `stress_${m} [MPa]`]) assert.ok(header.includes(c), `column ${c}`);
  }
  const sCol = header.indexOf('stress_exact [MPa]');
  const first = lines[i + 2].split(',');
  const max = await page.evaluate(() => window.flexlabDebug.state.models.exact.raw.segments[0].stress.max);
  assert.ok(Math.abs(Number(first[sCol]) - max / 1e6) < 1e-6 * max / 1e6, `stress at s = 0: ${first[sCol]} MPa`);
  const json = await page.evaluate(() => window.flexlabDebug.exportJsonData());
  assert.deepEqual(json.scenario.segments[0].flexure.section, { width: 0.03, thickness: 0.0004 });
  assert.equal(json.ui.stiffness.from, 'section');
});

test('bad section input is reported next to its field; a typo too', async () => {
  await page.fill('#in-thickness', '-0.4');
  await settled(page);
  assert.equal(await page.getAttribute('#in-thickness', 'aria-invalid'), 'true');
  const msg = page.locator('#stiff-msg');
  assert.equal(await msg.isVisible(), true);
  assert.match(await msg.innerText(), /thickness t: must be > 0 \(entered −?-?0\.4 mm\)/);
  assert.equal(await page.getAttribute('#in-width', 'aria-invalid'), 'false');
  await page.fill('#in-thickness', 'abc');
  await settled(page);
  assert.match(await msg.innerText(), /“abc” is not a number/);
  await page.fill('#in-thickness', '0.4');
  await page.locator('#in-thickness').press('Enter');
  await sweepSettled(page);
  assert.equal(await page.getAttribute('#in-thickness', 'aria-invalid'), 'false');
  assert.equal(await msg.isHidden(), true);
});

test('a polymer says the linear-elastic model is a first estimate', async () => {
  await page.selectOption('#material', 'pla');
  await sweepSettled(page);
  assert.match(await page.innerText('#material-note'), /first estimate/);
  assert.equal(await page.inputValue('#in-E'), '2.3');
  // a thinner, softer flexure: larger EI ratio shown
  assert.match(await page.innerText('#stiff-derived'), /EI = E w t³\/12/);
  await page.selectOption('#material', 'steel301');
  await sweepSettled(page);
  assert.equal(await page.innerText('#material-note').then((t) => /first estimate/.test(t)), false);
});

test('the finger: a flexure selector for the plot along s; the link carries the section', async () => {
  await page.click('#preset-finger-closing');
  await sweepSettled(page);
  assert.equal(await page.locator('#profile-flexure-field').isVisible(), true);
  assert.equal(await page.locator('#profile-flexure option').count(), 2);
  const d = () => page.locator('[data-testid="plot-moment"] .fl-series').first().getAttribute('d');
  const d0 = await d();
  await page.selectOption('#profile-flexure', '1');
  await page.waitForFunction((old) => document.querySelector('[data-testid="plot-moment"] .fl-series')?.getAttribute('d') !== old, d0);
  const u1 = await uiState();
  assert.equal(u1.profileFlexure, 1, JSON.stringify({ pf: u1.profileFlexure, preset: u1.preset, n: u1.mech.segments.length, err: await page.evaluate(() => window.flexlabDebug.state.error) }));
  // the link: a fresh tab has the same section, material and stresses
  const hash = await page.evaluate(() => window.flexlabDebug.linkHash());
  const sf = await page.getAttribute('#stress-row-exact td[data-col="sf"]', 'data-value');
  const { page: p2, problems: pr2 } = await h.newPage({ viewport: { width: 1280, height: 900 } });
  await p2.goto(`${h.url}#${hash}`);
  await ready(p2);
  await sweepSettled(p2);
  const u2 = await p2.evaluate(() => window.flexlabDebug.getUiState());
  assert.equal(u2.stiffness.from, 'section');
  assert.equal(u2.profileFlexure, 1);
  assert.equal(await p2.isChecked('#stiff-section'), true);
  const sf2 = await p2.getAttribute('#stress-row-exact td[data-col="sf"]', 'data-value');
  assert.ok(Math.abs(Number(sf2) - Number(sf)) <= 1e-9 * Number(sf), `${sf2} vs ${sf}`);
  assert.deepEqual(pr2, []);
  await p2.close();
});

test('no console or page errors', async () => {
  assert.deepEqual(problems, []);
});
