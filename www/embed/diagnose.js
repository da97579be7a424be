// @ts-check
// Why a <flexlab-view> file does not load: each URL fetched, and for modules their relative
// imports followed, until one answers an error status or the wrong kind of content (an HTML
// page served for a module path, as JupyterLab's /lab/tree/ does for a relative src). Used by
// flexlab-view.js when the element's modules fail and by the element when the solver cannot
// start (the wasm, its glue, the worker).
/**
 * What went wrong loading these URLs, checked one by one and, for modules, through their
 * relative imports: the first that is missing or is not what it should be, as
 * {url, message}, or null when they all load.
 * @param {string[]} urls absolute URLs @param {number} [depth] import levels to follow
 * @returns {Promise<{ url: string, message: string } | null>}
 */
export async function diagnose(urls, depth = 6) {
  const seen = new Set();
  let queue = urls.map((u) => ({ u, d: 0 }));
  while (queue.length) {
    const { u, d } = /** @type {{ u: string, d: number }} */ (queue.shift());
    if (seen.has(u)) continue;
    seen.add(u);
    let res;
    try {
      res = await fetch(u, { cache: 'no-store' });
    } catch (e) {
      return { url: u, message: `could not fetch ${u} (${/** @type {any} */ (e)?.message ?? e})` };
    }
    const type = res.headers.get('content-type') ?? '';
    if (!res.ok) return { url: u, message: `${u} answered ${res.status} ${res.statusText}`.trim() };
    const wasm = /\.wasm$/.test(new URL(u).pathname);
    if (wasm ? /text\/html/.test(type) : !/javascript|ecmascript/.test(type)) {
      return { url: u, message: `${u} came back as ${type || 'no content type'}, not ${wasm ? 'WebAssembly' : 'a JavaScript module'} (a path the server answers with a page)` };
    }
    if (!wasm && d < depth) {
      const text = await res.text();
      const refs = [...text.matchAll(/^\s*(?:import|export)\s[^'"]*?from\s*['"](\.\.?\/[^'"]+)['"]/gm), ...text.matchAll(/^\s*import\s*['"](\.\.?\/[^'"]+)['"]/gm)];
      queue = queue.concat(refs.map((m) => ({ u: new URL(m[1], u).href, d: d + 1 })));
    }
  }
  return null;
}

