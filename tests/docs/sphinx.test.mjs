// The README's Sphinx recipe (tests/docs/sphinx/): the element files in _static/flexlab/,
// html_js_files with type "module", elements in `.. raw:: html`; built with Sphinx 9 and furo
// from PyPI (venv target/docs-venv, tests/docs/setup.sh), served under /docs/: the view
// renders, a drag toward the base keeps the handle under the pointer, the second page (reached
// by its link) renders, furo's dark switch (body[data-theme="dark"]) turns the views dark and
// back, and the light-only alabaster theme stays light under a dark system setting.
// Screenshots: artifacts/docs/sphinx-*.png.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { repo, prepare, serveUnderDocs, browser, viewsSettled, views, luminance, dragFollows, cleanup, artifacts } from './site.mjs';

const SPHINX = process.env.FLEXLAB_SPHINX ?? path.join(repo, 'target', 'docs-venv', 'bin', 'sphinx-build');
let dir, site, h, page;
const problems = [];

before(async () => {
  dir = prepare('sphinx', '_static/flexlab');
  const t0 = Date.now();
  const build = (out, ...extra) => execFileSync(SPHINX, ['-b', 'html', '-q', '-W', ...extra, dir, path.join(dir, '_build', out)], { cwd: dir, stdio: ['ignore', 'ignore', 'inherit'] });
  build('furo');
  build('alabaster', '-D', 'html_theme=alabaster');
  console.log(`sphinx-build (furo, alabaster): ${Date.now() - t0} ms`);
  site = await serveUnderDocs(path.join(dir, '_build'));
  h = await browser();
  ({ page } = await h.newPage({ viewport: { width: 1280, height: 900 } }, problems));
});

after(async () => {
  await h?.close();
  await site?.server.close();
  cleanup(dir, site?.root);
});

test('furo: the view renders under /docs/ and a drag toward the base keeps the handle under the pointer', async () => {
  await page.goto(`${site.url}furo/index.html`);
  await viewsSettled(page, 1);
  const v = await views(page);
  assert.equal(v[0].message, null, v[0].message);
  assert.ok(v[0].shapes >= 3);
  await page.locator('#tip').scrollIntoViewIfNeeded();
  const { worst, trail } = await dragFollows(page, 'tip', -200, 40, 10);
  assert.ok(worst < 2, `handle–pointer distance ≤ 2 px at every step: ${trail}`);
  await page.screenshot({ path: path.join(artifacts, 'sphinx-furo.png'), fullPage: true });
});

test('furo: the second page by its link', async () => {
  await page.getByRole('link', { name: 'A finger' }).first().click();
  await page.waitForURL(/finger\.html$/);
  await viewsSettled(page, 1);
  assert.equal((await views(page))[0].message, null);
});

test("furo's own dark switch is followed, both ways", async () => {
  await page.evaluate(() => { document.body.dataset.theme = 'dark'; });
  await page.waitForFunction(() => getComputedStyle(document.querySelector('flexlab-view')).colorScheme === 'dark');
  assert.ok(luminance((await views(page))[0].background) < 0.05);
  await page.screenshot({ path: path.join(artifacts, 'sphinx-furo-dark.png'), fullPage: true });
  await page.evaluate(() => { document.body.dataset.theme = 'light'; });
  await page.waitForFunction(() => getComputedStyle(document.querySelector('flexlab-view')).colorScheme === 'light');
  assert.ok(luminance((await views(page))[0].background) > 0.8);
});

test('alabaster (light only) under a dark system setting: light', async () => {
  const { page: p2 } = await h.newPage({ viewport: { width: 1280, height: 900 }, colorScheme: 'dark' }, problems);
  await p2.goto(`${site.url}alabaster/index.html`);
  await viewsSettled(p2, 1);
  const v = await views(p2);
  assert.equal(v[0].message, null);
  assert.ok(luminance(v[0].background) > 0.8, `light: ${v[0].background}`);
  await p2.screenshot({ path: path.join(artifacts, 'sphinx-alabaster-dark-system.png'), fullPage: true });
  await p2.close();
});

test('no console errors or failed requests', () => {
  assert.deepEqual(problems, []);
});
