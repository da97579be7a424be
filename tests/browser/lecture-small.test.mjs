// Issue 29 item 8, the small things a lecturer met on the main, analysis and rig pages: load
// fields rounded after switching to steel, E = 0 an error beside the field (no "Infinity"), the
// vibration columns named for what they hold, the frequency-against-load sweep refined below
// the critical load, another flexure length no "snap-through", no "−0.000" on the analysis
// page, the rig's end marker inside its view in extreme poses.
// Run: node --test lecture-small.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, sweepSettled, frames } from './harness.mjs';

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

/** Significant digits of a number as typed (sign, point, exponent and leading zeros left out). */
const sigDigits = (s) => s.replace(/e.*$/i, '').replace(/[^\d]/g, '').replace(/^0+/, '').replace(/0+$/, '').length;

test('steel: the load fields show six significant digits, not 34.3111111', async () => {
  await page.click('#preset-vertical-load');
  await page.fill('#in-fx', '1');
  await page.press('#in-fx', 'Enter');
  await page.fill('#in-fy', '2');
  await page.press('#in-fy', 'Enter');
  await settled(page);
  await page.click('label:has(#units-steel)');
  await settled(page);
  const fx = await page.inputValue('#in-fx');
  const fy = await page.inputValue('#in-fy');
  assert.ok(Math.abs(Number(fx) - 0.03088e6 / 900) < 1e-3, `fx = 1 EI/L² in N: ${fx}`);
  assert.ok(sigDigits(fx) <= 6 && sigDigits(fy) <= 6, `fields rounded: fx ${fx}, fy ${fy}`);
  await page.click('label:has(#units-nondim)');
  await settled(page);
  assert.equal(await page.inputValue('#in-fx'), '1', 'back in EI/L²: the value set');
  assert.equal(await page.inputValue('#in-fy'), '2');
});

test('E = 0 typed: an error beside the field, no “yield strain = Infinity”', async () => {
  await page.click('#stiff-section');
  await settled(page);
  assert.match(await page.innerText('#stiff-derived'), /yield strain/);
  await page.fill('#in-E', '0');
  await settled(page);
  const derived = await page.innerText('#stiff-derived');
  assert.doesNotMatch(derived, /Infinity|NaN|∞/, `derived: ${derived}`);
  assert.equal(await page.locator('#stiff-msg').isVisible(), true, 'a message beside the fields');
  assert.match(await page.innerText('#stiff-msg'), /modulus E/);
  assert.equal(await page.getAttribute('#in-E', 'aria-invalid'), 'true');
  await page.selectOption('#material', { index: 1 });
  await settled(page);
  assert.equal(await page.locator('#stiff-msg').isVisible(), false, 'a preset material clears it');
  assert.doesNotMatch(await page.innerText('#stiff-derived'), /Infinity/);
});

const idle = async () => {
  await sweepSettled(page);
  await page.waitForFunction(() => window.flexlabDebug.vibrationIdle());
  await frames(page);
};

test('the vibration columns say what they hold; f₁ against λ refined below P_cr falls near 0', async () => {
  await page.click('#vib-title');
  await idle();
  const head = await page.innerText('#vib-table thead');
  assert.match(head, /ω1 √\(μL⁴\/EI\)/, `non-dimensional: ω₁√(μL⁴/EI), ${head}`);
  assert.doesNotMatch(head, /f1/, 'no f₁ over a non-dimensional ω');
  await page.click('label:has(#units-steel)');
  await idle();
  assert.match(await page.innerText('#vib-table thead'), /f1 Hz/, 'in Hz: f₁');
  await page.click('#vib-buckling');
  await idle();
  const sw = await page.evaluate(() => {
    const d = window.flexlabDebug.sweep.data;
    return { lambdas: d.lambdas, scm: d.models.scm.map((p) => p?.freqs?.[0] ?? null) };
  });
  const lc = Number(await page.getAttribute('[data-testid="plot-f1"] .euler-mark', 'data-lambda'));
  assert.ok(lc > 1 && lc < 1.5, `λ_cr = ${lc} on the plot`);
  const below = sw.lambdas.filter((l) => l < lc);
  const gap = lc - Math.max(...below);
  assert.ok(gap < 0.002 * lc, `a sweep point within 0.2 % below λ_cr: the nearest ${gap}`);
  const f = sw.scm;
  const fMin = Math.min(...f.filter((v) => v != null));
  assert.ok(fMin < 0.06 * f[0], `f₁ falls to ${fMin} from ${f[0]} (the uniform grid stopped at 17 %)`);
  assert.equal(sw.lambdas.indexOf(1) >= 0, true, 'λ = 1 is on the grid');
  const xs = await page.$$eval('[data-testid="plot-f1"] [data-series="scm-f1"] .fl-series', (p) => p.length);
  assert.equal(xs, 1);
  await page.click('#vib-title');
  await page.click('label:has(#units-nondim)');
  await settled(page);
});

