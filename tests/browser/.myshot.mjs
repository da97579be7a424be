import path from 'node:path';
import { chromium } from 'playwright-core';
import { startServer } from './server.mjs';
import { CHROMIUM, LAUNCH_ARGS, www } from './harness.mjs';
const out = process.argv[2] ?? '/tmp/shots';
const tag = process.argv[3] ?? 'x';
const query = process.argv[4] ?? '';
const server = await startServer(www);
const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
for (const [w, h] of [[1280, 800], [390, 844]]) {
  const ctx = await browser.newContext({ viewport: { width: w, height: h }, deviceScaleFactor: 1 });
  const page = await ctx.newPage();
  await page.goto(`${server.url}index.html${query}`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await page.waitForFunction(() => window.flexlabDebug?.sweepIdle?.() !== false);
  await page.waitForTimeout(500);
  await page.screenshot({ path: path.join(out, `${tag}-${w}-fold.png`) });
  await page.screenshot({ path: path.join(out, `${tag}-${w}-full.png`), fullPage: true });
  await ctx.close();
}
await browser.close(); await server.close();
