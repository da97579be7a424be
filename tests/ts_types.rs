//! The TypeScript declarations of the JS API types, generated from the Rust types with ts-rs
//! (`--features ts`), and checked against the committed `ts/flexlab-types.d.ts` so that it
//! can never go stale. `src/bindings/mod.rs` includes that file in the wasm package's `.d.ts`.
//!
//!   cargo test --features ts --test ts_types                         check
//!   FLEXLAB_UPDATE_TYPES=1 cargo test --features ts --test ts_types  regenerate
#![cfg(feature = "ts")]

use std::path::PathBuf;

use ts_rs::{Config, TS};

use flexlab::analysis::mechanism::{MechanismPathPoint, MechanismPathResult};
use flexlab::analysis::{
    BranchResult, EquilibriaOptions, EquilibriaResult, PathOptions, PathResult, PointResult,
    ShapeResult,
};
use flexlab::flexure::ellipse::Ellipse;
use flexlab::math::pose::Pose;
use flexlab::rig::linkage::{LinkageParams, LinkageState};
use flexlab::rig::{
    Feedforward, RigParams, RigState, Scheme, Simulation, TrackOptions, Tracking, Trajectory,
};
use flexlab::scenario::buckling::{BucklingMode, BucklingOptions, BucklingResult};
use flexlab::scenario::materials::MaterialPreset;
use flexlab::scenario::mechanism::{
    BaseIn, BodyIn, BodyPoint, BodyResult, DriveIn, FlexureIn, MechanismFlexureResult,
    MechanismLoad, MechanismResult, MechanismScenario, TipIn, Wrench,
};
use flexlab::scenario::modes::{BodyMotion, ModeResult, ModeShape, ModesOptions, ModesResult};
use flexlab::scenario::{
    Load, MaterialIn, ModelName, ModelOptions, Point, PoseIn, ProbeResult, ProfileResult, Scenario,
    SectionIn, Segment, SegmentResult, Shape, SolveResult, State, StressResult, TendonIn,
    TendonResult,
};

fn decl<T: TS>(cfg: &Config) -> String {
    let d = layout(&T::decl(cfg));
    // ts-rs puts the doc comment first: export the declaration itself
    match d.find("type ") {
        Some(i) if d[..i].trim_end().is_empty() || d[..i].trim_end().ends_with("*/") => {
            format!("{}export {}", &d[..i], &d[i..])
        }
        _ => panic!("unexpected declaration from ts-rs: {d}"),
    }
}

/// ts-rs writes `{ a: A, b: B, }` bodies on few lines; give every field its own line and
/// indent by brace depth (tools that re-indent, e.g. wasm-bindgen's `.d.ts`, then agree).
fn layout(decl: &str) -> String {
    let mut lines: Vec<String> = Vec::new();
    let mut cur = String::new();
    let mut depth = 0usize;
    let indent = |d: usize| "  ".repeat(d);
    let flush = |cur: &mut String, lines: &mut Vec<String>| {
        let t = cur.trim_end().to_string();
        if !t.trim().is_empty() {
            lines.push(t);
        }
        cur.clear();
    };
    for raw in decl.lines() {
        let line = raw.trim();
        if line.starts_with("/**") || line.starts_with('*') {
            flush(&mut cur, &mut lines);
            let pad = if line.starts_with('*') { " " } else { "" };
            lines.push(format!("{}{pad}{line}", indent(depth)));
            continue;
        }
        let mut nest = 0usize; // [ ] < > ( ) inside a type
        let mut in_str = false;
        for c in line.chars() {
            if cur.is_empty() {
                if c == ' ' {
                    continue;
                }
                cur.push_str(&indent(depth));
            }
            if in_str {
                cur.push(c);
                in_str = c != '"';
                continue;
            }
            match c {
                '"' => {
                    in_str = true;
                    cur.push(c);
                }
                '[' | '<' | '(' => {
                    nest += 1;
                    cur.push(c);
                }
                ']' | '>' | ')' => {
                    nest = nest.saturating_sub(1);
                    cur.push(c);
                }
                '{' => {
                    cur.push('{');
                    flush(&mut cur, &mut lines);
                    depth += 1;
                }
                '}' => {
                    flush(&mut cur, &mut lines);
                    depth = depth.saturating_sub(1);
                    cur.push_str(&indent(depth));
                    cur.push('}');
                }
                ',' if nest == 0 => {
                    cur.push(',');
                    flush(&mut cur, &mut lines);
                }
                _ => cur.push(c),
            }
        }
        flush(&mut cur, &mut lines);
    }
    // `}` followed by `;`, `|` or `}` on the next line: keep them together
    let mut out: Vec<String> = Vec::new();
    for l in lines {
        let t = l.trim_start();
        let glue = t.starts_with(';') || t.starts_with('|');
        match out.last_mut() {
            Some(prev) if glue && prev.trim_end().ends_with('}') => {
                prev.push(' ');
                prev.push_str(t);
            }
            _ => out.push(l),
        }
    }
    out.join("\n")
}

