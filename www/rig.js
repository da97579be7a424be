// The flexure rig page (paper 002, Sections 3a, 4, 5): statics of the double flexure–rigid-body
// system under two actuators, live; trajectory tracking runs in a worker (rig-worker.js).
// Everything from the solver is SI (m, N, rad); the page shows mm, N and degrees.

import init, { rigDefaults, rigStatics, linkageCurve, version } from './pkg/flexlab.js';
import { linePlot } from './plot.js';
import { initPageTheme } from './theme.js';

initPageTheme();

const $ = (id) => document.getElementById(id);
const MM = 1000;
const DEG = 180 / Math.PI;

const FF = {
  hinge: { label: 'Idealised hinges', short: 'hinges', color: 'var(--c-hinge)' },
  flexure: { label: 'Flexures, quasi-static', short: 'flexure q-s', color: 'var(--c-flexure)' },
  flexure_dynamic: { label: 'Flexures, dynamic', short: 'flexure dyn.', color: 'var(--c-flexdyn)' },
};
const FF_ORDER = ['hinge', 'flexure', 'flexure_dynamic'];

const TRAJ = {
  circle: (d) => ({ kind: 'circle', centre: d.circle_centre, radius: 0.025, period: 5 }),
  line: () => ({ kind: 'line', x: 1.0, amplitude: 0.2, period: 13 }),
};

let D = null; // rigDefaults()
let P = null; // params
const state = {
  rods: [0.1341, 0.1001],
  last: null, // last good statics
  stale: false,
  view: null, // world box {x0, x1, y0, y1} of the main view (m)
  overlay: null, // {demand: [[x,y]], achieved: [[x,y]], color, i}
  results: {}, // key -> {result, ms, steps}
  order: [],
  trajKind: 'circle',
  run: null, // {id, keys}
  play: { playing: false, key: null, i: 0, t0: 0, simT0: 0, raf: 0 },
};
let solveRaf = 0;
let worker = null;
let runId = 0;
const plots = {};

// ------------------------------------------------------------------ formatting

function fmt(v, d = 2) {
  if (!Number.isFinite(v)) return '–';
  return v.toFixed(d).replace('-', '−');
}

/** A length in m, shown in the unit that suits it. */
export function fmtLen(m) {
  const a = Math.abs(m);
  if (!Number.isFinite(a)) return '–';
  if (a === 0) return '0';
  if (a >= 1e-3) return `${(m * 1e3).toPrecision(3)} mm`;
  if (a >= 1e-6) return `${(m * 1e6).toPrecision(3)} µm`;
  if (a >= 1e-9) return `${(m * 1e9).toPrecision(3)} nm`;
  return `${(m * 1e12).toPrecision(3)} pm`;
}

// ------------------------------------------------------------------ geometry

const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
/** Point at (u, v) in the frame [x, y, θ]. */
function at(frame, u, v) {
  const c = Math.cos(frame[2]);
  const s = Math.sin(frame[2]);
  return [frame[0] + u * c - v * s, frame[1] + u * s + v * c];
}
/** Rectangle u ∈ [u0, u1], v ∈ [v0, v1] in `frame`, as 4 world points. */
function rect(frame, u0, u1, v0, v1) {
  return [at(frame, u0, v0), at(frame, u1, v0), at(frame, u1, v1), at(frame, u0, v1)];
}

/**
 * The scene for a statics result, as primitives in world coordinates (m). Widths given as
 * `w` are in metres with a floor in px (`minPx`) so thin parts stay visible at any zoom.
 */
