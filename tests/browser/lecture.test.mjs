// Issue 16, "Lecture-ready": what a lecturer sees while dragging and what the notes say.
// Debian chromium via playwright-core (harness.mjs). Run: node --test lecture.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, sweepSettled, centre, frames } from './harness.mjs';

let h;
let page;
let problems;

before(async () => {
  h = await openBrowser();
  // tall enough that the tables and the plots are on screen with the drawing
  ({ page, problems } = await h.newPage({ viewport: { width: 1280, height: 2400 } }));
  await page.goto(h.url);
  await ready(page);
  await sweepSettled(page);
});

after(async () => {
  await h?.close();
});

const snapshot = () => page.evaluate(() => ({
  tip: document.querySelector('#row-exact')?.textContent,
  compliance: document.querySelector('#compliance-body')?.textContent,
  fy: /** @type {HTMLInputElement} */ (document.querySelector('#in-fy')).value,
  label: document.querySelector('#tip-handle')?.getAttribute('aria-label'),
  editor: [...document.querySelectorAll('#editor input')].map((i) => /** @type {HTMLInputElement} */ (i).value).join(' '),
  marks: [...document.querySelectorAll('#plot-defl .fl-point.now')].map((p) => ({ model: p.dataset.model, x: Number(p.dataset.x), y: Number(p.dataset.y) })),
  curves: window.flexlabDebug.plotCurves(),
}));

test('drag and hold: tables, fields, editor, handle label and plots follow before the pointer is released', async () => {
  await page.click('#preset-vertical-load');
  await sweepSettled(page);
  const s0 = await snapshot();
  const c = await centre(page, '#tip-handle');
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) await page.mouse.move(c.x + 4 * i, c.y - 3 * i);
  // the pointer rests (not released) until the page is at rest under it: no solve pending, the
  // sweep of the load on screen done, its marker at that load, the table showing that solve
  await page.waitForFunction(() => {
    const d = window.flexlabDebug, s = d.state;
    if (!s.drag || s.inFlight || s.dirty || d.sweepIdle?.() === false) return false;
    const f = s.shownMech.loads[0].force;
    const mk = document.querySelector('#plot-defl .fl-point.now[data-model="exact"]');
    const x = Number(document.querySelector('#row-exact td[data-col="x"]')?.textContent);
    return !!mk && Math.abs(Number(mk.dataset.x) - Math.hypot(f[0], f[1])) < 1e-9 && Math.abs(x - s.models.exact.nd.tip.x) < 5.1e-5;
  }, null, { timeout: 20000 });
  const s1 = await snapshot();
  const stillDragging = await page.evaluate(() => !!window.flexlabDebug.state.drag);
  assert.ok(stillDragging, 'the pointer is still down');
  assert.notEqual(s1.tip, s0.tip, 'tip table follows the drag');
  assert.notEqual(s1.compliance, s0.compliance, 'compliance table follows the drag');
  assert.notEqual(s1.fy, s0.fy, 'fy field follows the drag');
  assert.notEqual(s1.label, s0.label, "the handle's accessible label follows the drag");
  assert.notEqual(s1.editor, s0.editor, 'the editor follows the drag');
  assert.ok(!/\d\.\d{6,}/.test(s1.fy), `fy rounded to what is meaningful: ${s1.fy}`);
  const ex0 = s0.marks.find((m) => m.model === 'exact');
  const ex1 = s1.marks.find((m) => m.model === 'exact');
  assert.ok(ex1 && ex1.x !== ex0.x, `the plot's marker moved: ${ex0.x} -> ${ex1?.x}`);
  // the markers sit on their curves (the sweep was redone during the drag)
  const cv = s1.curves.curves;
  const i1 = cv.x.findIndex((x) => Math.abs(x - ex1.x) < 1e-9);
  assert.ok(i1 >= 0, `the marker's x ${ex1.x} is a point of the curves`);
  for (const m of s1.marks) assert.ok(Math.abs(cv.models[m.model].defl[i1] - m.y) < 1e-9, `${m.model} marker on its curve`);
  await page.mouse.up();
  await sweepSettled(page);
  assert.deepEqual(problems, []);
});

const noteText = () => page.locator('#note').innerText();
const typeLoad = async (k, v) => {
  await page.fill(`#in-${k}`, String(v));
  await page.press(`#in-${k}`, 'Enter');
  await settled(page);
};

