// The teaching side of the main page: load-sweep plots that follow the drag, the "What am I
// seeing?" panel, keyboard / touch / pen handles, loads past what a model can follow (message,
// last good shape, responsive page), the 360 px layout and screenshots (desktop, phone, dark).
// Debian chromium via playwright-core (harness.mjs). Run: node --test teaching.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, sweepSettled, centre, screenshot, numbersIn, MODELS, framesWhileSolving, responsive } from './harness.mjs';

/** One animation frame of the page: touch and pen moves are paced by its frames. */
const nextFrame = (p) => p.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(undefined))));

let h;
let page;
let problems;

before(async () => {
  h = await openBrowser();
  ({ page, problems } = await h.newPage());
  await page.goto(h.url);
  await ready(page);
  await sweepSettled(page);
});

after(async () => {
  await h?.close();
});

/** The markers of the state on screen in one plot: [{model, x, y}]. */
const marks = (id) =>
  page.$$eval(`#${id} .fl-point.now`, (ps) => ps.map((p) => ({ model: p.dataset.model, key: p.dataset.key, x: Number(p.dataset.x), y: Number(p.dataset.y) })));
const seriesIds = (id) => page.$$eval(`#${id} .fl-series-group`, (gs) => gs.filter((g) => g.querySelector('path')).map((g) => g.dataset.series));
const curves = () => page.evaluate(() => {
  const c = window.flexlabDebug.plotCurves();
  return c && { x: c.curves?.x, models: c.curves?.models, labels: c.labels, current: c.current };
});
const exactTip = async () => numbersIn(await page.locator('#row-exact').innerText()).slice(0, 3);

test('three plots: deflection, error against exact, compliance; one curve per shown model, the state on screen marked', async () => {
  await page.click('#preset-vertical-load');
  await sweepSettled(page);
  const defl = await seriesIds('plot-defl');
  assert.deepEqual(defl, MODELS.map((m) => `${m}-defl`), 'a deflection curve per model');
  assert.deepEqual(await seriesIds('plot-err'), MODELS.filter((m) => m !== 'exact').map((m) => `${m}-err`), 'error curves (not for exact)');
  const comp = await seriesIds('plot-comp');
  assert.equal(comp.length, 2 * MODELS.length, 'major and minor compliance per model');
  // the markers sit at the current load α = 2 and at the current deflection / compliance
  const [x, y] = await exactTip();
  const m = await marks('plot-defl');
  const ex = m.find((p) => p.model === 'exact');
  assert.ok(ex && Math.abs(ex.x - 2) < 1e-12, `exact marker at α = 2: ${JSON.stringify(ex)}`);
  assert.ok(Math.abs(ex.y - Math.hypot(x - 1, y)) < 1e-4, `marker at the tip deflection ${Math.hypot(x - 1, y)}`);
  const cm = await marks('plot-comp');
  const major = Number((await page.locator('#c-0-exact td[data-col="max"] .v').innerText()).replace('−', '-'));
  assert.ok(Math.abs(cm.find((p) => p.model === 'exact' && p.key === 'major').y - major) < 1e-3 * major, 'compliance marker = table');
  // CC and PRB: no compliance across their one degree of freedom
  const c = await curves();
  for (const id of ['cc', 'prb']) assert.ok(c.models[id].minor.every((v) => v === 0), `${id}: minor compliance 0 along the sweep`);
  assert.ok(c.models.scm.minor.slice(1).every((v) => v > 0), 'SCM-3 has a minor compliance');
  // the curve passes through the marker
  const i1 = c.x.findIndex((v) => Math.abs(v - 2) < 1e-12);
  assert.ok(Math.abs(c.models.exact.defl[i1] - ex.y) < 1e-9, 'exact curve passes through the state on screen');
  assert.equal(c.labels.x, 'α = |F|L²/EI');
  assert.match(await page.locator('#plots-title').innerText(), /λ from 0 to 1\.5/);
  // a longer sweep: λ up to 3 (α up to 6), kept in the link
  await page.selectOption('#sweep-max', '3');
  await sweepSettled(page);
  const c3 = await curves();
  assert.ok(Math.abs(c3.x[c3.x.length - 1] - 6) < 1e-12, `sweep to α = 6: ${c3.x[c3.x.length - 1]}`);
  assert.equal((await page.evaluate(() => window.flexlabDebug.getUiState())).plots.lambdaMax, 3);
  await page.selectOption('#sweep-max', '1.5');
  await sweepSettled(page);
  assert.deepEqual(problems, []);
});

test('the plots follow a drag live and settle on the new load', async () => {
  // the plots on screen with the drawing (off screen their markers wait for the end of the drag)
  const vp = page.viewportSize();
  await page.setViewportSize({ width: vp.width, height: 1500 });
  try {
    await plotsFollowDrag();
  } finally {
    await page.setViewportSize(vp);
  }
});

