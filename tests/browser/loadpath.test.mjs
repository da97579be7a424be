// Issue 11, the page's half: a typed load, a link and a drag to the same load give the same
// equilibrium when the path from rest has no fold. A load typed into a field (or a preset, or
// Home) is solved cold (no `previous`: the solver's equilibrium reached by loading from rest);
// a drag or a key nudge follows warm from the picture; a link carries the state on screen.
// Debian chromium via playwright-core (harness.mjs). Run: node --test loadpath.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, centre, drag } from './harness.mjs';

const TOL = 1e-6; // in L (non-dimensional units: L = EI = 1)

let h;
let page;
const problems = [];

before(async () => {
  h = await openBrowser();
  ({ page } = await h.newPage({ viewport: { width: 1280, height: 900 } }, problems));
  await page.goto(h.url);
  await ready(page);
  await settled(page);
  // record every solve round's jobs: was a previous result passed (warm) or not (cold)?
  await page.evaluate(() => {
    const s = window.flexlabDebug.solver;
    const run = s.run.bind(s);
    window.__rounds = [];
    s.run = (jobs, opts) => {
      window.__rounds.push(jobs.map((j) => ({ id: j.id, warm: !!j.previous })));
      return run(jobs, opts);
    };
  });
});

after(async () => {
  await h?.close();
});

const exactTip = (p = page) =>
  p.evaluate(() => {
    const t = window.flexlabDebug.state.models.exact.nd.tip;
    return [t.x, t.y, t.angle];
  });
const tipLoad = () => page.evaluate(() => window.flexlabDebug.getUiState().mech.loads[0]);
const rounds = () => page.evaluate(() => window.__rounds.splice(0));

function assertSame(a, b, what) {
  const d = Math.max(...a.map((v, i) => Math.abs(v - b[i])));
  console.log(`# ${what}: max tip difference ${d.toExponential(2)}`);
  assert.ok(d <= TOL, `${what}: tips (x, y, θ) differ by ${d.toExponential(2)} > ${TOL}: ${a} vs ${b}`);
}

/** Type fx and fy into the load fields (each committed with Enter) and wait for the picture. */
async function typeLoad(fx, fy) {
  for (const [id, v] of [['#in-fx', fx], ['#in-fy', fy]]) {
    await page.fill(id, String(v));
    await page.press(id, 'Enter');
  }
  await settled(page);
}

test('a typed load is solved cold; its link opens the same equilibrium', async () => {
  await page.click('#preset-vertical-load');
  await settled(page);
  await rounds();
  await typeLoad(0, 8);
  const l = await tipLoad();
  assert.deepEqual([l.force[0], l.force[1], l.moment], [0, 8, 0]);
  const typedRounds = await rounds();
  assert.ok(typedRounds.length >= 1, 'the typed load was solved');
  assert.ok(typedRounds.every((r) => r.every((j) => !j.warm)), `typed: every job cold, got ${JSON.stringify(typedRounds)}`);
  const typed8 = await exactTip();

  const hash = await page.evaluate(() => window.flexlabDebug.linkHash());
  const { page: p2 } = await h.newPage({ viewport: { width: 1280, height: 900 } }, problems);
  await p2.goto(`${h.url}#${hash}`);
  await ready(p2);
  await settled(p2);
  assertSame(await exactTip(p2), typed8, 'link vs typed fy = 8');
  await p2.context().close();
  assert.deepEqual(problems, []);
});

test('a drag from rest to a load and the same load typed: the same equilibrium', async () => {
  // back to rest with Home on the handle (cold), then drag the arrow head up and to the left
  // (inside the drawing: a head outside the window is drawn clipped)
  await page.focus('#tip-handle');
  await page.keyboard.press('Home');
  await settled(page);
  const l0 = await tipLoad();
  assert.deepEqual([l0.force[0], l0.force[1], l0.moment], [0, 0, 0]);
  assert.ok((await rounds()).every((r) => r.every((j) => !j.warm)), 'Home: cold');
  const box = await page.locator('#view').boundingBox();
  const from = await centre(page, '#tip-handle');
  await drag(page, from, { x: from.x - 0.15 * box.width, y: box.y + 0.1 * box.height }, 40);
  await settled(page);
  const dragRounds = await rounds();
  assert.ok(dragRounds.some((r) => r.some((j) => j.warm)), 'the drag follows warm from the picture');
  const l = await tipLoad();
  assert.ok(l.force[1] > 1, `the drag ends at a real load: ${l.force}`);
  const dragged = await exactTip();

  // the load the drag ended at, typed (full precision): solved cold, the same tip
  await typeLoad(l.force[0], l.force[1]);
  const t = await tipLoad();
  assert.deepEqual(t.force, l.force, 'the typed load is the dragged one');
  assert.ok((await rounds()).every((r) => r.every((j) => !j.warm)), 'typed: cold');
  assertSame(await exactTip(), dragged, `typed vs dragged (f = ${l.force.map((v) => v.toFixed(3))})`);
  assert.deepEqual(problems, []);
});

test('key nudges from rest up to fy ≈ 8 (warm) and the same load typed: the same equilibrium', async () => {
  await page.focus('#tip-handle');
  await page.keyboard.press('Home');
  await settled(page);
  await rounds();
  for (let i = 0; i < 40 && (await tipLoad()).force[1] < 8; i++) {
    await page.focus('#tip-handle');
    await page.keyboard.press('Shift+ArrowUp');
    await settled(page);
  }
  const l = await tipLoad();
  assert.ok(l.force[1] >= 8 && l.force[1] < 9 && l.force[0] === 0, `nudged up to fy ≈ 8: ${l.force}`);
  assert.ok((await rounds()).some((r) => r.some((j) => j.warm)), 'the nudges follow warm from the picture');
  const nudged = await exactTip();
  await typeLoad(l.force[0], l.force[1]);
  assert.ok((await rounds()).every((r) => r.every((j) => !j.warm)), 'typed: cold');
  assertSame(await exactTip(), nudged, `typed vs nudged (fy = ${l.force[1].toFixed(3)})`);
  assert.deepEqual(problems, []);
});
