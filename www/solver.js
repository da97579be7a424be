// Solver client: a module worker with a watchdog, or the package in the page as a fallback
// (e.g. if module workers are unavailable). Same interface either way:
//   const solver = await createSolver({ timeoutMs });
//   solver.version            -> string
//   await solver.run(jobs)    -> outcomes (see solve-jobs.js); rejects with a TimeoutError
//                                after timeoutMs (the worker is then restarted)
import { runJobs } from './solve-jobs.js';

export class TimeoutError extends Error {}

function startWorker() {
  return new Promise((resolve, reject) => {
    let w;
    try {
      w = new Worker(new URL('./solver-worker.js', import.meta.url), { type: 'module' });
    } catch (e) {
      reject(e);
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
  });
}

async function inPage() {
  const pkg = await import('./pkg/flexlab.js');
  await pkg.default();
  return {
    version: pkg.version(),
    inWorker: false,
    run: async (jobs) => runJobs(pkg.solve, jobs),
  };
}

export async function createSolver({ timeoutMs = 5000 } = {}) {
  let current;
  try {
    current = await startWorker();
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

  const solver = {
    version: current.version,
    inWorker: true,
    restarts: 0,
    async run(jobs) {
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
