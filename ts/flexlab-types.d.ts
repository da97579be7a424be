// Generated from the Rust types by ts-rs (tests/ts_types.rs): do not edit by hand.
// Regenerate: FLEXLAB_UPDATE_TYPES=1 cargo test --features ts --test ts_types

export type ModelName = "exact" | "scm" | "cc" | "prb" | "fem" | "prb3r";

export type Scenario = {
  /**
   * "exact" (default), "scm", "cc", "prb", "fem" or "prb3r" (see [`crate::models::registry`]).
   */
  model?: ModelName | null,
  /**
   * Model options.
   */
  options?: ModelOptions | null,
  /**
   * Pose of the clamped base in the world (default: origin, tangent along +x).
   */
  base?: PoseIn | null,
  /**
   * The segments, from the base outward.
   */
  segments: Array<Segment>,
  /**
   * Dead loads.
   */
  loads?: Array<Load>,
  /**
   * Compliance probes.
   */
  probes?: Array<Point>,
  /**
   * A frictionless tendon at constant tension.
   */
  tendon?: TendonIn | null,
  /**
   * Gravitational acceleration [gx, gy]: the flexures' own weight (their
   * `mass_per_length`, or `material.density` × section) as a distributed dead load, for
   * the discretised models (the exact model's flexures are massless).
   */
  gravity?: [number, number],
};

export type ModelOptions = {
  /**
   * Curvature modes of the smooth curvature model (1..=12, default 3).
   */
  modes?: number | null,
  /**
   * Elements per flexure of the many-element model (1..=256, default 16).
   */
  elements?: number | null,
};

export type PoseIn = {
  /**
   * x.
   */
  x?: number,
  /**
   * y.
   */
  y?: number,
  /**
   * Angle (rad).
   */
  angle?: number,
};

export type Segment = {
  "flexure": {
    /**
     * Length L > 0.
     */
    length: number,
    /**
     * Bending stiffness EI > 0 (give this, or `section` and `material`).
     */
    ei?: number,
    /**
     * Rectangular cross-section (with `material`, instead of `ei`).
     */
    section?: SectionIn,
    /**
     * Material (with `section`, instead of `ei`).
     */
    material?: MaterialIn,
    /**
     * Mass per unit length (mass/length, e.g. kg/m), for `modes` with the discretised
     * models; or give `material.density` with a `section` (μ = ρ w t).
     */
    mass_per_length?: number,
  }
} | {
  "rigid": {
    /**
     * Length ≥ 0.
     */
    length: number,
    /**
     * Fixed bend at the start (rad).
     */
    angle?: number,
  }
};

export type SectionIn = {
  /**
   * Width w, across the plane of bending.
   */
  width: number,
  /**
   * Thickness t, in the plane of bending (I = w t³/12, outer fibre at c = t/2).
   */
  thickness: number,
};

export type MaterialIn = {
  /**
   * Young's modulus E.
   */
  E: number,
  /**
   * Yield stress (for the safety factor); optional.
   */
  yield?: number,
  /**
   * Density; optional.
   */
  density?: number,
};

export type Load = {
  /**
   * Segment index; −1 is the fixed base.
   */
  segment: number,
  /**
   * (u, v) in the segment's end frame (default [0, 0]).
   */
  at?: [number, number],
  /**
   * World-fixed force (default [0, 0]).
   */
  force?: [number, number],
  /**
   * Moment (default 0).
   */
  moment?: number,
};

export type Point = {
  /**
   * Segment index; −1 is the fixed base.
   */
  segment: number,
  /**
   * (u, v) in the segment's end frame (default [0, 0]).
   */
  at?: [number, number],
};

export type TendonIn = {
  /**
   * Tension T ≥ 0 (force units).
   */
  tension: number,
  /**
   * Route points (at least two).
   */
  route: Array<Point>,
};

