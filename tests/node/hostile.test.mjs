// Hostile input through the JS boundary (wasm under Node): random and hostile values for
// every export — NaN, ±Infinity, huge and tiny numbers, wrong types, empty and enormous
// arrays, deep nesting, cycles, getters that throw, proxies — must either return a result
// or throw an Error whose message names the field; never a wasm trap (RuntimeError), never a
// hang. After FLEXLAB_FUZZ_CALLS (default 10 000) such calls, the same module instance still
// gives the right answer on the reference cases.
//
// It prints the slowest call (kind, scenario, ms: the slowest 5 re-timed, least of 3 runs);
// FLEXLAB_HOSTILE_JSON=FILE also writes them (make bench: target/bench/hostile.json).
//
// Run: node --test tests/node/  (make test-node). A longer run: FLEXLAB_FUZZ_CALLS=200000.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const pkgDir = path.join(root, 'www', 'pkg');
const flexlab = await import(pathToFileURL(path.join(pkgDir, 'flexlab.js')).href);
const wasm = flexlab.initSync({ module: fs.readFileSync(path.join(pkgDir, 'flexlab_bg.wasm')) });
const { solve, equilibria, loadPath } = flexlab;

const CALLS = Number(process.env.FLEXLAB_FUZZ_CALLS ?? 10000);
const SEED = Number(process.env.FLEXLAB_FUZZ_SEED ?? 20261212);

/** Small deterministic PRNG (mulberry32), so a failure is reproducible from the seed. */
function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function deep(depth) {
  let v = {};
  for (let i = 0; i < depth; i++) v = { flexure: v, a: [v] };
  return v;
}

function makeGen(random) {
  const pick = (xs) => xs[Math.floor(random() * xs.length)];
  const numbers = [0, -0, 1, -1, 0.5, 3, -7, 1e-300, -1e-300, 5e-324, 1e300, -1e300, 1e6, 1e4,
    NaN, Infinity, -Infinity, Number.MAX_VALUE, Number.EPSILON, 2 ** 53, 64, 65, 256, 257, 1e9];
  const junk = () => pick([() => null, () => undefined, () => true, () => false, () => '', () => '1',
    () => 'exact', () => 'NaN', () => [], () => ({}), () => [1, 2], () => [[]], () => ({ x: 1 }), () => () => 1,
    () => Symbol('s'), () => 10n, () => new Date(0), () => new Float64Array(2), () => deep(50), () => deep(2000),
    () => new Array(100000).fill(0), () => Object.create(null)])();
  // Some of the scenarios are well formed with finite, possibly extreme, numbers: those
  // must solve (converged or not), not just be rejected.
  let clean = false;
  const finite = () => (random() < 0.95 ? (random() - 0.5) * pick([1, 10, 40]) : pick([0, 1e-300, -1e-300]));
  const num = () => (clean ? finite() : random() < 0.7 ? (random() - 0.5) * pick([1, 10, 1000]) : random() < 0.7 ? pick(numbers) : junk());
  const maybe = (f, p = 0.85) => (clean || random() < p ? f() : junk());
  const arr2 = () => maybe(() => (clean || random() < 0.9 ? [num(), num()] : pick([[], [num()], [num(), num(), num()]])));
  // (clean scenarios start with a flexure, so that they are valid)
  const seg = (i) => maybe(() => (random() < 0.6 || (clean && i === 0)
    ? { flexure: { length: maybe(() => (random() < 0.8 ? 0.2 + 2 * random() : num())), ei: maybe(() => (random() < 0.8 ? 0.1 + 3 * random() : num())) } }
    : clean || random() < 0.8 ? { rigid: { length: maybe(() => 3 * random()), angle: maybe(num) } }
      : pick([{ flexure: {} }, { rigid: {} }, { beam: { length: 1 } }, { flexure: { length: 1, ei: 1 }, rigid: { length: 1 } }])));
  // Short lists of generated entries, or (rarely) enormous lists of one plain entry.
  const list = (f, max, min = 0) => maybe(() => {
    if (clean || random() < 0.97) return Array.from({ length: min + Math.floor(random() * (max - min)) }, f);
    const one = { segment: 0, at: [0, 0], force: [0, 1], flexure: { length: 1, ei: 1 } };
    return new Array(pick([0, 65, 1000, 100000])).fill(one);
  });
  // segment indices: clean ones in range (-1 = the base), others also out of it
  const index = (n) => (clean ? Math.floor(random() * (n + 1)) - 1 : Math.floor(random() * (n + 3)) - 2);
  const point = (n) => maybe(() => ({ segment: maybe(() => index(n)), at: random() < 0.3 ? undefined : arr2() }));
  const scenario = () => {
    clean = random() < 0.15;
    const nseg = 1 + Math.floor(random() * 4);
    const s = {
      model: maybe(() => pick(clean ? ['exact', 'scm', 'cc', 'prb', 'fem'] : ['exact', 'scm', 'cc', 'prb', 'fem', 'Exact', 'shell', ''])),
      options: maybe(() => (clean
        ? { modes: pick([1, 3, 8, 12]), elements: pick([1, 4, 16, 64]) }
        : { modes: maybe(() => pick([1, 3, 8, 12, 13, 0, 2.5, -1, 1e9])), elements: maybe(() => pick([1, 16, 64, 256, 257, 0, 0.5, 1e12])) }), 0.5),
      segments: clean || random() < 0.9 ? Array.from({ length: nseg }, (_, i) => seg(i)) : list(seg, 5),
      loads: list(() => maybe(() => ({ segment: maybe(() => index(nseg)), at: arr2(), force: arr2(), moment: maybe(num) })), 3),
      probes: list(() => point(nseg), 3),
    };
    if (random() < 0.3) s.tendon = maybe(() => ({ tension: maybe(() => (clean ? Math.abs(num()) : num())), route: list(() => point(nseg), 5, clean ? 2 : 0) }));
    if (random() < 0.1) s.base = maybe(() => ({ x: num(), y: num(), angle: num() }));
    if (clean) return s;
    if (random() < 0.05) s.extra = deep(5000);
    if (random() < 0.05) delete s[pick(['segments', 'loads', 'model'])];
    return random() < 0.03 ? junk() : s;
  };
  const previous = () => pick([undefined, null, {}, { state: { q: [NaN] } }, { state: { q: new Array(5000).fill(1) } },
    { model: 'scm', state: { q: [1e300, -1e300, 3] } }, { state: 5 }, 'x', { state: { q: [1, 'a'] } }]);
  return { scenario, previous, junk, random, pick, clean: () => clean };
}

