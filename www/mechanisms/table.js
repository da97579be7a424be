// @ts-check
// mechanisms.html: the readouts table, one row per model shown (the exact elastica first).
// Each row's cells carry the numbers as data attributes (data-x, data-fy, …) for the tests.
import { fmt, parasiticText } from './scenario.js';

/** @typedef {import('../models.js').ModelDef} ModelDef */

const td = (/** @type {string} */ text, /** @type {string} */ cls = '') => {
  const c = document.createElement('td');
  c.textContent = text;
  if (cls) c.className = cls;
  return c;
};

/**
 * @param {HTMLElement} tbody
 * @param {ModelDef[]} models
 * @param {Record<string, any>} results  per model: { result, readout, error, s }
 * @param {import('./scenario.js').DragState} s  the page's drag state now
 * @param {import('./presets.js').Preset} [p]  the preset (for the parasitic-motion text)
 * @param {import('./units.js').DisplayUnits} [U]  display units (default non-dimensional)
 */
export function renderTable(tbody, models, results, s, p = undefined, U = undefined) {
  const L = (/** @type {number} */ v) => fmt(v * (U?.k.length ?? 1));
  const F = (/** @type {number} */ v) => fmt(v * (U?.k.force ?? 1));
  const rows = [];
  for (const m of models) {
    const r = results[m.id];
    const tr = document.createElement('tr');
    tr.dataset.testid = `row-${m.id}`;
    tr.dataset.model = m.id;
    const name = document.createElement('th');
    name.scope = 'row';
    const sw = document.createElement('span');
    sw.className = `swatch m-${m.id}`;
    sw.setAttribute('aria-hidden', 'true');
    name.append(sw, m.short);
    tr.appendChild(name);
    const o = r?.readout;
    if (!o) {
      tr.append(td(r?.error ? '–' : 'solving…'), td(''), td(''), td(''), td(''), td(''), td(''), td(''), td(r?.error ? 'not converged' : '', 'bad'), td(r?.error ?? '', 'msg'));
      rows.push(tr);
      continue;
    }
    const f = o.reaction ?? o.load;
    const force = f ? `(${F(f[0])}, ${F(f[1])})${U ? ` ${U.u.force}` : ''} ${o.reaction ? 'reaction' : 'load'}` : '–';
    tr.append(
      td(`(${L(o.x)}, ${L(o.y)})${U ? ` ${U.u.length}` : ''}`),
      td(fmt(o.angle)),
      td(force),
      td(o.stiffness === Infinity ? `inextensible (\u221e) along (${fmt(o.u[0], 2)}, ${fmt(o.u[1], 2)})`
        : Number.isFinite(o.stiffness) ? `${U ? U.show('stiffness', o.stiffness) : fmt(o.stiffness)} along (${fmt(o.u[0], 2)}, ${fmt(o.u[1], 2)})` : '–'),
      ...stressCells(o.stress ?? [], U),
      td(p ? parasiticText(p, o, U ?? null) : o.parasitic),
      td(U ? U.show('moment', o.energy) : fmt(o.energy)),
    );
    const status = r.error ? 'not converged' : o.stable ? 'converged, stable' : 'converged, unstable';
    tr.append(td(status, r.error || !o.stable ? 'bad' : 'good'), td(r.error ? `${r.error} (showing the last equilibrium found)` : o.message, 'msg'));
    Object.assign(tr.dataset, {
      x: String(o.x), y: String(o.y), dx: String(o.dx), dy: String(o.dy), angle: String(o.angle),
      fx: String(o.reaction?.[0] ?? ''), fy: String(o.reaction?.[1] ?? ''), stiffness: String(o.stiffness),
      energy: String(o.energy), stable: String(o.stable), error: r.error ? 'true' : 'false',
      stressMax: JSON.stringify((o.stress ?? []).map((/** @type {any} */ x) => x?.max ?? null)),
      sf: JSON.stringify((o.stress ?? []).map((/** @type {any} */ x) => (x?.sf == null ? null : Number.isFinite(x.sf) ? x.sf : 'Infinity'))),
      mode: r.s.mode, stale: String(r.s !== s && (r.s.d[0] !== s.d[0] || r.s.d[1] !== s.d[1] || r.s.mode !== s.mode)),
    });
    rows.push(tr);
  }
  tbody.replaceChildren(...rows);
}

/**
 * The stress cells of a row: the largest bending stress (over the flexures, where: which
 * flexure and the arc length from its base) and the smallest safety factor σy/σmax, each
 * flexure's below in small print. '–' with flexures given by EI (no section: no stress).
 * @param {({max: number, at: number, sf: number | null} | null)[]} st
 * @param {import('./units.js').DisplayUnits} [U]
 */
function stressCells(st, U = undefined) {
  const has = st.filter(Boolean);
  if (!has.length) return [td('–'), td('–')];
  const S = (/** @type {number} */ v) => (U ? U.show('stress', v) : `${fmt(v)} EI/L\u2074`);
  const SF = (/** @type {number | null} */ v) => (v == null ? 'no σy' : Number.isFinite(v) ? fmt(v, 3) : '∞');
  let k = 0;
  st.forEach((x, i) => { if (x && x.max > (st[k]?.max ?? -1)) k = i; });
  const top = /** @type {{max: number, at: number, sf: number | null}} */ (st[k]);
  const many = st.length > 1;
  const cMax = td(`${S(top.max)}${many ? ` (flexure ${k + 1}` : ' ('}${many ? ', ' : ''}s = ${U ? U.show('length', top.at, 3) : `${fmt(top.at, 3)} L`})`);
  const sfs = st.map((x) => x?.sf ?? null);
  const known = sfs.filter((v) => v != null);
  const low = known.length ? Math.min(.../** @type {number[]} */ (known)) : null;
  const bad = low != null && low < 1;
  const cSf = td(`${bad ? '⚠ ' : ''}${SF(low)}${bad ? ' yielded' : ''}`, bad ? 'bad sf' : 'sf');
  if (many) {
    const list = (/** @type {(x: any, i: number) => string} */ f) => {
      const sm = document.createElement('small');
      sm.className = 'per-flexure';
      sm.textContent = st.map(f).join(' · ');
      return sm;
    };
    cMax.append(document.createElement('br'), list((x, i) => `${i + 1}: ${x ? S(x.max) : '–'}`));
    cSf.append(document.createElement('br'), list((x, i) => `${i + 1}: ${x ? SF(x.sf) : '–'}`));
  }
  return [cMax, cSf];
}
