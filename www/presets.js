// @ts-check
// Presets, non-dimensional (lengths in L, forces in EI/L², moments in EI/L, EI of the
// reference flexure). Two families:
//  - single flexure: load cases of the unit flexure (tip load, tip probe), fixed 1.2 L window;
//  - mechanisms: flexure-jointed fingers with a tendon, each with its own view settings.
import { singleFlexure, defaultRoute } from './mechanism.js';

/** The fixed window of the single-flexure view (in L). */
export const SINGLE_WORLD = { x0: -1.2, x1: 1.3, y0: -1.2, y1: 1.2 };

const SINGLE_VIEW = { world: SINGLE_WORLD, forceScale: 0.2, ellipseScale: 1, tensionMax: 5 };

function single(id, label, title, load) {
  return { id, family: 'single', label, title, load, mech: () => singleFlexure(load), view: SINGLE_VIEW };
}

const flex = (length = 1, ei = 1) => ({ flexure: { length, ei } });
const rigid = (length, angle = 0) => ({ rigid: { length, angle } });

/** Two-link finger: flexure 1 / phalanx 3 / flexure 1 / phalanx 2.5, pads at mid-phalanx, v = 0.3. */
function twoLink(tension, padForces) {
  const segments = [flex(), rigid(3), flex(), rigid(2.5)];
  const probes = [{ segment: 1, at: [-1.5, 0.3] }, { segment: 3, at: [-1.25, 0.3] }];
  return {
    base: { x: 0, y: 0, angle: 0 },
    segments,
    loads: probes.map((p, i) => ({ ...p, at: [...p.at], force: padForces[i], moment: 0 })),
    probes,
    tendon: { tension, route: defaultRoute(segments) },
  };
}

function threeLink(tension, padForces) {
  const segments = [flex(), rigid(3), flex(), rigid(2.5), flex(), rigid(2)];
  const probes = [{ segment: 1, at: [-1.5, 0.3] }, { segment: 3, at: [-1.25, 0.3] }, { segment: 5, at: [-1, 0.3] }];
  return {
    base: { x: 0, y: 0, angle: 0 },
    segments,
    loads: probes.map((p, i) => ({ ...p, at: [...p.at], force: padForces[i], moment: 0 })),
    probes,
    tendon: { tension, route: defaultRoute(segments) },
  };
}

export const PRESETS = [
  single(
    'rect-elastica',
    'Rectangular elastica',
    "Bernoulli's rectangular elastica: compressive axial tip force fx = −3.43759291 EI/L², " +
      'fy = 0, m = 0; the tip bends to 90°. The straight state is unstable; the solver steps off it toward +y.',
    { fx: -3.43759291, fy: 0, m: 0 },
  ),
  single('pure-moment', 'Pure moment, 90°', 'Pure tip moment m = π/2 · EI/L: the flexure bends into a quarter circle, tip at 90°.', {
    fx: 0,
    fy: 0,
    m: Math.PI / 2,
  }),
  single('vertical-load', 'Vertical tip load', 'Transverse tip force fy = 2 EI/L² (α = 2), no moment.', { fx: 0, fy: 2, m: 0 }),
  single('unloaded', 'Unloaded', 'No load: the straight flexure.', { fx: 0, fy: 0, m: 0 }),
  {
    id: 'finger-closing',
    family: 'finger',
    label: 'Finger, tendon pulled',
    title:
      'Two-link finger (flexure 1 L, phalanx 3 L, flexure 1 L, phalanx 2.5 L; EI = 1) closing under a tendon ' +
      'tension of 2.5 EI/L² routed 0.3 L above the centre line; small pad loads (0, −0.05) EI/L². (The README\'s ' +
      'Table-1 check is another load: tension 1.5, the distal pad load only.)',
    mech: () => twoLink(2.5, [[0, -0.05], [0, -0.05]]),
    view: { world: { x0: -2.4, x1: 8.6, y0: -3.6, y1: 6.96 }, forceScale: 20, ellipseScale: 0.03, tensionMax: 10 },
  },
  {
    id: 'finger-slack',
    family: 'finger',
    label: 'Finger, tendon slack',
    title:
      'The same two-link finger with a slack tendon (tension 0) hanging under pad loads (0, −0.1) at the middle ' +
      'pad and (0, −0.2) EI/L² at the distal pad.',
    mech: () => twoLink(0, [[0, -0.1], [0, -0.2]]),
    view: { world: { x0: -1.6, x1: 8.6, y0: -7.3, y1: 2.5 }, forceScale: 10, ellipseScale: 0.1, tensionMax: 4 },
  },
  {
    id: 'finger-three',
    family: 'finger',
    label: 'Three-link finger',
    title:
      'Three-link finger (flexure 1 / phalanx 3 / flexure 1 / phalanx 2.5 / flexure 1 / phalanx 2; EI = 1), ' +
      'tendon through all phalanges at tension 2 EI/L², pad loads (0, −0.03) EI/L² at the three pads.',
    mech: () => threeLink(2, [[0, -0.03], [0, -0.03], [0, -0.03]]),
    view: { world: { x0: -2.6, x1: 10.4, y0: -3.0, y1: 9.48 }, forceScale: 25, ellipseScale: 0.01, tensionMax: 3 },
  },
];

export const DEFAULT_PRESET = 'vertical-load';
export const presetById = (id) => PRESETS.find((p) => p.id === id);
