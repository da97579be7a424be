// @ts-check
// Bending stress on the main page: each model's shape coloured by |σ| along its flexures
// (viridis, colour-blind safe; the model's own dash pattern kept through a mask), its legend
// (the page's stress units, or |σ|/σy when a yield stress is known), the stress table (largest
// stress, where, safety factor, first yield in the load sweep) and the yield warnings.
import { $, setProp, setText } from '../dom.js';
import { MODELS } from '../models.js';
import { sig } from '../tables.js';
import { fmt, show, toDisplay } from '../units.js';
import { render } from './picture.js';
import { rt, state, ui } from './state.js';
import { VIRIDIS, legendHTML, legendLabel, niceCeil, viridis } from '../stress-colours.js';

export { VIRIDIS };

const NS = 'http://www.w3.org/2000/svg';
const BINS = 32;

/**
 * A model's stress over its flexures (non-dimensional): the largest, on which flexure and
 * where, and the smallest safety factor (yield / max, the API's). Null without stresses.
 * @param {any} nd a result (units.js resultToNondim)
 */
export function modelStress(nd) {
  /** @type {{ max: number, at: number, flexure: number, safety: number | null } | null} */
  let out = null;
  let k = -1;
  for (const sg of nd?.segments ?? []) {
    if (sg.kind !== 'flexure') continue;
    k++;
    if (!sg.stress) continue;
    const prevSafety = out ? out.safety : null;
    if (!out || sg.stress.max > out.max) out = { max: sg.stress.max, at: sg.stress.at, flexure: k, safety: prevSafety };
    if (out && sg.stress.safety_factor != null) out.safety = Math.min(out.safety ?? Infinity, sg.stress.safety_factor);
  }
  return out;
}

/** The models whose stress is shown: visible, with a result. */
const shownModels = () => MODELS.filter((m) => ui().visible[m.id] && state.models[m.id]?.nd);

/** The colour scale: |σ|/σy from 0 to max(1, largest) with a yield stress, else |σ| (display units). */
export function stressScale() {
  const st = ui().stiffness;
  const yieldNd = st.from === 'section' ? st.yield : null;
  let hi = 0;
  for (const m of shownModels()) {
    const s = modelStress(state.models[m.id].nd);
    if (s && Number.isFinite(s.max)) hi = Math.max(hi, s.max);
  }
  if (yieldNd != null && yieldNd > 0) {
    const r = hi / yieldNd;
    return { ratio: true, yieldNd, top: Math.max(1, niceCeil(r)), label: '|σ| / σ_y', toValue: (v) => v / yieldNd };
  }
  const top = niceCeil(toDisplay(state.sys, 'stress', hi)) || 1;
  return { ratio: false, yieldNd: null, top, label: `|σ| [${state.sys.stress.unit}]`, toValue: (v) => toDisplay(state.sys, 'stress', v) };
}

const masks = new Map(); // model id -> { mask, maskPath, group, bins: path[] }

function partsOf(m) {
  let p = masks.get(m.id);
  if (p) return p;
  const mask = document.createElementNS(NS, 'mask');
  mask.id = `stress-mask-${m.id}`;
  mask.setAttribute('maskUnits', 'userSpaceOnUse');
  mask.setAttribute('x', '-10000');
  mask.setAttribute('y', '-10000');
  mask.setAttribute('width', '20000');
  mask.setAttribute('height', '20000');
  const maskPath = document.createElementNS(NS, 'path');
  // the model's own line (its dashes), white: as attributes, so that an exported SVG keeps them
  const attrs = { class: 'stress-mask-path', fill: 'none', stroke: '#fff', 'stroke-linecap': 'round', 'stroke-linejoin': 'round', 'vector-effect': 'non-scaling-stroke', 'stroke-width': String(m.drawing.width + 2.5) };
  if (m.drawing.dash) attrs['stroke-dasharray'] = m.drawing.dash;
  if (m.drawing.dashOffset) attrs['stroke-dashoffset'] = String(m.drawing.dashOffset);
  for (const [k, v] of Object.entries(attrs)) maskPath.setAttribute(k, v);
  mask.append(maskPath);
  rt.view.defs.append(mask);
  const group = document.createElementNS(NS, 'g');
  group.setAttribute('class', `stress-shape m-${m.id}`);
  group.setAttribute('data-testid', `stress-${m.id}`);
  group.setAttribute('mask', `url(#${mask.id})`);
  rt.view.overlay.append(group);
  const bins = [];
  for (let b = 0; b < BINS; b++) {
    const path = document.createElementNS(NS, 'path');
    path.setAttribute('class', 'stress-bin');
    path.style.stroke = viridis((b + 0.5) / BINS);
    path.style.strokeWidth = `${m.drawing.width + 2.5}px`;
    group.append(path);
    bins.push(path);
  }
  p = { mask, maskPath, group, bins };
  masks.set(m.id, p);
  return p;
}