function buildScene(r) {
  const p = P;
  const base0 = [0, 0, 0];
  const base1 = r.frames[1]; // flexure 2 base (on body 1)
  const body1 = r.frames[0]; // flexure 1 tip = start of body 1
  const body2 = r.frames[2]; // flexure 2 tip = start of body 2
  const L1 = p.clamp[0] + p.body_length[0];
  const L2 = p.clamp[1] + p.body_length[1];
  const hc = 0.013; // clamp half height
  const hb = 0.0095; // profile half height
  const hh = 0.009; // actuator housing half height
  const housing = 0.11; // housing length (schematic)
  const items = [];
  const poly = (pts, cls, extra = {}) => items.push({ t: 'poly', pts, cls, ...extra });
  const line = (a, b, cls, w, minPx, extra = {}) => items.push({ t: 'line', a, b, cls, w, minPx, ...extra });
  const circle = (c, r0, cls, minPx, extra = {}) => items.push({ t: 'circle', c, r: r0, cls, minPx, ...extra });

  // Ground: a post holding flexure 1's clamp, and a base under actuator 1.
  const post = rect(base0, -p.clamp[0] - 0.014, -p.clamp[0], -0.045, 0.032);
  poly(post, 'clamp');
  items.push({ t: 'hatch', a: at(base0, -p.clamp[0] - 0.014, -0.045), b: at(base0, -p.clamp[0] - 0.014, 0.032), side: -1, cls: 'ground' });
  poly(rect(base0, -p.clamp[0], 0, -hc, hc), 'clamp');
  const h1a = p.rod_offset[0] - housing;
  const h1b = p.rod_offset[0];
  items.push({ t: 'hatch', a: at(base0, h1a - 0.01, -p.lv[0] - hh - 0.004), b: at(base0, h1b + 0.01, -p.lv[0] - hh - 0.004), side: 1, cls: 'ground' });
  poly(rect(base0, h1a, h1b, -p.lv[0] - hh, -p.lv[0] + hh), 'housing');

  // Actuator 2's housing rides on body 1, hung from its profile by two struts.
  const h2a = p.rod_offset[1] - housing;
  const h2b = p.rod_offset[1];
  for (const u of [h2a + 0.015, h2b - 0.015]) line(at(base1, u, -p.lv[1] + hh), at(base1, u, -hb), 'bracket', 0.006, 2, { moving: true });

  // Body 1: clamp, profile, clamp for flexure 2, and the bracket down to its link pin P1.
  poly(rect(body1, p.clamp[0], L1 - p.clamp[1], -hb, hb), 'body', { moving: true, label: 'body 1' });
  poly(rect(body1, 0, p.clamp[0], -hc, hc), 'clamp', { moving: true });
  poly(rect(body1, L1 - p.clamp[1], L1, -hc, hc), 'clamp', { moving: true });
  const P1 = r.linkage[2];
  line(at(body1, p.clamp[0] - p.l2[0], -hc), P1, 'bracket', 0.007, 2.5, { moving: true });
  poly(rect(base1, h2a, h2b, -p.lv[1] - hh, -p.lv[1] + hh), 'housing', { moving: true });

  // Body 2.
  poly(rect(body2, p.clamp[1], L2, -hb, hb), 'body', { moving: true, label: 'body 2' });
  poly(rect(body2, 0, p.clamp[1], -hc, hc), 'clamp', { moving: true });
  const P2 = r.linkage[3];
  line(at(body2, p.clamp[1] - p.l2[1], -hc), P2, 'bracket', 0.007, 2.5, { moving: true });

  // Flexures (centre lines from the solver) and their undeformed reference lines.
  items.push({ t: 'path', pts: [at(base0, 0, 0), at(base0, p.flexure_length, 0)], cls: 'undeformed', minPx: 1, inset: true });
  items.push({ t: 'path', pts: [at(base1, 0, 0), at(base1, p.flexure_length, 0)], cls: 'undeformed', minPx: 1, inset: true, moving: true });
  for (const s of r.shapes) {
    items.push({ t: 'path', pts: s.x.map((x, i) => [x, s.y[i]]), cls: 'flexure', w: 0.0012, minPx: 2.5, moving: true });
  }

  // Actuators: rods (to R) and links (R → P), with pins.
  const R1 = r.linkage[0];
  const R2 = r.linkage[1];
  line(at(base0, p.rod_offset[0], -p.lv[0]), R1, 'rod', 0.005, 3);
  line(at(base1, p.rod_offset[1], -p.lv[1]), R2, 'rod', 0.005, 3, { moving: true });
  line(R1, P1, 'link', 0.005, 2.5, { moving: true });
  line(R2, P2, 'link', 0.005, 2.5, { moving: true });
  for (const q of [R1, P1, R2, P2]) circle(q, 0.004, 'pin', 2.8, { moving: true });

  // Centres of mass.
  for (const [k, f] of [[0, body1], [1, body2]]) {
    items.push({ t: 'com', c: at(f, p.com_along[k], -p.com_below[k]), r: 0.009, minPx: 5, moving: true });
  }

  // End point.
  items.push({ t: 'end', c: [r.end[0], r.end[1]], moving: true });

  // Labels: `view` 'main' or 'inset'.
  const label = (q, text, cls, anchor, dx, dy, view, moving = true) => items.push({ t: 'text', at: q, text, cls, anchor, dx, dy, view, moving });
  label(at(base0, h1a, -p.lv[0] - hh - 0.012), 'actuator 1', 'label small', 'start', 0, 12, 'main', false);
  label(at(base1, h2a, -p.lv[1] - hh - 0.012), 'actuator 2', 'label small', 'start', 0, 12, 'main');
  label(at(body1, L1 * 0.5, hb + 0.03), 'body 1', 'label small', 'middle', 0, 4, 'main');
  label(at(body2, L2 * 0.55, hb + 0.03), 'body 2', 'label small', 'middle', 0, 4, 'main');
  label(r.end, 'end', 'label', 'end', -4, -10, 'main');
  label(R1, 'R₁', 'label small', 'middle', 0, -9, 'inset');
  label(P1, 'P₁', 'label small', 'start', 8, 4, 'inset');
  label(R2, 'R₂', 'label small', 'middle', 0, -9, 'inset');
  label(P2, 'P₂', 'label small', 'start', 8, 4, 'inset');
  return items;
}

