// Shared scaffolding of the browser suites: the static server for www/, Debian chromium through
// playwright-core (no browser download), console / page-error capture, "settled" waits and
// screenshots into artifacts/browser/.
//
//   import { openBrowser } from './harness.mjs';
//   const h = await openBrowser();                 // server + chromium
//   const { page, problems } = await h.newPage({ viewport: { width: 1280, height: 900 } });
//   await page.goto(h.url);  await ready(page);  ...  await h.close();
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from './server.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
export const repo = path.resolve(here, '..', '..');
export const www = path.join(repo, 'www');
export const artifacts = path.join(repo, 'artifacts', 'browser');
export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
export const LAUNCH_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
];
// The models the pages draw, in their order: www/models.js (the one list).
export const MODEL_DEFS = (await import('../../www/models.js')).MODELS;
export const MODELS = MODEL_DEFS.map((m) => m.id);

/** Record console errors, uncaught page errors, failed requests and HTTP errors into `problems`. */
export function watch(page, problems = []) {
  page.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(`console.error: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
  page.on('requestfailed', (req) => {
    // a download link's blob URL or an aborted navigation is not a problem of the page
    if (req.url().startsWith('blob:') || req.failure()?.errorText === 'net::ERR_ABORTED') return;
    problems.push(`request failed: ${req.url()} ${req.failure()?.errorText}`);
  });
  page.on('response', (res) => {
    if (res.status() >= 400) problems.push(`HTTP ${res.status()}: ${res.url()}`);
  });
  return problems;
}

/** Start the server and chromium. Returns { url, browser, newPage(options), close() }. */
export async function openBrowser() {
  assert.ok(
    fs.existsSync(path.join(www, 'pkg', 'flexlab.js')) && fs.existsSync(path.join(www, 'pkg', 'flexlab_bg.wasm')),
    'www/pkg/flexlab.js and flexlab_bg.wasm must exist: run `make build` first',
  );
  assert.ok(fs.existsSync(CHROMIUM), `chromium not found at ${CHROMIUM} (apt-get install -y chromium)`);
  fs.mkdirSync(artifacts, { recursive: true });
  const server = await startServer(www);
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  return {
    url: server.url,
    browser,
    /**
     * A new context + page with problem capture. options: Playwright context options;
     * problems: the array to record into (default a new one).
     */
    async newPage(options = {}, problems = []) {
      const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1, ...options });
      const page = await context.newPage();
      watch(page, problems);
      return { context, page, problems };
    },
    async close() {
      await browser.close();
      await server.close();
    },
  };
}

/** Wait for the main page's first picture. */
export async function ready(page, timeout = 20000) {
  await page.waitForSelector('body[data-ready="true"]', { timeout });
}

/**
 * The main page's responsiveness while its solver works: animation frames drawn while a solve
 * is in flight, awaited until `want` of them or until the solve ends ({frames, ended}). A
 * count, not a rate, so a loaded machine slows the test rather than failing it; a solve that
 * blocked the main thread would end with no frame drawn while it ran.
 */
export const framesWhileSolving = (page, want = 10) =>
  page.evaluate(async (w) => {
    const busy = () => /** @type {any} */ (window).flexlabDebug.state.inFlight;
    let frames = 0;
    let last = performance.now();
    let longest = 0;
    while (frames < w && busy()) {
      await new Promise((r) => requestAnimationFrame(r));
      const now = performance.now();
      longest = Math.max(longest, now - last);
      last = now;
      if (busy()) frames++;
    }
    return { frames, ended: !busy(), longest: Math.round(longest) };
  }, want);

/**
 * framesWhileSolving's verdict: `want` frames drawn in flight, or the solve ended after a few,
 * or it ended within the first frames with no frame held back (`longest` ms between frames):
 * a solve that blocked the main thread holds the next frame for as long as it runs.
 */
export const responsive = ({ frames, ended, longest }, want = 10) =>
  frames >= want || (ended && (frames >= 2 || longest < 250));

/** Next two animation frames (whatever was just computed is drawn). */
export const frames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

/** mechanisms.html: wait until the page has solved its current drag (every readout row fresh or
 * an error) and drawn it. */
export async function mechanismsSolved(page, timeout = 30000) {
  await page.waitForFunction(() => {
    const m = /** @type {any} */ (window).flexlabMechanisms;
    const rows = [...document.querySelectorAll('#tbody tr')];
    return m?.solved && rows.length > 0 && rows.every((r) => r.dataset.stale === 'false' || r.dataset.error === 'true');
  }, null, { timeout });
  await frames(page);
}

/** Wait until the main page has no pending solve, JSON check, drag tracking or drag; then one more frame. */
export async function settled(page, timeout = 15000) {
  await page.waitForFunction(
    () => {
      const s = window.flexlabDebug?.state;
      // (the JSON editor's strict-input check, a solver round trip before it applies)
      const checking = document.getElementById('json-status')?.textContent === 'checking…';
      return s && !s.dirty && !s.track && !s.drag && !s.inFlight && !checking;
    },
    null,
    { timeout },
  );
  await frames(page);
}

/** Also wait for the load-sweep plots to be up to date with the picture. */
export async function sweepSettled(page, timeout = 20000) {
  await settled(page, timeout);
  await page.waitForFunction(() => window.flexlabDebug?.sweepIdle?.() !== false, null, { timeout });
  await frames(page);
}

/** Full-page screenshot into artifacts/browser/<name>.png; returns the path. */
export async function screenshot(page, name, options = {}) {
  const file = path.join(artifacts, `${name}.png`);
  await page.screenshot({ path: file, fullPage: true, ...options });
  return file;
}

/** Numbers in a text (unicode minus understood). */
export function numbersIn(s) {
  return (String(s).replace(/−/g, '-').match(/-?\d+(\.\d+)?(e-?\d+)?/g) ?? []).map(Number);
}

/** Centre of an element's bounding box. */
export async function centre(page, selector) {
  const box = await page.locator(selector).boundingBox();
  assert.ok(box, `${selector} has a bounding box`);
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** A mouse drag from `from` to `to` in `steps` moves. */
export async function drag(page, from, to, steps = 20) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
  await page.mouse.up();
}
