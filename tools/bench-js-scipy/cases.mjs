// The benchmark cases of `make bench` and how they are timed, shared by Node
// (tools/bench-js-scipy/node-bench.mjs) and headless Chromium (tools/bench-js-scipy/solve-page.html): no Node APIs here.
// The native side (benches/solve.rs) runs the same cases.

/** Single flexure, unit length and stiffness, tip force (0, fy), a probe at the tip. */
export function single(model, fy, options) {
  return {
    model,
    ...(options ? { options } : {}),
    segments: [{ flexure: { length: 1.0, ei: 1.0 } }],
    loads: [{ segment: 0, at: [0, 0], force: [0.0, fy], moment: 0.0 }],
    probes: [{ segment: 0, at: [0, 0] }],
  };
}

/** The two-link finger (paper 001 Fig. 7): equilibrium and both pad compliances. */
export function finger(model, pad) {
  return {
    model, options: { modes: 3, elements: 16 },
    segments: [{ flexure: { length: 1, ei: 1 } }, { rigid: { length: 3 } }, { flexure: { length: 1, ei: 1 } }, { rigid: { length: 2.5 } }],
    loads: [{ segment: 3, at: [-1.25, 0.3], force: [0, pad], moment: 0 }],
    tendon: { tension: 1.5, route: [{ segment: -1, at: [-0.2, 0.3] }, { segment: 1, at: [-2.9, 0.3] }, { segment: 1, at: [-0.1, 0.3] }, { segment: 3, at: [-2.4, 0.3] }] },
    probes: [{ segment: 1, at: [-1.5, 0.3] }, { segment: 3, at: [-1.25, 0.3] }],
  };
}

/** The parallelogram (two unit flexures 0.5 apart carrying a stage), its stage driven up by dy. */
export function parallelogram(model, dy) {
  return {
    model, ...(model === 'scm' ? { options: { modes: 3 } } : {}),
    bodies: [{ pose: { x: 1, y: 0.25, angle: 0 } }],
    flexures: [
      { length: 1, ei: 1, base: { body: -1, at: [0, 0], angle: 0 }, tip: { body: 0 } },
      { length: 1, ei: 1, base: { body: -1, at: [0, 0.5], angle: 0 }, tip: { body: 0 } },
    ],
    drives: [{ body: 0, at: [0, 0], y: 0.25 + dy }],
    probes: [{ body: 0, at: [0, 0] }],
  };
}

/** The cross-axis pivot (two unit flexures crossing at their midpoints), a moment m on its body. */
export function crossPivot(model, m) {
  const h = 0.5 / Math.SQRT2;
  return {
    model, ...(model === 'scm' ? { options: { modes: 3 } } : {}),
    bodies: [{ pose: { x: 0, y: 0, angle: 0 } }],
    flexures: [
      { length: 1, ei: 1, base: { body: -1, at: [-h, -h], angle: Math.PI / 4 }, tip: { body: 0 } },
      { length: 1, ei: 1, base: { body: -1, at: [h, -h], angle: (3 * Math.PI) / 4 }, tip: { body: 0 } },
    ],
    loads: [{ body: 0, at: [0, 0], force: [0, 0], moment: m }],
    probes: [{ body: 0, at: [0, 0] }],
  };
}

/**
 * Solve cases, `make(scale)` builds the scenario at `scale` × the nominal load. Cold: the
 * nominal scenario without a warm start. Warm: a page-like drag, the load moving over
 * 0.9…1.0 × nominal in 60 frames, each call warm-started from the previous result.
 */
