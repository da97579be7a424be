// @ts-check
// The <flexlab-view> element itself (the public description: ../flexlab-view.js, its entry,
// which imports this module and says so in each element when it, or a module it imports,
// cannot be loaded).
import { createSolver } from '../solver.js';
import { strokeAttrs } from '../models.js';
import { presetById, PRESETS, DEFAULT_PRESET } from '../presets.js';
import { SYSTEMS, mechToSolver, resultToNondim, show } from '../units.js';
import { undeformedPoses, pointWorld, bbox, fitWindow, clone, structureKey } from '../mechanism.js';
import { clampToWorld } from '../draw.js';
import { trackForce } from '../track.js';
import { AttrError, parseModels, parseControls, scenarioToMech, cssSize, parseScenarioText, scenarioMessage } from './attrs.js';
import { STYLE, modelColor, svgEl, n4, poly, niceGrid } from './style.js';
import { ellipseAxes, offBranch, statusText, markBranchRows } from './notes.js';
import { diagnose } from './diagnose.js';
import { hostScheme, watchHostTheme } from './host-theme.js';
import { buildControls } from './controls.js';

/** The files the solver needs (the worker, the wasm-bindgen glue, the wasm), for the diagnosis of a failed start. */
const SOLVER_FILES = ['../pkg/flexlab_bg.wasm', '../pkg/flexlab.js', '../solver-worker.js'].map((u) => new URL(u, import.meta.url).href);
let startProblem = null;
/** Why the solver could not start: the first of its files that does not load (once per page). */
function solverStartProblem() {
  startProblem ??= diagnose(SOLVER_FILES).catch(() => null);
  return startProblem;
}

// ---------------------------------------------------------------- one solver per page
let solverPromise = null;
/** The page's shared solver (created on first use; a failed start is retried next time). */
export function sharedSolver() {
  if (!solverPromise) {
    solverPromise = createSolver({ timeoutMs: 4000 });
    solverPromise.catch(() => { solverPromise = null; });
  }
  return solverPromise;
}

let uid = 0;


/**
 * The element's behaviour. Not registered itself: flexlab-view.js registers its own small class
 * at once (so that elements upgrade as soon as that script runs) and copies these methods onto
 * it when this module has loaded; `_init` is then the constructor, and that class's lifecycle
 * callbacks call these.
 */
export class FlexlabView extends HTMLElement {
  /** The constructor's work (the shadow root may be the entry's placeholder). */
  _init() {
    this._id = ++uid;
    this._root = this.shadowRoot ?? this.attachShadow({ mode: 'open' });
    this._root.innerHTML = `<style>${STYLE}</style><style class="scheme"></style>
      <div class="wrap" part="wrap">
        <div class="stage"><svg part="view" role="img"></svg><div class="status" part="status" aria-live="polite" hidden></div></div>
        <div class="bar" part="controls"></div>
        <div class="readout" part="readout" aria-live="polite"></div>
        <div class="msg" part="message" role="alert" hidden></div>
      </div>`;
    this._svg = this._root.querySelector('svg');
    this._bar = this._root.querySelector('.bar');
    /** @type {HTMLElement} */
    this._readout = this._root.querySelector('.readout');
    /** @type {HTMLElement} */
    this._msg = this._root.querySelector('.msg');
    /** @type {HTMLElement} */
    this._status = this._root.querySelector('.status');
    this._fold = null; // the label of the tracked model while a dragged handle is held at its fold
    this._results = {}; // key -> raw result of the last successful solve (the scenario's probes only)
    this._loadC = {}; // key -> 2×2 compliance (non-dimensional) at each load point, of that solve
    this._solved = {}; // key -> the mechanism of that solve
    this._stale = {}; // key -> the last solve of this model failed
    this._hidden = new Set(); // model keys toggled off
    this._pending = false;
    this._busy = false;
    this._waiters = [];
    this._drag = null;
    this._track = null; // { index, target: {x, y}, fails, framesLeft, backoff, best }: the handle follows the pointer
    this._warm = null; // { key, state }: warm start of the next solve of that model (tracking)
    this._config = null;
    /** @type {unknown} a scenario set as a property (object or JSON string), else null */
    this._override = null;
    this._scheduled = false;
    this._ro = new ResizeObserver(() => this._draw());
    // a child <script type="application/json"> edited (or added) later is re-read
    this._childText = null;
    this._mo = new MutationObserver(() => {
      const t = this._jsonChild()?.textContent ?? null;
      if (t !== this._childText && this._override == null && !this.hasAttribute('scenario') && !this.hasAttribute('preset')) this._configure();
    });
  }

