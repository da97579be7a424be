// Sharing and export on the main page: the whole state in the URL hash (a fresh tab on the
// link shows the same numbers), Copy link, hostile hashes, SVG / PNG / CSV / JSON downloads,
// the theme choice. Debian chromium via playwright-core (harness.mjs). Run: node --test share.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { openBrowser, ready, settled, sweepSettled, centre, drag, screenshot, artifacts, MODELS } from './harness.mjs';

let h;
let page;
let context;
let problems;

before(async () => {
  h = await openBrowser();
  ({ page, context, problems } = await h.newPage());
  await page.goto(h.url);
  await ready(page);
  await sweepSettled(page);
});

after(async () => {
  await h?.close();
});

// ---------------------------------------------------------------- helpers

/**
 * Every number the two tables show for the shown models, except the state column (iterations
 * and timings vary). A hidden model's row keeps whatever it last showed, so it is left out.
 */
const tableNumbers = (p) =>
  p.$$eval('#table-body tr:not(.hidden-model), #compliance-body tr:not(.hidden-model)', (rows) =>
    rows.map((r) => [...r.querySelectorAll('td:not([data-col="state"])')].map((td) => td.textContent).join(' ')));
/** The drawn shape of every shown model. */
const shapes = (p) =>
  p.evaluate((ms) => ms.filter((m) => document.getElementById(`toggle-${m}`).checked).map((m) => document.getElementById(`shape-${m}`).getAttribute('d')), MODELS);
const uiState = (p) => p.evaluate(() => window.flexlabDebug.getUiState());
const b64url = (s) => Buffer.from(s, 'utf8').toString('base64').replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');

async function download(selector) {
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 15000 }), page.click(selector)]);
  const file = path.join(artifacts, `export-${dl.suggestedFilename().split('.').pop()}-${dl.suggestedFilename()}`);
  await dl.saveAs(file);
  return { name: dl.suggestedFilename(), file, bytes: fs.readFileSync(file) };
}