/// Every declaration, in a fixed order (inputs first, then results).
fn generate() -> String {
    // i64 (segment indices) are plain numbers in JS, not bigint
    let cfg = Config::new().with_large_int("number");
    let decls = [
        // solve: input
        decl::<ModelName>(&cfg),
        decl::<Scenario>(&cfg),
        decl::<ModelOptions>(&cfg),
        decl::<PoseIn>(&cfg),
        decl::<Segment>(&cfg),
        decl::<SectionIn>(&cfg),
        decl::<MaterialIn>(&cfg),
        decl::<Load>(&cfg),
        decl::<Point>(&cfg),
        decl::<TendonIn>(&cfg),
        // solve: result
        decl::<SolveResult>(&cfg),
        decl::<SegmentResult>(&cfg),
        decl::<Pose>(&cfg),
        decl::<Shape>(&cfg),
        decl::<StressResult>(&cfg),
        decl::<ProfileResult>(&cfg),
        decl::<ProbeResult>(&cfg),
        decl::<Ellipse>(&cfg),
        decl::<TendonResult>(&cfg),
        decl::<State>(&cfg),
        // solve: mechanisms
        decl::<MechanismScenario>(&cfg),
        decl::<BodyIn>(&cfg),
        decl::<FlexureIn>(&cfg),
        decl::<BaseIn>(&cfg),
        decl::<TipIn>(&cfg),
        decl::<MechanismLoad>(&cfg),
        decl::<DriveIn>(&cfg),
        decl::<BodyPoint>(&cfg),
        decl::<MechanismResult>(&cfg),
        decl::<BodyResult>(&cfg),
        decl::<Wrench>(&cfg),
        decl::<MechanismFlexureResult>(&cfg),
        decl::<MechanismPathResult>(&cfg),
        decl::<MechanismPathPoint>(&cfg),
        // modes
        decl::<MaterialPreset>(&cfg),
        decl::<ModesOptions>(&cfg),
        decl::<ModesResult>(&cfg),
        decl::<BucklingOptions>(&cfg),
        decl::<BucklingMode>(&cfg),
        decl::<BucklingResult>(&cfg),
        decl::<ModeResult>(&cfg),
        decl::<ModeShape>(&cfg),
        decl::<BodyMotion>(&cfg),
        // equilibria, loadPath
        decl::<EquilibriaOptions>(&cfg),
        decl::<EquilibriaResult>(&cfg),
        decl::<ShapeResult>(&cfg),
        decl::<PathOptions>(&cfg),
        decl::<PathResult>(&cfg),
        decl::<BranchResult>(&cfg),
        decl::<PointResult>(&cfg),
        // the rig (paper 002) and its linkage
        decl::<RigParams>(&cfg),
        decl::<RigState>(&cfg),
        decl::<TrackOptions>(&cfg),
        decl::<Trajectory>(&cfg),
        decl::<Scheme>(&cfg),
        decl::<Feedforward>(&cfg),
        decl::<Simulation>(&cfg),
        decl::<Tracking>(&cfg),
        decl::<LinkageParams>(&cfg),
        decl::<LinkageState>(&cfg),
    ];
    let mut out = String::from(
        "// Generated from the Rust types by ts-rs (tests/ts_types.rs): do not edit by hand.\n\
         // Regenerate: FLEXLAB_UPDATE_TYPES=1 cargo test --features ts --test ts_types\n",
    );
    for d in decls {
        out.push('\n');
        out.push_str(d.trim_end());
        out.push('\n');
    }
    out
}

fn path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("ts/flexlab-types.d.ts")
}

#[test]
fn committed_typescript_declarations_are_up_to_date() {
    let fresh = generate();
    let p = path();
    // Regenerating (never under CI, where it would turn the check into a pass): written,
    // then compared as written.
    if std::env::var_os("FLEXLAB_UPDATE_TYPES").is_some() {
        assert!(
            std::env::var_os("CI").is_none(),
            "FLEXLAB_UPDATE_TYPES is set under CI: the declarations are regenerated by hand only"
        );
        std::fs::write(&p, &fresh).unwrap();
    }
    let committed = std::fs::read_to_string(&p).unwrap_or_default();
    assert!(
        committed == fresh,
        "{} is stale (or missing): regenerate it with\n  FLEXLAB_UPDATE_TYPES=1 cargo test --features ts --test ts_types",
        p.display()
    );
}

#[test]
fn declarations_describe_what_serde_accepts() {
    let t = generate();
    // optional inputs (serde defaults) are optional in TypeScript
    for needle in [
        "model?: ModelName | null",
        "loads?: Array<Load>",
        "probes?: Array<Point>",
        "at?: [number, number]",
        "moment?: number",
        "angle?: number",
        "segment: number",
        "\"flexure\": {\n",
        "\"kind\": \"circle\",",
        "} | {",
        "status: \"converged\" | \"not_converged\"",
        "message: string | null",
        "export type Trajectory = {",
    ] {
        assert!(t.contains(needle), "expected {needle:?} in\n{t}");
    }
}

/// The TypeScript union of model names is the registry's list, in its order.
#[test]
fn model_name_union_is_the_registry() {
    let cfg = Config::new();
    let d = ModelName::decl(&cfg);
    let union = d
        .split('=')
        .nth(1)
        .expect("a type alias")
        .trim()
        .trim_end_matches(';');
    let names: Vec<String> = union
        .split('|')
        .map(|n| n.trim().trim_matches('"').to_string())
        .collect();
    assert_eq!(names, flexlab::models::registry::NAMES, "{d}");
}