export const SOLVE_CASES = [
  { name: 'exact, fy=1', make: (k) => single('exact', k) },
  { name: 'exact, fy=5', make: (k) => single('exact', 5 * k) },
  { name: 'scm modes=3, fy=1', make: (k) => single('scm', k, { modes: 3 }) },
  { name: 'scm modes=12, fy=5', make: (k) => single('scm', 5 * k, { modes: 12 }) },
  { name: 'cc, fy=1', make: (k) => single('cc', k) },
  { name: 'fem elements=16, fy=1', make: (k) => single('fem', k, { elements: 16 }) },
  ...['exact', 'scm', 'cc', 'prb', 'fem'].map((m) => ({ name: `finger ${m}`, make: (k) => finger(m, -0.05 * k) })),
  ...['exact', 'scm'].map((m) => ({ name: `parallelogram ${m}, drive 0.1`, make: (k) => parallelogram(m, 0.1 * k) })),
  ...['exact', 'scm'].map((m) => ({ name: `cross pivot ${m}, m=0.5`, make: (k) => crossPivot(m, 0.5 * k) })),
];

/** Runs fn repeatedly for the time budget (after a short warm-up); per-call stats in µs. */
export function measure(fn, budgetMs, now) {
  for (let i = 0; i < 3; i++) fn(i);
  const times = [];
  const start = now();
  let i = 0;
  while (now() - start < budgetMs || times.length < 5) {
    const t = now();
    fn(i++);
    times.push(1000 * (now() - t));
  }
  times.sort((a, b) => a - b);
  const q = (p) => times[Math.min(times.length - 1, Math.floor(p * times.length))];
  return { calls: times.length, median_us: q(0.5), p90_us: q(0.9), min_us: times[0], max_us: times[times.length - 1] };
}

const errText = (e) => String(e && e.message ? e.message : e);

/** Every SOLVE_CASES row: {case, status, iterations, cold, warm} or {case, error}. */
export function runSolveCases(solve, budgetMs, now) {
  const rows = [];
  for (const c of SOLVE_CASES) {
    const row = { case: c.name };
    try {
      const s = c.make(1);
      const first = solve(s);
      row.status = first.status;
      row.iterations = first.iterations;
      row.cold = measure(() => solve(s), budgetMs, now);
      let prev = solve(c.make(0.9));
      row.warm = measure((i) => {
        prev = solve(c.make(0.9 + (0.1 * (i % 60)) / 60), prev);
      }, budgetMs, now);
    } catch (e) {
      row.error = errText(e);
    }
    rows.push(row);
  }
  return rows;
}

/** The exact single-flexure scenario of an elastica case (tools/bench-js-scipy/elastica-cases.json). */
export function elasticaScenario(c, scale = 1) {
  return {
    model: 'exact',
    segments: [{ flexure: { length: 1.0, ei: 1.0 } }],
    loads: [{ segment: 0, at: [0, 0], force: [scale * c.fx, scale * c.fy], moment: scale * c.m }],
  };
}

/**
 * The elastica cases through `solve` (exact model): cold (no previous) and warm (previous =
 * the solution at warm_factor × the load, the same for every call), with the tip pose.
 */
export function runElasticaCases(solve, spec, budgetMs, now) {
  const rows = [];
  for (const c of spec.cases) {
    const row = { case: c.name, fx: c.fx, fy: c.fy, m: c.m };
    try {
      const s = elasticaScenario(c);
      const r = solve(s);
      row.status = r.status;
      row.stable = r.stable;
      row.tip = r.tip;
      row.cold = measure(() => solve(s), budgetMs, now);
      const prev = solve(elasticaScenario(c, spec.warm_factor));
      const w = solve(s, prev);
      row.warm_tip = w.tip;
      row.warm = measure(() => solve(s, prev), budgetMs, now);
    } catch (e) {
      row.error = errText(e);
    }
    rows.push(row);
  }
  return rows;
}

/**
 * The page's load sweep (www/sweep-worker.js, www/app/plots.js) on the finger preset
 * 'finger-closing' (www/presets.js: tendon 2.5, pad loads (0, −0.05) on both pads, probes at
 * the pads): λ = i/16, i = 0…24 (25 points, lambdaMax 1.5), for the 5 models exact, SCM-3, CC,
 * PRB, FEM-16 (www/models.js options); per model from the shown equilibrium at λ = 1 (solved
 * before the timing, as the page has it), then up, then down from λ = 1, each point warm from
 * the last. One sweep = all 5 models. -> { points, models, median_ms, max_ms, runs, perModel_ms, failed }.
 */