  /** theme="auto": follow the host page's look (host-theme.js), re-checked on its theme switches. */
  themeChanged() {
    const st = /** @type {HTMLStyleElement} */ (this._root.querySelector('style.scheme'));
    const css = `:host { --_host-scheme: ${hostScheme(this)}; }`;
    if (st && st.textContent !== css) {
      st.textContent = css;
      this._draw();
    }
  }

  connectedCallback() {
    this._unwatch = watchHostTheme(this);
    this.themeChanged();
    // A framework (Vue) may have set `el.scenario` before this element was upgraded: that own
    // property hides the accessor; take its value through the setter.
    if (Object.prototype.hasOwnProperty.call(this, 'scenario')) {
      const v = /** @type {any} */ (this).scenario;
      delete (/** @type {any} */ (this).scenario);
      this._override = v == null ? null : typeof v === 'string' ? v : clone(v);
      this._config = null;
    }
    this._ro.observe(this);
    this._mo.observe(this, { childList: true, subtree: true, characterData: true });
    if (!this._config) this._configure();
    // a child <script type="application/json"> may be parsed after the element
    if (!this.hasAttribute('scenario') && !this.hasAttribute('preset') && !this._jsonChild()) {
      queueMicrotask(() => { if (this._jsonChild()) this._configure(); });
    }
  }

  disconnectedCallback() {
    this._unwatch?.();
    this._ro.disconnect();
    this._mo.disconnect();
  }

  attributeChangedCallback(name, oldV, newV) {
    if (oldV === newV || !this.isConnected) return;
    if (name === 'width' || name === 'height') return this._size();
    if (name === 'theme') return this._draw();
    // the attribute set last wins over a scenario set earlier as a property
    if (name === 'scenario' || name === 'preset') this._override = null;
    this._configure({ keepScenario: name === 'models' || name === 'controls' || name === 'label' });
  }

  // ---------------------------------------------------------------- public API
  /** The current scenario in solver units (without model/options). */
  get scenario() { return this._config ? mechToSolver(this._config.sys, this._config.mech, undefined) : null; }
  /** Replace the scenario: an object in the JS API format or its JSON text; null: back to the attributes. */
  set scenario(v) {
    this._override = v == null ? null : typeof v === 'string' ? v : clone(v);
    if (this.isConnected) this._configure();
    else this._config = null; // configured when connected
  }
  /** {modelKey: result} of the last solve (raw solve() results, solver units). */
  get results() { return { ...this._results }; }
  /** The first shown model's result. */
  get result() { const m = this._config?.models[0]; return m ? this._results[m.key] ?? null : null; }
  /** Resolves when no solve is pending. */
  settled() {
    if (!this._busy && !this._pending) return Promise.resolve();
    return new Promise((r) => this._waiters.push(r));
  }

  // ---------------------------------------------------------------- configuration
  _jsonChild() { return this.querySelector(':scope > script[type="application/json"]'); }

