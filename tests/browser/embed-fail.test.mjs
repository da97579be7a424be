// Browser test: <flexlab-view> is never a silent blank (issue 30). Its children (fallback
// content) show until it upgrades and are hidden after; a missing wasm, a missing module and a
// module path answered with an HTML page (JupyterLab's /lab/tree/ for a relative src) each show
// a message in the element's box naming the URL tried, and fire "flexlab-error" with that url;
// where flexlab-view.js itself is missing the fallback content stays visible.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { openBrowser, artifacts } from './harness.mjs';

let h;
const page = (extra = '') => `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>fail</title>
<script>window.errors = []; addEventListener('flexlab-error', (e) => window.errors.push(e.detail), true);</script>
<script type="module" src="flexlab-view.js" onerror="window.entryFailed = true"></script>${extra}</head>
<body style="margin:0"><flexlab-view id="v" preset="vertical-load" style="width:600px" height="300"><p id="fb">Loading the Flexlab view… (needs JavaScript)</p></flexlab-view></body></html>`;

before(async () => {
  h = await openBrowser();
});

after(async () => {
  await h?.close();
});

/** A page at /fail-test.html with `routes` ({path suffix: (route) => …}) in place; its problems. */
async function open(routes) {
  const problems = [];
  const { page: p } = await h.newPage({ viewport: { width: 700, height: 500 } }, problems);
  await p.route(`${h.url}fail-test.html`, (r) => r.fulfill({ contentType: 'text/html', body: page() }));
  for (const [suffix, fn] of Object.entries(routes)) await p.route((u) => u.pathname.endsWith(suffix), fn);
  await p.goto(`${h.url}fail-test.html`);
  return { p, problems };
}

/** The element's visible message (shadow DOM), waited for. */
async function message(p) {
  await p.waitForFunction(() => {
    const m = document.getElementById('v').shadowRoot?.querySelector('.msg');
    return m && !m.hidden && m.textContent;
  }, null, { timeout: 20000 });
  return p.evaluate(() => {
    const e = document.getElementById('v');
    const m = e.shadowRoot.querySelector('.msg');
    const b = m.getBoundingClientRect();
    return { text: m.textContent, visible: b.width > 50 && b.height > 10, errors: window.errors, box: e.getBoundingClientRect().height };
  });
}

const notFound = (r) => r.fulfill({ status: 404, contentType: 'text/plain', body: 'not found' });

test('fallback content shows until the upgrade and is hidden after', async () => {
  const { p, problems } = await open({});
  await p.waitForFunction(() => document.getElementById('v').result, null, { timeout: 20000 });
  const fb = await p.evaluate(() => document.getElementById('fb').getBoundingClientRect().height);
  assert.equal(fb, 0, 'the fallback is not rendered once the element is up');
  assert.deepEqual(problems, []);
  await p.context().close();
});

test('a missing wasm: the message names the wasm URL and its 404, and flexlab-error carries it', async () => {
  const { p, problems } = await open({ 'pkg/flexlab_bg.wasm': notFound });
  const m = await message(p);
  await p.screenshot({ path: path.join(artifacts, 'embed-fail-wasm.png') });
  assert.match(m.text, /Flexlab could not load its solver: http:\/\/[^ ]+\/pkg\/flexlab_bg\.wasm answered 404/);
  assert.ok(m.visible && m.box > 100, `visible in the element's box: ${JSON.stringify(m)}`);
  assert.ok(m.errors.some((d) => /flexlab_bg\.wasm$/.test(d.url ?? '')), JSON.stringify(m.errors));
  assert.ok(!problems.some((x) => x.startsWith('pageerror')), problems.join('\n'));
  await p.context().close();
});

test('a missing module (models.js): the message names it and its 404', async () => {
  const { p, problems } = await open({ '/models.js': notFound });
  const m = await message(p);
  await p.screenshot({ path: path.join(artifacts, 'embed-fail-module.png') });
  assert.match(m.text, /could not load the element's modules: http:\/\/[^ ]+\/models\.js answered 404/);
  assert.ok(m.visible, JSON.stringify(m));
  assert.ok(m.errors.some((d) => /\/models\.js$/.test(d.url ?? '')), JSON.stringify(m.errors));
  // the fallback content stays below the message
  assert.ok(await p.evaluate(() => document.getElementById('fb').getBoundingClientRect().height) > 0);
  assert.ok(!problems.some((x) => x.startsWith('pageerror')), problems.join('\n'));
  await p.context().close();
});

test('a module answered with an HTML page (JupyterLab /lab/tree/): the message says so', async () => {
  const html = (r) => r.fulfill({ status: 200, contentType: 'text/html', body: '<!doctype html><title>JupyterLab</title>' });
  const { p } = await open({ '/solver.js': html });
  const m = await message(p);
  assert.match(m.text, /\/solver\.js came back as text\/html, not a JavaScript module/);
  await p.context().close();
});

test('flexlab-view.js itself missing: the fallback content stays visible', async () => {
  const { p } = await open({ '/flexlab-view.js': notFound });
  await p.waitForFunction(() => window.entryFailed === true); // the script's own error event
  const fb = await p.evaluate(() => ({ h: document.getElementById('fb').getBoundingClientRect().height, defined: !!customElements.get('flexlab-view') }));
  assert.equal(fb.defined, false);
  assert.ok(fb.h > 10, 'the fallback paragraph is shown');
  await p.context().close();
});
