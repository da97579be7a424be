// @ts-check
// A small hand-written SVG line-plot helper (no dependencies).
//
//   import { linePlot } from './plot.js';
//   const p = linePlot(containerElement, spec);   // draws, and redraws on resize
//   p.update(newSpec);                            // replace the spec and redraw
//   p.updatePoints(points);                       // move the annotated points only (no redraw);
//                                                 // false: they do not fit, call update instead
//   p.destroy();
//
// spec = {
//   title, xLabel, yLabel, ariaLabel,
//   series: [{ id, label, x: [...], y: [...], color, dash (true | 'dasharray'), width,
//              marker ('circle' | 'square' | 'diamond' | 'triangle' | null), markerEvery,
//              annotation (true: drawn as a path of class fl-annotation, e.g. an arrow),
//              line (default true), legend (default true), opacity }],
//   points: [{ x, y, label, color, shape, size, className, data: {k: v} }],  // annotated markers
//   xDomain: [min, max], yDomain: [min, max]   (optional, else from the data, padded)
//   yScale: 'linear' | 'log',                 (log: non-positive values are dropped)
//   equal: true                                (same scale on both axes; for x–y paths)
//   height: px  or  aspect: height/width       (default aspect 0.62, clamped to 200..420 px)
//   legend: true | false,  zeroLine: true | false (y = 0 line, default true)
// }
//
// Colours are CSS colours or custom properties (e.g. 'var(--c-exact)'); they are set through
// the style attribute so custom properties and prefers-color-scheme work. Non-finite values
// (NaN, null) break a series into separate pieces.

const SVGNS = 'http://www.w3.org/2000/svg';
let uid = 0;

const STYLE = `
.fl-plot { position: relative; width: 100%; min-width: 0; }
.fl-plot svg { display: block; width: 100%; height: auto; overflow: visible; font: 11px system-ui, sans-serif; }
.fl-plot .fl-frame { fill: var(--plot-bg, transparent); stroke: var(--axis, #8a949e); stroke-width: 1; }
.fl-plot .fl-grid { stroke: var(--grid-major, #d9dee4); stroke-width: 1; }
.fl-plot .fl-zero { stroke: var(--axis, #8a949e); stroke-width: 1; stroke-dasharray: 3 3; }
.fl-plot .fl-tick { fill: var(--muted, #5b6570); }
.fl-plot .fl-label { fill: var(--fg, #1b1f24); font-size: 12px; }
.fl-plot .fl-title { fill: var(--fg, #1b1f24); font-size: 12.5px; font-weight: 600; }
.fl-plot .fl-series { fill: none; stroke-linejoin: round; stroke-linecap: round; }
.fl-plot .fl-point-label { fill: var(--fg, #1b1f24); font-size: 11px; paint-order: stroke; stroke: var(--plot-bg, #fff); stroke-width: 3px; }
.fl-legend { display: flex; flex-wrap: wrap; gap: 0.2rem 0.9rem; margin: 0.25rem 0 0 0; padding: 0; list-style: none; font-size: 12px; color: var(--fg, inherit); }
.fl-legend li { display: inline-flex; align-items: center; gap: 0.35rem; }
.fl-legend svg { width: 26px; height: 12px; flex: none; overflow: visible; }
.fl-empty { fill: var(--muted, #5b6570); font-size: 12px; }
`;

function injectStyle() {
  if (typeof document === 'undefined' || document.getElementById('fl-plot-style')) return;
  const s = document.createElement('style');
  s.id = 'fl-plot-style';
  s.textContent = STYLE;
  document.head.prepend(s);
}

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(SVGNS, name);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) e.setAttribute(k, String(v));
  if (parent) parent.appendChild(e);
  return e;
}

/** "Nice" 1-2-5 tick positions covering [lo, hi] with about `count` intervals. */
export function niceTicks(lo, hi, count = 5) {
  if (!(hi > lo)) return { ticks: [lo], step: 1 };
  const raw = (hi - lo) / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  const f = raw / mag;
  const step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
  const ticks = [];
  const start = Math.ceil(lo / step - 1e-9) * step;
  for (let v = start; v <= hi + step * 1e-9; v += step) ticks.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return { ticks, step };
}