/** Is the stress colouring on and possible (a section and material)? */
export const stressColouring = () => ui().stressColour && ui().stiffness.from === 'section';

/** Draw (or clear) the colouring over the shapes drawn (after rt.view.render). */
export function renderStress() {
  const on = stressColouring();
  const scale = on ? stressScale() : null;
  for (const m of MODELS) {
    const e = state.models[m.id];
    const drawIt = on && ui().visible[m.id] && e?.nd && e.nd.segments.some((s) => s.profile?.stress);
    if (!drawIt) {
      const p = masks.get(m.id);
      if (p && p.group.style.display !== 'none') p.group.style.display = 'none';
      continue;
    }
    const p = partsOf(m);
    if (p.group.style.display !== '') p.group.style.display = '';
    p.group.classList.toggle('stale', !!e.stale);
    const d = $(`shape-${m.id}`).getAttribute('d') ?? '';
    if (p.maskPath.getAttribute('d') !== d) p.maskPath.setAttribute('d', d);
    const ds = Array.from({ length: BINS }, () => '');
    for (const sg of e.nd.segments) {
      const st = sg.profile?.stress;
      if (!st) continue;
      const xs = sg.shape.x, ys = sg.shape.y;
      for (let i = 0; i + 1 < xs.length && i + 1 < st.length; i++) {
        const v = scale.toValue((st[i] + st[i + 1]) / 2);
        const b = Math.min(BINS - 1, Math.max(0, Math.floor((v / scale.top) * BINS)));
        const [x0, y0] = rt.view.toView(xs[i], ys[i]);
        const [x1, y1] = rt.view.toView(xs[i + 1], ys[i + 1]);
        ds[b] += `M${x0.toFixed(1)} ${y0.toFixed(1)}L${x1.toFixed(1)} ${y1.toFixed(1)}`;
      }
    }
    p.bins.forEach((path, b) => {
      const v = ds[b] || 'M0 0';
      if (path.getAttribute('d') !== v) path.setAttribute('d', v);
    });
  }
  renderLegend(scale);
}

export function wireStress() {
  const cb = /** @type {HTMLInputElement} */ ($('stress-colour'));
  cb.addEventListener('change', () => {
    ui().stressColour = cb.checked;
    render();
  });
}

/** The colour bar under the drawing. @param {ReturnType<typeof stressScale> | null} scale */
function renderLegend(scale) {
  const box = $('stress-legend');
  const help = $('stress-colour-help');
  const wanted = ui().stressColour;
  setProp(/** @type {HTMLInputElement} */ ($('stress-colour')), 'checked', wanted);
  const helpText = !wanted
    ? ''
    : ui().stiffness.from !== 'section'
      ? 'Stress needs a section and a material: choose “section + material” under Section & material.'
      : 'Each shape coloured by the bending stress along its flexures (viridis: dark = low, yellow = high); the dash patterns still tell the models apart.';
  if (help.textContent !== helpText) help.textContent = helpText;
  setProp(box, 'hidden', !scale);
  if (!scale) return;
  const key = JSON.stringify([scale.label, scale.top, scale.ratio]);
  if (box.dataset.key === key) return;
  box.dataset.key = key;
  const shared = { ratio: scale.ratio, top: scale.top, unit: state.sys.stress.unit };
  box.innerHTML = legendHTML(shared);
  box.setAttribute('aria-label', legendLabel(shared));
}

