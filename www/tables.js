// @ts-check
// The two result tables: tip pose per model, and the compliance at every probe per model
// (paper 001, Table 1: max/min compliance and major-axis angle, with the difference from the
// exact elastica). Presentation only.
import { MODELS } from './models.js';
import { fmt, show, toDisplay } from './units.js';

const deg = (a) => (a * 180) / Math.PI;

/** Below this a difference is rounding at the solvers' tolerance (≈ 1e-11 relative), shown as 0. */
const NOISE = 1e-12;

/** Short number for the error columns: fixed decimals, or a 2-digit mantissa when tiny; a
 * difference below {@link NOISE} is shown as 0 (it changes with the path a solve took). */
export function compact(v, digits) {
  if (Number.isFinite(v) && Math.abs(v) < NOISE) return fmt(0, digits);
  if (Number.isFinite(v) && v !== 0 && Math.abs(v) < 10 ** -digits) return v.toExponential(1).replace(/-/g, '−');
  return fmt(v, digits);
}

/** Four significant digits, exponent for very small or large values. */
export function sig(v, n = 4) {
  if (v == null || Number.isNaN(v)) return '—';
  if (!Number.isFinite(v)) return v > 0 ? '∞' : '−∞';
  if (v === 0) return '0';
  const a = Math.abs(v);
  const s = a >= 1e-3 && a < 1e4 ? v.toPrecision(n) : v.toExponential(n - 2);
  return s.replace(/-/g, '−').replace('e+', 'e');
}

/** Signed percentage / degree difference. */
function pct(v, ref) {
  if (!Number.isFinite(v) || !Number.isFinite(ref) || Math.abs(ref) < 1e-300) return '—';
  const p = ((v - ref) / Math.abs(ref)) * 100;
  const a = Math.abs(p);
  const s = a < 0.01 ? p.toExponential(0) : a < 10 ? p.toFixed(2) : a < 1000 ? p.toFixed(1) : p.toExponential(1);
  return `${p > 0 ? '+' : ''}${s.replace(/-/g, '−').replace('e+', 'e')} %`;
}

/** Difference of two undirected axis angles, wrapped to (−90°, 90°]. */
export function axisDiff(a, b) {
  let d = deg(a - b);
  d = ((((d + 90) % 180) + 180) % 180) - 90;
  return d === -90 ? 90 : d;
}

/**
 * Is a model's equilibrium on another branch than the exact one's? Two signs, either enough:
 *  - the tip angles are more than π apart (wound up differently);
 *  - the tips moved from rest in opposite directions (the displacements more than 90° apart), each
 *    by more than 5 % of the chain's length: a mirror equilibrium (buckled up against down, the tip
 *    swung the other way round the base) at a winding that can be under π apart.
 * A tip merely far from the exact one is not enough: PRB's finger under a tendon is 0.76 of the
 * chain's length off and 75° too little bent, on the same branch (its displacement points the same
 * way), only too stiff.
 * @param {any} nd  a model's result (nondim) @param {any} ex  the exact model's
 * @param {{ x: number, y: number, length: number } | null} [rest]  the unloaded tip and the chain's
 *   length (without it only the winding is compared)
 */
export function otherBranch(nd, ex, rest = null) {
  const a = nd?.tip, b = ex?.tip;
  if (!a || !b || nd === ex) return false;
  if (Math.abs(a.angle - b.angle) > Math.PI) return true;
  if (!rest || !(rest.length > 0)) return false;
  const ex0 = b.x - rest.x, ey0 = b.y - rest.y, mx = a.x - rest.x, my = a.y - rest.y;
  const ne = Math.hypot(ex0, ey0), nm = Math.hypot(mx, my);
  if (!(ne > 0.05 * rest.length && nm > 0.05 * rest.length)) return false;
  return ex0 * mx + ey0 * my < 0;
}

/**
 * The unloaded tip of a mechanism and its length along the chain (for {@link otherBranch}).
 * @param {any} mm  a mechanism (mechanism.js), non-dimensional
 * @returns {{ x: number, y: number, length: number } | null}
 */
