// @ts-check
// SVG drawing of the mechanism view. Pure presentation: it draws what it is given.
// World coordinates are non-dimensional (lengths in L), y up. The world window is set by the
// page (setWorld) and stays fixed while the user drags, so that shapes do not jump.
import { MODELS } from './models.js';
import { niceStep } from './mechanism.js';

const NS = 'http://www.w3.org/2000/svg';

/** viewBox size (the aspect ratio of the drawing). */
export const VB_W = 1000;
export const VB_H = 960;
export const ASPECT = VB_W / VB_H;

const n2 = (v) => (Math.round(v * 100) / 100).toString();

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

// The values this module last wrote, per element: a redraw compares with them instead of
// reading the DOM back (getAttribute / style reads were a fifth of a drag frame's script). Only
// draw.js writes these attributes and the display of these elements.
/** @type {WeakMap<Element, Record<string, string>>} */
const written = new WeakMap();
/** @type {WeakMap<Element, string>} */
const displayed = new WeakMap();

function set(e, attrs) {
  let w = written.get(e);
  if (!w) written.set(e, (w = {}));
  for (const k in attrs) {
    const s = String(attrs[k]);
    if (w[k] !== s) {
      w[k] = s;
      e.setAttribute(k, s);
    }
  }
}

const show = (e, on) => {
  const d = on ? '' : 'none';
  if (displayed.get(e) === d) return;
  displayed.set(e, d);
  if (e.style.display !== d) e.style.display = d;
};

/** The box of a one-line label at (x, y) (central baseline), from its character count. */
function labelBox(x, y, anchor, n, size) {
  const w = n * 0.62 * size, h = 1.2 * size;
  const x0 = anchor === 'end' ? x - w : anchor === 'middle' ? x - w / 2 : x;
  return { x0, x1: x0 + w, y0: y - h / 2, y1: y + h / 2 };
}

/** Does the segment (x0, y0)–(x1, y1) cross the box b (Liang–Barsky clipping)? */
function segHitsBox(b, x0, y0, x1, y1) {
  let t0 = 0, t1 = 1;
  const dx = x1 - x0, dy = y1 - y0;
  for (const [p, q] of [[-dx, x0 - b.x0], [dx, b.x1 - x0], [-dy, y0 - b.y0], [dy, b.y1 - y0]]) {
    if (p === 0) {
      if (q < 0) return false;
    } else {
      const r = q / p;
      if (p < 0) { if (r > t1) return false; if (r > t0) t0 = r; } else { if (r < t0) return false; if (r < t1) t1 = r; }
    }
  }
  return true;
}

/** How many segments of the polylines (flat [x, y, x, y, …] arrays) cross the box. */
function crossings(b, polylines) {
  let n = 0;
  for (const p of polylines) for (let i = 2; i < p.length; i += 2) if (segHitsBox(b, p[i - 2], p[i - 1], p[i], p[i + 1])) n++;
  return n;
}

/** Keep a point inside a world window (with a margin as a fraction of its width). */
export function clampToWorld(win, p, margin = 0.008) {
  const m = margin * (win.x1 - win.x0);
  return {
    x: Math.min(win.x1 - m, Math.max(win.x0 + m, p.x)),
    y: Math.min(win.y1 - m, Math.max(win.y0 + m, p.y)),
  };
}

/** Keep a list of child elements in step with a count (reuse, create, remove at the end). */
function syncList(list, n, make) {
  while (list.length < n) list.push(make(list.length));
  while (list.length > n) list.pop().remove();
  return list;
}

function arrowHeadPath(tipX, tipY, dirX, dirY, len, half) {
  const bx = tipX - dirX * len, by = tipY - dirY * len;
  const px = -dirY, py = dirX;
  return `M${n2(tipX)} ${n2(tipY)}L${n2(bx + px * half)} ${n2(by + py * half)}L${n2(bx - px * half)} ${n2(by - py * half)}Z`;
}

