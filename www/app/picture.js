// @ts-check
// The drawing's inputs from the state (pads, handle labels, routing points) and the badges.
import { $ } from '../dom.js';
import { MODELS } from '../models.js';
import { otherBranch, restTip } from '../tables.js';
import { fmt, show } from '../units.js';
import { pictureSegments } from './frame.js';
import { scheduleHash } from './link.js';
import { isTip, padName, pointText } from './pads.js';
import { interacting, mech, rt, state, ui } from './state.js';
import { renderStress, yieldBadges } from './stress.js';
import { renderLinear } from './linear.js';
import { renderPresentNumbers } from './presenting.js';
import * as M from '../mechanism.js';

// ---------------------------------------------------------------- rendering

export function padsForView(mm, segs) {
  const sys = state.sys;
  const pads = M.padList(mm);
  const single = pads.length === 1;
  return pads.map((pad, i) => {
    const f = M.frameOf(mm, segs, pad.point.segment);
    const anchor = f ? M.framePoint(f, pad.point.at) : [0, 0];
    const load = pad.load != null ? mm.loads[pad.load] : null;
    const F = load ? Math.hypot(load.force[0], load.force[1]) : 0;
    const name = padName(mm, pad, i);
    const tip = isTip(mm, pad.point);
    const fx = load ? load.force[0] : 0, fy = load ? load.force[1] : 0;
    return {
      anchor,
      angle: f?.angle ?? 0,
      load,
      selected: i === ui().selected && !single,
      id: tip && name === 'Tip' ? 'tip-handle' : `pad-handle-${i}`,
      forceLabel: single ? `α = ${fmt(F, 2)}` : `${name}: ${show(sys, 'force', F, sys.id === 'nondim' ? 3 : 2)}`,
      momentLabel: `m = ${show(sys, 'moment', load?.moment ?? 0, sys.id === 'nondim' ? 3 : 1)} ${sys.moment.unit}`,
      label:
        `${name === 'Tip' ? 'Tip' : name} force handle` +
        `${pad.probe != null && name !== 'Tip' ? ` (${pointText(mm, pad.point)})` : ''}: ` +
        `fx ${show(sys, 'force', fx)}, fy ${show(sys, 'force', fy)} ${sys.force.unit}`,
    };
  });
}

/** The picture's inputs at the last render (identities and values), for renderIfChanged. @type {any[] | null} */
let drawnKey = null;

/**
 * What the picture depends on, flat: the mechanism drawn and each model's entry (identity: a
 * new solve replaces them; `stale` and `outdated` are set in place), the view settings, the
 * drag and the handle-label refresh. Null before the first picture (it draws mech(), which
 * edits change in place).
 * @returns {any[] | null}
 */
function pictureKey() {
  if (!state.shownMech) return null;
  const u = ui();
  const key = [state.shownMech, state.sys, u, u.ellipseScale, u.ellipses, u.forceScale, u.forceStep, u.editPoints, u.selected, u.stressColour, JSON.stringify(u.stiffness), state.drag?.kind, state.drag?.index, rt.labelsDue, state.error];
  for (const m of MODELS) {
    const e = state.models[m.id];
    key.push(u.visible[m.id], e, e?.nd, e?.stale, e?.staleReason, e?.outdated);
  }
  return key;
}

/**
 * The frame loop's drawing: render() unless nothing the picture depends on changed since the
 * last one (a drag's frames that only post the next solve redraw the same picture: its JS,
 * style, layout and paint for nothing). Returns whether it drew.
 * @returns {boolean}
 */
export function renderIfChanged() {
  const key = pictureKey();
  if (key && drawnKey && key.length === drawnKey.length && key.every((v, i) => v === drawnKey[i])) {
    scheduleHash();
    return false;
  }
  render();
  return true;
}

