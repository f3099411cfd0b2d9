"""The coaxial balance's speed work (issue 8) leaves its answers where they were.

Each change is checked against what it replaces: root solves that evaluate only the elements still
iterating against the same solves on the whole batch (a closed-form root), the annulus roots with
their sections formed separately against ``solve_axial_bemt`` (bit for bit), the rows' interpolation
of the upper wake against ``numpy.interp`` (bit for bit), the post-stall blend evaluated only past
stall against its formula, the cached radial stations against their closed form, and the warm-started
balance on the download-study grid against the reference path (``warm_start=False``): the same points
balanced, the same failure reasons (the points that run away and the rotors that fight), C_T, C_P
within 1e-9 relative (the tolerance of the stored-reference test is 1e-8).
"""

from pathlib import Path
import sys

import numpy as np
import pytest

from tiltrotor.aero.polar import LinearPolar
from tiltrotor.models import load_aircraft
from tiltrotor.numerics import anderson_bjorck_root, itp_root
from tiltrotor.rotor.bemt import annulus_roots, solution_at, solve_axial_bemt
from tiltrotor.rotor.coaxial_bemt import _interp_rows, torque_balanced_coaxial
from tiltrotor.rotor.geometry import radial_stations

DATA = Path(__file__).resolve().parents[1] / "data"
sys.path.insert(0, str(DATA))
from make_coaxial_reference import cases  # noqa: E402

ROOT = (-1.0 + np.sqrt(1.36)) / 6.0        # root of 0.03 - x - 3 x^2


class _Quadratic:
    """0.03 - x - 3 x^2 on a batch, with ``at`` (the residual at some flat indices only)."""

    def __init__(self, shape):
        self.shape, self.seen = shape, []

    def __call__(self, x):
        return 0.03 - x - 3.0 * x * x

    def at(self, x, index):
        assert x.shape == index.shape
        self.seen.append(index.size)
        return self(x)


@pytest.mark.parametrize("solver", ["itp", "anderson-bjorck"])
def test_root_solves_on_the_unconverged_elements_equal_the_whole_batch(solver):
    lo = ROOT - np.array([[1e-9, 1e-5, 1e-2], [0.02, 1e-3, 0.3]])
    hi = ROOT + np.array([[1e-9, 3e-6, 0.5], [1e-12, 0.1, 0.7]])
    fun = _Quadratic(lo.shape)
    plain = lambda x: 0.03 - x - 3.0 * x * x          # noqa: E731
    if solver == "itp":
        x, ok, _ = itp_root(fun, lo, hi, 1e-15)
        x_plain, ok_plain, _ = itp_root(plain, lo, hi, 1e-15)
    else:
        x, ok, _ = anderson_bjorck_root(fun, lo, hi, 1e-15, plain(lo), plain(hi))
        x_plain, ok_plain, _ = anderson_bjorck_root(plain, lo, hi, 1e-15, plain(lo), plain(hi))
    np.testing.assert_array_equal(x, x_plain)
    np.testing.assert_array_equal(ok, ok_plain)
    np.testing.assert_allclose(x, ROOT, rtol=0.0, atol=1e-15)      # the closed form
    assert min(fun.seen) < lo.size                                 # the converged ones dropped out


def test_annulus_roots_with_their_sections_equal_solve_axial_bemt():
    rotor = load_aircraft("harrington-rotor1", ["numerics.radial_elements=50"]).rotor("upper")
    theta = np.radians(np.linspace(0.0, 12.0, 13))
    ref = solve_axial_bemt(rotor, theta, 0.01, elements=50)
    *_, lam, ok = annulus_roots(rotor, theta, 0.01, None, elements=50)
    sol = solution_at(rotor, theta, 0.01, None, lam, ok, elements=50, iterations=44)
    np.testing.assert_array_equal(sol.induced, ref.induced)
    np.testing.assert_array_equal(sol.thrust_coefficient, ref.thrust_coefficient)
    np.testing.assert_array_equal(sol.torque_coefficient, ref.torque_coefficient)
    np.testing.assert_array_equal(sol.valid, ref.valid)


def test_wake_interpolation_of_all_rows_equals_numpy_interp():
    xp, _ = radial_stations(0.1, 50, "cosine")
    x = np.concatenate(([0.0, xp[0], xp[7]], 1.3 * radial_stations(0.12, 40, "cosine")[0], [xp[-1], 1.0]))
    fp = np.random.default_rng(8).normal(size=(6, xp.size))
    np.testing.assert_array_equal(_interp_rows(x, xp, fp), np.stack([np.interp(x, xp, row) for row in fp]))


def test_post_stall_blend_is_its_formula_past_stall_and_absent_before():
    polar = LinearPolar(5.7, np.radians(-1.0), (0.01, 0.0, 0.5), 1.3, stall="drop")
    alpha = np.array([0.02, 0.1, np.radians(40.0), np.radians(-60.0)])
    cl, cd = polar.lift_drag(alpha, 0.3)
    ae = alpha - polar.zero_lift_angle
    np.testing.assert_array_equal(cl[:2], polar.lift_slope * ae[:2])             # attached: linear lift
    np.testing.assert_array_equal(cd[:2], 0.01 + 0.5 * alpha[:2] ** 2)
    np.testing.assert_allclose(cl[2:], np.sin(2.0 * ae[2:]), rtol=1e-15)          # w = 1: flat plate
    np.testing.assert_allclose(cd[2:], 0.01 + 0.5 * alpha[2:] ** 2 + 2.0 * np.sin(ae[2:]) ** 2, rtol=1e-15)


def test_radial_stations_are_cosine_spaced_and_read_only():
    x, dx = radial_stations(0.2, 10, "cosine")
    s = 0.5 * (1.0 - np.cos(np.pi * np.linspace(0.0, 1.0, 11)))
    edges = 0.2 + 0.8 * s
    np.testing.assert_allclose(x, 0.5 * (edges[1:] + edges[:-1]), rtol=0, atol=1e-16)
    assert dx.sum() == pytest.approx(0.8, abs=1e-15)
    assert radial_stations(0.2, 10, "cosine")[0] is x and not x.flags.writeable


def test_download_grid_balance_equals_the_reference_path():
    """Runaway (clipped steps recalled) and fighting points (restart) fail as on the reference path."""
    pair, mean, opts = cases()["download"]
    new = torque_balanced_coaxial(pair, mean, **opts)
    ref = torque_balanced_coaxial(pair, mean, warm_start=False, **opts)
    assert new.failure == ref.failure
    assert sum("runs away" in f for f in new.failure if f) == 2
    assert sum("fighting" in f for f in new.failure if f) == 6
    ok = ref.converged
    np.testing.assert_array_equal(new.converged, ok)
    np.testing.assert_allclose(new.thrust_coefficient[ok], ref.thrust_coefficient[ok], rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(new.power_coefficient[ok], ref.power_coefficient[ok], rtol=1e-9, atol=0.0)