export type SolveResult = {
  /**
   * "converged" or "not_converged".
   */
  status: "converged" | "not_converged",
  /**
   * What happened, when worth saying.
   */
  message: string | null,
  /**
   * The model used.
   */
  model: ModelName,
  /**
   * Stable equilibrium.
   */
  stable: boolean,
  /**
   * Elastic energy.
   */
  energy: number,
  /**
   * Newton iterations.
   */
  iterations: number,
  /**
   * Every segment's start and end pose and shape.
   */
  segments: Array<SegmentResult>,
  /**
   * End pose of the last segment.
   */
  tip: Pose,
  /**
   * Bending moment in the flexure at its base.
   */
  base_moment: number,
  /**
   * 3×3 tip compliance d(x, y, angle)/d(fx, fy, m) of the flexure's tip (world axes).
   */
  tip_compliance: [[number, number, number], [number, number, number], [number, number, number]],
  /**
   * Probe results, in order.
   */
  probes: Array<ProbeResult>,
  /**
   * The tendon's path, length and tension, when there is one.
   */
  tendon: TendonResult | null,
  /**
   * Generalised coordinates for warm starts.
   */
  state: State,
};

export type SegmentResult = {
  /**
   * "flexure" or "rigid".
   */
  kind: "flexure" | "rigid",
  /**
   * Pose where the segment starts.
   */
  start: Pose,
  /**
   * Pose at its end.
   */
  end: Pose,
  /**
   * Sampled centre line.
   */
  shape: Shape,
  /**
   * The largest bending stress (flexures given by `section` and `material`; `null` for
   * rigid links and flexures given by `ei`, which have no c/I).
   */
  stress: StressResult | null,
  /**
   * Curvature, moment and stress along the flexure at the points of `shape` (`null` for
   * rigid links).
   */
  profile: ProfileResult | null,
};

export type Pose = {
  /**
   * x position (length units).
   */
  x: number,
  /**
   * y position (length units).
   */
  y: number,
  /**
   * Tangent angle (rad), counter-clockwise from +x.
   */
  angle: number,
};

export type Shape = {
  /**
   * x samples.
   */
  x: Array<number>,
  /**
   * y samples.
   */
  y: Array<number>,
};

export type StressResult = {
  /**
   * Largest |σ| (force/length², Pa in SI).
   */
  max: number,
  /**
   * Arc length from the base where it occurs (the first such point).
   */
  at: number,
  /**
   * Yield stress / max (`null` without a yield stress; `Infinity` at zero stress).
   */
  safety_factor: number | null,
};

export type ProfileResult = {
  /**
   * Arc length from the base.
   */
  s: Array<number>,
  /**
   * Curvature κ (counter-clockwise positive).
   */
  curvature: Array<number>,
  /**
   * Bending moment EI κ.
   */
  moment: Array<number>,
  /**
   * Outer-fibre stress |M| c / I (`null` for a flexure given by `ei`).
   */
  stress: Array<number> | null,
};

export type ProbeResult = {
  /**
   * World position.
   */
  position: [number, number],
  /**
   * 2×2 compliance d position / d force at the point (world axes).
   */
  compliance: [[number, number], [number, number]],
  /**
   * Its ellipse.
   */
  ellipse: Ellipse,
  /**
   * Unit directions (world axes) in which the point has no compliance: the inextensible
   * flexures' axial direction, or both axes where the whole compliance is held. A principal
   * compliance counts as none when it is below [`NO_COMPLIANCE`] of the larger one (or of
   * the flexures' largest L³/EI when that is larger): what is left there is a rounding
   * residue of either sign (a stiffness 1/c of ~1e30, meaningless), never a compliance.
   * Empty: compliant in every direction.
   */
  inextensible: Array<[number, number]>,
};

export type Ellipse = {
  /**
   * Largest eigenvalue (length/force).
   */
  major: number,
  /**
   * Smallest eigenvalue (length/force).
   */
  minor: number,
  /**
   * Angle of the major axis from +x (rad), in (−π/2, π/2].
   */
  angle: number,
};

export type TendonResult = {
  /**
   * Tension.
   */
  tension: number,
  /**
   * Path length.
   */
  length: number,
  /**
   * World route points in order.
   */
  path: Shape,
};

export type State = {
  /**
   * The model's generalised coordinates.
   */
  q: Array<number>,
};