export function render() {
  const mm = state.shownMech ?? mech();
  const segs = pictureSegments(mm);
  const ex = state.models.exact?.nd;
  const route = (mm.tendon?.route ?? []).map((p) => M.pointWorld(mm, segs, p));
  const probes = mm.probes.map((p) => M.pointWorld(mm, segs, p));
  rt.view.render({
    sys: state.sys,
    mech: mm,
    undeformed: M.undeformedPoses(mm),
    visible: ui().visible,
    ellipseScale: ui().ellipseScale,
    ellipseMode: ui().ellipses,
    forceScale: ui().forceScale,
    momentRange: 20 * Math.PI * ui().forceStep,
    models: state.models,
    pads: padsForView(mm, segs),
    editPoints: ui().editPoints && !!ex,
    route,
    probes,
    pointLabels: {
      route: (mm.tendon?.route ?? []).map((p, i) => `Tendon routing point ${i + 1} (${pointText(mm, p)})`),
      probe: mm.probes.map((p, i) => `Probe ${i + 1} (${pointText(mm, p)})`),
    },
    drag: state.drag,
    labelsDue: rt.labelsDue,
  });
  rt.labelsDue = false;
  renderStress();
  renderLinear(mm);
  renderPresentNumbers();
  placeBadges();
  scheduleHash();
  drawnKey = pictureKey();
}

const BADGE_CHECK_MS = 100;
const badgeCheck = { at: -1e9, timer: 0 };

/** Where the badges may go, in order: a corner of the drawing, else below it. */
const BADGE_PLACES = ['', 'at-tl', 'at-br', 'at-bl', 'below'];

/**
 * Labels never cover a handle: the badges stay where they are while no handle is under them,
 * else move to the first corner of the drawing clear of every handle (else below it).
 */
export function placeBadges() {
  // (it reads the layout: while dragging, at most every BADGE_CHECK_MS, the last one deferred)
  const now = performance.now();
  if (interacting() && now - badgeCheck.at < BADGE_CHECK_MS) {
    badgeCheck.timer ||= setTimeout(() => {
      badgeCheck.timer = 0;
      placeBadges();
    }, BADGE_CHECK_MS);
    return;
  }
  badgeCheck.at = now;
  const box = $('badges');
  if (!box.childElementCount || (getComputedStyle(box).position === 'static' && !box.dataset.place)) return;
  const handles = [...document.querySelectorAll('#view .handle')].map((h) => h.getBoundingClientRect()).filter((r) => r.width > 0);
  const clear = () => [...box.children].every((b) => {
    const r = b.getBoundingClientRect();
    return handles.every((h) => r.right < h.left - 4 || r.left > h.right + 4 || r.bottom < h.top - 4 || r.top > h.bottom + 4);
  });
  const set = (p) => {
    box.classList.remove(...BADGE_PLACES.filter(Boolean));
    if (p) box.classList.add(p);
    box.dataset.place = p;
  };
  // (the first clear place in the order: back to the top right as soon as it is clear)
  const here = box.dataset.place ?? '';
  const nowClear = here === 'below' || clear();
  for (const p of BADGE_PLACES) {
    if (p === here) {
      if (nowClear) return set(here);
      continue;
    }
    set(p);
    if (p === 'below' || clear()) return;
  }
}

export function renderBadges() {
  const out = [];
  if (state.busy) out.push('<span class="badge busy" data-testid="busy">solving…</span>');
  if (state.error?.whole) {
    const why = { 'not converged': 'no equilibrium found', 'timed out': 'solver timed out' }[state.error.reason] ?? 'input rejected';
    out.push(`<span class="badge bad">⚠ ${why}: last good picture shown</span>`);
  }
  for (const m of MODELS) {
    if (state.error?.whole) break;
    const e = state.models[m.id];
    if (!e?.nd || !ui().visible[m.id]) continue;
    if (e.stale) out.push(`<span class="badge bad">⚠ ${m.short}: ${e.staleReason ?? 'failed'}, last good shape</span>`);
    else if (e.nd.stable === false) out.push(`<span class="badge bad">⚠ ${m.short}: unstable equilibrium</span>`);
    else if (m.id !== 'exact' && otherBranch(e.nd, state.models.exact?.nd, restTip(state.shownMech ?? mech()))) out.push(`<span class="badge bad" data-testid="branch-${m.id}">≠ ${m.short}: on another branch than exact</span>`);
  }
  if (!state.error?.whole) out.push(...yieldBadges());
  const ex = state.models.exact;
  if (ex?.nd && !ex.stale && ex.nd.stable !== false) out.unshift('<span class="badge good">exact: stable</span>');
  const html = out.join('');
  const box = $('badges');
  if (box.innerHTML !== html) {
    box.innerHTML = html;
    placeBadges();
  }
}

export function probeLabels(mm) {
  const pads = M.padList(mm);
  return mm.probes.map((p, j) => {
    const hasLoad = pads[j]?.load != null;
    return `Probe ${j + 1} · ${pointText(mm, p)}${hasLoad ? ' · loaded pad' : ''}`;
  });
}

