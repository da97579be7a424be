// @ts-check
// <flexlab-view>: a Flexlab flexure view for any page, from one module script and no build
// step. Every element on a page shares one solver (a module worker with a watchdog, loaded
// once); each element has its own scenario, models, drag state and results.
//
//   <script type="module" src="flexlab/flexlab-view.js"></script>
//   <flexlab-view preset="vertical-load" models="exact scm cc"></flexlab-view>
//
// Attributes (all optional; changes are picked up live):
//   preset     a preset id of presets.js: rect-elastica, pure-moment, vertical-load, unloaded,
//              finger-closing, finger-slack, finger-three (default vertical-load)
//   scenario   an inline scenario as JSON (the JS API format; "model"/"options" are ignored,
//              see `models`), instead of a preset; or a child <script type="application/json">
//              (HTML-escaped quotes, &quot;, as a markdown pipeline writes them, are understood)
//   models     models to draw, in order: any id of models.js (exact scm cc prb fem …), with
//              id-N for the sized ones (scm-N modes, fem-N elements) (default "exact scm cc")
//   controls   any of: drag (drag the loads, also with the arrow keys), tension (a slider, when
//              there is a tendon), models (toggles), readout (table of tip poses), or none
//              (default "drag tension models readout")
//   units      nondim (default: EI = L = 1) or steel (the paper-002 steel flexure; an inline
//              scenario is then in m, N, N·m²)
//   width, height   CSS lengths or pixels (default 100% × 360px)
//   label      accessible name (default: the preset's label)
//   theme      auto (default: the host page's own background, light or dark, see
//              embed/host-theme.js; prefers-color-scheme only where the page has none), light, dark
//
// Colours: light or dark follows the host page's background (auto), or the theme attribute, or
// --flexlab-color-scheme (light / dark / "light dark") set by the host (e.g. from its own dark
// class). Every colour is a CSS custom property the host page may set on the element (or any
// ancestor): --flexlab-fg, -bg, -border, -muted, -grid, -axis, -undeformed, -force, -knob,
// -focus, -focus-bg, -clamp, -clamp-edge, -tendon, -bone, -error, -error-bg, and one per model,
// --flexlab-<model id> (e.g. --flexlab-exact). Unset, each falls back to the Flexlab page
// palette (theme.css: --fg, --panel, --c-exact, …) when the host has it, else to built-in light
// and dark defaults.
//
// JS API: el.scenario (get: the current scenario in solver units; set: replace it, as an object
// or a JSON string; null goes back to the attributes),
// el.results ({model: result}, the raw solve() results), el.result (the first model's),
// el.settled() (a promise resolved when no solve is pending), events "solve" (detail:
// {results}) and "flexlab-error" (detail: {message, url}: url the file that failed to load,
// when one did).
//
// Never a silent blank: children of the element (e.g. <p>Loading the Flexlab view…</p>) show
// until it upgrades and are hidden after. This file imports nothing statically: it loads the
// element (embed/element.js) with import(); where that or any module it needs cannot be
// loaded (a 404, an HTML page served for it), every <flexlab-view> shows a message in its box
// naming the URL tried and what came back, and fires "flexlab-error"; the wasm is checked the
// same way when the solver cannot start. Where this file itself never loads, the children stay.


/** The message every element shows when the element's modules cannot be loaded. */
const HOW = 'Every file of `make embed-dist` (flexlab-view.js with embed/, pkg/ and the modules beside it) must be served from one folder, as JavaScript.';

export const OBSERVED = ['preset', 'scenario', 'models', 'controls', 'units', 'width', 'height', 'label', 'theme'];

/** @type {any} embed/element.js's prototype, once loaded */
let impl = null;
/** @type {{ message: string, url: string | null } | null} why it could not be loaded */
let failure = null;
/** @type {Set<any>} elements created before it loaded */
const waiting = new Set();
let loaded = /** @type {(v?: unknown) => void} */ (() => {});
const ready = new Promise((r) => { loaded = r; });

const FAIL_STYLE = '<style>:host{display:block;margin:1em 0;padding:8px 10px;border:1px solid #d9534f;border-radius:6px;'
  + 'background:light-dark(#fdecea,#3a1d1d);color:light-dark(#8a1c12,#ff8a80);color-scheme:light dark;font:13px/1.4 system-ui,sans-serif}'
  + '.msg{white-space:pre-wrap;overflow-wrap:anywhere}</style>';

/** Show the load failure in an element's box (its children stay visible below) and fire "flexlab-error". */
function showFailure(/** @type {HTMLElement} */ el) {
  if (!failure || !el.shadowRoot || el.shadowRoot.querySelector('.msg:not([hidden])')) return;
  el.shadowRoot.innerHTML = `${FAIL_STYLE}<div class="msg" part="message" role="alert"></div><slot></slot>`;
  /** @type {HTMLElement} */ (el.shadowRoot.querySelector('.msg')).textContent = failure.message;
  el.dispatchEvent(new CustomEvent('flexlab-error', { detail: { ...failure } }));
}

/**
 * <flexlab-view>, registered at once: until embed/element.js has loaded an element shows its
 * children (a slot); then that module's methods are copied onto this class and every element
 * made so far is initialised; if it cannot load, each shows why.
 */
class FlexlabView extends HTMLElement {
  static observedAttributes = OBSERVED;

  constructor() {
    super();
    if (impl) /** @type {any} */ (this)._init();
    else {
      // (the children show; a .msg, hidden, as the element has: scripts that wait for it find one)
      this.attachShadow({ mode: 'open' }).innerHTML = '<slot></slot><div class="msg" part="message" role="alert" hidden></div>';
      waiting.add(this);
    }
  }

  connectedCallback() {
    if (impl) impl.connectedCallback.call(this);
    else showFailure(this);
  }

  disconnectedCallback() {
    if (impl) impl.disconnectedCallback.call(this);
  }

  /** @param {string} name @param {string | null} oldV @param {string | null} newV */
  attributeChangedCallback(name, oldV, newV) {
    if (impl) impl.attributeChangedCallback.call(this, name, oldV, newV);
  }

  /** Resolves when no solve is pending (replaced by the element's own once it has loaded). */
  settled() {
    return ready.then(() => (impl ? /** @type {any} */ (this).settled() : undefined));
  }
}

if (!customElements.get('flexlab-view')) customElements.define('flexlab-view', FlexlabView);

const element = new URL('./embed/element.js', import.meta.url).href;
import('./embed/element.js').then((mod) => {
  const proto = mod.FlexlabView.prototype;
  const own = new Set(['constructor', 'connectedCallback', 'disconnectedCallback', 'attributeChangedCallback']);
  for (const k of Object.getOwnPropertyNames(proto)) {
    if (!own.has(k)) Object.defineProperty(FlexlabView.prototype, k, /** @type {PropertyDescriptor} */ (Object.getOwnPropertyDescriptor(proto, k)));
  }
  impl = proto;
  for (const el of waiting) {
    el._init();
    if (el.isConnected) impl.connectedCallback.call(el);
  }
  waiting.clear();
  loaded();
}, async (e) => {
  const found = await import('./embed/diagnose.js').then((d) => d.diagnose([element]), () => null).catch(() => null);
  const what = found ? found.message : `${element} failed: ${e?.message ?? e}`;
  failure = { message: `Flexlab could not load the element's modules: ${what}. ${HOW}`, url: found?.url ?? element };
  for (const el of waiting) if (el.isConnected) showFailure(el);
  loaded();
});
