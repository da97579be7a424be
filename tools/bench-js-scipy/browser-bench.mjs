// Headless Chromium benchmarks (Debian chromium through playwright-core, from
// tests/browser/node_modules; installed there with `npm ci` if missing). Three parts, each
// failing soft (its JSON entry is then {error}):
//
//  solve    the cases of tools/bench-js-scipy/cases.mjs in tools/bench-js-scipy/solve-page.html (main thread, cross-origin
//           isolated so performance.now() ticks at 5 µs), as in Node and natively;
//  startup  www/index.html loaded STARTUP_RUNS times, each in a fresh context (empty cache):
//           the time from navigation start to the end of the first frame that draws the
//           exact shape (the rAF callback after the first good solve, plus the browser's
//           style/layout/paint of that frame: a MessageChannel task posted from the rAF
//           callback runs after it), and the bytes served for that load (every response body,
//           the worker's wasm included);
//  drag     the finger preset (all five models, ellipses on), the distal pad's force handle
//           dragged along a closed loop, one pointer move per 16.7 ms for DRAG_FRAMES moves.
//           Measured from outside the page (an init script): the worker's solve time per
//           round (the sum of the per-job `ms` the worker reports, all models), the main
//           thread's handling of the result (result message listener start to the end of its
//           promise chain: a second listener registered after the page's runs after the
//           chain's microtasks), the next animation frame's callback plus rendering (draw),
//           and the interval between animation frames (dropped = longer than 1.5 × 16.7 ms).
//           Served cross-origin isolated (COOP/COEP), so the worker's timers tick at 5 µs.
//
// The page marks the frame that draws its first exact shape (performance.mark
// 'flexlab:first-shape'); the startup part uses it. The drag part also keeps the page's own
// per-round log (flexlabDebug.stats.log: per-model solve ms, handling ms, draw JS ms) as
// `pageLog` in the JSON.
//
// DRAG_TRACE=1 also records a Chrome trace of the drag (it slows the page a little: its wall
// times are then not comparable with untraced runs) and adds `drag.trace`: per page frame the
// main thread's CPU time (trace `tdur`, not wall time, so other processes on the machine
// matter less) by phase — script (rAF callbacks), style, layout, paint (pre-paint + paint),
// composite (layerize + commit) — median / p90 / p99, and each thread's CPU per pointer move
// (result messages, raster, the display compositor, the workers). DRAG_TRACE_KEEP=FILE keeps the
// trace there, DRAG_TRACE_CATEGORIES adds trace categories (comma-separated, e.g.
// disabled-by-default-devtools.timeline.invalidationTracking: what invalidated style, layout and
// paint, with JS stacks); DRAG_PROFILE=FILE writes the page's JS CPU profile of the drag.
//
// Usage: node tools/bench-js-scipy/browser-bench.mjs [--json FILE]. Environment: BENCH_SECONDS (solve
// budget per case, default 0.5), CHROMIUM (default /usr/bin/chromium), DRAG_FRAMES (300),
// STARTUP_RUNS (5), BROWSER_PARTS (e.g. "drag,startup"; default all), PAGE_QUERY (appended to
// www/index.html, e.g. "?plots=0": the sweep plots off), DRAG_HEIGHT (viewport height of the
// drag, default 900; e.g. 2600 puts the plots and tables on screen too).
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { startServer } from '../../tests/browser/server.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '..', '..');
const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';
const LAUNCH_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
];
const budgetMs = 1000 * Number(process.env.BENCH_SECONDS ?? 0.5);
const DRAG_FRAMES = Number(process.env.DRAG_FRAMES ?? 300);
const STARTUP_RUNS = Number(process.env.STARTUP_RUNS ?? 5);
const jsonArg = process.argv.indexOf('--json');
const jsonOut = jsonArg >= 0 ? process.argv[jsonArg + 1] : null;
const FRAME_MS = 1000 / 60;

async function playwright() {
  const dir = path.join(root, 'tests', 'browser');
  const entry = path.join(dir, 'node_modules', 'playwright-core', 'index.mjs');
  if (!fs.existsSync(entry)) {
    console.log('browser bench: installing playwright-core (npm ci --prefix tests/browser)');
    execFileSync('npm', ['ci', '--prefix', dir, '--no-audit', '--no-fund'], {
      stdio: 'inherit',
      env: { ...process.env, PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD: '1' },
    });
  }
  return (await import(pathToFileURL(entry).href)).chromium;
}