async function plotsFollowDrag() {
  await page.click('#preset-vertical-load');
  await sweepSettled(page);
  const n0 = await page.evaluate(() => window.flexlabDebug.sweep.count);
  const x0 = (await marks('plot-defl')).find((p) => p.model === 'exact').x;
  const c = await centre(page, '#tip-handle');
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  const xs = [];
  for (let i = 1; i <= 30; i++) {
    await page.mouse.move(c.x + 4 * i, c.y - 3 * i);
    if (i % 10 === 0) {
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      xs.push((await marks('plot-defl')).find((p) => p.model === 'exact')?.x);
    }
  }
  await page.mouse.up();
  await sweepSettled(page);
  assert.ok(xs.some((x) => x !== x0), `the marker moved during the drag: ${x0} -> ${xs}`);
  const n1 = await page.evaluate(() => window.flexlabDebug.sweep.count);
  assert.ok(n1 > n0, 'the sweep ran again');
  const alpha = Number(await page.locator('#alpha').innerText());
  const ex = (await marks('plot-defl')).find((p) => p.model === 'exact');
  assert.ok(Math.abs(ex.x - alpha) < 2e-3, `marker at the new α ${alpha}: ${ex.x}`);
  const cv = await curves();
  assert.ok(Math.abs(cv.x[16] - ex.x) < 1e-9, 'the settled sweep is the one of the new load (λ = 1 at the marker)');
  assert.deepEqual(problems, []);
}

test('a model that cannot follow the sweep leaves a gap and the page says where', async () => {
  await page.click('#preset-finger-closing');
  await settled(page);
  await page.fill('#in-tension', '6');
  await page.press('#in-tension', 'Enter');
  await sweepSettled(page, 40000);
  const c = await curves();
  assert.equal(c.labels.x, 'tendon tension T [EI/L²]');
  const ex = c.models.exact.defl;
  const last = ex.length - 1;
  assert.ok(Number.isFinite(ex[16]), 'the state on screen is on the curve');
  assert.ok(!Number.isFinite(ex[last]), `no exact equilibrium at T = ${c.x[last]}: a gap, not a wrong point`);
  assert.match(await page.locator('#sweep-notes').innerText(), /Exact: (lost|not followed)/);
  // the path drawn has no point there
  const d = await page.$eval('#plot-defl [data-series="exact-defl"] path', (p) => p.getAttribute('d'));
  assert.ok((d.match(/[ML]/g) ?? []).length < ex.length, 'fewer path points than sweep points');
  await page.fill('#in-tension', '2.5');
  await page.press('#in-tension', 'Enter');
  await sweepSettled(page, 40000);
  assert.deepEqual(problems, []);
});

