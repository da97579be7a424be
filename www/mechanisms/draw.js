// @ts-check
// mechanisms.html: the SVG picture. World coordinates (L, y up) map to the SVG's pixels
// (y down) at a fixed scale; the SVG scales to its box (viewBox). Ground blocks hatched,
// bodies as rounded plates (the exact model's filled, the others' outlined in their colour),
// every flexure of every model drawn in the model's style (models.js), the rest shape
// dotted, the force or reaction arrow, the compliance ellipses at the probe, the handle.
import { strokeAttrs } from '../models.js';
import { worldPoint } from './presets.js';
import { viridis } from '../stress-colours.js';

const NS = 'http://www.w3.org/2000/svg';
const PX = 360; // pixels per L
const ARROW_MAX = 0.3; // L

/** @typedef {import('./presets.js').Preset} Preset */
/** @typedef {import('../models.js').ModelDef} ModelDef */

function el(/** @type {string} */ name, /** @type {Record<string, any>} */ attrs = {}, /** @type {Element | null} */ parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) if (v != null) e.setAttribute(k, String(v));
  if (parent) parent.appendChild(e);
  return e;
}

/** The view transform of a preset: world → SVG pixels and back. */
export function viewOf(/** @type {Preset} */ p) {
  const v = p.view;
  return {
    w: (v.x1 - v.x0) * PX, h: (v.y1 - v.y0) * PX,
    X: (/** @type {number} */ x) => (x - v.x0) * PX,
    Y: (/** @type {number} */ y) => (v.y1 - y) * PX,
    /** SVG pixels → world @returns {[number, number]} */
    world: (/** @type {number} */ sx, /** @type {number} */ sy) => [v.x0 + sx / PX, v.y1 - sy / PX],
  };
}

const f1 = (/** @type {number} */ v) => (Math.round(v * 10) / 10).toString();

/** An arrow from world point a along world vector v (L), as one closed path (shaft + head). */
function arrowPath(/** @type {ReturnType<typeof viewOf>} */ V, /** @type {number[]} */ a, /** @type {number[]} */ v) {
  const x0 = V.X(a[0]), y0 = V.Y(a[1]);
  const x1 = V.X(a[0] + v[0]), y1 = V.Y(a[1] + v[1]);
  const len = Math.hypot(x1 - x0, y1 - y0);
  if (len < 3) return '';
  const ux = (x1 - x0) / len, uy = (y1 - y0) / len;
  const hl = Math.min(14, len * 0.6), hw = hl * 0.45;
  const bx = x1 - ux * hl, by = y1 - uy * hl;
  return `M${f1(x0)},${f1(y0)} L${f1(bx)},${f1(by)} M${f1(x1)},${f1(y1)} L${f1(bx - uy * hw)},${f1(by + ux * hw)} L${f1(bx + uy * hw)},${f1(by - ux * hw)} Z`;
}

/** A 1-2-5 number near x (for the ellipse scale). */
export function nice(/** @type {number} */ x) {
  const e = Math.pow(10, Math.floor(Math.log10(x)));
  const m = x / e;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * e;
}

const BINS = 32;

/**
 * @param {SVGSVGElement} svg @param {Element} defs @param {ReturnType<typeof viewOf>} V @param {any[]} models
 * @param {{toValue: (v: number) => number, top: number}} scale  |σ| (solver units) -> the scale's value; its top
 */