/** JSON-like text for the trace, bounded in the work it does: hostile inputs hold cycles,
 * BigInt, throwing getters, arrays of length 2³² − 1 and huge strings, which JSON.stringify
 * can spend minutes on. At most 2000 characters, 8 array items and 16 keys per object. */
function safe(v) {
  let out = '';
  const put = (t) => {
    out += t;
    return out.length < 2000;
  };
  const seen = new Set();
  const walk = (x, depth) => {
    if (out.length >= 2000) return false;
    try {
      if (typeof x === 'bigint') return put(`"${x}n"`);
      if (typeof x === 'string') return put(JSON.stringify(x.length > 80 ? `${x.slice(0, 80)}…(${x.length})` : x));
      if (typeof x === 'number' || typeof x === 'boolean' || x === null) return put(String(x));
      if (x === undefined || typeof x === 'function' || typeof x === 'symbol') return put(`"(${typeof x})"`);
      if (seen.has(x) || depth > 6) return put('"…"');
      seen.add(x);
      if (Array.isArray(x) || ArrayBuffer.isView(x)) {
        if (x.length > 8) return put(`"[array ${x.length}]"`);
        put('[');
        for (let i = 0; i < x.length; i++) if (!(i && !put(',')) && !walk(x[i], depth + 1)) return false;
        return put(']');
      }
      const keys = Object.keys(x).slice(0, 16);
      put('{');
      for (let i = 0; i < keys.length; i++) {
        if (i) put(',');
        put(`${JSON.stringify(keys[i])}:`);
        if (!walk(x[keys[i]], depth + 1)) return false;
      }
      return put('}');
    } catch (e) {
      return put(`"(${e.message})"`);
    }
  };
  walk(v, 0);
  return out.length >= 2000 ? `${out.slice(0, 2000)}…` : out;
}

/** A short description of a scenario for the slowest-call line: model, options, sizes. */
function describe(s) {
  if (!s || typeof s !== 'object') return `not an object (${typeof s})`;
  try {
    const n = (v) => (Array.isArray(v) ? v.length : v === undefined ? 'no' : 'bad');
    // Only short arrays are walked: the generator also makes arrays of length 2³² − 1.
    const flex = Array.isArray(s.segments) && s.segments.length <= 10_000 ? s.segments.filter((g) => g && g.flexure).length : 0;
    const opts = s.options && typeof s.options === 'object' ? ` ${safe(s.options)}` : '';
    const tendon = s.tendon ? `, tendon ${typeof s.tendon.tension === 'number' ? s.tendon.tension.toPrecision(3) : safe(s.tendon.tension)}` : '';
    return `model ${safe(s.model)}${opts}, ${n(s.segments)} segments (${flex} flexures), ${n(s.loads)} loads, ${n(s.probes)} probes${tendon}`;
  } catch (e) {
    return `(${e.message})`;
  }
}

