// @ts-check
// Every plot's own exports (issue 29 item 5): a small bar under the plot — SVG and PNG files of
// the plot with its title, axis labels and a legend of its curves (theme colours resolved),
// and "Copy figure", the PNG on the clipboard, for slides. export.js (the standalone SVG, the
// PNG, the download) is loaded on first use.
import { plotOf } from './plot.js';

const NS = 'http://www.w3.org/2000/svg';
const LEGEND_ROW = 20;

/**
 * The legend of a plot's curves: the plot's own legend where it has one, else one entry per
 * series label (the first series with it) with its live stroke (colour, width, dashes) as
 * drawn; series without a label and annotations are left out.
 * @param {Element} container @returns {{ label: string, stroke: string, width: string, dash: string, opacity: string }[]}
 */
export function legendEntries(container) {
  // a plot with its own legend: that one, as drawn
  const own = [...container.querySelectorAll('.fl-legend li')];
  if (own.length) {
    return own.map((li) => {
      const cs = getComputedStyle(li.querySelector('line') ?? li);
      return { label: li.textContent ?? '', stroke: cs.stroke, width: cs.strokeWidth, dash: cs.strokeDasharray, opacity: cs.opacity };
    });
  }
  const h = plotOf(container);
  const series = h?.spec?.series ?? [];
  const seen = new Set();
  const out = [];
  for (const s of series) {
    if (!s || !s.label || s.annotation || seen.has(s.label)) continue;
    const path = container.querySelector(`g.fl-series-group[data-series="${CSS.escape(String(s.id ?? s.label))}"] path.fl-series`);
    if (!path) continue;
    seen.add(s.label);
    const cs = getComputedStyle(path);
    out.push({ label: String(s.label).replace(/_\{?([^}]*)\}?/g, '$1'), stroke: cs.stroke, width: cs.strokeWidth, dash: cs.strokeDasharray, opacity: cs.opacity });
  }
  return out;
}

/**
 * A plot as standalone SVG text with its legend under it: { text, width, height, bg }.
 * @param {Element} container
 */
export async function plotSvg(container) {
  const { standaloneSvg } = await import('./export.js');
  const svg = /** @type {SVGSVGElement | null} */ (container.querySelector('.fl-plot > svg'));
  if (!svg) throw new Error('the plot is not drawn yet');
  const W = svg.viewBox.baseVal.width, H = svg.viewBox.baseVal.height;
  const entries = legendEntries(container);
  // the entries in rows across the plot's width (about 6.5 px a character at 12 px)
  const rows = [];
  let x = 12, row = [];
  for (const e of entries) {
    const w = 44 + 6.6 * e.label.length + 18;
    if (row.length && x + w > W - 8) {
      rows.push(row);
      row = [];
      x = 12;
    }
    row.push({ ...e, x });
    x += w;
  }
  if (row.length) rows.push(row);
  const legendH = rows.length ? rows.length * LEGEND_ROW + 10 : 0;
  const root = getComputedStyle(document.body);
  const fg = root.color;
  const bg = getComputedStyle(container.querySelector('.fl-frame') ?? svg).fill;
  const text = standaloneSvg(svg, {
    width: W,
    height: H + legendH,
    decorate: (clone) => {
      clone.setAttribute('viewBox', `0 0 ${W} ${H + legendH}`);
      const back = document.createElementNS(NS, 'rect');
      Object.entries({ x: 0, y: 0, width: W, height: H + legendH }).forEach(([k, v]) => back.setAttribute(k, String(v)));
      back.setAttribute('style', `fill:${bg && bg !== 'none' ? bg : root.backgroundColor}`);
      clone.insertBefore(back, clone.firstChild);
      const g = document.createElementNS(NS, 'g');
      g.setAttribute('id', 'plot-legend');
      rows.forEach((r, i) => {
        const y = H + 6 + LEGEND_ROW * i + LEGEND_ROW / 2;
        for (const e of r) {
          const line = document.createElementNS(NS, 'line');
          Object.entries({ x1: e.x, x2: e.x + 36, y1: y, y2: y }).forEach(([k, v]) => line.setAttribute(k, String(v)));
          line.setAttribute('style', `stroke:${e.stroke};stroke-width:${e.width};stroke-dasharray:${e.dash};stroke-opacity:${e.opacity};fill:none;stroke-linecap:round`);
          const t = document.createElementNS(NS, 'text');
          t.setAttribute('x', String(e.x + 42));
          t.setAttribute('y', String(y + 4));
          t.setAttribute('style', `fill:${fg};font:12px system-ui, sans-serif`);
          t.textContent = e.label;
          g.append(line, t);
        }
      });
      clone.appendChild(g);
    },
  });
  return { text, width: W, height: H + legendH, bg: root.backgroundColor };
}

/** The plot as a PNG Blob (2×). @param {Element} container */
export async function plotPng(container) {
  const { svgToPng } = await import('./export.js');
  const s = await plotSvg(container);
  return svgToPng(s.text, { width: s.width, height: s.height, scale: 2, bg: s.bg });
}

/**
 * The bar of buttons under a plot, in its container (before or after linePlot draws there).
 * @param {Element} container the plot's container (linePlot's)
 * @param {string} name the file name's stem (e.g. "flexlab-deflection")
 */
export function plotTools(container, name) {
  if (container.querySelector(':scope > .plot-tools')) return;
  const bar = document.createElement('div');
  bar.className = 'plot-tools';
  bar.setAttribute('role', 'group');
  const title = () => plotOf(container)?.spec?.title ?? 'plot';
  bar.setAttribute('aria-label', 'Export this plot');
  const stamp = () => new Date().toISOString().replace(/\..*$/, '').replace(/[-:]/g, '').replace('T', '-');
  const status = document.createElement('span');
  status.className = 'plot-tools-status';
  status.setAttribute('role', 'status');
  const say = (t) => { status.textContent = t; };
  const button = (label, what, run) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = label;
    b.dataset.export = what;
    b.addEventListener('click', async () => {
      b.disabled = true;
      say('');
      try {
        await run();
      } catch (e) {
        say(`${label} failed: ${e?.message ?? e}`);
      } finally {
        b.disabled = false;
      }
    });
    const tip = () => { b.title = `${{ svg: 'An SVG file of', png: 'A PNG file (2×) of', copy: 'Copy, as an image for slides,' }[what]} “${String(title()).replace(/_\{?([^}]*)\}?/g, '$1')}”, with its legend and axis labels`; };
    tip();
    b.addEventListener('pointerenter', tip);
    b.addEventListener('focus', tip);
    bar.append(b);
    return b;
  };
  button('SVG', 'svg', async () => {
    const { download } = await import('./export.js');
    const s = await plotSvg(container);
    download(new Blob([s.text], { type: 'image/svg+xml' }), `${name}-${stamp()}.svg`);
  });
  button('PNG', 'png', async () => {
    const { download } = await import('./export.js');
    download(await plotPng(container), `${name}-${stamp()}.png`);
  });
  button('Copy figure', 'copy', async () => {
    if (!navigator.clipboard?.write || typeof ClipboardItem === 'undefined') throw new Error('this browser cannot copy images (use PNG)');
    // (the item from a promise: the clipboard is written within the click's user activation)
    await navigator.clipboard.write([new ClipboardItem({ 'image/png': plotPng(container) })]);
    say('copied: paste it into a slide');
  });
  bar.append(status);
  container.append(bar); // (linePlot keeps it: it redraws into its own root)
}
