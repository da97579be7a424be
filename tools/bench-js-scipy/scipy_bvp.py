#!/usr/bin/env python3
"""SciPy's solve_bvp on the elastica cases of tools/bench-js-scipy/elastica-cases.json, the same BVP Flexlab
solves (non-dimensional, L = EI = 1):

    theta' = kappa, kappa' = fx sin(theta) - fy cos(theta), x' = cos(theta), y' = sin(theta),
    theta(0) = x(0) = y(0) = 0, kappa(1) = m.

For each case: a reference tip pose from the first integral kappa^2 = m^2 + 2 (fx (cos t1 -
cos t) + fy (sin t1 - sin t)) by mpmath quadrature at 30 digits (independent of both solvers),
then the largest solve_bvp tol whose tip error max(|dx|, |dy|, |dtheta|) is <= target_error
(matched accuracy), timed cold (from a straight beam on 11 nodes; a bent one, theta = 2s - s^2,
for the axial case, where the straight beam is itself an unstable solution, and wherever the
straight guess leads solve_bvp to another equilibrium) and warm (from the
solution at warm_factor x the load). Analytic Jacobians are passed (SciPy's fastest path).
Median of time.perf_counter over repeats. Prints JSON (stdout, or --json FILE).

Cases marked work_precision are also solved at every tol in 1e-3 ... 1e-12 (time, tip, error)
for the work-precision figure. Each reference is checked by solving again at 45 digits
(reference_check: the largest difference). The sweep caps the mesh at WP_MAX_NODES.

Run by `make bench` through tools/bench-js-scipy/scipy.sh (which makes the venv). Environment:
BENCH_SECONDS (time budget per timing, default 0.5).
"""

import argparse
import json
import os
import platform
import statistics
import sys
import time

import numpy as np
import scipy
from scipy.integrate import solve_bvp

try:
    import mpmath as mp
except ImportError:  # the table then measures errors against Flexlab's exact solution
    mp = None

HERE = os.path.dirname(os.path.abspath(__file__))
TOLS = [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10]


def problem(fx, fy, m):
    def fun(s, y):
        sn, cs = np.sin(y[0]), np.cos(y[0])
        return np.vstack((y[1], fx * sn - fy * cs, cs, sn))

    def fun_jac(s, y):
        sn, cs = np.sin(y[0]), np.cos(y[0])
        j = np.zeros((4, 4, s.size))
        j[0, 1] = 1.0
        j[1, 0] = fx * cs + fy * sn
        j[2, 0] = -sn
        j[3, 0] = cs
        return j

    def bc(ya, yb):
        return np.array([ya[0], ya[2], ya[3], yb[1] - m])

    dya = np.zeros((4, 4))
    dya[0, 0] = dya[1, 2] = dya[2, 3] = 1.0
    dyb = np.zeros((4, 4))
    dyb[3, 1] = 1.0

    def bc_jac(ya, yb):
        return dya, dyb

    return fun, fun_jac, bc, bc_jac


def cold_guess(bent):
    """Straight beam on 11 nodes (theta = kappa = 0, x = s); bent: theta = 2s - s^2 (1 rad tip)."""
    s = np.linspace(0.0, 1.0, 11)
    if not bent:
        return s, np.vstack((0 * s, 0 * s, s, 0 * s))
    th = 2 * s - s * s
    # x, y by the trapezoidal rule, as Flexlab's shape_guess
    c, sn = np.cos(th), np.sin(th)
    h = np.diff(s)
    x = np.concatenate(([0.0], np.cumsum(0.5 * h * (c[1:] + c[:-1]))))
    y = np.concatenate(([0.0], np.cumsum(0.5 * h * (sn[1:] + sn[:-1]))))
    return s, np.vstack((th, 2 - 2 * s, x, y))


WP_MAX_NODES = 10000  # the work-precision sweep's mesh cap (Flexlab's collocation: the same)


def solve(case, scale, tol, guess, max_nodes=200000):
    fx, fy, m = (scale * case[k] for k in ("fx", "fy", "m"))
    fun, fun_jac, bc, bc_jac = problem(fx, fy, m)
    s, y = guess
    return solve_bvp(fun, bc, s, y, fun_jac=fun_jac, bc_jac=bc_jac, tol=tol, bc_tol=1e-12, max_nodes=max_nodes)