  _configure({ keepScenario = false } = {}) {
    this._size();
    this._drag = null;
    this._track = null;
    this._warm = null;
    this._fold = null;
    let cfg;
    try {
      const unitsId = (this.getAttribute('units') || 'nondim').trim();
      const sys = SYSTEMS[unitsId];
      if (!sys) throw new AttrError(`units: unknown unit system "${unitsId}" (use ${Object.keys(SYSTEMS).join(' or ')})`);
      const models = parseModels(this.getAttribute('models') ?? 'exact scm cc');
      const controls = parseControls(this.getAttribute('controls') ?? 'drag tension models readout');
      let mech, view, label;
      if (keepScenario && this._config && this._config.sys === sys) {
        ({ mech, view, label } = this._config);
      } else if (this._override != null || this.hasAttribute('scenario') || (!this.hasAttribute('preset') && this._jsonChild())) {
        let obj = this._override;
        if (obj == null && this.hasAttribute('scenario')) obj = this.getAttribute('scenario');
        else if (obj == null) obj = this._childText = this._jsonChild().textContent;
        if (typeof obj === 'string') obj = parseScenarioText(obj);
        try {
          mech = scenarioToMech(sys, obj);
        } catch (e) {
          throw new AttrError(scenarioMessage(e.message));
        }
        view = null;
        label = 'Custom flexure scenario';
      } else {
        const id = (this.getAttribute('preset') || DEFAULT_PRESET).trim();
        const p = presetById(id);
        if (!p) throw new AttrError(`preset: unknown preset "${id}" (use ${PRESETS.map((q) => q.id).join(', ')})`);
        mech = p.mech();
        view = p.view;
        label = p.label;
      }
      cfg = { sys, models, controls, mech, view, label: this.getAttribute('label') || label };
    } catch (e) {
      if (!(e instanceof AttrError)) throw e;
      this._config = null;
      this._results = {};
      this._fail(e.message);
      this._svg.replaceChildren();
      this._bar.replaceChildren();
      this._readout.replaceChildren();
      return;
    }
    const structureChanged = !this._config || structureKey(this._config.mech) !== structureKey(cfg.mech) || !keepScenario;
    this._config = cfg;
    if (structureChanged) {
      this._results = {};
      this._loadC = {};
      this._solved = {};
      this._world = null;
      this._fscale = null;
      this._escale = null;
    }
    this.setAttribute('role', 'figure');
    this.setAttribute('aria-label', cfg.label);
    this._svg.setAttribute('aria-label', `${cfg.label}: ${cfg.models.map((m) => m.label).join(', ')}`);
    this._msg.hidden = true;
    this._buildControls();
    this._request();
  }

  _size() {
    this.style.width = cssSize(this.getAttribute('width'), '');
    this.style.height = cssSize(this.getAttribute('height'), '');
  }

  /** @param {string} message @param {string | null} [url] the file that failed to load, if one did */
  _fail(message, url = null) {
    this._msg.textContent = message;
    this._msg.hidden = false;
    this.dispatchEvent(new CustomEvent('flexlab-error', { detail: { message, url } }));
  }

  _buildControls() {
    buildControls(this);
  }

  // ---------------------------------------------------------------- solving
  _request() {
    this._pending = true;
    if (!this._busy) this._round();
  }

