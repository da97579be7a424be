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
  return { calls: times.length, median_us: q(0.5), p90_us: q(0.9), min_us: times[0] };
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
