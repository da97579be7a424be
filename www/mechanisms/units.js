// @ts-check
// mechanisms.html: the display units, from the main page's unit systems (../units.js: the
// non-dimensional EI = L = 1, or the steel flexure of paper 002, L = 30 mm). The page keeps
// every number non-dimensional (lengths in L, forces in EI/L², moments and energy in EI/L);
// only what is shown is converted. No DOM.
import { SYSTEMS } from '../units.js';
import { fmt } from './scenario.js';

/** @param {string} id  'nondim' | 'steel' */
export function displayUnits(id) {
  const s = SYSTEMS[/** @type {keyof typeof SYSTEMS} */ (id)] ?? SYSTEMS.nondim;
  const k = {
    length: s.length.factor, force: s.force.factor, moment: s.moment.factor,
    stiffness: s.force.factor / s.length.factor, stress: s.stress.factor, modulus: s.modulus.factor,
  };
  const u = {
    length: s.length.unit, force: s.force.unit, moment: s.moment.unit,
    stiffness: s.id === 'nondim' ? 'EI/L³' : `${s.force.unit}/${s.length.unit}`,
    rotational: s.id === 'nondim' ? 'EI/L' : `${s.moment.unit}/rad`,
    stress: s.stress.unit, modulus: s.modulus.unit,
  };
  /** value (non-dimensional) of quantity q -> "1.234 unit" */
  const show = (/** @type {'length' | 'force' | 'moment' | 'stiffness' | 'stress' | 'modulus'} */ q, /** @type {number} */ v, digits = 4) => `${fmt(v * k[q], digits)} ${u[q]}`;
  return { id: s.id, name: s.name, description: s.description, k, u, show };
}

/** @typedef {ReturnType<typeof displayUnits>} DisplayUnits */
