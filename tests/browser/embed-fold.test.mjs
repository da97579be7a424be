// Browser test of <flexlab-view> past a fold (issue 29 item 7): preset vertical-load with
// exact, SCM-3 and CC, the handle dragged left and down toward the base (160 px left, 80 px
// down in ten moves). Up to the exact model's fold the handle is within 2 px of the pointer;
// past it no equilibrium puts the arrow head at the pointer (the head is the loaded point plus
// s·F, and the fold bounds where it can go), so the handle stays at the nearest point and the
// element says so; SCM-3 and CC, which snapped to the lower branch earlier, are flagged as on
// another branch (the main page's rule, tables.js); the near-singular compliance at the fold is
// drawn as a clipped, dashed, labelled ellipse inside the view, not a line across it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openBrowser, artifacts } from './harness.mjs';

let h;
let page;
const problems = [];
const HTML = `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>fold</title>
<script type="module" src="flexlab-view.js"></script></head>
<body style="margin:0"><flexlab-view id="v" preset="vertical-load" models="exact scm cc" style="width:800px" height="500"></flexlab-view></body></html>`;

before(async () => {
  h = await openBrowser();
  ({ page } = await h.newPage({ viewport: { width: 900, height: 700 } }, problems));
  await page.route(`${h.url}embed-fold-test.html`, (r) => r.fulfill({ contentType: 'text/html', body: HTML }));
  await page.goto(`${h.url}embed-fold-test.html`);
  await page.waitForFunction(() => { const e = document.getElementById('v'); return e?.result && !e._busy && !e._pending; }, null, { timeout: 20000 });
});

after(async () => {
  await h?.close();
});

/** No solve pending and the tracking done (reached the pointer or out of its budget). */
const idle = () => page.waitForFunction(() => {
  const e = document.getElementById('v');
  return !e._busy && !e._pending && (!e._track || e._track.framesLeft <= 0);
}, null, { timeout: 20000 }).then(() => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))));

const knob = async () => {
  const k = page.locator('#v .handle .knob').first();
  await k.waitFor({ state: 'visible' });
  const b = await k.boundingBox();
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
};

test('dragged toward the base: follows within 2 px to the fold, then held at the nearest point and said; other branches flagged; the ellipse clipped and labelled', async () => {
  const k0 = await knob();
  await page.mouse.move(k0.x, k0.y);
  await page.mouse.down();
  const rows = [];
  for (let i = 1; i <= 10; i++) {
    const p = { x: k0.x - 16 * i, y: k0.y + 8 * i };
    await page.mouse.move(p.x, p.y);
    await idle();
    const k = await knob();
    rows.push(await page.evaluate(() => {
      const e = document.getElementById('v');
      const r = e.results;
      return { fold: e._fold, status: e.shadowRoot.querySelector('.status').textContent, exactY: r.exact.tip.y, scmY: r.scm.tip.y, ccY: r.cc.tip.y, c: r.exact.probes[0]?.ellipse?.major };
    }));
    rows[i - 1].off = Math.hypot(k.x - p.x, k.y - p.y);
  }
  await page.mouse.up();
  await page.screenshot({ path: path.join(artifacts, 'embed-fold.png') });
  const table = rows.map((r, i) => `${i + 1}: ${r.off.toFixed(1)} px ${r.fold ?? '-'} exact y ${r.exactY.toFixed(3)}`).join('\n');
  const firstFold = rows.findIndex((r) => r.fold);
  assert.ok(firstFold >= 5, `the handle follows the first moves, to the fold:\n${table}`);
  for (const r of rows.slice(0, firstFold)) assert.ok(r.off <= 2, `within 2 px of the pointer before the fold:\n${table}`);
  // past the fold: the exact model stays on its (upper) branch at the fold, and says so
  const last = rows[rows.length - 1];
  assert.equal(last.fold, 'Exact');
  assert.ok(last.off > 2, 'the pointer is out of reach past the fold');
  assert.match(last.status, /Past a fold of Exact/);
  assert.ok(last.exactY > 0.3 && last.scmY < -0.3 && last.ccY < -0.3, `exact above, SCM-3 and CC below: ${JSON.stringify(last)}`);
  assert.match(last.status, /≠ SCM-3, CC: on another branch than Exact/);
  assert.equal(await page.locator('#v .readout tr.branch').count(), 2, 'both flagged in the readout');
  // the near-singular compliance: clipped to the view, dashed, labelled with its value
  assert.ok(last.c > 100, `near-singular compliance at the fold: ${last.c}`);
  const ell = await page.evaluate(() => {
    const e = document.getElementById('v');
    const svg = e.shadowRoot.querySelector('svg').getBoundingClientRect();
    const el = e.shadowRoot.querySelector('ellipse.clipped[data-model="exact"]');
    const lab = e.shadowRoot.querySelector('text.elabel[data-model="exact"]');
    const b = el?.getBoundingClientRect(), lb = lab?.getBoundingClientRect();
    return el && { w: b.width, h: b.height, svgW: svg.width, label: lab?.textContent, labIn: lb.left >= svg.left && lb.right <= svg.right && lb.top >= svg.top && lb.bottom <= svg.bottom };
  });
  assert.ok(ell, 'a clipped ellipse for exact');
  assert.ok(Math.max(ell.w, ell.h) < 0.5 * ell.svgW, `clipped, not across the view: ${JSON.stringify(ell)}`);
  assert.match(ell.label, /^Exact: [\d.]+ L³\/EI, off scale$/);
  assert.ok(ell.labIn, 'the label is inside the view');
  // released and dragged back: the fold note goes, the handle follows again
  const k1 = await knob();
  await page.mouse.move(k1.x, k1.y);
  await page.mouse.down();
  await page.mouse.move(k1.x + 40, k1.y - 40);
  await idle();
  await page.mouse.up();
  await idle();
  const k2 = await knob();
  assert.ok(Math.hypot(k2.x - k1.x - 40, k2.y - k1.y + 40) <= 2, 'follows again back from the fold');
  assert.equal(await page.evaluate(() => document.getElementById('v')._fold), null);
  assert.deepEqual(problems, []);
});
