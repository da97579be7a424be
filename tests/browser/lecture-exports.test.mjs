// Issue 29 item 5: every plot exports itself — an SVG file and a PNG file with its title, axis
// labels and a legend of its curves, and "Copy figure" (the PNG on the clipboard) for slides —
// on the main, analysis and rig pages. Run: node --test lecture-exports.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { openBrowser, ready, sweepSettled, artifacts } from './harness.mjs';

let h;
let page;
let context;
let problems;

before(async () => {
  h = await openBrowser();
  ({ context, page, problems } = await h.newPage({ viewport: { width: 1280, height: 1400 } }));
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: h.url });
  await page.goto(h.url);
  await ready(page);
  await sweepSettled(page);
});

after(async () => {
  await h?.close();
});

async function download(p, selector) {
  const [dl] = await Promise.all([p.waitForEvent('download', { timeout: 15000 }), p.click(selector)]);
  const file = path.join(artifacts, `plot-${dl.suggestedFilename()}`);
  await dl.saveAs(file);
  return { name: dl.suggestedFilename(), bytes: fs.readFileSync(file) };
}

/** The SVG's texts, legend texts and series paths (parsed in the page). */
const parseSvg = (p, text) => p.evaluate((t) => {
  const doc = new DOMParser().parseFromString(t, 'image/svg+xml');
  const root = doc.documentElement;
  return {
    error: !!doc.querySelector('parsererror'),
    root: root.localName,
    texts: [...doc.querySelectorAll('text')].map((x) => x.textContent),
    legend: [...doc.querySelectorAll('#plot-legend text')].map((x) => x.textContent),
    legendStrokes: [...doc.querySelectorAll('#plot-legend line')].map((x) => x.getAttribute('style')),
    paths: doc.querySelectorAll('path').length,
    width: Number(root.getAttribute('width')),
    height: Number(root.getAttribute('height')),
    vars: /var\(--/.test(t),
  };
}, text);

const pngSize = (buf) => {
  assert.deepEqual([...buf.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], 'a PNG');
  return { w: buf.readUInt32BE(16), h: buf.readUInt32BE(20) };
};

test('main page: the deflection plot as SVG and PNG with its legend and axis labels; copy figure', async () => {
  await page.click('#preset-vertical-load');
  await sweepSettled(page);
  const bar = '#plot-defl .plot-tools';
  assert.equal(await page.locator(`${bar} button`).count(), 3, 'SVG, PNG, Copy figure');
  const svg = await download(page, `${bar} button[data-export="svg"]`);
  assert.match(svg.name, /^flexlab-deflection-\d{8}-\d{6}\.svg$/);
  const s = await parseSvg(page, svg.bytes.toString('utf8'));
  assert.equal(s.error, false, 'well formed');
  assert.equal(s.root, 'svg');
  assert.ok(s.texts.includes('Deflection at the tip'), `title: ${s.texts.join(' | ')}`);
  assert.ok(s.texts.some((t) => /α = \|F\|L²\/EI/.test(t)), 'x axis label');
  assert.ok(s.texts.some((t) => /\|Δr\| \[L\]/.test(t)), 'y axis label');
  for (const m of ['Exact', 'SCM-3', 'CC', 'PRB', 'PRB-3R', 'FEM-16']) assert.ok(s.legend.includes(m), `legend has ${m}: ${s.legend}`);
  assert.ok(s.legendStrokes.every((st) => /stroke:rgb/.test(st)), 'legend colours resolved');
  assert.equal(s.vars, false, 'no CSS variables left (standalone)');
  const png = await download(page, `${bar} button[data-export="png"]`);
  const sz = pngSize(png.bytes);
  assert.equal(sz.w, 2 * s.width, `PNG 2× the SVG: ${sz.w} × ${sz.h}`);
  assert.equal(sz.h, 2 * s.height);
  // with the linear-theory line on, it is in the legend too
  await page.check('#toggle-linear');
  await sweepSettled(page);
  const s2 = await parseSvg(page, (await download(page, `${bar} button[data-export="svg"]`)).bytes.toString('utf8'));
  assert.ok(s2.legend.includes('linear: FL³/3EI'), `legend: ${s2.legend}`);
  await page.uncheck('#toggle-linear');
  // copy figure: a PNG on the clipboard
  await page.click(`${bar} button[data-export="copy"]`);
  await page.waitForFunction(() => /copied|failed/.test(document.querySelector('#plot-defl .plot-tools-status').textContent));
  assert.match(await page.innerText(`${bar} .plot-tools-status`), /copied/);
  const clip = await page.evaluate(async () => {
    const items = await navigator.clipboard.read();
    const it = items.find((i) => i.types.includes('image/png'));
    const b = it ? await it.getType('image/png') : null;
    return { types: items.flatMap((i) => i.types), size: b?.size ?? 0 };
  });
  assert.ok(clip.types.includes('image/png') && clip.size > 2000, `clipboard: ${JSON.stringify(clip)}`);
  // the other two plots have their bars
  for (const id of ['plot-err', 'plot-comp']) assert.equal(await page.locator(`#${id} .plot-tools button`).count(), 3, id);
  assert.deepEqual(problems, []);
});

test('analysis and rig pages: their plots export too', async () => {
  const t = await h.newPage({ viewport: { width: 1280, height: 1400 } });
  await t.page.goto(`${h.url}analysis.html`);
  await t.page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await t.page.waitForFunction(() => document.querySelector('#plot-vy .plot-tools'));
  const a = await parseSvg(t.page, (await download(t.page, '#plot-vy .plot-tools button[data-export="svg"]')).bytes.toString('utf8'));
  assert.equal(a.error, false);
  assert.ok(a.texts.includes('Tip deflection y/L') && a.texts.includes('y / L'), `title and label: ${a.texts.slice(0, 8)}`);
  assert.ok(a.legend.includes('exact elastica') || a.legend.some((l) => /exact/i.test(l)), `legend: ${a.legend}`);
  assert.equal(await t.page.locator('#eq-plot .plot-tools button').count(), 3, 'the shapes plot too');
  await t.context.close();
  const r = await h.newPage({ viewport: { width: 1280, height: 1400 } });
  await r.page.goto(`${h.url}rig.html`);
  await r.page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  await r.page.waitForFunction(() => document.querySelector('#plot-link-angle .plot-tools'));
  const png = await download(r.page, '#plot-link-angle .plot-tools button[data-export="png"]');
  assert.ok(pngSize(png.bytes).w > 400, 'the rig plot as PNG');
  assert.deepEqual([...t.problems, ...r.problems], []);
  await r.context.close();
});
