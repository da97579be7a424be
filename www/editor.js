// @ts-check
// The mechanism editor: segments, tendon routing, probes, loads and the scenario JSON.
// It shows a mechanism (non-dimensional) in the current units and reports edits as
// mutations; the page owns the state. No mechanics here.
import { fmt, toDisplay, fromDisplay, parseNumber } from './units.js';
import { clone, samePoint, defaultRoute, removeSegment, formatJSON, parseMechJSON, segLength, round4 } from './mechanism.js';

const $ = (root, sel) => root.querySelector(sel);

/** "segments[2].flexure.length" -> ['segments', 2, 'flexure', 'length'] */
export function pathKeys(path) {
  return path.split(/\.|\[|\]/).filter((s) => s !== '').map((s) => (/^\d+$/.test(s) ? Number(s) : s));
}

export function getPath(obj, path) {
  let o = obj;
  for (const k of pathKeys(path)) {
    if (o == null) return undefined;
    o = o[k];
  }
  return o;
}

function setPath(obj, path, v) {
  const ks = pathKeys(path);
  let o = obj;
  for (const k of ks.slice(0, -1)) o = o[k];
  o[ks[ks.length - 1]] = v;
}

/** Display value of a quantity q ('length' | 'ei' | 'force' | 'moment' | 'angle'). */
function shown(sys, q, v) {
  if (!Number.isFinite(v)) return String(v);
  const d = q === 'angle' ? (v * 180) / Math.PI : toDisplay(sys, q, v);
  return String(Number(d.toPrecision(q === 'angle' ? 6 : 7)));
}

function stored(sys, q, d) {
  return q === 'angle' ? (d * Math.PI) / 180 : fromDisplay(sys, q, d);
}

const unitOf = (sys, q) => (q === 'angle' ? '°' : sys[q].unit);

function segmentOptions(mech, selected) {
  const opts = [`<option value="-1"${selected === -1 ? ' selected' : ''}>base</option>`];
  mech.segments.forEach((s, i) => {
    opts.push(`<option value="${i}"${selected === i ? ' selected' : ''}>${i} ${s.flexure ? 'flex.' : 'link'}</option>`);
  });
  return opts.join('');
}

/**
 * root: the editor section. hooks = {
 *   change(mutate(mech) -> note?, { structural, fit }), // apply an edit to the requested mechanism
 *   applyJSON(mech, notes),                             // a parsed scenario to adopt
 *   parseError(text),                                   // a field's text is not a number
 *   check?(scenario) -> Promise<{ field, message } | null>, // strict input: the solver's own
 *                                                       // reading of the JSON as typed, when
 *                                                       // it names a field it does not know
 * }
 */