// ---------------------------------------------------------------- page instrumentation

/** Runs in the page before its scripts (page.addInitScript). */
function instrument() {
  const B = (window.__bench = { rafs: [], handled: [], rounds: [], firstShape: null, recording: false });
  const raf = window.requestAnimationFrame.bind(window);
  const mc = new MessageChannel();
  let pending = [];
  mc.port1.onmessage = () => {
    const t = performance.now();
    for (const r of pending) r.paint = t;
    pending = [];
  };
  window.requestAnimationFrame = (cb) =>
    raf((ts) => {
      const start = performance.now();
      try {
        cb(ts);
      } finally {
        const rec = { ts, start, end: performance.now(), name: cb.name || "anonymous" };
        let track = B.recording;
        if (B.recording) B.rafs.push(rec);
        const marked = performance.getEntriesByName?.('flexlab:first-shape').length > 0;
        if (!B.firstShape && (marked || (window.flexlabDebug?.state?.firstPicture && document.querySelector('#shape-exact')?.getAttribute('d')))) {
          B.firstShape = rec;
          track = true;
        }
        if (track) {
          pending.push(rec);
          mc.port2.postMessage(0);
        }
      }
    });
  const W = window.Worker;
  if (!W) return;
  const add = W.prototype.addEventListener;
  const rem = W.prototype.removeEventListener;
  const wrapped = new WeakMap();
  let resultStart = 0;
  W.prototype.addEventListener = function (type, fn, opts) {
    if (type !== 'message' || typeof fn !== 'function') return add.call(this, type, fn, opts);
    const w = function (ev) {
      const t = performance.now();
      if (ev.data?.type === 'result') resultStart = t;
      return fn.call(this, ev);
    };
    wrapped.set(fn, w);
    add.call(this, type, w, opts);
    // the end marker runs after the page's listener and its promise chain (microtasks)
    if (!this.__benchEnd) {
      this.__benchEnd = (ev) => {
        if (ev.data?.type === 'result' && B.recording) B.handled.push({ start: resultStart, end: performance.now() });
      };
    }
    rem.call(this, 'message', this.__benchEnd);
    add.call(this, 'message', this.__benchEnd);
  };
  W.prototype.removeEventListener = function (type, fn, opts) {
    return rem.call(this, type, wrapped.get(fn) ?? fn, opts);
  };
}

/** After the page is ready: time every solve round through flexlabDebug.solver.run. */
function wrapSolver() {
  const B = window.__bench;
  const s = window.flexlabDebug.solver;
  const orig = s.run;
  s.run = function (jobs) {
    const t0 = performance.now();
    const p = orig.call(this, jobs);
    p.then(
      (out) => {
        if (!B.recording) return;
        B.rounds.push({
          t0,
          resolved: performance.now(),
          solveMs: out.reduce((a, o) => a + (o.ms || 0), 0),
          models: Object.fromEntries(out.map((o) => [o.id, o.ms])),
          ok: out.every((o) => o.ok),
        });
      },
      () => B.recording && B.rounds.push({ t0, failed: true }),
    );
    return p;
  };
  return !!s.inWorker;
}

// ---------------------------------------------------------------- helpers