const FIELDS = /^(scenario|previous|options|model|base|segments|loads|probes|tendon)\b/;
// Strict input (README "Strict input"): a key the format does not know is named by its own path.
const UNKNOWN = /^[A-Za-z_$][\w$]*(\[\d+\]|\.[^\s:.[]+)*: unknown field; (did you mean|expected one of) /;

// FLEXLAB_FUZZ_ERRORS=1: print the most frequent error messages (to tune the generator).
const errorTally = new Map();
let lastClean = false;

/** Calls f; a result must be an object with a known status, an error must name a field. */
function check(what, f) {
  let r;
  try {
    r = f();
  } catch (e) {
    assert.ok(e instanceof Error, `${what}: threw a non-Error ${String(e)}`);
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `${what}: wasm trap ${e.message}`);
    if (UNKNOWN.test(e.message)) assert.equal(e.field, e.message.split(':')[0], `${what}: the unknown field's Error.field`);
    else assert.match(e.message, FIELDS, `${what}: error does not name a field: ${e.message}`);
    if (process.env.FLEXLAB_FUZZ_ERRORS === 'clean' ? lastClean : process.env.FLEXLAB_FUZZ_ERRORS) errorTally.set(e.message.slice(0, 70), (errorTally.get(e.message.slice(0, 70)) ?? 0) + 1);
    return 'error';
  }
  assert.equal(typeof r, 'object', `${what}: result is an object`);
  if ('status' in r && 'tip' in r) {
    // a solve result: a known status; converged means a finite tip pose
    assert.ok(['converged', 'not_converged'].includes(r.status), `${what}: status ${r.status}`);
    if (r.status === 'converged') {
      assert.ok([r.tip.x, r.tip.y, r.tip.angle].every(Number.isFinite), `${what}: converged with a tip ${JSON.stringify(r.tip)}`);
    }
    return r.status === 'converged' ? 'converged' : 'result';
  }
  return 'result';
}

function reference() {
  const s = { model: 'exact', segments: [{ flexure: { length: 1, ei: 1 } }], loads: [{ segment: 0, force: [0, 0.001] }], probes: [{ segment: 0 }] };
  const r = solve(s);
  // The cantilever's perturbation series y/L = α/3 − 4α³/105 + O(α⁵), α = 10⁻³, at the
  // exact model's accuracy (3·10⁻¹¹ relative; the Rust twin, tests/hostile.rs, asserts the
  // same); compliance L³/3EI.
  assert.equal(r.status, 'converged');
  const a = 0.001;
  const series = a / 3 - (4 * a ** 3) / 105;
  assert.ok(Math.abs(r.tip.y / series - 1) < 3e-11, `tip y ${r.tip.y} vs series ${series}`);
  assert.ok(Math.abs(r.probes[0].compliance[1][1] - 1 / 3) < 1e-6);
  return r;
}

/** The rectangular elastica of paper 001 (tip angle 45° ... exactly the README's case). */
function elastica() {
  const s = { model: 'exact', segments: [{ flexure: { length: 1, ei: 1 } }], loads: [{ segment: 0, force: [0, 2] }] };
  return solve(s).tip;
}