/** World bounding box of the scene (plus overlay), m. */
function sceneBox(items, overlay) {
  let x0 = Infinity; let x1 = -Infinity; let y0 = Infinity; let y1 = -Infinity;
  const take = (q) => {
    if (q[0] < x0) x0 = q[0];
    if (q[0] > x1) x1 = q[0];
    if (q[1] < y0) y0 = q[1];
    if (q[1] > y1) y1 = q[1];
  };
  for (const it of items) {
    if (it.pts) it.pts.forEach(take);
    if (it.a) { take(it.a); take(it.b); }
    if (it.c) take(it.c);
  }
  if (overlay) overlay.demand.forEach(take);
  return { x0, x1, y0, y1 };
}

// ------------------------------------------------------------------ rendering

const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
const pts2 = (pts, map) => pts.map((q) => { const m = map(q); return `${m[0].toFixed(1)},${m[1].toFixed(1)}`; }).join(' ');

/** SVG markup of `items` under `map` (world m -> px) with `k` px per m. */
function renderItems(items, map, k, { labels = 'main', small = false } = {}) {
  const out = [];
  const width = (it) => Math.max(it.minPx ?? 1, (it.w ?? 0) * k);
  for (const it of items) {
    const mv = it.moving ? ' moving' : '';
    switch (it.t) {
      case 'poly':
        out.push(`<polygon class="${it.cls}${mv}" points="${pts2(it.pts, map)}"/>`);
        break;
      case 'path':
        out.push(`<polyline class="${it.cls}${mv}" points="${pts2(it.pts, map)}" style="stroke-width:${width(it).toFixed(2)}px"/>`);
        break;
      case 'line': {
        const a = map(it.a);
        const b = map(it.b);
        out.push(`<line class="${it.cls}${mv}" x1="${a[0].toFixed(1)}" y1="${a[1].toFixed(1)}" x2="${b[0].toFixed(1)}" y2="${b[1].toFixed(1)}" style="stroke-width:${width(it).toFixed(2)}px"/>`);
        break;
      }
      case 'circle': {
        const c = map(it.c);
        const r = Math.max(it.minPx ?? 2, it.r * k);
        out.push(`<circle class="${it.cls}${mv}" cx="${c[0].toFixed(1)}" cy="${c[1].toFixed(1)}" r="${r.toFixed(2)}"/>`);
        break;
      }
      case 'hatch': {
        const a = map(it.a);
        const b = map(it.b);
        const dx = b[0] - a[0];
        const dy = b[1] - a[1];
        const len = Math.hypot(dx, dy);
        if (len < 1) break;
        const ux = dx / len;
        const uy = dy / len;
        // normal pointing to the requested side
        const nx = -uy * it.side;
        const ny = ux * it.side;
        const step = small ? 7 : 6;
        const hl = small ? 7 : 6;
        let d = `M${a[0].toFixed(1)},${a[1].toFixed(1)}L${b[0].toFixed(1)},${b[1].toFixed(1)}`;
        for (let s = 0; s <= len; s += step) {
          const x = a[0] + ux * s;
          const y = a[1] + uy * s;
          d += `M${x.toFixed(1)},${y.toFixed(1)}l${(nx * hl - ux * hl * 0.6).toFixed(1)},${(ny * hl - uy * hl * 0.6).toFixed(1)}`;
        }
        out.push(`<path class="${it.cls}" d="${d}"/>`);
        break;
      }
      case 'com': {
        const c = map(it.c);
        const r = Math.max(it.minPx, it.r * k);
        const x = c[0].toFixed(1);
        const y = c[1].toFixed(1);
        out.push(`<g class="com moving"><circle class="com-ring" cx="${x}" cy="${y}" r="${r.toFixed(1)}"/>`
          + `<path class="com-fill" d="M${x},${y}h${r.toFixed(1)}a${r.toFixed(1)},${r.toFixed(1)} 0 0,0 ${(-r).toFixed(1)},${(-r).toFixed(1)}zM${x},${y}h${(-r).toFixed(1)}a${r.toFixed(1)},${r.toFixed(1)} 0 0,0 ${r.toFixed(1)},${r.toFixed(1)}z"/></g>`);
        break;
      }
      case 'end': {
        const c = map(it.c);
        const r = small ? 6 : 7;
        out.push(`<g class="end-mark moving"${small ? '' : ' data-testid="end-mark"'} data-x="${it.c[0]}" data-y="${it.c[1]}"><circle class="end" cx="${c[0].toFixed(1)}" cy="${c[1].toFixed(1)}" r="${r}"/>`
          + `<path class="end" d="M${(c[0] - r - 3).toFixed(1)},${c[1].toFixed(1)}h${2 * r + 6}M${c[0].toFixed(1)},${(c[1] - r - 3).toFixed(1)}v${2 * r + 6}"/>`
          + `<circle class="end-dot" cx="${c[0].toFixed(1)}" cy="${c[1].toFixed(1)}" r="2"/></g>`);
        break;
      }
      case 'text': {
        if (!labels || (it.view && it.view !== labels)) break;
        const c = map(it.at);
        out.push(`<text class="${it.cls}${mv}" x="${(c[0] + (it.dx ?? 0)).toFixed(1)}" y="${(c[1] + (it.dy ?? 0)).toFixed(1)}" text-anchor="${it.anchor ?? 'start'}">${esc(it.text)}</text>`);
        break;
      }
      default:
    }
  }
  return out.join('');
}