/** Format a tick value given the tick step. */
export function formatTick(v, step) {
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e5 || a < 1e-4) {
    const e = Math.floor(Math.log10(a));
    const m = v / 10 ** e;
    const ms = Math.abs(m - 1) < 1e-9 ? '' : `${+m.toFixed(2)}·`;
    return `${ms}10${sup(e)}`;
  }
  const dec = Math.max(0, Math.min(6, -Math.floor(Math.log10(step) + 1e-9)));
  return v.toFixed(dec).replace('-', '−');
}

function sup(n) {
  const map = { '-': '⁻', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹' };
  return String(n).split('').map((c) => map[c] ?? c).join('');
}

/** Plain text of a label: markup `_x`, `_{xy}`, `^x`, `^{xy}` removed. */
export function plainText(str) {
  return String(str ?? '').replace(/[_^]\{([^}]*)\}/g, '$1').replace(/[_^]([\w\u0370-\u03ff])/g, '$1');
}

/** Set an SVG text's content; `_x` or `_{xy}` become subscripts, `^x` or `^{xy}` superscripts. */
function setText(t, str) {
  const s = String(str ?? '');
  const re = /([_^])(?:\{([^}]*)\}|([\w\u0370-\u03ff]))/g;
  let last = 0;
  let m;
  while ((m = re.exec(s))) {
    if (m.index > last) el('tspan', {}, t).textContent = s.slice(last, m.index);
    const ts = el('tspan', { 'baseline-shift': m[1] === '_' ? 'sub' : 'super', 'font-size': '75%' }, t);
    ts.textContent = m[2] ?? m[3];
    last = re.lastIndex;
  }
  if (last === 0) t.textContent = s;
  else if (last < s.length) el('tspan', {}, t).textContent = s.slice(last);
}

