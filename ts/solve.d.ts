/**
 * Solve a serial chain of flexures and rigid links (`segments`): see the README, "JS API".
 * `previous`, optional, is an earlier result of the same scenario shape, used as a warm start.
 */
export function solve(scenario: Scenario, previous?: { model?: string | null; state?: State | null } | null): SolveResult;
/**
 * Solve a mechanism: rigid bodies joined by flexures (`flexures`, `bodies`), with dead loads,
 * displacement drives and probes: see the README, "Mechanisms". `previous` warm-starts (its
 * state carries over to other drives on the same bodies and flexures); with `warm_only` the
 * solve is a step of a sweep: Newton from that state alone, `not_converged` if it fails (no
 * continuation from rest). An unstable result is left for a stable one along its body motion
 * of negative stiffness where Newton finds one (the message says so).
 */
export function solve(scenario: MechanismScenario, previous?: { model?: string | null; state?: State | null; warm_only?: boolean | null } | null): MechanismResult;
/**
 * The loads (and tension) times λ ∈ [0, max] of a serial chain: see the README, "More exports".
 */
export function loadPath(scenario: Scenario, options?: PathOptions | null): PathResult;
/**
 * A mechanism's path: loads times λ and drives moved λ of the way from rest, λ ∈ [0, max],
 * natural continuation (through the folds of the force path under displacement drives).
 */
export function loadPath(scenario: MechanismScenario, options?: PathOptions | null): MechanismPathResult;
