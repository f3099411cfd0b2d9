"""Benchmark: a 1000-airspeed whirl-flutter sweep of the 18-state and the 12-state model.

Times (all in this run, best of a few repeats):

* ours: assembly of the stacked state matrices ``model.state_matrix(V)`` (1000, 18, 18)
  plus the batched eigen-solve :func:`tiltrotor.aeroelastic.stability.eigen_stack`;
  also with the mode tracking and labels (:func:`stability.eigen_sweep`), reported separately;
* baseline (a): ``numpy.linalg.eig`` alone on the same stacked matrices;
* baseline (b): a per-speed Python loop: ``model.state_matrix([V])`` and ``scipy.linalg.eig``
  at each speed (the naive approach), and the loop of ``scipy.linalg.eig`` alone.

Goals (issue 4): ours <= 2x (a) and >= 30x faster than (b); issue 8: both the 18-state and
the 12-state (one blade mode) models <= 2x (a). "ours" is timed cold (the trim collective
solved afresh, as in a new sweep) and, separately, with the sweep's trim already solved
(what the second and later assemblies of one sweep cost: the model keeps one trim per set of
airspeeds). The mass matrix, speed-independent without acceleration feedback, is factored
once per sweep (:func:`tiltrotor.numerics.solve_stacked`). Uses the real model
(``nasu-tm88315`` with the 1/8-stiffness wing; ``rotor.rotor.structure.modes=1`` for 12
states) when available, else a synthetic 18-state system with speed-dependent matrices.

Each time is reported as wall and process CPU time (best of the repeats of each); the ratios
are given in both. With ``--before SRC`` the same benchmark first runs on another source tree
(e.g. the ``src`` folder of a ``git archive`` of the code before a change) in a subprocess of the
same run, for an A/B comparison.

Run: ``/tmp/venv/bin/python benchmarks/bench_flutter.py [--before /path/to/old/src]``
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import scipy.linalg

from timing import best_times

from tiltrotor.aeroelastic.stability import eigen_stack, eigen_sweep

N_SPEEDS = 1000


class SyntheticModel:
    """9 coordinates (18 states): random SPD mass, stiffness falling with V^2, damping and gyroscopic terms."""

    def __init__(self, n=9, seed=3):
        rng = np.random.default_rng(seed)
        a = rng.normal(size=(n, n))
        self.M = a @ a.T + n * np.eye(n)
        b = rng.normal(size=(n, n))
        self.K0 = b @ b.T + n * np.eye(n) * 50
        self.K2 = rng.normal(size=(n, n)) * 1e-3
        self.C1 = rng.normal(size=(n, n)) * 1e-2
        g = rng.normal(size=(n, n))
        self.G = g - g.T
        self.coordinate_names = tuple(f"q{i}" for i in range(n))
        self.n = n

    def state_matrix(self, speeds, gains=None):
        V = np.atleast_1d(np.asarray(speeds, float))
        n = self.n
        K = self.K0[None] - (V ** 2)[:, None, None] * self.K2[None]
        C = self.G[None] + V[:, None, None] * self.C1[None]
        rhs = np.linalg.solve(self.M, np.concatenate([K, C], axis=2))
        A = np.zeros((V.size, 2 * n, 2 * n))
        A[:, :n, n:] = np.eye(n)
        A[:, n:] = -rhs
        return A


def _model(extra=()):
    try:
        from tiltrotor.models.build_structure import build_whirl_flutter_model
        from tiltrotor.models.loader import load_aircraft

        aircraft = load_aircraft("nasu-tm88315", ["wing.stiffness_scale=0.125", *extra])
        model = build_whirl_flutter_model(aircraft)
        omega_r = aircraft.rotors[0].rotor_speed * aircraft.rotors[0].radius
        return model, np.linspace(0.2, 1.8, N_SPEEDS) * omega_r, "nasu-tm88315 (1/8 wing), real model"
    except Exception as exc:  # noqa: BLE001 - fall back to the synthetic system
        return SyntheticModel(), np.linspace(1.0, 300.0, N_SPEEDS), f"synthetic 18-state system ({exc!s:.60})"


def _cold(model, V):
    """Assembly and eig with no trim kept from an earlier call (a new sweep)."""
    model.__dict__.pop("_collective_cache", None)
    return eigen_stack(model.state_matrix(V))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", type=Path, default=None, help="another src/ folder, timed first as the baseline")
    args = ap.parse_args()
    if args.before is not None:
        env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(args.before.resolve()), os.environ.get("PYTHONPATH", "")]))
        print(f"=== before: {args.before}", flush=True)
        subprocess.run([sys.executable, __file__], env=env, check=True)
        print("=== after: this tree", flush=True)
    import tiltrotor

    print(f"tiltrotor from {Path(tiltrotor.__file__).parent}")
    for extra in ((), ("rotor.rotor.structure.modes=1",)):
        run(*_model(extra))
        print()


def run(model, V, what) -> None:
    A = model.state_matrix(V)
    m = A.shape[1]
    print(f"model: {what}; {V.size} airspeeds, {m} states")

    t_cold = best_times(lambda: _cold(model, V))
    t_ours = best_times(lambda: eigen_stack(model.state_matrix(V)))
    t_track = best_times(lambda: eigen_sweep(model.state_matrix(V), V, list(model.coordinate_names),
                                         n_dof=len(model.coordinate_names)), repeat=3)
    t_a = best_times(lambda: np.linalg.eig(A))
    t_b_eig = best_times(lambda: [scipy.linalg.eig(A[k]) for k in range(V.size)], repeat=2)
    t_b_full = best_times(lambda: [scipy.linalg.eig(model.state_matrix(V[k:k + 1])[0]) for k in range(V.size)],
                          repeat=2)

    print(f"{'':42s} {'wall':>9s} {'CPU':>9s}")
    for label, t, note in (("ours   assembly + batched eig, cold", t_cold, "  (trim solved afresh)"),
                           ("ours   assembly + batched eig", t_ours, "  (the sweep's trim kept)"),
                           ("ours   + tracking and labels", t_track, ""),
                           ("(a)    numpy.linalg.eig alone", t_a, ""),
                           ("(b)    loop: scipy.linalg.eig only", t_b_eig, ""),
                           ("(b')   loop: assembly + scipy eig", t_b_full, "")):
        print(f"{label:42s} {t[0] * 1e3:6.2f} ms {t[1] * 1e3:6.2f} ms{note}")
    print(f"{'ratio':42s} {'wall':>9s} {'CPU':>9s}")
    for label, num, den, goal in (("ours cold / (a)", t_cold, t_a, "(goal <= 2)"),
                                  ("ours / (a)", t_ours, t_a, "(goal <= 2)"),
                                  ("(b) / ours", t_b_eig, t_ours, "(goal >= 30; loop of eig alone)"),
                                  ("(b') / ours", t_b_full, t_ours, "(loop with per-speed assembly)"),
                                  ("ours+tracking / (a)", t_track, t_a, "")):
        print(f"ratio {label:36s} {num[0] / den[0]:9.2f} {num[1] / den[1]:9.2f}   {goal}")


if __name__ == "__main__":
    main()
