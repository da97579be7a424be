// SVG drawing of the flexure view. Pure presentation: it draws what it is given.
// World coordinates are non-dimensional (lengths in L), y up; the view window is fixed
// so that shapes do not jump while dragging.

const NS = 'http://www.w3.org/2000/svg';

/** Fixed world window, in L. */
export const WORLD = { x0: -1.2, x1: 1.3, y0: -1.2, y1: 1.2 };
/** viewBox units per L. */
const S = 400;
const VB_W = (WORLD.x1 - WORLD.x0) * S;
const VB_H = (WORLD.y1 - WORLD.y0) * S;

/** Length of the force arrow: world length (in L) per unit of force (EI/L²). */
export const FORCE_SCALE = 0.2;

export const MODELS = [
  { id: 'exact', label: 'Exact elastica', short: 'Exact' },
  { id: 'scm', label: 'SCM-3', short: 'SCM-3' },
  { id: 'cc', label: 'Constant curvature', short: 'CC' },
];

const sx = (x) => (x - WORLD.x0) * S;
const sy = (y) => (WORLD.y1 - y) * S;
const n2 = (v) => (Math.round(v * 100) / 100).toString();

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function set(e, attrs) {
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
}

/** Keep a point inside the world window (with a margin in L). */
export function clampToWorld(p, margin = 0.02) {
  return {
    x: Math.min(WORLD.x1 - margin, Math.max(WORLD.x0 + margin, p.x)),
    y: Math.min(WORLD.y1 - margin, Math.max(WORLD.y0 + margin, p.y)),
  };
}