export type MechanismScenario = {
  /**
   * "exact" (default) or any model of the registry.
   */
  model?: ModelName | null,
  /**
   * Model options.
   */
  options?: ModelOptions | null,
  /**
   * Rigid bodies, their rest poses in the world.
   */
  bodies?: Array<BodyIn>,
  /**
   * The flexures.
   */
  flexures: Array<FlexureIn>,
  /**
   * Dead loads.
   */
  loads?: Array<MechanismLoad>,
  /**
   * Displacement drives.
   */
  drives?: Array<DriveIn>,
  /**
   * Compliance probes (body points).
   */
  probes?: Array<BodyPoint>,
  /**
   * Gravity [gx, gy] (length / time²): each body's weight m·g as a dead load at its
   * centre of mass (flexures are massless).
   */
  gravity?: [number, number],
};

export type BodyIn = {
  /**
   * Rest pose in the world.
   */
  pose: PoseIn,
  /**
   * Mass (≥ 0, default 0).
   */
  mass?: number,
  /**
   * Rotary inertia about the centre of mass (mass × length², ≥ 0, default 0).
   */
  inertia?: number,
  /**
   * Centre of mass in the body frame (default [0, 0]).
   */
  com?: [number, number],
};

export type FlexureIn = {
  /**
   * Length L.
   */
  length: number,
  /**
   * Bending stiffness EI (give this, or `section` and `material`).
   */
  ei?: number,
  /**
   * Rectangular cross-section (with `material`, instead of `ei`; EI = E w t³/12).
   */
  section?: SectionIn,
  /**
   * Material (with `section`, instead of `ei`).
   */
  material?: MaterialIn,
  /**
   * Mass per unit length, for `modes` with the discretised models; or give
   * `material.density` with a `section` (μ = ρ w t).
   */
  mass_per_length?: number,
  /**
   * Where the base is clamped.
   */
  base: BaseIn,
  /**
   * The tip body; omitted: a free tip.
   */
  tip?: TipIn,
};

export type BaseIn = {
  /**
   * Body index; −1 the ground.
   */
  body: number,
  /**
   * Base point in the body frame (default [0, 0]).
   */
  at?: [number, number],
  /**
   * Tangent angle in the body frame (default 0).
   */
  angle?: number,
};

export type TipIn = {
  /**
   * Body index; −1 the ground.
   */
  body: number,
};

export type MechanismLoad = {
  /**
   * Body index (give this or `flexure`).
   */
  body?: number,
  /**
   * Flexure index of a free tip (give this or `body`).
   */
  flexure?: number,
  /**
   * Application point in the body frame (default [0, 0]; bodies only).
   */
  at?: [number, number],
  /**
   * World-fixed force (default [0, 0]).
   */
  force?: [number, number],
  /**
   * Moment (default 0).
   */
  moment?: number,
};

export type DriveIn = {
  /**
   * Body index.
   */
  body: number,
  /**
   * The driven point, body frame (default [0, 0]).
   */
  at?: [number, number],
  /**
   * Prescribed world x.
   */
  x?: number,
  /**
   * Prescribed world y.
   */
  y?: number,
  /**
   * Prescribed body angle (rad).
   */
  angle?: number,
};

export type BodyPoint = {
  /**
   * Body index.
   */
  body: number,
  /**
   * (u, v) in the body frame (default [0, 0]).
   */
  at?: [number, number],
};

export type MechanismResult = {
  /**
   * "converged" or "not_converged".
   */
  status: "converged" | "not_converged",
  /**
   * What happened, when worth saying.
   */
  message: string | null,
  /**
   * The model used.
   */
  model: ModelName,
  /**
   * Stable equilibrium.
   */
  stable: boolean,
  /**
   * Total strain energy.
   */
  energy: number,
  /**
   * Newton steps.
   */
  iterations: number,
  /**
   * The bodies.
   */
  bodies: Array<BodyResult>,
  /**
   * The flexures.
   */
  flexures: Array<MechanismFlexureResult>,
  /**
   * What each drive applies to its body (zero in the components it does not prescribe).
   */
  reactions: Array<Wrench>,
  /**
   * Probe compliances with the drives held.
   */
  probes: Array<ProbeResult>,
  /**
   * Warm-start state.
   */
  state: State,
};

