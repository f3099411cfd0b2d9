"""Hover-sweep benchmark: median time per point of a 100-collective sweep on a 50-element blade.

Prints the time per point of the vectorised BEMT, single rotor and torque-balanced coaxial pair,
and the ratio against a baseline timed in the same run: the same annulus equations solved one
element at a time with scipy.optimize.brentq (what a straightforward implementation does).
Issue 8: the coaxial pair per point (goal <= 2 ms) beside the single rotor, with the annulus
inflow solved by the bracketed ITP root solve and, as the baseline in the same run, by the
52-halving bisection it replaced; and the download study's grid of the coaxial tiltrotor
(0.75R collective -4..30 deg: points that cannot balance, which the balance now stops early);
the torque balance's warm-started evaluations against its reference path (warm_start=False).
With ``--before SRC`` (the ``src`` folder of another checkout, e.g. ``git archive`` of the code
before a change): both coaxial cases timed in child processes, that tree's and this one's in
turn in the same run (process CPU and wall time, median), their ratio and the agreement of the
answers.
Run:  python benchmarks/bench_hover.py [--quick] [--before OLD_SRC]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from timing import median_time

import tiltrotor.rotor.bemt as bemt
from tiltrotor.models import load_aircraft
from tiltrotor.numerics import bisect
from tiltrotor.rotor.bemt import momentum_flux, prandtl_loss, solve_axial_bemt
from tiltrotor.rotor.coaxial_bemt import torque_balanced_coaxial
from tiltrotor.rotor.geometry import radial_stations


def scalar_baseline(rotor, collectives, elements=50):
    """One brentq per element and collective: the loop the vectorised solver replaces."""
    x, dx = radial_stations(rotor.root_cutout, elements, "cosine")
    ct = []
    for th in collectives:
        total = 0.0
        for xi, dxi in zip(x, dx):
            pitch = th + float(rotor.twist(xi))
            sigma = float(rotor.local_solidity(xi))

            def g(li, xi=xi, pitch=pitch, sigma=sigma):
                phi = np.arctan2(li, xi)
                u2 = xi * xi + li * li
                cl, cd = rotor.airfoil.lift_drag(pitch - phi, 0.0)
                f = prandtl_loss(xi, phi, rotor.blades, rotor.root_cutout)
                return 0.5 * sigma * u2 * (cl * np.cos(phi) - cd * np.sin(phi)) - 4 * f * xi * momentum_flux(li, 0.0)

            li = brentq(lambda v: float(g(v)), -0.5, 2.5, xtol=1e-14)
            phi = np.arctan2(li, xi)
            cl, cd = rotor.airfoil.lift_drag(pitch - phi, 0.0)
            total += 0.5 * sigma * (xi * xi + li * li) * (cl * np.cos(phi) - cd * np.sin(phi)) * dxi
        ct.append(total)
    return np.array(ct)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats (CI)")
    parser.add_argument("--before", type=Path, default=None, help="another src/ folder timed as the baseline")
    args = parser.parse_args()
    repeats = 3 if args.quick else 9
    if args.before is not None:
        _before_and_after(args.before, repeats)
    aircraft = load_aircraft("harrington-rotor1", ["numerics.radial_elements=50"])
    rotor = aircraft.rotor("upper")
    theta = np.radians(np.linspace(0.0, 12.0, 100))
    single = median_time(lambda: solve_axial_bemt(rotor, theta, elements=50), repeats) / theta.size
    coax = median_time(lambda: torque_balanced_coaxial(aircraft.coaxial, theta, elements=50), repeats) / theta.size
    few = theta[::10]
    base = median_time(lambda: scalar_baseline(rotor, few), max(1, repeats // 3)) / few.size
    check = scalar_baseline(rotor, few[3:5])
    vec = solve_axial_bemt(rotor, few[3:5], elements=50).thrust_coefficient
    print("hover sweep, 100 collectives, 50 elements (Harrington rotor 1)")
    print(f"  single rotor, vectorised BEMT        {single * 1e3:8.3f} ms/point   (target < 1 ms)")
    print(f"  coaxial pair, torque balanced        {coax * 1e3:8.3f} ms/point")
    print(f"  baseline: per-element brentq loop    {base * 1e3:8.3f} ms/point")
    print(f"  ratio vectorised/baseline            {single / base:8.4f}   (speed-up x{base / single:.0f})")
    print(f"  agreement of C_T with the baseline   {np.max(np.abs(vec / check - 1)):.1e}")

    bisection = median_time(lambda: _with_bisection(lambda: solve_axial_bemt(rotor, theta, elements=50)),
                            repeats) / theta.size
    coax_bisection = median_time(lambda: _with_bisection(
        lambda: torque_balanced_coaxial(aircraft.coaxial, theta, elements=50)), max(1, repeats // 3)) / theta.size
    print("inflow root solve: ITP (now; Anderson-Bjorck from guesses in the balance) against 52-halving "
          "bisection (before), same run")
    print(f"  single rotor, ITP                    {single * 1e3:8.3f} ms/point")
    print(f"  single rotor, bisection              {bisection * 1e3:8.3f} ms/point   ratio {single / bisection:.2f}")
    print(f"  coaxial pair, ITP                    {coax * 1e3:8.3f} ms/point   (goal <= 2 ms)")
    print(f"  coaxial pair, bisection              {coax_bisection * 1e3:8.3f} ms/point   "
          f"ratio {coax / coax_bisection:.2f}")
    print(f"  coaxial / single (ITP)               {coax / single:8.2f}")

    coax_ref = median_time(lambda: torque_balanced_coaxial(aircraft.coaxial, theta, elements=50, warm_start=False),
                           repeats) / theta.size
    new = torque_balanced_coaxial(aircraft.coaxial, theta, elements=50)
    ref = torque_balanced_coaxial(aircraft.coaxial, theta, elements=50, warm_start=False)
    print("coaxial balance: warm-started evaluations (now) against the reference path (warm_start=False:")
    print("  each evaluation from the last interference inflow only, fixed brackets, 52 halvings), same run")
    print(f"  coaxial pair, warm-started           {coax * 1e3:8.3f} ms/point   (goal <= 2 ms)")
    print(f"  coaxial pair, reference path         {coax_ref * 1e3:8.3f} ms/point   ratio {coax / coax_ref:.2f}")
    _agreement(new, ref)

    from tiltrotor.analysis.download import _wide_collectives

    tr = load_aircraft("coaxial-tiltrotor")
    grid = _wide_collectives(tr.coaxial.upper)
    opts = {"elements": tr.radial_elements, "spacing": tr.radial_spacing}
    wide = median_time(lambda: torque_balanced_coaxial(tr.coaxial, grid, **opts), max(1, repeats // 3)) / grid.size
    sol = torque_balanced_coaxial(tr.coaxial, grid, **opts)
    runaway = sum(1 for f in sol.failure if f and "runs away" in f)
    print(f"coaxial-tiltrotor, download-study grid ({grid.size} collectives, {runaway} cannot balance, "
          f"{int(np.sum(sol.converged))} balanced)")
    wide_ref = median_time(lambda: torque_balanced_coaxial(tr.coaxial, grid, warm_start=False, **opts),
                           max(1, repeats // 3)) / grid.size
    print(f"  coaxial pair, warm-started           {wide * 1e3:8.3f} ms/point   (goal <= 2 ms)")
    print(f"  coaxial pair, reference path         {wide_ref * 1e3:8.3f} ms/point   ratio {wide / wide_ref:.2f}")
    _agreement(sol, torque_balanced_coaxial(tr.coaxial, grid, warm_start=False, **opts))


_CHILD = """
import json, sys, time
import numpy as np
from tiltrotor.analysis.download import _wide_collectives
from tiltrotor.models import load_aircraft
from tiltrotor.rotor.coaxial_bemt import torque_balanced_coaxial
repeats, out = int(sys.argv[1]), sys.argv[2]
h = load_aircraft("harrington-rotor1", ["numerics.radial_elements=50"])
tr = load_aircraft("coaxial-tiltrotor")
cases = {"harrington": (h.coaxial, np.radians(np.linspace(0.0, 12.0, 100)), {"elements": 50}),
         "download": (tr.coaxial, _wide_collectives(tr.coaxial.upper),
                      {"elements": tr.radial_elements, "spacing": tr.radial_spacing})}
