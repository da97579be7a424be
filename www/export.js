// @ts-check
// Exports: a standalone SVG of a drawing (computed styles inlined, state in <metadata>), a PNG
// of it (the state in a tEXt chunk), CSV with headed sections, and downloads via a[download].
// Presentation only: the numbers come from the page.

const INHERITED = [
  'fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-opacity', 'stroke-dasharray', 'stroke-dashoffset',
  'stroke-linecap', 'stroke-linejoin', 'font-family', 'font-size', 'font-weight', 'font-style', 'paint-order',
  'visibility', 'dominant-baseline', 'text-anchor', 'font-variant-numeric',
];
const OWN = { opacity: '1', 'vector-effect': 'none', filter: 'none' };

/**
 * A live <svg> -> standalone SVG text: computed styles (theme colours resolved) inlined,
 * hidden parts and those matching `drop` (a selector) left out, `decorate(clone)` may add
 * elements, `metadata` (an object) as JSON in <metadata id="flexlab-state">.
 */
/**
 * @param {SVGSVGElement} svg
 * @param {{ metadata?: object | null, width?: number, height?: number, drop?: string, decorate?: ((clone: SVGSVGElement) => void) | null }} [options]
 */
export function standaloneSvg(svg, { metadata = null, width, height, drop = '', decorate = null } = {}) {
  const clone = /** @type {SVGSVGElement} */ (svg.cloneNode(true));
  const walk = (src, dst, parentStyle) => {
    const cs = getComputedStyle(src);
    if (cs.display === 'none' || (drop && src.matches(drop))) {
      dst.remove();
      return;
    }
    const decl = [];
    for (const p of INHERITED) {
      const v = cs.getPropertyValue(p);
      if (v && (!parentStyle || parentStyle.getPropertyValue(p) !== v)) decl.push(`${p}:${v}`);
    }
    for (const [p, init] of Object.entries(OWN)) {
      const v = cs.getPropertyValue(p);
      if (v && v !== init) decl.push(`${p}:${v}`);
    }
    dst.removeAttribute('style');
    dst.removeAttribute('class');
    dst.removeAttribute('tabindex');
    if (decl.length) dst.setAttribute('style', decl.join(';'));
    const sKids = [...src.children];
    const dKids = [...dst.children];
    sKids.forEach((c, i) => {
      if (dKids[i] && !['title', 'desc', 'defs', 'clipPath', 'metadata'].includes(c.localName)) walk(c, dKids[i], cs);
    });
  };
  walk(svg, clone, null);
  decorate?.(clone);
  const vb = svg.viewBox.baseVal;
  clone.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  clone.setAttribute('width', String(width ?? vb.width));
  clone.setAttribute('height', String(height ?? vb.height));
  if (metadata) {
    const md = document.createElementNS('http://www.w3.org/2000/svg', 'metadata');
    md.setAttribute('id', 'flexlab-state');
    md.setAttribute('data-format', 'application/json');
    md.textContent = JSON.stringify(metadata); // XML-escaped by the serialiser
    clone.insertBefore(md, clone.firstChild);
  }
  return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(clone);
}

// ---------------------------------------------------------------- PNG

const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

export function crc32(bytes) {
  let c = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** Insert a tEXt chunk (keyword, ASCII text) after IHDR of a PNG. */
export function pngWithText(png, keyword, text) {
  const ascii = text.replace(/[^\x20-\x7e\n]/g, (ch) => `\\u${ch.charCodeAt(0).toString(16).padStart(4, '0')}`);
  const data = new TextEncoder().encode(`${keyword}\0${ascii}`);
  const chunk = new Uint8Array(12 + data.length);
  const dv = new DataView(chunk.buffer);
  dv.setUint32(0, data.length);
  chunk.set([0x74, 0x45, 0x58, 0x74], 4); // "tEXt"
  chunk.set(data, 8);
  dv.setUint32(8 + data.length, crc32(chunk.subarray(4, 8 + data.length)));
  const ihdrEnd = 8 + 12 + new DataView(png.buffer, png.byteOffset).getUint32(8);
  const out = new Uint8Array(png.length + chunk.length);
  out.set(png.subarray(0, ihdrEnd), 0);
  out.set(chunk, ihdrEnd);
  out.set(png.subarray(ihdrEnd), ihdrEnd + chunk.length);
  return out;
}

/** Standalone SVG text -> PNG Blob at `scale` × its size, background `bg`, state in tEXt. */
/**
 * @param {string} svgText
 * @param {{ width?: number, height?: number, scale?: number, bg?: string, text?: string | null }} [options]
 */
export async function svgToPng(svgText, { width, height, scale = 2, bg = '#ffffff', text = null } = {}) {
  const url = URL.createObjectURL(new Blob([svgText], { type: 'image/svg+xml' }));
  try {
    const img = new Image();
    img.decoding = 'sync';
    await new Promise((resolve, reject) => {
      img.onload = resolve;
      img.onerror = () => reject(new Error('the drawing could not be rendered to an image'));
      img.src = url;
    });
    const canvas = document.createElement('canvas');
    canvas.width = Math.round(width * scale);
    canvas.height = Math.round(height * scale);
    const g = canvas.getContext('2d');
    g.fillStyle = bg;
    g.fillRect(0, 0, canvas.width, canvas.height);
    g.drawImage(img, 0, 0, canvas.width, canvas.height);
    const blob = await new Promise((r) => canvas.toBlob(r, 'image/png'));
    if (!blob) throw new Error('the browser could not encode the PNG');
    if (!text) return blob;
    const bytes = new Uint8Array(await blob.arrayBuffer());
    return new Blob([pngWithText(bytes, 'flexlab', text)], { type: 'image/png' });
  } finally {
    URL.revokeObjectURL(url);
  }
}

// ---------------------------------------------------------------- CSV

const cell = (v) => {
  if (v == null || (typeof v === 'number' && !Number.isFinite(v))) return '';
  const s = typeof v === 'number' ? String(Number(v.toPrecision(12))) : String(v);
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
};

/**
 * sections = [{ title, header: [...], rows: [[...]] }] -> CSV text: "# comment" lines first, then
 * each section as "# title", a header row, its rows and a blank line.
 */
export function toCSV(comments, sections) {
  const out = comments.map((c) => `# ${c}`);
  for (const s of sections) {
    out.push('', `# ${s.title}`, s.header.map(cell).join(','));
    for (const r of s.rows) out.push(r.map(cell).join(','));
  }
  return out.join('\n') + '\n';
}

// ---------------------------------------------------------------- download

/** Offer a Blob as a download named `name` (an a[download] click). */
export function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.hidden = true;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => {
    URL.revokeObjectURL(a.href);
    a.remove();
  }, 30000);
}
