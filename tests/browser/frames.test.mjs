// What keeps a drag frame cheap and the start fast, asserted structurally (no timings): during a
// drag the drawing changes attributes only (a retained SVG: no element added or removed), the
// tables, the editor and the load-sweep plots off screen are not touched until the drag ends
// (then they are brought up to date), the plots are never rebuilt during it (their markers
// move in place); the wasm is fetched once per page (the workers get it compiled); the page
// marks its first shape and logs every solve round; `?plots=0` turns the plots off.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, sweepSettled, centre, MODELS } from './harness.mjs';

let h;
before(async () => {
  h = await openBrowser();
});
after(async () => {
  await h?.close();
});

/** Count DOM mutations under each root (by kind) from now on; read them with takeMutations. */
const watchMutations = (page, roots) =>
  page.evaluate((ids) => {
    const out = (window.__mut = {});
    for (const id of ids) {
      const c = (out[id] = { batches: 0, attributes: 0, text: 0, elementsAdded: 0, elementsRemoved: 0 });
      const mo = new MutationObserver((records) => {
        c.batches++;
        for (const r of records) {
          if (r.type === 'attributes') c.attributes++;
          else if (r.type === 'characterData') c.text++;
          else {
            const el = (ns) => [...ns].filter((n) => n.nodeType === 1).length;
            const added = el(r.addedNodes), removed = el(r.removedNodes);
            if (added || removed) {
              c.elementsAdded += added;
              c.elementsRemoved += removed;
            } else c.text++;
          }
        }
      });
      mo.observe(document.getElementById(id), { subtree: true, attributes: true, childList: true, characterData: true });
      (window.__mos ??= []).push(mo);
    }
  }, roots);
// (after a task: the observers' callbacks have run)
const takeMutations = (page) =>
  page.evaluate(() => new Promise((r) => setTimeout(() => r(JSON.parse(JSON.stringify(window.__mut))), 0)));
const stopMutations = (page) => page.evaluate(() => { for (const mo of window.__mos ?? []) mo.disconnect(); window.__mos = []; });

