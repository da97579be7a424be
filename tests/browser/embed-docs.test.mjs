// <flexlab-view> as a docs site uses it (issue 17): the scenario as an object or a JSON string,
// as a property (also set before the element is defined, as Vue does) or an attribute, re-read
// on change, with one clean message; a drag that keeps the handle under the pointer through
// compression and large loads (the main page's tracking, www/track.js); the keyboard steps; a
// narrow column (max-width 100 %, the readout scrolls inside, a margin between elements); dark
// mode and the --flexlab-* colours; the iframe page embed-frame.html and its postMessage; the
// files of `make embed-dist`. Screenshots: artifacts/browser/embed-docs-*.png.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { openBrowser, artifacts, repo } from './harness.mjs';
import { startServer } from './server.mjs';

let h;
const problems = [];

before(async () => {
  h = await openBrowser();
});

after(async () => {
  await h?.close();
});

/** A blank page of the server (same origin as the element files) with the element script loaded or not. */
async function blank({ load = true, viewport = { width: 1000, height: 800 }, colorScheme = 'light' } = {}) {
  const { page } = await h.newPage({ viewport, colorScheme }, problems);
  await page.goto(`${h.url}embed.html`);
  await page.waitForSelector('body[data-ready="true"]');
  await page.evaluate(() => { document.body.replaceChildren(); });
  if (!load) return page;
  await page.evaluate(() => customElements.whenDefined('flexlab-view'));
  return page;
}

const settledEl = (page, id) => page.waitForFunction((k) => {
  const e = document.getElementById(k);
  return e && !e._busy && !e._pending && (e.result || !e.shadowRoot.querySelector('.msg').hidden);
}, id, { timeout: 20000 }).then(() => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))));

const message = (page, id) => page.evaluate((k) => {
  const m = document.getElementById(k).shadowRoot.querySelector('.msg');
  return m.hidden ? null : m.textContent;
}, id);

const ARC = { segments: [{ flexure: { length: 2, ei: 1 } }], loads: [{ segment: 0, moment: 0.5 }] }; // tip angle m L / EI = 1