/** The badges' yield warning: one badge, the exact model's safety factor (or the lowest) and how many models yield. */
export function yieldBadges() {
  if (ui().stiffness.from !== 'section') return [];
  const low = [];
  for (const m of shownModels()) {
    const e = state.models[m.id];
    const s = modelStress(e.nd);
    if (s?.safety != null && s.safety < 1 && !e.stale) low.push({ m, sf: s.safety });
  }
  if (!low.length) return [];
  const first = low.find((x) => x.m.id === 'exact') ?? low.reduce((a, b) => (b.sf < a.sf ? b : a));
  const more = low.length - 1;
  return [`<span class="badge bad" data-testid="yield-badge">⚠ yielded: ${first.m.short} safety factor ${fmt(first.sf, 2)} &lt; 1${more ? ` (and ${more} other model${more > 1 ? 's' : ''})` : ''}</span>`];
}

/** The stress table: per model the largest stress, where, the safety factor and the first yield. */
export function renderStressTable() {
  const body = $('stress-body');
  const sec = $('stress-section');
  const on = ui().stiffness.from === 'section';
  setProp($('stress-empty'), 'hidden', on);
  setProp($('stress-table-wrap'), 'hidden', !on);
  setProp($('stress-help'), 'hidden', !on);
  if (!on) return;
  const sys = state.sys;
  const curves = rt.plots?.last?.curves ?? null;
  const nFlex = (state.shownMech?.segments ?? []).filter((s) => s.flexure).length;
  const warn = [];
  for (const m of MODELS) {
    let row = /** @type {HTMLTableRowElement | null} */ (document.getElementById(`stress-row-${m.id}`));
    if (!row) {
      row = document.createElement('tr');
      row.id = `stress-row-${m.id}`;
      row.dataset.testid = `stress-row-${m.id}`;
      row.innerHTML = `<th scope="row"><span class="swatch m-${m.id}" aria-hidden="true"></span><span class="nm"></span></th>` +
        '<td data-col="max"></td><td data-col="at"></td><td data-col="sf"></td><td data-col="yield"></td>';
      body.append(row);
    }
    setText(row.querySelector('.nm'), m.short);
    const e = state.models[m.id];
    const shown = ui().visible[m.id] && e?.nd;
    setProp(row, 'hidden', !shown);
    if (!shown) continue;
    const s = modelStress(e.nd);
    const cells = Object.fromEntries([...row.querySelectorAll('td')].map((td) => [td.dataset.col, td]));
    setText(cells.max, s ? sig(toDisplay(sys, 'stress', s.max), 4) : '—');
    setText(cells.at, s ? `${show(sys, 'length', s.at, 3)}${nFlex > 1 ? ` (flexure ${s.flexure + 1})` : ''}` : '—');
    const sf = s?.safety;
    const yielded = sf != null && sf < 1;
    setText(cells.sf, sf == null ? 'no σy' : `${yielded ? '⚠ ' : ''}${Number.isFinite(sf) ? fmt(sf, 2) : '∞'}${yielded ? ' yielded' : ''}`);
    cells.sf.dataset.value = sf == null ? '' : String(sf);
    cells.sf.classList.toggle('bad', yielded);
    row.classList.toggle('flagged', yielded);
    if (yielded && !e.stale) warn.push(m.short);
    const y = curves?.models?.[m.id]?.yieldAt;
    const hasYield = ui().stiffness.yield != null;
    setText(cells.yield, !hasYield ? '—' : y ? `${fmt(y.x, 3)} (λ = ${fmt(y.lambda, 3)})` : curves?.models?.[m.id] ? `none up to λ = ${ui().plots.lambdaMax}` : '…');
    cells.yield.dataset.lambda = y ? String(y.lambda) : '';
    cells.yield.dataset.load = y ? String(y.x) : '';
  }
  const wm = $('stress-warning');
  const text = warn.length ? `⚠ Yielded: ${warn.join(', ')} — the largest bending stress exceeds the yield stress (safety factor < 1); the linear-elastic results are no longer valid there.` : '';
  setText(wm, text);
  setProp(wm, 'hidden', !warn.length);
  sec.classList.toggle('yielded', !!warn.length);
}