export function createView(svg) {
  set(svg, { viewBox: `0 0 ${VB_W} ${VB_H}`, preserveAspectRatio: 'xMidYMid meet' });
  let world = { x0: -1.2, x1: 1.3, y0: -1.2, y1: 1.2 };
  let S = 400, ox = 0, oy = 0;
  const sx = (x) => ox + (x - world.x0) * S;
  const sy = (y) => oy + (world.y1 - y) * S;

  const defs = el('defs', {}, svg);
  const clip = el('clipPath', { id: 'world-clip' }, defs);
  el('rect', { x: 0, y: 0, width: VB_W, height: VB_H }, clip);
  const clampClip = el('clipPath', { id: 'clamp-clip', clipPathUnits: 'userSpaceOnUse' }, defs);
  const clampClipRect = el('rect', {}, clampClip);

  el('rect', { x: 0, y: 0, width: VB_W, height: VB_H, class: 'bg' }, svg);
  const gGrid = el('g', { class: 'grid', 'aria-hidden': 'true' }, svg);
  const gAxes = el('g', { class: 'axes', 'aria-hidden': 'true' }, svg);
  const gLabels = el('g', { class: 'tick-labels', 'aria-hidden': 'true' }, svg);
  const gScene = el('g', { 'clip-path': 'url(#world-clip)' }, svg);
  // the tick labels and axis names over the scene (with a halo: style.css), under the handles
  svg.appendChild(gLabels);

  const undeformed = el('path', { class: 'undeformed', 'data-testid': 'undeformed' }, gScene);
  const bones = el('path', { class: 'bones', 'aria-hidden': 'true' }, gScene);
  const clamp = el('g', { class: 'clamp', 'data-testid': 'clamp', 'aria-hidden': 'true' }, gScene);
  const clampFill = el('rect', { class: 'clamp-fill' }, clamp);
  const clampHatch = el('path', { class: 'hatch-line', 'clip-path': 'url(#clamp-clip)' }, clamp);
  const clampWall = el('line', { class: 'clamp-wall' }, clamp);

  // per model: ellipses (one per probe), shape, tip marker
  const gEll = el('g', { class: 'ellipses' }, gScene);
  const gShapes = el('g', { class: 'shapes' }, gScene);
  // the page's overlays along the shapes (stress colouring: app/stress.js), over the shapes
  const gOverlay = el('g', { class: 'shape-overlay', 'aria-hidden': 'true' }, gScene);
  const gTendon = el('g', { class: 'tendon-layer', 'aria-hidden': 'true' }, gScene);
  const tendonPath = el('path', { class: 'tendon', 'data-testid': 'tendon', id: 'tendon' }, gTendon);
  const tendonDots = [];
  const gTips = el('g', { class: 'tips' }, gScene);
  const gProbes = el('g', { class: 'probe-marks', 'aria-hidden': 'true' }, gScene);
  const probeMarks = [];
  // the exact ellipses' axis ratios (one label per probe, beyond the far end of the major axis)
  const gEllLabels = el('g', { class: 'ellipse-labels', 'aria-hidden': 'true' }, gScene);
  const ellLabels = [];
  const parts = {};
  for (const m of MODELS) {
    parts[m.id] = {
      ellGroup: el('g', { class: `model-ellipses m-${m.id}`, 'data-testid': `ellipse-${m.id}`, id: `ellipse-${m.id}` }, gEll),
      ellipses: [],
      path: el('path', { class: `shape m-${m.id}`, 'data-testid': `shape-${m.id}`, id: `shape-${m.id}`, d: '' }, gShapes),
      tip: el('circle', { class: `tip m-${m.id}`, r: 0 }, gTips),
    };
  }

  // loads: force arrow + moment arc per pad
  const gLoads = el('g', { class: 'loads', 'aria-hidden': 'true' }, gScene);
  const loadParts = [];
  const makeLoad = (i) => {
    const gForce = el('g', { class: 'force', id: `force-${i}`, 'data-testid': `force-${i}` }, gLoads);
    const gMoment = el('g', { class: 'moment', id: `moment-${i}`, 'data-testid': `moment-${i}` }, gLoads);
    return {
      gForce,
      line: el('line', { class: 'force-line' }, gForce),
      head: el('path', { class: 'force-head' }, gForce),
      label: el('text', { class: 'force-label' }, gForce),
      gMoment,
      arc: el('path', { class: 'moment-arc' }, gMoment),
      mhead: el('path', { class: 'moment-head' }, gMoment),
      mlabel: el('text', { class: 'moment-label' }, gMoment),
      remove() { gForce.remove(); gMoment.remove(); },
    };
  };

  // draggable, focusable handles (outside the clip so that the ring is never cut)
  const gHandles = el('g', { class: 'handles' }, svg);
  const padHandles = [];
  const makeHandle = (kind, i, cls, label) => {
    const h = el('g', {
      class: `handle ${cls}`,
      tabindex: '0',
      role: 'button',
      'data-kind': kind,
      'data-index': String(i),
      'aria-roledescription': kind === 'pad' ? 'draggable force handle' : 'draggable point',
      'aria-label': label,
      'aria-describedby': kind === 'pad' ? 'handle-help' : 'point-help',
    }, gHandles);
    el('circle', { class: 'handle-ring', r: 0 }, h);
    el('circle', { class: 'handle-hit', r: 0 }, h);
    if (kind === 'pad') el('circle', { class: 'handle-knob', r: 0 }, h);
    else el('rect', { class: 'handle-knob' }, h);
    sizeHandle(h);
    return h;
  };
  const routeHandles = [];
  const probeHandles = [];

  // CSS px -> viewBox units, updated on resize so text and handles keep a fixed on-screen size
  let k = 1;
  let units = null;
  let last = null;

  function sizeHandle(h) {
    const kind = h.dataset.kind;
    const ring = h.querySelector('.handle-ring'), hit = h.querySelector('.handle-hit'), knob = h.querySelector('.handle-knob');
    set(hit, { r: n2((kind === 'pad' ? 22 : 16) * k) });
    if (kind === 'pad') {
      set(knob, { r: n2(8 * k) });
      set(ring, { r: n2(14 * k) });
    } else {
      const a = (kind === 'probe' ? 6 : 5) * k;
      set(knob, { x: n2(-a), y: n2(-a), width: n2(2 * a), height: n2(2 * a), transform: kind === 'probe' ? 'rotate(45)' : '' });
      set(ring, { r: n2(12 * k) });
    }
  }

  // rect: the ResizeObserver's content box (no layout read); else measured (forces a layout)
  function measure(rect = null) {
    const w = rect?.width || svg.clientWidth || svg.getBoundingClientRect().width;
    const h = rect?.height || svg.clientHeight || svg.getBoundingClientRect().height;
    if (!w || !h) return;
    inv = null;
    // with "meet" the scale is the smaller ratio
    // (full screen, the presentation layout: type, handles and markers at the presenter scale)
    // (the presentation layout: its presenter scale --ps, app/presenting.js)
    const ps = svg.closest('.presenting') ? Number(getComputedStyle(svg).getPropertyValue('--ps')) || 1.6 : 1;
    k = Math.max(VB_W / w, VB_H / h) * ps;
    svg.style.setProperty('--k', k);
    set(gLabels, { 'font-size': n2(12 * k) });
    set(gLoads, { 'font-size': n2(13 * k) });
    set(gEllLabels, { 'font-size': n2(12 * k) });
    for (const m of MODELS) set(parts[m.id].tip, { r: n2(3.5 * k) });
    for (const h of [...padHandles, ...routeHandles, ...probeHandles]) sizeHandle(h);
    if (units) drawGrid(units);
    if (last) render(last);
  }

  function setWorld(win) {
    world = { ...win };
    const w = world.x1 - world.x0, h = world.y1 - world.y0;
    S = Math.min(VB_W / w, VB_H / h);
    ox = (VB_W - w * S) / 2;
    oy = (VB_H - h * S) / 2;
    if (units) drawGrid(units);
    if (last) render(last);
  }

  function drawGrid(sys) {
    units = sys;
    gGrid.replaceChildren();
    gAxes.replaceChildren();
    gLabels.replaceChildren();
    const f = sys.length.factor; // display units per L
    const majorShown = niceStep(((world.x1 - world.x0) * f) / 5);
    const mantissa = Math.round(majorShown / 10 ** Math.floor(Math.log10(majorShown)));
    const major = majorShown / f;
    const minor = major / (mantissa === 2 ? 4 : 5);
    const eps = 1e-9 * major;
    const isMajor = (v) => Math.abs(v / major - Math.round(v / major)) < 1e-6;
    // one path per kind of line, not one element per line: every repaint and layout of the
    // drawing walks fewer objects. Same pixels: the vertical lines (which never cross each
    // other) under the horizontal ones, as when they were drawn one by one.
    const dir = (horizontal) => {
      let dMinor = '', dMajor = '';
      const lo = horizontal ? world.y0 : world.x0, hi = horizontal ? world.y1 : world.x1;
      for (let i = Math.ceil(lo / minor); i * minor <= hi + eps; i++) {
        const v = i * minor;
        const seg = horizontal ? `M0 ${n2(sy(v))}H${VB_W}` : `M${n2(sx(v))} 0V${VB_H}`;
        if (isMajor(v)) dMajor += seg;
        else dMinor += seg;
      }
      if (dMinor) el('path', { d: dMinor, class: 'minor' }, gGrid);
      if (dMajor) el('path', { d: dMajor, class: 'major' }, gGrid);
    };
    dir(false);
    dir(true);
    // axes through the origin
    el('path', { d: `M0 ${n2(sy(0))}H${VB_W}M${n2(sx(0))} 0V${VB_H}`, class: 'axis' }, gAxes);
    const pad = 4 * k;
    const label = (text, x, y, anchor, base) => {
      const t = el('text', { x: n2(x), y: n2(y), 'text-anchor': anchor, 'dominant-baseline': base }, gLabels);
      t.textContent = text;
      return t;
    };
    const fmtTick = (v) => {
      const d = Math.round(v * f * 1000) / 1000;
      return (Object.is(d, -0) ? 0 : d).toString().replace('-', '−');
    };
    for (let i = Math.ceil(world.x0 / major); i * major <= world.x1 + eps; i++) {
      if (i === 0) continue;
      label(fmtTick(i * major), sx(i * major), VB_H - pad, 'middle', 'text-after-edge');
    }
    for (let i = Math.ceil(world.y0 / major); i * major <= world.y1 + eps; i++) {
      if (i === 0) continue;
      label(fmtTick(i * major), pad, sy(i * major), 'start', 'central');
    }
    const y0 = Math.min(VB_H - 20 * k, Math.max(20 * k, sy(0)));
    const x0 = Math.min(VB_W - 40 * k, Math.max(30 * k, sx(0)));
    label(`x [${sys.axisUnit}]`, VB_W - pad, y0 - pad, 'end', 'text-after-edge').classList.add('axis-name');
    label(`y [${sys.axisUnit}]`, x0 + pad, pad, 'start', 'text-before-edge').classList.add('axis-name');
  }

  const polyD = (xs, ys, d = '') => {
    for (let i = 0; i < xs.length; i++) d += `${d === '' || i === 0 ? 'M' : 'L'}${n2(sx(xs[i]))} ${n2(sy(ys[i]))}`;
    return d;
  };

  function drawClamp(base) {
    const W = world.x1 - world.x0;
    const h = 0.068 * W * S, dpt = 0.028 * W * S;
    set(clamp, { transform: `translate(${n2(sx(base.x))} ${n2(sy(base.y))}) rotate(${n2((-base.angle * 180) / Math.PI)})` });
    set(clampFill, { x: n2(-dpt), y: n2(-h), width: n2(dpt), height: n2(2 * h) });
    set(clampClipRect, { x: n2(-dpt), y: n2(-h), width: n2(dpt), height: n2(2 * h) });
    const step = (2 * h) / 8.5;
    let d = '';
    for (let y = -h - step; y < h + step; y += step) d += `M0 ${n2(y - step)}L${n2(-0.86 * dpt)} ${n2(y + 0.5 * step)}`;
    set(clampHatch, { d });
    set(clampWall, { x1: 0, y1: n2(-h), x2: 0, y2: n2(h) });
  }

  function drawLoad(lp, pad, frame, obstacles = []) {
    const F = pad.load;
    const a = pad.anchor;
    const fx = F ? F.force[0] : 0, fy = F ? F.force[1] : 0, m = F ? F.moment : 0;
    const s = frame.forceScale;
    const rawHead = { x: a[0] + s * fx, y: a[1] + s * fy };
    // the head, its handle's ring (14 px) and the ring's stroke stay inside the window (issue 16.13:
    // at the top edge the head was drawn on the border, half cut off)
    const W = world.x1 - world.x0;
    const head = clampToWorld(world, rawHead, Math.max(0.008, (18 * k) / (S * W)));
    const ax = sx(a[0]), ay = sy(a[1]), hx = sx(head.x), hy = sy(head.y);
    const len = Math.hypot(hx - ax, hy - ay);
    lp.gForce.classList.toggle('clipped', head.x !== rawHead.x || head.y !== rawHead.y);
    lp.gForce.classList.toggle('selected', !!pad.selected);
    if (len > 1e-6 && Number.isFinite(len)) {
      const ux = (hx - ax) / len, uy = (hy - ay) / len;
      const hl = Math.min(14 * k, len * 0.6);
      show(lp.gForce, true);
      set(lp.line, { x1: n2(ax), y1: n2(ay), x2: n2(hx - ux * hl * 0.8), y2: n2(hy - uy * hl * 0.8) });
      set(lp.head, { d: arrowHeadPath(hx, hy, ux, uy, hl, hl * 0.42) });
      // the pad's label beside the arrow, on the side (or beyond its handle) where it crosses the
      // fewest shape and ellipse strokes (issue 16.13: pad labels ran across the ellipses)
      const text = pad.forceLabel ?? '';
      const mx = (ax + hx) / 2, my = (ay + hy) / 2, px = uy, py = -ux;
      const side = (f) => (px * f >= 0 ? 'start' : 'end');
      const cands = [
        { x: mx + px * 14 * k, y: my + py * 14 * k, anchor: side(1) },
        { x: mx - px * 14 * k, y: my - py * 14 * k, anchor: side(-1) },
        { x: hx + ux * 24 * k, y: hy + uy * 24 * k, anchor: Math.abs(ux) < 0.3 ? 'middle' : ux > 0 ? 'start' : 'end' },
        { x: mx + px * 34 * k, y: my + py * 34 * k, anchor: side(1) },
        { x: mx - px * 34 * k, y: my - py * 34 * k, anchor: side(-1) },
      ];
      let best = cands[0], bestN = Infinity;
      for (const c of cands) {
        const b = labelBox(c.x, c.y, c.anchor, text.length, 13 * k);
        const out = b.x0 < 0 || b.y0 < 0 || b.x1 > VB_W || b.y1 > VB_H ? 1e6 : 0;
        const n = out + crossings(b, obstacles);
        if (n < bestN) [best, bestN] = [c, n];
        if (n === 0) break;
      }
      set(lp.label, { x: n2(best.x), y: n2(best.y), 'text-anchor': best.anchor, 'dominant-baseline': 'central' });
      if (lp.label.textContent !== text) lp.label.textContent = text;
    } else {
      show(lp.gForce, false);
    }
    // moment: a curved arrow around the point, sweep growing with |m| relative to the scale
    if (Math.abs(m) > 1e-12 && Number.isFinite(m)) {
      show(lp.gMoment, true);
      const theta = pad.angle ?? 0;
      const r = Math.max(0.044 * (world.x1 - world.x0) * S, 26 * k);
      const rel = Math.abs(m) / frame.momentRange;
      const sweep = Math.sign(m) * Math.min(1.6 * Math.PI, Math.PI / 3 + rel * 1.25 * Math.PI);
      const a0 = theta - sweep / 2, a1 = theta + sweep / 2;
      const pt = (ang) => [ax + r * Math.cos(ang), ay - r * Math.sin(ang)];
      const [x0, y0] = pt(a0);
      const hl = 12 * k;
      const endAng = a1 - (Math.sign(m) * (hl * 0.7)) / r;
      let d = `M${n2(x0)} ${n2(y0)}`;
      for (let i = 1; i <= 32; i++) {
        const [x, y] = pt(a0 + ((endAng - a0) * i) / 32);
        d += `L${n2(x)} ${n2(y)}`;
      }
      set(lp.arc, { d });
      const [ex, ey] = pt(a1);
      const tx = -Math.sin(a1) * Math.sign(m), ty = -Math.cos(a1) * Math.sign(m);
      set(lp.mhead, { d: arrowHeadPath(ex, ey, tx, ty, hl, hl * 0.42) });
      const lr = r + 10 * k;
      const c = Math.cos(theta), sn = Math.sin(theta);
      set(lp.mlabel, {
        x: n2(ax + lr * c),
        y: n2(ay - lr * sn),
        'text-anchor': c > 0.35 ? 'start' : c < -0.35 ? 'end' : 'middle',
        'dominant-baseline': sn > 0.35 ? 'text-after-edge' : sn < -0.35 ? 'text-before-edge' : 'central',
      });
      if (lp.mlabel.textContent !== pad.momentLabel) lp.mlabel.textContent = pad.momentLabel;
    } else {
      show(lp.gMoment, false);
    }
    return [hx, hy];
  }

  /**
   * frame = {
   *   sys, mech (of the picture), undeformed: [{start, end}], visible: {id: bool},
   *   ellipseScale (non-dim force), forceScale (L per EI/L²), momentRange (EI/L),
   *   models: {id: {nd: resultToNondim(...), stale: bool} | undefined},
   *   pads: [{ anchor: [x, y], angle, load: {force, moment} | null, selected, forceLabel,
   *            momentLabel, id, label }],
   *   editPoints: bool, route: [[x, y]] (exact), probes: [[x, y]] (exact), drag: {kind, index} | null,
   *   labelsDue: bool (during a drag: update the handles' accessible labels in this frame),
   *   ellipseMode: 'true' | 'sqrt' | 'off' (true scale, square-root scale, hidden)
   * }
   */
  function render(frame) {
    last = frame;
    if (frame.sys !== units) drawGrid(frame.sys);
    drawClamp(frame.mech.base);
    // undeformed chain
    const u = frame.undeformed;
    if (u.length) {
      const xs = [u[0].start.x, ...u.map((p) => p.end.x)], ys = [u[0].start.y, ...u.map((p) => p.end.y)];
      set(undeformed, { d: polyD(xs, ys) });
    }
    const ex = frame.models.exact;
    // phalanges (rigid links) of the exact model, as wide translucent bars
    let bd = '';
    if (ex?.nd && frame.visible.exact) {
      for (const s of ex.nd.segments) if (s.kind === 'rigid') bd = polyD(s.shape.x, s.shape.y, bd === '' ? '' : bd + ' ');
    }
    set(bones, { d: bd || 'M0 0', 'stroke-width': n2(Math.max(0.6 * S, 6 * k)) });
    show(bones, !!bd);

    const nProbes = frame.mech.probes.length;
    const mode = frame.ellipseMode ?? 'true';
    /** the strokes a pad label should not cross: shapes and ellipses, viewBox coordinates @type {number[][]} */
    const obstacles = [];
    /** @type {{ cx: number, cy: number, x: number, y: number, anchor: string, text: string }[]} */
    const ratioLabels = [];
    for (const m of MODELS) {
      const p = parts[m.id];
      const entry = frame.models[m.id];
      const visible = !!(frame.visible[m.id] && entry && entry.nd);
      for (const e of [p.path, p.tip]) show(e, visible);
      show(p.ellGroup, visible && mode !== 'off');
      p.path.classList.toggle('stale', !!(entry && entry.stale));
      p.path.classList.toggle('unstable', !!(entry && entry.nd && entry.nd.stable === false));
      syncList(p.ellipses, visible ? Math.min(nProbes, entry.nd.probes.length) : p.ellipses.length, (j) =>
        el('ellipse', { class: `ellipse m-${m.id}`, id: `ellipse-${m.id}-${j}`, 'data-testid': `ellipse-${m.id}-${j}`, rx: 0, ry: 0 }, p.ellGroup));
      if (!visible) continue;
      const nd = entry.nd;
      let d = '';
      /** @type {number[]} */
      const poly = [];
      for (const sh of nd.segments) {
        const xs = sh.shape.x, ys = sh.shape.y;
        for (let i = 0; i < xs.length; i++) {
          d += `${d === '' ? 'M' : 'L'}${n2(sx(xs[i]))} ${n2(sy(ys[i]))}`;
          poly.push(sx(xs[i]), sy(ys[i]));
        }
      }
      obstacles.push(poly);
      set(p.path, { d });
      if (nd.tip) set(p.tip, { cx: n2(sx(nd.tip.x)), cy: n2(sy(nd.tip.y)) });
      p.ellipses.forEach((e, j) => {
        const pr = nd.probes[j];
        const ell = pr?.ellipse;
        const ok = pr?.position && ell && [ell.major, ell.minor, ell.angle].every(Number.isFinite);
        show(e, ok);
        if (!ok) return;
        // true scale: the displacement δ = C f itself; √ scale: a drawn radius √(δ L) (L = 1:
        // the drawing is in L), so that a thin ellipse's minor axis shows (the ratio is printed)
        const dMaj = Math.abs(ell.major) * frame.ellipseScale, dMin = Math.abs(ell.minor) * frame.ellipseScale;
        const rx = (mode === 'sqrt' ? Math.sqrt(dMaj) : dMaj) * S;
        const ry = (mode === 'sqrt' ? Math.sqrt(dMin) : dMin) * S;
        if (m.id === 'exact' && mode !== 'off') {
          const ratio = Math.abs(ell.minor) > 1e-9 * Math.abs(ell.major) ? Math.abs(ell.major / ell.minor) : Infinity;
          const ca = Math.cos(ell.angle), sa = Math.sin(ell.angle);
          const cx = sx(pr.position[0]), cy = sy(pr.position[1]);
          // beyond the upper end of the major axis (the axis names and ticks are at the bottom and
          // the left; the text runs away from the ellipse), 10 px clear of its stroke
          const sgn = sa > 1e-9 || (Math.abs(sa) <= 1e-9 && ca > 0) ? 1 : -1;
          const r = Math.min(rx, 40 * VB_W) + 10 * k;
          ratioLabels.push({
            cx,
            cy,
            x: cx + sgn * ca * r,
            y: cy - sgn * sa * r - 6 * k,
            anchor: sgn * ca < -0.2 ? 'end' : sgn * ca > 0.2 ? 'start' : 'middle',
            text: !Number.isFinite(ratio) ? 'minor : major = 0 (a line)' : `minor : major = 1 : ${ratio < 100 ? ratio.toPrecision(2) : Math.round(ratio)}${mode === 'sqrt' ? ` (drawn 1 : ${Math.sqrt(ratio).toPrecision(2)})` : ''}`,
          });
        }
        // keep degenerate (rank-1: minor = 0) ellipses visible as a thin line
        const erx = Math.min(Math.max(rx, 0.6 * k), 40 * VB_W), ery = Math.min(Math.max(ry, 0.6 * k), 40 * VB_W);
        if (mode !== 'off') {
          const ecx = sx(pr.position[0]), ecy = sy(pr.position[1]), c = Math.cos(ell.angle), sn = Math.sin(ell.angle);
          /** @type {number[]} */
          const ring = [];
          for (let i = 0; i <= 24; i++) {
            const t = (i / 24) * 2 * Math.PI, u = erx * Math.cos(t), v = ery * Math.sin(t);
            ring.push(ecx + u * c - v * sn, ecy - (u * sn + v * c));
          }
          obstacles.push(ring);
        }
        set(e, {
          rx: n2(erx),
          ry: n2(ery),
          transform: `translate(${n2(sx(pr.position[0]))} ${n2(sy(pr.position[1]))}) rotate(${n2((-ell.angle * 180) / Math.PI)})`,
        });
        e.classList.toggle('indefinite', ell.minor < 0 && Math.abs(ell.minor) > 1e-9 * Math.abs(ell.major));
        e.classList.toggle('degenerate', Math.abs(ell.minor) <= 1e-6 * Math.abs(ell.major));
      });
    }


    // tendon of the exact model
    const td = ex?.nd?.tendon;
    const tpts = td ? td.path.x.map((x, i) => [x, td.path.y[i]]) : [];
    show(tendonPath, tpts.length > 1);
    if (tpts.length > 1) set(tendonPath, { d: polyD(td.path.x, td.path.y) });
    syncList(tendonDots, tpts.length, () => el('circle', { class: 'tendon-dot' }, gTendon));
    tendonDots.forEach((c, i) => set(c, { cx: n2(sx(tpts[i][0])), cy: n2(sy(tpts[i][1])), r: n2((i === tpts.length - 1 ? 4 : 2.6) * k), class: i === tpts.length - 1 ? 'tendon-dot anchor' : 'tendon-dot' }));
    tendonPath.classList.toggle('slack', !!td && !(td.tension > 0));
    gTendon.classList.toggle('slack', !!td && !(td.tension > 0));

    // probe markers (exact positions)
    syncList(probeMarks, frame.probes.length, () => el('path', { class: 'probe-mark' }, gProbes));
    probeMarks.forEach((pm, j) => {
      const q = frame.probes[j];
      const a = 5 * k;
      set(pm, { d: q ? `M${n2(sx(q[0]) - a)} ${n2(sy(q[1]))}h${n2(2 * a)}M${n2(sx(q[0]))} ${n2(sy(q[1]) - a)}v${n2(2 * a)}` : 'M0 0' });
    });

    // loads and their handles
    syncList(loadParts, frame.pads.length, makeLoad);
    syncList(padHandles, frame.pads.length, (i) => makeHandle('pad', i, 'pad-handle', 'force handle'));
    /** @type {number[][]} */
    const heads = [];
    frame.pads.forEach((pad, i) => {
      const [hx, hy] = drawLoad(loadParts[i], pad, frame, obstacles);
      heads[i] = [hx, hy];
      const h = padHandles[i];
      if (h.id !== pad.id) {
        h.id = pad.id;
        h.dataset.testid = pad.id;
      }
      set(h, { transform: `translate(${n2(hx)} ${n2(hy)})` });
      // the label (with the load's numbers) not at frame rate during a drag: it is for
      // assistive technology, updated with the panel (≤ 10 Hz, frame.labelsDue)
      if (!frame.drag || frame.labelsDue) set(h, { 'aria-label': pad.label });
      h.classList.toggle('dragging', frame.drag?.kind === 'pad' && frame.drag.index === i);
      h.classList.toggle('selected', !!pad.selected);
      show(h, !frame.editPoints);
    });

    // the ellipse ratio labels, clear of the load labels (α, m) and the handles (issue 16.13): the
    // first of a few places beyond either end of the major axis, or above / below it, that
    // touches none of them (text boxes estimated from the character count: no layout read)
    /** @type {{ x0: number, x1: number, y0: number, y1: number }[]} */
    const avoid = [];
    const textBox = (x, y, anchor, n, size) => {
      const w = n * 0.6 * size, h = 1.25 * size;
      const x0 = anchor === 'end' ? x - w : anchor === 'middle' ? x - w / 2 : x;
      return { x0, x1: x0 + w, y0: y - h / 2, y1: y + h / 2 };
    };
    const hits = (b) => avoid.some((a) => b.x0 < a.x1 && b.x1 > a.x0 && b.y0 < a.y1 && b.y1 > a.y0);
    frame.pads.forEach((pad, i) => {
      const lp = loadParts[i];
      for (const t of [lp.label, lp.mlabel]) {
        const a = written.get(t);
        if (!a || !t.textContent || displayed.get(/** @type {Element} */ (t.parentNode)) === 'none') continue;
        const x = Number(a.x), y = Number(a.y);
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        const b = textBox(x, y, a['text-anchor'] ?? 'start', t.textContent.length, 13 * k);
        const base = a['dominant-baseline'];
        const dy = base === 'text-after-edge' ? -b.y1 + y : base === 'text-before-edge' ? y - b.y0 : 0;
        avoid.push({ x0: b.x0 - 3 * k, x1: b.x1 + 3 * k, y0: b.y0 + dy - 3 * k, y1: b.y1 + dy + 3 * k });
      }
      const [hx, hy] = heads[i] ?? [NaN, NaN];
      if (Number.isFinite(hx) && Number.isFinite(hy)) avoid.push({ x0: hx - 16 * k, x1: hx + 16 * k, y0: hy - 16 * k, y1: hy + 16 * k });
    });
    syncList(ellLabels, ratioLabels.length, () => el('text', { class: 'ellipse-label' }, gEllLabels));
    ellLabels.forEach((t, j) => {
      const q = ratioLabels[j];
      // (kept inside the window with its whole text, above the x tick labels)
      const w = q.text.length * 0.6 * 12 * k;
      const keep = (c) => {
        const lo = 4 + (c.anchor === 'end' ? w : c.anchor === 'middle' ? w / 2 : 0);
        const hi = VB_W - 4 - (c.anchor === 'start' ? w : c.anchor === 'middle' ? w / 2 : 0);
        return { ...c, x: Math.max(lo, Math.min(hi, c.x)), y: Math.max(14 * k, Math.min(VB_H - 30 * k, c.y)) };
      };
      const flip = { start: 'end', end: 'start', middle: 'middle' };
      const line = 16 * k;
      const cands = [
        q,
        { x: q.x, y: q.y - line, anchor: q.anchor },
        { x: q.x, y: q.y - 2 * line, anchor: q.anchor },
        { x: q.x, y: q.y + 1.6 * line, anchor: q.anchor },
        { x: 2 * q.cx - q.x, y: 2 * q.cy - q.y + 12 * k, anchor: flip[q.anchor] },
        { x: 2 * q.cx - q.x, y: 2 * q.cy - q.y + 12 * k + 1.6 * line, anchor: flip[q.anchor] },
      ].map(keep);
      const boxOf = (c) => textBox(c.x, c.y, c.anchor, q.text.length, 12 * k);
      const at = cands.find((c) => !hits(boxOf(c))) ?? cands[0];
      avoid.push(boxOf(at));
      set(t, { x: n2(at.x), y: n2(at.y), 'text-anchor': at.anchor, 'dominant-baseline': 'central' });
      if (t.textContent !== q.text) t.textContent = q.text;
    });

    // editable points (routing points, probes)
    const pts = (list, handles, kind) => {
      syncList(handles, frame.editPoints ? list.length : 0, (i) => makeHandle(kind, i, `${kind}-handle`, ''));
      handles.forEach((h, i) => {
        const q = list[i];
        h.id = `${kind}-handle-${i}`;
        h.dataset.testid = h.id;
        show(h, !!q);
        if (!q) return;
        set(h, { transform: `translate(${n2(sx(q[0]))} ${n2(sy(q[1]))})`, 'aria-label': frame.pointLabels?.[kind]?.[i] ?? `${kind} ${i + 1}` });
        h.classList.toggle('dragging', frame.drag?.kind === kind && frame.drag.index === i);
      });
    };
    pts(frame.route, routeHandles, 'route');
    pts(frame.probes, probeHandles, 'probe');
  }

  // getScreenCTM forces a layout after any DOM change: during a drag (pointer moves) the
  // page asks with `cached`, and the matrix is measured once per drag (again after a
  // scroll or a resize)
  let inv = null;
  const forget = () => {
    inv = null;
  };
  window.addEventListener('scroll', forget, { capture: true, passive: true });
  window.addEventListener('resize', forget, { passive: true });

  /** Client (CSS px) coordinates -> world (L); `cached`: reuse the last measured matrix. */
  function clientToWorld(clientX, clientY, { cached = false } = {}) {
    if (!cached || !inv) {
      const ctm = svg.getScreenCTM();
      if (!ctm) return null;
      inv = ctm.inverse();
    }
    const pt = new DOMPoint(clientX, clientY).matrixTransform(inv);
    return { x: (pt.x - ox) / S + world.x0, y: world.y1 - (pt.y - oy) / S };
  }

  // sized by the ResizeObserver, which reports after the first layout: building the page
  // forces no layout (the first frame draws with k = 1 and is redrawn before it is painted)
  const ro = new ResizeObserver((entries) => {
    const e = entries[entries.length - 1];
    const box = e?.contentBoxSize?.[0];
    measure(box ? { width: box.inlineSize, height: box.blockSize } : e?.contentRect);
  });
  ro.observe(svg);

  return {
    render,
    clientToWorld,
    setWorld,
    setUnits: drawGrid,
    measure,
    get world() { return world; },
    padHandle: (i) => padHandles[i],
    /** World (L) -> viewBox coordinates of the current drawing. @param {number} x @param {number} y */
    toView: (x, y) => [sx(x), sy(y)],
    overlay: gOverlay,
    defs,
  };
}
