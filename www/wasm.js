// @ts-check
// The solver's WebAssembly module, fetched and compiled once per page and handed, compiled, to
// every worker that needs it (a WebAssembly.Module can be posted to a worker): the solver
// worker, its restarts after a timeout, the sweep worker. index.html starts the fetch and the
// compilation before any module loads (window.flexlabBoot.wasm); a page without that boot
// script compiles here on first use. Resolves to null if it cannot (a worker then loads the
// package the usual way).
let modP = null;

export function compileWasm(url) {
  const r = fetch(url);
  const viaBytes = (res) => res.arrayBuffer().then((b) => WebAssembly.compile(b));
  if (typeof WebAssembly.compileStreaming === 'function') {
    // compileStreaming needs the application/wasm MIME type; else compile the bytes
    return r.then((res) => {
      if (!res.ok) throw new Error(`failed to fetch the wasm: ${res.status}`);
      const copy = res.clone();
      return WebAssembly.compileStreaming(res).catch(() => viaBytes(copy));
    });
  }
  return r.then(viaBytes);
}

export function wasmModule() {
  if (!modP) {
    const boot = typeof window !== 'undefined' ? window.flexlabBoot : null;
    modP = (boot?.wasm ?? compileWasm(new URL('./pkg/flexlab_bg.wasm', import.meta.url)))
      .then((m) => (m instanceof WebAssembly.Module ? m : null))
      .catch(() => null);
  }
  return modP;
}

/** Post the module (or null) to a worker as its first message: { type: 'init', module }. */
export function initWorker(worker, module) {
  try {
    worker.postMessage({ type: 'init', module });
  } catch {
    worker.postMessage({ type: 'init', module: null }); // not cloneable here: the worker fetches it
  }
}