function drawStress(svg, defs, V, models, scale) {
  const gs = el('g', { class: 'stress-colour' }, svg);
  for (const m of models) {
    const fl = m.result?.flexures ?? [];
    if (!fl.some((/** @type {any} */ f) => f.profile?.stress)) continue;
    const a = strokeAttrs(m.def, 'drawing');
    const w = Number(a['stroke-width']) + 2.5;
    const mask = el('mask', { id: `stress-mask-${m.def.id}`, maskUnits: 'userSpaceOnUse', x: 0, y: 0, width: f1(V.w), height: f1(V.h) }, defs);
    const ds = Array.from({ length: BINS }, () => '');
    let line = '';
    for (const f of fl) {
      const st = f.profile?.stress, xs = f.shape.x, ys = f.shape.y;
      for (let j = 0; j < xs.length; j++) line += `${j ? 'L' : 'M'}${f1(V.X(xs[j]))},${f1(V.Y(ys[j]))}`;
      if (!st) continue;
      for (let j = 0; j + 1 < xs.length && j + 1 < st.length; j++) {
        const v = scale.toValue((st[j] + st[j + 1]) / 2);
        const b = Math.min(BINS - 1, Math.max(0, Math.floor((v / scale.top) * BINS)));
        ds[b] += `M${f1(V.X(xs[j]))},${f1(V.Y(ys[j]))}L${f1(V.X(xs[j + 1]))},${f1(V.Y(ys[j + 1]))}`;
      }
    }
    el('path', { d: line, fill: 'none', stroke: '#fff', 'stroke-width': w, 'stroke-linecap': 'round', 'stroke-dasharray': a['stroke-dasharray'], 'stroke-dashoffset': a['stroke-dashoffset'] }, mask);
    const g = el('g', { class: `stress-shape m-${m.def.id}${m.stale ? ' stale' : ''}`, mask: `url(#${mask.id})`, 'data-testid': `stress-${m.def.id}` }, gs);
    ds.forEach((d, b) => { if (d) el('path', { d, class: 'stress-bin', stroke: viridis((b + 0.5) / BINS), 'stroke-width': w, 'stroke-linecap': 'round', fill: 'none' }, g); });
  }
}

/**
 * Draw the picture into `svg` (its content replaced).
 * scene = { preset, models: [{def, result, stale, ellipse, probeAt}], mode, arrow: {at, v, label} | null,
 *           handle: [x, y], ellipseScale, box: {width, height} (the SVG's size, px),
 *           stress: {toValue, top} | null (colour the flexures by |σ|) }
 * result: the model's last good result (exact first), stale when its latest solve failed;
 * ellipse: {major, minor, angle} or null, drawn at probeAt.
 */