export type BodyResult = {
  /**
   * World pose.
   */
  pose: Pose,
};

export type Wrench = {
  /**
   * Force, world axes.
   */
  force: [number, number],
  /**
   * Moment (counter-clockwise).
   */
  moment: number,
};

export type MechanismFlexureResult = {
  /**
   * Centre line in the world.
   */
  shape: Shape,
  /**
   * Bending moment at the base, EI κ(0).
   */
  base_moment: number,
  /**
   * The wrench on the flexure's tip (by its tip body, or the tip load).
   */
  tip_wrench: Wrench,
  /**
   * Stable with both ends held (welded) or as a cantilever (free tip).
   */
  stable: boolean,
  /**
   * The largest bending stress (flexures given by `section` and `material`, else `null`).
   */
  stress: StressResult | null,
  /**
   * Curvature, moment and stress along the flexure at the points of `shape` (`null` when
   * the solve produced no shape).
   */
  profile: ProfileResult | null,
};

export type MechanismPathResult = {
  /**
   * The model used.
   */
  model: ModelName,
  /**
   * "natural" continuation.
   */
  method: string,
  /**
   * The points from λ = 0.
   */
  points: Array<MechanismPathPoint>,
  /**
   * Why the path stopped short of `max`, if it did.
   */
  message: string | null,
};

export type MechanismPathPoint = {
  /**
   * Load factor λ.
   */
  lambda: number,
  /**
   * Body poses.
   */
  bodies: Array<Pose>,
  /**
   * Drive reactions.
   */
  reactions: Array<Wrench>,
  /**
   * Stable equilibrium.
   */
  stable: boolean,
  /**
   * Strain energy.
   */
  energy: number,
};

export type MaterialPreset = {
  /**
   * Short key ("steel301", "pla", …).
   */
  key: string,
  /**
   * Name as shown.
   */
  name: string,
  /**
   * Young's modulus (Pa).
   */
  E: number,
  /**
   * Yield stress (Pa); for printed polymers the tensile strength, a first estimate.
   */
  yield: number,
  /**
   * Density (kg/m³).
   */
  density: number,
  /**
   * Polymer: the linear-elastic model is only a first estimate for it.
   */
  polymer: boolean,
  /**
   * Where the numbers come from.
   */
  source: string,
};

export type ModesOptions = {
  /**
   * How many of the lowest modes (1…64, default 6).
   */
  count?: number,
};

export type ModesResult = {
  /**
   * "converged" when the equilibrium was found, else "not_converged".
   */
  status: string,
  /**
   * What is worth saying (unstable, fewer finite frequencies than asked, …).
   */
  message: string | null,
  /**
   * The equilibrium is stable.
   */
  stable: boolean,
  /**
   * The frequencies, ascending.
   */
  frequencies: Array<number>,
  /**
   * The modes, in the same order.
   */
  modes: Array<ModeResult>,
};

export type BucklingOptions = {
  /**
   * How many of the lowest critical loads (1…64, default 3).
   */
  count?: number,
};

export type BucklingMode = {
  /**
   * The critical load factor λ: the scenario's loads times λ buckle.
   */
  factor: number,
  /**
   * The buckling mode (`segments` as in `modes`, largest |δp| = 1).
   */
  shape: ModeShape,
};

export type BucklingResult = {
  /**
   * "converged" when the path from rest was followed to the last critical load asked for
   * or to the end of the scanned range, else "not_converged".
   */
  status: string,
  /**
   * What is worth saying (fewer critical loads than asked in the scanned range, …).
   */
  message: string | null,
  /**
   * The critical load factors, ascending.
   */
  factors: Array<number>,
  /**
   * The modes, in the same order.
   */
  modes: Array<BucklingMode>,
};