test('the wasm is fetched once per page (solver worker, sweep worker); first shape marked; every round logged', async () => {
  const { context, page, problems } = await h.newPage();
  const wasm = [];
  page.on('request', (req) => { if (req.url().endsWith('.wasm')) wasm.push(req.url()); }); // workers' requests too
  await page.goto(h.url);
  await ready(page);
  await sweepSettled(page, 30000);
  const info = await page.evaluate(() => ({
    mark: performance.getEntriesByName('flexlab:first-shape').length,
    sweeps: window.flexlabDebug.sweep.count,
    log: window.flexlabDebug.stats.log.slice(0, 3),
  }));
  assert.ok(info.sweeps >= 1, 'the sweep worker ran');
  assert.equal(wasm.length, 1, `the wasm is fetched once: ${wasm}`);
  assert.equal(info.mark, 1, 'performance.mark("flexlab:first-shape") once');
  // the first round is the exact model alone (the first picture), then every shown model
  assert.deepEqual(Object.keys(info.log[0].models), ['exact']);
  assert.deepEqual(Object.keys(info.log[1].models), MODELS);
  for (const r of info.log.slice(0, 2)) {
    assert.ok(Object.values(r.models).every((ms) => Number.isFinite(ms) && ms >= 0), 'per-model worker ms');
    assert.ok(Number.isFinite(r.handleMs) && Number.isFinite(r.drawMs), 'handling and draw ms');
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('a drag rebuilds no element: the drawing follows, tables/editor at ≤ 10 Hz, plots off screen wait for its end', async () => {
  // 1280×800: the first screen holds the drawing and its how-to, the plots start below it
  const { context, page, problems } = await h.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(h.url);
  await ready(page);
  await page.click('#preset-finger-closing');
  await sweepSettled(page, 30000);
  // the drawing is on screen, the tables, the editor and the plots below it are not
  const offscreen = await page.evaluate(() => ['results', 'editor', 'plots'].map((id) => document.getElementById(id).getBoundingClientRect().top > innerHeight));
  assert.deepEqual(offscreen, [true, true, true]);
  const before = await page.evaluate(() => ({ rounds: window.flexlabDebug.stats.solveRounds, plots: window.flexlabDebug.stats.plotRenders, sweeps: window.flexlabDebug.sweep.count, panelRenders: window.flexlabDebug.stats.panelRenders, t: performance.now() }));
  const c = await centre(page, '#pad-handle-1');
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  await watchMutations(page, ['view', 'results', 'editor', 'plots', 'table', 'legend', 'presets']);
  const N = 40;
  for (let i = 1; i <= N; i++) {
    await page.mouse.move(c.x + 60 * Math.sin((2 * Math.PI * i) / N), c.y + 30 * Math.sin((4 * Math.PI * i) / N));
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  }
  // (not back where it started: the loads are rounded, a closed loop could end on the same load)
  await page.mouse.move(c.x + 20, c.y - 10);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const during = await takeMutations(page);
  const mid = await page.evaluate(() => ({ rounds: window.flexlabDebug.stats.solveRounds, plots: window.flexlabDebug.stats.plotRenders, sweeps: window.flexlabDebug.sweep.count, dragging: !!window.flexlabDebug.state.drag, panelRenders: window.flexlabDebug.stats.panelRenders, t: performance.now() }));
  await stopMutations(page);
  assert.ok(mid.dragging, 'still dragging');
  const rounds = mid.rounds - before.rounds;
  assert.ok(rounds >= N / 2, `the drag solved (${rounds} rounds for ${N} moves)`);
  // the drawing: attributes (and label text) only, never an element added or removed
  assert.ok(during.view.attributes > rounds, `the drawing follows (${during.view.attributes} attribute changes)`);
  assert.equal(during.view.elementsAdded + during.view.elementsRemoved, 0, 'no SVG element rebuilt during the drag');
  // the tables and the editor follow (issue 16), throttled to ≤ 10 Hz, in place (nothing rebuilt)
  for (const id of ['results', 'editor']) {
    const m = during[id];
    assert.equal(m.elementsAdded + m.elementsRemoved, 0, `#${id} not rebuilt during the drag: ${JSON.stringify(m)}`);
  }
  const hz = (mid.panelRenders - before.panelRenders) / ((mid.t - before.t) / 1000);
  assert.ok(hz <= 11, `panel updates at most ~10 Hz during the drag: ${hz.toFixed(1)} Hz`);
  // the plots are never rebuilt during a drag; off screen no sweep runs either
  assert.equal(during.plots.elementsAdded + during.plots.elementsRemoved, 0, `plots not rebuilt: ${JSON.stringify(during.plots)}`);
  assert.equal(mid.plots, before.plots, 'no plot redraw during the drag');
  assert.equal(mid.sweeps, before.sweeps, 'no sweep while the plots are off screen');
  // the legend and the presets do not change during a drag
  assert.equal(during.legend.attributes + during.legend.elementsAdded, 0);
  assert.equal(during.presets.elementsAdded + during.presets.elementsRemoved, 0);

  // the drag ends: the tables, the editor and the plots are brought up to date
  await watchMutations(page, ['table', 'editor', 'plots']);
  await page.mouse.up();
  await sweepSettled(page, 30000);
  const afterDrag = await takeMutations(page);
  await stopMutations(page);
  const end = await page.evaluate(() => ({ plots: window.flexlabDebug.stats.plotRenders, sweeps: window.flexlabDebug.sweep.count }));
  // (the tables followed the drag: they may have nothing left to change; their numbers are checked below)
  assert.equal(afterDrag.table.elementsAdded + afterDrag.table.elementsRemoved, 0, 'tables not rebuilt');
  assert.ok(end.plots > mid.plots, 'the plots are redrawn once the drag ends');
  assert.ok(end.sweeps > mid.sweeps, 'and swept at the final load');
  // the table's numbers are those of the picture
  const tip = await page.evaluate(() => window.flexlabDebug.state.models.exact.nd.tip.x);
  const shown = Number((await page.locator('#row-exact td[data-col="x"]').innerText()).replace('−', '-'));
  assert.ok(Math.abs(shown - tip) < 1e-3, `table x ${shown} = picture ${tip}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('on screen the plots follow a drag by moving their markers (no rebuild every frame)', async () => {
  const { context, page, problems } = await h.newPage({ viewport: { width: 1280, height: 2600 } });
  await page.goto(h.url);
  await ready(page);
  await sweepSettled(page, 30000);
  const c = await centre(page, '#tip-handle');
  await page.mouse.move(c.x, c.y);
  await page.mouse.down();
  await watchMutations(page, ['plots']);
  const r0 = await page.evaluate(() => window.flexlabDebug.stats.solveRounds);
  const p0 = await page.evaluate(() => window.flexlabDebug.stats.plotRenders);
  for (let i = 1; i <= 30; i++) {
    await page.mouse.move(c.x - 2 * i, c.y + 1.5 * i);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  }
  const m = await takeMutations(page);
  const r1 = await page.evaluate(() => window.flexlabDebug.stats.solveRounds);
  const p1 = await page.evaluate(() => window.flexlabDebug.stats.plotRenders);
  await stopMutations(page);
  await page.mouse.up();
  await sweepSettled(page, 30000);
  const rounds = r1 - r0;
  assert.ok(rounds >= 10, `${rounds} rounds`);
  assert.ok(m.plots.attributes > 0, 'the markers moved');
  // full redraws are throttled (a few per second), far fewer than the solve rounds
  assert.ok(p1 - p0 < rounds, `plot redraws ${p1 - p0} < rounds ${rounds}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('?plots=0: no plots, no sweep worker, the page works', async () => {
  const { context, page, problems } = await h.newPage();
  const workers = [];
  page.on('worker', (w) => workers.push(w.url()));
  await page.goto(`${h.url}?plots=0`);
  await ready(page);
  await settled(page);
  assert.equal(await page.locator('#plots').isHidden(), true);
  assert.equal(await page.evaluate(() => window.flexlabDebug.sweepIdle()), true);
  assert.ok(!workers.some((u) => u.includes('sweep-worker')), `workers: ${workers}`);
  assert.ok(workers.some((u) => u.includes('solver-worker')));
  assert.ok(await page.locator('#shape-exact').getAttribute('d'));
  assert.deepEqual(problems, []);
  await context.close();
});