export function createEditor(root, hooks) {
  const segList = $(root, '#seg-list');
  const routeList = $(root, '#route-list');
  const probeList = $(root, '#probe-list');
  const loadList = $(root, '#load-list');
  const tendonToggle = $(root, '#tendon-toggle');
  const jsonBox = $(root, '#scenario-json');
  const jsonDetails = $(root, '#json-details');
  const jsonError = $(root, '#json-error');
  const jsonStatus = $(root, '#json-status');
  let signature = '';
  let mech = null;
  let sys = null;
  let jsonDirty = false;
  let lastJSON = '';

  const numInput = (path, q, label, cls = '') =>
    `<label class="num ${cls}"><span class="lab">${label}</span><input type="text" inputmode="decimal" autocomplete="off" ` +
    `spellcheck="false" data-path="${path}" data-q="${q}" aria-label="${label.replace(/<[^>]+>/g, '')} (${unitOf(sys, q)})"` +
    ` title="${unitOf(sys, q)}"></label>`;

  const removeBtn = (what, i, label, disabled = false) =>
    `<button type="button" class="remove" data-remove="${what}" data-index="${i}" aria-label="${label}" title="${label}"${disabled ? ' disabled' : ''}>×</button>`;

  function pointRow(kind, base, i, p, extra = '', labelText = '') {
    const name = `${labelText} ${i + 1}`;
    return (
      `<li class="pt-row" data-kind="${kind}" data-index="${i}">` +
      `<span class="idx" aria-hidden="true">${i + 1}</span>` +
      `<label class="sel"><span class="lab">on</span><select data-path="${base}.segment" data-q="int" aria-label="${name}: segment">${segmentOptions(mech, p.segment)}</select></label>` +
      numInput(`${base}.at[0]`, 'length', 'u') +
      numInput(`${base}.at[1]`, 'length', 'v') +
      removeBtn(kind, i, `Remove ${name.toLowerCase()}`) +
      extra +
      '</li>'
    );
  }

  function build() {
    const segs = mech.segments.map((s, i) => {
      const kind = s.flexure ? 'flexure' : 'rigid';
      return (
        `<li class="seg-row ${kind}" data-index="${i}">` +
        `<span class="idx" aria-hidden="true">${i}</span>` +
        `<select data-path="segments[${i}].kind" aria-label="Segment ${i} type">` +
        `<option value="flexure"${s.flexure ? ' selected' : ''}>Flexure</option>` +
        `<option value="rigid"${s.rigid ? ' selected' : ''}>Link</option></select>` +
        numInput(`segments[${i}].${kind}.length`, 'length', 'L') +
        (s.flexure ? numInput(`segments[${i}].flexure.ei`, 'ei', 'EI') : numInput(`segments[${i}].rigid.angle`, 'angle', 'bend')) +
        removeBtn('segment', i, `Remove segment ${i}`, mech.segments.length <= 1) +
        '</li>'
      );
    });
    segList.innerHTML = segs.join('');
    $(root, '#base-row').innerHTML =
      '<span class="base-lab" title="The clamp: position and angle of the base tangent">Base</span>' +
      numInput('base.x', 'length', 'x') + numInput('base.y', 'length', 'y') + numInput('base.angle', 'angle', 'θ');
    const route = mech.tendon?.route ?? [];
    routeList.innerHTML = route
      .map((p, i) => pointRow('route', `tendon.route[${i}]`, i, p, i === route.length - 1 ? '<span class="tag">anchor</span>' : '', 'Routing point'))
      .join('');
    probeList.innerHTML = mech.probes.map((p, i) => pointRow('probe', `probes[${i}]`, i, p, '', 'Probe')).join('');
    loadList.innerHTML = mech.loads
      .map((l, i) =>
        pointRow('load', `loads[${i}]`, i, l,
          `<div class="load-vals">${numInput(`loads[${i}].force[0]`, 'force', 'f<sub>x</sub>')}${numInput(`loads[${i}].force[1]`, 'force', 'f<sub>y</sub>')}${numInput(`loads[${i}].moment`, 'moment', 'm')}</div>`,
          'Load'))
      .join('');
    $(root, '#route-empty').hidden = !!mech.tendon;
    $(root, '#add-route').disabled = !mech.tendon;
    tendonToggle.checked = !!mech.tendon;
    $(root, '#probe-empty').hidden = mech.probes.length > 0;
    $(root, '#load-empty').hidden = mech.loads.length > 0;
    for (const [id, n] of [['seg-count', mech.segments.length], ['route-count', route.length], ['probe-count', mech.probes.length], ['load-count', mech.loads.length]]) {
      $(root, `#${id}`).textContent = String(n);
    }
  }

  function sync() {
    root.querySelectorAll('input[data-path]').forEach((inp) => {
      if (inp === document.activeElement && inp.dataset.editing === '1') return;
      if (inp.dataset.parseError === '1' && inp === document.activeElement) return;
      const v = getPath(mech, inp.dataset.path);
      const t = shown(sys, inp.dataset.q, v ?? 0);
      if (inp.value !== t) inp.value = t;
      delete inp.dataset.parseError;
    });
    root.querySelectorAll('select[data-q="int"]').forEach((s) => {
      const v = String(getPath(mech, s.dataset.path));
      if (s.value !== v) s.value = v;
    });
  }

  /**
   * The scenario JSON, rewritten where it changed (not during a drag: `render` is lazy then).
   * Also while folded: opening it shows the text at once (the toggle event comes a task later).
   */
  function syncJSON(force = false) {
    if (jsonDirty && !force) return;
    const t = formatJSON(mech);
    if (t !== lastJSON || jsonBox.value !== t) {
      lastJSON = t;
      if (document.activeElement !== jsonBox || force) jsonBox.value = t;
    }
  }

  /**
   * Show a mechanism; errorPath flags the field the solver complained about. `lazy` (during a
   * drag): the fields only; the scenario JSON waits for the next render that is not lazy.
   */
  function render(m, s, errorPath = null, { lazy = false } = {}) {
    mech = m;
    const sig = `${s.id}|${m.segments.map((x) => (x.flexure ? 'f' : 'r')).join('')}|${m.tendon?.route.length ?? -1}|${m.probes.length}|${m.loads.length}`;
    if (sys !== s || sig !== signature) {
      sys = s;
      signature = sig;
      build();
    }
    sync();
    root.querySelectorAll('[data-path]').forEach((e) => {
      const bad = e.dataset.parseError === '1' || (errorPath != null && (errorPath === e.dataset.path || errorPath.startsWith(e.dataset.path + '.') || errorPath.startsWith(e.dataset.path + '[')));
      const v = bad ? 'true' : 'false';
      if (e.getAttribute('aria-invalid') !== v) e.setAttribute('aria-invalid', v);
    });
    if (!lazy) syncJSON();
  }

  // ------------------------------------------------------------ events

  const isProbePath = (p) => /^probes\[\d+\]/.test(p);

  /** Set one number (or a segment index); a probe's load at the same point moves with it. */
  function setValue(path, value) {
    hooks.change((m) => {
      const pm = /^probes\[(\d+)\]/.exec(path);
      const before = pm ? clone(m.probes[Number(pm[1])]) : null;
      setPath(m, path, value);
      if (before) {
        const after = m.probes[Number(pm[1])];
        for (const l of m.loads) if (samePoint(l, before)) { l.segment = after.segment; l.at = [...after.at]; }
      }
    }, { structural: false, fit: false });
  }

  root.addEventListener('input', (ev) => {
    const inp = ev.target;
    if (inp === jsonBox) {
      jsonDirty = jsonBox.value !== lastJSON;
      jsonStatus.textContent = jsonDirty ? 'edited: Apply (Ctrl+Enter) or Revert' : '';
      return;
    }
    if (!(inp instanceof HTMLInputElement) || !inp.dataset.path) return;
    inp.dataset.editing = '1';
    const p = parseNumber(inp.value);
    if (!p.ok) {
      inp.dataset.parseError = '1';
      inp.setAttribute('aria-invalid', 'true');
      return;
    }
    delete inp.dataset.parseError;
    setValue(inp.dataset.path, stored(sys, inp.dataset.q, p.value));
  });

  root.addEventListener('change', (ev) => {
    const t = ev.target;
    if (t instanceof HTMLInputElement && t.dataset.path) {
      const p = parseNumber(t.value);
      if (!p.ok) hooks.parseError(`${t.getAttribute('aria-label')} ${p.reason}`, t.dataset.path);
      else delete t.dataset.editing;
      return;
    }
    if (t === tendonToggle) {
      hooks.change((m) => {
        m.tendon = t.checked ? { tension: 0, route: defaultRoute(m.segments) } : null;
        return t.checked ? 'Tendon added (tension 0) along the default route' : 'Tendon removed';
      }, { structural: false, fit: false });
      return;
    }
    if (!(t instanceof HTMLSelectElement) || !t.dataset.path) return;
    const path = t.dataset.path;
    if (path.endsWith('.kind')) {
      const i = Number(/segments\[(\d+)\]/.exec(path)[1]);
      hooks.change((m) => {
        const L = segLength(m.segments[i]);
        m.segments[i] = t.value === 'flexure' ? { flexure: { length: L, ei: 1 } } : { rigid: { length: L, angle: 0 } };
      }, { structural: true, fit: true });
    } else {
      setValue(path, Number(t.value));
    }
  });

  root.addEventListener('focusout', (ev) => {
    const inp = ev.target;
    if (inp instanceof HTMLInputElement && inp.dataset.path && inp.dataset.parseError !== '1') {
      delete inp.dataset.editing;
      const t = shown(sys, inp.dataset.q, getPath(mech, inp.dataset.path) ?? 0);
      if (inp.value !== t) inp.value = t;
    }
  });

  root.addEventListener('keydown', (ev) => {
    const inp = ev.target;
    if (inp === jsonBox && ev.key === 'Enter' && (ev.ctrlKey || ev.metaKey)) {
      ev.preventDefault();
      applyJSON();
      return;
    }
    if (!(inp instanceof HTMLInputElement) || !inp.dataset.path) return;
    if (ev.key === 'Enter') {
      inp.dispatchEvent(new Event('change', { bubbles: true }));
    } else if (ev.key === 'ArrowUp' || ev.key === 'ArrowDown') {
      // nudge: 1 % of the shown value's magnitude (at least one unit in the last shown decimal)
      ev.preventDefault();
      const q = inp.dataset.q;
      const cur = Number(shown(sys, q, getPath(mech, inp.dataset.path) ?? 0));
      const base = q === 'angle' ? 1 : q === 'length' || q === 'ei' ? Math.max(0.01, 10 ** Math.floor(Math.log10(Math.abs(cur) || 1)) / 10) : 0.01;
      const step = base * (ev.shiftKey ? 10 : ev.altKey ? 0.1 : 1);
      const next = Number((cur + (ev.key === 'ArrowUp' ? step : -step)).toPrecision(10));
      delete inp.dataset.editing;
      inp.value = String(next);
      setValue(inp.dataset.path, stored(sys, q, next));
    }
  });

  root.addEventListener('click', (ev) => {
    const b = ev.target.closest('button');
    if (!b || !root.contains(b)) return;
    const i = Number(b.dataset.index);
    switch (b.dataset.remove ?? b.id) {
      case 'segment':
        hooks.change((m) => {
          const { mech: m2, removed } = removeSegment(m, i);
          Object.assign(m, m2);
          const parts = [];
          if (removed.probes) parts.push(`${removed.probes} probe${removed.probes > 1 ? 's' : ''}`);
          if (removed.loads) parts.push(`${removed.loads} load${removed.loads > 1 ? 's' : ''}`);
          if (removed.route) parts.push(`${removed.route} routing point${removed.route > 1 ? 's' : ''}`);
          let note = `Removed segment ${i}${parts.length ? ` and the ${parts.join(', ')} on it` : ''}`;
          if (removed.tendon) note += '; the tendon had fewer than two points left and was removed';
          return note;
        }, { structural: true, fit: true });
        break;
      case 'route':
        hooks.change((m) => {
          m.tendon.route.splice(i, 1);
          if (m.tendon.route.length < 2) return 'A tendon needs at least two routing points: add one, or untick “Tendon”';
          return null;
        }, { structural: false, fit: false });
        break;
      case 'probe':
        hooks.change((m) => { m.probes.splice(i, 1); }, { structural: false, fit: false });
        break;
      case 'load':
        hooks.change((m) => { m.loads.splice(i, 1); }, { structural: false, fit: false });
        break;
      case 'add-flexure':
        hooks.change((m) => { m.segments.push({ flexure: { length: 1, ei: 1 } }); }, { structural: true, fit: true });
        break;
      case 'add-rigid':
        hooks.change((m) => { m.segments.push({ rigid: { length: 2, angle: 0 } }); }, { structural: true, fit: true });
        break;
      case 'add-route':
        hooks.change((m) => {
          const last = m.segments.length - 1;
          m.tendon.route.push({ segment: last, at: [round4(-segLength(m.segments[last]) / 2), 0.3] });
        }, { structural: false, fit: false });
        break;
      case 'add-probe':
        hooks.change((m) => {
          const last = m.segments.length - 1;
          // at the end of the chain (a fingertip pad on a rigid link, 0.3 L off the centre line)
          m.probes.push({ segment: last, at: [0, m.segments[last].rigid ? 0.3 : 0] });
        }, { structural: false, fit: false });
        break;
      case 'add-load':
        hooks.change((m) => { m.loads.push({ segment: m.segments.length - 1, at: [0, 0], force: [0, 0], moment: 0 }); }, { structural: false, fit: false });
        break;
      case 'json-apply':
        applyJSON();
        break;
      case 'json-revert':
        jsonDirty = false;
        jsonStatus.textContent = '';
        jsonError.hidden = true;
        delete jsonError.dataset.field;
        jsonBox.removeAttribute('aria-invalid');
        syncJSON(true);
        break;
      default:
    }
  });

  jsonDetails.addEventListener('toggle', () => syncJSON());

  /** Not applied: `text` beside the JSON box, the box marked invalid. */
  function jsonNotApplied(text) {
    jsonError.hidden = false;
    jsonError.textContent = `Not applied — ${text}. The mechanism and the picture are unchanged.`;
    jsonBox.setAttribute('aria-invalid', 'true');
    jsonStatus.textContent = 'not applied';
  }

  /** Select the last key of `field` (e.g. "momnet" of loads[0].momnet) in the JSON box. */
  function selectKey(field) {
    const key = String(pathKeys(field).pop() ?? '');
    const at = jsonBox.value.indexOf(JSON.stringify(key));
    if (!key || at < 0) return;
    jsonBox.focus();
    jsonBox.setSelectionRange(at + 1, at + 1 + key.length);
  }

  /**
   * Apply the JSON: parsed by the page (syntax, the page's format), then read by the solver
   * as typed (hooks.check): a field it does not know is named beside the box (`laods: unknown
   * field; did you mean loads?`) and selected in it, and nothing is applied.
   */
  async function applyJSON() {
    const text = jsonBox.value;
    let parsed;
    try {
      parsed = parseMechJSON(text);
    } catch (e) {
      jsonNotApplied(e.message);
      return false;
    }
    if (hooks.check) {
      // the last Apply's message goes while this one is read (it no longer describes the box)
      jsonError.hidden = true;
      jsonStatus.textContent = 'checking…';
      const unknown = await hooks.check(JSON.parse(text)).catch(() => null);
      if (jsonBox.value !== text) return false; // edited meanwhile: the next Apply reads it
      if (unknown) {
        jsonNotApplied(unknown.message);
        jsonError.dataset.field = unknown.field;
        selectKey(unknown.field);
        return false;
      }
    }
    delete jsonError.dataset.field;
    jsonError.hidden = true;
    jsonError.textContent = '';
    jsonBox.removeAttribute('aria-invalid');
    jsonDirty = false;
    jsonStatus.textContent = parsed.notes.length ? `applied (${parsed.notes.join('; ')})` : 'applied';
    hooks.applyJSON(parsed.mech, parsed.notes);
    syncJSON(true);
    return true;
  }

  /** The solver rejected the applied scenario: say so next to the JSON too. */
  function jsonSolverError(text) {
    if (!jsonDetails.open) return;
    if (!text) {
      if (jsonError.dataset.solver === '1') {
        jsonError.hidden = true;
        delete jsonError.dataset.solver;
      }
      return;
    }
    jsonError.hidden = false;
    jsonError.dataset.solver = '1';
    jsonError.textContent = `The solver rejected this scenario — ${text}. The last good picture is kept.`;
  }

  return { render, applyJSON, jsonSolverError, fmt };
}
