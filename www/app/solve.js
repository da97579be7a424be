// @ts-check
// One solve round: every shown model once (the exact one first, always), each warm-started
// from its last good result unless the round is cold; then the outcomes are adopted.
import { $ } from '../dom.js';
import { MODELS } from '../models.js';
import { mechToSolver, resultToNondim } from '../units.js';
import { schedule } from './frame.js';
import { linkFailed } from './link.js';
import { panelUpdate } from './panel.js';
import { renderBadges } from './picture.js';
import { movePlotMarks, renderPlots, requestSweep } from './plots.js';
import { interacting, logRound, mech, rt, state, stats, ui } from './state.js';
import { expandView, fitView } from './world.js';
import * as M from '../mechanism.js';

// ---------------------------------------------------------------- solve

// (a warm start needs the same coordinates: the SCM modes and FEM elements are part of the key)
export const modelKey = () => `${state.sys.id}|${M.structureKey(mech())}|${ui().modelOptions.scm.modes}|${ui().modelOptions.fem.elements}`;

/**
 * Start one solve round (every shown model once, the exact always, first) for the requested
 * mechanism, warm-started from the last good result of each model. If the exact model fails
 * the whole picture is kept. At most one round is in flight; the frame loop starts the next.
 */
export function startSolve() {
  stats.solveRounds++;
  const mm = M.clone(mech());
  const sys = state.sys;
  const key = modelKey();
  const cold = state.cold;
  state.cold = false;
  const extra = M.padList(mm).filter((p) => p.probe == null).map((p) => ({ segment: p.point.segment, at: [...p.point.at] }));
  // a state restored from a link starts from the equilibria it was saved with (same branch)
  const seed = cold && state.seed?.key === key ? state.seed.q : null;
  state.seed = null;
  // the page's first round solves the exact model alone (the cheap critical one: the first
  // picture), the next frame the other models (the exact one warm, at once)
  const quick = !state.firstPicture && !seed && !state.quickDone;
  state.quickDone = true;
  const jobs = MODELS.filter((m) => m.id === 'exact' || (!quick && ui().visible[m.id])).map((m) => {
    const e = state.models[m.id];
    const warm = !cold && e?.raw && e.key === key && !e.outdated;
    return {
      id: m.id,
      scenario: mechToSolver(sys, mm, m.id, m.options, extra, ui().stiffness),
      previous: warm ? { model: e.raw.model, state: e.raw.state } : seed?.[m.id] ? { model: m.id, state: { q: seed[m.id] } } : undefined,
      critical: m.id === 'exact',
    };
  });
  stats.solves += jobs.length;
  stats.lastRoundModels = jobs.length;
  const t0 = performance.now();
  const rec = { seq: stats.solveRounds, t: t0, models: {}, solveMs: 0, roundTripMs: null, handleMs: null, panel: null, drawMs: null, ok: false };
  let h0 = 0;
  state.inFlight = true;
  const busyTimer = setTimeout(() => {
    state.busy = true;
    $('view').setAttribute('aria-busy', 'true');
    renderBadges();
  }, 250);
  rt.solver
    .run(jobs, { inPage: quick && !state.fromLink })
    .then(
      (outcomes) => {
        h0 = performance.now();
        for (const o of outcomes) {
          rec.models[o.id] = o.ms;
          rec.solveMs += o.ms || 0;
        }
        return applyOutcomes(outcomes, mm, sys, key, quick, cold);
      },
      (e) => {
        h0 = performance.now();
        // timeout (the worker has been restarted) or a broken worker: keep the picture
        const text = e?.message ?? String(e);
        for (const m of MODELS) {
          const en = state.models[m.id];
          if (en) Object.assign(en, { stale: true, staleReason: 'timed out' });
        }
        state.error = { text: `Exact: ${text}`, path: null, whole: true, reason: 'timed out' };
        state.notes = [];
        state.cold = true;
        if (!state.firstPicture && state.fromLink) linkFailed(`the link's scenario could not be solved (${text})`);
        return false;
      },
    )
    .then((ok) => {
      stats.lastSolveMs = performance.now() - t0;
      stats.maxSolveMs = Math.max(stats.maxSolveMs, stats.lastSolveMs);
      stats.roundMs.push(Math.round(stats.lastSolveMs * 100) / 100);
      if (stats.roundMs.length > 240) stats.roundMs.shift();
      state.inFlight = false;
      clearTimeout(busyTimer);
      state.busy = false;
      $('view').removeAttribute('aria-busy');
      if (state.track) state.track.fails = ok ? 0 : state.track.fails + 1;
      // the first round was the exact model alone (the first picture): the others right
      // after it is drawn (the frame loop starts them in the next frame)
      if (quick && ok) state.followUp = true;
      // (the first picture's panel waits for the other models, right after: a cheaper first frame)
      rec.panel = quick && ok ? null : panelUpdate();
      if (interacting()) movePlotMarks();
      else renderPlots();
      schedule();
      rec.ok = !!ok;
      rec.roundTripMs = performance.now() - t0;
      rec.handleMs = performance.now() - h0;
      logRound(rec);
      rt.undrawn = rec;
    });
}

/** @param {any} mm @returns {number} the size of its loads (forces, moments, tension) */
const loadSize = (mm) => Math.hypot(...mm.loads.flatMap((l) => [l.force[0], l.force[1], l.moment]), mm.tendon?.tension ?? 0);

/** @param {any} mm @returns {string} the mechanism with its load values left out */
const structureKey = (mm) => JSON.stringify({
  ...mm,
  loads: mm.loads.map((l) => ({ ...l, force: null, moment: null })),
  tendon: mm.tendon ? { ...mm.tendon, tension: null } : null,
});