export function restTip(mm) {
  let p = { ...(mm?.base ?? { x: 0, y: 0, angle: 0 }) };
  let length = 0;
  for (const s of mm?.segments ?? []) {
    const L = s.flexure ? s.flexure.length : s.rigid ? s.rigid.length : 0;
    const a = p.angle + (s.rigid ? s.rigid.angle ?? 0 : 0);
    p = { x: p.x + L * Math.cos(a), y: p.y + L * Math.sin(a), angle: a };
    length += Math.abs(L);
  }
  return mm?.segments?.length ? { x: p.x, y: p.y, length } : null;
}

/** @param {any} entry @param {boolean} visible @param {any} [ex] the exact result (nondim) @param {{ x: number, y: number, length: number } | null} [rest] */
export function stateCell(entry, visible, ex, rest = null) {
  if (!visible && entry?.outdated) return { icon: '–', text: 'hidden, not solved', cls: 'muted' };
  if (!entry?.nd) return { icon: '⚠', text: visible ? 'no result' : 'hidden, not solved', cls: visible ? 'bad' : 'muted' };
  if (entry.stale) return { icon: '⚠', text: `${entry.staleReason ?? 'failed'}, last good shown`, cls: 'bad' };
  if (entry.nd.stable === false) return { icon: '⚠', text: 'UNSTABLE', cls: 'bad' };
  const branch = otherBranch(entry.nd, ex, rest) ? ' · ≠ other branch than exact' : '';
  const ms = Number.isFinite(entry.ms) ? ` · ${entry.ms < 0.01 ? '<0.01' : entry.ms < 1 ? entry.ms.toFixed(2) : entry.ms.toFixed(1)} ms` : '';
  return { icon: branch ? '≠' : '✓', text: `stable · ${entry.nd.iterations ?? '?'} it${ms}${branch}`, cls: branch ? 'bad' : 'good' };
}

// writes only when the value changes (an unchanged write still invalidates style and layout)
function setText(e, t) {
  if (e.textContent !== t) e.textContent = t;
}

function setProp(e, k, v) {
  if (e[k] !== v) e[k] = v;
}

export function renderTipTable(body, { sys, models, visible, rest = null }) {
  const ex = models.exact?.nd;
  for (const m of MODELS) {
    let row = document.getElementById(`row-${m.id}`);
    if (!row) {
      row = document.createElement('tr');
      row.id = `row-${m.id}`;
      row.dataset.testid = `row-${m.id}`;
      row.innerHTML =
        `<th scope="row" title="${m.title}"><span class="swatch m-${m.id}" aria-hidden="true"></span>${m.short}</th>` +
        '<td data-col="x"></td><td data-col="y"></td><td data-col="angle"></td>' +
        '<td data-col="dr"></td><td data-col="dtheta"></td><td data-col="state"></td>';
      body.appendChild(row);
    }
    const th = row.querySelector('th');
    if (th.lastChild?.textContent !== m.short) {
      th.lastChild.textContent = m.short;
      th.title = m.title;
    }
    const e = models[m.id];
    const nd = e?.nd;
    const cells = Object.fromEntries([...row.querySelectorAll('td')].map((td) => [td.dataset.col, td]));
    setText(cells.x, nd?.tip ? show(sys, 'length', nd.tip.x) : '—');
    setText(cells.y, nd?.tip ? show(sys, 'length', nd.tip.y) : '—');
    setText(cells.angle, nd?.tip ? fmt(deg(nd.tip.angle), 2) : '—');
    if (m.id === 'exact') {
      setText(cells.dr, 'ref.');
      setText(cells.dtheta, 'ref.');
    } else if (nd?.tip && ex?.tip) {
      const dr = Math.hypot(nd.tip.x - ex.tip.x, nd.tip.y - ex.tip.y);
      setText(cells.dr, compact(toDisplay(sys, 'length', dr), sys.length.digits));
      setProp(cells.dr, 'title', `${fmt(dr * 100, 3)} % of L`);
      setText(cells.dtheta, compact(deg(nd.tip.angle - ex.tip.angle), 2));
    } else {
      setText(cells.dr, '—');
      setText(cells.dtheta, '—');
    }
    const st = stateCell(e, visible[m.id], m.id === 'exact' ? null : ex, rest);
    if (!cells.state.firstChild) cells.state.innerHTML = '<span class="st-icon" aria-hidden="true"></span> <span class="st-text"></span>';
    setText(cells.state.firstChild, st.icon);
    setText(cells.state.lastChild, st.text);
    setProp(cells.state, 'className', st.cls);
    setProp(cells.state, 'title', st.text);
    if (cells.state.getAttribute('aria-label') !== st.text) cells.state.setAttribute('aria-label', st.text);
    row.classList.toggle('hidden-model', !visible[m.id]);
    row.classList.toggle('flagged', st.cls === 'bad');
  }
}

