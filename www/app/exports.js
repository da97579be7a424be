// @ts-check
// Exports (SVG, PNG, CSV, JSON) and the share panel.
import { $ } from '../dom.js';
import { VB_H, VB_W } from '../draw.js';
import { MODELS } from '../models.js';
import { mechToSolver, toDisplay } from '../units.js';
import { copyLink, getUiState, linkMessage, restoreFromHash, scheduleHash, writeHash } from './link.js';
import { panel, renderPanel } from './panel.js';
import { plotCurves, renderPlots, requestSweep } from './plots.js';
import { profileSections } from './profile-plot.js';
import { VIRIDIS, stressColouring, stressScale } from './stress.js';
import { mech, rt, state, ui } from './state.js';

// ---------------------------------------------------------------- exports

// not needed for the first picture: export.js is loaded on first use (dynamic import)
export const loadExport = async () => (rt.exportMod ??= await import('../export.js'));

/** JSON.stringify that writes typed arrays as arrays. */
/** @param {unknown} v @param {number} [indent] */
export const jsonText = (v, indent) => JSON.stringify(v, (k, x) => (ArrayBuffer.isView(x) ? Array.from(/** @type {ArrayLike<number>} */ (/** @type {unknown} */ (x))) : x), indent);

export function exportBase() {
  const stamp = new Date().toISOString().replace(/\..*$/, '').replace(/[-:]/g, '').replace('T', '-');
  return `flexlab-${ui().preset ?? 'custom'}-${stamp}`;
}

export function exportMeta() {
  writeHash(true);
  return {
    flexlab: rt.solver?.version ?? null,
    exported: new Date().toISOString(),
    units: { id: state.sys.id, name: state.sys.name, description: state.sys.description },
    link: rt.lastHash ? `${location.origin}${location.pathname}#${rt.lastHash}` : null,
    ui: getUiState(),
  };
}

/** The drawing as standalone SVG text (theme colours resolved, a legend, the state in metadata). */
export async function drawingSvg() {
  const { standaloneSvg } = await loadExport();
  const svg = $('view');
  return standaloneSvg(svg, {
    metadata: exportMeta(),
    drop: '.handles',
    decorate: (clone) => {
      const NS = 'http://www.w3.org/2000/svg';
      const g = document.createElementNS(NS, 'g');
      g.setAttribute('id', 'export-legend');
      const shown = MODELS.filter((m) => ui().visible[m.id] && state.models[m.id]?.nd);
      const fg = getComputedStyle(svg).color;
      const bg = getComputedStyle(svg.querySelector('.bg')).fill;
      const box = document.createElementNS(NS, 'rect');
      // bottom left, above the x tick labels (the top left holds the y axis name)
      const top = VB_H - 44 - (14 + 26 * shown.length);
      Object.entries({ x: 46, y: top, width: 250, height: 14 + 26 * shown.length, rx: 6 }).forEach(([k, v]) => box.setAttribute(k, String(v)));
      box.setAttribute('style', `fill:${bg};fill-opacity:0.9;stroke:${fg};stroke-opacity:0.3`);
      g.appendChild(box);
      shown.forEach((m, i) => {
        const cs = getComputedStyle($(`shape-${m.id}`));
        const y = top + 20 + 26 * i;
        const line = document.createElementNS(NS, 'line');
        Object.entries({ x1: 58, x2: 118, y1: y, y2: y }).forEach(([k, v]) => line.setAttribute(k, String(v)));
        line.setAttribute('style', `stroke:${cs.stroke};stroke-width:${cs.strokeWidth};stroke-dasharray:${cs.strokeDasharray};fill:none;stroke-linecap:round`);
        const t = document.createElementNS(NS, 'text');
        t.setAttribute('x', '130');
        t.setAttribute('y', String(y + 6));
        t.setAttribute('style', `fill:${fg};font:17px system-ui, sans-serif`);
        t.textContent = `${m.label}${state.models[m.id].stale ? ' (last good)' : ''}`;
        g.append(line, t);
      });
      clone.appendChild(g);
      // the stress colour scale, above the models' legend
      const sc = stressColouring() ? stressScale() : null;
      if (sc) {
        const defs = clone.querySelector('defs') ?? clone.insertBefore(document.createElementNS(NS, 'defs'), clone.firstChild);
        const lg = document.createElementNS(NS, 'linearGradient');
        lg.setAttribute('id', 'export-stress-scale');
        VIRIDIS.forEach((c, i) => {
          const st = document.createElementNS(NS, 'stop');
          st.setAttribute('offset', String(i / (VIRIDIS.length - 1)));
          st.setAttribute('stop-color', c);
          lg.appendChild(st);
        });
        defs.appendChild(lg);
        const y0 = top - 24;
        const back = document.createElementNS(NS, 'rect');
        Object.entries({ x: 40, y: y0 - 26, width: 262, height: 44, rx: 6 }).forEach(([k, v]) => back.setAttribute(k, String(v)));
        back.setAttribute('style', `fill:${bg};fill-opacity:0.9;stroke:${fg};stroke-opacity:0.3`);
        g.appendChild(back);
        const bar = document.createElementNS(NS, 'rect');
        Object.entries({ x: 46, y: y0, width: 250, height: 12, fill: 'url(#export-stress-scale)' }).forEach(([k, v]) => bar.setAttribute(k, String(v)));
        const t = document.createElementNS(NS, 'text');
        t.setAttribute('x', '46');
        t.setAttribute('y', String(y0 - 6));
        t.setAttribute('style', `fill:${fg};font:15px system-ui, sans-serif`);
        t.textContent = `${sc.ratio ? '|σ|/σy' : `|σ| [${state.sys.stress.unit}]`}: 0 to ${Number(sc.top.toPrecision(3))}${sc.ratio ? ' (yield = 1)' : ''}`;
        g.append(bar, t);
      }
    },
  });
}

