// The mechanism editor and a drag: during a drag the scenario JSON is not rewritten (it follows
// when the drag ends), the editor's fields follow (on screen at ≤ 10 Hz, off screen when the
// drag pauses), the drag ends with the editor showing the final scenario, and text typed in the
// JSON before or during a drag is never overwritten.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, centre, frames } from './harness.mjs';

let h;
before(async () => {
  h = await openBrowser();
});
after(async () => {
  await h?.close();
});

/** The finger preset with the scenario JSON open. */
async function open(viewport) {
  const { context, page, problems } = await h.newPage({ viewport });
  await page.goto(h.url);
  await ready(page);
  await page.click('#preset-finger-closing');
  await settled(page);
  await page.evaluate(() => { /** @type {HTMLDetailsElement} */ (document.getElementById('json-details')).open = true; });
  await frames(page);
  return { context, page, problems };
}

/** What the JSON should show: the page's own format of the mechanism now. */
const expectedJSON = (page) => page.evaluate(async () => (await import('./mechanism.js')).formatJSON(window.flexlabDebug.state.ui.mech));
const boxValue = (page) => page.locator('#scenario-json').inputValue();
/** The distal pad's load: the state's, and the editor field's text for its fy. */
const padLoad = (page) => page.evaluate(() => {
  const m = window.flexlabDebug.state.ui.mech;
  const i = m.loads.length - 1;
  const inp = /** @type {HTMLInputElement} */ (document.querySelector(`#editor input[data-path="loads[${i}].force[1]"]`));
  return { force: m.loads[i].force, field: inp?.value };
});

/** Press on pad 1's handle and move along a loop (the pointer stays down). */
async function dragLoop(page, n = 30) {
  const c = await centre(page, '#pad-handle-1');
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= n; i++) {
    await page.mouse.move(c.x + 50 * Math.sin((2 * Math.PI * i) / n) + i, c.y + 25 * Math.sin((4 * Math.PI * i) / n) - i);
    await frames(page);
  }
  return c;
}

for (const [name, viewport, onScreen] of [
  ['editor off screen (1280×900)', { width: 1280, height: 900 }, false],
  ['editor on screen (1280×3800)', { width: 1280, height: 3800 }, true],
]) {
  test(`${name}: the JSON waits for the end of the drag, the fields follow, the drag ends with the final scenario`, async () => {
    const { context, page, problems } = await open(viewport);
    const onScreenNow = await page.evaluate(() => document.getElementById('scenario-json').getBoundingClientRect().bottom <= innerHeight);
    assert.equal(onScreenNow, onScreen, 'the JSON box is where this case needs it');
    const json0 = await boxValue(page);
    assert.equal(json0, await expectedJSON(page), 'before the drag: the scenario');
    const load0 = await padLoad(page);
    await dragLoop(page);
    assert.ok(await page.evaluate(() => !!window.flexlabDebug.state.drag), 'still dragging');
    assert.notDeepEqual((await padLoad(page)).force, load0.force, 'the drag moved the load');
    assert.equal(await boxValue(page), json0, 'the JSON is not rewritten during the drag');
    // the pointer rests, still down: the editor's fields (on or off screen) show the load
    await page.waitForFunction(() => {
      const d = window.flexlabDebug, s = d.state;
      if (!s.drag || s.inFlight || s.dirty) return false;
      const m = s.ui.mech, i = m.loads.length - 1;
      const inp = /** @type {HTMLInputElement} */ (document.querySelector(`#editor input[data-path="loads[${i}].force[1]"]`));
      return Math.abs(Number(inp.value) - m.loads[i].force[1]) <= 1e-6 * (1 + Math.abs(m.loads[i].force[1]));
    }, null, { timeout: 20000 });
    assert.ok(await page.evaluate(() => !!window.flexlabDebug.state.drag), 'the pointer is still down');
    await page.mouse.up();
    await settled(page);
    const json1 = await boxValue(page);
    assert.notEqual(json1, json0, 'the JSON changed');
    assert.equal(json1, await expectedJSON(page), 'after the drag: the final scenario');
    const l = await padLoad(page);
    assert.deepEqual(JSON.parse(json1).loads.at(-1).force, l.force, "the JSON's load is the dragged one");
    assert.equal(await page.locator('#json-status').textContent(), '', 'not marked edited');
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('text typed in the JSON before or during a drag is kept; Revert then shows the final scenario', async () => {
  const { context, page, problems } = await open({ width: 1280, height: 3800 });
  const box = page.locator('#scenario-json');
  // typed before the drag (then the pointer goes to a handle)
  await box.click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n// before');
  const typed = await boxValue(page);
  assert.match(await page.locator('#json-status').textContent(), /edited/);
  await dragLoop(page, 20);
  // typed during the drag (pointer still down): focus the box, type, move on
  await page.evaluate(() => {
    const b = /** @type {HTMLTextAreaElement} */ (document.getElementById('scenario-json'));
    b.focus();
    b.setSelectionRange(b.value.length, b.value.length);
  });
  await page.keyboard.type(' during');
  const c = await centre(page, '#pad-handle-1');
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(c.x + 2 * i, c.y + i);
    await frames(page);
  }
  await page.mouse.up();
  await settled(page);
  // past the drag's throttle and pause timers too (whatever they would render has rendered)
  await page.waitForFunction(() => {
    const p = /** @type {any} */ (window).flexlabDebug.panel;
    return !p.timer && !p.pauseTimer;
  }, null, { timeout: 5000 });
  await frames(page);
  assert.equal(await boxValue(page), `${typed} during`, 'the typed text is all there');
  assert.match(await page.locator('#json-status').textContent(), /edited/, 'still marked edited');
  // the drag applied its loads, not the text; Revert shows the scenario the drag ended on
  await page.click('#json-revert');
  assert.equal(await boxValue(page), await expectedJSON(page), 'Revert: the final scenario');
  assert.deepEqual(JSON.parse(await boxValue(page)).loads.at(-1).force, (await padLoad(page)).force);
  assert.deepEqual(problems, []);
  await context.close();
});