function overlayMarkup(ov, map) {
  if (!ov) return '';
  const out = [];
  out.push(`<polyline class="demand" data-testid="demand-path" points="${pts2(ov.demand, map)}"/>`);
  if (ov.achieved?.length) {
    const n = ov.i == null ? ov.achieved.length : ov.i + 1;
    out.push(`<polyline class="achieved" points="${pts2(ov.achieved.slice(0, n), map)}" style="stroke:${ov.color}"/>`);
  }
  if (ov.i != null) {
    const d = map(ov.demand[ov.i]);
    out.push(`<circle class="demand-dot" cx="${d[0].toFixed(1)}" cy="${d[1].toFixed(1)}" r="3"/>`);
    const a = map(ov.achieved[ov.i]);
    out.push(`<circle class="achieved-dot" cx="${a[0].toFixed(1)}" cy="${a[1].toFixed(1)}" r="5" style="stroke:${ov.color}"/>`);
  }
  return out.join('');
}

function niceLength(target) {
  const mag = 10 ** Math.floor(Math.log10(target));
  for (const f of [5, 2, 1]) if (f * mag <= target) return f * mag;
  return mag;
}

function drawMain(items) {
  const svg = $('rig');
  const W = Math.max(240, Math.round(svg.parentElement.clientWidth || 600));
  const H = Math.round(Math.min(540, Math.max(200, W * 0.46)));
  const box = sceneBox(items, state.overlay);
  // Keep the view unless the arm leaves it or shrinks well inside it (no jitter while dragging).
  const pad = 0.07;
  const fitted = () => {
    const bw = box.x1 - box.x0;
    const bh = box.y1 - box.y0;
    const cx = (box.x0 + box.x1) / 2;
    const cy = (box.y0 + box.y1) / 2;
    const k = Math.max((bw * (1 + 2 * pad)) / W, (bh * (1 + 2 * pad)) / H);
    return { x0: cx - (k * W) / 2, x1: cx + (k * W) / 2, y0: cy - (k * H) / 2, y1: cy + (k * H) / 2, W, H };
  };
  let v = state.view;
  const inside = v && v.W === W && v.H === H
    && box.x0 >= v.x0 && box.x1 <= v.x1 && box.y0 >= v.y0 && box.y1 <= v.y1;
  const big = v && Math.max((box.x1 - box.x0) / (v.x1 - v.x0), (box.y1 - box.y0) / (v.y1 - v.y0)) > 0.62;
  if (!inside || !big) v = state.view = fitted();
  const k = W / (v.x1 - v.x0);
  const map = (q) => [(q[0] - v.x0) * k, (v.y1 - q[1]) * k];

  let m = `<rect x="0" y="0" width="${W}" height="${H}" fill="none"/>`;
  m += overlayMarkup(state.overlay, map);
  m += renderItems(items, map, k, { labels: W >= 420 ? 'main' : false });
  // Gravity arrow (top right).
  const gx = W - 22;
  m += `<g aria-hidden="true"><line class="gravity" x1="${gx}" y1="14" x2="${gx}" y2="44"/><path class="gravity-head" d="M${gx - 5},40L${gx + 5},40L${gx},50z"/>`
    + `<text class="label" x="${gx - 9}" y="30" text-anchor="end">g</text></g>`;
  // Scale bar (bottom left), a round number of mm about a sixth of the width.
  const L = niceLength((v.x1 - v.x0) / 6);
  const px = L * k;
  m += `<g class="scale" data-testid="scale-bar" data-mm="${L * MM}"><line class="scalebar" x1="12" y1="${H - 14}" x2="${(12 + px).toFixed(1)}" y2="${H - 14}"/>`
    + `<line class="scalebar" x1="12" y1="${H - 19}" x2="12" y2="${H - 9}"/><line class="scalebar" x1="${(12 + px).toFixed(1)}" y1="${H - 19}" x2="${(12 + px).toFixed(1)}" y2="${H - 9}"/>`
    + `<text class="label" x="${(12 + px / 2).toFixed(1)}" y="${H - 22}" text-anchor="middle">${+(L * MM).toFixed(3)} mm</text></g>`;
  svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
  svg.setAttribute('class', `rig-svg${state.stale ? ' stale' : ''}`);
  // keep <title>/<desc>
  const keep = [...svg.querySelectorAll(':scope > title, :scope > desc')].map((n) => n.outerHTML).join('');
  svg.innerHTML = keep + m;
}