export type ModeResult = {
  /**
   * Frequency (cycles per unit time: Hz for SI).
   */
  frequency: number,
  /**
   * Its shape.
   */
  shape: ModeShape,
};

export type ModeShape = {
  /**
   * A mechanism's bodies' motion, scaled so the largest component (angles times the
   * longest flexure's length) is 1 (empty for a chain).
   */
  bodies: Array<BodyMotion>,
  /**
   * A chain's segments' motion: δx, δy at the points of the solution's
   * `segments[i].shape`, scaled so that the largest |δp| is 1 (empty for a mechanism).
   */
  segments: Array<Shape>,
  /**
   * A mechanism's flexures' motion (discretised models with flexure mass): δx, δy at the
   * points of the solution's `flexures[i].shape`, on the bodies' scale (empty otherwise).
   */
  flexures: Array<Shape>,
};

export type BodyMotion = {
  /**
   * δx of the body's origin.
   */
  x: number,
  /**
   * δy of the body's origin.
   */
  y: number,
  /**
   * δ angle (rad).
   */
  angle: number,
};

export type EquilibriaOptions = {
  /**
   * Keep shapes whose |θ(s)| stays below this (rad); default 2π.
   */
  max_angle?: number,
};

export type EquilibriaResult = {
  /**
   * The search is believed complete.
   */
  complete: boolean,
  /**
   * A note, or null.
   */
  message: string | null,
  /**
   * The shapes, by increasing base moment.
   */
  equilibria: Array<ShapeResult>,
};

export type ShapeResult = {
  /**
   * Stable.
   */
  stable: boolean,
  /**
   * Elastic energy.
   */
  energy: number,
  /**
   * Tip pose (world).
   */
  tip: Pose,
  /**
   * Bending moment at the base.
   */
  base_moment: number,
  /**
   * Largest |θ(s)| relative to the base tangent (rad).
   */
  max_angle: number,
  /**
   * Centre line (world).
   */
  shape: Shape,
};

export type PathOptions = {
  /**
   * Largest load factor λ (the scenario's loads and tension times λ); default 1.
   */
  max?: number,
  /**
   * Points per branch, about; default 60.
   */
  steps?: number,
};

export type PathResult = {
  /**
   * Model used.
   */
  model: ModelName,
  /**
   * "arclength" (exact, one flexure: folds passed, bifurcations switched) or "natural"
   * (a warm-started solve at each λ, following the stable solution).
   */
  method: "arclength" | "natural",
  /**
   * Branches.
   */
  branches: Array<BranchResult>,
  /**
   * Bifurcation points.
   */
  bifurcations: Array<PointResult>,
  /**
   * Fold points.
   */
  folds: Array<PointResult>,
  /**
   * Where and why a natural path stopped early, when it did.
   */
  message: string | null,
};

export type BranchResult = {
  /**
   * "primary" or "secondary".
   */
  kind: "primary" | "secondary",
  /**
   * Points.
   */
  points: Array<PointResult>,
};

export type PointResult = {
  /**
   * Load factor.
   */
  lambda: number,
  /**
   * Tip x.
   */
  x: number,
  /**
   * Tip y.
   */
  y: number,
  /**
   * Tip angle.
   */
  angle: number,
  /**
   * Stable.
   */
  stable: boolean,
};

export type RigParams = {
  /**
   * Flexure length (m).
   */
  flexure_length: number,
  /**
   * Flexure bending stiffness E I (N m²): 193 GPa × 1.6e-13 m⁴.
   */
  flexure_ei: number,
  /**
   * Rigid body lengths l_r (m).
   */
  body_length: [number, number],
  /**
   * Flexure clamp lengths l_p (m).
   */
  clamp: [number, number],
  /**
   * Masses (kg).
   */
  mass: [number, number],
  /**
   * Centre of mass along the centreline from the flexure tip, x_a (m).
   */
  com_along: [number, number],
  /**
   * Centre of mass below the centreline, y_a (m).
   */
  com_below: [number, number],
  /**
   * Moments of inertia about the centres of mass (kg m²).
   */
  inertia: [number, number],
  /**
   * Actuator rod offsets κ (m).
   */
  rod_offset: [number, number],
  /**
   * Link lengths l_1 (m).
   */
  link: [number, number],
  /**
   * Linkage l_2 (m).
   */
  l2: [number, number],
  /**
   * Linkage l_v (m).
   */
  lv: [number, number],
  /**
   * Gravity (m/s²).
   */
  gravity: number,
};

