// @ts-check
// mechanisms.html: the vibration panel. The lowest natural frequencies of every model shown
// about the equilibrium on screen (the package's `modes`, in the main page's modes worker,
// ../modes-worker.js, unchanged: each job warm-started from the page's solve), with the bodies'
// masses of the panel and, with a section that has a density, the flexures' own mass ρ w t for
// the discretised models. The exact elastica treats flexures as massless (the API refuses a
// flexure mass for it): its frequencies are always those of the bodies on massless flexures,
// and the panel says so. A chosen mode of a discretised model is animated about the
// equilibrium: its bodies and its flexures (the mode shape's flexure motion; with massless
// flexures from a companion solve with a vanishing flexure mass, whose bodies move as the
// massless mode's to ~1e-8). Any input change stops it; prefers-reduced-motion draws its two
// extremes, still.
import { $, setText } from '../dom.js';
import { MODELS } from '../models.js';
import { initWorker, wasmModule } from '../wasm.js';
import { modesScenario, flexureMassOn, HZ } from './physics.js';
import { viewOf } from './draw.js';

export const COUNT = 3;
const TINY = 1e-9; // the companion solve's flexure mass per L, × the bodies' total mass
const AMPLITUDE = 0.12; // L: the largest motion of the mode drawn (exaggerated)
const PERIOD = 1.6; // s per cycle on screen (the true period is 1/f)
const NS = 'http://www.w3.org/2000/svg';

/**
 * @typedef {object} Entry   one model's equilibrium to vibrate about
 * @property {string} id
 * @property {any} scenario  the solved scenario (non-dimensional; drive mode: the released one)
 * @property {any} previous  its warm start {model, state}
 * @property {any} result    its result (for drawing the mode)
 * @typedef {object} Context
 * @property {import('./presets.js').Preset} p   the preset (its outlines, stage)
 * @property {import('./physics.js').Stiffness} st
 * @property {import('./physics.js').BodyMass[]} masses
 * @property {Entry[]} entries
 */

const fmtHz = (/** @type {number} */ v) => (Math.abs(v) >= 1e5 || (v !== 0 && Math.abs(v) < 1e-3) ? v.toExponential(3).replace('e+', 'e') : v.toPrecision(4));
const short = (/** @type {string} */ id) => MODELS.find((m) => m.id === id)?.short ?? id;
const reducedMotion = () => typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;

/**
 * @param {() => Context | null} context  the page's equilibrium now (null: nothing solved)
 * @param {() => SVGSVGElement} svgEl
 */