test('a typed load jump is no snap-through; zero load has no range note; one compact line per model, details on demand', async () => {
  await page.click('#preset-vertical-load');
  await settled(page);
  await typeLoad('fy', 3.5);
  await typeLoad('fy', 50);
  const n50 = await noteText();
  assert.doesNotMatch(n50, /snap/i, `no snap-through for a typed load: ${n50}`);
  // one <details> per model with a note, its summary one short line
  const notes = await page.$$eval('#note details.model-note', (ds) => ds.map((d) => ({ model: d.dataset.model, summary: d.querySelector('summary').textContent, full: d.querySelector('p').textContent })));
  assert.ok(notes.length >= 1, 'notes at fy = 50');
  assert.equal(new Set(notes.map((n) => n.model)).size, notes.length, 'one note per model');
  for (const n of notes) assert.ok(n.summary.length < 60 && n.full.length >= n.summary.length - n.model.length - 2, `compact summary: ${JSON.stringify(n)}`);
  // Home on the handle: zero load, cold; no model is "past its range" of nothing
  await page.focus('#tip-handle');
  await page.keyboard.press('Home');
  await settled(page);
  assert.doesNotMatch(await noteText(), /range|coarse/, 'no range note at zero load');
  // the finger with its tendon slack and no handle load: no model is past its load range or
  // coarse; its pad loads act through the phalanges' lever arms, so its flexures carry tip
  // moments and PRB's tip-force parameters are out of their range (prb::load_note), said once
  await page.click('#preset-finger-slack');
  await settled(page);
  const slack = await noteText();
  assert.doesNotMatch(slack, /past its range|coarse/, 'no load-range note for the finger without a handle load');
  assert.match(slack, /PRB: outside its parameters' range at segment 0, segment 2/, 'PRB under tip moments is said');
  assert.deepEqual(problems, []);
});

test('notes go with the state they describe: none beside an error', async () => {
  await page.click('#preset-vertical-load');
  await settled(page);
  await typeLoad('fy', 50);
  assert.ok((await noteText()).length > 0, 'notes at fy = 50');
  await typeLoad('fy', '1e300');
  assert.equal(await page.locator('#message').isVisible(), true, 'an error is shown');
  assert.equal((await noteText()).trim(), '', 'no note about the last good picture beside the error');
  await typeLoad('fy', 2);
  assert.equal(await page.locator('#message').isVisible(), false);
  assert.deepEqual(problems, []);
});

/** The tip table's x and iterations per model, the CSV's and the JSON's. */
async function tablesAndExports() {
  return page.evaluate(async () => {
    const d = window.flexlabDebug;
    const csv = await d.exportCsvText();
    const json = d.exportJsonData();
    const table = {};
    for (const r of document.querySelectorAll('#table-body tr')) {
      const id = r.id.replace('row-', '');
      const it = /(\d+) it/.exec(r.querySelector('[data-col="state"]').textContent);
      table[id] = { x: r.querySelector('[data-col="x"]').textContent.replace('−', '-'), it: it ? Number(it[1]) : null };
    }
    const lines = csv.split('\n');
    const start = lines.findIndex((l) => l.startsWith('model,status,stable'));
    const fromCsv = {};
    for (const l of lines.slice(start + 1)) {
      const c = l.split(',');
      if (l === '') break; // the end of the section
      fromCsv[c[0]] = { x: Number(c[3]), it: Number(c[8]) };
    }
    const fromJson = Object.fromEntries(Object.entries(json.results).map(([k, v]) => [k, { x: v.tip?.x, it: v.iterations }]));
    return { table, csv: fromCsv, json: fromJson };
  });
}

test('exports agree with the table: iterations and tips, also mid-drag and after a warm re-solve at the same load', async () => {
  await page.click('#preset-vertical-load');
  await sweepSettled(page);
  const check = async (when) => {
    const { table, csv, json } = await tablesAndExports();
    for (const [id, t] of Object.entries(table)) {
      if (t.it == null) continue;
      assert.equal(csv[id]?.it, t.it, `${when}: CSV iterations of ${id} = table`);
      assert.equal(json[id]?.it, t.it, `${when}: JSON iterations of ${id} = table`);
      const dec = (t.x.split('.')[1] ?? '').length;
      assert.ok(Math.abs(csv[id].x - Number(t.x)) <= 0.51 * 10 ** -dec, `${when}: CSV x of ${id} ${csv[id].x} = table ${t.x}`);
    }
  };
  await check('settled');
  // a warm re-solve at the same load (a model hidden and shown again)
  await page.uncheck('#toggle-cc');
  await settled(page);
  await page.check('#toggle-cc');
  await settled(page);
  await check('warm re-solve');
  // mid-drag (the panel throttled)
  const c = await centre(page, '#tip-handle');
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(c.x + 5 * i, c.y - 2 * i);
  await check('mid-drag');
  await page.mouse.up();
  await sweepSettled(page);
  await check('after the drag');
  assert.deepEqual(problems, []);
});

test('rig: a number box and its slider always agree; a rejected value reverts with a message; a moved rod clears the last run from the arm', async () => {
  const { context, page: p, problems: pr } = await h.newPage({ viewport: { width: 1280, height: 800 } });
  await p.goto(`${h.url}rig.html`);
  await p.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  const vals = () => p.evaluate(() => ['l01', 'l02'].map((n) => ({
    num: Number(/** @type {HTMLInputElement} */ (document.getElementById(`${n}-num`)).value),
    range: Number(/** @type {HTMLInputElement} */ (document.getElementById(`${n}-range`)).value),
    msg: document.getElementById(`${n}-msg`).hidden ? '' : document.getElementById(`${n}-msg`).textContent,
  })));
  const [l01] = await vals();
  assert.equal(l01.num, l01.range, 'box = slider at the start');
  // the box and the slider accept the same range
  const ranges = await p.evaluate(() => ['l01', 'l02'].map((n) => ['num', 'range'].map((k) => { const e = /** @type {HTMLInputElement} */ (document.getElementById(`${n}-${k}`)); return `${e.min}-${e.max}`; })));
  for (const [a, b] of ranges) assert.equal(a, b, 'same min and max');
  for (const bad of ['40', '-500', '1e9']) {
    await p.fill('#l01-num', bad);
    await p.press('#l01-num', 'Enter');
    // the page has handled it: the box is back at the value used and the message is up
    await p.waitForFunction((used) => Number(/** @type {HTMLInputElement} */ (document.getElementById('l01-num')).value) === used
      && !document.getElementById('l01-msg').hidden, l01.num);
    const [v] = await vals();
    assert.equal(v.num, l01.num, `${bad}: the box reverts to the value used`);
    assert.equal(v.range, l01.range, `${bad}: the slider did not move`);
    assert.match(v.msg, /kept/, `${bad}: a message next to the field: ${v.msg}`);
  }
  await p.fill('#l01-num', '120');
  await p.press('#l01-num', 'Enter');
  await p.waitForFunction(() => /** @type {HTMLInputElement} */ (document.getElementById('l01-range')).value === '120');
  const [v1] = await vals();
  assert.equal(v1.num, 120);
  assert.equal(v1.range, 120, 'the slider follows an accepted value');
  assert.equal(v1.msg, '', 'the message goes with the rejected value');
  // a run draws its trajectory on the arm; moving a rod clears it
  await p.click('#nominal');
  await p.check('#traj-circle');
  await p.click('#run');
  await p.waitForFunction(() => document.querySelector('#run-status').textContent.startsWith('Done'), null, { timeout: 60000 });
  await p.waitForSelector('#rig [data-testid="demand-path"]', { timeout: 10000 });
  await p.focus('#l02-range');
  const l02Before = await p.inputValue('#l02-range');
  await p.keyboard.press('ArrowRight');
  await p.waitForFunction((b) => /** @type {HTMLInputElement} */ (document.getElementById('l02-range')).value !== b
    && !document.querySelector('#rig [data-testid="demand-path"]'), l02Before);
  assert.equal(await p.locator('#rig [data-testid="demand-path"]').count(), 0, 'the old trajectory is gone after the rods moved');
  const [, v2] = await vals();
  assert.equal(v2.num, v2.range, 'l02 box follows its slider');
  assert.deepEqual(pr, []);
  await context.close();
});

test('model settings on the main page: SCM modes, FEM elements, ellipse display (true, √ with the axis ratio, hidden)', async () => {
  await page.click('#preset-vertical-load');
  await settled(page);
  const setOpt = async (id, v) => {
    await page.fill(`#opt-${id}`, String(v));
    await page.press(`#opt-${id}`, 'Enter');
    await settled(page);
  };
  await setOpt('scm', 6);
  await setOpt('fem', 32);
  assert.match(await page.locator('#row-scm th').innerText(), /SCM-6/);
  assert.match(await page.locator('#row-fem th').innerText(), /FEM-32/);
  assert.match(await page.locator('#legend').innerText(), /SCM-6[\s\S]*FEM-32/);
  const q = await page.evaluate(() => ({ scm: window.flexlabDebug.state.models.scm.raw.state.q.length, fem: window.flexlabDebug.state.models.fem.raw.state.q.length }));
  assert.deepEqual(q, { scm: 6, fem: 32 }, 'the solves use the settings');
  // out of range: reverts, says so next to the field
  await setOpt('scm', 99);
  assert.equal(await page.inputValue('#opt-scm'), '6');
  assert.match(await page.locator('#opt-scm-msg').innerText(), /1 to 12: kept 6/);
  // kept in the link
  const u = await page.evaluate(() => window.flexlabDebug.getUiState());
  assert.deepEqual(u.modelOptions, { scm: { modes: 6 }, fem: { elements: 32 } });
  // ellipses: true scale, then √ scale (the exact one's minor axis visibly larger, its ratio printed), then hidden
  const ry = () => page.$eval('#ellipse-exact-0', (e) => Number(e.getAttribute('ry')));
  const ry0 = await ry();
  await page.selectOption('#ellipse-mode', 'sqrt');
  await frames(page);
  assert.ok((await ry()) > 5 * ry0, `√ scale shows the minor axis: ${ry0} -> ${await ry()}`);
  const label = await page.locator('#view .ellipse-label').first().textContent();
  assert.match(label, /minor : major = 1 : \d+ \(drawn 1 : [\d.]+\)/);
  assert.match(await page.locator('#ellipse-mode-help').innerText(), /Square-root scale/);
  await page.selectOption('#ellipse-mode', 'off');
  await frames(page);
  assert.equal(await page.locator('#ellipse-exact').isVisible(), false, 'ellipses hidden');
  assert.equal(await page.locator('#view .ellipse-label').count(), 0, 'no ratio label without ellipses');
  await page.selectOption('#ellipse-mode', 'true');
  await setOpt('scm', 3);
  await setOpt('fem', 16);
  assert.match(await page.locator('#row-scm th').innerText(), /SCM-3/);
  assert.deepEqual(problems, []);
});

test('a model wound up differently from exact (tip angles > π apart) is flagged in the table and on the drawing', async () => {
  await page.click('#preset-vertical-load');
  await settled(page);
  await typeLoad('fy', 0);
  await typeLoad('m', 8);
  const angles = await page.evaluate(() => Object.fromEntries(Object.entries(window.flexlabDebug.state.models).map(([k, v]) => [k, v.nd?.tip?.angle])));
  for (const id of ['scm', 'cc', 'prb', 'fem']) {
    const far = Math.abs(angles[id] - angles.exact) > Math.PI;
    assert.equal(await page.locator(`#badges [data-testid="branch-${id}"]`).count(), far ? 1 : 0, `${id} (${angles[id]} vs ${angles.exact}) flagged on the drawing iff > π apart`);
    assert.equal(/other branch/.test(await page.locator(`#row-${id} [data-col="state"]`).innerText()), far, `${id} flagged in the table iff > π apart`);
  }
  assert.ok(Object.values(angles).some((a) => Math.abs(a - angles.exact) > Math.PI), `one model is > π off at m = 8: ${JSON.stringify(angles)}`);
  await typeLoad('m', 0);
  await typeLoad('fy', 2);
  assert.equal(await page.locator('#badges [data-testid^="branch-"]').count(), 0, 'no flag at a small load');
  assert.deepEqual(problems, []);
});

test('different equilibria: the drag down-left of the issue flags CC; a mirror branch under π apart is flagged; PRB far off on the finger is not', async () => {
  // issue 16.4: after a drag down-left the exact tip is at ≈ 116° and CC at ≈ −114° (on the mirror
  // branch it was dragged along)
  await page.click('#preset-vertical-load');
  await settled(page);
  const box = await page.locator('#view').boundingBox();
  const c = await centre(page, '#tip-handle');
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  for (let i = 1; i <= 30; i++) await page.mouse.move(c.x - (0.6 * box.width * i) / 30, c.y + (0.133 * box.width * i) / 30);
  await page.mouse.up();
  await settled(page);
  const tips = await page.evaluate(() => Object.fromEntries(Object.entries(window.flexlabDebug.state.models).map(([k, v]) => [k, v.nd?.tip])));
  assert.ok(tips.exact.y > 0.3 && tips.cc.y < -0.3, `exact above, CC below the base line: ${JSON.stringify(tips)}`);
  assert.match(await page.locator('#row-cc [data-col="state"]').innerText(), /other branch/, 'CC flagged in the table');
  assert.equal(await page.locator('#badges [data-testid="branch-cc"]').count(), 1, 'and on the drawing');
  for (const id of ['scm', 'fem']) {
    if (Math.hypot(tips[id].x - tips.exact.x, tips[id].y - tips.exact.y) < 0.05) assert.doesNotMatch(await page.locator(`#row-${id} [data-col="state"]`).innerText(), /other branch/, `${id} next to exact: not flagged`);
  }
  // the rule itself on the solver's numbers: the exact cantilever buckled up under fx = −3 and its
  // mirror image (tip angles 140° apart, under π: the old winding rule missed it)
  await typeLoad('fy', 0);
  await typeLoad('fx', -3);
  const rule = await page.evaluate(async () => {
    const { otherBranch, restTip } = await import(new URL('tables.js', document.baseURI).href);
    const st = window.flexlabDebug.state;
    const ex = st.models.exact.nd;
    const rest = restTip(st.shownMech);
    const mirror = { tip: { x: ex.tip.x, y: -ex.tip.y, angle: -ex.tip.angle } };
    return { rest, ex: ex.tip, mirror: otherBranch(mirror, ex, rest), self: otherBranch({ tip: { ...ex.tip } }, ex, rest), noRest: otherBranch(mirror, ex) };
  });
  assert.deepEqual([rule.rest.x, rule.rest.y, rule.rest.length], [1, 0, 1]);
  assert.ok(rule.ex.y > 0.3 && Math.abs(2 * rule.ex.angle) < Math.PI, `buckled, under π from its mirror: ${JSON.stringify(rule.ex)}`);
  assert.equal(rule.mirror, true, 'the mirror branch is another branch');
  assert.equal(rule.self, false, 'the same pose is not');
  assert.equal(rule.noRest, false, 'without the rest pose only the winding counts (and it is under π)');
  // PRB on the finger: 75° less bent and most of a chain length away, but the same branch
  await page.click('#preset-finger-closing');
  await settled(page);
  const f = await page.evaluate(() => { const m = window.flexlabDebug.state.models; return { prb: m.prb.nd.tip, exact: m.exact.nd.tip }; });
  assert.ok(Math.hypot(f.prb.x - f.exact.x, f.prb.y - f.exact.y) > 4, `PRB far off on the finger: ${JSON.stringify(f)}`);
  for (const id of ['scm', 'cc', 'prb', 'prb3r', 'fem']) assert.doesNotMatch(await page.locator(`#row-${id} [data-col="state"]`).innerText(), /other branch/, `finger: ${id} not flagged`);
  assert.equal(await page.locator('#badges [data-testid^="branch-"]').count(), 0);
  assert.deepEqual(problems, []);
});

test('first screen: at 1280×800 the drawing, how to use it and the presentation buttons are in view without scrolling; on a phone the how-to is in the first screen under the drawing', async () => {
  for (const [width, height] of [[1280, 800], [390, 844]]) {
    const { context, page: o, problems: pr } = await h.newPage({ viewport: { width, height } });
    await o.goto(h.url);
    await ready(o);
    const boxes = await o.evaluate(() => Object.fromEntries(['view', 'handle-help', 'how-more', 'play-ramp', 'help-open'].map((id) => {
      const r = document.getElementById(id).getBoundingClientRect();
      return [id, { top: r.top, bottom: r.bottom, left: r.left, right: r.right, width: r.width }];
    })));
    for (const [id, b] of Object.entries(boxes)) {
      if (width < 900 && id !== 'view' && id !== 'handle-help') continue;
      assert.ok(b.width > 0 && b.top >= 0 && b.bottom <= height && b.right <= width, `${width}×${height}: #${id} in the first screen: ${JSON.stringify(b)}`);
    }
    assert.match(await o.locator('#handle-help').innerText(), /Drag a round handle/);
    if (width >= 1180) {
      assert.ok(boxes['handle-help'].left > boxes.view.right, 'the how-to beside the drawing');
      assert.ok(boxes.view.width > 500, `the drawing stays large: ${boxes.view.width} px`);
    }
    // the panels below the plots are still there (stress, along the arc length, vibration closed)
    for (const id of ['stress-section', 'profile', 'vibration']) assert.equal(await o.locator(`#${id}`).count(), 1, id);
    assert.equal(await o.locator('#vib-details').getAttribute('open'), null, 'vibration closed by default');
    assert.deepEqual(pr, []);
    await context.close();
  }
});

test('labels clear of each other: the ellipse ratio label never touches the α label or a handle; an arrow head at the top edge is drawn whole', async () => {
  const boxes = () => page.evaluate(() => {
    const r = (e) => { const b = e.getBoundingClientRect(); return { x0: b.left, x1: b.right, y0: b.top, y1: b.bottom }; };
    return {
      ratio: [...document.querySelectorAll('#view .ellipse-label')].map(r),
      labels: [...document.querySelectorAll('#view .force-label, #view .moment-label')].filter((e) => e.textContent && e.getClientRects().length).map(r),
      handles: [...document.querySelectorAll('#view .handle')].filter((e) => e.getClientRects().length).map((e) => r(e.querySelector('.handle-ring'))),
      view: r(document.querySelector('#view')),
    };
  });
  const overlap = (a, b) => a.x0 < b.x1 && a.x1 > b.x0 && a.y0 < b.y1 && a.y1 > b.y0;
  await page.click('#preset-vertical-load');
  await settled(page);
  // the default preset (the α label right by the ratio label before), with a moment, √ scale, a
  // load to the left
  for (const [k, v, mode] of [[null, null, 'true'], ['m', 1, 'true'], [null, null, 'sqrt'], ['fx', -1.5, 'sqrt']]) {
    if (k) await typeLoad(k, v);
    await page.selectOption('#ellipse-mode', mode);
    await settled(page);
    const b = await boxes();
    assert.ok(b.ratio.length >= 1 && b.labels.length >= 1, `labels drawn: ${JSON.stringify(b)}`);
    for (const q of b.ratio) {
      for (const l of b.labels) assert.ok(!overlap(q, l), `${k}=${v} ${mode}: ratio label ${JSON.stringify(q)} clear of load label ${JSON.stringify(l)}`);
      for (const hd of b.handles) assert.ok(!overlap(q, hd), `${k}=${v} ${mode}: ratio label clear of a handle ${JSON.stringify(hd)}`);
      assert.ok(q.x0 >= b.view.x0 && q.x1 <= b.view.x1, `${k}=${v} ${mode}: ratio label inside the drawing`);
    }
  }
  await page.selectOption('#ellipse-mode', 'true');
  // a load past the top of the window: the head and its handle's ring stay inside the drawing
  await typeLoad('fx', 0);
  await typeLoad('m', 0);
  await typeLoad('fy', 40);
  const b = await boxes();
  assert.equal(await page.locator('#view .force.clipped').count(), 1, 'the arrow marked as cut at the edge');
  for (const hd of b.handles) assert.ok(hd.y0 >= b.view.y0 && hd.x1 <= b.view.x1 && hd.x0 >= b.view.x0, `handle ring ${JSON.stringify(hd)} inside the drawing ${JSON.stringify(b.view)}`);
  await typeLoad('fy', 2);
  assert.deepEqual(problems, []);
});

test('pad labels clear of the strokes: on the finger presets no shape or ellipse stroke runs through a pad label', async () => {
  for (const id of ['finger-closing', 'finger-slack', 'finger-three']) {
    await page.click(`#preset-${id}`);
    await settled(page);
    const r = await page.evaluate(() => {
      const labels = [...document.querySelectorAll('#view .force-label')].filter((e) => e.textContent && e.getClientRects().length).map((e) => {
        const b = e.getBoundingClientRect();
        // (the glyphs' box, 1 px in from the text box's edges)
        return { text: e.textContent, x0: b.left + 1, x1: b.right - 1, y0: b.top + 2, y1: b.bottom - 2 };
      });
      const strokes = [...document.querySelectorAll('#view path.shape, #view ellipse.ellipse')].filter((e) => e.getClientRects().length);
      const hits = [];
      for (const g of strokes) {
        const m = g.getScreenCTM();
        const n = g.getTotalLength();
        for (let i = 0; i <= 600; i++) {
          const p = new DOMPoint(g.getPointAtLength((i / 600) * n).x, g.getPointAtLength((i / 600) * n).y).matrixTransform(m);
          for (const l of labels) if (p.x > l.x0 && p.x < l.x1 && p.y > l.y0 && p.y < l.y1) hits.push(`${g.id} through “${l.text}”`);
        }
      }
      return { labels: labels.length, hits: [...new Set(hits)] };
    });
    assert.ok(r.labels >= 2, `${id}: pad labels drawn`);
    assert.deepEqual(r.hits, [], `${id}: strokes through pad labels`);
  }
  assert.deepEqual(problems, []);
});

test('presentation: the load ramp goes from zero to the load set and back, solved warm; shortcuts help on ?; full screen on F', async () => {
  await page.click('#preset-vertical-load');
  await sweepSettled(page);
  const fy0 = await page.inputValue('#in-fy');
  const tip0 = await page.locator('#row-exact td[data-col="x"]').innerText();
  const rounds0 = await page.evaluate(() => window.flexlabDebug.stats.solveRounds);
  await page.click('#play-ramp');
  assert.equal(await page.getAttribute('#play-ramp', 'aria-pressed'), 'true');
  // sample the exact model's load along the ramp
  const samples = await page.evaluate(() => new Promise((resolve) => {
    const out = [];
    const t0 = performance.now();
    const tick = () => {
      const l = window.flexlabDebug.state.shownMech.loads[0];
      out.push(Math.hypot(l.force[0], l.force[1]));
      if (performance.now() - t0 < 5400 && window.flexlabDebug.ramp.playing()) requestAnimationFrame(tick);
      else resolve(out);
    };
    tick();
  }));
  await settled(page);
  const peak = Math.max(...samples);
  const iPeak = samples.indexOf(peak);
  assert.ok(samples.slice(0, 5).some((v) => v < 0.3), `starts near zero: ${samples.slice(0, 5)}`);
  assert.ok(peak > 1.8 && peak <= 2 + 1e-9, `reaches the load set (α = 2): ${peak}`);
  assert.ok(samples.slice(iPeak).some((v) => v < 0.5), 'and comes back down');
  const rounds = (await page.evaluate(() => window.flexlabDebug.stats.solveRounds)) - rounds0;
  assert.ok(rounds > 20, `solved along the ramp: ${rounds} rounds`);
  assert.equal(await page.getAttribute('#play-ramp', 'aria-pressed'), 'false', 'stopped at the end');
  assert.equal(await page.inputValue('#in-fy'), fy0, 'the load set is back');
  assert.equal(await page.locator('#row-exact td[data-col="x"]').innerText(), tip0, 'and its picture');
  assert.equal(await page.locator('#message').isVisible(), false, 'no error along the ramp');
  // the shortcuts: ? opens the list, Escape closes it
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('?');
  assert.equal(await page.locator('#help').isVisible(), true, '? opens the shortcut list');
  assert.match(await page.locator('#help').innerText(), /P[\s\S]*load ramp[\s\S]*F[\s\S]*full screen/i);
  await page.keyboard.press('Escape');
  assert.equal(await page.locator('#help').isVisible(), false, 'Escape closes it');
  // F: the drawing full screen (where the browser allows it): the browser's answer awaited, a
  // fullscreenchange or a fullscreenerror
  const fsAnswer = () => page.evaluate(() => {
    window.__fs = new Promise((resolve) => {
      document.addEventListener('fullscreenchange', () => resolve('change'), { once: true });
      document.addEventListener('fullscreenerror', () => resolve('error'), { once: true });
    });
  });
  await fsAnswer();
  await page.keyboard.press('f');
  const answer = await page.evaluate(() => window.__fs);
  const fs = await page.evaluate(() => document.fullscreenElement?.id ?? null);
  if (answer === 'change') {
    assert.equal(fs, 'figure', 'the drawing is full screen');
    await page.waitForFunction(() => document.querySelector('#fullscreen').getAttribute('aria-pressed') === 'true', null, { timeout: 5000 });
    await fsAnswer();
    await page.keyboard.press('f');
    assert.equal(await page.evaluate(() => window.__fs), 'change');
    assert.equal(await page.evaluate(() => document.fullscreenElement), null);
  } else {
    assert.equal(fs, null, 'refused: not full screen');
  }
  assert.deepEqual(problems, []);
});

test('every page has its references; mentions of papers 001 / 002 name them and link there', async () => {
  for (const p of ['index.html', 'rig.html', 'analysis.html']) {
    const { context, page: o, problems: pr } = await h.newPage();
    await o.goto(h.url + p);
    const refs = await o.locator('#references').innerText();
    for (const re of [/Odhner and A\. M\. Dollar[\s\S]*Fast, accurate models for predicting the compliance of elastic\s+flexure-jointed robots/, /Bailey, C\. Lusty and P\. Keogh[\s\S]*Nonlinear flexure coupling elements/, /10\.1098\/rspa\.2018\.0395/, /Howell, Compliant Mechanisms, Wiley/, /Bisshopp and D\. C\. Drucker[\s\S]*Q\. Appl\. Math\.\s+3\(3\), 272–275, 1945/]) {
      assert.match(refs, re, `${p}: ${re}`);
    }
    const body = await o.locator('body').innerText();
    assert.doesNotMatch(body, /paper 00[12]/, `${p}: no bare "paper 001/002"`);
    const hrefs = await o.$$eval('a.ref', (as) => as.map((a) => a.getAttribute('href')));
    const ids = await o.$$eval('#references li[id]', (ls) => ls.map((l) => `#${l.id}`));
    assert.ok(hrefs.length > 0 && hrefs.every((x) => /^#ref-/.test(x) && ids.includes(x)), `${p}: named mentions link to the references: ${hrefs}`);
    assert.deepEqual(pr, []);
    await context.close();
  }
});

test('one navigation on every page: same labels, same order, the current page marked, embed.html linked', async () => {
  const pages = ['index.html', 'analysis.html', 'rig.html', 'mechanisms.html', 'embed.html'];
  const navs = [];
  for (const p of pages) {
    const { context, page: o } = await h.newPage();
    await o.goto(h.url + p);
    navs.push(await o.$$eval('nav[aria-label="Pages"] a', (as) => as.map((a) => ({ href: a.getAttribute('href'), text: a.textContent.trim(), current: a.getAttribute('aria-current') }))));
    await context.close();
  }
  const want = [['index.html', 'Mechanisms'], ['analysis.html', 'Shapes & load paths'], ['rig.html', 'Flexure rig'], ['mechanisms.html', 'Stages & pivots'], ['embed.html', 'Embedding']];
  navs.forEach((n, i) => {
    assert.deepEqual(n.map((a) => [a.href, a.text]), want, `${pages[i]}: the same navigation`);
    assert.deepEqual(n.filter((a) => a.current === 'page').map((a) => a.href), [pages[i]], `${pages[i]}: marked current`);
  });
});

test('analysis: an out-of-range input says so in plain words and keeps saying it; what is shown is marked stale; the shapes plot has its load arrow; the moment is m', async () => {
  const { context, page: o, problems: pr } = await h.newPage();
  await o.goto(`${h.url}analysis.html`);
  await o.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  assert.equal(await o.locator('#eq-plot path.fl-annotation').count(), 1, 'the load arrows on the shapes plot');
  assert.match(await o.locator('#si-load').innerText(), /\bm = /);
  assert.doesNotMatch(await o.locator('body').innerText(), /Fθ/);
  // a valid change (its request sent, in flight), then an out-of-range SCM modes value
  const sent0 = Number(await o.evaluate(() => document.body.dataset.pathsSent ?? 0));
  // (FEM-256 along 400 steps: its answer takes longer than the message)
  const fem0 = await o.inputValue('#fem-elements');
  const steps0 = await o.inputValue('#steps');
  await o.fill('#fem-elements', '256');
  await o.fill('#steps', '400');
  await o.waitForFunction((n) => Number(document.body.dataset.pathsSent) > n, sent0, { timeout: 10000 });
  const sent = Number(await o.evaluate(() => document.body.dataset.pathsSent));
  await o.fill('#scm-modes', '99');
  await o.locator('#paths-error').waitFor({ state: 'visible' });
  const answered = Number(await o.evaluate(() => document.body.dataset.pathsAnswered ?? 0));
  assert.ok(answered < sent, `the valid request (${sent}) still in flight when the message shows (answered: ${answered})`);
  // the older request's answer arrives after the message
  await o.waitForFunction((n) => Number(document.body.dataset.pathsAnswered) >= n, sent, { timeout: 30000 });
  const msg = await o.locator('#paths-error').innerText();
  assert.match(msg, /SCM modes must be a whole number from 1 to 12 \(got “99”\)/);
  assert.match(msg, /still those of the last valid inputs/);
  assert.equal(await o.locator('#paths-section.stale').count(), 1, 'the plots marked stale');
  await o.fill('#fem-elements', fem0);
  await o.fill('#steps', steps0);
  await o.fill('#scm-modes', '3');
  await o.waitForFunction(() => !document.querySelector('#paths-section').classList.contains('stale'), null, { timeout: 30000 });
  // the equilibria: an input error marks the list stale
  await o.fill('#fx', '');
  await o.waitForSelector('#shapes-section.stale', { state: 'attached' });
  assert.equal(await o.locator('#shapes-section.stale').count(), 1, 'the equilibria marked stale');
  assert.match(await o.locator('#eq-error').innerText(), /fx must be a finite number/);
  await o.fill('#fx', '-10');
  await o.waitForFunction(() => !document.querySelector('#shapes-section').classList.contains('stale'), null, { timeout: 30000 });
  assert.deepEqual(pr, []);
  await context.close();
});

test('a load field that is not a number says so next to the field; the message goes with the fix', async () => {
  await page.click('#preset-vertical-load');
  await settled(page);
  await page.fill('#in-fy', '2x');
  await page.press('#in-fy', 'Enter');
  await settled(page);
  assert.equal(await page.locator('#load-msg').isVisible(), true);
  assert.match(await page.locator('#load-msg').innerText(), /fy = “2x” is not a number/);
  await typeLoad('fy', 2);
  assert.equal(await page.locator('#load-msg').isVisible(), false, 'gone once the value is a number');
  assert.deepEqual(problems, []);
});
