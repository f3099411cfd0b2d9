"""The pitch-only path of the section loads (a collective trim): the same values as the full path, bit for bit."""

from pathlib import Path

import numpy as np
import pytest

from tiltrotor.aero.c81 import read_c81
from tiltrotor.aero.polar import LinearPolar
from tiltrotor.aero.section import section_flow, section_forces, section_normal_force

DATA = Path(__file__).resolve().parents[1] / "data"
RHO, A = 1.225, 340.3
POLARS = [LinearPolar(5.73, 0.0, (0.0125, 0.0, 0.0), 1.4, prandtl_glauert=True),
          LinearPolar(5.9, np.radians(-1.5), (0.011, 0.02, 0.9), 1.4, prandtl_glauert=False),
          LinearPolar(5.9, np.radians(-1.5), (0.011, 0.02, 0.9), 1.2, prandtl_glauert=True, stall="drop",
                      drag_divergence_mach=0.75)]


def random_flow(n=600, seed=5):
    """Forward and reverse flow, axial inflow up to 60 deg, pitch through stall, one point at rest."""
    rng = np.random.default_rng(seed)
    ut, up = rng.uniform(-80.0, 300.0, n), rng.uniform(-60.0, 200.0, n)
    ut[0] = up[0] = 0.0
    return ut, up, rng.uniform(-0.8, 1.8, n), rng.uniform(0.2, 0.5, n)


@pytest.mark.parametrize("polar", POLARS, ids=["tm88315", "no_pg", "drop_drag_rise"])
def test_polar_alpha_derivatives_are_the_first_four_of_the_full_derivatives(polar):
    rng = np.random.default_rng(2)
    alpha, mach = rng.uniform(-1.0, 1.0, 500), rng.uniform(0.0, 0.99, 500)
    full = polar.lift_drag_derivatives(alpha, mach)
    lean = polar.lift_drag_alpha_derivatives(alpha, mach)
    for a, b in zip(lean, full[:4]):
        np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("airfoil", [*POLARS, "table"], ids=["tm88315", "no_pg", "drop_drag_rise", "c81"])
def test_normal_force_in_a_prepared_flow_equals_section_forces_bit_for_bit(airfoil):
    if airfoil == "table":
        airfoil = read_c81(DATA / "thin_airfoil.c81")        # no pitch-only path: the full derivatives
    ut, up, theta, chord = random_flow()
    ref = section_forces(ut, up, theta, chord, RHO, A, airfoil, derivatives="theta")
    flow = section_flow(ut, up, chord, RHO, A)
    normal, d_normal = section_normal_force(flow, theta, airfoil)
    np.testing.assert_array_equal(normal, ref.normal)
    np.testing.assert_array_equal(d_normal, ref.d_normal[2])
    np.testing.assert_array_equal(flow.phi, ref.phi)
    np.testing.assert_array_equal(flow.mach, ref.mach)


def test_flow_rows_taken_equal_the_flow_of_those_rows():
    r = np.linspace(0.5, 3.8, 7)
    V = np.linspace(20.0, 250.0, 9)
    flow = section_flow(40.0 * r[None, :], V[:, None], 0.35, RHO, A)
    rows = np.array([1, 4, 8])
    sub = section_flow(40.0 * r[None, :], V[rows, None], 0.35, RHO, A)
    taken = flow.take(rows)
    for name in ("u2", "speed", "phi", "mach", "cos_phi", "sin_phi", "dynamic_pressure"):
        np.testing.assert_array_equal(getattr(taken, name), getattr(sub, name))
    assert flow.phi.shape == (9, 7)