/** PNG chunks: [{type, data, crcOk}]. */
function pngChunks(buf) {
  assert.deepEqual([...buf.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10], 'PNG signature');
  const out = [];
  let o = 8;
  const table = new Uint32Array(256).map((_, n) => {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const crc = (b) => {
    let c = 0xffffffff;
    for (const x of b) c = table[(c ^ x) & 0xff] ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  };
  while (o < buf.length) {
    const len = buf.readUInt32BE(o);
    const type = buf.subarray(o + 4, o + 8).toString('latin1');
    const data = buf.subarray(o + 8, o + 8 + len);
    const crcOk = crc(buf.subarray(o + 4, o + 8 + len)) === buf.readUInt32BE(o + 8 + len);
    out.push({ type, data, crcOk });
    o += 12 + len;
    if (type === 'IEND') break;
  }
  return out;
}

// ---------------------------------------------------------------- tests

test('the hash follows the state; a fresh tab on the copied link shows exactly the same picture and numbers', async () => {
  await page.click('#preset-finger-closing');
  await settled(page);
  const c = await centre(page, '#pad-handle-1');
  await drag(page, c, { x: c.x - 70, y: c.y + 40 }, 12);
  await page.check('#units-steel');
  await page.uncheck('#toggle-cc');
  await page.selectOption('#theme', 'dark');
  await sweepSettled(page);
  await page.click('#copy-link');
  await page.locator('#link-box').waitFor({ state: 'visible' });
  const url = await page.inputValue('#link-field');
  assert.match(url, /#s1=[A-Za-z0-9_-]+$/, `the link holds the state: ${url.slice(0, 80)}…`);
  await page.waitForFunction((u) => location.href === u, url, { timeout: 3000 });
  assert.match(await page.locator('#share-status').innerText(), /copied|Copy the link/i);

  const before = { nums: await tableNumbers(page), shapes: await shapes(page), ui: await uiState(page) };
  // a fresh tab: new context (no shared storage), same viewport
  const fresh = await h.newPage();
  await fresh.page.goto(url);
  await ready(fresh.page);
  await sweepSettled(fresh.page);
  assert.deepEqual(await uiState(fresh.page), before.ui, 'same UI state');
  assert.deepEqual(await tableNumbers(fresh.page), before.nums, 'same tip poses and compliances, digit for digit');
  assert.deepEqual(await shapes(fresh.page), before.shapes, 'same drawn shapes');
  assert.equal(await fresh.page.getAttribute('html', 'data-theme'), 'dark', 'theme restored');
  assert.equal(await fresh.page.locator('#units-steel').isChecked(), true, 'units restored');
  assert.equal(await fresh.page.locator('#toggle-cc').isChecked(), false, 'model toggles restored');
  assert.equal(await fresh.page.locator('#link-message').isVisible(), false, 'no message for a good link');
  await screenshot(fresh.page, 'share-restored-dark');
  assert.deepEqual(fresh.problems, []);
  await fresh.context.close();

  // back to defaults for the next tests
  await page.check('#units-nondim');
  await page.check('#toggle-cc');
  await page.selectOption('#theme', 'light');
  await settled(page);
  assert.deepEqual(problems, []);
});

test('same branch past a fold: a link of a state two equilibria share lands on the one shown (its seed); without the seed a fresh solve lands elsewhere', async () => {
  // drag the tip load down-left, round the clamp: the exact elastica follows it over the top and
  // stays above the base line (tip ≈ 116°) under a load that points down and left, where a solve
  // from rest bends it down (issue 16.4's drag)
  await page.click('#preset-vertical-load');
  await settled(page);
  const box = await page.locator('#view').boundingBox();
  const c = await centre(page, '#tip-handle');
  await drag(page, c, { x: c.x - 0.6 * box.width, y: c.y + 0.133 * box.width }, 30);
  await settled(page);
  const tips = (p) => p.evaluate(() => Object.fromEntries(Object.entries(window.flexlabDebug.state.models).map(([k, v]) => [k, v.nd?.tip])));
  const t0 = await tips(page);
  const load = await page.evaluate(() => window.flexlabDebug.state.shownMech.loads[0].force);
  assert.ok(load[1] < 0 && load[0] < 0, `the load points down and left: ${load}`);
  assert.ok(t0.exact.y > 0.3, `exact above the base line: ${JSON.stringify(t0.exact)}`);
  await page.click('#copy-link');
  await page.locator('#link-box').waitFor({ state: 'visible' });
  const url = await page.inputValue('#link-field');
  const before = { nums: await tableNumbers(page), shapes: await shapes(page) };
  const open = async (u) => {
    const fresh = await h.newPage();
    await fresh.page.goto(u);
    await ready(fresh.page);
    await settled(fresh.page);
    return fresh;
  };
  const f1 = await open(url);
  const t1 = await tips(f1.page);
  assert.equal(await f1.page.locator('#link-message').isVisible(), false, 'no message for a good link');
  assert.deepEqual(await tableNumbers(f1.page), before.nums, 'same numbers, digit for digit');
  assert.deepEqual(await shapes(f1.page), before.shapes, 'same shapes');
  for (const m of MODELS) assert.equal(Math.sign(t1[m].y), Math.sign(t0[m].y), `${m} on the same side: ${t1[m].y} vs ${t0[m].y}`);
  assert.deepEqual(f1.problems, []);
  await f1.context.close();
  // the same link without its seed: the load alone, solved from rest, gives the other branch
  const hash = url.split('#s1=')[1];
  const state = JSON.parse(Buffer.from(hash.replace(/-/g, '+').replace(/_/g, '/'), 'base64').toString('utf8'));
  assert.ok(state.seed && state.seed.exact?.length > 0, 'the link carries the equilibria');
  delete state.seed;
  const f2 = await open(`${url.split('#')[0]}#s1=${b64url(JSON.stringify(state))}`);
  const t2 = await tips(f2.page);
  assert.deepEqual(await f2.page.evaluate(() => window.flexlabDebug.state.shownMech.loads[0].force), load, 'the same load');
  assert.ok(t2.exact.y < -0.3, `from rest the exact elastica bends down: ${JSON.stringify(t2.exact)} (the link's ${JSON.stringify(t0.exact)})`);
  assert.deepEqual(f2.problems, []);
  await f2.context.close();
  assert.deepEqual(problems, []);
});

test('a hash pasted into the address bar (hashchange) restores that state', async () => {
  await page.click('#preset-pure-moment');
  await sweepSettled(page);
  const hashA = await page.evaluate(() => window.flexlabDebug.linkHash());
  const numsA = await tableNumbers(page);
  await page.click('#preset-vertical-load');
  await settled(page);
  await page.waitForFunction((a) => location.hash.slice(1) !== a, hashA, { timeout: 3000 });
  assert.notDeepEqual(await tableNumbers(page), numsA);
  await page.evaluate((hh) => { location.hash = hh; }, hashA);
  await page.waitForFunction(() => window.flexlabDebug.getUiState().preset === 'pure-moment', null, { timeout: 5000 });
  await settled(page);
  assert.deepEqual(await tableNumbers(page), numsA, 'numbers of state A again');
  assert.deepEqual(problems, []);
});

test('broken or hostile links: a clear message, the default preset, no uncaught exception', async () => {
  const bad = {
    'not base64': '#s1=%%%***',
    'not JSON': `#s1=${b64url('{"ui": {')}`,
    'not an object': `#s1=${b64url('[1, 2, 3]')}`,
    'wrong types': `#s1=${b64url(JSON.stringify({ ui: { mech: { segments: 'x' } } }))}`,
    'negative length': `#s1=${b64url(JSON.stringify({ ui: { mech: { segments: [{ flexure: { length: -1, ei: 1 } }] } } }))}`,
    'empty window': `#s1=${b64url(JSON.stringify({ ui: { world: { x0: 0, x1: 0, y0: 0, y1: 1 } } }))}`,
    'future version': `#s1=${b64url(JSON.stringify({ ui: { v: 99 } }))}`,
    'other format': '#s7=abc',
    'far too long': `#s1=${'A'.repeat(250000)}`,
    'unsolvable': `#s1=${b64url(JSON.stringify({ ui: { preset: null, mech: { segments: [{ flexure: { length: 1, ei: 1 } }, { rigid: { length: 3 } }, { flexure: { length: 1, ei: 1 } }, { rigid: { length: 2.5 } }], loads: [], probes: [{ segment: 3, at: [-1.25, 0.3] }], tendon: { tension: 10, route: [{ segment: -1, at: [-0.2, 0.3] }, { segment: 1, at: [-2.9, 0.3] }, { segment: 1, at: [-0.1, 0.3] }, { segment: 3, at: [-2.4, 0.3] }] } } } }))}`,
    // README "Sharing": at most 64 segments/loads/probes, finite numbers (JSON's 1e999
    // parses as Infinity)
    'too many segments': `#s1=${b64url(JSON.stringify({ ui: { preset: null, mech: { segments: Array.from({ length: 65 }, () => ({ flexure: { length: 1, ei: 1 } })), loads: [], probes: [] } } }))}`,
    'too many loads': `#s1=${b64url(JSON.stringify({ ui: { preset: null, mech: { segments: [{ flexure: { length: 1, ei: 1 } }], loads: Array.from({ length: 65 }, () => ({ segment: 0, at: [0, 0], force: [0, 0.01], moment: 0 })), probes: [] } } }))}`,
    'non-finite force': `#s1=${b64url(JSON.stringify({ ui: { preset: null, mech: { segments: [{ flexure: { length: 1, ei: 1 } }], loads: [{ segment: 0, at: [0, 0], force: ['INF', 0], moment: 0 }], probes: [] } } }).replace('"INF"', '1e999'))}`,
  };
  // what the message must say for the limits
  const why = { 'too many segments': /at most 64/, 'too many loads': /at most 64/, 'non-finite force': /finite/ };
  for (const [what, hash] of Object.entries(bad)) {
    const t = await h.newPage();
    await t.page.goto(h.url + hash);
    await ready(t.page, 30000);
    await settled(t.page, 30000);
    const msg = t.page.locator('#link-message');
    await msg.waitFor({ state: 'visible', timeout: 10000 });
    const text = await msg.innerText();
    assert.match(text, /could not be opened/i, `${what}: ${text}`);
    assert.match(text, /default preset/i, `${what}: says what is shown instead`);
    if (why[what]) assert.match(text, why[what], `${what}: says why`);
    assert.equal(await t.page.getAttribute('#preset-vertical-load', 'aria-pressed'), 'true', `${what}: the default preset is shown`);
    assert.ok(await t.page.locator('#shape-exact').getAttribute('d'), `${what}: a picture is drawn`);
    assert.deepEqual(t.problems, [], `${what}: no console or page errors`);
    if (what === 'negative length') {
      assert.match(text, /segments\[0\]\.flexure\.length/, 'names the field');
      await screenshot(t.page, 'share-broken-link');
    }
    // the message can be dismissed
    await t.page.click('#link-message .dismiss');
    assert.equal(await msg.isVisible(), false);
    await t.context.close();
  }
});

test('SVG export: standalone, well formed, the current shapes and the state in its metadata', async () => {
  await page.click('#preset-vertical-load');
  await sweepSettled(page);
  const { name, bytes } = await download('#export-svg');
  assert.match(name, /^flexlab-vertical-load-\d{8}-\d{6}\.svg$/);
  const text = bytes.toString('utf8');
  const live = await page.locator('#shape-exact').getAttribute('d');
  const check = await page.evaluate((t) => {
    const doc = new DOMParser().parseFromString(t, 'image/svg+xml');
    const err = doc.querySelector('parsererror');
    const root = doc.documentElement;
    const md = doc.getElementById('flexlab-state');
    const shape = doc.getElementById('shape-exact');
    return {
      err: err ? err.textContent : null,
      root: root.localName,
      ns: root.namespaceURI,
      size: [root.getAttribute('width'), root.getAttribute('height')],
      meta: md ? JSON.parse(md.textContent) : null,
      d: shape?.getAttribute('d'),
      stroke: shape?.getAttribute('style') ?? '',
      usesVars: /var\(--/.test(t),
      handles: doc.querySelectorAll('[tabindex]').length,
      legend: doc.getElementById('export-legend')?.textContent ?? '',
    };
  }, text);
  assert.equal(check.err, null, 'parses as XML');
  assert.equal(check.root, 'svg');
  assert.equal(check.ns, 'http://www.w3.org/2000/svg');
  assert.deepEqual(check.size, ['1000', '960']);
  assert.equal(check.d, live, 'the exact shape as on screen');
  assert.match(check.stroke, /stroke:rgb\(/, 'colours inlined (renders without the page CSS)');
  assert.equal(check.usesVars, false, 'no CSS custom properties left');
  assert.equal(check.handles, 0, 'no interactive handles');
  assert.match(check.legend, /Exact elastica.*SCM-3/s);
  assert.deepEqual(check.meta.ui, await uiState(page), 'the UI state in <metadata>');
  assert.match(check.meta.link, /#s1=/);
  assert.deepEqual(problems, []);
});

test('PNG export: a valid PNG at 2× with the state in a tEXt chunk, and not blank', async () => {
  const { bytes } = await download('#export-png');
  const chunks = pngChunks(bytes);
  assert.ok(chunks.every((c) => c.crcOk), 'every chunk CRC is right');
  const ihdr = chunks.find((c) => c.type === 'IHDR').data;
  assert.deepEqual([ihdr.readUInt32BE(0), ihdr.readUInt32BE(4)], [2000, 1920], 'image size');
  const t = chunks.find((c) => c.type === 'tEXt' && c.data.toString('latin1').startsWith('flexlab\0'));
  assert.ok(t, 'tEXt chunk "flexlab"');
  const meta = JSON.parse(t.data.toString('latin1').slice('flexlab\0'.length));
  assert.deepEqual(meta.ui, await uiState(page), 'the UI state in the PNG');
  // decode it in the page: the blue exact curve is there
  const px = await page.evaluate(async (b64) => {
    const blob = await (await fetch(`data:image/png;base64,${b64}`)).blob();
    const bmp = await createImageBitmap(blob);
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const g = c.getContext('2d');
    g.drawImage(bmp, 0, 0);
    const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
    let blue = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      if (d[i + 2] > 150 && d[i] < 90 && d[i + 1] < 140) blue++;
      colours.add((d[i] >> 4) * 256 + (d[i + 1] >> 4) * 16 + (d[i + 2] >> 4));
    }
    return { blue, colours: colours.size, w: bmp.width };
  }, bytes.toString('base64'));
  assert.equal(px.w, 2000);
  assert.ok(px.blue > 2000, `exact curve pixels present (${px.blue})`);
  assert.ok(px.colours > 8, `not a blank image (${px.colours} colours)`);
  assert.deepEqual(problems, [], problems.join('\n'));
});

test('CSV export: headed sections with the numbers of the tables and the sweep curves', async () => {
  const { bytes } = await download('#export-csv');
  const text = bytes.toString('utf8');
  const lines = text.split('\n');
  assert.match(lines[0], /^# Flexlab \d+\.\d+\.\d+ export/);
  for (const s of ['# Loads', '# Tip poses', '# Segment poses', '# Probe compliances', '# Load sweep', '# Shapes']) {
    assert.ok(lines.some((l) => l.startsWith(s)), `section ${s}`);
  }
  const section = (title) => {
    const i = lines.findIndex((l) => l.startsWith(`# ${title}`));
    const header = lines[i + 1].split(',');
    const rows = [];
    for (let k = i + 2; k < lines.length && lines[k] !== ''; k++) rows.push(lines[k].split(','));
    return { header, rows };
  };
  const tips = section('Tip poses');
  assert.deepEqual(tips.header.slice(0, 5), ['model', 'status', 'stable', 'x_tip [L]', 'y_tip [L]']);
  const ex = tips.rows.find((r) => r[0] === 'exact');
  const shownX = Number((await page.locator('#row-exact td[data-col="x"]').innerText()).replace('−', '-'));
  assert.ok(Math.abs(Number(ex[3]) - shownX) < 6e-5, `exact x_tip ${ex[3]} = table ${shownX}`);
  assert.equal(tips.rows.length, MODELS.length, 'one row per model');
  // every row of a section has the header's width
  for (const t of ['Loads', 'Tip poses', 'Segment poses', 'Probe compliances', 'Load sweep', 'Shapes']) {
    const s = section(t);
    assert.ok(s.rows.length > 0, `${t} has rows`);
    for (const r of s.rows) if (!r.some((c) => c.startsWith('"'))) assert.equal(r.length, s.header.length, `${t}: ${r.join(',')}`);
  }
  const sw = section('Load sweep');
  const lam = sw.rows.filter((r) => r[0] === 'exact').map((r) => Number(r[1]));
  assert.equal(lam[0], 0);
  assert.equal(lam[lam.length - 1], 1.5);
  const at1 = sw.rows.find((r) => r[0] === 'exact' && Number(r[1]) === 1);
  assert.ok(Math.abs(Number(at1[2]) - 2) < 1e-12, 'load at λ = 1 is the current α = 2');
  const defl = Math.hypot(shownX - 1, Number((await page.locator('#row-exact td[data-col="y"]').innerText()).replace('−', '-')));
  assert.ok(Math.abs(Number(at1[3]) - defl) < 1e-4, `sweep deflection at λ = 1 ${at1[3]} = current ${defl}`);
  assert.deepEqual(problems, []);
});

test('JSON export: version, UI state, scenario, every model\'s result and the curves', async () => {
  const { bytes } = await download('#export-json');
  const j = JSON.parse(bytes.toString('utf8'));
  assert.equal(j.format, 'flexlab-export');
  assert.match(j.flexlab, /^\d+\.\d+\.\d+/);
  assert.deepEqual(j.ui, await uiState(page));
  assert.deepEqual(j.scenario.loads[0].force, [0, 2]);
  assert.deepEqual(Object.keys(j.results).sort(), [...MODELS].sort());
  for (const m of MODELS) {
    assert.equal(j.results[m].status, 'converged', m);
    assert.ok(Array.isArray(j.results[m].segments[0].shape.x) && j.results[m].segments[0].shape.x.length > 1, `${m} shape`);
    assert.equal(j.results[m].probes[0].compliance.length, 2, `${m} compliance`);
  }
  assert.ok(Math.abs(j.results.exact.tip.y - 0.4935) < 2e-3, `exact tip y ${j.results.exact.tip.y}`);
  assert.equal(j.curves.lambda.length, j.curves.load.length);
  assert.equal(j.curves.models.exact.defl.length, j.curves.lambda.length);
  assert.deepEqual(problems, []);
});

test('theme: light / dark / system, the drawing and plots follow, saved in the link', async () => {
  const bg = () => page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  const stroke = () => page.evaluate(() => getComputedStyle(document.getElementById('shape-exact')).stroke);
  await page.selectOption('#theme', 'light');
  const light = { bg: await bg(), stroke: await stroke() };
  await page.selectOption('#theme', 'dark');
  assert.equal(await page.getAttribute('html', 'data-theme'), 'dark');
  const dark = { bg: await bg(), stroke: await stroke() };
  assert.notEqual(dark.bg, light.bg, 'page background changes');
  assert.notEqual(dark.stroke, light.stroke, 'drawing colours come from the theme');
  const lum = (c) => c.match(/\d+/g).slice(0, 3).map(Number).reduce((a, b) => a + b, 0);
  assert.ok(lum(dark.bg) < 150 && lum(light.bg) > 600, `dark is dark (${dark.bg}), light is light (${light.bg})`);
  const plotStroke = await page.evaluate(() => {
    const p = document.querySelector('#plot-defl .fl-series');
    return p ? getComputedStyle(p).stroke : null;
  });
  assert.ok(plotStroke, 'plot lines drawn');
  await page.waitForFunction(() => {
    const m = /#s1=([\w-]+)/.exec(location.hash);
    if (!m) return false;
    const t = atob(m[1].replace(/-/g, '+').replace(/_/g, '/'));
    return JSON.parse(t).ui.theme === 'dark';
  }, null, { timeout: 3000 });
  await screenshot(page, 'share-dark');
  await page.selectOption('#theme', 'auto');
  assert.equal(await page.getAttribute('html', 'data-theme'), null, 'system theme: no override');
  assert.deepEqual(problems, []);
});
