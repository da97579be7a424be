// @ts-check
// Client of the sweep worker: latest request wins, a watchdog restarts a worker that does
// not answer, and nothing ever throws into the page (a failed sweep resolves to null).
//
//   const sw = createSweeper({ timeoutMs, onResult(data | null, request) });
//   sw.request({ key, jobs, lambdas, i0, meta });   // supersedes any request not yet answered
//   sw.busy  -> a request is in flight;  sw.idle() -> nothing pending
// The worker gets the page's compiled wasm (wasm.js): it is not fetched again.
import { wasmModule, initWorker } from './wasm.js';

/**
 * @param {{ timeoutMs?: number, onResult?: (data: any, request: any) => void, onState?: (busy: boolean) => void }} [options]
 */
export function createSweeper({ timeoutMs = 15000, onResult = () => {}, onState = () => {} } = {}) {
  let worker = null;
  let readyP = null;
  let seq = 0;
  let inFlight = null; // { seq, req, timer }
  let broken = null;
  let lastKey = null;

  function start() {
    readyP = new Promise((resolve, reject) => {
      try {
        worker = new Worker(new URL('./sweep-worker.js', import.meta.url), { type: 'module' });
      } catch (e) {
        reject(e);
        return;
      }
      const onReady = (ev) => {
        if (ev.data?.type === 'ready') resolve();
        else if (ev.data?.type === 'error') reject(new Error(ev.data.message));
      };
      worker.addEventListener('message', onReady);
      worker.addEventListener('message', onMessage);
      worker.addEventListener('error', (ev) => {
        ev.preventDefault?.();
        reject(new Error(ev.message || 'the sweep worker failed'));
      });
      const w = worker;
      wasmModule().then((m) => initWorker(w, m));
    });
    readyP.catch((e) => {
      broken = e?.message ?? String(e);
    });
  }

  function onMessage(ev) {
    const d = ev.data;
    if (d?.type !== 'sweep' || !inFlight || d.seq !== inFlight.seq) return;
    clearTimeout(inFlight.timer);
    const { req } = inFlight;
    inFlight = null;
    onState(false);
    if (!d.cancelled) {
      lastKey = req.key;
      try {
        onResult(d, req);
      } catch (e) {
        // a drawing bug must not kill the sweeps
        setTimeout(() => { throw e; });
      }
    }
  }

  function send(req) {
    const id = ++seq;
    const timer = setTimeout(() => {
      if (!inFlight || inFlight.seq !== id) return;
      inFlight = null;
      worker?.terminate();
      start();
      onState(false);
      onResult(null, { ...req, error: `the load sweep did not finish within ${(timeoutMs / 1000).toFixed(0)} s` });
    }, timeoutMs);
    inFlight = { seq: id, req, timer };
    onState(true);
    readyP.then(
      () => worker.postMessage({ seq: id, jobs: req.jobs, lambdas: req.lambdas, i0: req.i0 }),
      () => {
        clearTimeout(timer);
        inFlight = null;
        onState(false);
        onResult(null, { ...req, error: `the sweep worker could not start: ${broken}` });
      },
    );
  }

  start();
  return {
    /** Ask for a sweep; a request with the key of the last answered one is ignored. */
    request(req) {
      if (inFlight ? inFlight.req.key === req.key : req.key === lastKey) return false;
      if (inFlight) clearTimeout(inFlight.timer);
      send(req);
      return true;
    },
    /** Forget the last key (the next request runs even if identical). */
    invalidate() {
      lastKey = null;
    },
    get busy() {
      return !!inFlight;
    },
    get lastKey() {
      return lastKey;
    },
  };
}