test('past what a model can follow: the message names it, the last good shape stays, the page stays responsive', async () => {
  await page.click('#preset-finger-closing');
  await sweepSettled(page);
  const shapes0 = await Promise.all(MODELS.map((m) => page.locator(`#shape-${m}`).getAttribute('d')));
  const tip0 = await exactTip();
  // a tension the exact model cannot follow (load continuation stalls: the chain would snap through)
  await page.fill('#in-tension', '10');
  await page.press('#in-tension', 'Enter');
  const frames = await framesWhileSolving(page);
  assert.ok(responsive(frames), `page responsive while solving (${JSON.stringify(frames)}: frames drawn while it was in flight)`);
  await settled(page, 30000);
  const msg = page.locator('#message');
  await msg.waitFor({ state: 'visible', timeout: 10000 });
  const text = await msg.innerText();
  assert.match(text, /last good picture/i, text);
  assert.match(text, /Exact: /, 'names the model');
  assert.match(text, /no exact equilibrium found|not converged|stalled/i, 'says why');
  assert.match(await page.locator('#badges').innerText(), /last good picture/i);
  assert.deepEqual(await Promise.all(MODELS.map((m) => page.locator(`#shape-${m}`).getAttribute('d'))), shapes0, 'last good shapes kept');
  assert.deepEqual(await exactTip(), tip0, 'last good numbers kept');
  assert.match(await page.locator('#row-exact').innerText(), /not converged, last good shown/);
  await screenshot(page, 'teaching-past-limit');
  // dragging a pad handle past the limit (every load along the drag is one the exact chain cannot
  // follow at T = 10): the same story during the drag, pointer down, solves done, and after it
  const c = await centre(page, '#pad-handle-1');
  const rounds = () => page.evaluate(() => window.flexlabDebug.stats.solveRounds);
  const r0 = await rounds();
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 15; i++) {
    await page.mouse.move(c.x - 4 * i, c.y + 3 * i);
    await nextFrame(page);
  }
  await page.waitForFunction((n) => window.flexlabDebug.stats.solveRounds >= n + 3 && !window.flexlabDebug.state.inFlight, r0, { timeout: 30000 });
  assert.ok(await page.evaluate(() => !!window.flexlabDebug.state.drag), 'the pointer is still down');
  const fDrag = await page.evaluate(() => window.flexlabDebug.getUiState().mech.loads[1].force);
  assert.ok(Math.hypot(fDrag[0], fDrag[1] + 0.05) > 1e-3, `the drag moved the distal pad load: ${fDrag}`);
  assert.equal(await msg.isVisible(), true, 'message kept during the drag');
  assert.match(await msg.innerText(), /Exact: /, 'still names the model');
  assert.match(await page.locator('#row-exact').innerText(), /not converged, last good shown/, 'table during the drag');
  assert.deepEqual(await page.locator('#shape-exact').getAttribute('d'), shapes0[0], 'last good exact shape during the drag');
  await page.mouse.up();
  await settled(page, 30000);
  assert.ok((await rounds()) > r0 + 3, 'solved along the drag');
  assert.equal(await msg.isVisible(), true, 'message after the drag');
  assert.match(await page.locator('#row-exact').innerText(), /not converged, last good shown/);
  assert.deepEqual(await page.locator('#shape-exact').getAttribute('d'), shapes0[0], 'last good exact shape after the drag');
  assert.deepEqual(await exactTip(), tip0, 'last good numbers after the drag');
  // the pad load back to the preset's, then the tension
  await page.selectOption('#load-target', '1');
  await page.fill('#in-fx', '0');
  await page.press('#in-fx', 'Enter');
  await page.fill('#in-fy', '-0.05');
  await page.press('#in-fy', 'Enter');
  await settled(page, 30000);
  // it recovers when the load comes back: the preset's own tension 2.5 typed again is a
  // cold solve, the same one the preset made, so the numbers and shapes are those of before
  await page.fill('#in-tension', '2.5');
  await page.press('#in-tension', 'Enter');
  await settled(page, 30000);
  assert.equal(await msg.isVisible(), false, 'message cleared once a load can be followed');
  const back = await exactTip();
  assert.equal(back.length, 3, 'tip x, y, angle shown');
  assert.deepEqual(back, tip0, 'numbers back: those of the same cold solve before');
  assert.deepEqual(await Promise.all(MODELS.map((m) => page.locator(`#shape-${m}`).getAttribute('d'))), shapes0, 'shapes back');
  assert.deepEqual(problems, []);
});

test('keyboard: every handle moves with the arrow keys, with a visible focus ring and an ARIA label', async () => {
  await page.click('#preset-vertical-load');
  await settled(page);
  const tip = page.locator('#tip-handle');
  assert.match(await tip.getAttribute('aria-label'), /Tip force handle: fx 0\.0000, fy 2\.0000/);
  assert.equal(await tip.getAttribute('role'), 'button');
  await tip.focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await settled(page);
  assert.equal(Number(await page.inputValue('#in-fx')), 0.2, 'ArrowRight ×2: fx = 0.2');
  const ring = await page.evaluate(() => getComputedStyle(document.querySelector('#tip-handle .handle-ring')).opacity);
  assert.ok(Number(ring) > 0.5, 'focus ring visible');
  await page.keyboard.press('Home');
  await settled(page);
  assert.equal(Number(await page.inputValue('#in-fy')), 0, 'Home clears the load');
  // routing points and probes (edit points mode) on the finger
  await page.click('#preset-finger-closing');
  await settled(page);
  await page.check('#edit-points');
  for (const id of ['probe-handle-1', 'route-handle-2']) {
    const hnd = page.locator(`#${id}`);
    assert.match(await hnd.getAttribute('aria-label'), /(Probe|Tendon routing point) \d \(segment \d at/);
    const before = JSON.stringify(await page.evaluate(() => window.flexlabDebug.getUiState().mech));
    await hnd.focus();
    await page.keyboard.press('Shift+ArrowUp');
    await settled(page);
    const after = JSON.stringify(await page.evaluate(() => window.flexlabDebug.getUiState().mech));
    assert.notEqual(after, before, `${id} moved with the arrow key`);
  }
  await page.uncheck('#edit-points');
  await page.click('#preset-vertical-load');
  await settled(page);
  assert.deepEqual(problems, []);
});

test('touch and pen drags move the load like the mouse', async () => {
  const t = await h.newPage({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  await t.page.goto(h.url);
  await ready(t.page);
  await settled(t.page);
  const cdp = await t.context.newCDPSession(t.page);
  const fy = async () => Number(await t.page.inputValue('#in-fy'));
  const fx = async () => Number(await t.page.inputValue('#in-fx'));
  await t.page.locator('#tip-handle').scrollIntoViewIfNeeded();
  let c = await (async () => { const b = await t.page.locator('#tip-handle').boundingBox(); return { x: b.x + b.width / 2, y: b.y + b.height / 2 }; })();
  const fx0 = await fx();
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: c.x, y: c.y }] });
  for (let i = 1; i <= 12; i++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: c.x - 5 * i, y: c.y + 2 * i }] });
    await nextFrame(t.page);
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await settled(t.page);
  assert.ok(await fx() < fx0 - 0.1, `touch drag to the left lowered fx: ${fx0} -> ${await fx()}`);
  // pen
  const b = await t.page.locator('#tip-handle').boundingBox();
  c = { x: b.x + b.width / 2, y: b.y + b.height / 2 };
  const fy0 = await fy();
  const pen = (type, x, y) => cdp.send('Input.dispatchMouseEvent', { type, x, y, button: 'left', buttons: type === 'mouseReleased' ? 0 : 1, clickCount: 1, pointerType: 'pen' });
  await pen('mousePressed', c.x, c.y);
  for (let i = 1; i <= 12; i++) {
    await pen('mouseMoved', c.x, c.y - 4 * i);
    await nextFrame(t.page);
  }
  await pen('mouseReleased', c.x, c.y - 48);
  await settled(t.page);
  assert.ok(await fy() > fy0 + 0.1, `pen drag upward raised fy: ${fy0} -> ${await fy()}`);
  assert.deepEqual(t.problems, []);
  await t.context.close();
});