/** probeLabels: one label per probe ("Pad 1 · segment 1 at (−1.5, 0.3) L"). */
export function renderComplianceTable(body, { sys, models, visible, probeLabels }) {
  const nProbes = probeLabels.length;
  const sigKey = `${nProbes}|${MODELS.map((m) => m.short).join(',')}`;
  if (body.dataset.sig !== sigKey) {
    body.dataset.sig = sigKey;
    let html = '';
    for (let j = 0; j < nProbes; j++) {
      html += `<tr class="probe-head" id="probe-head-${j}"><th scope="colgroup" colspan="4" id="probe-th-${j}"></th></tr>`;
      for (const m of MODELS) {
        html +=
          `<tr id="c-${j}-${m.id}" data-testid="c-${j}-${m.id}" data-probe="${j}" data-model="${m.id}">` +
          `<th scope="row" headers="probe-th-${j}" title="${m.title}"><span class="swatch m-${m.id}" aria-hidden="true"></span>${m.short}</th>` +
          '<td data-col="max"><span class="v"></span><span class="d"></span></td>' +
          '<td data-col="min"><span class="v"></span><span class="d"></span></td>' +
          '<td data-col="angle"><span class="v"></span><span class="d"></span></td></tr>';
      }
    }
    if (nProbes === 0) html = '<tr><td colspan="4" class="empty">No probes: add one in the editor.</td></tr>';
    body.innerHTML = html;
  }
  const cu = (v) => toDisplay(sys, 'compliance', v);
  for (let j = 0; j < nProbes; j++) {
    setText(document.getElementById(`probe-th-${j}`), probeLabels[j]);
    const exE = models.exact?.nd?.probes?.[j]?.ellipse;
    for (const m of MODELS) {
      const row = document.getElementById(`c-${j}-${m.id}`);
      const entry = models[m.id];
      const e = entry?.nd?.probes?.[j]?.ellipse;
      const [cMax, cMin, cAng] = row.querySelectorAll('td');
      const ok = e && Number.isFinite(e.major) && Number.isFinite(e.minor);
      // a rank-1 compliance (one DOF reaching the point): round-off minor shown as 0
      const rank1 = ok && Math.abs(e.minor) <= 1e-9 * Math.abs(e.major);
      const minor = rank1 ? 0 : e?.minor;
      const exMinor = exE && Math.abs(exE.minor) <= 1e-9 * Math.abs(exE.major) ? 0 : exE?.minor;
      const zero = ok && Math.abs(e.major) < 1e-300;
      setText(cMax.firstChild, ok ? sig(cu(e.major)) : '—');
      setText(cMin.firstChild, ok ? (rank1 && !zero ? '0' : sig(cu(minor))) : '—');
      setText(cAng.firstChild, ok && !zero ? fmt(deg(e.angle), 1) : '—');
      cMin.classList.toggle('rank1', !!(rank1 && !zero));
      setProp(cMin, 'title', rank1 && !zero ? 'rank 1: this model moves the point along one direction only' : '');
      if (m.id === 'exact') {
        setText(cMax.lastChild, ok ? 'ref.' : '');
        setText(cMin.lastChild, ok ? (rank1 && !zero ? 'rank 1' : 'ref.') : '');
        setText(cAng.lastChild, ok ? 'ref.' : '');
      } else {
        const have = ok && exE && !zero;
        setText(cMax.lastChild, have ? pct(e.major, exE.major) : '');
        setText(cMin.lastChild, have ? (rank1 ? 'rank 1' : pct(minor, exMinor)) : '');
        const da = have ? axisDiff(e.angle, exE.angle) : 0;
        setText(cAng.lastChild, have ? `${da >= 0 ? '+' : ''}${compact(da, 1)}°` : '');
      }
      row.classList.toggle('hidden-model', !visible[m.id]);
      row.classList.toggle('flagged', !!entry?.stale);
    }
  }
}