/**
 * The solver's messages as the page's notes: one per model, `short` (one line) and `text`.
 * A snap-through is only reported where the equilibrium jumped under a small change of load
 * (a warm round, the loads within 10 % (or two key steps) of the previous round's); nothing
 * about a model's range at zero load (there is nothing to be out of range of).
 * @param {{ model: string, text: string }[]} notes  @param {any} mm  the mechanism solved
 * @param {any} prev  the previous round's @param {boolean} cold
 * @returns {{ model: string, short: string, text: string }[]}
 */
export function modelNotes(notes, mm, prev, cold) {
  const size = loadSize(mm);
  // (and only the loads changed: another length, EI or geometry is another mechanism)
  let small = !cold && !!prev && prev.loads.length === mm.loads.length && structureKey(prev) === structureKey(mm);
  if (small) {
    const d = Math.hypot(
      ...mm.loads.flatMap((l, i) => [l.force[0] - prev.loads[i].force[0], l.force[1] - prev.loads[i].force[1], l.moment - prev.loads[i].moment]),
      (mm.tendon?.tension ?? 0) - (prev.tendon?.tension ?? 0),
    );
    small = d <= Math.max(0.1 * size, 2 * ui().forceStep);
  }
  const out = [];
  for (const n of notes) {
    const parts = n.text.split(/;\s+/).filter(Boolean);
    const kept = parts.filter((t) => {
      if (/^snap-through/.test(t)) return small;
      if (/past its range|is coarse here/.test(t)) return size > 0;
      return true;
    });
    if (!kept.length) continue;
    const text = kept.join('; ');
    const first = kept[0];
    const short = (/^snap-through/.test(first)
      ? 'snap-through: the equilibrium jumped'
      : (first.startsWith(`${n.model} `) ? first.slice(n.model.length + 1).replace(/^is /, '') : first).split(/[:(]/)[0].trim()) + (kept.length > 1 ? ' …' : '');
    out.push({ model: n.model, short, text });
  }
  return out;
}

export const pathOf = (text) => /^([A-Za-z_][\w.[\]]*): /.exec(text)?.[1] ?? null;

/**
 * @param {any[]} outcomes  solve-jobs.js outcomes, in job order
 * @param {any} mm  the mechanism solved
 * @param {any} sys  its unit system
 * @param {string} key  units + structure
 * @param {boolean} [quick]  the page's first round (the exact model alone)
 * @returns {boolean} the exact model succeeded
 */
export function applyOutcomes(outcomes, mm, sys, key, quick = false, cold = false) {
  if (sys !== state.sys) return true; // units switched meanwhile: a new cold solve is queued
  const failures = [];
  const notes = [];
  const markStale = (id, reason) => {
    const e = state.models[id];
    if (e) Object.assign(e, { stale: true, staleReason: reason });
  };
  for (const o of outcomes) {
    const m = MODELS.find((x) => x.id === o.id);
    let failure = o.ok ? null : o.error;
    let reason = o.reason;
    let nd = null;
    if (o.ok) {
      nd = resultToNondim(sys, o.result);
      const t = nd.tip;
      if (!t || ![t.x, t.y, t.angle].every(Number.isFinite)) {
        failure = 'the solver returned a non-finite tip pose';
        reason = 'not converged';
      }
    }
    if (failure) {
      if (reason === 'skipped') continue;
      failures.push({ model: m, text: failure, reason, field: o.field ?? null });
      markStale(m.id, reason);
      if (m.id === 'exact') for (const x of MODELS) markStale(x.id, reason);
      continue;
    }
    // the probes the page added at load points that are not probes (drag tracking, plots)
    nd.extraProbes = nd.probes.slice(mm.probes.length);
    nd.probes = nd.probes.slice(0, mm.probes.length);
    state.models[m.id] = { raw: o.result, nd, key, stale: false, outdated: false, ms: o.ms };
    if (o.result.message) notes.push({ model: m.short, text: o.result.message });
  }
  const exactOk = !failures.some((f) => f.model.id === 'exact');
  if (exactOk) {
    state.shownMech = mm;
    for (const m of MODELS) {
      if (!ui().visible[m.id] && state.models[m.id]) state.models[m.id].outdated = true;
    }
  }
  if (failures.length) {
    const text = failures.map((f) => `${f.model.short}: ${f.text}`).join(' · ');
    // the offending field: the solver's `field` when it gives one, else read from its message
    state.error = { text, path: failures[0].field ?? pathOf(failures[0].text), whole: !exactOk, reason: failures[0].reason };
  } else {
    state.error = null;
  }
  // the notes describe the state on screen: none while it is an error's last good picture
  state.notes = exactOk ? modelNotes(notes, mm, state.solvedMech, cold) : [];
  if (exactOk) state.solvedMech = mm;
  if (exactOk && !state.drag) {
    if (state.fitPending) {
      fitView({ scales: state.fitPending === 'fit+scales' });
      state.fitPending = null;
    } else if (state.expandPending) {
      expandView();
      state.expandPending = false;
    }
  }
  if (!state.firstPicture && exactOk) state.firstPicture = true;
  // ready (for the tests): the first picture with every shown model
  if (exactOk && !quick && document.body.dataset.ready !== 'true') document.body.dataset.ready = 'true';
  if (exactOk && !quick) requestSweep();
  else if (!state.firstPicture && state.fromLink) linkFailed(`the link's scenario could not be solved (${failures[0]?.text ?? 'no result'})`);
  return exactOk;
}