def tip(res):
    return {"x": float(res.y[2, -1]), "y": float(res.y[3, -1]), "angle": float(res.y[0, -1])}


def error(t, ref):
    if ref is None:
        return None
    return max(abs(t[k] - ref[k]) for k in ("x", "y", "angle"))


def reference(case, angle_guess, check=None):
    """Tip pose from the first integral, monotone theta (true for every case here).

    check = (dps, method): instead, re-solve from the tip angle angle_guess at dps digits with
    that quadrature rule (the accuracy check of the reference)."""
    if mp is None:
        return None
    mp.mp.dps = check[0] if check else 30
    quad_method = check[1] if check else "gauss-legendre"
    fx, fy, m = (mp.mpf(case[k]) for k in ("fx", "fy", "m"))

    def kappa(t, t1):
        return mp.sqrt(m * m + 2 * (fx * (mp.cos(t1) - mp.cos(t)) + fy * (mp.sin(t1) - mp.sin(t))))

    def integral(g, t1):
        # theta = t1 (1 - u^2) removes the 1/sqrt singularity of 1/kappa at the tip (m = 0)
        return mp.quad(lambda u: 2 * t1 * u * g(t1 * (1 - u * u)) / kappa(t1 * (1 - u * u), t1), [0, 1], method=quad_method)

    def length(t1):
        return integral(lambda t: 1, t1) - 1

    def admissible(t1):  # kappa^2 >= 0 on [0, t1] (sampled)
        return all(m * m + 2 * (fx * (mp.cos(t1) - mp.cos(t)) + fy * (mp.sin(t1) - mp.sin(t))) >= 0
                   for t in mp.linspace(0, t1, 65))

    if check:
        # bracketed (Illinois) around the 30-digit root: Newton steps can leave the admissible
        # range (kappa^2 < 0) near a tip angle of pi/2
        t0 = mp.mpf(angle_guess)
        t1 = mp.findroot(length, (t0 * (1 - mp.mpf(10) ** -12), t0 * (1 + mp.mpf(10) ** -13)), solver="illinois", tol=mp.mpf(10) ** (-check[0] + 4))
        return {"x": float(integral(mp.cos, t1)), "y": float(integral(mp.sin, t1)), "angle": float(t1)}
    # bracket the tip angle on (0, pi) independently of any solver, then refine
    mp.mp.dps = 15
    grid = [mp.pi * k / 96 for k in range(1, 96)]
    vals = [(t, length(t)) for t in grid if admissible(t)]
    bracket = next(((a, b) for (a, fa), (b, fb) in zip(vals, vals[1:]) if fa * fb <= 0), None)
    mp.mp.dps = 30
    if bracket is None:
        t1 = mp.findroot(length, mp.mpf(angle_guess), tol=mp.mpf(10) ** -26)
    else:
        t1 = mp.findroot(length, (mp.mpf(bracket[0]), mp.mpf(bracket[1])), solver="anderson", tol=mp.mpf(10) ** -26)
    x = integral(mp.cos, t1)
    y = integral(mp.sin, t1)
    return {"x": float(x), "y": float(y), "angle": float(t1)}


def timed(fn, budget):
    fn()
    times = []
    start = time.perf_counter()
    while len(times) < 5 or time.perf_counter() - start < budget:
        t = time.perf_counter()
        fn()
        times.append(1e3 * (time.perf_counter() - t))
    return statistics.median(times), len(times)