times, arrays = {}, {}
for name, (pair, mean, opts) in cases.items():
    sol = torque_balanced_coaxial(pair, mean, **opts)
    cpu, wall = [], []
    for _ in range(repeats):
        c, w = time.process_time(), time.perf_counter()
        torque_balanced_coaxial(pair, mean, **opts)
        cpu.append(time.process_time() - c)
        wall.append(time.perf_counter() - w)
    times[name] = (float(np.median(cpu)) / mean.size, float(np.median(wall)) / mean.size)
    arrays.update({name + "_T": sol.thrust_coefficient, name + "_P": sol.power_coefficient,
                   name + "_d": sol.differential_collective, name + "_c": sol.converged,
                   name + "_f": np.array([str(f) for f in sol.failure])})
np.savez(out, **arrays)
print(json.dumps(times))
"""


def _child(src: Path, repeats: int, out: str) -> dict:
    """Time both coaxial cases with the ``tiltrotor`` of ``src`` in a fresh process."""
    env = {**os.environ, "PYTHONPATH": str(src.resolve())}
    run = subprocess.run([sys.executable, "-c", _CHILD, str(repeats), out], env=env, check=True,
                         capture_output=True, text=True)
    return json.loads(run.stdout.strip().splitlines()[-1])


def _before_and_after(before: Path, repeats: int) -> None:
    """The coaxial cases with another source tree and with this one, alternately, in the same run."""
    now = Path(__file__).resolve().parents[1] / "src"
    with tempfile.TemporaryDirectory() as tmp:
        runs = {"before": [], "now": []}
        for _ in range(2):                  # alternate, so that both see the same load
            for label, src in (("before", before), ("now", now)):
                runs[label].append(_child(src, repeats, f"{tmp}/{label}.npz"))
        old, new = np.load(f"{tmp}/before.npz"), np.load(f"{tmp}/now.npz")
        print(f"coaxial pair, {before} (before) against this tree (now), child processes in turn, same run")
        print("  (process CPU time per point, median of the repeats, best of two runs; wall in brackets)")
        for name in ("harrington", "download"):
            b = min(r[name][0] for r in runs["before"]), min(r[name][1] for r in runs["before"])
            a = min(r[name][0] for r in runs["now"]), min(r[name][1] for r in runs["now"])
            print(f"  {name:10s}  before {b[0] * 1e3:6.3f} ({b[1] * 1e3:6.3f}) ms/pt   now {a[0] * 1e3:6.3f} "
                  f"({a[1] * 1e3:6.3f}) ms/pt   ratio now/before {a[0] / b[0]:.2f} ({a[1] / b[1]:.2f})   "
                  f"(goal <= 2 ms)")
            ok = old[name + "_c"] & new[name + "_c"]
            big = ok & (np.abs(old[name + "_T"]) > 1e-6)
            dt = np.max(np.abs(new[name + "_T"][big] / old[name + "_T"][big] - 1), initial=0.0)
            dp = np.max(np.abs(new[name + "_P"][ok] / old[name + "_P"][ok] - 1), initial=0.0)
            dd = np.degrees(np.max(np.abs(new[name + "_d"] - old[name + "_d"])[ok], initial=0.0))
            same = (np.array_equal(old[name + "_c"], new[name + "_c"])
                    and np.array_equal(old[name + "_f"], new[name + "_f"]))
            print(f"              agreement with before: C_T {dt:.1e}, C_P {dp:.1e} relative, delta {dd:.1e} deg; "
                  f"same points balanced and failure reasons: {same}")


def _agreement(new, ref):
    """Print how far the balanced points of two coaxial solutions differ."""
    ok = new.converged & ref.converged
    big = np.abs(ref.thrust_coefficient) > 1e-6          # relative C_T where there is thrust
    dt = np.max(np.abs(new.thrust_coefficient / ref.thrust_coefficient - 1)[ok & big], initial=0.0)
    dp = np.max(np.abs(new.power_coefficient / ref.power_coefficient - 1)[ok], initial=0.0)
    dd = np.degrees(np.max(np.abs(new.differential_collective - ref.differential_collective)[ok], initial=0.0))
    same = bool(np.array_equal(new.converged, ref.converged)) and new.failure == ref.failure
    print(f"  agreement: C_T {dt:.1e}, C_P {dp:.1e} relative, delta {dd:.1e} deg; "
          f"same points balanced and failure reasons: {same}")


def _with_bisection(fn):
    """Run ``fn`` with the annulus inflow solved by 52 bisection halvings (the solver before issue 8)."""
    real, real_ab = bemt.itp_root, bemt.anderson_bjorck_root

    def halving(fun, lo, hi, xtol, *_ends):          # the end residuals (f_lo, f_hi) are not needed
        x, ok = bisect(fun, lo, hi, 52)
        return x, ok, 52

    bemt.itp_root = bemt.anderson_bjorck_root = halving   # every annulus root, guessed bracket or not
    try:
        return fn()
    finally:
        bemt.itp_root, bemt.anderson_bjorck_root = real, real_ab


if __name__ == "__main__":
    main()