test(`${CALLS} hostile calls never trap and errors name the field; the module stays right`, { timeout: 600_000 }, () => {
  const before = reference();
  const tip0 = elastica();
  // The whole sequence twice (same seed): the second pass sees only allocation sizes the
  // first one saw, so any growth of the wasm memory in it is a leak, not the allocator
  // reaching its working size; and it gives the same outcomes (determinism).
  const pass = () => {
    const g = makeGen(rng(SEED));
    const counts = { converged: 0, result: 0, error: 0 };
    // the 5 slowest calls, kept to re-time them (a single slow call can be the machine's doing)
    let slow = [];
    for (let i = 0; i < CALLS; i++) {
      const which = g.random();
      let what;
      let kind;
      let call;
      let s;
      if (which < 0.9) {
        s = g.scenario();
        lastClean = g.clean();
        const p = g.random() < 0.2 ? g.previous() : undefined;
        what = `call ${i} solve`;
        kind = p === undefined ? 'solve' : 'solve (with a previous)';
        if (Number(process.env.FLEXLAB_FUZZ_DUMP) === i) console.log(`# ${what} input ${safe(s)} previous ${safe(p)}`);
        call = () => solve(s, p);
      } else if (which < 0.95) {
        s = g.scenario();
        what = `call ${i} equilibria`;
        const o = g.random() < 0.5 ? { max_angle: g.pick([1, 6.3, NaN, -1, 1e9, 'x']) } : undefined;
        kind = `equilibria ${safe(o)}`;
        call = () => equilibria(s, o);
      } else {
        s = g.scenario();
        what = `call ${i} loadPath`;
        if (Number(process.env.FLEXLAB_FUZZ_DUMP) === i) console.log(`# ${what} input ${safe(s)}`);
        const o = g.random() < 0.5 ? { max: g.pick([1, 2, NaN, 0, 1e9]), steps: g.pick([2, 60, 2000, 2001, 0.5, NaN]) } : undefined;
        kind = `loadPath ${safe(o)}`;
        call = () => loadPath(s, o);
      }
      const t = performance.now();
      counts[check(what, call)]++;
      const ms = performance.now() - t;
      if (process.env.FLEXLAB_FUZZ_TRACE) console.log(`# ${what}: ${ms.toFixed(1)} ms, heap ${(process.memoryUsage().heapUsed / 2 ** 20).toFixed(0)} MB`);
      if (slow.length < 5 || ms > slow[slow.length - 1].ms) {
        slow.push({ ms, what, kind, scenario: describe(s), input: safe(s).slice(0, 600), call });
        slow = slow.sort((a, b) => b.ms - a.ms).slice(0, 5);
      }
    }
    return { counts, slow };
  };
  const { counts, slow } = pass();
  const memMid = wasm.memory.buffer.byteLength;
  const again = pass();
  assert.deepEqual(again.counts, counts, 'the second pass gives the same outcomes');
  // Cycles, throwing getters and proxies: rejected with an Error naming the field, the module
  // survives. A cycle is the scenario's fault ("scenario: contains a cycle"); a proxy that
  // answers 1 to everything but owns no keys is read as the strict reader reads every object,
  // by its own keys (README "Strict input"): an empty object, whose first required field,
  // segments, is missing.
  const cyc = { segments: [] };
  cyc.segments.push(cyc);
  assert.equal(check('cycle', () => solve(cyc)), 'error');
  assert.throws(() => solve(cyc), (e) => e.field === 'scenario' && /^scenario: contains a cycle/.test(e.message), 'cycle');
  const trap = { get segments() { throw new Error('getter'); } };
  // A throwing getter: solve rethrows as an Error (no wasm trap) naming the scenario.
  assert.throws(
    () => solve(trap),
    (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && /getter/.test(e.message),
    'getter: an Error naming the failure, not a trap',
  );
  const proxy = new Proxy({}, { get: () => 1 });
  assert.equal(check('proxy', () => solve(proxy)), 'error');
  assert.throws(() => solve(proxy), (e) => e.field === 'segments' && /^segments: missing field/.test(e.message), 'proxy');

  // Memory: the README says the wasm memory stays flat: over the second pass it must not
  // grow at all.
  const memEnd = wasm.memory.buffer.byteLength;
  assert.equal(memEnd, memMid, `wasm memory grew from ${memMid} to ${memEnd} bytes`);
  // The slowest calls of the first pass, each re-timed 3 times (once if over 1 s) — the least:
  // a call's own cost, without the machine's pauses; the slowest of those is the slowest call.
  const retimed = slow.map((c) => {
    let best = Infinity;
    for (let k = 0; k < (c.ms > 1000 ? 1 : 3); k++) {
      const t = performance.now();
      try {
        c.call();
      } catch {
        /* checked above */
      }
      best = Math.min(best, performance.now() - t);
    }
    return { what: c.what, kind: c.kind, scenario: c.scenario, input: c.input, first_ms: c.ms, ms: best };
  });
  const slowest = retimed.reduce((a, b) => (b.ms > a.ms ? b : a), retimed[0] ?? { ms: 0, what: '', kind: '', scenario: '', first_ms: 0 });
  if (process.env.FLEXLAB_HOSTILE_JSON) {
    fs.mkdirSync(path.dirname(path.resolve(process.env.FLEXLAB_HOSTILE_JSON)), { recursive: true });
    fs.writeFileSync(process.env.FLEXLAB_HOSTILE_JSON, JSON.stringify({ calls: CALLS, seed: SEED, slowest, slowest5: retimed }, null, 1));
  }
  const after = reference();
  assert.deepEqual(after.tip, before.tip, 'reference case bit-identical after the hostile calls');
  assert.deepEqual(elastica(), tip0, 'rectangular elastica bit-identical after the hostile calls');
  console.log(`# ${CALLS} calls (twice): ${counts.converged} converged, ${counts.result} other results, ${counts.error} errors; slowest call ${slowest.ms.toFixed(1)} ms re-timed (${slowest.first_ms.toFixed(1)} ms in the run): ${slowest.what}, ${slowest.kind}, ${slowest.scenario}; wasm memory ${memMid} -> ${memEnd} bytes, JS heap ${(process.memoryUsage().heapUsed / 2 ** 20).toFixed(0)} MB`);
  if (process.env.FLEXLAB_FUZZ_ERRORS) for (const [m, n] of [...errorTally].sort((a, b) => b[1] - a[1]).slice(0, 25)) console.log(`# ${n} × ${m}`);
  // about 15 % of the scenarios are clean (valid, finite): most of those must solve
  assert.ok(counts.converged > CALLS / 20, `the generator also produces solvable scenarios (${counts.converged} converged)`);
});
