// Issue 29 item 3: full screen is a presentation layout that uses the whole screen — the
// drawing, the key numbers and one chosen plot — at a presenter scale (text ≥ 24 px at
// 1920×1080, measured against a 24 px reference in the same font; lines about twice as
// wide), with no empty "How to use" heading. Run: node --test lecture-present.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, sweepSettled, screenshot } from './harness.mjs';

let h;
let page;
let problems;

before(async () => {
  h = await openBrowser();
  ({ page, problems } = await h.newPage({ viewport: { width: 1920, height: 1080 } }));
  await page.goto(h.url);
  await ready(page);
  await sweepSettled(page);
});

after(async () => {
  await h?.close();
});

const exactWidth = () => page.evaluate(() => parseFloat(getComputedStyle(document.querySelector('#view .shape.m-exact')).strokeWidth));

/** Every visible text of the presented figure whose box is smaller than a 24 px reference. */
const smallTexts = () => page.evaluate(() => {
  const ref = document.createElement('span');
  ref.textContent = 'Ag 0.5';
  ref.style.cssText = 'font: 24px system-ui, sans-serif; position: absolute; left: 0; top: 0;';
  document.querySelector('#figure').append(ref);
  const refH = ref.getBoundingClientRect().height;
  ref.remove();
  const sel = ['#legend .legend-label', '#present-numbers dt', '#present-numbers dd', '#badges .badge', '#view text', '#present-plot-slot svg text', '#present-side label', '.present-actions button'];
  const out = [];
  let n = 0;
  for (const el of document.querySelectorAll(sel.join(','))) {
    const r = el.getBoundingClientRect();
    if (!el.textContent.trim() || r.width === 0 || getComputedStyle(el).visibility === 'hidden' || getComputedStyle(el).display === 'none') continue;
    n++;
    // (an SVG text's box is its glyphs' cell, as an inline box's: the same measure as the reference)
    if (r.height < refH - 0.5) out.push({ text: el.textContent.trim().slice(0, 30), h: Math.round(r.height * 10) / 10 });
  }
  return { refH, n, small: out };
});

const rect = (sel) => page.evaluate((s) => {
  const r = document.querySelector(s)?.getBoundingClientRect();
  return r && { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height };
}, sel);

test('full screen at 1920×1080: the drawing, the key numbers and a plot fill the screen at a presenter scale', async () => {
  const w0 = await exactWidth();
  await page.click('#fullscreen');
  await page.waitForFunction(() => document.querySelector('#figure').classList.contains('presenting'));
  await page.waitForTimeout(400); // (the plots redraw on the next frames of their resize)
  await page.waitForFunction(() => document.querySelector('#present-plot-slot #plot-defl svg'));
  const view = await rect('#view');
  const nums = await rect('#present-numbers');
  const plot = await rect('#present-plot-slot #plot-defl svg');
  for (const [name, r] of Object.entries({ view, nums, plot })) {
    assert.ok(r && r.width > 0 && r.top >= 0 && r.left >= 0 && r.bottom <= 1080 + 0.5 && r.right <= 1920 + 0.5, `${name} on the screen: ${JSON.stringify(r)}`);
  }
  assert.ok(view.width > 900, `the drawing is large: ${view.width} px (it was about 470)`);
  assert.ok(plot.width > 550, `the plot is large: ${plot.width} px`);
  assert.ok(plot.left > view.right, 'the plot beside the drawing');
  assert.match(await page.innerText('#present-numbers'), /α = \|F\|L²\/EI\s+2\.000/);
  assert.match(await page.innerText('#present-numbers'), /exact tip \(x, y\) \[L\]\s+\(0\.839, 0\.493\)/);
  // no empty "How to use" heading
  assert.equal(await page.locator('#how-title').isVisible(), false, 'no “How to use” heading');
  // text ≥ 24 px
  const t = await smallTexts();
  assert.ok(t.n > 40, `texts measured: ${t.n}`);
  assert.deepEqual(t.small, [], `text smaller than 24 px (reference box ${t.refH} px)`);
  // lines at the presenter scale
  const w1 = await exactWidth();
  assert.ok(w1 >= 1.9 * w0, `the exact shape's line ${w0} → ${w1} px`);
  await screenshot(page, 'lecture-present-1080-light', { fullPage: false });
  // another plot chosen: it takes the slot, the deflection plot goes home
  await page.selectOption('#present-plot', 'plot-err');
  assert.equal(await page.locator('#present-plot-slot #plot-err').count(), 1);
  assert.equal(await page.locator('.sweep-plots #plot-defl').count(), 1, 'the deflection plot back in the sweep section');
  await page.emulateMedia({ colorScheme: 'dark' });
  await page.waitForTimeout(200);
  await screenshot(page, 'lecture-present-1080-dark', { fullPage: false });
  await page.emulateMedia({ colorScheme: 'light' });
  // leave: everything back where it was
  await page.click('#fullscreen');
  await page.waitForFunction(() => !document.querySelector('#figure').classList.contains('presenting'));
  const order = await page.$$eval('#plots .sweep-plots > .plot', (els) => els.map((e) => e.id));
  assert.deepEqual(order, ['plot-defl', 'plot-err', 'plot-comp'], 'the plots back in their order');
  assert.equal(await exactWidth(), w0, 'the lines back to their width');
  assert.equal(await page.getAttribute('#fullscreen', 'aria-pressed'), 'false');
  assert.deepEqual(problems, []);
});

test('1280×800 and a phone: the layout fits the screen', async () => {
  for (const [width, height, name] of [[1280, 800, 'lecture-present-1280'], [390, 844, 'lecture-present-phone']]) {
    const t = await h.newPage({ viewport: { width, height } });
    await t.page.goto(h.url);
    await ready(t.page);
    await sweepSettled(t.page);
    await t.page.click('#fullscreen');
    await t.page.waitForFunction(() => document.querySelector('#figure').classList.contains('presenting'));
    await t.page.waitForTimeout(400);
    const v = await t.page.evaluate(() => document.querySelector('#view').getBoundingClientRect().toJSON());
    assert.ok(v.width > 0.45 * Math.min(width, 1000) && v.right <= width + 0.5, `${name}: the drawing ${JSON.stringify(v)}`);
    const sw = await t.page.evaluate(() => document.querySelector('#figure').scrollWidth - document.querySelector('#figure').clientWidth);
    assert.ok(sw <= 1, `${name}: no sideways scroll (${sw} px)`);
    await screenshot(t.page, name, { fullPage: false });
    await t.page.keyboard.press('f');
    await t.page.waitForFunction(() => !document.querySelector('#figure').classList.contains('presenting'));
    assert.deepEqual(t.problems, []);
    await t.context.close();
  }
});