def run_case(case, warm_factor, target, budget):
    bent = bool(case.get("bent_guess"))
    guess = cold_guess(bent)
    first = solve(case, 1.0, 1e-8, guess)
    ref = reference(case, first.y[0, -1] if first.success else 1.0)
    note = None
    if not bent and (not first.success or (ref is not None and error(tip(first), ref) > 1e-3)):
        # from the straight beam solve_bvp lands on another equilibrium (or fails): bent guess
        note = "straight guess led to another equilibrium; bent guess"
        guess = cold_guess(True)
    sweep = []
    chosen = None
    for tol in TOLS:
        r = solve(case, 1.0, tol, guess)
        e = error(tip(r), ref)
        sweep.append({"tol": tol, "status": int(r.status), "nodes": int(r.x.size), "error": e})
        if r.success and e is not None and e <= target and chosen is None:
            chosen = tol
    if chosen is None:
        ok = [p for p in sweep if p["status"] == 0 and p["error"] is not None]
        chosen = min(ok, key=lambda p: p["error"])["tol"] if ok else 1e-8
    ref_check = None
    if ref is not None:
        # the reference again at 45 digits (Gauss-Legendre to a 45-digit error estimate; tanh-sinh
        # samples u so close to 0 that kappa rounds to 0 at the tip)
        again = reference(case, ref["angle"], check=(45, "gauss-legendre"))
        ref_check = max(abs(again[k] - ref[k]) for k in ("x", "y", "angle"))
    out = {"name": case["name"], "fx": case["fx"], "fy": case["fy"], "m": case["m"], "reference": ref, "reference_check": ref_check, "tol": chosen, "guess": "bent" if (bent or note) else "straight", "note": note, "sweep": sweep}
    res = solve(case, 1.0, chosen, guess)
    ms, runs = timed(lambda: solve(case, 1.0, chosen, guess), budget)
    out["cold"] = {"median_ms": ms, "runs": runs, "nodes": int(res.x.size), "status": int(res.status), "tip": tip(res), "error": error(tip(res), ref)}
    prev = solve(case, warm_factor, chosen, guess)
    wguess = (prev.x, prev.y)
    res = solve(case, 1.0, chosen, wguess)
    ms, runs = timed(lambda: solve(case, 1.0, chosen, wguess), budget)
    out["warm"] = {"median_ms": ms, "runs": runs, "nodes": int(res.x.size), "status": int(res.status), "tip": tip(res), "error": error(tip(res), ref)}
    if case.get("work_precision"):
        # work-precision: every tol 1e-3 ... 1e-12 from the cold guess (a solve over 0.2 s timed once)
        wp = []
        for k in range(3, 13):
            tol = 10.0 ** -k
            t = time.perf_counter()
            r = solve(case, 1.0, tol, guess, WP_MAX_NODES)
            once = 1e3 * (time.perf_counter() - t)
            ms = once if once > 200 else timed(lambda: solve(case, 1.0, tol, guess, WP_MAX_NODES), min(budget, 0.2))[0]
            wp.append({"tol": tol, "ms": ms, "status": int(r.status), "nodes": int(r.x.size), "tip": tip(r), "error": error(tip(r), ref)})
            print(f"scipy work-precision {case['name']:<20} tol {tol:.0e}: {ms:9.2f} ms, {r.x.size} nodes, status {r.status}, err {wp[-1]['error']}", file=sys.stderr)
        out["work_precision"] = wp
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", help="write the JSON here (default: stdout)")
    ap.add_argument("--cases", default=os.path.join(HERE, "elastica-cases.json"))
    args = ap.parse_args()
    with open(args.cases) as f:
        spec = json.load(f)
    budget = float(os.environ.get("BENCH_SECONDS", "0.5"))
    rows = []
    for case in spec["cases"]:
        try:
            rows.append(run_case(case, spec["warm_factor"], spec["target_error"], budget))
        except Exception as e:  # one bad case does not hide the others
            rows.append({"name": case["name"], "error_message": f"{type(e).__name__}: {e}"})
        r = rows[-1]
        if r.get("reference_check") is not None:
            print(f"scipy {r['name']:<20} reference: 30 vs 45 digits differ by {r['reference_check']:.1e}", file=sys.stderr)
        if "cold" in r:
            print(f"scipy {r['name']:<20} tol {r['tol']:.0e}  cold {r['cold']['median_ms']:8.2f} ms ({r['cold']['nodes']} nodes, err {r['cold']['error']})"
                  f"  warm {r['warm']['median_ms']:8.2f} ms (err {r['warm']['error']})", file=sys.stderr)
        else:
            print(f"scipy {r['name']:<20} failed: {r['error_message']}", file=sys.stderr)
    doc = {
        "available": True,
        "scipy": scipy.__version__,
        "numpy": np.__version__,
        "mpmath": mp.__version__ if mp else None,
        "python": platform.python_version(),
        "target_error": spec["target_error"],
        "rows": rows,
    }
    text = json.dumps(doc, indent=1)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text)
        print(f"wrote {args.json}", file=sys.stderr)
    else:
        print(text)


if __name__ == "__main__":
    main()
