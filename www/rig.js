// @ts-check
// The flexure rig page (paper 002, Sections 3a, 4, 5): statics of the double flexure–rigid-body
// system under two actuators, live; trajectory tracking runs in a worker (rig-worker.js).
// Everything from the solver is SI (m, N, rad); the page shows mm, N and degrees.
// This is the start; the page's modules are in rig/ (state.js is the one state module).

import init, { rigDefaults, version } from './pkg/flexlab.js';
import { $ } from './dom.js';
import { initPageTheme } from './theme.js';
import { drawLinkage, drawPlots } from './rig/plots.js';
import { draw } from './rig/render.js';
import { cancelRun, ensureWorker, showFrame, startPlay, startRun, status, stopPlay } from './rig/runs.js';
import { rt, state } from './rig/state.js';
import { bindRod, setRods, solveNow } from './rig/statics.js';

export { fmtLen } from './rig/state.js';

initPageTheme();

// ------------------------------------------------------------------ start

async function main() {
  await init();
  drawLinkage();
  rt.D = rigDefaults();
  rt.P = rt.D.params;
  document.documentElement.dataset.flexlab = version();
  bindRod(0);
  bindRod(1);
  $('nominal').addEventListener('click', () => setRods(rt.D.nominal_rods.slice(), { fromUser: true }));
  $('run').addEventListener('click', startRun);
  $('cancel').addEventListener('click', cancelRun);
  $('log-err').addEventListener('change', () => { if (Object.keys(state.results).length) drawPlots(); });
  $('play').addEventListener('click', () => (state.play.playing ? stopPlay() : startPlay()));
  $('time').addEventListener('input', () => { stopPlay(); showFrame(Number($('time').value)); });
  $('play-run').addEventListener('change', () => {
    stopPlay();
    const i = Number($('time').value);
    showFrame(i);
  });
  for (const r of document.querySelectorAll('input[name="traj"]')) {
    r.addEventListener('change', () => {
      status('Trajectory changed: press Run.');
      // the last run's trajectory on the arm is not the one chosen now
      stopPlay();
      state.overlay = null;
      draw();
    });
  }
  let rw = 0;
  new ResizeObserver(() => {
    const w = $('rig').parentElement.clientWidth;
    if (w !== rw) { rw = w; state.view = null; draw(); }
  }).observe($('rig').parentElement);
  setRods(rt.D.nominal_rods.slice());
  solveNow();
  ensureWorker();
  document.body.dataset.ready = 'true';
}

main().catch((e) => {
  const box = $('rig-error');
  box.hidden = false;
  box.textContent = `Could not start the solver: ${e?.message ?? e}`;
  console.error(e);
});

