// @ts-check
// The presentation layout (full screen, issue 29 item 3): the whole screen for the drawing, the
// key numbers and one chosen plot, at a presenter scale — text and lines sized from the
// screen's height (text ≥ 24 px at 1080 p), readable from the back of a lecture hall. The
// figure carries the class `presenting` while full screen (or, where the browser refuses
// full screen, as a fixed layer over the page until F, Esc or the button again).
import { $ } from '../dom.js';
import { MODELS } from '../models.js';
import { fmt } from '../units.js';
import { rt, state, ui } from './state.js';

/** Text and line scale at a screen `h` px high: 2 at 1080 p (never below 1.4). @param {number} h */
export const presenterScale = (h) => Math.max(1.4, (2 * h) / 1080);

/** Where the chosen plot lives when not presented: its parent and next sibling. */
let home = /** @type {{ el: HTMLElement, parent: Node, next: Node | null } | null} */ (null);

/** Is the presentation layout on? */
export const presenting = () => $('figure').classList.contains('presenting');

/** The model line widths at the presenter scale (a style sheet, rewritten on each entry). */
function scaleLines(s) {
  let st = document.getElementById('present-lines');
  if (!st) {
    st = document.createElement('style');
    st.id = 'present-lines';
    document.head.append(st);
  }
  st.textContent = MODELS.map((m) => `.figure.presenting #view .shape.m-${m.id} { stroke-width: ${(m.drawing.width * s).toFixed(2)}; }`).join('\n') +
    `\n.figure.presenting { --ps: ${s.toFixed(3)}; }`;
}

/** Put the chosen plot into the presentation's slot (and the one there back home). */
function placePlot() {
  const want = /** @type {HTMLSelectElement} */ ($('present-plot')).value;
  if (home && home.el.id !== want) unplacePlot();
  if (home) return;
  const el = $(want);
  home = { el, parent: /** @type {Node} */ (el.parentNode), next: el.nextSibling };
  $('present-plot-slot').append(el);
}

function unplacePlot() {
  if (!home) return;
  home.parent.insertBefore(home.el, home.next);
  home = null;
}

/** The plot's zoom: its 11–12 px type at the presenter scale (and a bit). */
function zoomPlot() {
  $('present-plot-slot').style.zoom = String((presenterScale(window.innerHeight) * 1.15).toFixed(3));
}

/** Enter (true) or leave the layout. @param {boolean} on */
export function setPresenting(on) {
  const fig = $('figure');
  if (on === presenting()) return;
  fig.classList.toggle('presenting', on);
  if (on) {
    scaleLines(presenterScale(window.innerHeight));
    placePlot();
    zoomPlot();
    renderPresentNumbers();
  } else {
    unplacePlot();
    fig.classList.remove('windowed');
  }
  // the drawing re-measures (its type and handles at the presenter scale)
  rt.view?.measure();
  window.dispatchEvent(new Event('resize'));
}

/** The key numbers: the load, the exact tip, and each shown model's distance from it. */
export function renderPresentNumbers() {
  if (!presenting()) return;
  const sys = state.sys;
  const ex = state.models.exact?.nd;
  const rows = [];
  const alpha = $('alpha').textContent;
  rows.push(['α = |F|L²/EI', alpha], ['mL/EI', $('beta').textContent]);
  if (ex?.tip) {
    const u = sys.length.unit;
    rows.push([`exact tip (x, y) [${u}]`, `(${fmt(ex.tip.x * sys.length.factor, 3)}, ${fmt(ex.tip.y * sys.length.factor, 3)})`]);
    rows.push(['exact tip angle', `${fmt((ex.tip.angle * 180) / Math.PI, 1)}°`]);
    for (const m of MODELS) {
      const e = state.models[m.id]?.nd;
      if (m.id === 'exact' || !e?.tip || !ui().visible[m.id]) continue;
      rows.push([`${m.short} off by [${u}]`, fmt(Math.hypot(e.tip.x - ex.tip.x, e.tip.y - ex.tip.y) * sys.length.factor, 3)]);
    }
  }
  const html = rows.map(([k, v]) => `<dt>${k}</dt><dd>${v}</dd>`).join('');
  const box = $('present-numbers');
  if (box.dataset.html !== html) {
    box.innerHTML = html;
    box.dataset.html = html;
  }
}

export function wirePresenting() {
  $('present-plot').addEventListener('change', () => {
    if (presenting()) {
      placePlot();
      window.dispatchEvent(new Event('resize'));
    }
  });
  window.addEventListener('resize', () => {
    if (!presenting()) return;
    scaleLines(presenterScale(window.innerHeight));
    zoomPlot();
  });
}
