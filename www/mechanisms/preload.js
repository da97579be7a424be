// @ts-check
// mechanisms.html: the stage's transverse stiffness against an axial preload (issue 29 item 2),
// the classic lesson: compression softens a guide to zero at its sway load, tension stiffens it.
// The exact model is solved at rest (no drag) under PRELOAD_POINTS preloads along the flexures
// (world x at the handle: + pulls the stage away from the ground), each warm from the one
// before; the stiffness is 1/c_yy of the probe at the handle (a guide's held angle kept). Drawn
// with the small-deflection closed form of the preset's clamped–guided flexures: k(P) =
// λ³ sin λ / (2(1 − cos λ) − λ sin λ) per flexure under compression P (λ = √(P L²/EI), zero
// at λ = π: π² EI/L² per flexure, 2π² per pair), λ³ sinh λ / (λ sinh λ − 2(cosh λ − 1)) under
// tension, 12 EI/L³ unloaded; pairs in parallel add, stages in series add compliances.
import { linePlot } from '../plot.js';
import { modelById } from '../models.js';
import { scenarioFor } from './scenario.js';

export const PRELOAD_POINTS = 21;

/** Transverse stiffness of one clamped–guided unit flexure under axial load p (tension > 0). */
export function clampedGuided(/** @type {number} */ p) {
  const l = Math.sqrt(Math.abs(p));
  if (l < 1e-4) return 12 + 1.2 * p;
  return p < 0
    ? (l ** 3 * Math.sin(l)) / (2 * (1 - Math.cos(l)) - l * Math.sin(l))
    : (l ** 3 * Math.sinh(l)) / (l * Math.sinh(l) - 2 * (Math.cosh(l) - 1));
}

/**
 * The closed form of a preset's transverse stiffness at rest under preload P (EI = L = 1), or
 * null for a preset without one. A pair carries P/2 in each flexure; in the folded design the
 * inner pair (pointing back at the ground) carries −P, the outer +P.
 * @param {string} id @param {number} P
 */
export function closedForm(id, P) {
  const pair = (/** @type {number} */ q) => 2 * clampedGuided(q / 2);
  if (id === 'fixed-guided') return clampedGuided(P);
  if (id === 'parallelogram') return pair(P);
  if (id === 'compound') return 1 / (2 / pair(P));
  if (id === 'folded') return 1 / (1 / pair(P) + 1 / pair(-P));
  return null;
}

/**
 * @param {{ run: (jobs: any[]) => Promise<any[]> }} solver
 * @param {HTMLElement} container
 * @param {(state: string) => void} onState  'running' | 'done' | 'failed: …' | 'idle'
 */
export function createPreloadPlot(solver, container, onState = () => {}) {
  const plot = linePlot(container, spec([], null));
  let token = 0;
  /** @type {{id: string, xs: number[], ks: number[]} | null} */
  let curve = null;

  function spec(/** @type {any[]} */ series, /** @type {any} */ now) {
    return {
      xLabel: 'axial preload P along the flexures (EI/L\u00b2; + tension, \u2212 compression)', yLabel: 'transverse stiffness (EI/L\u00b3)',
      ariaLabel: 'Transverse stiffness of the stage against the axial preload: exact model and the small-deflection closed form',
      series, legend: true, height: 220, points: now ? [now] : [],
    };
  }

  function draw(/** @type {any} */ p, /** @type {number} */ P) {
    if (!curve) return;
    const c = curve;
    const fine = Array.from({ length: 121 }, (_, i) => c.xs[0] + ((c.xs[c.xs.length - 1] - c.xs[0]) * i) / 120);
    const color = modelById('exact')?.color ?? 'currentColor';
    const series = [
      { id: 'exact', label: 'exact (solved at rest)', x: c.xs, y: c.ks, color, width: 2.5, marker: 'circle', line: false },
      { id: 'closed', label: 'closed form (clamped–guided beam-columns)', x: fine, y: fine.map((q) => closedForm(p.id, q) ?? NaN), color: 'var(--muted)', width: 1.5, dash: '5 4' },
    ];
    const k = closedForm(p.id, P);
    plot.update(spec(series, Number.isFinite(k) ? { x: P, y: k, label: 'now', color } : null));
    container.dataset.curve = JSON.stringify({ P: c.xs, k: c.ks, closed: c.xs.map((q) => closedForm(p.id, q)) });
  }

  /** Solve preset p's curve (once per preset), then mark preload P. @param {any} p @param {number} P */
  async function start(p, P) {
    if (!p.preload) { clear(); return; }
    if (curve?.id === p.id) { draw(p, P); onState('done'); return; }
    const my = ++token;
    onState('running');
    const max = 0.9 * p.preload.sway;
    const xs = [], ks = [];
    let previous = null;
    for (let i = 0; i < PRELOAD_POINTS; i++) {
      const q = -max + (2 * max * i) / (PRELOAD_POINTS - 1);
      const [o] = await solver.run([{ id: `preload-${i}`, scenario: scenarioFor(p, { d: [0, 0], mode: 'force', preload: q }, 'exact', undefined), previous }]);
      if (my !== token) return;
      if (!o.ok) { onState(`failed: at P = ${q.toFixed(3)}: ${o.error}`); return; }
      previous = { model: o.result.model, state: o.result.state };
      xs.push(q); ks.push(1 / o.result.probes[0].compliance[1][1]);
    }
    curve = { id: p.id, xs, ks };
    draw(p, P);
    onState('done');
  }

  function clear() {
    token++;
    curve = null;
    plot.update(spec([], null));
    delete container.dataset.curve;
    onState('idle');
  }

  return { start, clear, cancel: () => { token++; } };
}