export async function exportPng() {
  const text = await drawingSvg();
  const { svgToPng, download } = await loadExport();
  const bg = getComputedStyle($('view').querySelector('.bg')).fill;
  const blob = await svgToPng(text, { width: VB_W, height: VB_H, scale: 2, bg, text: jsonText(exportMeta()) });
  download(blob, `${exportBase()}.png`);
}

/**
 * An export shows what the tables show: a panel update that waits (a drag throttles it) is
 * done first, so that the tables and the exported results are of the same solve round.
 */
function panelNow() {
  if (panel.pending || panel.timer || state.inputsStale) renderPanel();
}

/** Results in the units shown: tip poses, segment poses, shapes, probe compliances, sweep curves. */
export function exportTables() {
  panelNow();
  const sys = state.sys;
  const L = (v) => toDisplay(sys, 'length', v);
  const Cu = (v) => toDisplay(sys, 'compliance', v);
  const deg = (a) => (a * 180) / Math.PI;
  const lu = sys.length.unit, cu = sys.compliance.unit;
  const mm = state.shownMech ?? mech();
  const ex = state.models.exact?.nd;
  const shown = MODELS.filter((m) => state.models[m.id]?.nd);
  const tips = [], poses = [], shapes = [], comps = [], loads = [];
  for (const m of shown) {
    const e = state.models[m.id];
    const nd = e.nd;
    const t = nd.tip;
    const dr = ex?.tip && t ? Math.hypot(t.x - ex.tip.x, t.y - ex.tip.y) : NaN;
    tips.push([m.id, e.stale ? `stale (${e.staleReason})` : nd.status, nd.stable, L(t?.x), L(t?.y), deg(t?.angle), L(dr), deg(t.angle - (ex?.tip?.angle ?? NaN)), nd.iterations, nd.message ?? '']);
    nd.segments.forEach((sg, i) => {
      poses.push([m.id, i, sg.kind, L(sg.start?.x), L(sg.start?.y), deg(sg.start?.angle), L(sg.end?.x), L(sg.end?.y), deg(sg.end?.angle)]);
      sg.shape.x.forEach((x, k) => shapes.push([m.id, i, sg.kind, k, L(x), L(sg.shape.y[k])]));
    });
    nd.probes.forEach((p, j) => {
      const c = p.compliance ?? [[NaN, NaN], [NaN, NaN]];
      comps.push([m.id, j, L(p.position?.[0]), L(p.position?.[1]), Cu(c[0][0]), Cu(c[0][1]), Cu(c[1][0]), Cu(c[1][1]), Cu(p.ellipse?.major), Cu(p.ellipse?.minor), deg(p.ellipse?.angle)]);
    });
  }
  mm.loads.forEach((l, i) => loads.push([i, l.segment, L(l.at[0]), L(l.at[1]), toDisplay(sys, 'force', l.force[0]), toDisplay(sys, 'force', l.force[1]), toDisplay(sys, 'moment', l.moment)]));
  const sections = [
    { title: 'Loads (on the mechanism drawn)', header: ['load', 'segment', `u [${lu}]`, `v [${lu}]`, `fx [${sys.force.unit}]`, `fy [${sys.force.unit}]`, `m [${sys.moment.unit}]`], rows: loads },
    { title: 'Tip poses (end of the last segment)', header: ['model', 'status', 'stable', `x_tip [${lu}]`, `y_tip [${lu}]`, 'theta_tip [deg]', `dr_vs_exact [${lu}]`, 'dtheta_vs_exact [deg]', 'iterations', 'message'], rows: tips },
    { title: 'Segment poses', header: ['model', 'segment', 'kind', `x_start [${lu}]`, `y_start [${lu}]`, 'angle_start [deg]', `x_end [${lu}]`, `y_end [${lu}]`, 'angle_end [deg]'], rows: poses },
    { title: 'Probe compliances (C = J K^-1 J^T, paper 001 eq. 24)', header: ['model', 'probe', `x [${lu}]`, `y [${lu}]`, `c_xx [${cu}]`, `c_xy [${cu}]`, `c_yx [${cu}]`, `c_yy [${cu}]`, `major [${cu}]`, `minor [${cu}]`, 'major_axis [deg]'], rows: comps },
  ];
  const cv = plotCurves();
  if (cv) {
    const rows = [];
    for (const [id, c] of Object.entries(cv.curves.models)) {
      cv.curves.x.forEach((x, i) => rows.push([id, cv.lambdas[i], x, c.defl[i], c.err[i], c.major[i], c.minor[i]]));
    }
    sections.push({
      title: `Load sweep at ${cv.labels.pad}: loads x lambda; x = ${cv.labels.x}; empty = no equilibrium followed`,
      header: ['model', 'lambda', 'load', `deflection [${lu}]`, `error_vs_exact [${lu}]`, `c_major [${cu}]`, `c_minor [${cu}]`],
      rows,
    });
  }
  sections.push(...profileSections());
  sections.push({ title: 'Shapes (points along each segment)', header: ['model', 'segment', 'kind', 'i', `x [${lu}]`, `y [${lu}]`], rows: shapes });
  return sections;
}

