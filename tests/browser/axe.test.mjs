// Accessibility: axe-core (npm, a test dependency) run in Chromium over every page — the main
// page, analysis, rig, the embedding page with its <flexlab-view> elements, the iframe page —
// in the light and the dark theme, and over the element's shadow DOM (axe descends into open
// shadow roots). Every rule axe runs by default (WCAG 2 A/AA and best practices); no violations.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { openBrowser } from './harness.mjs';

const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');
let h;

before(async () => {
  h = await openBrowser();
});

after(async () => {
  await h?.close();
});

/** Wait for a page's own "ready" and, where there are <flexlab-view>s, for their first results. */
async function pageReady(page) {
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await page.waitForFunction(() => [...document.querySelectorAll('flexlab-view')].every((e) => e.result && !e._busy && !e._pending), null, { timeout: 30000 });
  // fonts loaded and every finite CSS transition/animation finished (contrast is measured on
  // the final colours), then two frames
  await page.evaluate(async () => {
    await document.fonts.ready;
    await Promise.all(document.getAnimations().filter((a) => a.effect?.getComputedTiming().endTime !== Infinity).map((a) => a.finished.catch(() => {})));
    for (const e of document.querySelectorAll('flexlab-view')) {
      const root = e.shadowRoot;
      if (root) await Promise.all(root.getAnimations().filter((a) => a.effect?.getComputedTiming().endTime !== Infinity).map((a) => a.finished.catch(() => {})));
    }
  });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** axe's violations on the page: [{id, impact, help, nodes: [target…]}]. */
async function violations(page) {
  await page.addScriptTag({ path: AXE });
  const r = await page.evaluate(async () => {
    // @ts-ignore axe is the global of axe.min.js
    const res = await window.axe.run(document, { resultTypes: ['violations'] });
    return res.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.map((n) => `${JSON.stringify(n.target)} ${n.failureSummary?.split('\n')[1] ?? ''}`.trim()) }));
  });
  return r;
}

const PAGES = ['index.html', 'analysis.html', 'rig.html', 'mechanisms.html', 'embed.html', 'embed-frame.html?preset=finger-closing&models=exact+scm+prb'];

for (const scheme of ['light', 'dark']) {
  for (const p of PAGES) {
    test(`axe: ${p} (${scheme})`, async () => {
      const { page, problems } = await h.newPage({ viewport: { width: 1280, height: 900 }, colorScheme: scheme });
      await page.goto(`${h.url}${p}`);
      await pageReady(page);
      const v = await violations(page);
      assert.deepEqual(v, [], `${p} (${scheme}): ${JSON.stringify(v, null, 1)}`);
      assert.deepEqual(problems, []);
      await page.close();
    });
  }
}

test('axe: a phone-width embedding page (readouts scrolling inside narrow elements)', async () => {
  const { page } = await h.newPage({ viewport: { width: 390, height: 844 } });
  await page.goto(`${h.url}embed.html`);
  await pageReady(page);
  const v = await violations(page);
  assert.deepEqual(v, [], JSON.stringify(v, null, 1));
  await page.close();
});