  async _round() {
    const cfg = this._config;
    if (!cfg) return;
    this._busy = true;
    this._pending = false;
    const skey = structureKey(cfg.mech);
    const mech = clone(cfg.mech);
    // (drag tracking: warm-start the tracked model from the best point so far, see _trackStep)
    const warm = this._warm;
    this._warm = null;
    // every job also probes the load points: their compliance drives the drag tracking
    const jobs = cfg.models.map((m) => ({
      id: m.key,
      scenario: mechToSolver(cfg.sys, mech, m.id, m.options, mech.loads.map((l) => ({ segment: l.segment, at: l.at }))),
      previous: this._results[m.key] && this._resultsKey === skey
        ? { model: this._results[m.key].model, state: warm?.key === m.key ? warm.state : this._results[m.key].state } : null,
      critical: false,
    }));
    let outcomes = null, error = null, url = null;
    let solver = null;
    try {
      solver = await sharedSolver();
    } catch (e) {
      // it could not start: say which file did not load (the wasm, the glue, the worker)
      const found = await solverStartProblem();
      error = found ? `Flexlab could not load its solver: ${found.message}. Serve every file of \`make embed-dist\` from one folder (.wasm as application/wasm).` : `The solver could not start: ${e?.message ?? e}`;
      url = found?.url ?? null;
    }
    if (solver) {
      try {
        outcomes = await solver.run(jobs);
      } catch (e) {
        error = `The solver failed: ${e?.message ?? String(e)}`;
      }
    }
    if (cfg === this._config) {
      if (error) this._fail(error, url);
      else {
        const problems = [];
        for (const o of outcomes) {
          if (o.ok) {
            const r = o.result;
            const nd = resultToNondim(cfg.sys, r);
            this._loadC[o.id] = nd.probes.slice(mech.probes.length).map((p) => p.compliance);
            this._results[o.id] = { ...r, probes: (r.probes ?? []).slice(0, mech.probes.length) };
            this._solved[o.id] = mech;
            this._stale[o.id] = false;
          } else {
            this._stale[o.id] = true;
            problems.push({ label: cfg.models.find((m) => m.key === o.id)?.label, error: String(o.error) });
          }
        }
        this._resultsKey = skey;
        if (problems.length) {
          // one message when every failing model says the same (a bad scenario)
          const same = problems.every((q) => q.error === problems[0].error);
          this._fail(same && problems.length === outcomes.length ? scenarioMessage(problems[0].error) : problems.map((q) => `${q.label}: ${q.error}`).join('\n'));
        } else this._msg.hidden = true;
        if (this._track) {
          const ref = this._trackRef();
          this._track.fails = ref && !this._stale[ref] ? 0 : this._track.fails + 1;
          this._trackStep();
        }
        this._draw();
        this.dispatchEvent(new CustomEvent('solve', { detail: { results: this.results, problems: problems.map((q) => `${q.label}: ${q.error}`) } }));
      }
    }
    this._busy = false;
    if (this._pending && this._config) {
      this._round();
    } else {
      this._pending = false;
      const w = this._waiters.splice(0);
      w.forEach((r) => r());
    }
  }

  // ---------------------------------------------------------------- drawing
  _nd() {
    const out = {};
    for (const m of this._config.models) {
      const r = this._results[m.key];
      if (r) out[m.key] = resultToNondim(this._config.sys, r);
    }
    return out;
  }

  _windowFor(nd) {
    const { mech, view } = this._config;
    if (view?.world) return { ...view.world };
    const pts = [];
    for (const p of undeformedPoses(mech)) pts.push([p.start.x, p.start.y], [p.end.x, p.end.y]);
    for (const r of Object.values(nd)) for (const s of r.segments) s.shape.x.forEach((x, i) => pts.push([x, s.shape.y[i]]));
    const heads = this._loadHeads(nd);
    for (const h of heads) if (h) pts.push(h.head);
    const box = bbox(pts);
    const w = this._svg.clientWidth || 400, h = this._svg.clientHeight || 300;
    return fitWindow(box, w / h, 0.14);
  }

  _forceScale() {
    const { mech, view } = this._config;
    if (view?.forceScale) return view.forceScale;
    if (this._fscale) return this._fscale;
    const R = mech.segments.reduce((a, s) => a + (s.flexure ? s.flexure.length : s.rigid.length), 0) || 1;
    const fmax = Math.max(1e-9, ...mech.loads.map((l) => Math.hypot(l.force[0], l.force[1])));
    this._fscale = (0.3 * R) / Math.max(fmax, 1);
    return this._fscale;
  }

  /** Anchor (on the exact or first model's solution) and arrow head of every load. */
  _loadHeads(nd) {
    const { mech, models } = this._config;
    const ref = nd[models.find((m) => nd[m.key])?.key];
    const s = this._forceScale();
    return mech.loads.map((l) => {
      const segs = ref ? ref.segments : undeformedPoses(mech);
      const a = pointWorld(mech, segs, l);
      if (!a) return null;
      return { anchor: a, head: [a[0] + s * l.force[0], a[1] + s * l.force[1]] };
    });
  }

