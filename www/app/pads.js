// @ts-check
// Load pads: the points a load can be put on (loads and probes), their names and loads.
import { show } from '../units.js';
import { mech, state, ui } from './state.js';
import * as M from '../mechanism.js';

// ---------------------------------------------------------------- pads (load handles)

export const isTip = (mm, p) => p.segment === mm.segments.length - 1 && p.at[0] === 0 && p.at[1] === 0;

/** @param {any} mm @param {any} pad @param {number} i @returns {string} */
export function padName(mm, pad, i) {
  if (isTip(mm, pad.point) && mm.probes.length <= 1 && mm.loads.length <= 1) return 'Tip';
  if (pad.probe != null) return `Pad ${pad.probe + 1}`;
  return `Load ${pad.load + 1}`;
}

/** @param {any} mm @param {{ segment: number, at: number[] }} p @returns {string} */
export function pointText(mm, p) {
  const s = state.sys;
  const where = p.segment < 0 ? 'base' : `segment ${p.segment}`;
  return `${where} at (${show(s, 'length', p.at[0], 3)}, ${show(s, 'length', p.at[1], 3)}) ${s.length.unit}`;
}

/** The load of pad i in mech (created, zero, if the pad has none yet). */
export function padLoad(mm, i, create) {
  const pad = M.padList(mm)[i];
  if (!pad) return null;
  if (pad.load != null) return mm.loads[pad.load];
  if (!create) return null;
  const l = { segment: pad.point.segment, at: [...pad.point.at], force: [0, 0], moment: 0 };
  mm.loads.push(l);
  return l;
}

export function selectedLoadValues() {
  const l = padLoad(mech(), ui().selected, false);
  return { fx: l ? l.force[0] : 0, fy: l ? l.force[1] : 0, m: l ? l.moment : 0 };
}

/** @param {{ fx?: number, fy?: number, m?: number }} partial */
export function setSelectedLoad(partial) {
  const l = padLoad(mech(), ui().selected, true);
  if (!l) return;
  if ('fx' in partial) l.force[0] = partial.fx;
  if ('fy' in partial) l.force[1] = partial.fy;
  if ('m' in partial) l.moment = partial.m;
}