export function createView(svg) {
  set(svg, { viewBox: `0 0 ${VB_W} ${VB_H}`, preserveAspectRatio: 'xMidYMid meet' });

  const defs = el('defs', {}, svg);
  const clip = el('clipPath', { id: 'world-clip' }, defs);
  el('rect', { x: 0, y: 0, width: VB_W, height: VB_H }, clip);
  const clampClip = el('clipPath', { id: 'clamp-clip' }, defs);
  el('rect', { x: n2(sx(-0.07)), y: n2(sy(0.17)), width: n2(0.07 * S), height: n2(0.34 * S) }, clampClip);

  el('rect', { x: 0, y: 0, width: VB_W, height: VB_H, class: 'bg' }, svg);
  const gGrid = el('g', { class: 'grid', 'aria-hidden': 'true' }, svg);
  const gAxes = el('g', { class: 'axes', 'aria-hidden': 'true' }, svg);
  const gLabels = el('g', { class: 'tick-labels', 'aria-hidden': 'true' }, svg);
  const gScene = el('g', { 'clip-path': 'url(#world-clip)' }, svg);

  // undeformed flexure and clamp
  el('line', { x1: sx(0), y1: sy(0), x2: sx(1), y2: sy(0), class: 'undeformed' }, gScene);
  const clamp = el('g', { class: 'clamp', 'data-testid': 'clamp', 'aria-hidden': 'true' }, gScene);
  // engineering-drawing clamp: a wall at x = 0 with short hatch strokes behind it
  el('rect', { x: n2(sx(-0.07)), y: n2(sy(0.17)), width: n2(0.07 * S), height: n2(0.34 * S), class: 'clamp-fill' }, clamp);
  let hatchD = '';
  for (let y = -0.17; y < 0.17 + 1e-9; y += 0.04) {
    hatchD += `M${n2(sx(0))} ${n2(sy(y + 0.04))}L${n2(sx(-0.06))} ${n2(sy(y - 0.02))}`;
  }
  el('path', { d: hatchD, class: 'hatch-line', 'clip-path': 'url(#clamp-clip)' }, clamp);
  el('line', { x1: sx(0), y1: sy(0.17), x2: sx(0), y2: sy(-0.17), class: 'clamp-wall' }, clamp);

  // per model: ellipse, shape, tip marker
  const gEll = el('g', { class: 'ellipses' }, gScene);
  const gShapes = el('g', { class: 'shapes' }, gScene);
  const gTips = el('g', { class: 'tips' }, gScene);
  const parts = {};
  for (const m of MODELS) {
    parts[m.id] = {
      ellipse: el('ellipse', { class: `ellipse m-${m.id}`, 'data-testid': `ellipse-${m.id}`, id: `ellipse-${m.id}`, rx: 0, ry: 0 }, gEll),
      path: el('path', { class: `shape m-${m.id}`, 'data-testid': `shape-${m.id}`, id: `shape-${m.id}`, d: '' }, gShapes),
      tip: el('circle', { class: `tip m-${m.id}`, r: 0 }, gTips),
    };
  }

  // moment indication
  const gMoment = el('g', { class: 'moment', 'data-testid': 'moment', 'aria-hidden': 'true' }, gScene);
  const momentArc = el('path', { class: 'moment-arc' }, gMoment);
  const momentHead = el('path', { class: 'moment-head' }, gMoment);
  const momentLabel = el('text', { class: 'moment-label' }, gMoment);

  // force arrow
  const gForce = el('g', { class: 'force', 'data-testid': 'force-arrow', 'aria-hidden': 'true' }, gScene);
  const forceLine = el('line', { class: 'force-line' }, gForce);
  const forceHead = el('path', { class: 'force-head' }, gForce);
  const forceLabel = el('text', { class: 'force-label' }, gForce);

  // the draggable, focusable handle
  const handle = el('g', {
    id: 'tip-handle',
    'data-testid': 'tip-handle',
    class: 'handle',
    tabindex: '0',
    role: 'button',
    'aria-roledescription': 'draggable force handle',
    'aria-label': 'Tip force handle',
    'aria-describedby': 'handle-help',
  }, svg);
  const handleRing = el('circle', { class: 'handle-ring', r: 0 }, handle);
  const handleHit = el('circle', { class: 'handle-hit', r: 0 }, handle);
  const handleKnob = el('circle', { class: 'handle-knob', r: 0 }, handle);

  // CSS px -> viewBox units, updated on resize so text and handles keep a fixed on-screen size
  let k = 1;
  let units = null;
  let last = null;

  function measure() {
    const w = svg.clientWidth || svg.getBoundingClientRect().width;
    const h = svg.clientHeight || svg.getBoundingClientRect().height;
    if (!w || !h) return;
    // with "meet" the scale is the smaller ratio
    k = Math.max(VB_W / w, VB_H / h);
    svg.style.setProperty('--k', k);
    set(gLabels, { 'font-size': n2(12 * k) });
    set(forceLabel, { 'font-size': n2(13 * k) });
    set(momentLabel, { 'font-size': n2(13 * k) });
    set(handleHit, { r: n2(22 * k) });
    set(handleKnob, { r: n2(8 * k) });
    set(handleRing, { r: n2(14 * k) });
    for (const m of MODELS) set(parts[m.id].tip, { r: n2(3.5 * k) });
    if (units) drawGrid(units);
    if (last) render(last);
  }

  function drawGrid(sys) {
    units = sys;
    gGrid.replaceChildren();
    gAxes.replaceChildren();
    gLabels.replaceChildren();
    const f = sys.length.factor; // display units per L
    const minor = sys.gridMinor / f;
    const major = sys.gridMajor / f;
    const eps = 1e-9;
    const isMajor = (v) => Math.abs(v / major - Math.round(v / major)) < 1e-6;
    for (let x = Math.ceil(WORLD.x0 / minor) * minor; x <= WORLD.x1 + eps; x += minor) {
      el('line', { x1: n2(sx(x)), y1: 0, x2: n2(sx(x)), y2: VB_H, class: isMajor(x) ? 'major' : 'minor' }, gGrid);
    }
    for (let y = Math.ceil(WORLD.y0 / minor) * minor; y <= WORLD.y1 + eps; y += minor) {
      el('line', { x1: 0, y1: n2(sy(y)), x2: VB_W, y2: n2(sy(y)), class: isMajor(y) ? 'major' : 'minor' }, gGrid);
    }
    // axes through the origin
    el('line', { x1: 0, y1: sy(0), x2: VB_W, y2: sy(0), class: 'axis' }, gAxes);
    el('line', { x1: sx(0), y1: 0, x2: sx(0), y2: VB_H, class: 'axis' }, gAxes);
    // tick labels along the bottom and left edges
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
    for (let x = Math.ceil(WORLD.x0 / major) * major; x <= WORLD.x1 + eps; x += major) {
      if (Math.abs(x) < eps) continue;
      label(fmtTick(x), sx(x), VB_H - pad, 'middle', 'text-after-edge');
    }
    for (let y = Math.ceil(WORLD.y0 / major) * major; y <= WORLD.y1 + eps; y += major) {
      if (Math.abs(y) < eps) continue;
      label(fmtTick(y), pad, sy(y), 'start', 'central');
    }
    label(`x [${sys.axisUnit}]`, VB_W - pad, sy(0) - pad, 'end', 'text-after-edge').classList.add('axis-name');
    label(`y [${sys.axisUnit}]`, sx(0) + pad, pad, 'start', 'text-before-edge').classList.add('axis-name');
  }

  function arrowHeadPath(tipX, tipY, dirX, dirY, len, half) {
    // tip in viewBox coords, dir unit vector in viewBox coords
    const bx = tipX - dirX * len, by = tipY - dirY * len;
    const px = -dirY, py = dirX;
    return `M${n2(tipX)} ${n2(tipY)}L${n2(bx + px * half)} ${n2(by + py * half)}L${n2(bx - px * half)} ${n2(by - py * half)}Z`;
  }

  /**
   * frame = {
   *   sys, load: {fx, fy, m} (non-dim), visible: {id: bool}, ellipseScale (non-dim force),
   *   models: {id: {nd: resultToNondim(...), stale: bool} | undefined},
   *   anchor: {x, y} (world point where the force arrow starts: the exact tip),
   *   fmtForceLabel, fmtMomentLabel: strings
   * }
   */
  function render(frame) {
    last = frame;
    if (frame.sys !== units) drawGrid(frame.sys);
    for (const m of MODELS) {
      const p = parts[m.id];
      const entry = frame.models[m.id];
      const visible = frame.visible[m.id] && entry && entry.nd;
      for (const e of [p.path, p.ellipse, p.tip]) e.style.display = visible ? '' : 'none';
      p.path.classList.toggle('stale', !!(entry && entry.stale));
      p.path.classList.toggle('unstable', !!(entry && entry.nd && entry.nd.stable === false));
      if (!visible) continue;
      const nd = entry.nd;
      let d = '';
      for (const sh of nd.shapes) {
        for (let i = 0; i < sh.x.length; i++) d += `${i ? 'L' : 'M'}${n2(sx(sh.x[i]))} ${n2(sy(sh.y[i]))}`;
      }
      p.path.setAttribute('d', d);
      if (nd.tip) set(p.tip, { cx: n2(sx(nd.tip.x)), cy: n2(sy(nd.tip.y)) });
      const ell = nd.ellipse;
      if (nd.tip && ell && Number.isFinite(ell.major) && Number.isFinite(ell.minor) && Number.isFinite(ell.angle)) {
        const rx = Math.abs(ell.major) * frame.ellipseScale * S;
        const ry = Math.abs(ell.minor) * frame.ellipseScale * S;
        // keep degenerate (inextensible: minor = 0) ellipses visible as a thin line
        set(p.ellipse, {
          rx: n2(Math.max(rx, 0.5 * k)),
          ry: n2(Math.max(ry, 0.5 * k)),
          transform: `translate(${n2(sx(nd.tip.x))} ${n2(sy(nd.tip.y))}) rotate(${n2((-ell.angle * 180) / Math.PI)})`,
        });
        p.ellipse.classList.toggle('indefinite', ell.minor < 0 || ell.major < 0);
      } else {
        p.ellipse.style.display = 'none';
      }
    }

    // force arrow from the anchor (exact tip)
    const a = frame.anchor ?? { x: 1, y: 0 };
    const { fx, fy, m } = frame.load;
    const head = clampToWorld({ x: a.x + FORCE_SCALE * fx, y: a.y + FORCE_SCALE * fy });
    const ax = sx(a.x), ay = sy(a.y), hx = sx(head.x), hy = sy(head.y);
    const len = Math.hypot(hx - ax, hy - ay);
    const clipped = head.x !== a.x + FORCE_SCALE * fx || head.y !== a.y + FORCE_SCALE * fy;
    gForce.classList.toggle('clipped', clipped);
    if (len > 1e-6) {
      const ux = (hx - ax) / len, uy = (hy - ay) / len;
      const hl = Math.min(14 * k, len * 0.6);
      gForce.style.display = '';
      set(forceLine, { x1: n2(ax), y1: n2(ay), x2: n2(hx - ux * hl * 0.8), y2: n2(hy - uy * hl * 0.8) });
      set(forceHead, { d: arrowHeadPath(hx, hy, ux, uy, hl, hl * 0.42) });
      // label beside the arrow midpoint, offset to the left of the arrow direction
      const ox = uy * 14 * k, oy = -ux * 14 * k;
      set(forceLabel, { x: n2((ax + hx) / 2 + ox), y: n2((ay + hy) / 2 + oy), 'text-anchor': ox >= 0 ? 'start' : 'end', 'dominant-baseline': 'central' });
      forceLabel.textContent = frame.forceLabel;
    } else {
      gForce.style.display = 'none';
    }

    // moment: a curved arrow around the exact tip, sweep growing with |m|
    if (Math.abs(m) > 1e-9 && Number.isFinite(m)) {
      gMoment.style.display = '';
      const theta = frame.anchorAngle ?? 0;
      const r = Math.max(0.11 * S, 26 * k);
      const sweep = Math.sign(m) * Math.min(1.6 * Math.PI, Math.PI / 3 + (Math.abs(m) / (2 * Math.PI)) * 1.25 * Math.PI);
      const a0 = theta - sweep / 2, a1 = theta + sweep / 2;
      // world angles (CCW); screen y is flipped
      const pt = (ang) => [ax + r * Math.cos(ang), ay - r * Math.sin(ang)];
      const [x0, y0] = pt(a0);
      const steps = 32;
      let d = `M${n2(x0)} ${n2(y0)}`;
      const hl = 12 * k;
      const endAng = a1 - Math.sign(m) * (hl * 0.7) / r;
      for (let i = 1; i <= steps; i++) {
        const [x, y] = pt(a0 + ((endAng - a0) * i) / steps);
        d += `L${n2(x)} ${n2(y)}`;
      }
      momentArc.setAttribute('d', d);
      const [ex, ey] = pt(a1);
      // tangent direction at the end (direction of increasing angle if m > 0)
      const tx = -Math.sin(a1) * Math.sign(m), ty = -Math.cos(a1) * Math.sign(m);
      momentHead.setAttribute('d', arrowHeadPath(ex, ey, tx, ty, hl, hl * 0.42));
      const lr = r + 10 * k;
      const c = Math.cos(theta), sn = Math.sin(theta);
      set(momentLabel, {
        x: n2(ax + lr * c),
        y: n2(ay - lr * sn),
        'text-anchor': c > 0.35 ? 'start' : c < -0.35 ? 'end' : 'middle',
        'dominant-baseline': sn > 0.35 ? 'text-after-edge' : sn < -0.35 ? 'text-before-edge' : 'central',
      });
      momentLabel.textContent = frame.momentLabel;
    } else {
      gMoment.style.display = 'none';
    }

    // handle at the arrow head
    set(handle, { transform: `translate(${n2(hx)} ${n2(hy)})` });
    handle.classList.toggle('dragging', !!frame.dragging);
  }

  /** Client (CSS px) coordinates -> world (L). */
  function clientToWorld(clientX, clientY) {
    const ctm = svg.getScreenCTM();
    if (!ctm) return null;
    const pt = new DOMPoint(clientX, clientY).matrixTransform(ctm.inverse());
    return { x: pt.x / S + WORLD.x0, y: WORLD.y1 - pt.y / S };
  }

  const ro = new ResizeObserver(measure);
  ro.observe(svg);
  measure();

  return { render, clientToWorld, handle, setUnits: drawGrid, measure };
}