  _draw() {
    if (this._scheduled) return;
    this._scheduled = true;
    requestAnimationFrame(() => {
      this._scheduled = false;
      if (this._config) this._render();
    });
  }

  _render() {
    const cfg = this._config;
    const svg = this._svg;
    const nd = this._nd();
    const pw = svg.clientWidth, ph = svg.clientHeight;
    if (!pw || !ph) return;
    if (!this._world || this._worldAspect !== pw / ph) {
      if (!Object.keys(nd).length && !cfg.view) return; // wait for the first solve to frame it
      this._world = this._windowFor(nd);
      if (cfg.view?.world) this._world = fitWindow(cfg.view.world, pw / ph, 0);
      this._worldAspect = pw / ph;
    }
    const W = this._world;
    const k = (W.x1 - W.x0) / pw; // world units per CSS px
    svg.setAttribute('viewBox', `${n4(W.x0)} ${n4(-W.y1)} ${n4(W.x1 - W.x0)} ${n4(W.y1 - W.y0)}`);
    svg.setAttribute('preserveAspectRatio', 'xMidYMid meet');
    const focused = /** @type {HTMLElement | null} */ (this._root.activeElement)?.dataset?.load;
    // an image cannot hold controls: with drag handles the drawing is a group of them
    svg.setAttribute('role', cfg.controls.has('drag') && cfg.mech.loads.length ? 'group' : 'img');
    svg.replaceChildren();
    // grid
    const step = niceGrid((W.x1 - W.x0) / 6);
    const g = svgEl('g', { 'aria-hidden': 'true' }, svg);
    for (let x = Math.ceil(W.x0 / step) * step; x <= W.x1; x += step) svgEl('line', { class: Math.abs(x) < 1e-9 ? 'axis' : 'grid', x1: n4(x), x2: n4(x), y1: n4(-W.y1), y2: n4(-W.y0) }, g);
    for (let y = Math.ceil(W.y0 / step) * step; y <= W.y1; y += step) svgEl('line', { class: Math.abs(y) < 1e-9 ? 'axis' : 'grid', y1: n4(-y), y2: n4(-y), x1: n4(W.x0), x2: n4(W.x1) }, g);
    // clamp
    const b = cfg.mech.base;
    const ch = 14 * k, cw = 7 * k;
    svgEl('rect', { class: 'clamp', x: n4(-cw), y: n4(-ch), width: n4(cw), height: n4(2 * ch), transform: `translate(${n4(b.x)} ${n4(-b.y)}) rotate(${n4((-b.angle * 180) / Math.PI)})` }, g);
    // undeformed
    const u = undeformedPoses(cfg.mech);
    svgEl('path', { class: 'undeformed', d: poly([u[0].start.x, ...u.map((p) => p.end.x)], [u[0].start.y, ...u.map((p) => p.end.y)]) }, g);
    const shown = cfg.models.filter((m) => nd[m.key] && !this._hidden.has(m.key));
    // rigid links of the first model as wide bars, ellipses, shapes
    const first = shown[0] && nd[shown[0].key];
    if (first) {
      for (const s of first.segments) if (s.kind === 'rigid') svgEl('path', { class: 'bone', d: poly(s.shape.x, s.shape.y), 'stroke-width': n4(9 * k) }, svg);
      const t = first.tendon;
      if (t) svgEl('path', { class: 'tendon', d: poly(t.path.x, t.path.y), 'data-testid': 'tendon' }, svg);
    }
    const es = this._ellipseScale(nd);
    let clipped = false;
    for (const m of shown.slice().reverse()) {
      const r = nd[m.key];
      const color = modelColor(m.model);
      for (const p of r.probes) {
        if (!p.ellipse || !p.position) continue;
        const ax = ellipseAxes(p.ellipse, es, W.x1 - W.x0, k);
        const tf = `translate(${n4(p.position[0])} ${n4(-p.position[1])})`;
        svgEl('ellipse', { class: `ellipse${ax.clipped ? ' clipped' : ''}`, rx: n4(ax.rx), ry: n4(ax.ry), stroke: color, fill: color, 'data-model': m.key, transform: `${tf} rotate(${n4((-p.ellipse.angle * 180) / Math.PI)})` }, svg);
        if (ax.clipped) {
          clipped = true;
          // (inside the view: below the top edge, left of the right edge by a label's width)
          const lx = Math.min(p.position[0] + 10 * k, W.x1 - 230 * k), ly = Math.min(p.position[1] + 10 * k, W.y1 - 14 * k);
          const t = svgEl('text', { class: 'elabel', fill: color, 'font-size': n4(11 * k), 'stroke-width': n4(3 * k), x: n4(lx), y: n4(-ly), 'data-model': m.key }, svg);
          t.textContent = `${m.label}: ${show(cfg.sys, 'compliance', p.ellipse.major)} ${cfg.sys.compliance.unit}, off scale`;
        }
      }
    }
    for (const m of shown) {
      const r = nd[m.key];
      const d = r.segments.map((s) => poly(s.shape.x, s.shape.y)).join('');
      svgEl('path', {
        class: `shape${this._stale[m.key] ? ' stale' : ''}`, d, ...strokeAttrs(m.model, 'drawing'), stroke: modelColor(m.model), 'data-model': m.key,
      }, svg);
    }
    // loads and their handles
    const heads = this._loadHeads(nd);
    const canDrag = cfg.controls.has('drag');
    heads.forEach((h, i) => {
      if (!h) return;
      const [ax, ay] = h.anchor, [hx, hy] = h.head;
      const len = Math.hypot(hx - ax, hy - ay);
      if (len > 2 * k) {
        const ux = (hx - ax) / len, uy = (hy - ay) / len, hl = Math.min(12 * k, 0.6 * len), hw = 0.45 * hl;
        svgEl('line', { class: 'force', x1: n4(ax), y1: n4(-ay), x2: n4(hx - ux * hl * 0.8), y2: n4(-(hy - uy * hl * 0.8)) }, svg);
        const bx = hx - ux * hl, by = hy - uy * hl;
        svgEl('path', { class: 'head', d: `M${n4(hx)} ${n4(-hy)}L${n4(bx - uy * hw)} ${n4(-(by + ux * hw))}L${n4(bx + uy * hw)} ${n4(-(by - ux * hw))}Z` }, svg);
      }
      if (!canDrag) return;
      const l = cfg.mech.loads[i];
      const sys = cfg.sys;
      const hg = svgEl('g', {
        class: `handle${this._drag?.index === i ? ' dragging' : ''}`, tabindex: 0, role: 'button', 'data-load': i,
        'aria-roledescription': 'draggable force handle',
        'aria-label': `Load ${i + 1}: force (${show(sys, 'force', l.force[0])}, ${show(sys, 'force', l.force[1])}) ${sys.force.unit}. Drag, or use the arrow keys (Shift: larger steps).`,
        transform: `translate(${n4(hx)} ${n4(-hy)})`,
      }, svg);
      svgEl('circle', { class: 'hit', r: n4(18 * k) }, hg);
      svgEl('circle', { class: 'knob', r: n4(7 * k) }, hg);
      hg.addEventListener('pointerdown', (ev) => this._dragStart(ev, i, hg));
      hg.addEventListener('keydown', (ev) => this._key(ev, i));
      if (focused === String(i)) hg.focus({ preventScroll: true });
    });
    this._renderReadout(nd);
    const branch = offBranch(shown, nd, cfg.mech);
    this._branch = branch;
    const st = statusText(this._fold, branch, clipped, cfg.models.find((m) => m.id === 'exact')?.label ?? 'Exact');
    if (this._status.textContent !== st) this._status.textContent = st;
    this._status.hidden = !st;
    markBranchRows(this._readout, cfg.models, branch);
  }

