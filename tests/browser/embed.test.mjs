// Browser test of www/embed.html: three <flexlab-view> elements render and are independent
// (dragging, keys, the tension slider and model toggles of one leave the others' numbers
// alone), the wasm is fetched once for the page, bad attributes show a message inside the
// element, and there are no console errors. Screenshot: artifacts/browser/embed.png.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openBrowser, artifacts } from './harness.mjs';

let h; // harness.mjs: the static server and chromium
let page;
const problems = [];
const wasmFetches = [];
const VIEWS = ['view-1', 'view-2', 'view-3'];

before(async () => {
  h = await openBrowser();
  let context;
  ({ context, page } = await h.newPage({ viewport: { width: 1100, height: 900 } }, problems));
  context.on('request', (r) => { if (r.url().endsWith('.wasm')) wasmFetches.push(r.url()); });
  await page.goto(`${h.url}embed.html`);
  await page.waitForSelector('body[data-ready="true"]');
  await settledAll();
});

after(async () => {
  await h?.close();
});

/** Wait until every view has a result for each of its models and no solve is pending. */
async function settledAll() {
  await page.waitForFunction(() => {
    const els = [...document.querySelectorAll('flexlab-view')];
    return els.length >= 3 && els.every((e) => !e._busy && !e._pending && (e.result || !e.shadowRoot.querySelector('.msg').hidden));
  }, null, { timeout: 20000 });
  await page.evaluate(() => Promise.all([...document.querySelectorAll('flexlab-view')].map((e) => e.settled())));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** Every view's tip poses per model and its readout text. */
const snapshot = () => page.evaluate((ids) => Object.fromEntries(ids.map((id) => {
  const e = document.getElementById(id);
  const tips = Object.fromEntries(Object.entries(e.results).map(([k, r]) => [k, [r.tip.x, r.tip.y, r.tip.angle]]));
  return [id, { tips, readout: e.shadowRoot.querySelector('.readout').textContent, scenario: JSON.stringify(e.scenario) }];
})), VIEWS);

function assertUnchanged(before, after, ids) {
  for (const id of ids) assert.deepEqual(after[id], before[id], `${id} must not change`);
}

test('three views render their models, shapes and readouts', async () => {
  const info = await page.evaluate(() => [...document.querySelectorAll('flexlab-view')].map((e) => ({
    id: e.id,
    models: Object.keys(e.results),
    shapes: [...e.shadowRoot.querySelectorAll('path.shape')].map((p) => [p.dataset.model, p.getAttribute('d').length]),
    handles: e.shadowRoot.querySelectorAll('.handle').length,
    slider: !!e.shadowRoot.querySelector('input[type=range]'),
    toggles: e.shadowRoot.querySelectorAll('input[type=checkbox]').length,
    rows: e.shadowRoot.querySelectorAll('.readout tbody tr').length,
    message: e.shadowRoot.querySelector('.msg').hidden ? null : e.shadowRoot.querySelector('.msg').textContent,
    role: e.getAttribute('role'),
    label: e.getAttribute('aria-label'),
  })));
  assert.deepEqual(info.map((i) => i.id), VIEWS);
  assert.deepEqual(info[0].models, ['exact', 'scm', 'cc']);
  assert.deepEqual(info[1].models, ['exact', 'scm', 'prb', 'fem']);
  assert.deepEqual(info[2].models, ['exact', 'scm-8', 'cc']);
  for (const i of info) {
    assert.equal(i.message, null, `${i.id}: ${i.message}`);
    assert.deepEqual(i.shapes.map((s) => s[0]), i.models, `${i.id} draws every model`);
    assert.ok(i.shapes.every((s) => s[1] > 50), `${i.id} shapes have path data`);
    assert.equal(i.role, 'figure');
    assert.ok(i.label.length > 5);
  }
  assert.equal(info[0].handles, 1);
  assert.equal(info[0].toggles, 3);
  assert.equal(info[0].rows, 3);
  assert.equal(info[1].handles, 2, 'finger: two pad loads');
  assert.ok(info[1].slider, 'finger: tension slider');
  assert.equal(info[1].toggles, 0);
  assert.equal(info[2].handles, 0, 'controls="none": no handles');
  assert.equal(info[2].rows, 0, 'controls="none": no readout');
  assert.ok(!info[2].slider);
  // view 1 (vertical-load preset) agrees with the exact elastica at fy = 2
  const r1 = await page.evaluate(() => document.getElementById('view-1').results.exact.tip);
  assert.ok(Math.abs(r1.angle - 0.7807) < 0.01, `tip angle ${r1.angle}`);
  // the shown source is the element's source
  const pres = await page.$$eval('section.example pre code', (c) => c.map((x) => x.textContent));
  assert.equal(pres.length, 3);
  assert.match(pres[0], /^<flexlab-view id="view-1" preset="vertical-load"/);
  assert.match(pres[2], /<script type="application\/json">/);
});

test('the page fetched the wasm once for all three views', () => {
  assert.equal(wasmFetches.length, 1, wasmFetches.join(', '));
});

test('dragging the load of view 1 changes view 1 only', async () => {
  const before = await snapshot();
  const h = page.locator('#view-1 .handle').first();
  const box = await h.boundingBox();
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(cx + 6 * i, cy + 4 * i);
  await page.mouse.up();
  await settledAll();
  const after = await snapshot();
  assert.notDeepEqual(after['view-1'].tips.exact, before['view-1'].tips.exact, 'view 1 moved');
  assert.notEqual(after['view-1'].readout, before['view-1'].readout);
  const f = JSON.parse(after['view-1'].scenario).loads[0].force;
  assert.ok(f[0] > 0.05, `the drag to the right gave fx > 0: ${f}`);
  assertUnchanged(before, after, ['view-2', 'view-3']);
});

test('arrow keys on a handle of view 2 and its tension slider change view 2 only', async () => {
  let before = await snapshot();
  const h = page.locator('#view-2 .handle').nth(1);
  await h.focus();
  for (let i = 0; i < 3; i++) await page.keyboard.press('Shift+ArrowUp');
  await settledAll();
  let after = await snapshot();
  assert.notDeepEqual(after['view-2'].tips.exact, before['view-2'].tips.exact);
  const label = await page.locator('#view-2 .handle').nth(1).getAttribute('aria-label');
  assert.match(label, /^Load 2: force/);
  assertUnchanged(before, after, ['view-1', 'view-3']);

  before = after;
  await page.locator('#view-2 input[type=range]').fill('1');
  await settledAll();
  after = await snapshot();
  assert.equal(JSON.parse(after['view-2'].scenario).tendon.tension, 1);
  assert.notDeepEqual(after['view-2'].tips.exact, before['view-2'].tips.exact);
  assertUnchanged(before, after, ['view-1', 'view-3']);
});

test('a model toggle hides that model in its own view only', async () => {
  await page.locator('#view-1 input[data-model="cc"]').uncheck();
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const shapes = await page.evaluate((ids) => Object.fromEntries(ids.map((id) => [id, [...document.getElementById(id).shadowRoot.querySelectorAll("path.shape")].map((p) => p.dataset.model)])), VIEWS);
  assert.deepEqual(shapes['view-1'], ['exact', 'scm']);
  assert.deepEqual(shapes['view-3'], ['exact', 'scm-8', 'cc']);
  await page.locator('#view-1 input[data-model="cc"]').check();
});

test('attributes are live; bad ones show a message inside the element, not an exception', async () => {
  const out = await page.evaluate(async () => {
    const el = document.createElement('flexlab-view');
    el.setAttribute('preset', 'no-such-preset');
    document.querySelector('main').append(el);
    const msg = () => (el.shadowRoot.querySelector('.msg').hidden ? null : el.shadowRoot.querySelector('.msg').textContent);
    const r = { unknownPreset: msg() };
    el.setAttribute('models', 'exact bogus');
    r.badModels = msg();
    el.setAttribute('models', 'exact cc');
    el.setAttribute('preset', 'pure-moment');
    await el.settled();
    r.recovered = msg();
    r.tip = el.result?.tip;
    el.setAttribute('scenario', '{"segments": [{"flexure": {"length": -1, "ei": 1}}]}');
    await el.settled();
    r.solverError = msg();
    el.setAttribute('scenario', '{"segments": [');
    r.badJson = msg();
    el.scenario = { segments: [{ flexure: { length: 2, ei: 1 } }], loads: [{ segment: 0, moment: 0.5 }] };
    await el.settled();
    r.viaProperty = el.result?.tip;
    el.remove();
    return r;
  });
  assert.match(out.unknownPreset, /^preset: unknown preset "no-such-preset"/);
  assert.match(out.badModels, /^models: unknown model "bogus"/);
  assert.equal(out.recovered, null);
  assert.ok(Math.abs(out.tip.angle - Math.PI / 2) < 1e-6, 'pure moment: 90°');
  assert.match(out.solverError, /segments\[0\]\.flexure\.length: must be > 0/);
  assert.match(out.badJson, /^scenario: not valid JSON/);
  assert.ok(Math.abs(out.viaProperty.angle - 1) < 1e-6, 'm L / EI = 0.5 × 2 = 1 rad');
});

test('units, width and height attributes; the solve and flexlab-error events; the page palette (--c-*) and --flexlab-* over it', async () => {
  const out = await page.evaluate(async () => {
    const host = document.createElement('div');
    host.style.cssText = '--c-exact: rgb(21, 22, 23); --c-force: rgb(31, 32, 33); font-size: 16px';
    const el = document.createElement('flexlab-view');
    const ev = { solve: [], error: [] };
    el.addEventListener('solve', (e) => ev.solve.push(Object.keys(e.detail.results)));
    el.addEventListener('flexlab-error', (e) => ev.error.push(e.detail.message));
    el.setAttribute('preset', 'vertical-load');
    el.setAttribute('models', 'exact cc');
    el.setAttribute('width', '420');
    el.setAttribute('height', '15em');
    host.append(el);
    document.querySelector('main').append(host);
    await el.settled();
    await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
    const q = (s) => el.shadowRoot.querySelector(s);
    const box = () => { const r = el.getBoundingClientRect(); return [Math.round(r.width), Math.round(r.height)]; };
    const msg = () => (q('.msg').hidden ? null : q('.msg').textContent);
    const r = { fontPx: parseFloat(getComputedStyle(el).fontSize), size: box(), solves: ev.solve.slice(), nondim: el.result.tip, readoutNondim: q('.readout').textContent };
    r.colours = { exact: getComputedStyle(q('path.shape[data-model="exact"]')).stroke, force: getComputedStyle(q('.force')).stroke };
    el.style.setProperty('--flexlab-exact', 'rgb(41, 42, 43)');
    r.override = getComputedStyle(q('path.shape[data-model="exact"]')).stroke;
    el.setAttribute('width', '300px');
    el.setAttribute('height', '200');
    await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
    r.resized = box();
    const n0 = ev.solve.length;
    el.setAttribute('units', 'steel');
    await el.settled();
    await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
    r.steel = el.result.tip;
    r.steelScenario = el.scenario;
    r.readoutSteel = q('.readout').textContent;
    r.solvedAgain = ev.solve.length > n0;
    el.setAttribute('units', 'imperial');
    r.badUnits = msg();
    r.errors = ev.error.slice();
    el.setAttribute('units', 'nondim');
    await el.settled();
    r.back = { msg: msg(), tip: el.result.tip };
    el.setAttribute('scenario', '{"segments": [');
    r.errors2 = ev.error.slice();
    host.remove();
    return r;
  });
  assert.deepEqual(out.size, [420, Math.round(15 * out.fontPx)], `width="420" is 420 px, height="15em" 15 × the element's ${out.fontPx} px font`);
  assert.deepEqual(out.resized, [300, 200], 'and follows the attributes live');
  assert.ok(out.solves.length >= 1 && out.solves.at(-1).includes('exact') && out.solves.at(-1).includes('cc'), `solve event with every model's result: ${JSON.stringify(out.solves)}`);
  assert.deepEqual(out.colours, { exact: 'rgb(21, 22, 23)', force: 'rgb(31, 32, 33)' }, 'the host page palette (--c-exact, --c-force)');
  assert.equal(out.override, 'rgb(41, 42, 43)', '--flexlab-exact wins over --c-exact');
  // steel: paper 002's flexure, L = 30 mm: the same shape, in metres
  assert.ok(Math.abs(out.steel.x - 0.030 * out.nondim.x) < 1e-9 && Math.abs(out.steel.y - 0.030 * out.nondim.y) < 1e-9, `steel tip ${JSON.stringify(out.steel)} = 30 mm × ${JSON.stringify(out.nondim)}`);
  assert.ok(Math.abs(out.steel.angle - out.nondim.angle) < 1e-9, 'same angle');
  assert.equal(out.steelScenario.segments[0].flexure.length, 0.03, 'the scenario in m');
  assert.ok(out.solvedAgain, 'a solve event after the units change');
  assert.match(out.readoutSteel, /mm/, `the readout in mm: ${out.readoutSteel}`);
  assert.doesNotMatch(out.readoutNondim, /mm/);
  assert.match(out.badUnits, /^units: unknown unit system "imperial"/);
  assert.equal(out.errors.length, 1, `one flexlab-error event: ${JSON.stringify(out.errors)}`);
  assert.equal(out.errors[0], out.badUnits, 'its detail.message is the message shown');
  assert.equal(out.back.msg, null, 'recovered');
  assert.deepEqual(out.back.tip, out.nondim, 'the same non-dimensional tip again');
  assert.equal(out.errors2.length, 2, 'bad JSON fires flexlab-error too');
  assert.match(out.errors2[1], /^scenario: not valid JSON/);
});

test('no console errors; screenshot', async () => {
  await page.locator('#view-1').scrollIntoViewIfNeeded();
  await page.screenshot({ path: path.join(artifacts, 'embed.png'), fullPage: true });
  assert.deepEqual(problems, []);
});