test('scenario as a property: object, JSON string, re-set, null; one clean message when bad', async () => {
  const page = await blank();
  const out = await page.evaluate(async (arc) => {
    const el = document.createElement('flexlab-view');
    el.id = 'p';
    document.body.append(el);
    const msg = () => (el.shadowRoot.querySelector('.msg').hidden ? null : el.shadowRoot.querySelector('.msg').textContent);
    const r = {};
    el.scenario = JSON.stringify(arc);
    await el.settled();
    r.fromString = [el.result?.tip.angle, msg()];
    el.scenario = { ...arc, loads: [{ segment: 0, moment: 0.25 }] };
    await el.settled();
    r.fromObject = [el.result?.tip.angle, msg()];
    el.scenario = '"just a string"';
    r.notObject = msg();
    el.scenario = '{"segments": [';
    r.badJson = msg();
    el.scenario = '{"segments": [{"flexure": {"length": -1, "ei": 1}}]}';
    await el.settled();
    r.badLength = msg();
    el.scenario = null; // back to the attributes: the default preset
    await el.settled();
    r.backToPreset = [el.result?.tip.angle, msg()];
    return r;
  }, ARC);
  assert.ok(Math.abs(out.fromString[0] - 1) < 1e-6, `JSON string: ${out.fromString}`);
  assert.equal(out.fromString[1], null);
  assert.ok(Math.abs(out.fromObject[0] - 0.5) < 1e-6, `object: ${out.fromObject}`);
  assert.equal(out.notObject, 'scenario: must be a JSON object { "segments": [...], ... }');
  assert.match(out.badJson, /^scenario: not valid JSON \(/);
  assert.doesNotMatch(out.badJson, /scenario: scenario:/);
  // the three models fail alike: one line, not three
  assert.match(out.badLength, /^scenario: segments\[0\]\.flexure\.length: must be > 0/);
  assert.equal(out.badLength.split('\n').length, 1, out.badLength);
  assert.ok(Math.abs(out.backToPreset[0] - 0.7807) < 0.01, `vertical-load preset again: ${out.backToPreset}`);
  assert.equal(out.backToPreset[1], null);
  await page.close();
});

test('a property set before the element is defined (Vue), an attribute set later wins, a JSON child re-read', async () => {
  const page = await blank({ load: false });
  // a fresh document where the element is not defined yet: set the property first, then load
  await page.setContent('<!doctype html><link rel="icon" href="data:,"><main><flexlab-view id="early" models="exact"></flexlab-view><flexlab-view id="child" models="exact"><script type="application/json">{&quot;segments&quot;: [{&quot;flexure&quot;: {&quot;length&quot;: 1, &quot;ei&quot;: 1}}], &quot;loads&quot;: [{&quot;segment&quot;: 0, &quot;moment&quot;: 0.3}]}</script></flexlab-view></main>');
  await page.evaluate((arc) => { document.getElementById('early').scenario = JSON.stringify(arc); }, ARC);
  await page.addScriptTag({ type: 'module', url: `${h.url}flexlab-view.js` });
  await settledEl(page, 'early');
  await settledEl(page, 'child');
  let tip = await page.evaluate(() => document.getElementById('early').result.tip.angle);
  assert.ok(Math.abs(tip - 1) < 1e-6, `upgraded with the early property: ${tip}`);
  assert.equal(await message(page, 'early'), null);
  // a child script whose quotes a markdown pipeline escaped
  tip = await page.evaluate(() => document.getElementById('child').result.tip.angle);
  assert.ok(Math.abs(tip - 0.3) < 1e-6, `&quot;-escaped JSON child: ${tip}`);
  // the child edited: re-read
  await page.evaluate(() => { document.querySelector('#child script').textContent = '{"segments": [{"flexure": {"length": 1, "ei": 1}}], "loads": [{"segment": 0, "moment": 0.6}]}'; });
  await page.waitForFunction(() => Math.abs(document.getElementById('child').result?.tip.angle - 0.6) < 1e-6, null, { timeout: 10000 });
  // an attribute set after the property wins
  await page.evaluate(() => document.getElementById('early').setAttribute('scenario', '{"segments": [{"flexure": {"length": 1, "ei": 1}}], "loads": [{"segment": 0, "moment": 0.2}]}'));
  await settledEl(page, 'early');
  tip = await page.evaluate(() => document.getElementById('early').result.tip.angle);
  assert.ok(Math.abs(tip - 0.2) < 1e-6, `attribute after property: ${tip}`);
  await page.close();
});

test('models accepts every id of models.js', async () => {
  const page = await blank();
  const out = await page.evaluate(async () => {
    const { MODELS } = await import('./models.js');
    const el = document.createElement('flexlab-view');
    el.setAttribute('models', MODELS.map((m) => m.id).join(' '));
    el.setAttribute('preset', 'vertical-load');
    document.body.append(el);
    // every model solved, or a message shown (awaited frame by frame, up to 600 frames)
    const m = el.shadowRoot.querySelector('.msg');
    for (let n = 0; n < 600; n++) {
      await el.settled();
      if (!m.hidden || Object.keys(el.results).length === MODELS.length) break;
      await new Promise((r) => requestAnimationFrame(r));
    }
    return { ids: MODELS.map((x) => x.id), got: Object.keys(el.results), msg: m.hidden ? null : m.textContent };
  });
  // every id passes the attribute (no "models: unknown model"); each is solved — or, where
  // www/pkg was built before the solver had that model, the solver's own "unknown model" error
  assert.doesNotMatch(out.msg ?? '', /^models:/);
  const unknownToPkg = [...(out.msg ?? '').matchAll(/model: unknown model "([^"]+)"/g)].map((m) => m[1]);
  assert.deepEqual([...out.got, ...unknownToPkg].sort(), [...out.ids].sort(), out.msg ?? '');
  assert.ok(out.got.length >= 5, `solved: ${out.got}`);
  await page.close();
});

/** The handle's centre (page px). */
async function handleAt(page, sel) {
  const b = await page.locator(`${sel} .handle .knob`).first().boundingBox();
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

/** Drag the handle of `sel` along `path` (page px offsets from the start), settling after each move. */
async function dragAlong(page, id, offsets) {
  const s = await handleAt(page, `#${id}`);
  await page.mouse.move(s.x, s.y);
  await page.mouse.down();
  const trail = [];
  for (const [dx, dy] of offsets) {
    const p = { x: s.x + dx, y: s.y + dy };
    await page.mouse.move(p.x, p.y);
    await settledEl(page, id);
    const q = await handleAt(page, `#${id}`);
    trail.push(Math.hypot(q.x - p.x, q.y - p.y));
  }
  await page.mouse.up();
  await settledEl(page, id);
  return trail;
}

test('drag: the handle stays under the pointer through compression and large loads', async () => {
  const page = await blank({ viewport: { width: 900, height: 700 } });
  await page.evaluate(() => {
    const el = document.createElement('flexlab-view');
    el.id = 'd';
    el.setAttribute('preset', 'vertical-load');
    el.setAttribute('models', 'exact scm cc');
    el.setAttribute('height', '560');
    document.body.append(el);
  });
  await settledEl(page, 'd');
  // toward the base (the path: a plain fixed-point step jumped ≈ 200 px here), then far
  // to the right (large loads), then down across the axis: waypoints as fractions of the view
  const box = await page.evaluate(() => {
    const r = document.getElementById('d').shadowRoot.querySelector('svg').getBoundingClientRect();
    return { x: r.left, y: r.top, w: r.width, h: r.height };
  });
  const s0 = await handleAt(page, '#d');
  const legs = [[0.12, null], [0.92, 0.3], [0.78, 0.9]];
  const offsets = [];
  let from = [s0.x, s0.y];
  for (const [fx, fy] of legs) {
    const to = [box.x + fx * box.w, fy == null ? s0.y + 0.1 * box.h : box.y + fy * box.h];
    for (let i = 1; i <= 12; i++) offsets.push([from[0] + ((to[0] - from[0]) * i) / 12 - s0.x, from[1] + ((to[1] - from[1]) * i) / 12 - s0.y]);
    from = to;
  }
  const trail = await dragAlong(page, 'd', offsets);
  const worst = Math.max(...trail);
  assert.ok(worst < 1.5, `handle–pointer distance (px) after each move: ${trail.map((d) => d.toFixed(2))}`);
  const f = await page.evaluate(() => document.getElementById('d').scenario.loads[0].force);
  assert.ok(Math.hypot(...f) > 2, `a large load at the end: ${f}`);
  // the head is inside the view
  const inside = await page.evaluate(() => {
    const e = document.getElementById('d');
    const r = e.shadowRoot.querySelector('svg').getBoundingClientRect();
    const k = e.shadowRoot.querySelector('.handle .knob').getBoundingClientRect();
    return k.left >= r.left && k.right <= r.right && k.top >= r.top && k.bottom <= r.bottom;
  });
  assert.ok(inside, 'the handle stays inside the view');
  await page.screenshot({ path: path.join(artifacts, 'embed-docs-drag.png') });

  // past the view's edge: the handle stops at the edge, the pointer goes on
  const edge = await dragAlong(page, 'd', [[-2000, 0]]);
  const kb = await page.evaluate(() => {
    const e = document.getElementById('d');
    const r = e.shadowRoot.querySelector('svg').getBoundingClientRect();
    const k = e.shadowRoot.querySelector('.handle .knob').getBoundingClientRect();
    return [k.left - r.left, r.right - k.right];
  });
  assert.ok(edge[0] > 100 && kb[0] >= -1 && kb[0] < 20, `clamped at the left edge: ${kb}`);

  // keyboard steps as before: 1 % of the view width (Shift: 5 %) per press, in force units
  const before = await page.evaluate(() => document.getElementById('d').scenario.loads[0].force);
  await page.locator('#d .handle').first().focus();
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Shift+ArrowRight');
  await settledEl(page, 'd');
  const after = await page.evaluate(() => {
    const e = document.getElementById('d');
    return { f: e.scenario.loads[0].force, step: (0.01 * (e._world.x1 - e._world.x0)) / e._forceScale() };
  });
  assert.ok(Math.abs(after.f[1] - before[1] - after.step) < 1e-5, `ArrowUp: ${before} -> ${after.f}`);
  assert.ok(Math.abs(after.f[0] - before[0] - 5 * after.step) < 1e-5, `Shift+ArrowRight: ${before} -> ${after.f}`);
  await page.close();
});

test('narrow column: no sideways page scroll, the readout scrolls inside, margins between views', async () => {
  const page = await blank({ viewport: { width: 420, height: 800 } });
  await page.evaluate(() => {
    document.body.style.margin = '0';
    const col = document.createElement('div');
    col.style.cssText = 'width: 400px; padding: 0 10px; box-sizing: border-box';
    col.innerHTML = '<flexlab-view id="n1" preset="finger-closing" models="exact scm prb fem" width="480" height="320"></flexlab-view>'
      + '<flexlab-view id="n2" preset="vertical-load" models="exact scm-8 cc fem-32" width="480" height="300"></flexlab-view>';
    document.body.append(col);
  });
  await settledEl(page, 'n1');
  await settledEl(page, 'n2');
  const m = await page.evaluate(() => {
    const [a, b] = ['n1', 'n2'].map((k) => document.getElementById(k));
    const ra = a.getBoundingClientRect(), rb = b.getBoundingClientRect();
    const ro = a.shadowRoot.querySelector('.readout');
    return {
      pageScrollX: document.documentElement.scrollWidth - document.documentElement.clientWidth,
      widths: [ra.width, rb.width], gap: rb.top - ra.bottom,
      readout: { scroll: ro.scrollWidth, client: ro.clientWidth, tabIndex: ro.tabIndex, role: ro.getAttribute('role') },
    };
  });
  assert.equal(m.pageScrollX, 0, 'the page does not scroll sideways');
  assert.ok(m.widths.every((w) => w <= 380.5), `views fit the 380 px column: ${m.widths}`);
  assert.ok(m.gap >= 12, `a margin between adjacent views: ${m.gap}px`);
  assert.ok(m.readout.scroll > m.readout.client, `the readout is wider than the column: ${JSON.stringify(m.readout)}`);
  assert.equal(m.readout.tabIndex, 0, 'the scrolling readout is keyboard-focusable');
  assert.equal(m.readout.role, 'group');
  await page.screenshot({ path: path.join(artifacts, 'embed-docs-narrow.png'), fullPage: true });
  await page.close();
});

/** Background, text, knob, clamp and exact-model colours of a view. */
const colours = (page, id) => page.evaluate((k) => {
  const e = document.getElementById(k);
  const q = (s) => e.shadowRoot.querySelector(s);
  return {
    bg: getComputedStyle(e).backgroundColor,
    fg: getComputedStyle(e).color,
    knob: getComputedStyle(q('.handle .knob')).fill,
    clamp: getComputedStyle(q('.clamp')).fill,
    exact: getComputedStyle(q('path.shape[data-model="exact"]')).stroke,
  };
}, id);
const lum = (css) => {
  const [r, g, b] = css.match(/[\d.]+/g).slice(0, 3).map(Number).map((v) => { const c = v / 255; return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; });
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
};

test('dark mode follows prefers-color-scheme and the theme attribute; --flexlab-* set every colour', async () => {
  const page = await blank({ colorScheme: 'dark' });
  await page.evaluate(() => {
    document.body.innerHTML = '<flexlab-view id="dk" preset="vertical-load" models="exact scm"></flexlab-view>'
      + '<flexlab-view id="lt" theme="light" preset="vertical-load" models="exact scm"></flexlab-view>'
      + '<flexlab-view id="cs" preset="vertical-load" models="exact" style="--flexlab-bg: rgb(1, 2, 3); --flexlab-fg: rgb(4, 5, 6); --flexlab-knob: rgb(7, 8, 9); --flexlab-clamp: rgb(10, 11, 12); --flexlab-exact: rgb(13, 14, 15)"></flexlab-view>';
  });
  for (const id of ['dk', 'lt', 'cs']) await settledEl(page, id);
  const dk = await colours(page, 'dk'), lt = await colours(page, 'lt'), cs = await colours(page, 'cs');
  assert.ok(lum(dk.bg) < 0.05 && lum(dk.fg) > 0.6, `dark system: ${JSON.stringify(dk)}`);
  assert.ok(lum(dk.knob) < 0.05 && lum(dk.clamp) < 0.1, `dark knob and clamp: ${JSON.stringify(dk)}`);
  assert.ok(lum(lt.bg) > 0.9 && lum(lt.fg) < 0.05, `theme="light" on a dark system: ${JSON.stringify(lt)}`);
  assert.ok(lum(dk.exact) > lum(lt.exact) + 0.1, `the model colours lighten on dark: ${dk.exact} vs ${lt.exact}`);
  assert.deepEqual(cs, { bg: 'rgb(1, 2, 3)', fg: 'rgb(4, 5, 6)', knob: 'rgb(7, 8, 9)', clamp: 'rgb(10, 11, 12)', exact: 'rgb(13, 14, 15)' });
  // the host's own dark class, through --flexlab-color-scheme
  await page.evaluate(() => document.getElementById('lt').removeAttribute('theme'));
  await page.addStyleTag({ content: '.light-site flexlab-view { --flexlab-color-scheme: light; }' });
  await page.evaluate(() => document.body.classList.add('light-site'));
  const hostLight = await colours(page, 'dk');
  assert.ok(lum(hostLight.bg) > 0.9, `--flexlab-color-scheme: light wins over the system: ${hostLight.bg}`);
  await page.evaluate(() => { document.body.classList.remove('light-site'); document.getElementById('lt').setAttribute('theme', 'dark'); });
  const forced = await colours(page, 'lt');
  assert.ok(lum(forced.bg) < 0.05, `theme="dark": ${forced.bg}`);
  await page.screenshot({ path: path.join(artifacts, 'embed-docs-dark.png'), fullPage: true });
  await page.close();
});

test('embed-frame.html: configured by the URL, posts results to the parent, takes a scenario', async () => {
  const page = await blank({ load: false });
  await page.evaluate((url) => {
    window.__msgs = [];
    window.addEventListener('message', (ev) => { if (ev.data?.source === 'flexlab') window.__msgs.push(ev.data); });
    const f = document.createElement('iframe');
    f.id = 'f';
    f.title = 'Flexlab view';
    f.width = '640';
    f.height = '360';
    f.src = `${url}embed-frame.html?preset=pure-moment&models=exact+cc&frame=one`;
    document.body.append(f);
  }, h.url);
  await page.waitForFunction(() => window.__msgs.some((m) => m.type === 'solve' && m.results.exact && m.results.cc), null, { timeout: 20000 });
  const first = await page.evaluate(() => window.__msgs.find((m) => m.type === 'solve' && m.results.exact));
  assert.equal(first.frame, 'one');
  assert.deepEqual(Object.keys(first.results), ['exact', 'cc']);
  assert.ok(Math.abs(first.results.exact.tip.angle - Math.PI / 2) < 1e-6);
  assert.equal(first.results.exact.segments[0].shape, undefined, 'no shape arrays in the message');
  await page.evaluate((arc) => {
    window.__msgs = [];
    document.getElementById('f').contentWindow.postMessage({ source: 'flexlab', type: 'set', scenario: arc }, '*');
  }, ARC);
  await page.waitForFunction(() => window.__msgs.some((m) => m.type === 'solve' && Math.abs(m.results.exact.tip.angle - 1) < 1e-6), null, { timeout: 20000 });
  await page.evaluate(() => document.getElementById('f').contentWindow.postMessage({ source: 'flexlab', type: 'set', scenario: '{"segments": 3}' }, '*'));
  await page.waitForFunction(() => window.__msgs.some((m) => m.type === 'error'), null, { timeout: 10000 });
  const err = await page.evaluate(() => window.__msgs.find((m) => m.type === 'error').message);
  assert.match(err, /^scenario: segments: must be an array/);
  await page.close();
});

test('make embed-dist: exactly the files a page needs; two views work from them under a sub-path', async () => {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'flexlab-dist-'));
  const dist = path.join(tmp, 'docs', 'flexlab');
  execFileSync(process.execPath, [path.join(repo, 'scripts', 'embed-dist.mjs'), dist], { stdio: ['ignore', 'ignore', 'inherit'] });
  const list = [];
  const walk = (d, pre = '') => { for (const e of fs.readdirSync(d, { withFileTypes: true })) e.isDirectory() ? walk(path.join(d, e.name), `${pre}${e.name}/`) : list.push(pre + e.name); };
  walk(dist);
  assert.ok(list.includes('flexlab-view.js') && list.includes('embed-frame.html') && list.includes('track.js'));
  assert.ok(list.includes('pkg/flexlab.js') && list.includes('pkg/flexlab_bg.wasm'));
  const stray = list.filter((f) => /(^|\/)(\.gitignore|README\.md|package\.json|.*\.d\.ts)$/.test(f) || f.endsWith('.html') && f !== 'embed-frame.html');
  assert.deepEqual(stray, [], 'no README, package.json, .gitignore, .d.ts or pages');
  fs.writeFileSync(path.join(tmp, 'docs', 'page.html'), '<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>t</title><script type="module" src="/docs/flexlab/flexlab-view.js"></script></head><body><main>'
    + '<flexlab-view id="a" preset="vertical-load"></flexlab-view><flexlab-view id="b" preset="finger-closing" models="exact prb"></flexlab-view></main></body></html>');
  const server = await startServer(tmp);
  const got = [];
  try {
    const { page } = await h.newPage({}, problems);
    page.on('request', (r) => got.push(new URL(r.url()).pathname));
    await page.goto(`${server.url}docs/page.html`);
    await settledEl(page, 'a');
    await settledEl(page, 'b');
    assert.equal(await message(page, 'a'), null);
    assert.equal(await message(page, 'b'), null);
    const used = new Set(got.filter((p) => p.startsWith('/docs/flexlab/')).map((p) => p.slice('/docs/flexlab/'.length)));
    // every file but the iframe page is fetched by a page with elements: nothing is extra
    const unused = list.filter((f) => f !== 'embed-frame.html' && !used.has(f));
    assert.deepEqual(unused, [], `files of embed-dist that the page never loaded: ${unused}`);
    await page.close();
  } finally {
    await server.close();
    fs.rmSync(tmp, { recursive: true, force: true });
  }
});

test('no console errors or failed requests', () => {
  assert.deepEqual(problems, []);
});