  _ellipseScale(nd) {
    if (this._config.view?.ellipseScale != null) return this._config.view.ellipseScale;
    if (this._escale) return this._escale;
    const W = this._world;
    const maj = Math.max(0, ...Object.values(nd).flatMap((r) => r.probes.map((p) => Math.abs(p.ellipse?.major ?? 0))));
    if (!(maj > 0)) return 0;
    this._escale = (0.07 * (W.x1 - W.x0)) / maj;
    return this._escale;
  }

  _renderReadout(nd) {
    const cfg = this._config;
    if (!cfg.controls.has('readout')) {
      for (const a of ['tabindex', 'role', 'aria-label']) this._readout.removeAttribute(a);
      return this._readout.replaceChildren();
    }
    // it scrolls sideways in a narrow column: focusable, so that the keys scroll it too (a named
    // group, not a landmark: several views on a page need no unique names)
    this._readout.tabIndex = 0;
    this._readout.setAttribute('role', 'group');
    this._readout.setAttribute('aria-label', 'Tip poses per model');
    const sys = cfg.sys;
    const t = document.createElement('table');
    const hasProbe = cfg.mech.probes.length > 0;
    t.innerHTML = `<thead><tr><th>model</th><th>tip x [${sys.length.unit}]</th><th>tip y [${sys.length.unit}]</th><th>angle [°]</th>${hasProbe ? `<th>max compliance [${sys.compliance.unit}]</th>` : ''}</tr></thead>`;
    const tb = document.createElement('tbody');
    for (const m of cfg.models) {
      const r = nd[m.key];
      const tr = document.createElement('tr');
      tr.dataset.model = m.key;
      const cells = r
        ? [m.label, show(sys, 'length', r.tip.x), show(sys, 'length', r.tip.y), ((r.tip.angle * 180) / Math.PI).toFixed(2),
            ...(hasProbe ? [show(sys, 'compliance', r.probes[0]?.ellipse?.major ?? NaN)] : [])]
        : [m.label, '…', '…', '…', ...(hasProbe ? ['…'] : [])];
      for (const c of cells) {
        const td = document.createElement('td');
        td.textContent = c;
        tr.append(td);
      }
      if (this._stale[m.key]) tr.className = 'note';
      tb.append(tr);
    }
    t.append(tb);
    this._readout.replaceChildren(t);
  }