export async function exportCsv() {
  const { toCSV, download } = await loadExport();
  const meta = exportMeta();
  const text = toCSV(
    [`Flexlab ${meta.flexlab} export, ${meta.exported}`, `units: ${state.sys.name} (${state.sys.description})`, `link: ${meta.link ?? ''}`],
    exportTables(),
  );
  download(new Blob([text], { type: 'text/csv' }), `${exportBase()}.csv`);
  return text;
}

export function exportJsonData() {
  panelNow();
  const meta = exportMeta();
  const mm = state.shownMech ?? mech();
  const results = {};
  for (const m of MODELS) {
    const e = state.models[m.id];
    if (!e?.raw) continue;
    results[m.id] = { stale: !!e.stale, staleReason: e.staleReason ?? null, hidden: !ui().visible[m.id], ms: e.ms, ...e.raw };
  }
  const cv = plotCurves();
  return {
    format: 'flexlab-export',
    formatVersion: 1,
    ...meta,
    note: 'scenario and results are in the solver units of the chosen system (non-dimensional: L = EI = 1; steel: m, N, N·m); curves in the units shown',
    scenario: mechToSolver(state.sys, mm, 'exact', undefined, [], ui().stiffness),
    results,
    curves: cv ? { pad: cv.labels.pad, x: cv.labels.x, lengthUnit: state.sys.length.unit, complianceUnit: state.sys.compliance.unit, lambda: cv.lambdas, load: cv.curves.x, models: cv.curves.models } : null,
  };
}

export async function exportJson() {
  const { download } = await loadExport();
  const text = jsonText(exportJsonData(), 1);
  download(new Blob([text], { type: 'application/json' }), `${exportBase()}.json`);
  return text;
}

export function wireShare() {
  $('copy-link').addEventListener('click', () => { copyLink(); });
  $('link-field').addEventListener('focus', (ev) => ev.target.select());
  const guard = (f, what) => async () => {
    try {
      await f();
      $('share-status').textContent = `${what} exported.`;
    } catch (e) {
      $('share-status').textContent = `${what} export failed: ${e?.message ?? e}`;
    }
  };
  $('export-svg').addEventListener('click', guard(async () => {
    const text = await drawingSvg();
    (await loadExport()).download(new Blob([text], { type: 'image/svg+xml' }), `${exportBase()}.svg`);
  }, 'SVG'));
  $('export-png').addEventListener('click', guard(exportPng, 'PNG'));
  $('export-csv').addEventListener('click', guard(exportCsv, 'CSV'));
  $('export-json').addEventListener('click', guard(exportJson, 'JSON'));
  $('link-message').querySelector('button').addEventListener('click', () => linkMessage(null));
  $('sweep-max').addEventListener('change', (ev) => {
    const v = Number(ev.target.value);
    if (!(v >= 1 && v <= 4)) return;
    ui().plots.lambdaMax = v;
    requestSweep();
    renderPlots();
    scheduleHash();
  });
  window.addEventListener('hashchange', () => {
    if (location.hash.slice(1) === rt.lastHash) return;
    restoreFromHash();
  });
}

