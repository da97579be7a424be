//! Every integration test that runs under wasm32, in one test binary: `scripts/test-wasm.sh`
//! runs this one (one link and one wasm-bindgen pass instead of one per file). Natively it is
//! empty: there each file is its own test binary.

#![cfg(target_arch = "wasm32")]

#[path = "analysis.rs"]
mod analysis;
#[path = "bvp.rs"]
mod bvp;
#[path = "chain.rs"]
mod chain;
#[path = "chain_modes.rs"]
mod chain_modes;
#[path = "closed_form_vs_integrated.rs"]
mod closed_form_vs_integrated;
#[path = "determinism.rs"]
mod determinism;
#[path = "exact_chain_loads.rs"]
mod exact_chain_loads;
#[path = "graph.rs"]
mod graph;
#[path = "linkage.rs"]
mod linkage;
#[path = "models.rs"]
mod models;
#[path = "models_vs_known_solutions.rs"]
mod models_vs_known_solutions;
#[path = "modes.rs"]
mod modes;
#[path = "prb3r.rs"]
mod prb3r;
#[path = "rig.rs"]
mod rig;
#[path = "rig_straight.rs"]
mod rig_straight;
#[path = "scenario.rs"]
mod scenario;
#[path = "shapes.rs"]
mod shapes;
#[path = "stress.rs"]
mod stress;
#[path = "strict_input.rs"]
mod strict_input;
#[path = "tendon.rs"]
mod tendon;
#[path = "wasm_api.rs"]
mod wasm_api;
#[path = "wasm_strict.rs"]
mod wasm_strict;
