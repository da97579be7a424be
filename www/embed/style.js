// @ts-check
// <flexlab-view>'s shadow-DOM style sheet and colours: every colour a --flexlab-<name> custom
// property for the host page to set, else the Flexlab page palette (theme.css) where the host
// has it, else built-in light and dark defaults chosen by the element's color-scheme (which
// host-theme.js sets from the host page's own background). Also the SVG helpers of the drawing.
import { MODELS } from '../models.js';

const NS = 'http://www.w3.org/2000/svg';

// The element's colours: [name, the Flexlab page variable (theme.css) it follows when the host
// has it (or null), light default, dark default]. Each is --flexlab-<name> for the host page to set.
const PALETTE = [
  ['fg', '--fg', '#1d2733', '#e6e9ed'],
  ['bg', '--panel', '#ffffff', '#1a1f25'],
  ['border', '--border', '#d5dbe1', '#2f3741'],
  ['muted', '--muted', '#5a6672', '#9aa4ae'],
  ['grid', '--grid-minor', '#eef1f4', '#1e252d'],
  ['axis', '--grid-major', '#c5ccd3', '#3a4550'],
  ['undeformed', '--axis', '#8a949e', '#6d7884'],
  ['force', '--c-force', '#2f3b45', '#e6e9ed'],
  ['knob', '--panel', '#ffffff', '#1a1f25'],
  ['focus', '--focus', '#1f5fbf', '#7cc0ff'],
  ['focus-bg', null, '#dbe8ff', '#1d3557'],
  ['clamp', null, '#c9d0d7', '#3a434d'],
  ['clamp-edge', '--clamp', '#6b7782', '#9aa4ae'],
  ['tendon', '--c-tendon', '#6d4c41', '#d7b89c'],
  ['bone', '--bone', 'rgba(31, 95, 191, 0.13)', 'rgba(110, 168, 255, 0.16)'],
  ['error', '--bad', '#8a1c12', '#ff8a80'],
  ['error-bg', '--bad-bg', '#fdecea', '#3a1d1d'],
];
/** The light colour in a models.js colour "var(--c-id, #hex)" (the models' light palette). */
const lightOf = (color) => /#[0-9a-f]{3,8}/i.exec(color)?.[0] ?? '#1f5fbf';
/**
 * CSS declarations of the internal colour variables (--_<name>): the host's --flexlab-<name>,
 * else the Flexlab page palette, else light-dark(light, dark) (the element's color-scheme).
 */
function paletteCss() {
  const own = PALETTE.map(([n, page, l, d]) => {
    const dflt = `light-dark(${l}, ${d})`;
    return `--_${n}: var(--flexlab-${n}, ${page ? `var(${page}, ${dflt})` : dflt});`;
  });
  // every model of models.js: --flexlab-<id>, else the page's --c-<id>, else its light colour
  // (lightened on a dark background)
  const models = MODELS.map((m) => {
    const l = lightOf(m.color);
    return `--_m-${m.id}: var(--flexlab-${m.id}, var(--c-${m.id}, light-dark(${l}, color-mix(in srgb, ${l} 62%, white))));`;
  });
  return [...own, ...models].join('\n  ');
}

