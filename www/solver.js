// @ts-check
// Solver client: a module worker with a watchdog, or the package in the page as a fallback
// (e.g. if module workers are unavailable). Same interface either way:
//   const solver = await createSolver({ timeoutMs });
//   solver.version            -> string
//   await solver.run(jobs)    -> outcomes (see solve-jobs.js); rejects with a TimeoutError
//                                after timeoutMs (the worker is then restarted)
//   await solver.run(jobs, { inPage: true }) -> in the page if the worker is not ready yet
//
// The worker gets the package's wasm compiled (wasm.js: fetched and compiled once per page).
// index.html may have started the worker already (window.flexlabBoot.worker, before any
// module loaded): the first createSolver adopts it. With pageFirst (the package's module
// namespace) the page's first solve may run in the page instead, while the worker starts.
import { runJobs } from './solve-jobs.js';
import { wasmModule, initWorker } from './wasm.js';

export class TimeoutError extends Error {}

/** The worker index.html started (once): { worker, status (its ready/error message, if any) }. */
function bootWorker() {
  const boot = typeof window !== 'undefined' ? window.flexlabBoot : null;
  if (!boot?.worker || boot.adopted) return null;
  boot.adopted = true;
  if (boot.failed || boot.status?.type === 'error') {
    boot.worker.terminate();
    return null;
  }
  return boot;
}

function startWorker() {
  return new Promise((resolve, reject) => {
    let w;
    let boot = null;
    try {
      boot = bootWorker();
      w = boot?.worker ?? new Worker(new URL('./solver-worker.js', import.meta.url), { type: 'module' });
    } catch (e) {
      reject(e);
      return;
    }
    if (boot?.status?.type === 'ready') {
      resolve({ worker: w, version: boot.status.version });
      return;
    }
    const onMsg = (ev) => {
      if (ev.data?.type === 'ready') {
        w.removeEventListener('message', onMsg);
        resolve({ worker: w, version: ev.data.version });
      } else if (ev.data?.type === 'error') {
        w.terminate();
        reject(new Error(ev.data.message));
      }
    };
    w.addEventListener('message', onMsg);
    w.addEventListener('error', (ev) => {
      ev.preventDefault?.();
      w.terminate();
      reject(new Error(ev.message || 'the solver worker failed to start'));
    }, { once: true });
    if (!boot) wasmModule().then((m) => initWorker(w, m)); // (the boot script has posted it)
  });
}

/** The package in the page, given (app.js imports it statically) or imported here; wasm.js's module. */
async function inPage(given = null) {
  const pkg = given ?? (await import('./pkg/flexlab.js'));
  const m = await wasmModule();
  await (m ? pkg.default({ module_or_path: m }).catch(() => pkg.default()) : pkg.default());
  return {
    version: pkg.version(),
    inWorker: false,
    run: async (jobs) => runJobs(pkg.solve, jobs),
  };
}

/**
 * pageFirst: resolve as soon as the worker or the package in the page is ready, whichever
 * comes first; run(jobs, { inPage: true }) then solves in the page while the worker is still
 * starting (the page's first picture: one cheap solve, no worker start-up and message hops on
 * its path; the compiled code is shared with the worker). Every other run goes to the worker.
 */
export async function createSolver({ timeoutMs = 5000, pageFirst = null } = {}) {
  let current = null;
  let page = null;
  const workerP = startWorker();
  workerP.then((c) => (current = c), () => {});
  if (pageFirst) {
    const pageP = inPage(pageFirst);
    pageP.catch(() => {});
    page = await Promise.race([pageP, workerP.then(() => null)]).catch(() => null);
  }
  try {
    if (!page) current = await workerP;
  } catch (e) {
    // a package that cannot be loaded fails the same way in the page: report that error
    if (!(typeof Worker === 'function')) return inPage();
    try {
      return await inPage();
    } catch {
      throw e;
    }
  }
  let seq = 0;
  let restarting = null;
  // a worker that failed to start while the page solved the first round: the page from then on
  let workerFailed = false;
  const ensureWorker = async () => {
    if (current) return;
    try {
      current = await workerP;
    } catch {
      workerFailed = true;
      solver.inWorker = false;
    }
  };

  const solver = {
    version: (current ?? page).version,
    inWorker: true,
    restarts: 0,
    async run(jobs, { inPage: here = false } = {}) {
      if (here && page && !current) return page.run(jobs);
      await ensureWorker();
      if (workerFailed) return (page ??= await inPage()).run(jobs);
      if (restarting) await restarting;
      const id = ++seq;
      const w = current.worker;
      return new Promise((resolve, reject) => {
        const timer = setTimeout(() => {
          w.removeEventListener('message', onMsg);
          w.terminate();
          solver.restarts++;
          restarting = startWorker().then(
            (c) => {
              current = c;
              restarting = null;
            },
            (e) => {
              restarting = Promise.reject(e);
              restarting.catch(() => {});
            },
          );
          reject(new TimeoutError(`the solver did not answer within ${(timeoutMs / 1000).toFixed(0)} s`));
        }, timeoutMs);
        const onMsg = (ev) => {
          if (ev.data?.type !== 'result' || ev.data.seq !== id) return;
          clearTimeout(timer);
          w.removeEventListener('message', onMsg);
          resolve(ev.data.outcomes);
        };
        w.addEventListener('message', onMsg);
        w.postMessage({ seq: id, jobs });
      });
    },
  };
  return solver;
}