function drawInset(items, svgId, frame, scaleId) {
  const svg = $(svgId);
  const W = Math.max(120, Math.round(svg.parentElement.clientWidth || 300));
  // Window in the flexure's base frame (m): the flexure, its clamps, rod end and link.
  const u0 = -0.08;
  const u1 = 0.1;
  const v0 = -0.1;
  const v1 = 0.045;
  const k = W / (u1 - u0);
  const H = Math.round((v1 - v0) * k);
  const c = Math.cos(frame[2]);
  const s = Math.sin(frame[2]);
  const map = (q) => {
    const dx = q[0] - frame[0];
    const dy = q[1] - frame[1];
    const u = dx * c + dy * s;
    const w = -dx * s + dy * c;
    return [(u - u0) * k, (v1 - w) * k];
  };
  let m = renderItems(items, map, k, { labels: 'inset', small: true });
  const L = 0.02;
  m += `<g><line class="scalebar" x1="10" y1="${H - 10}" x2="${(10 + L * k).toFixed(1)}" y2="${H - 10}"/>`
    + `<text class="label small" x="${(10 + (L * k) / 2).toFixed(1)}" y="${H - 15}" text-anchor="middle">20 mm</text></g>`;
  svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
  svg.setAttribute('class', `rig-svg${state.stale ? ' stale' : ''}`);
  svg.innerHTML = m;
  const mag = k / (W / (state.view.x1 - state.view.x0));
  $(scaleId).textContent = `(×${mag.toFixed(1)})`;
}

function draw() {
  const r = state.last;
  if (!r) return;
  const items = buildScene(r);
  drawMain(items);
  drawInset(items, 'inset-1', [0, 0, 0], 'inset-1-scale');
  drawInset(items, 'inset-2', r.frames[1], 'inset-2-scale');
}

// ------------------------------------------------------------------ statics

function setBadges() {
  const b = $('badges');
  const r = state.last;
  if (!r) { b.innerHTML = ''; return; }
  if (state.stale) b.innerHTML = '<span class="badge bad">no equilibrium: last good pose shown</span>';
  else if (!r.stable) b.innerHTML = '<span class="badge bad">unstable equilibrium</span>';
  else b.innerHTML = '';
}

function readouts(r, ms) {
  $('out-x').textContent = fmt(r.end[0] * MM, 2);
  $('out-y').textContent = fmt(r.end[1] * MM, 2);
  $('out-t1').textContent = fmt(r.frames[0][2] * DEG, 3);
  $('out-t2').textContent = fmt(r.frames[2][2] * DEG, 3);
  $('out-bend2').textContent = fmt(r.flexure_tips[1][2] * DEG, 3);
  $('out-f1').textContent = fmt(r.forces[0], 2);
  $('out-f2').textContent = fmt(r.forces[1], 2);
  const st = $('out-stable');
  st.textContent = r.stable ? 'stable' : 'unstable';
  st.className = r.stable ? 'good' : 'bad';
  $('out-energy').textContent = fmt(r.energy * 1e3, 3);
  if (ms != null) $('out-ms').textContent = ms.toFixed(ms < 10 ? 2 : 1);
}

function solveNow() {
  const rods = state.rods.slice();
  const t0 = performance.now();
  let r = null;
  let err = null;
  try {
    r = rigStatics(P, rods, state.last);
  } catch (e) {
    err = e;
    try {
      r = rigStatics(P, rods, null); // cold start
      err = null;
    } catch (e2) {
      err = e2;
    }
  }
  const ms = performance.now() - t0;
  const box = $('rig-error');
  if (r) {
    state.last = r;
    state.stale = false;
    box.hidden = true;
    readouts(r, ms);
  } else {
    state.stale = true;
    box.hidden = false;
    box.textContent = `No equilibrium for l01 = ${fmt(rods[0] * MM, 1)} mm, l02 = ${fmt(rods[1] * MM, 1)} mm: ${err?.message ?? err}. The last good pose is shown.`;
  }
  setBadges();
  draw();
}

function requestSolve() {
  if (!solveRaf) solveRaf = requestAnimationFrame(() => { solveRaf = 0; solveNow(); });
}

function setRods(rods, { fromUser = false, source = null } = {}) {
  state.rods = rods;
  for (const k of [0, 1]) {
    const mm = +(rods[k] * MM).toFixed(3);
    const range = $(`l0${k + 1}-range`);
    const num = $(`l0${k + 1}-num`);
    if (source !== range) range.value = String(mm);
    if (source !== num) { num.value = String(+mm.toFixed(1)); num.removeAttribute('aria-invalid'); }
  }
  if (fromUser) stopPlay({ clearCursor: true });
  requestSolve();
}