export function createVibration(context, svgEl) {
  const work = { worker: /** @type {Worker | null} */ (null), seq: 0, pendingKey: '', key: '', results: /** @type {Record<string, any>} */ ({}), error: '', ctx: /** @type {Context | null} */ (null) };
  const anim = { raf: 0, id: '', mode: 0, t0: 0, g: /** @type {SVGGElement | null} */ (null), draw: /** @type {((a: number) => void) | null} */ (null) };
  const det = /** @type {HTMLDetailsElement} */ ($('vib-details'));
  const open = () => det.open;

  function startWorker() {
    try {
      const w = new Worker(new URL('../modes-worker.js', import.meta.url), { type: 'module' });
      w.addEventListener('message', (ev) => {
        const d = ev.data;
        if (d?.type === 'error') { work.error = `the vibration worker could not start: ${d.message}`; render(); }
        if (d?.type !== 'modes' || d.seq !== work.seq) return;
        const key = work.pendingKey;
        work.pendingKey = '';
        busy(false);
        if (d.cancelled) return;
        work.key = key;
        work.results = d.results;
        render();
      });
      w.addEventListener('error', (ev) => {
        ev.preventDefault?.();
        work.error = 'the vibration worker failed';
        work.pendingKey = '';
        busy(false);
        render();
      });
      wasmModule().then((m) => initWorker(w, m));
      work.worker = w;
    } catch (e) {
      work.error = `no worker for the vibration panel: ${e?.message ?? e}`;
    }
  }

  function busy(/** @type {boolean} */ on) {
    const sec = $('vib-details');
    sec.setAttribute('aria-busy', String(on));
    setText($('vib-status'), on ? 'Computing the natural frequencies…' : '');
  }

  /** The worker's jobs for the context: per model its modes scenario; the companions `id:shape`. */
  function jobsOf(/** @type {Context} */ ctx) {
    const jobs = [];
    const fm = flexureMassOn(ctx.st);
    for (const e of ctx.entries) {
      const exact = e.id === 'exact';
      jobs.push({ id: e.id, scenario: modesScenario(e.scenario, ctx.p, ctx.masses, ctx.st, { flexureMass: fm && !exact }), previous: e.previous });
      if (!exact && !fm) jobs.push({ id: `${e.id}:shape`, scenario: modesScenario(e.scenario, ctx.p, ctx.masses, ctx.st, { tiny: TINY }), previous: e.previous });
    }
    return jobs;
  }

  /** Ask for the modes of the equilibrium now (unless they are known or being computed). */
  function update() {
    if (!open()) return;
    const ctx = context();
    if (!ctx) return;
    const jobs = jobsOf(ctx);
    const key = JSON.stringify(jobs.map((j) => [j.id, j.scenario, Array.from(j.previous?.state?.q ?? [])]));
    work.ctx = ctx;
    if (key === work.key || key === work.pendingKey) { render(); return; }
    if (!work.worker) startWorker();
    if (!work.worker) { render(); return; }
    work.pendingKey = key;
    work.seq++;
    work.worker.postMessage({ type: 'modes', seq: work.seq, count: COUNT, jobs });
    busy(true);
    render();
  }

  const current = () => (work.pendingKey ? null : work.results);

  function render() {
    const ctx = work.ctx;
    const body = $('vib-body');
    const res = current();
    const rows = [];
    const msgs = new Set();
    const fm = ctx ? flexureMassOn(ctx.st) : false;
    for (const e of ctx?.entries ?? []) {
      const tr = document.createElement('tr');
      tr.dataset.testid = `vib-row-${e.id}`;
      tr.dataset.model = e.id;
      const th = document.createElement('th');
      th.scope = 'row';
      const sw = document.createElement('span');
      sw.className = `swatch m-${e.id}`;
      sw.setAttribute('aria-hidden', 'true');
      th.append(sw, short(e.id));
      tr.append(th);
      const r = res?.[e.id];
      for (let i = 0; i < COUNT; i++) {
        const td = document.createElement('td');
        const f = r?.freqs?.[i];
        td.textContent = Number.isFinite(f) ? fmtHz(f * HZ) : r ? '—' : '…';
        td.dataset.value = Number.isFinite(f) ? String(f * HZ) : '';
        td.className = 'num';
        tr.append(td);
      }
      const note = document.createElement('td');
      note.className = 'msg';
      note.textContent = r?.error ? r.error.replace(/^[\w[\].]+: /, '') : e.id === 'exact' && fm ? 'flexures massless (exact model)' : r?.message ?? '';
      tr.append(note);
      if (r?.error) msgs.add(`${short(e.id)}: ${note.textContent}`);
      rows.push(tr);
    }
    body.replaceChildren(...rows);
    const noMass = ctx && !ctx.masses.some((b) => b.m > 0 || b.J > 0) && !fm;
    const text = [work.error, noMass ? 'No mass anywhere: give a body a mass (or the flexures a section with a density) for finite frequencies.' : '', ...msgs].filter(Boolean).join(' · ');
    setText($('vib-message'), text);
    $('vib-message').hidden = !text;
    const ex = $('vib-exact-note');
    ex.hidden = !fm;
    renderControls();
    $('vib-details').dataset.state = work.pendingKey ? 'busy' : res && work.key ? 'done' : 'idle';
  }

  /** The models whose modes can be animated: discretised, with frequencies and flexure motion. */
  function animatable() {
    const res = current();
    return (work.ctx?.entries ?? []).filter((e) => e.id !== 'exact' && res?.[e.id]?.freqs?.length && (res[`${e.id}:shape`] ?? res[e.id])?.modes?.length).map((e) => e.id);
  }

  function renderControls() {
    const sel = /** @type {HTMLSelectElement} */ ($('vib-model'));
    const ids = animatable();
    const html = ids.map((id) => `<option value="${id}">${short(id)}</option>`).join('');
    if (sel.dataset.html !== html) {
      const keep = sel.value;
      sel.innerHTML = html;
      sel.dataset.html = html;
      if (ids.includes(keep)) sel.value = keep;
    }
    const n = current()?.[sel.value]?.freqs?.length ?? 0;
    for (const [i, o] of [...(/** @type {HTMLSelectElement} */ ($('vib-mode'))).options].entries()) o.disabled = i >= n;
    /** @type {HTMLButtonElement} */ ($('vib-animate')).disabled = !ids.length && !anim.id;
  }

  // ---------------------------------------------------------------- the animation

  function start() {
    stop();
    const ctx = work.ctx, res = current();
    const id = /** @type {HTMLSelectElement} */ ($('vib-model')).value;
    const k = Number(/** @type {HTMLSelectElement} */ ($('vib-mode')).value) || 0;
    const e = ctx?.entries.find((x) => x.id === id);
    const r = res?.[id];
    const shape = (res?.[`${id}:shape`] ?? r)?.modes?.[k]?.shape;
    if (!ctx || !e || !r?.freqs?.[k] || !shape) return;
    const def = MODELS.find((m) => m.id === id);
    const p = ctx.p, V = viewOf(p), eq = e.result;
    const g = /** @type {SVGGElement} */ (document.createElementNS(NS, 'g'));
    g.setAttribute('class', 'mode-anim');
    g.setAttribute('data-testid', 'mode-anim');
    g.style.setProperty('--mode-colour', def?.color ?? 'currentColor');
    const f1 = (/** @type {number} */ v) => v.toFixed(1);
    const mk = (/** @type {string} */ name, /** @type {string} */ cls) => {
      const el = document.createElementNS(NS, name);
      el.setAttribute('class', cls);
      g.append(el);
      return el;
    };
    /** one drawing of the equilibrium + a × the mode, into its own elements */
    const layer = (/** @type {string} */ cls) => {
      const bodies = eq.bodies.map(() => mk('rect', `mode-body ${cls}`));
      const flex = eq.flexures.map(() => mk('path', `mode-flexure ${cls}`));
      return (/** @type {number} */ a) => {
        eq.bodies.forEach((/** @type {any} */ b, /** @type {number} */ i) => {
          const o = p.outline[i], dm = shape.bodies[i] ?? { x: 0, y: 0, angle: 0 };
          const x = b.pose.x + a * dm.x, y = b.pose.y + a * dm.y, ang = b.pose.angle + a * dm.angle;
          const P = 360; // (draw.js: pixels per L)
          Object.entries({ x: f1(o.x0 * P), y: f1(-o.y1 * P), width: f1((o.x1 - o.x0) * P), height: f1((o.y1 - o.y0) * P), rx: '4',
            transform: `translate(${f1(V.X(x))} ${f1(V.Y(y))}) rotate(${((-ang * 180) / Math.PI).toFixed(3)})` }).forEach(([kk, v]) => bodies[i].setAttribute(kk, v));
        });
        eq.flexures.forEach((/** @type {any} */ f, /** @type {number} */ i) => {
          const dm = shape.flexures[i];
          let d = '';
          for (let j = 0; j < f.shape.x.length; j++) {
            const x = f.shape.x[j] + a * (dm?.x?.[j] ?? 0), y = f.shape.y[j] + a * (dm?.y?.[j] ?? 0);
            d += `${j ? 'L' : 'M'}${f1(V.X(x))},${f1(V.Y(y))}`;
          }
          flex[i].setAttribute('d', d);
        });
      };
    };
    const a = AMPLITUDE;
    anim.id = id;
    anim.mode = k;
    anim.g = g;
    svgEl().append(g);
    $('view').classList.add('animating');
    const b = $('vib-animate');
    b.setAttribute('aria-pressed', 'true');
    b.textContent = '■ Stop';
    const still = reducedMotion();
    setText($('vib-anim-status'), `${short(id)}, mode ${k + 1} (${fmtHz(r.freqs[k] * HZ)} Hz), amplitude exaggerated (${a} L), one cycle in ${PERIOD} s${still ? '; reduced motion: its two extremes, still' : ''}.`);
    $('vib-details').dataset.anim = still ? 'still' : 'moving';
    if (still) {
      layer('extreme')(a);
      layer('extreme')(-a);
      return;
    }
    anim.draw = layer('moving');
    anim.t0 = performance.now();
    const tick = (/** @type {number} */ now) => {
      if (!anim.id || !anim.g || !anim.draw) return;
      if (!anim.g.isConnected) svgEl().append(anim.g); // (the picture was redrawn: a resize)
      anim.draw(a * Math.sin((2 * Math.PI * (now - anim.t0)) / 1000 / PERIOD));
      anim.raf = requestAnimationFrame(tick);
    };
    anim.raf = requestAnimationFrame(tick);
  }

  function stop() {
    if (!anim.id && !anim.g) return;
    cancelAnimationFrame(anim.raf);
    anim.raf = 0;
    anim.id = '';
    anim.g?.remove();
    anim.g = null;
    anim.draw = null;
    $('view').classList.remove('animating');
    const b = $('vib-animate');
    b.setAttribute('aria-pressed', 'false');
    b.textContent = '▶ Animate the mode';
    setText($('vib-anim-status'), '');
    $('vib-details').dataset.anim = 'off';
    renderControls();
  }

  $('vib-animate').addEventListener('click', () => (anim.id ? stop() : start()));
  $('vib-model').addEventListener('change', () => { if (anim.id) start(); else renderControls(); });
  $('vib-mode').addEventListener('change', () => { if (anim.id) start(); });
  det.addEventListener('toggle', () => { if (det.open) update(); else stop(); });

  return {
    update, stop, render,
    /** the overlay after a redraw of the picture */
    reattach() { if (anim.g && !anim.g.isConnected) svgEl().append(anim.g); },
    get animating() { return !!anim.id; },
    get idle() { return !work.pendingKey; },
    /** for the tests and the exports: the jobs of the last request and the frequencies (Hz) */
    jobs() { return work.ctx ? jobsOf(work.ctx) : []; },
    get results() { return current(); },
    frequencies() {
      const res = current();
      return Object.fromEntries((work.ctx?.entries ?? []).map((e) => [e.id, res?.[e.id] ? { hz: (res[e.id].freqs ?? []).map((/** @type {number} */ f) => f * HZ), message: res[e.id].message ?? null, error: res[e.id].error ?? null, flexureMass: flexureMassOn(/** @type {Context} */ (work.ctx).st) && e.id !== 'exact' } : null]));
    },
  };
}