export type RigState = {
  /**
   * Rod extensions l_01, l_02 (m).
   */
  rods: [number, number],
  /**
   * Actuator forces F_A1, F_A2 (N), along the rods, positive pushing.
   */
  forces: [number, number],
  /**
   * End point (m).
   */
  end: [number, number],
  /**
   * Flexure tip poses in their base frames (m, rad), as in the paper's (x_f, y_f, θ_f).
   */
  flexure_tips: [[number, number, number], [number, number, number]],
  /**
   * World poses of flexure 1 tip, flexure 2 base, flexure 2 tip, end.
   */
  frames: [[number, number, number], [number, number, number], [number, number, number], [number, number, number]],
  /**
   * Both flexures stable as cantilevers under their tip wrenches.
   */
  stable: boolean,
  /**
   * Elastic energy (J).
   */
  energy: number,
  /**
   * The solver's unknowns, for warm starts.
   */
  unknowns: Array<number>,
};

export type TrackOptions = {
  /**
   * Demanded end-point trajectory.
   */
  trajectory: Trajectory,
  /**
   * Time step (s); default 0.01.
   */
  dt?: number,
  /**
   * Time scheme of the simulation; default BDF2 (the paper's).
   */
  scheme?: Scheme,
  /**
   * Feedforward model.
   */
  feedforward: Feedforward,
  /**
   * Simulation of the driven system; default dynamic.
   */
  simulation?: Simulation,
};

export type Trajectory = {
  "kind": "circle",
  /**
   * Centre (m).
   */
  centre: [number, number],
  /**
   * Radius (m).
   */
  radius: number,
  /**
   * Period (s).
   */
  period: number,
} | {
  "kind": "line",
  /**
   * x (m).
   */
  x: number,
  /**
   * Amplitude (m).
   */
  amplitude: number,
  /**
   * Period (s).
   */
  period: number,
};

export type Scheme = "bdf2" | "trapezoidal";

export type Feedforward = "flexure" | "flexure_dynamic" | "hinge";

export type Simulation = "dynamic" | "static";

export type Tracking = {
  /**
   * Times.
   */
  t: Array<number>,
  /**
   * Demanded end point.
   */
  demand: Array<[number, number]>,
  /**
   * Feedforward rod extensions.
   */
  rods: Array<[number, number]>,
  /**
   * Simulated end point.
   */
  end: Array<[number, number]>,
  /**
   * Tracking error (Δx, Δy) = simulated − demanded.
   */
  error: Array<[number, number]>,
  /**
   * Actuator forces in the simulation.
   */
  forces: Array<[number, number]>,
  /**
   * Largest |Δx|, |Δy|.
   */
  max_error: [number, number],
  /**
   * RMS of Δx, Δy.
   */
  rms_error: [number, number],
  /**
   * Why the run stopped early, if it did.
   */
  message: string | null,
};

export type LinkageParams = {
  /**
   * Flexure length (m).
   */
  flexure_length: number,
  /**
   * Flexure E I (N m²).
   */
  flexure_ei: number,
  /**
   * Flexure clamp length l_p (m).
   */
  clamp: number,
  /**
   * Link length l₁ (m).
   */
  link: number,
  /**
   * l₂ (m).
   */
  l2: number,
  /**
   * l_v (m).
   */
  lv: number,
  /**
   * Rod offset κ (m).
   */
  rod_offset: number,
};

export type LinkageState = {
  /**
   * Rod extension l₀ (m).
   */
  extension: number,
  /**
   * Actuator force F_A (N), pushing positive.
   */
  force: number,
  /**
   * Flexure tip angle θ_f (rad).
   */
  tip_angle: number,
  /**
   * Link angle φ (rad).
   */
  link_angle: number,
};
