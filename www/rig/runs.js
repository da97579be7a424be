// @ts-check
// Trajectory runs in the worker (rig-worker.js) and their playback.
import { $ } from '../dom.js';
import { showResults, updateCursors } from './plots.js';
import { FF, FF_ORDER, TRAJ, rt, state } from './state.js';
import { setRods, solveNow } from './statics.js';

// ------------------------------------------------------------------ trajectory runs

export function selectedKeys() {
  return FF_ORDER.filter((k) => /** @type {HTMLInputElement} */ (document.querySelector(`input[name="ff"][value="${k}"]`)).checked);
}

export function runOptions(key) {
  return {
    trajectory: TRAJ[state.trajKind](rt.D),
    dt: Number($('dt').value),
    scheme: $('scheme').value,
    feedforward: key,
    simulation: $('sim').value,
  };
}

export function setRunning(on) {
  $('run').disabled = on;
  $('cancel').disabled = !on;
  $('progress').hidden = !on;
  document.querySelector('.trajectory').setAttribute('aria-busy', on ? 'true' : 'false');
}

export function status(text, bad = false) {
  const s = $('run-status');
  s.textContent = text;
  s.classList.toggle('bad', bad);
}

export function ensureWorker() {
  if (rt.worker) return rt.worker;
  rt.worker = new Worker(new URL('../rig-worker.js', import.meta.url), { type: 'module' });
  rt.worker.onmessage = onWorkerMessage;
  rt.worker.onerror = (e) => {
    status(`Worker error: ${e.message ?? e}`, true);
    setRunning(false);
    state.run = null;
  };
  return rt.worker;
}

export function startRun() {
  const keys = selectedKeys();
  if (!keys.length) { status('Tick at least one feedforward model.', true); return; }
  stopPlay({ clearCursor: true });
  const id = ++rt.runId;
  const trajKind = /** @type {HTMLInputElement} */ (document.querySelector('input[name="traj"]:checked')).value;
  state.trajKind = trajKind;
  state.results = {};
  state.order = keys;
  state.run = { id, keys, t0: performance.now(), sim: $('sim').value, dt: Number($('dt').value) };
  setRunning(true);
  $('progress').value = 0;
  status(`Running ${FF[keys[0]].label.toLowerCase()}… 0 %`);
  ensureWorker().postMessage({
    type: 'run',
    id,
    params: rt.P,
    chunk: 25,
    runs: keys.map((key) => ({ key, options: runOptions(key) })),
  });
}

export function cancelRun() {
  if (!state.run) return;
  rt.worker?.postMessage({ type: 'cancel', id: state.run.id });
  status('Cancelling…');
}

export function onWorkerMessage(ev) {
  const msg = ev.data;
  if (msg.type === 'ready') return;
  if (!state.run || msg.id !== state.run.id) return;
  switch (msg.type) {
    case 'progress':
      $('progress').value = msg.overall;
      status(`Running ${FF[msg.key].label.toLowerCase()} (${msg.run + 1}/${state.run.keys.length})… ${Math.round(msg.fraction * 100)} %`);
      break;
    case 'run-done':
      state.results[msg.key] = { result: msg.result, ms: msg.ms, steps: msg.steps };
      showResults();
      break;
    case 'done': {
      const ms = performance.now() - state.run.t0;
      const n = state.run.keys.length;
      setRunning(false);
      $('progress').value = 1;
      const msgs = Object.values(state.results).map((r) => r.result.message).filter(Boolean);
      status(`Done: ${n} run${n > 1 ? 's' : ''} of ${state.results[state.run.keys[0]]?.steps ?? '?'} steps in ${(ms / 1000).toFixed(2)} s.${msgs.length ? ` ${msgs.join(' ')}` : ''}`);
      state.run = null;
      showFrame(0); // the arm at the start of the run, ready to play
      break;
    }
    case 'cancelled':
      setRunning(false);
      status('Cancelled.');
      state.run = null;
      break;
    case 'error':
      setRunning(false);
      status(`Run failed (${msg.key ? FF[msg.key].label : 'worker'}): ${msg.message}`, true);
      state.run = null;
      break;
    default:
  }
}

// ------------------------------------------------------------------ playback

export function setOverlay(key, i) {
  const r = state.results[key]?.result;
  if (!r) { state.overlay = null; return; }
  state.overlay = { key, demand: r.demand, achieved: r.end, color: FF[key].color, i };
}

export function showFrame(i) {
  const key = $('play-run').value;
  const r = state.results[key]?.result;
  if (!r) return;
  i = Math.max(0, Math.min(r.t.length - 1, i));
  state.play.i = i;
  $('time').value = String(i);
  $('time-out').textContent = `t = ${r.t[i].toFixed(2)} s`;
  setOverlay(key, i);
  setRods(r.rods[i].slice());
  if (rt.solveRaf) { cancelAnimationFrame(rt.solveRaf); rt.solveRaf = 0; }
  solveNow();
  updateCursors();
}

export function playFrame(now) {
  const pl = state.play;
  if (!pl.playing) return;
  const key = $('play-run').value;
  const r = state.results[key]?.result;
  if (!r) { stopPlay(); return; }
  const dt = r.t.length > 1 ? r.t[1] - r.t[0] : 0.01;
  const simT = pl.simT0 + ((now - pl.t0) / 1000) * Number($('play-speed').value);
  const i = Math.round((simT - r.t[0]) / dt);
  if (i >= r.t.length - 1) {
    showFrame(r.t.length - 1);
    stopPlay();
    return;
  }
  showFrame(i);
  pl.raf = requestAnimationFrame(playFrame);
}

export function startPlay() {
  const key = $('play-run').value;
  const r = state.results[key]?.result;
  if (!r) return;
  const pl = state.play;
  let i = Number($('time').value);
  if (i >= r.t.length - 1) i = 0;
  pl.playing = true;
  pl.simT0 = r.t[i];
  pl.t0 = performance.now();
  $('play').textContent = '❚❚ Pause';
  $('play').setAttribute('aria-pressed', 'true');
  showFrame(i);
  pl.raf = requestAnimationFrame(playFrame);
}

export function stopPlay({ clearCursor = false } = {}) {
  const pl = state.play;
  pl.playing = false;
  cancelAnimationFrame(pl.raf);
  $('play').textContent = '▶ Play';
  $('play').setAttribute('aria-pressed', 'false');
  if (clearCursor && state.overlay) {
    state.overlay.i = null;
    updateCursors();
  }
}

