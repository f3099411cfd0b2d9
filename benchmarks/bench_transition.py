"""Benchmark: the tiltrotor UAV's hover-to-cruise transition on the nonlinear model (issue 11).

The transition of ``tiltrotor transition tiltrotor-uav`` (:func:`tiltrotor.analysis.transition.fly_transition`,
the default 0.75 m/s^2 speed ramp and 8 s to settle: 32 s of flight; ``--quick``: the first 6 s),
classical Runge-Kutta at the step of the command, 0.05 s (converged: tests/flight/test_uav_transition.py).
Baseline, timed in the same run: the same flight at half the step, 0.025 s (the step a
fastest-root rule |lambda| h <= 0.65 would give).

Printed (wall clock, best of ``--repeats``, and the process CPU time, since on a shared machine the
wall clock also counts the other processes):

* the schedule (10 trims, linearisations, LQR designs);
* the flight: simulated / wall (goal >= 50), the same at half the step, and their ratio;
* a second baseline, the fastest path before the second-order method: exponential Euler at 0.2 s with
  the flight model's sequential rotor Newton (``rotor_newton='sequential'``);
* the same flight by the exponential methods (one derivative call per step, the schedule's closed-loop
  Jacobians; ``--steps METHOD:STEP``, default exponential Euler at 0.2 s and the second-order
  ``exponential2`` at 0.2 s and at its CLI default 0.4 s), with the speculative rotor Newton:
  simulated / wall, the speed-up over the RK4 run at 0.05 s and over the second baseline, and the
  largest differences from the RK4 run at 0.025 s;
* one closed-loop ``derivatives`` call at states sampled along the trajectory (each far from the
  previous one, so the rotor solve's warm start helps less than in the flight: an upper bound) and
  its share of the flight's time (4 calls per Runge-Kutta step): what remains to gain is in the
  flight model's derivative call.

Run: ``/tmp/venv/bin/python benchmarks/bench_transition.py [--quick] [--repeats N]``
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from tiltrotor.analysis import transition as tr  # noqa: E402
from tiltrotor.models.loader import load_aircraft  # noqa: E402

GOAL = 50.0


def timed(fun, repeats):
    """(best wall [s], its process CPU [s], result)."""
    best = (np.inf, np.inf, None)
    for _ in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        out = fun()
        w, cp = time.perf_counter() - t, time.process_time() - c
        if w < best[0]:
            best = (w, cp, out)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the first 6 s of flight, one repeat")
    ap.add_argument("--repeats", type=int, default=None)
    ap.add_argument("--steps", nargs="+", default=["exponential:0.2", "exponential2:0.2", "exponential2:0.4",
                                                   "exponential2:0.5"],
                    help="METHOD:STEP runs of the exponential methods (exponential, exponential2) [s]")
    args = ap.parse_args()
    repeats = args.repeats or 1
    duration = 6.0 if args.quick else None
    uav = load_aircraft("tiltrotor-uav")
    t_sch, c_sch, sch = timed(lambda: tr.transition_schedule(uav), repeats)
    print(f"schedule ({sch.nacelle.size} trims, linearisations, LQR designs): {t_sch:.2f} s wall (CPU {c_sch:.2f} s)")
    fly = lambda h, m="rk4": (lambda: tr.fly_transition(uav, "cruise", schedule=sch, step=h,  # noqa: E731
                                                         duration=duration, method=m))
    t_run, c_run, res = timed(fly(0.05), repeats)
    t_base, c_base, base = timed(fly(0.025), repeats)
    flown = float(res.time[-1])
    print(f"transition to cruise, {flown:g} s of flight (converged: {res.converged}):")
    print(f"  RK4 at 0.05 s : {t_run:8.2f} s wall (CPU {c_run:.2f} s), simulated / wall = {flown / t_run:7.2f}"
          f"  (CPU {flown / c_run:.2f}; goal >= {GOAL:g}: {'met' if flown / t_run >= GOAL else 'NOT met'})")
    print(f"  baseline, RK4 at 0.025 s: {t_base:8.2f} s wall (CPU {c_base:.2f} s), simulated / wall = "
          f"{flown / t_base:7.2f}")
    print(f"  speed-up of the 0.05 s step over the baseline: {t_base / t_run:.2f} x; largest speed difference "
          f"{np.max(np.abs(res.speed - base.speed)):.2e} m/s, altitude {np.max(np.abs(res.altitude - base.altitude)):.2e} m")
    # the fastest path before the second-order method and the speculative rotor Newton, timed in this run
    t_old, c_old, _ = timed(lambda: tr.fly_transition(uav, "cruise", schedule=sch, step=0.2, duration=duration,
                                                      method="exponential", rotor_newton="sequential"), repeats)
    print(f"  baseline, exponential Euler at 0.2 s, sequential rotor Newton: {t_old:8.2f} s wall (CPU {c_old:.2f} s), "
          f"simulated / wall = {flown / t_old:7.2f}")
    for item in args.steps:
        m, h = item.split(":") if ":" in item else ("exponential", item)
        h = float(h)
        t_exp, c_exp, ex = timed(lambda: tr.fly_transition(uav, "cruise", schedule=sch, step=h, duration=duration,
                                                           method=m, record=h if h > 0.1 else 0.1), repeats)
        idx = np.searchsorted(np.round(base.time, 6), np.round(ex.time, 6))
        at = lambda a: a[idx]  # noqa: E731
        print(f"  {m} at {h:g} s: {t_exp:8.2f} s wall (CPU {c_exp:.2f} s), simulated / wall = "
              f"{flown / t_exp:7.2f} (CPU {flown / c_exp:.2f}; goal >= {GOAL:g}: "
              f"{'met' if flown / t_exp >= GOAL else 'NOT met'}); {t_run / t_exp:.2f} x the RK4 at 0.05 s, "
              f"{t_old / t_exp:.2f} x the baseline (CPU {c_old / c_exp:.2f} x)")
        print(f"    against RK4 at 0.025 s: speed {np.max(np.abs(ex.speed - at(base.speed))):.2e} m/s, pitch "
              f"{np.degrees(np.max(np.abs(ex.states[:, 7] - at(base.states[:, 7])))):.2e} deg, altitude "
              f"{np.max(np.abs(ex.altitude - at(base.altitude))):.2e} m, nacelle "
              f"{np.degrees(np.max(np.abs(ex.states[:, 12] - at(base.states[:, 12])))):.2e} deg "
              f"(converged: {ex.converged})")
    loop = tr.TransitionLoop(sch, tr.control_limits(uav), lambda t: float(sch.nacelle_for_speed(0.0)))
    states = res.states[::max(1, res.states.shape[0] // 100)]
    best = np.inf
    for _ in range(3):
        t = time.perf_counter()
        for x in states:
            loop.derivatives(0.0, x)
        best = min(best, (time.perf_counter() - t) / len(states))
    calls = 4 * int(np.ceil(flown / 0.05))
    print(f"  one closed-loop derivatives call: {best * 1e3:.3f} ms; {calls} calls = {calls * best:.2f} s, "
          f"{calls * best / t_run:.0%} of the flight's wall time")
    print(f"  (for {GOAL:g} x real time by RK4 at 0.05 s a call would have to take {0.05 / 4 / GOAL * 1e3:.3f} ms; "
          "the exponential methods make one call per step)")


if __name__ == "__main__":
    main()