export function drawScene(/** @type {SVGSVGElement} */ svg, /** @type {any} */ scene) {
  const p = /** @type {Preset} */ (scene.preset);
  const V = viewOf(p);
  // SVG units per screen pixel: the handle and labels are sized in screen pixels (a
  // finger-sized target on a phone too). (scene.box: the SVG's size, kept by the page's
  // ResizeObserver; reading it here after the DOM writes would force a layout every frame.
  // The viewBox is fitted into the box: the smaller of the two scales.)
  const box = scene.box ?? { width: 0, height: 0 };
  const k = Math.max(V.w / Math.max(200, box.width || V.w), box.height ? V.h / box.height : 0);
  svg.setAttribute('viewBox', `0 0 ${f1(V.w)} ${f1(V.h)}`);
  svg.replaceChildren();
  const defs = el('defs', {}, svg);
  const pat = el('pattern', { id: 'mech-hatch', width: 8, height: 8, patternUnits: 'userSpaceOnUse', patternTransform: 'rotate(45)' }, defs);
  el('line', { x1: 0, y1: 0, x2: 0, y2: 8, class: 'hatch-line' }, pat);

  // ground
  const g0 = el('g', { class: 'ground' }, svg);
  for (const b of p.ground) {
    el('rect', { x: f1(V.X(b.x0)), y: f1(V.Y(b.y1)), width: f1((b.x1 - b.x0) * PX), height: f1((b.y1 - b.y0) * PX), fill: 'url(#mech-hatch)', class: 'ground-block' }, g0);
  }

  // rest shapes (dotted), from the preset's geometry
  const gr = el('g', { class: 'rest' }, svg);
  for (const f of p.flexures) {
    const basePose = f.base.body < 0 ? { x: 0, y: 0, angle: 0 } : p.bodies[f.base.body].pose;
    const a = worldPoint(basePose, f.base.at);
    const ang = basePose.angle + f.base.angle;
    el('line', { x1: f1(V.X(a[0])), y1: f1(V.Y(a[1])), x2: f1(V.X(a[0] + f.length * Math.cos(ang))), y2: f1(V.Y(a[1] + f.length * Math.sin(ang))), class: 'rest-line' }, gr);
  }

  // bodies: the reference model's filled, the others outlined
  const gb = el('g', { class: 'bodies' }, svg);
  scene.models.forEach((/** @type {any} */ m, /** @type {number} */ k) => {
    if (!m.result) return;
    m.result.bodies.forEach((/** @type {any} */ b, /** @type {number} */ i) => {
      const o = p.outline[i];
      const g = el('g', { transform: `translate(${f1(V.X(b.pose.x))} ${f1(V.Y(b.pose.y))}) rotate(${(-b.pose.angle * 180 / Math.PI).toFixed(3)})` }, gb);
      const r = Math.min(8, 0.3 * Math.min(o.x1 - o.x0, o.y1 - o.y0) * PX);
      const attrs = { x: f1(o.x0 * PX), y: f1(-o.y1 * PX), width: f1((o.x1 - o.x0) * PX), height: f1((o.y1 - o.y0) * PX), rx: f1(r) };
      if (k === 0) el('rect', { ...attrs, class: i === p.stage ? 'body stage' : 'body', 'data-body': i }, g);
      else el('rect', { ...attrs, class: `body-outline m-${m.def.id}`, stroke: m.def.color }, g);
    });
  });

  // flexures of every model, the reference first (underneath)
  const gf = el('g', { class: 'flexures' }, svg);
  for (const m of scene.models) {
    if (!m.result) continue;
    const attrs = strokeAttrs(m.def, 'drawing');
    m.result.flexures.forEach((/** @type {any} */ f, /** @type {number} */ i) => {
      const xs = f.shape.x, ys = f.shape.y;
      let d = '';
      for (let j = 0; j < xs.length; j++) d += `${j ? 'L' : 'M'}${f1(V.X(xs[j]))},${f1(V.Y(ys[j]))}`;
      el('path', { d, ...attrs, fill: 'none', 'stroke-linecap': 'round', class: `shape m-${m.def.id}${m.stale ? ' stale' : ''}`, 'data-model': m.def.id, 'data-flexure': i }, gf);
    });
  }

  // stress colouring: each model's flexures in 32 colour bins of |σ| (viridis), seen through a
  // mask of the model's own line (its dashes), so that the models stay apart
  if (scene.stress) drawStress(svg, defs, V, scene.models, scene.stress);

  // compliance ellipses at the probe (scaled)
  const ge = el('g', { class: 'ellipses' }, svg);
  for (const m of scene.models) {
    const e = m.ellipse, at = m.probeAt;
    if (!e || !at || !(e.major > 0)) continue;
    const rx = e.major * scene.ellipseScale * PX, ry = Math.max(e.minor, 0) * scene.ellipseScale * PX;
    el('ellipse', {
      cx: f1(V.X(at[0])), cy: f1(V.Y(at[1])), rx: f1(rx), ry: f1(Math.max(ry, 0.6)),
      transform: `rotate(${(-e.angle * 180 / Math.PI).toFixed(2)} ${f1(V.X(at[0]))} ${f1(V.Y(at[1]))})`,
      stroke: m.def.color, 'stroke-dasharray': m.def.line.dash || null, class: `ellipse m-${m.def.id}`, 'data-model': m.def.id,
    }, ge);
  }

  // the force (force mode) or the drive's reaction (drive mode)
  // (at most ARROW_MAX long: a larger force saturates, its value written at the tip)
  if (scene.arrow) {
    const { at, v, label } = scene.arrow;
    const n = Math.hypot(v[0], v[1]);
    const c = n > ARROW_MAX ? ARROW_MAX / n : 1;
    const w = [v[0] * c, v[1] * c];
    const d = arrowPath(V, at, w);
    const cls = scene.mode === 'drive' ? 'reaction' : 'force';
    if (d) {
      el('path', { d, class: `arrow ${cls}`, 'data-testid': `${cls === 'force' ? 'force' : 'reaction'}-arrow` }, svg);
      if (label) {
        const t = el('text', { x: f1(V.X(at[0] + w[0]) + (w[0] >= 0 ? 8 : -8)), y: f1(V.Y(at[1] + w[1]) - 6), class: `arrow-label ${cls}`, 'text-anchor': w[0] >= 0 ? 'start' : 'end', style: `font-size: ${f1(14 * k)}px; stroke-width: ${f1(3 * k)}px` }, svg);
        t.textContent = label;
      }
    }
  }

  // the handle: where the drag is (drive mode: the prescribed point)
  const h = scene.handle;
  const hg = el('g', { class: 'handle-g' }, svg);
  el('circle', { cx: f1(V.X(h[0])), cy: f1(V.Y(h[1])), r: f1(22 * k), class: 'handle-hit', 'data-testid': 'handle' }, hg);
  el('circle', { cx: f1(V.X(h[0])), cy: f1(V.Y(h[1])), r: f1(7 * k), 'stroke-width': f1(3 * k), class: `handle ${scene.mode}` }, hg);
  return V;
}
