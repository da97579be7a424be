// Load presets, non-dimensional (forces in EI/L², moments in EI/L).

export const PRESETS = [
  {
    id: 'rect-elastica',
    label: 'Rectangular elastica',
    title:
      "Bernoulli's rectangular elastica: compressive axial tip force fx = −3.43759291 EI/L², " +
      'fy = 0, m = 0; the tip bends to 90°. The straight state is unstable; the solver steps off it toward +y.',
    load: { fx: -3.43759291, fy: 0, m: 0 },
  },
  {
    id: 'pure-moment',
    label: 'Pure moment, 90°',
    title: 'Pure tip moment m = π/2 · EI/L: the flexure bends into a quarter circle, tip at 90°.',
    load: { fx: 0, fy: 0, m: Math.PI / 2 },
  },
  {
    id: 'vertical-load',
    label: 'Vertical tip load',
    title: 'Transverse tip force fy = 2 EI/L² (α = 2), no moment.',
    load: { fx: 0, fy: 2, m: 0 },
  },
  {
    id: 'unloaded',
    label: 'Unloaded',
    title: 'No load: the straight flexure.',
    load: { fx: 0, fy: 0, m: 0 },
  },
];

export const DEFAULT_PRESET = 'vertical-load';