test('another flexure length is no snap-through', async () => {
  if (await page.locator('#vib-details').getAttribute('open') != null) await page.click('#vib-title');
  await page.click('label:has(#units-nondim)');
  await page.click('#stiff-ei');
  await page.click('#preset-vertical-load');
  await settled(page);
  const sel = '#editor input[data-path="segments[0].flexure.length"]';
  await page.locator(sel).scrollIntoViewIfNeeded();
  await page.fill(sel, '3');
  await page.press(sel, 'Enter');
  await settled(page);
  await page.waitForFunction(() => window.flexlabDebug.state.shownMech.segments[0].flexure.length === 3);
  assert.doesNotMatch(await page.innerText('#note'), /snap/i, 'no snap-through for a longer flexure');
  await page.fill(sel, '1');
  await page.press(sel, 'Enter');
  await settled(page);
  assert.doesNotMatch(await page.innerText('#note'), /snap/i);
  assert.deepEqual(problems, []);
});

test('analysis page: a base moment that rounds to zero reads 0.000, not −0.000', async () => {
  const t = await h.newPage({ viewport: { width: 1280, height: 900 } });
  await t.page.goto(`${h.url}analysis.html`);
  await t.page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  for (const [fx, fy] of [['-10', '0'], ['-10', '-1e-9'], ['0', '-1e-7']]) {
    await t.page.fill('#fx', fx);
    await t.page.fill('#fy', fy);
    await t.page.press('#fy', 'Enter');
    await t.page.waitForFunction(() => document.querySelectorAll('#eq-list li').length > 0);
    await t.page.waitForTimeout(400);
    const list = await t.page.innerText('#eq-list');
    assert.match(list, /Mbase = /, list);
    assert.doesNotMatch(list, /−0\.0+(?!\d*[1-9])/, `fx ${fx}, fy ${fy}: ${list}`);
  }
  assert.deepEqual(t.problems, []);
  await t.context.close();
});

test('rig: the end marker and its label stay inside the view in extreme poses', async () => {
  const t = await h.newPage({ viewport: { width: 1280, height: 900 } });
  await t.page.goto(`${h.url}rig.html`);
  await t.page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  // (step by step, as a hand on the sliders goes: the view is kept while the arm stays in it)
  const poses = [];
  for (let i = 1; i <= 8; i++) poses.push([134.1 + (i * (180 - 134.1)) / 8, 100.1 + (i * (160 - 100.1)) / 8]);
  for (let i = 1; i <= 8; i++) poses.push([180 - (i * 90) / 8, 160]);
  for (let i = 1; i <= 8; i++) poses.push([90, 160 - (i * 100) / 8]);
  for (const [a, b] of poses) {
    const [l1, l2] = [a.toFixed(1), b.toFixed(1)];
    const y0 = await t.page.locator('#out-y').innerText();
    await t.page.fill('#l01-num', l1);
    await t.page.fill('#l02-num', l2);
    await t.page.waitForFunction((y) => document.querySelector('#out-y').textContent !== y, y0, { timeout: 15000 }).catch(() => {});
    await t.page.waitForTimeout(150);
    const r = await t.page.evaluate(() => {
      const svg = document.querySelector('#rig').getBoundingClientRect();
      const mark = document.querySelector('#rig [data-testid="end-mark"]').getBoundingClientRect();
      const label = [...document.querySelectorAll('#rig text')].find((x) => x.textContent === 'end')?.getBoundingClientRect();
      const inside = (b) => !b || (b.top >= svg.top - 0.5 && b.bottom <= svg.bottom + 0.5 && b.left >= svg.left - 0.5 && b.right <= svg.right + 0.5);
      return { ok: inside(mark) && inside(label), svg: [svg.top, svg.bottom], mark: [mark.top, mark.bottom], label: label && [label.top, label.bottom] };
    });
    assert.ok(r.ok, `rods ${l1}, ${l2} mm: ${JSON.stringify(r)}`);
  }
  assert.deepEqual(t.problems, []);
  await t.context.close();
});