test('"What am I seeing?" explains the equations (with paper equation numbers), the assumptions and the rank-1 ellipses', async () => {
  const d = page.locator('#explain');
  assert.equal(await d.evaluate((e) => e.open), false, 'collapsed by default');
  await page.click('#explain summary');
  const text = await d.innerText();
  for (const re of [/eq\. 5/, /eq\. 24/, /eq\. 3\.3/, /C = J K−1 Jᵀ/, /rank one/, /no compliance across its one degree of freedom/i, /γ = 0\.85/, /α = \|F\| L²\/EI/]) {
    assert.match(text, re);
  }
  await page.click('#explain summary');
  // and on the other pages
  for (const p of ['analysis.html', 'rig.html']) {
    const o = await h.newPage();
    await o.page.goto(h.url + p);
    const t = await o.page.locator(p === 'rig.html' ? '.about' : '#explain').textContent();
    assert.match(t, /What am I seeing/);
    assert.match(t, /3\.3/, `${p}: paper 002 eq. 3.3`);
    await o.page.selectOption('#theme', 'dark');
    assert.equal(await o.page.getAttribute('html', 'data-theme'), 'dark', `${p}: theme choice`);
    assert.deepEqual(o.problems, []);
    await o.context.close();
  }
});

test('layout: no horizontal scroll from 360 px up; screenshots desktop, phone, dark', async () => {
  await page.click('#preset-vertical-load');
  await sweepSettled(page);
  await page.locator('#tip-handle').blur();
  await page.setViewportSize({ width: 1280, height: 900 });
  await sweepSettled(page);
  await screenshot(page, 'teaching-desktop-1280');
  for (const w of [360, 414, 768, 1024]) {
    await page.setViewportSize({ width: w, height: 740 });
    await sweepSettled(page);
    const [sw, iw] = await page.evaluate(() => [document.documentElement.scrollWidth, window.innerWidth]);
    assert.ok(sw <= iw, `no horizontal scroll at ${w} px (scrollWidth ${sw} > ${iw})`);
  }
  await page.setViewportSize({ width: 360, height: 740 });
  await sweepSettled(page);
  // controls stack: the plots sit one above the other, every control inside the viewport
  const boxes = await page.$$eval('#plot-defl, #plot-err, #plot-comp', (es) => es.map((e) => e.getBoundingClientRect().toJSON()));
  assert.ok(boxes[1].top >= boxes[0].bottom - 1 && boxes[2].top >= boxes[1].bottom - 1, 'plots stacked');
  const outside = await page.$$eval('button, input, select, textarea, summary', (es) =>
    es.filter((e) => e.offsetParent && (e.getBoundingClientRect().right > innerWidth + 0.5 || e.getBoundingClientRect().left < -0.5)).map((e) => e.id || e.outerHTML.slice(0, 60)));
  assert.deepEqual(outside, [], 'every control within 360 px');
  await screenshot(page, 'teaching-phone-360');
  await page.selectOption('#theme', 'dark');
  await sweepSettled(page);
  await screenshot(page, 'teaching-phone-360-dark');
  await page.setViewportSize({ width: 1280, height: 900 });
  await sweepSettled(page);
  await screenshot(page, 'teaching-desktop-dark');
  await page.selectOption('#theme', 'auto');
  assert.deepEqual(problems, []);
});