export function runSweep(solve, budgetMs, now) {
  const MODELS = [['exact'], ['scm', { modes: 3 }], ['cc'], ['prb'], ['fem', { elements: 16 }]];
  const lambdas = Array.from({ length: 25 }, (_, i) => i / 16);
  const i0 = 16;
  const make = (model, options, lambda) => ({
    model,
    ...(options ? { options } : {}),
    base: { x: 0, y: 0, angle: 0 },
    segments: [{ flexure: { length: 1, ei: 1 } }, { rigid: { length: 3, angle: 0 } }, { flexure: { length: 1, ei: 1 } }, { rigid: { length: 2.5, angle: 0 } }],
    loads: [
      { segment: 1, at: [-1.5, 0.3], force: [0, -0.05 * lambda], moment: 0 },
      { segment: 3, at: [-1.25, 0.3], force: [0, -0.05 * lambda], moment: 0 },
    ],
    probes: [{ segment: 1, at: [-1.5, 0.3] }, { segment: 3, at: [-1.25, 0.3] }],
    tendon: { tension: 2.5 * lambda, route: [{ segment: -1, at: [-0.2, 0.3] }, { segment: 1, at: [-2.9, 0.3] }, { segment: 1, at: [-0.1, 0.3] }, { segment: 3, at: [-2.4, 0.3] }] },
  });
  const scen = MODELS.map(([m, o]) => lambdas.map((l) => make(m, o, l)));
  const seeds = MODELS.map(([m, o]) => solve(make(m, o, 1)));
  let failed = 0;
  const one = (sc, prev) => {
    try {
      const r = solve(sc, prev);
      if (r.status === 'converged') return r;
    } catch {
      /* a gap, as the page */
    }
    failed++;
    return null;
  };
  const sweepModel = (k) => {
    const at1 = one(scen[k][i0], seeds[k]) ?? seeds[k];
    let prev = at1;
    for (let i = i0 + 1; i < lambdas.length; i++) prev = one(scen[k][i], prev) ?? prev;
    prev = at1;
    for (let i = i0 - 1; i >= 0; i--) prev = one(scen[k][i], prev) ?? prev;
  };
  const perModel = MODELS.map(() => []);
  const totals = [];
  sweepModel(0); // warm-up
  const start = now();
  while (totals.length < 3 || (now() - start < budgetMs && totals.length < 200)) {
    failed = 0;
    const t0 = now();
    MODELS.forEach((_, k) => {
      const t = now();
      sweepModel(k);
      perModel[k].push(now() - t);
    });
    totals.push(now() - t0);
  }
  const med = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  return {
    points: lambdas.length,
    models: MODELS.map(([m, o]) => (o ? `${m} ${JSON.stringify(o)}` : m)),
    runs: totals.length,
    median_ms: med(totals),
    max_ms: Math.max(...totals),
    perModel_ms: Object.fromEntries(MODELS.map(([m], k) => [m, med(perModel[k])])),
    failed_points: failed,
  };
}

/**
 * A 100-point `loadPath` of one unit flexure (exact, tip force (0, 2), λ ∈ [0, 1]): the
 * fewest `steps` (from 100 up) whose path has at least 100 points (the arclength path places
 * its own points); median ms, points returned.
 */
export function runLoadPath(loadPath, budgetMs, now) {
  const s = { model: 'exact', segments: [{ flexure: { length: 1, ei: 1 } }], loads: [{ segment: 0, at: [0, 0], force: [0, 2], moment: 0 }] };
  const count = (r) => (r.branches ?? []).reduce((n, b) => n + (b.points?.length ?? 0), 0);
  let opts;
  let r;
  for (let steps = 100; steps <= 2000; steps = Math.ceil(steps * 1.1)) {
    opts = { max: 1, steps };
    r = loadPath(s, opts);
    if (count(r) >= 100) break;
  }
  const m = measure(() => loadPath(s, opts), budgetMs, now);
  return { case: `exact, fy=2, max 1, steps ${opts.steps}`, method: r.method, points: count(r), median_ms: m.median_us / 1000, max_ms: m.max_us / 1000, calls: m.calls };
}