const quantile = (xs, p) => {
  if (!xs.length) return null;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
};
const stats = (xs) => ({ n: xs.length, median: quantile(xs, 0.5), p99: quantile(xs, 0.99), max: xs.length ? Math.max(...xs) : null });
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const PAGE_QUERY = process.env.PAGE_QUERY ?? '';
async function newPage(browser, height = 900) {
  const context = await browser.newContext({ viewport: { width: 1280, height }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => m.type() === 'error' && problems.push(`console.error: ${m.text()}`));
  return { context, page, problems };
}

/**
 * A drag's Chrome trace -> CPU time (ms, `tdur`) per page frame by phase on the renderer's main
 * thread (inside each BeginMainFrame), and every thread's CPU per pointer move.
 */
function traceSummary(tr, moves, rounds) {
  const all = tr.traceEvents ?? tr;
  const names = {};
  for (const e of all) if (e.ph === 'M' && e.name === 'thread_name') names[`${e.pid}:${e.tid}`] = e.args.name;
  const thread = (e) => (names[`${e.pid}:${e.tid}`] ?? '?').replace(/\d+$/, '');
  const cpu = (e) => (e.tdur ?? e.dur ?? 0) / 1000;
  const main = all.filter((e) => e.ph === 'X' && thread(e) === 'CrRendererMain');
  const frames = main.filter((e) => e.name === 'ProxyMain::BeginMainFrame').sort((a, b) => a.ts - b.ts);
  const phases = {
    script: ['FireAnimationFrame'], style: ['UpdateLayoutTree'], layout: ['Layout'],
    paint: ['PrePaint', 'Paint'], composite: ['Layerize', 'Commit'],
  };
  // events of a phase inside a frame, sorted by start: a two-pointer walk per phase
  const per = frames.map((f) => ({ total: cpu(f) }));
  for (const [k, evNames] of Object.entries(phases)) {
    const evs = main.filter((e) => evNames.includes(e.name)).sort((a, b) => a.ts - b.ts);
    let j = 0;
    frames.forEach((f, i) => {
      let t = 0;
      while (j < evs.length && evs[j].ts < f.ts) j++;
      for (let m = j; m < evs.length && evs[m].ts <= f.ts + f.dur; m++) t += cpu(evs[m]);
      per[i][k] = t;
    });
  }
  const out = { frames: frames.length, moves };
  for (const k of ['total', ...Object.keys(phases)]) {
    const xs = per.map((r) => r[k]);
    out[k] = { median: quantile(xs, 0.5), p90: quantile(xs, 0.9), p99: quantile(xs, 0.99), max: xs.length ? Math.max(...xs) : null };
  }
  const msgs = main.filter((e) => e.name === 'HandlePostMessage').map(cpu);
  out.messages = { n: msgs.length, median: quantile(msgs, 0.5), p99: quantile(msgs, 0.99) };
  const threads = {};
  for (const e of all) {
    if (e.ph !== 'X' || (e.name !== 'ThreadControllerImpl::RunTask' && e.name !== 'ThreadPool_RunTask')) continue;
    const t = thread(e);
    threads[t] = (threads[t] ?? 0) + cpu(e) / moves;
  }
  out.cpuPerMove = Object.fromEntries(Object.entries(threads).filter(([, v]) => v >= 0.05).sort((a, b) => b[1] - a[1]).map(([k, v]) => [k, Math.round(v * 100) / 100]));
  // per solve round (a loaded machine makes fewer rounds and more frames per move): the main
  // thread's CPU and the page's rAF script
  const scriptSum = per.reduce((a, r) => a + r.script, 0);
  out.rounds = rounds;
  out.mainCpuPerRound = rounds ? ((threads.CrRendererMain ?? 0) * moves) / rounds : null;
  out.scriptPerRound = rounds ? scriptSum / rounds : null;
  out.scriptPerFrame = frames.length ? scriptSum / frames.length : null;
  return out;
}

// ---------------------------------------------------------------- parts

async function solvePart(browser, server) {
  const { context, page } = await newPage(browser);
  try {
    await page.goto(`${server.url}tools/bench-js-scipy/solve-page.html?budget=${budgetMs}`);
    const r = await page.evaluate(() => window.benchDone);
    if (r.error) throw new Error(r.error);
    return r;
  } finally {
    await context.close();
  }
}

async function startupPart(browser, server) {
  const runs = [];
  for (let i = 0; i < STARTUP_RUNS; i++) {
    const { context, page, problems } = await newPage(browser);
    try {
      await page.addInitScript(instrument);
      server.log.length = 0;
      await page.goto(`${server.url}www/index.html${PAGE_QUERY}`);
      await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
      await page.waitForFunction(() => window.__bench.firstShape?.paint, null, { timeout: 30000 });
      await sleep(300); // anything still loading after the first picture counts too
      const m = await page.evaluate(() => {
        const nav = performance.getEntriesByType('navigation')[0];
        const fcp = performance.getEntriesByName('first-contentful-paint')[0];
        return {
          firstShapeMs: window.__bench.firstShape.paint,
          firstShapeJsMs: window.__bench.firstShape.end,
          domContentLoadedMs: nav?.domContentLoadedEventEnd,
          loadMs: nav?.loadEventEnd,
          fcpMs: fcp?.startTime,
        };
      });
      m.bytes = server.log.reduce((a, r) => a + r.bytes, 0);
      m.requests = server.log.length;
      m.files = server.log.map((r) => r.path);
      if (problems.length) m.problems = problems;
      runs.push(m);
    } finally {
      await context.close();
    }
  }
  // gzip -9 of what was served (what a compressing server would send)
  const zlib = await import('node:zlib');
  const files = [...new Set(runs.flatMap((r) => r.files))];
  const gzipBytes = files.reduce((a, f) => {
    const p = path.join(root, f);
    return a + (fs.existsSync(p) ? zlib.gzipSync(fs.readFileSync(p), { level: 9 }).length : 0);
  }, 0);
  return {
    runs: runs.map(({ files: _f, ...r }) => r),
    files,
    firstShapeMs: stats(runs.map((r) => r.firstShapeMs)),
    bytes: quantile(runs.map((r) => r.bytes), 0.5),
    gzipBytes,
    requests: quantile(runs.map((r) => r.requests), 0.5),
  };
}

async function dragPart(browser, server) {
  const { context, page, problems } = await newPage(browser, Number(process.env.DRAG_HEIGHT ?? 900));
  server.isolated = true; // cross-origin isolated: the worker's per-job times tick at 5 µs, not 100 µs
  try {
    await page.addInitScript(instrument);
    await page.goto(`${server.url}www/index.html${PAGE_QUERY}`);
    await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
    const inWorker = await page.evaluate(wrapSolver);
    await page.click('#preset-finger-closing');
    const settled = () =>
      page.waitForFunction(() => {
        const s = window.flexlabDebug.state;
        return !s.dirty && !s.track && !s.drag && !s.inFlight && s.models.exact && !s.models.exact.stale;
      }, null, { timeout: 20000 });
    await settled();
    await sleep(300);
    const setup = await page.evaluate(() => {
      const st = window.flexlabDebug.state;
      return {
        visible: st.ui.visible,
        ellipses: document.querySelectorAll('.model-ellipses ellipse').length,
        preset: st.ui.preset,
      };
    });
    const box = await page.locator('#pad-handle-1').boundingBox();
    const c = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
    await page.mouse.move(c.x, c.y);
    const seq0 = await page.evaluate(() => {
      const B = window.__bench;
      B.rafs.length = B.handled.length = B.rounds.length = 0;
      B.recording = true;
      return window.flexlabDebug.stats.solveRounds ?? 0;
    });
    const traceFile = process.env.DRAG_TRACE ? path.join(root, 'target', 'bench', `drag-trace-${process.pid}.json`) : null;
    if (traceFile) {
      fs.mkdirSync(path.dirname(traceFile), { recursive: true });
      await browser.startTracing(page, { path: traceFile, categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'toplevel', 'cc', ...(process.env.DRAG_TRACE_CATEGORIES ? process.env.DRAG_TRACE_CATEGORIES.split(',') : [])] });
    }
    // DRAG_PROFILE=FILE: the page's JavaScript CPU profile of the drag (CDP Profiler, 100 µs
    // samples) written to FILE (.cpuprofile, for DevTools or a script)
    const cdp = process.env.DRAG_PROFILE ? await context.newCDPSession(page) : null;
    if (cdp) {
      await cdp.send('Profiler.enable');
      await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
      await cdp.send('Profiler.start');
    }
    await page.mouse.down();
    const t0 = Date.now();
    const R = 70; // px: a closed loop through the start point
    for (let i = 1; i <= DRAG_FRAMES; i++) {
      const t = i / DRAG_FRAMES;
      await page.mouse.move(c.x + R * Math.sin(2 * Math.PI * t), c.y + 0.6 * R * Math.sin(4 * Math.PI * t));
      const wait = t0 + i * FRAME_MS - Date.now();
      if (wait > 0) await sleep(wait);
    }
    await page.evaluate(() => new Promise((r) => setTimeout(r, 50)));
    const B = await page.evaluate(() => {
      window.__bench.recording = false;
      return window.__bench;
    });
    await page.mouse.up();
    const seconds = (Date.now() - t0) / 1000;
    if (cdp) {
      const { profile } = await cdp.send('Profiler.stop');
      fs.writeFileSync(process.env.DRAG_PROFILE, JSON.stringify(profile));
    }
    let trace;
    if (traceFile) {
      await browser.stopTracing();
      trace = traceSummary(JSON.parse(fs.readFileSync(traceFile, 'utf8')), DRAG_FRAMES, B.rounds.length);
      if (process.env.DRAG_TRACE_KEEP) fs.renameSync(traceFile, process.env.DRAG_TRACE_KEEP);
      else fs.unlinkSync(traceFile);
    }
    await settled().catch(() => {});
    const after = await page.evaluate(() => ({ error: window.flexlabDebug.state.error?.text ?? null, stats: { ...window.flexlabDebug.stats, roundMs: undefined, log: undefined } }));
    // the page's own per-round log (if it keeps one): the rounds of the drag
    const log = await page.evaluate((s0) => (window.flexlabDebug.stats.log ?? []).filter((r) => r.seq > s0), seq0);
    const pageLog = log.length
      ? {
          rounds: log.length,
          solve: stats(log.map((r) => r.solveMs)),
          handle: stats(log.map((r) => r.handleMs).filter(Number.isFinite)),
          drawJs: stats(log.map((r) => r.drawMs).filter(Number.isFinite)),
          panelAtOnce: log.filter((r) => r.panel).length, // rounds whose handling updated the panel (else throttled)
        }
      : null;

    // Animation frames: the rAF callbacks sharing one frame timestamp (the page's `frame` and
    // any other, e.g. plots), from the first callback's start to the paint marker.
    const groups = new Map();
    for (const r of B.rafs) {
      if (r.paint === undefined) continue;
      const g = groups.get(r.ts) ?? { ts: r.ts, start: r.start, paint: r.paint, app: 0, other: 0, hasApp: false };
      g.start = Math.min(g.start, r.start);
      g.paint = Math.max(g.paint, r.paint);
      if (r.name === 'frame') {
        g.app += r.end - r.start;
        g.hasApp = true;
      } else g.other += r.end - r.start;
      groups.set(r.ts, g);
    }
    const frames = [...groups.values()].sort((x, y) => x.ts - y.ts);
    for (const g of frames) {
      // result handling that ran inside the frame (before the paint marker) is not drawing
      const overlap = B.handled.filter((x) => x.start >= g.start && x.start < g.paint).reduce((a, x) => a + (x.end - x.start), 0);
      g.draw = Math.max(0, g.paint - g.start - overlap);
      g.render = Math.max(0, g.draw - g.app - g.other); // style, layout, paint
    }
    const rounds = B.rounds.filter((r) => !r.failed);
    const perRound = [];
    for (const r of rounds) {
      const h = B.handled.find((x) => x.start >= r.t0 - 0.01);
      if (!h) continue;
      // the frame that draws this result: the first after its handling
      const f = frames.find((x) => x.start >= h.end - 0.01);
      if (!f) continue;
      const handling = h.end - h.start;
      perRound.push({
        solve: r.solveMs, handling, draw: f.draw, app: f.app, other: f.other, render: f.render,
        main: handling + f.draw, frame: r.solveMs + handling + f.draw, roundTrip: h.end - r.t0,
      });
    }
    // dropped: the page's own frame callbacks (named `frame` in app.js) further apart than
    // 1.5 frames; if none is found by that name, every animation frame
    const appFrames = frames.some((g) => g.hasApp) ? frames.filter((g) => g.hasApp) : frames;
    const intervals = [];
    for (let i = 1; i < appFrames.length; i++) intervals.push(appFrames[i].ts - appFrames[i - 1].ts);
    const models = {};
    for (const id of Object.keys(rounds[0]?.models ?? {})) models[id] = stats(rounds.map((r) => r.models[id]).filter(Number.isFinite));
    return {
      inWorker,
      setup,
      moves: DRAG_FRAMES,
      seconds,
      frames: frames.length,
      appFrames: appFrames.length,
      rounds: rounds.length,
      failedRounds: B.rounds.length - rounds.length + rounds.filter((r) => !r.ok).length,
      solve: stats(perRound.map((r) => r.solve)),
      handling: stats(perRound.map((r) => r.handling)),
      draw: stats(perRound.map((r) => r.draw)),
      drawApp: stats(perRound.map((r) => r.app)),
      drawOther: stats(perRound.map((r) => r.other)),
      drawRender: stats(perRound.map((r) => r.render)),
      main: stats(perRound.map((r) => r.main)),
      frame: stats(perRound.map((r) => r.frame)),
      roundTrip: stats(perRound.map((r) => r.roundTrip)),
      models,
      interval: stats(intervals),
      dropped: intervals.filter((x) => x > 1.5 * FRAME_MS).length,
      intervals: intervals.length,
      trace,
      after,
      pageLog,
      problems,
      isolated: await page.evaluate(() => self.crossOriginIsolated).catch(() => null),
      raw: process.env.BENCH_RAW ? B : undefined,
    };
  } finally {
    server.isolated = false;
    await context.close();
  }
}

