// Issue 29 item 6: the badges never cover a load handle (at α ≈ 3 the handle sat under
// "exact: stable"; with a steel section under "⚠ yielded"), and the axis lock (Shift while
// dragging, or the toggle) keeps the load's direction while the arrow's tip moves.
// Run: node --test lecture-handles.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, centre, screenshot } from './harness.mjs';

let h;
let page;
let problems;

before(async () => {
  h = await openBrowser();
  ({ page, problems } = await h.newPage({ viewport: { width: 1280, height: 800 } }));
  await page.goto(h.url);
  await ready(page);
  await settled(page);
});

after(async () => {
  await h?.close();
});

const typeLoad = async (k, v) => {
  await page.fill(`#in-${k}`, String(v));
  await page.press(`#in-${k}`, 'Enter');
  await settled(page);
};

/** Every badge's box against the tip handle's (4 px apart at least), in page pixels. */
const overlaps = () => page.evaluate(() => {
  const hd = document.querySelector('#tip-handle .handle-knob')?.getBoundingClientRect() ?? document.querySelector('#tip-handle').getBoundingClientRect();
  return [...document.querySelectorAll('#badges .badge')].map((b) => {
    const r = b.getBoundingClientRect();
    const hit = !(r.right < hd.left - 4 || r.left > hd.right + 4 || r.bottom < hd.top - 4 || r.top > hd.bottom + 4);
    return { text: b.textContent, hit, badge: [r.left, r.top, r.right, r.bottom].map(Math.round), handle: [hd.left, hd.top, hd.right, hd.bottom].map(Math.round) };
  });
});

test('no badge over the handle for tip loads α = 2.6 … 3.4 in every direction up to 150°', async () => {
  await page.click('#preset-vertical-load');
  await settled(page);
  // (at α = 3.2, 60° the handle sat under “exact: stable” at 1280 × 800)
  for (const a of [2.6, 3, 3.2, 3.4]) {
    for (const deg of [0, 30, 60, 90, 120, 150]) {
      await typeLoad('fx', (a * Math.cos((deg * Math.PI) / 180)).toFixed(3));
      await typeLoad('fy', (a * Math.sin((deg * Math.PI) / 180)).toFixed(3));
      const o = await overlaps();
      assert.ok(o.length >= 1, `badges at α = ${a}, ${deg}°`);
      for (const b of o) assert.ok(!b.hit, `α = ${a}, ${deg}°: “${b.text}” covers the handle ${JSON.stringify(b)}`);
      if (a === 3.2 && deg === 60) await screenshot(page, 'lecture-badges-alpha3', { fullPage: false });
    }
  }
  await typeLoad('fx', 0);
});

test('steel section, yielded: the “⚠ yielded” badge is not over the handle', async () => {
  await page.click('label:has(#units-steel)');
  await page.click('#stiff-section');
  await settled(page);
  let seen = false;
  for (const fyNondim of [1, 2, 3, 4, 6]) {
    await typeLoad('fy', (fyNondim * 0.03088e6) / 900);
    const o = await overlaps();
    if (o.some((b) => /yielded/.test(b.text))) seen = true;
    for (const b of o) assert.ok(!b.hit, `fy = ${fyNondim} EI/L²: “${b.text}” covers the handle ${JSON.stringify(b)}`);
  }
  assert.ok(seen, 'the yield badge was shown');
  await page.click('#stiff-ei');
  await page.click('label:has(#units-nondim)');
  await settled(page);
  assert.deepEqual(problems, []);
});

/** Drag the tip handle straight up by 20 × 6 px, `shift` held; the load after it settles. */
async function dragUp(shift) {
  await page.click('#preset-vertical-load');
  await settled(page);
  const c = await centre(page, '#tip-handle');
  await page.mouse.move(c.x, c.y);
  if (shift) await page.keyboard.down('Shift');
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) await page.mouse.move(c.x, c.y - 6 * i);
  await page.waitForFunction(() => {
    const s = window.flexlabDebug.state;
    return !s.track && !s.inFlight && !s.dirty;
  }, null, { timeout: 20000 }).catch(() => {});
  await page.mouse.up();
  if (shift) await page.keyboard.up('Shift');
  await settled(page);
  return page.evaluate(() => [...window.flexlabDebug.state.shownMech.loads[0].force]);
}

test('axis lock: Shift while dragging, or the toggle, keeps the load vertical', async () => {
  const free = await dragUp(false);
  assert.ok(Math.abs(free[0]) > 0.05, `without the lock the arrow's moving tip tilts the load: fx = ${free[0]}`);
  const locked = await dragUp(true);
  assert.equal(locked[0], 0, `Shift held: fx stays 0 (${locked})`);
  assert.ok(locked[1] > 2.5, `and fy grows: ${locked[1]}`);
  await page.check('#axis-lock');
  const toggled = await dragUp(false);
  assert.equal(toggled[0], 0, `the toggle on: fx stays 0 (${toggled})`);
  assert.ok(toggled[1] > 2.5, `fy ${toggled[1]}`);
  assert.ok(Math.abs(toggled[1] - locked[1]) < 0.05 * locked[1], `the same drag, the same load: ${toggled[1]} vs ${locked[1]}`);
  await page.uncheck('#axis-lock');
  assert.deepEqual(problems, []);
});
