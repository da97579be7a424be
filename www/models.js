// The five models the page solves, in drawing order (the exact elastica is the reference).
export const MODELS = [
  { id: 'exact', label: 'Exact elastica', short: 'Exact', title: 'Exact elastica (shooting), the reference' },
  { id: 'scm', label: 'SCM-3', short: 'SCM-3', options: { modes: 3 }, title: 'Smooth curvature model, 3 curvature modes per flexure (paper 001)' },
  { id: 'cc', label: 'Constant curvature', short: 'CC', title: 'Constant curvature: one mode per flexure' },
  { id: 'prb', label: 'PRB', short: 'PRB', title: 'Howell pseudo-rigid-body model, γ = 0.85, K_Θ = 2.65: one pivot per flexure' },
  { id: 'fem', label: 'FEM-16', short: 'FEM-16', options: { elements: 16 }, title: '16 rigid elements with rotational springs per flexure' },
];
export const modelById = (id) => MODELS.find((m) => m.id === id);