// ---------------------------------------------------------------- main

const out = {};
let browser;
let server;
try {
  if (!fs.existsSync(CHROMIUM)) throw new Error(`chromium not found at ${CHROMIUM} (apt-get install -y chromium, or CHROMIUM=...)`);
  if (!fs.existsSync(path.join(root, 'www', 'pkg', 'flexlab_bg.wasm'))) throw new Error('www/pkg not built: run make build');
  const chromium = await playwright();
  // COOP/COEP under /tools/bench-js-scipy/: the solve bench page is cross-origin isolated
  server = await startServer(root, { isolate: (rel) => rel.startsWith('/tools/bench-js-scipy/') });
  browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  out.browser = browser.version();
  const only = process.env.BROWSER_PARTS ? process.env.BROWSER_PARTS.split(',') : null;
  for (const [name, part] of [['solve', solvePart], ['startup', startupPart], ['drag', dragPart]]) {
    if (only && !only.includes(name)) continue;
    const t = Date.now();
    try {
      out[name] = await part(browser, server);
      console.log(`browser bench: ${name} done in ${((Date.now() - t) / 1000).toFixed(1)} s`);
    } catch (e) {
      out[name] = { error: String(e?.message ?? e).split('\n')[0] };
      console.log(`browser bench: ${name} failed: ${out[name].error}`);
    }
  }
} catch (e) {
  out.error = String(e?.message ?? e).split('\n')[0];
  console.log(`browser bench: not run: ${out.error}`);
} finally {
  await browser?.close();
  await server?.close();
}
const d = out.drag;
if (d && !d.error) {
  const f = (s) => `median ${s.median?.toFixed(2)} p99 ${s.p99?.toFixed(2)} max ${s.max?.toFixed(2)} ms`;
  console.log(`drag: ${d.rounds} rounds in ${d.frames} frames (${d.moves} moves, ${d.seconds.toFixed(1)} s); solve ${f(d.solve)}; handling ${f(d.handling)}; draw ${f(d.draw)} (script ${f(d.drawApp)}, style/layout/paint ${f(d.drawRender)})`);
  console.log(`drag: frame ${f(d.frame)}; main ${f(d.main)}; dropped ${d.dropped} of ${d.intervals} frame intervals`);
  const t = d.trace;
  if (t) {
    const g = (s) => `${s.median?.toFixed(2)}/${s.p90?.toFixed(2)}/${s.p99?.toFixed(2)}`;
    console.log(`drag trace (CPU ms per frame, median/p90/p99, ${t.frames} frames): total ${g(t.total)}; script ${g(t.script)}; style ${g(t.style)}; layout ${g(t.layout)}; paint ${g(t.paint)}; composite ${g(t.composite)}`);
    console.log(`drag trace: main thread CPU ${t.mainCpuPerRound?.toFixed(2)} ms per round, page script ${t.scriptPerRound?.toFixed(2)} ms per round, ${t.scriptPerFrame?.toFixed(2)} ms per frame; CPU ms per move by thread ${JSON.stringify(t.cpuPerMove)}`);
  }
}
const s = out.startup;
if (s && !s.error) console.log(`startup: first shape median ${s.firstShapeMs.median.toFixed(0)} ms (p99 ${s.firstShapeMs.p99.toFixed(0)}, max ${s.firstShapeMs.max.toFixed(0)}; ${s.runs.map((r) => r.firstShapeMs.toFixed(0)).join(', ')}), ${s.bytes} bytes in ${s.requests} requests`);
if (jsonOut) {
  fs.mkdirSync(path.dirname(path.resolve(jsonOut)), { recursive: true });
  fs.writeFileSync(jsonOut, JSON.stringify(out, null, 1));
  console.log(`wrote ${jsonOut}`);
}