function bindRod(k) {
  const range = $(`l0${k + 1}-range`);
  const num = $(`l0${k + 1}-num`);
  range.addEventListener('input', () => {
    const rods = state.rods.slice();
    rods[k] = Number(range.value) / MM;
    setRods(rods, { fromUser: true, source: range });
  });
  const fromNum = () => {
    const v = Number(num.value);
    const ok = num.value.trim() !== '' && Number.isFinite(v) && v >= Number(num.min) && v <= Number(num.max);
    num.setAttribute('aria-invalid', ok ? 'false' : 'true');
    if (!ok) return;
    const rods = state.rods.slice();
    rods[k] = v / MM;
    setRods(rods, { fromUser: true, source: num });
  };
  num.addEventListener('input', fromNum);
  num.addEventListener('change', fromNum);
}

// ------------------------------------------------------------------ trajectory runs

function selectedKeys() {
  return FF_ORDER.filter((k) => document.querySelector(`input[name="ff"][value="${k}"]`).checked);
}

function runOptions(key) {
  return {
    trajectory: TRAJ[state.trajKind](D),
    dt: Number($('dt').value),
    scheme: $('scheme').value,
    feedforward: key,
    simulation: $('sim').value,
  };
}

function setRunning(on) {
  $('run').disabled = on;
  $('cancel').disabled = !on;
  $('progress').hidden = !on;
  document.querySelector('.trajectory').setAttribute('aria-busy', on ? 'true' : 'false');
}

function status(text, bad = false) {
  const s = $('run-status');
  s.textContent = text;
  s.classList.toggle('bad', bad);
}

function ensureWorker() {
  if (worker) return worker;
  worker = new Worker(new URL('./rig-worker.js', import.meta.url), { type: 'module' });
  worker.onmessage = onWorkerMessage;
  worker.onerror = (e) => {
    status(`Worker error: ${e.message ?? e}`, true);
    setRunning(false);
    state.run = null;
  };
  return worker;
}

function startRun() {
  const keys = selectedKeys();
  if (!keys.length) { status('Tick at least one feedforward model.', true); return; }
  stopPlay({ clearCursor: true });
  const id = ++runId;
  const trajKind = document.querySelector('input[name="traj"]:checked').value;
  state.trajKind = trajKind;
  state.results = {};
  state.order = keys;
  state.run = { id, keys, t0: performance.now(), sim: $('sim').value, dt: Number($('dt').value) };
  setRunning(true);
  $('progress').value = 0;
  status(`Running ${FF[keys[0]].label.toLowerCase()}… 0 %`);
  ensureWorker().postMessage({
    type: 'run',
    id,
    params: P,
    chunk: 25,
    runs: keys.map((key) => ({ key, options: runOptions(key) })),
  });
}

function cancelRun() {
  if (!state.run) return;
  worker?.postMessage({ type: 'cancel', id: state.run.id });
  status('Cancelling…');
}

function onWorkerMessage(ev) {
  const msg = ev.data;
  if (msg.type === 'ready') return;
  if (!state.run || msg.id !== state.run.id) return;
  switch (msg.type) {
    case 'progress':
      $('progress').value = msg.overall;
      status(`Running ${FF[msg.key].label.toLowerCase()} (${msg.run + 1}/${state.run.keys.length})… ${Math.round(msg.fraction * 100)} %`);
      break;
    case 'run-done':
      state.results[msg.key] = { result: msg.result, ms: msg.ms, steps: msg.steps };
      showResults();
      break;
    case 'done': {
      const ms = performance.now() - state.run.t0;
      const n = state.run.keys.length;
      setRunning(false);
      $('progress').value = 1;
      const msgs = Object.values(state.results).map((r) => r.result.message).filter(Boolean);
      status(`Done: ${n} run${n > 1 ? 's' : ''} of ${state.results[state.run.keys[0]]?.steps ?? '?'} steps in ${(ms / 1000).toFixed(2)} s.${msgs.length ? ` ${msgs.join(' ')}` : ''}`);
      state.run = null;
      showFrame(0); // the arm at the start of the run, ready to play
      break;
    }
    case 'cancelled':
      setRunning(false);
      status('Cancelled.');
      state.run = null;
      break;
    case 'error':
      setRunning(false);
      status(`Run failed (${msg.key ? FF[msg.key].label : 'worker'}): ${msg.message}`, true);
      state.run = null;
      break;
    default:
  }
}

// ------------------------------------------------------------------ linkage (Fig. 7)

/** The single flexure driven through its linkage: θf and FA against l0 (paper 002 Fig. 7). */
function drawLinkage() {
  let curve;
  try {
    curve = linkageCurve(null, { from: 0.0566, to: 0.1666, steps: 44 });
  } catch (e) {
    $('plot-link-angle').textContent = `Linkage curve failed: ${e.message}`;
    return;
  }
  const l0 = curve.map((c) => c.extension * MM);
  linePlot($('plot-link-angle'), {
    title: 'Tip angle θf against rod extension l0 (Fig. 7a)', xLabel: 'l0 (mm)', yLabel: 'θf (deg)',
    series: [{ id: 'theta', label: 'flexure model', x: l0, y: curve.map((c) => (c.tip_angle * 180) / Math.PI), color: '#1f6feb', width: 2.2 }],
  });
  linePlot($('plot-link-force'), {
    title: 'Actuator force FA against rod extension l0 (Fig. 7b)', xLabel: 'l0 (mm)', yLabel: 'FA (N)',
    series: [{ id: 'force', label: 'flexure model', x: l0, y: curve.map((c) => c.force), color: '#d1242f', width: 2.2 }],
  });
}

