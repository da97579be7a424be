// Browser test: theme="auto" follows the host page's look (issue 30), not only the system
// setting: a light-only page (no dark styles, as Sphinx alabaster) under a dark system setting
// gives a light element; a page whose body turns dark by its own switch (furo body[data-theme],
// JupyterLab body[data-jp-theme-light], Docusaurus/VitePress on <html>) gives a dark one, and
// back; a page with color-scheme "light dark" and no background follows the system.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser } from './harness.mjs';

let h;
const HEAD = '<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>theme</title><script type="module" src="flexlab-view.js"></script>';
const BODY = '<body><flexlab-view id="v" preset="vertical-load" models="exact" height="200"></flexlab-view></body></html>';

before(async () => { h = await openBrowser(); });
after(async () => { await h?.close(); });

/** Open `html` at /theme-test.html with the system setting `colorScheme`. */
async function open(html, colorScheme) {
  const { page: p, problems } = await h.newPage({ viewport: { width: 600, height: 400 }, colorScheme });
  await p.route(`${h.url}theme-test.html`, (r) => r.fulfill({ contentType: 'text/html', body: html }));
  await p.goto(`${h.url}theme-test.html`);
  await p.waitForFunction(() => document.getElementById('v').result, null, { timeout: 20000 });
  return { p, problems };
}

/** The element's background luminance, after the theme settled (two frames). */
const lum = (p) => p.evaluate(async () => {
  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  const v = (getComputedStyle(document.getElementById('v')).backgroundColor.match(/[\d.]+/g) ?? []).map(Number);
  return (0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2]) / 255;
});

test('a light-only host under a dark system setting: light', async () => {
  const { p, problems } = await open(`${HEAD}<style>body { background: #fff; color: #222 }</style></head>${BODY}`, 'dark');
  assert.ok(await lum(p) > 0.8, 'light element on a white page');
  assert.deepEqual(problems, []);
  await p.context().close();
});

test('a page that paints no background and declares no dark scheme: light, whatever the system', async () => {
  const { p } = await open(`${HEAD}</head>${BODY}`, 'dark');
  assert.ok(await lum(p) > 0.8);
  await p.context().close();
});

test("the host's own switch on body or html (furo, JupyterLab, Docusaurus): followed both ways", async () => {
  const css = `<style>body { background: #fff } body[data-theme="dark"] { background: #131416 }
    html[data-theme="dark"] body { background: #1b1b1d } body[data-jp-theme-light="false"] { background: #111 }</style>`;
  const { p } = await open(`${HEAD}${css}</head>${BODY}`, 'light');
  assert.ok(await lum(p) > 0.8);
  for (const [el, attr, val] of [['body', 'data-theme', 'dark'], ['html', 'data-theme', 'dark'], ['body', 'data-jp-theme-light', 'false']]) {
    await p.evaluate(([e, a, v]) => document.querySelector(e).setAttribute(a, v), [el, attr, val]);
    assert.ok(await lum(p) < 0.2, `dark after ${el}[${attr}=${val}]`);
    await p.evaluate(([e, a]) => document.querySelector(e).removeAttribute(a), [el, attr]);
    assert.ok(await lum(p) > 0.8, `light again without ${el}[${attr}]`);
  }
  await p.context().close();
});

test('color-scheme "light dark" and no background: the system setting', async () => {
  const { p } = await open(`${HEAD}<style>:root { color-scheme: light dark }</style></head>${BODY}`, 'dark');
  assert.ok(await lum(p) < 0.2);
  await p.context().close();
});

test('theme="light" and --flexlab-color-scheme win over the host', async () => {
  const { p } = await open(`${HEAD}<style>body { background: #000 }</style></head>${BODY}`, 'dark');
  assert.ok(await lum(p) < 0.2);
  await p.evaluate(() => document.getElementById('v').setAttribute('theme', 'light'));
  assert.ok(await lum(p) > 0.8);
  await p.evaluate(() => { const v = document.getElementById('v'); v.removeAttribute('theme'); v.style.setProperty('--flexlab-color-scheme', 'light'); });
  assert.ok(await lum(p) > 0.8);
  await p.context().close();
});