function extent(series, key, log) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const s of series) {
    for (const v of s[key] ?? []) {
      if (!Number.isFinite(v) || (log && v <= 0)) continue;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  return [lo, hi];
}

/** @param {number[]} domain @param {number} [frac] @returns {number[]} */
function padDomain([lo, hi], frac = 0.05) {
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [0, 1];
  if (hi - lo < 1e-300 || hi - lo < Math.abs(hi) * 1e-12) {
    const d = Math.abs(lo) > 0 ? Math.abs(lo) * 0.1 : 1;
    return [lo - d, hi + d];
  }
  const d = (hi - lo) * frac;
  return [lo - d, hi + d];
}

function dashArray(dash, width) {
  if (!dash) return null;
  if (typeof dash === 'string') return dash;
  const w = Math.max(1, width);
  return `${5 * w} ${3.5 * w}`;
}

function markerPath(shape, x, y, r) {
  switch (shape) {
    case 'square':
      return `M${x - r},${y - r}h${2 * r}v${2 * r}h${-2 * r}z`;
    case 'diamond':
      return `M${x},${y - r * 1.3}L${x + r * 1.3},${y}L${x},${y + r * 1.3}L${x - r * 1.3},${y}z`;
    case 'triangle':
      return `M${x},${y - r * 1.3}L${x + r * 1.2},${y + r * 0.8}L${x - r * 1.2},${y + r * 0.8}z`;
    case 'cross':
      return `M${x - r},${y - r}L${x + r},${y + r}M${x - r},${y + r}L${x + r},${y - r}`;
    default: // circle
      return `M${x - r},${y}a${r},${r} 0 1,0 ${2 * r},0a${r},${r} 0 1,0 ${-2 * r},0`;
  }
}

function render(container, spec, width, id) {
  const log = spec.yScale === 'log';
  const series = (spec.series ?? []).filter(Boolean);
  const points = (spec.points ?? []).filter(Boolean);
  const all = [...series, { x: points.map((p) => p.x), y: points.map((p) => p.y) }];

  let xd = spec.xDomain ? [...spec.xDomain] : padDomain(extent(all, 'x', false), spec.xPad ?? 0.02);
  let yd;
  if (spec.yDomain) yd = [...spec.yDomain];
  else if (log) {
    let [lo, hi] = extent(all, 'y', true);
    if (!Number.isFinite(lo)) [lo, hi] = [1e-3, 1];
    if (hi / lo < 10) { lo /= 3; hi *= 3; }
    yd = [10 ** Math.floor(Math.log10(lo)), 10 ** Math.ceil(Math.log10(hi))];
  } else yd = padDomain(extent(all, 'y', false), spec.yPad ?? 0.06);

  const titleH = spec.title ? 20 : 4;
  const bottom = spec.xLabel ? 40 : 24;
  // Left margin from the longest y tick label.
  const yTicksPre = log ? null : niceTicks(yd[0], yd[1], 5);
  const yLabelLen = log ? 6 : Math.max(...yTicksPre.ticks.map((v) => formatTick(v, yTicksPre.step).length));
  const left = 12 + (spec.yLabel ? 16 : 0) + Math.max(2, yLabelLen) * 6.4;
  const right = 12;
  const pw = Math.max(60, width - left - right);

  let height;
  if (spec.equal) {
    // Same scale on both axes: pick the plot height from the data aspect, then widen whichever
    // domain is short so that units per pixel agree.
    const dx = xd[1] - xd[0];
    const dy = yd[1] - yd[0];
    const maxH = spec.maxHeight ?? 420;
    const minH = spec.minHeight ?? 160;
    let ph = Math.min(maxH, Math.max(minH, (pw * dy) / dx));
    const k = Math.max(dx / pw, dy / ph);
    const cx = (xd[0] + xd[1]) / 2;
    const cy = (yd[0] + yd[1]) / 2;
    xd = [cx - (k * pw) / 2, cx + (k * pw) / 2];
    yd = [cy - (k * ph) / 2, cy + (k * ph) / 2];
    height = ph + titleH + bottom;
  } else {
    height = spec.height ?? Math.min(spec.maxHeight ?? 400, Math.max(spec.minHeight ?? 190, width * (spec.aspect ?? 0.62)));
  }
  const ph = height - titleH - bottom;
  const top = titleH;

  const sx = (v) => left + ((v - xd[0]) / (xd[1] - xd[0])) * pw;
  const ly0 = log ? Math.log10(yd[0]) : 0;
  const ly1 = log ? Math.log10(yd[1]) : 1;
  const sy = log
    ? (v) => top + ph - ((Math.log10(v) - ly0) / (ly1 - ly0)) * ph
    : (v) => top + ph - ((v - yd[0]) / (yd[1] - yd[0])) * ph;

  const svg = el('svg', {
    viewBox: `0 0 ${width} ${height}`,
    width,
    height,
    role: 'img',
    'aria-label': spec.ariaLabel ?? plainText([spec.title, spec.yLabel && `${spec.yLabel} against ${spec.xLabel}`].filter(Boolean).join(': ')),
  });
  if (spec.title) el('title', {}, svg).textContent = plainText(spec.title);
  const defs = el('defs', {}, svg);
  const clip = el('clipPath', { id: `${id}-clip` }, defs);
  el('rect', { x: left, y: top, width: pw, height: ph }, clip);

  el('rect', { class: 'fl-frame', x: left, y: top, width: pw, height: ph }, svg);

  // Grid and ticks.
  const grid = el('g', { 'aria-hidden': 'true' }, svg);
  const xt = niceTicks(xd[0], xd[1], Math.max(2, Math.round(pw / 80)));
  for (const v of xt.ticks) {
    const X = sx(v);
    if (X < left - 0.5 || X > left + pw + 0.5) continue;
    el('line', { class: 'fl-grid', x1: X, x2: X, y1: top, y2: top + ph }, grid);
    const t = el('text', { class: 'fl-tick', x: X, y: top + ph + 14, 'text-anchor': 'middle' }, grid);
    t.textContent = formatTick(v, xt.step);
  }
  if (log) {
    for (let e = Math.round(ly0); e <= Math.round(ly1); e++) {
      const Y = sy(10 ** e);
      const skip = Math.ceil((ly1 - ly0) / Math.max(2, ph / 22));
      if (e % skip) continue;
      el('line', { class: 'fl-grid', x1: left, x2: left + pw, y1: Y, y2: Y }, grid);
      const t = el('text', { class: 'fl-tick', x: left - 5, y: Y + 3.5, 'text-anchor': 'end' }, grid);
      t.textContent = `10${sup(e)}`;
    }
  } else {
    const yt = niceTicks(yd[0], yd[1], Math.max(2, Math.round(ph / 45)));
    for (const v of yt.ticks) {
      const Y = sy(v);
      if (Y < top - 0.5 || Y > top + ph + 0.5) continue;
      el('line', { class: 'fl-grid', x1: left, x2: left + pw, y1: Y, y2: Y }, grid);
      const t = el('text', { class: 'fl-tick', x: left - 5, y: Y + 3.5, 'text-anchor': 'end' }, grid);
      t.textContent = formatTick(v, yt.step);
    }
    if (spec.zeroLine !== false && yd[0] < 0 && yd[1] > 0) {
      el('line', { class: 'fl-zero', x1: left, x2: left + pw, y1: sy(0), y2: sy(0) }, grid);
    }
  }
  el('rect', { class: 'fl-frame', x: left, y: top, width: pw, height: ph, style: 'fill:none' }, svg);

  if (spec.title) {
    const t = el('text', { class: 'fl-title', x: left, y: 13 }, svg);
    setText(t, spec.title);
  }
  if (spec.xLabel) {
    const t = el('text', { class: 'fl-label', x: left + pw / 2, y: height - 6, 'text-anchor': 'middle' }, svg);
    setText(t, spec.xLabel);
  }
  if (spec.yLabel) {
    const cy = top + ph / 2;
    const t = el('text', { class: 'fl-label', x: 12, y: cy, 'text-anchor': 'middle', transform: `rotate(-90 12 ${cy})` }, svg);
    setText(t, spec.yLabel);
  }

  // Series.
  const body = el('g', { 'clip-path': `url(#${id}-clip)` }, svg);
  let drawn = 0;
  for (const s of series) {
    const w = s.width ?? 2;
    const g = el('g', { class: 'fl-series-group', 'data-series': s.id ?? s.label ?? '' }, body);
    const n = Math.min(s.x?.length ?? 0, s.y?.length ?? 0);
    if (s.line !== false) {
      let d = '';
      let pen = false;
      for (let i = 0; i < n; i++) {
        const x = s.x[i];
        const y = s.y[i];
        const ok = Number.isFinite(x) && Number.isFinite(y) && (!log || y > 0);
        if (!ok) { pen = false; continue; }
        d += `${pen ? 'L' : 'M'}${sx(x).toFixed(2)},${sy(y).toFixed(2)}`;
        pen = true;
      }
      if (d) {
        // (an annotation, e.g. a load arrow: drawn like a series, not counted as one)
        const p = el('path', { class: s.annotation ? 'fl-annotation' : 'fl-series', d, 'data-dashed': s.dash ? 'true' : 'false' }, g);
        if (s.annotation) p.style.fill = 'none';
        p.style.stroke = s.color ?? 'currentColor';
        p.style.strokeWidth = `${w}px`;
        if (s.opacity != null) p.style.opacity = s.opacity;
        const da = dashArray(s.dash, w);
        if (da) p.style.strokeDasharray = da;
        drawn++;
      }
    }
    if (s.marker) {
      const every = s.markerEvery ?? 1;
      let d = '';
      for (let i = 0; i < n; i += every) {
        const x = s.x[i];
        const y = s.y[i];
        if (!Number.isFinite(x) || !Number.isFinite(y) || (log && y <= 0)) continue;
        d += markerPath(s.marker, sx(x), sy(y), s.markerSize ?? 3);
      }
      if (d) {
        const p = el('path', { class: 'fl-series-markers', d }, g);
        p.style.fill = s.marker === 'cross' ? 'none' : s.markerFill ?? s.color ?? 'currentColor';
        p.style.stroke = s.color ?? 'currentColor';
        p.style.strokeWidth = '1px';
        drawn++;
      }
    }
  }

  // Annotated points (outside the clip so labels near the edge stay visible).
  const pg = el('g', { class: 'fl-points' }, svg);
  const pointEls = []; // per spec point: { m (marker), t (label) } or null (not drawn)
  for (const p of points) {
    pointEls.push(null);
    if (!Number.isFinite(p.x) || !Number.isFinite(p.y) || (log && p.y <= 0)) continue;
    const X = sx(p.x);
    const Y = sy(p.y);
    if (X < left - 1 || X > left + pw + 1 || Y < top - 1 || Y > top + ph + 1) continue;
    const m = el('path', { class: `fl-point ${p.className ?? ''}`.trim(), d: markerPath(p.shape ?? 'circle', X, Y, p.size ?? 4.5) }, pg);
    const pe = (pointEls[pointEls.length - 1] = { m, t: null });
    m.style.fill = p.fill ?? p.color ?? 'currentColor';
    m.style.stroke = p.stroke ?? 'var(--plot-bg, #fff)';
    m.style.strokeWidth = '1.5px';
    for (const [k, v] of Object.entries(p.data ?? {})) m.setAttribute(`data-${k}`, String(v));
    if (p.title) el('title', {}, m).textContent = p.title;
    if (p.label) {
      const right = X > left + pw * 0.7;
      const t = el('text', {
        class: 'fl-point-label',
        x: X + (right ? -7 : 7),
        y: Y - 7,
        'text-anchor': right ? 'end' : 'start',
      }, pg);
      t.textContent = p.label;
      pe.t = t;
    }
  }

  if (!drawn && !points.length) {
    const t = el('text', { class: 'fl-empty', x: left + pw / 2, y: top + ph / 2, 'text-anchor': 'middle' }, svg);
    t.textContent = spec.emptyText ?? 'no data';
  }

  // Legend (HTML, wraps on narrow screens).
  let legend = null;
  const items = series.filter((s) => s.legend !== false && s.label);
  if (spec.legend !== false && items.length) {
    legend = document.createElement('ul');
    legend.className = 'fl-legend';
    for (const s of items) {
      const li = document.createElement('li');
      const sw = el('svg', { viewBox: '0 0 26 12', 'aria-hidden': 'true' });
      const w = Math.min(3, s.width ?? 2);
      if (s.line !== false) {
        const l = el('line', { x1: 1, x2: 25, y1: 6, y2: 6 }, sw);
        l.style.stroke = s.color ?? 'currentColor';
        l.style.strokeWidth = `${w}px`;
        const da = dashArray(s.dash, w * 0.8);
        if (da) l.style.strokeDasharray = da;
      }
      if (s.marker) {
        const m = el('path', { d: markerPath(s.marker, 13, 6, 3) }, sw);
        m.style.fill = s.marker === 'cross' ? 'none' : s.color ?? 'currentColor';
        m.style.stroke = s.color ?? 'currentColor';
      }
      li.append(sw, document.createTextNode(plainText(s.label)));
      legend.appendChild(li);
    }
  }
  return { svg, legend, scale: { sx, sy, xd, yd, left, top, pw, ph, log }, pointEls };
}

/**
 * Move the annotated points of a drawn plot in place (no redraw): only if every point keeps
 * its look and stays inside the axes drawn. Returns false when a full redraw is needed.
 */
function movePoints(drawn, prev, points) {
  const { scale, pointEls } = drawn;
  if (!scale || !prev || prev.length !== points.length) return false;
  const { sx, sy, left, top, pw, ph, log } = scale;
  const moves = [];
  for (let i = 0; i < points.length; i++) {
    const p = points[i], q = prev[i], pe = pointEls[i];
    const ok = Number.isFinite(p.x) && Number.isFinite(p.y) && !(log && p.y <= 0);
    if (!ok) {
      if (pe) return false;
      continue;
    }
    if (!pe || p.shape !== q.shape || p.size !== q.size || p.color !== q.color || p.className !== q.className || !!p.label !== !!q.label) return false;
    const X = sx(p.x), Y = sy(p.y);
    if (X < left - 1 || X > left + pw + 1 || Y < top - 1 || Y > top + ph + 1) return false;
    moves.push([pe, p, X, Y]);
  }
  // (only what changed is written: an unchanged write still invalidates style)
  const put = (e, k, v) => {
    const s = String(v);
    if (e.getAttribute(k) !== s) e.setAttribute(k, s);
  };
  for (const [pe, p, X, Y] of moves) {
    put(pe.m, 'd', markerPath(p.shape ?? 'circle', X, Y, p.size ?? 4.5));
    for (const [k, v] of Object.entries(p.data ?? {})) put(pe.m, `data-${k}`, v);
    const title = pe.m.firstElementChild;
    if (title && title.textContent !== (p.title ?? '')) title.textContent = p.title ?? '';
    if (pe.t) {
      const right = X > left + pw * 0.7;
      put(pe.t, 'x', X + (right ? -7 : 7));
      put(pe.t, 'y', Y - 7);
      put(pe.t, 'text-anchor', right ? 'end' : 'start');
      if (pe.t.textContent !== p.label) pe.t.textContent = p.label;
    }
  }
  return true;
}

/**
 * Make the live tree `a` look like the fresh tree `b` (same tag) in place: attributes and text
 * written only where they differ, children patched by position, replaced where the tag differs,
 * extra ones removed. A redraw of a plot whose axes did not change then rewrites its curves'
 * paths, not every element (a rebuilt SVG is styled, laid out and painted from scratch).
 * `map` gets each patched fresh element -> its live one.
 * @param {Element} a @param {Element} b @param {Map<Element, Element>} map
 */
function patch(a, b, map) {
  map.set(b, a);
  for (const { name, value } of b.attributes) if (a.getAttribute(name) !== value) a.setAttribute(name, value);
  for (const { name } of [...a.attributes]) if (!b.hasAttribute(name)) a.removeAttribute(name);
  const bs = [...b.childNodes];
  for (let i = 0; i < bs.length; i++) {
    const x = a.childNodes[i];
    const y = bs[i];
    if (!x) a.appendChild(y);
    else if (x.nodeType === 3 && y.nodeType === 3) {
      if (x.nodeValue !== y.nodeValue) x.nodeValue = y.nodeValue;
    } else if (x.nodeType === 1 && y.nodeType === 1 && /** @type {Element} */ (x).namespaceURI === /** @type {Element} */ (y).namespaceURI && /** @type {Element} */ (x).tagName === /** @type {Element} */ (y).tagName) {
      patch(/** @type {Element} */ (x), /** @type {Element} */ (y), map);
    } else a.replaceChild(y, x);
  }
  while (a.childNodes.length > bs.length) a.lastChild?.remove();
}

/**
 * Draw a line plot into `container` (an element; its content is replaced) and keep it sized
 * to the container's width. Returns { update(spec), destroy(), element, scale }. A redraw
 * patches the drawn SVG (and legend) in place.
 */
/** The plots drawn, by container (plotOf: for the plots' own exports, plot-exports.js). */
const PLOTS = new WeakMap();
/** The linePlot handle drawn into `container`, if any. @param {Element} container */
export const plotOf = (container) => PLOTS.get(container) ?? null;

export function linePlot(container, spec) {
  injectStyle();
  const root = document.createElement('div');
  root.className = 'fl-plot';
  container.replaceChildren(root, ...container.querySelectorAll(':scope > .plot-tools')); // (plot-exports.js)
  let current = spec;
  let lastWidth = 0;
  let knownWidth = 0; // from the ResizeObserver: a redraw need not read (and force) the layout
  let drawn = null;
  const handle = { element: root, scale: null, get spec() { return current; } };
  PLOTS.set(container, handle);
  const id = `flp${++uid}`; // (the clip path's id: the same at every redraw)

  function draw() {
    const w = knownWidth || Math.round(root.clientWidth || container.clientWidth || 480);
    lastWidth = w;
    const next = render(root, current, Math.max(200, w), id);
    const { svg, legend, scale } = next;
    handle.scale = scale;
    const [liveSvg, liveLegend] = [root.children[0], root.children[1]];
    if (drawn && liveSvg === drawn.svg && (liveLegend ?? null) === (drawn.legend ?? null) && !!legend === !!drawn.legend) {
      const map = new Map();
      patch(liveSvg, svg, map);
      if (legend && liveLegend) patch(liveLegend, legend, map);
      const live = (/** @type {any} */ e) => (e ? map.get(e) ?? e : null);
      drawn = { ...next, svg: liveSvg, legend: liveLegend ?? null, pointEls: next.pointEls.map((pe) => pe && { m: live(pe.m), t: live(pe.t) }) };
    } else {
      drawn = next;
      root.replaceChildren(svg, ...(legend ? [legend] : []));
    }
    if (current.testId) root.dataset.testid = current.testId;
  }
  draw();

  let raf = 0;
  const ro = typeof ResizeObserver !== 'undefined'
    ? new ResizeObserver(() => {
      const w = Math.round(root.clientWidth);
      knownWidth = w;
      if (w && Math.abs(w - lastWidth) > 1) {
        cancelAnimationFrame(raf);
        raf = requestAnimationFrame(draw);
      }
    })
    : null;
  ro?.observe(root);

  handle.update = (next) => { current = next; draw(); };
  /** Only the annotated points changed: move them in place if they fit the axes drawn. */
  handle.updatePoints = (points) => {
    if (!movePoints(drawn, (current.points ?? []).filter(Boolean), (points ?? []).filter(Boolean))) return false;
    current = { ...current, points };
    return true;
  };
  handle.destroy = () => { ro?.disconnect(); cancelAnimationFrame(raf); root.remove(); PLOTS.delete(container); };
  return handle;
}
