// @ts-check
// What every module worker does first: initialise the wasm package from the page's compiled
// WebAssembly.Module (compiled once per page, see wasm.js; fetched here when it is null or
// cannot be used) and post { type: 'ready', ... } or { type: 'error', message }.
import init from './pkg/flexlab.js';

/**
 * @param {WebAssembly.Module | null | undefined} module
 * @param {() => object} [ready] extra fields of the ready message (called once initialised)
 * @returns {Promise<void>}
 */
export function startPackage(module, ready = () => ({})) {
  const go = module ? init({ module_or_path: module }).catch(() => init()) : init();
  return go.then(
    () => self.postMessage({ type: 'ready', ...ready() }),
    (e) => self.postMessage({ type: 'error', message: e?.message ?? String(e) }),
  );
}

/** Let queued messages (a newer request) in between two models. */
export const yieldNow = () => new Promise((r) => setTimeout(r, 0));
