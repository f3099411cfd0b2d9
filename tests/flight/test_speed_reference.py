"""The optimised load paths give the loads and derivatives of the code before them.

Reference arrays: tests/data/speed_reference.npz, written by
tests/data/make_speed_reference.py with main's code at commit db2e2e3, before the
speed work of issue 8/9 (vectorised airframe components, precomputed rotor grids,
warm-started quasi-static rotor solve). Direct evaluations (Vehicle.evaluate and
Vehicle.loads, no solver) must agree to 1e-12 of each column's scale (floored at 1e-3 of the array's); the
derivatives of a fresh flight-dynamics model (its quasi-static rotor solve from
the stored guess, tolerance rotor_tol = 1e-13 on the scaled rotor residuals)
to 1e-10 of scale, and after a warm start from another state (a different Newton path to
the same root) to 1e-9.
"""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

DATA = Path(__file__).resolve().parents[1] / "data"
REF = np.load(DATA / "speed_reference.npz")
_spec = importlib.util.spec_from_file_location("make_speed_reference", DATA / "make_speed_reference.py")
gen = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(gen)
VEHICLES = gen.vehicles()


def close(a, b, rel):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape
    scale = np.max(np.abs(b), axis=0, keepdims=True) if b.ndim > 1 else np.max(np.abs(b))
    # a column that is zero by structure holds round-off (1e-18 beside entries of 0.1; it moved with
    # numpy 2.4): its scale is floored at 1e-3 of the array's
    scale = np.maximum(scale, 1e-3 * np.max(np.abs(b)))
    err = np.abs(a - b) / np.maximum(scale, 1e-300)
    assert np.all(err <= rel), f"largest difference {np.max(err):.3g} of scale (allowed {rel:g})"


@pytest.mark.parametrize("name", list(VEHICLES))
@pytest.mark.parametrize("b", [1, 40])
def test_evaluate_matches_reference(name, b):
    v, speed, mast, _ = VEHICLES[name]
    ev = v.evaluate(REF[f"{name}/evaluate{b}/z"], speed, mast)
    for k in ("residual", "force", "moment", "power"):
        close(ev[k], REF[f"{name}/evaluate{b}/{k}"], 1e-12)


@pytest.mark.parametrize("name", list(VEHICLES))
def test_loads_with_motion_match_reference(name):
    v, speed, mast, _ = VEHICLES[name]
    args = {k.rsplit("/", 1)[1]: REF[k] for k in REF.files if k.startswith(f"{name}/loads/in/")}
    ld = v.loads(mast_angle=mast, **args)
    for k in ("residual", "force", "moment", "power", "flap_accel"):
        close(ld[k], REF[f"{name}/loads/{k}"], 1e-12)


@pytest.mark.parametrize("case", list(gen.MODELS))
def test_derivatives_match_reference(case):
    xs, us, ds = REF[f"{case}/x"], REF[f"{case}/u"], REF[f"{case}/xdot"]
    guess = REF[f"{case}/guess"]
    for x, u, d in zip(xs, us, ds):
        model, _, _ = gen.model_of(case, guess)            # fresh: the solve starts from the stored guess
        close(model.derivatives(0.0, x, u), d, 1e-10)
    model, _, _ = gen.model_of(case, guess)                 # one model through all states: warm starts
    for x, u, d in zip(xs[::-1], us[::-1], ds[::-1]):
        close(model.derivatives(0.0, x, u), d, 1e-9)
        close(model.derivatives(0.0, x, u), d, 1e-9)        # again at the same state (the reused solution)