  // ---------------------------------------------------------------- interaction
  _toWorld(ev) {
    const ctm = this._svg.getScreenCTM();
    if (!ctm) return null;
    const p = new DOMPoint(ev.clientX, ev.clientY).matrixTransform(ctm.inverse());
    return [p.x, -p.y];
  }

  _setForce(i, f) {
    const l = this._config.mech.loads[i];
    if (!Number.isFinite(f[0]) || !Number.isFinite(f[1])) return;
    l.force = [Math.round(f[0] * 1e6) / 1e6, Math.round(f[1] * 1e6) / 1e6];
    this._request();
    this._draw();
  }

  /** The model whose solution the handles sit on (the first shown with a result). */
  _trackRef() {
    return this._config?.models.find((m) => this._results[m.key] && this._solved[m.key])?.key ?? null;
  }

  /**
   * While a handle is dragged: one step of trackForce (track.js, the main page's tracking)
   * from the last solve — a Newton step on head(F) = pointer with that solution's compliance at
   * the load point — and a solve of the new force. Called after every solve and pointer move.
   */
  _trackStep() {
    const tr = this._track, cfg = this._config;
    if (!tr || !cfg || !this._world) return;
    const ref = this._trackRef();
    if (!ref || tr.fails > 8) {
      this._track = null;
      return;
    }
    const solved = this._solved[ref];
    const l = solved.loads[tr.index];
    const segs = resultToNondim(cfg.sys, this._results[ref]).segments;
    const anchor = l && pointWorld(solved, segs, l);
    if (!anchor) {
      this._track = null;
      return;
    }
    const W = this._world;
    const s = this._forceScale();
    const here = {
      res: Math.hypot(tr.target.x - (anchor[0] + s * l.force[0]), tr.target.y - (anchor[1] + s * l.force[1])),
      force: l.force, anchor, compliance: this._loadC[ref]?.[tr.index], stable: this._results[ref].stable,
      state: this._results[ref].state,
    };
    // backtracking: a step that took the head further from the pointer (past a fold, onto another
    // branch) is retried from the best point so far at half the length, warm-started there
    if (!tr.best || here.res <= tr.best.res) tr.best = here;
    else tr.backoff = Math.min(tr.backoff + 1, 8);
    const b = tr.best;
    const next = trackForce({
      force: b.force, anchor: b.anchor, target: tr.target, scale: s, compliance: b.compliance,
      stable: b.stable, fails: tr.fails + tr.backoff, width: W.x1 - W.x0,
    });
    // a budget of solves per pointer position: where the head cannot reach the pointer (a fold
    // of the equilibrium path) it stays at the nearest point found instead of solving forever
    if (!next || --tr.framesLeft <= 0) {
      // held short of the pointer (more than 1.5 px): a fold of the tracked model's path
      const far = next && b.res > 1.5 * ((W.x1 - W.x0) / (this._svg.clientWidth || 400));
      this._fold = far ? cfg.models.find((m) => m.key === ref)?.label ?? ref : null;
      if (b !== here) {
        this._warm = { key: ref, state: b.state };
        cfg.mech.loads[tr.index].force = [...b.force];
        this._pending = true;
        this._draw();
      }
      tr.best = null;
      if (!this._drag) this._track = null;
      else tr.framesLeft = 0;
      return;
    }
    if (b !== here) this._warm = { key: ref, state: b.state };
    const f = cfg.mech.loads[tr.index];
    f.force = [Math.round(next[0] * 1e9) / 1e9, Math.round(next[1] * 1e9) / 1e9];
    this._pending = true;
    this._draw();
  }

