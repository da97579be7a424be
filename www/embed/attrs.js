// @ts-check
// <flexlab-view>'s attributes: the models, controls, units and scenario an element is given,
// parsed and checked (an AttrError names the attribute), and the scenario converted to the
// non-dimensional mechanism the element draws (mechanism.js).
import { MODELS, modelById } from '../models.js';
import { normaliseMech } from '../mechanism.js';

export const CONTROLS = ['drag', 'tension', 'models', 'readout', 'none'];

/** A bad attribute: its message starts with the attribute's name. */
export class AttrError extends Error {}

// the models.js models; those with a size option (SCM modes, FEM elements) also as id-N
const MODEL_IDS = MODELS.map((m) => m.id);
const SIZED = MODELS.filter((m) => m.options).map((m) => `${m.id}-N`);
const reEscape = (t) => t.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
const MODEL_TOKEN = new RegExp(`^(${[...MODEL_IDS].sort((a, b) => b.length - a.length).map(reEscape).join('|')})(?:-(\\d+))?$`, 'i');

/** "exact scm-8 fem" -> [{key, id, label, options}] */
export function parseModels(text) {
  const out = [];
  for (const tok of String(text).trim().split(/[\s,]+/).filter(Boolean)) {
    const m = MODEL_TOKEN.exec(tok);
    if (!m) throw new AttrError(`models: unknown model "${tok}" (use ${[...MODEL_IDS, ...SIZED].join(', ')})`);
    const id = m[1].toLowerCase();
    const base = modelById(id);
    let options = base.options ? { ...base.options } : undefined;
    let label = base.short;
    if (m[2]) {
      if (!base.options) throw new AttrError(`models: "${tok}": only ${SIZED.join(' and ')} take a number`);
      const n = Number(m[2]);
      options = { [Object.keys(base.options)[0]]: n };
      label = `${base.family}-${n}`;
    }
    const key = m[2] ? `${id}-${m[2]}` : id;
    if (!out.some((x) => x.key === key)) out.push({ key, id, label, options, title: base.title, model: base });
  }
  if (!out.length) throw new AttrError('models: give at least one model');
  return out;
}

export function parseControls(text) {
  const toks = String(text).trim().split(/[\s,]+/).filter(Boolean);
  for (const t of toks) if (!CONTROLS.includes(t)) throw new AttrError(`controls: unknown control "${t}" (use ${CONTROLS.join(', ')})`);
  return new Set(toks.includes('none') ? [] : toks);
}

/** A scenario in the solver units of `sys` -> the non-dimensional mechanism (mechanism.js). */
export function scenarioToMech(sys, obj) {
  const { mech } = normaliseMech(obj);
  const L = sys.solverLength, EI = sys.solverEI, F = EI / (L * L), M = EI / L;
  const pt = (p) => ({ segment: p.segment, at: [p.at[0] / L, p.at[1] / L] });
  return {
    base: { x: mech.base.x / L, y: mech.base.y / L, angle: mech.base.angle },
    segments: mech.segments.map((s) => (s.flexure
      ? { flexure: { length: s.flexure.length / L, ei: s.flexure.ei / EI } }
      : { rigid: { length: s.rigid.length / L, angle: s.rigid.angle } })),
    loads: mech.loads.map((l) => ({ ...pt(l), force: [l.force[0] / F, l.force[1] / F], moment: l.moment / M })),
    probes: mech.probes.map(pt),
    tendon: mech.tendon ? { tension: mech.tendon.tension / F, route: mech.tendon.route.map(pt) } : null,
  };
}

export const cssSize = (v, dflt) => {
  if (v == null || v === '') return dflt;
  return /^\d+(\.\d+)?$/.test(v.trim()) ? `${v.trim()}px` : v.trim();
};


/** A scenario's JSON text -> object; also text whose quotes a markdown pipeline escaped (&quot;). */
export function parseScenarioText(text) {
  try {
    return JSON.parse(text);
  } catch (e) {
    if (/&(quot|#34|#x22|amp|lt|gt|#39|apos);/i.test(text)) {
      const t = document.createElement('textarea');
      t.innerHTML = text;
      try { return JSON.parse(t.value); } catch { /* the first error is the one to report */ }
    }
    throw new AttrError(`scenario: not valid JSON (${e.message})`);
  }
}

/** "scenario: …" once: the mechanism checks name the field (segments[0]…) or the scenario itself. */
export const scenarioMessage = (m) => (/^scenario\b/.test(m) ? m : `scenario: ${m}`);