// ------------------------------------------------------------------ result plots

function tableRow(key, r) {
  const res = r.result;
  const cell = (m, col) => `<td data-col="${col}" data-m="${m}">${fmtLen(m)}</td>`;
  return `<tr data-ff="${key}"><th scope="row"><span class="swatch" style="background:${FF[key].color}"></span>${FF[key].short}</th>`
    + `${cell(res.max_error[0], 'max-dx')}${cell(res.max_error[1], 'max-dy')}${cell(Math.hypot(res.rms_error[0], res.rms_error[1]), 'rms')}`
    + `<td class="col-time">${(r.ms / 1000).toFixed(2)} s</td></tr>`;
}

function showResults() {
  const keys = state.order.filter((k) => state.results[k]);
  if (!keys.length) return;
  $('traj-results').hidden = false;
  document.querySelector('#err-table tbody').innerHTML = keys.map((k) => tableRow(k, state.results[k])).join('');

  // Play selector.
  const sel = $('play-run');
  const prev = sel.value;
  sel.innerHTML = keys.map((k) => `<option value="${k}">${FF[k].label}</option>`).join('');
  if (keys.includes(prev)) sel.value = prev;
  const first = state.results[keys[0]].result;
  const ts = $('time');
  ts.max = String(first.t.length - 1);
  if (Number(ts.value) > first.t.length - 1) ts.value = '0';
  drawPlots();
  setOverlay(sel.value, null);
  draw();
}

function plotSpec(keys, pick, { title, yLabel, log = false }) {
  return {
    title,
    xLabel: 't (s)',
    yLabel,
    yScale: log ? 'log' : 'linear',
    series: keys.map((k) => {
      const res = state.results[k].result;
      return { id: k, label: FF[k].label, x: res.t, y: pick(res).map((v) => (log ? Math.abs(v) : v)), color: FF[k].color, width: k === 'hinge' ? 2 : 2.2, dash: k === 'flexure_dynamic' ? '6 4' : false };
    }),
  };
}

function drawPlots() {
  const keys = state.order.filter((k) => state.results[k]);
  const log = $('log-err').checked;
  const put = (id, spec) => {
    if (plots[id]) plots[id].update(spec);
    else plots[id] = linePlot($(id), spec);
  };
  put('plot-dx', plotSpec(keys, (r) => r.error.map((e) => e[0] * MM), { title: 'Δx(t): end-point error in x', yLabel: log ? '|Δx| (mm)' : 'Δx (mm)', log }));
  put('plot-dy', plotSpec(keys, (r) => r.error.map((e) => e[1] * MM), { title: 'Δy(t): end-point error in y', yLabel: log ? '|Δy| (mm)' : 'Δy (mm)', log }));

  const first = state.results[keys[0]].result;
  const circle = state.trajKind === 'circle';
  put('plot-path', {
    title: 'End-point path: demanded and achieved',
    xLabel: 'x (mm)',
    yLabel: 'y (mm)',
    equal: circle,
    maxHeight: 380,
    series: [
      { id: 'demand', label: 'demand', x: first.demand.map((q) => q[0] * MM), y: first.demand.map((q) => q[1] * MM), color: 'var(--c-demand)', dash: '5 4', width: 1.4 },
      ...keys.map((k) => {
        const res = state.results[k].result;
        return { id: k, label: FF[k].label, x: res.end.map((q) => q[0] * MM), y: res.end.map((q) => q[1] * MM), color: FF[k].color, width: 2, dash: k === 'flexure_dynamic' ? '6 4' : false };
      }),
    ],
  });
  put('plot-l01', plotSpec(keys, (r) => r.rods.map((q) => q[0] * MM), { title: 'Rod extension l01(t) (feedforward)', yLabel: 'l01 (mm)' }));
  put('plot-l02', plotSpec(keys, (r) => r.rods.map((q) => q[1] * MM), { title: 'Rod extension l02(t) (feedforward)', yLabel: 'l02 (mm)' }));
  put('plot-forces', {
    title: 'Actuator forces FA1 (solid), FA2 (dashed)',
    xLabel: 't (s)',
    yLabel: 'F (N)',
    series: keys.flatMap((k) => {
      const res = state.results[k].result;
      return [
        { id: `${k}-1`, label: `${FF[k].short}: FA1`, x: res.t, y: res.forces.map((f) => f[0]), color: FF[k].color, width: 2 },
        { id: `${k}-2`, label: `${FF[k].short}: FA2`, x: res.t, y: res.forces.map((f) => f[1]), color: FF[k].color, width: 1.6, dash: true },
      ];
    }),
  });
  updateCursors();
}

