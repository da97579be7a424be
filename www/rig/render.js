// @ts-check
// Rendering the scene: the main view (to scale) and the two flexure close-ups.
import { $ } from '../dom.js';
import { buildScene, sceneBox } from './scene.js';
import { MM, state } from './state.js';

// ------------------------------------------------------------------ rendering

export const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
export const pts2 = (pts, map) => pts.map((q) => { const m = map(q); return `${m[0].toFixed(1)},${m[1].toFixed(1)}`; }).join(' ');

/**
 * SVG markup of `items` under `map` (world m -> px) with `k` px per m.
 * @param {any[]} items
 * @param {(q: number[]) => number[]} map
 * @param {number} k
 * @param {{ labels?: string | false, small?: boolean }} [options]
 */
export function renderItems(items, map, k, { labels = 'main', small = false } = {}) {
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

export function overlayMarkup(ov, map) {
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

export function niceLength(target) {
  const mag = 10 ** Math.floor(Math.log10(target));
  for (const f of [5, 2, 1]) if (f * mag <= target) return f * mag;
  return mag;
}

export function drawMain(items) {
  const svg = $('rig');
  const W = Math.max(240, Math.round(svg.parentElement.clientWidth || 600));
  const H = Math.round(Math.min(540, Math.max(200, W * 0.46)));
  const box = sceneBox(items, state.overlay);
  // Keep the view unless the arm leaves it or shrinks well inside it (no jitter while dragging).
  // (and at least EDGE px: the end marker, 10 px about its point, and its label above it stay
  // inside the view in every pose)
  const pad = 0.07;
  const EDGE = 28;
  const fitted = () => {
    const bw = box.x1 - box.x0;
    const bh = box.y1 - box.y0;
    const cx = (box.x0 + box.x1) / 2;
    const cy = (box.y0 + box.y1) / 2;
    const k = Math.max((bw * (1 + 2 * pad)) / W, (bh * (1 + 2 * pad)) / H, bw / (W - 2 * EDGE), bh / (H - 2 * EDGE));
    return { x0: cx - (k * W) / 2, x1: cx + (k * W) / 2, y0: cy - (k * H) / 2, y1: cy + (k * H) / 2, W, H };
  };
  let v = state.view;
  const e = v ? (EDGE * (v.x1 - v.x0)) / W : 0;
  const inside = v && v.W === W && v.H === H
    && box.x0 >= v.x0 + e && box.x1 <= v.x1 - e && box.y0 >= v.y0 + e && box.y1 <= v.y1 - e;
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

export function drawInset(items, svgId, frame, scaleId) {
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

export function draw() {
  const r = state.last;
  if (!r) return;
  const items = buildScene(r);
  drawMain(items);
  drawInset(items, 'inset-1', [0, 0, 0], 'inset-1-scale');
  drawInset(items, 'inset-2', r.frames[1], 'inset-2-scale');
}

