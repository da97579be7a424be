// Screenshots of the pages for a visual before/after comparison (not a test):
//   node screens.mjs [www-dir] [out-dir]
// index, rig, analysis and embed at 1280×800 and 390×844, light and dark (emulated
// prefers-color-scheme), full page, into out-dir (default artifacts/browser/screens).
import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { startServer } from './server.mjs';
import { CHROMIUM, LAUNCH_ARGS, www as defaultWww, artifacts } from './harness.mjs';

const root = path.resolve(process.argv[2] ?? defaultWww);
const out = path.resolve(process.argv[3] ?? path.join(artifacts, 'screens'));
fs.mkdirSync(out, { recursive: true });
const PAGES = ['index', 'rig', 'analysis', 'embed'];
const SIZES = [[1280, 800], [390, 844]];

const server = await startServer(root);
const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
try {
  for (const scheme of ['light', 'dark']) {
    for (const [width, height] of SIZES) {
      const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1, colorScheme: scheme });
      for (const name of PAGES) {
        const page = await context.newPage();
        await page.goto(`${server.url}${name}.html`);
        await page.waitForSelector('body[data-ready]', { timeout: 30000 }).catch(() => {});
        await page.waitForLoadState('networkidle').catch(() => {});
        await page.waitForTimeout(name === 'index' ? 2500 : 1500);
        await page.screenshot({ path: path.join(out, `${name}-${width}-${scheme}.png`), fullPage: true, animations: 'disabled' });
        await page.close();
      }
      await context.close();
    }
  }
} finally {
  await browser.close();
  await server.close();
}
console.log(`screenshots in ${out}`);