  _dragStart(ev, i, hg) {
    if (ev.button !== 0 && ev.pointerType === 'mouse') return;
    ev.preventDefault();
    const nd = this._nd();
    const h = this._loadHeads(nd)[i];
    if (!h) return;
    const start = this._toWorld(ev);
    if (!start) return;
    const pointerId = ev.pointerId;
    this._drag = { index: i, pointerId, offset: [h.head[0] - start[0], h.head[1] - start[1]] };
    this._track = { index: i, target: { x: h.head[0], y: h.head[1] }, fails: 0, framesLeft: 30, backoff: 0, best: null };
    hg.classList.add('dragging');
    hg.focus({ preventScroll: true });
    const svg = this._svg;
    svg.setPointerCapture?.(pointerId);
    const move = (e) => {
      if (!this._drag || e.pointerId !== pointerId) return;
      const p = this._toWorld(e);
      if (!p) return;
      // the target is where the pointer is (plus the grab offset), kept inside the view
      const target = clampToWorld(this._world, { x: p[0] + this._drag.offset[0], y: p[1] + this._drag.offset[1] });
      if (!this._track) this._track = { index: i, target, fails: 0, framesLeft: 30, backoff: 0, best: null };
      Object.assign(this._track, { target, fails: 0, framesLeft: 30, backoff: 0, best: null });
      // (coalesced: a solve in flight steps again when it returns)
      if (!this._busy) {
        this._trackStep();
        if (this._pending) this._round();
      }
    };
    const up = (e) => {
      if (e.pointerId !== pointerId) return;
      this._drag = null;
      svg.removeEventListener('pointermove', move);
      svg.removeEventListener('pointerup', up);
      svg.removeEventListener('pointercancel', up);
      this._draw();
    };
    svg.addEventListener('pointermove', move);
    svg.addEventListener('pointerup', up);
    svg.addEventListener('pointercancel', up);
  }

  _key(ev, i) {
    const d = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[ev.key];
    if (!d) return;
    ev.preventDefault();
    this._track = null;
    const l = this._config.mech.loads[i];
    const W = this._world;
    const step = ((ev.shiftKey ? 0.05 : 0.01) * (W.x1 - W.x0)) / this._forceScale();
    this._setForce(i, [l.force[0] + d[0] * step, l.force[1] + d[1] * step]);
  }
}
