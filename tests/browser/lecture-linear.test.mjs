// Issue 29 item 4, "where linear theory fails": a switchable linear-theory overlay, in the
// legend, on the main page (the small-deflection shape over the drawing and δ = FL³/3EI, or
// ML²/2EI for a tip moment, on the deflection plot) and on the analysis page (w(s) on the
// equilibrium shapes, y = FL³/3EI on the vertical load's tip deflection).
// Run: node --test lecture-linear.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, sweepSettled, screenshot } from './harness.mjs';

let h;
let page;
let problems;

before(async () => {
  h = await openBrowser();
  ({ page, problems } = await h.newPage({ viewport: { width: 1280, height: 1400 } }));
  await page.goto(h.url);
  await ready(page);
  await sweepSettled(page);
});

after(async () => {
  await h?.close();
});

const linearMark = () => page.locator('[data-testid="plot-defl"] .linear-mark');

test('main page: off by default; in the legend; on: the small-deflection shape and δ = FL³/3EI', async () => {
  await page.click('#preset-vertical-load'); // fy = 2 EI/L²
  await sweepSettled(page);
  assert.equal(await page.locator('#legend #toggle-linear').count(), 1, 'a switch in the legend');
  assert.equal(await page.isChecked('#toggle-linear'), false, 'off by default');
  assert.equal(await page.locator('[data-testid="plot-defl"] [data-series="linear-defl"]').count(), 0);
  await page.check('#toggle-linear');
  await sweepSettled(page);
  // the drawing: w(L) = FL³/3EI = 2/3, its end drawn at (L, 2/3) of the view
  const shape = page.locator('[data-testid="linear-shape"]');
  assert.ok(Math.abs(Number(await shape.getAttribute('data-tip')) - 2 / 3) < 1e-12, 'w(L) = FL³/3EI');
  const end = await page.evaluate(() => {
    const d = document.querySelector('[data-testid="linear-shape"]').getAttribute('d');
    const pts = d.slice(1).split('L').map((p) => p.split(',').map(Number));
    return { last: pts[pts.length - 1], want: window.flexlabDebug.toView?.(1, 2 / 3) ?? null, n: pts.length };
  });
  assert.equal(end.n, 49, 'the shape drawn at 49 points');
  if (end.want) assert.ok(Math.hypot(end.last[0] - end.want[0], end.last[1] - end.want[1]) < 0.02, `end at (L, 2/3): ${end.last} vs ${end.want}`);
  // the plot: the line through (α, α/3), labelled FL³/3EI
  assert.equal(await page.locator('[data-testid="plot-defl"] [data-series="linear-defl"]').count(), 1, 'a line on the deflection plot');
  assert.match(await page.locator('[data-testid="plot-defl"]').textContent(), /linear: FL³\/3EI/);
  assert.ok(Math.abs(Number(await linearMark().getAttribute('data-y1')) - 2 / 3) < 1e-12, 'slope: δ(λ = 1) = 2/3');
  await page.locator('#plots').scrollIntoViewIfNeeded();
  await screenshot(page, 'lecture-linear-main', { fullPage: false });
});

test('a tip moment: ML²/2EI; a chain: no overlay; off again: nothing drawn', async () => {
  await page.click('#preset-pure-moment');
  await sweepSettled(page);
  const m = Number(await page.inputValue('#in-m'));
  assert.ok(Math.abs(Number(await page.getAttribute('[data-testid="linear-shape"]', 'data-tip')) - m / 2) < 1e-8, 'w(L) = ML²/2EI');
  assert.match(await page.locator('[data-testid="plot-defl"]').textContent(), /linear: ML²\/2EI/);
  assert.ok(Math.abs(Number(await linearMark().getAttribute('data-y1')) - m / 2) < 1e-8);
  await page.click('#preset-finger-closing');
  await sweepSettled(page);
  assert.equal(await page.locator('[data-testid="plot-defl"] [data-series="linear-defl"]').count(), 0, 'no closed form for a chain');
  assert.equal(await page.locator('[data-testid="linear-shape"]').evaluate((p) => p.style.display), 'none');
  await page.click('#preset-vertical-load');
  await sweepSettled(page);
  await page.uncheck('#toggle-linear');
  await sweepSettled(page);
  assert.equal(await page.locator('[data-testid="plot-defl"] [data-series="linear-defl"]').count(), 0);
  assert.equal(await page.locator('[data-testid="linear-shape"]').evaluate((p) => p.style.display), 'none');
  assert.deepEqual(problems, []);
});

test('analysis page: w(s) on the shapes and y = FL³/3EI on the tip deflection, in its legend', async () => {
  const t = await h.newPage({ viewport: { width: 1280, height: 1400 } });
  await t.page.goto(`${h.url}analysis.html`);
  await t.page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await t.page.waitForFunction(() => document.querySelector('#plot-vy svg'));
  const line = '[data-testid="plot-vy"] [data-series="linear-vy"]';
  assert.equal(await t.page.locator(line).count(), 0, 'off by default');
  await t.page.check('#linear');
  assert.equal(await t.page.locator(line).count(), 1, 'the line on the tip-deflection plot');
  assert.match(await t.page.innerText('[data-testid="plot-vy"] .fl-legend'), /linear: y = FL³\/3EI/, 'in its legend');
  // fx = −10 alone: linear theory has no transverse deflection to draw
  assert.equal(await t.page.locator('[data-testid="eq-plot"] [data-series="linear-shape"]').count(), 0);
  await t.page.click('[data-testid="preset-fig4a"]'); // fy = 10, m = −2
  await t.page.waitForFunction(() => document.querySelector('[data-testid="eq-plot"] [data-series="linear-shape"]'), null, { timeout: 30000 });
  await screenshot(t.page, 'lecture-linear-analysis', { fullPage: false });
  await t.page.uncheck('#linear');
  assert.equal(await t.page.locator(line).count(), 0);
  assert.equal(await t.page.locator('[data-testid="eq-plot"] [data-series="linear-shape"]').count(), 0);
  assert.deepEqual(t.problems, []);
  await t.context.close();
});