function updateCursors() {
  const i = state.overlay?.i;
  for (const id of ['plot-dx', 'plot-dy', 'plot-l01', 'plot-l02', 'plot-forces']) {
    const p = plots[id];
    if (!p) continue;
    const svg = p.element.querySelector('svg');
    let c = svg.querySelector('.t-cursor');
    if (i == null) { c?.remove(); continue; }
    const key = state.overlay.key;
    const t = state.results[key]?.result.t[i];
    if (t == null || !p.scale) continue;
    if (!c) {
      c = document.createElementNS('http://www.w3.org/2000/svg', 'line');
      c.setAttribute('class', 't-cursor');
      c.style.stroke = 'var(--muted)';
      c.style.strokeWidth = '1px';
      svg.appendChild(c);
    }
    const X = p.scale.sx(t);
    c.setAttribute('x1', X);
    c.setAttribute('x2', X);
    c.setAttribute('y1', p.scale.top);
    c.setAttribute('y2', p.scale.top + p.scale.ph);
  }
}

// ------------------------------------------------------------------ playback

function setOverlay(key, i) {
  const r = state.results[key]?.result;
  if (!r) { state.overlay = null; return; }
  state.overlay = { key, demand: r.demand, achieved: r.end, color: FF[key].color, i };
}

function showFrame(i) {
  const key = $('play-run').value;
  const r = state.results[key]?.result;
  if (!r) return;
  i = Math.max(0, Math.min(r.t.length - 1, i));
  state.play.i = i;
  $('time').value = String(i);
  $('time-out').textContent = `t = ${r.t[i].toFixed(2)} s`;
  setOverlay(key, i);
  setRods(r.rods[i].slice());
  if (solveRaf) { cancelAnimationFrame(solveRaf); solveRaf = 0; }
  solveNow();
  updateCursors();
}

function playFrame(now) {
  const pl = state.play;
  if (!pl.playing) return;
  const key = $('play-run').value;
  const r = state.results[key]?.result;
  if (!r) { stopPlay(); return; }
  const dt = r.t.length > 1 ? r.t[1] - r.t[0] : 0.01;
  const simT = pl.simT0 + ((now - pl.t0) / 1000) * Number($('play-speed').value);
  const i = Math.round((simT - r.t[0]) / dt);
  if (i >= r.t.length - 1) {
    showFrame(r.t.length - 1);
    stopPlay();
    return;
  }
  showFrame(i);
  pl.raf = requestAnimationFrame(playFrame);
}

function startPlay() {
  const key = $('play-run').value;
  const r = state.results[key]?.result;
  if (!r) return;
  const pl = state.play;
  let i = Number($('time').value);
  if (i >= r.t.length - 1) i = 0;
  pl.playing = true;
  pl.simT0 = r.t[i];
  pl.t0 = performance.now();
  $('play').textContent = '❚❚ Pause';
  $('play').setAttribute('aria-pressed', 'true');
  showFrame(i);
  pl.raf = requestAnimationFrame(playFrame);
}

function stopPlay({ clearCursor = false } = {}) {
  const pl = state.play;
  pl.playing = false;
  cancelAnimationFrame(pl.raf);
  $('play').textContent = '▶ Play';
  $('play').setAttribute('aria-pressed', 'false');
  if (clearCursor && state.overlay) {
    state.overlay.i = null;
    updateCursors();
  }
}

// ------------------------------------------------------------------ start

async function main() {
  await init();
  drawLinkage();
  D = rigDefaults();
  P = D.params;
  document.documentElement.dataset.flexlab = version();
  bindRod(0);
  bindRod(1);
  $('nominal').addEventListener('click', () => setRods(D.nominal_rods.slice(), { fromUser: true }));
  $('run').addEventListener('click', startRun);
  $('cancel').addEventListener('click', cancelRun);
  $('log-err').addEventListener('change', () => { if (Object.keys(state.results).length) drawPlots(); });
  $('play').addEventListener('click', () => (state.play.playing ? stopPlay() : startPlay()));
  $('time').addEventListener('input', () => { stopPlay(); showFrame(Number($('time').value)); });
  $('play-run').addEventListener('change', () => {
    stopPlay();
    const i = Number($('time').value);
    showFrame(i);
  });
  for (const r of document.querySelectorAll('input[name="traj"]')) {
    r.addEventListener('change', () => status('Trajectory changed: press Run.'));
  }
  let rw = 0;
  new ResizeObserver(() => {
    const w = $('rig').parentElement.clientWidth;
    if (w !== rw) { rw = w; state.view = null; draw(); }
  }).observe($('rig').parentElement);
  setRods(D.nominal_rods.slice());
  solveNow();
  ensureWorker();
  document.body.dataset.ready = 'true';
}

main().catch((e) => {
  const box = $('rig-error');
  box.hidden = false;
  box.textContent = `Could not start the solver: ${e?.message ?? e}`;
  console.error(e);
});