export const STYLE = `
:host { display: block; width: 100%; max-width: 100%; height: 360px; box-sizing: border-box; margin: 1em 0;
  font: 13px/1.35 system-ui, sans-serif;
  /* light or dark: --flexlab-color-scheme where the host sets it, else as the host page looks
     (--_host-scheme, host-theme.js), else the system setting */
  color-scheme: var(--flexlab-color-scheme, var(--_host-scheme, light dark));
  ${paletteCss()}
  color: var(--_fg); background: var(--_bg); border: 1px solid var(--_border);
  border-radius: 6px; overflow: hidden; contain: content; }
:host([theme=dark]) { color-scheme: dark; }
:host([theme=light]) { color-scheme: light; }
:host([hidden]) { display: none; }
.wrap { display: flex; flex-direction: column; height: 100%; min-width: 0; }
.stage { position: relative; flex: 1 1 auto; min-height: 80px; }
svg { position: absolute; inset: 0; width: 100%; height: 100%; display: block; touch-action: none; user-select: none; }
.bar { display: flex; flex-wrap: wrap; gap: 4px 12px; align-items: center; padding: 4px 8px; border-top: 1px solid var(--_border); }
.bar:empty { display: none; }
.bar label { display: inline-flex; align-items: center; gap: 4px; white-space: nowrap; cursor: pointer; }
.sw { display: inline-block; width: 18px; height: 0; border-top: 3px solid; vertical-align: middle; }
input[type=range] { width: 110px; max-width: 40vw; }
input { accent-color: var(--_focus); }
.readout { flex: 0 0 auto; overflow-x: auto; max-width: 100%; }
.readout:empty { display: none; }
.readout:focus-visible { outline: 2px solid var(--_focus); outline-offset: -2px; }
table { border-collapse: collapse; font-variant-numeric: tabular-nums; font-size: 12px; margin: 0 8px 4px; }
th, td { padding: 1px 8px 1px 0; text-align: right; white-space: nowrap; }
th:first-child, td:first-child { text-align: left; }
th { font-weight: 600; color: var(--_muted); }
.msg { margin: 4px 8px; padding: 4px 8px; border-radius: 4px; background: var(--_error-bg); color: var(--_error); white-space: pre-wrap; overflow-wrap: anywhere; max-height: 40%; overflow-y: auto; }
.msg[hidden] { display: none; }
.note { color: var(--_muted); }
.grid { stroke: var(--_grid); stroke-width: 1; vector-effect: non-scaling-stroke; }
.axis { stroke: var(--_axis); stroke-width: 1; vector-effect: non-scaling-stroke; }
.undeformed { fill: none; stroke: var(--_undeformed); stroke-width: 1; stroke-dasharray: 4 4; vector-effect: non-scaling-stroke; }
.shape { fill: none; stroke-linecap: round; stroke-linejoin: round; vector-effect: non-scaling-stroke; }
.shape.stale { opacity: 0.35; }
.bone { fill: none; stroke: var(--_bone); stroke-linecap: round; }
.ellipse { fill-opacity: 0.06; stroke-width: 1.2; vector-effect: non-scaling-stroke; }
.ellipse.clipped { stroke-dasharray: 5 3; fill-opacity: 0.03; }
.elabel { font-family: system-ui, sans-serif; paint-order: stroke; stroke: var(--_bg); stroke-linejoin: round; }
.status { position: absolute; left: 6px; right: 6px; bottom: 4px; padding: 2px 6px; border-radius: 4px; font-size: 12px;
  background: color-mix(in srgb, var(--_bg) 85%, transparent); color: var(--_fg); pointer-events: none; }
.status[hidden] { display: none; }
tr.branch td:first-child { color: var(--_error); font-weight: 600; }
.tendon { fill: none; stroke: var(--_tendon); stroke-width: 1.4; vector-effect: non-scaling-stroke; }
.clamp { fill: var(--_clamp); stroke: var(--_clamp-edge); stroke-width: 1; vector-effect: non-scaling-stroke; }
.force { stroke: var(--_force); stroke-width: 2; vector-effect: non-scaling-stroke; fill: none; }
.head { fill: var(--_force); }
.handle { cursor: grab; outline: none; }
.handle circle.knob { fill: var(--_knob); stroke: var(--_force); stroke-width: 2; vector-effect: non-scaling-stroke; }
.handle circle.hit { fill: transparent; }
.handle:focus-visible circle.knob, .handle.dragging circle.knob { stroke: var(--_focus); stroke-width: 3; fill: var(--_focus-bg); }
.handle.dragging { cursor: grabbing; }
`;

/** The colour of a model in the element (its --_m-<id> variable). */
export const modelColor = (m) => `var(--_m-${m.id})`;

export function svgEl(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (parent) parent.appendChild(e);
  return e;
}
export const n4 = (v) => (Math.round(v * 1e4) / 1e4).toString();
export const poly = (xs, ys) => xs.map((x, i) => `${i ? 'L' : 'M'}${n4(x)} ${n4(-ys[i])}`).join('');

/** A round grid step (1, 2 or 5 × 10^k) near `v`. */
export function niceGrid(v) {
  const e = 10 ** Math.floor(Math.log10(v));
  const f = v / e;
  return (f >= 5 ? 5 : f >= 2 ? 2 : 1) * e;
}
