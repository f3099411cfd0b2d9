"""The whirl-flutter trim's cheaper Newton: the same collectives as before, fewer and lighter evaluations."""

import numpy as np
import pytest

from tiltrotor.aero.section import section_forces
from tiltrotor.aeroelastic import trim
from tiltrotor.aeroelastic.trim import axial_trim_collective
from tiltrotor.models.build_structure import build_whirl_flutter_model
from tiltrotor.models.loader import load_aircraft
from tiltrotor.numerics import newton_elementwise, newton_elementwise_active


@pytest.fixture(scope="module")
def tm():
    model = build_whirl_flutter_model(load_aircraft("nasu-tm88315", ["wing.stiffness_scale=0.125"]))
    b = model.blades
    lift = b.lifting
    kw = dict(r=b.r[lift], weight=b.weight[lift], chord=b.chord[lift], twist=b.twist[lift], blades=b.blades,
              rotor_speed=b.rotor_speed, airfoil=b.airfoil, density=model.density,
              speed_of_sound=model.speed_of_sound, radius=b.radius)
    V = np.linspace(0.2, 1.8, 300) * b.rotor_speed * b.radius      # includes speeds with stalled sections
    return model, V, kw


def every_speed_every_iterate(V, thrust, r, weight, chord, twist, blades, rotor_speed, airfoil, density,
                              speed_of_sound, radius, tol=1e-9, iterations=40):
    """The trim as it was: section_forces at every speed at every iterate (newton_elementwise)."""
    ut = np.broadcast_to(rotor_speed * r, (V.size, r.size))
    up = np.broadcast_to(V[:, None], ut.shape)
    theta0 = np.arctan2(V, 0.75 * rotor_speed * radius) - np.interp(0.75 * radius, r, twist)

    def residual(theta0):
        sf = section_forces(ut, up, theta0[:, None] + twist, chord, density, speed_of_sound, airfoil,
                            derivatives="theta")
        return blades * np.sum(weight * sf.normal, axis=1) - thrust, blades * np.sum(weight * sf.d_normal[2], axis=1)

    theta0, _, ok = newton_elementwise(residual, theta0, tol * np.maximum(thrust, 1.0), iterations, max_step=0.2)
    return np.where(ok, theta0, np.nan)


def test_trim_equals_every_speed_at_every_iterate_bit_for_bit(tm):
    model, V, kw = tm
    thrust = model.trim_thrust(V)
    np.testing.assert_array_equal(axial_trim_collective(V, thrust, **kw), every_speed_every_iterate(V, thrust, **kw))


def test_trim_blocks_do_not_change_the_collectives(tm, monkeypatch):
    model, V, kw = tm
    thrust = model.trim_thrust(V)
    one_block = axial_trim_collective(V, thrust, **kw)
    monkeypatch.setattr(trim, "_BLOCK_POINTS", 37 * kw["r"].size)      # blocks of 37 speeds, the last shorter
    np.testing.assert_array_equal(axial_trim_collective(V, thrust, **kw), one_block)


def test_trim_evaluates_fewer_speed_points_than_every_speed_at_every_iterate(tm, monkeypatch):
    model, V, kw = tm
    sizes = []
    real = trim.newton_elementwise_active

    def counting(fun, *a, **k):
        return real(lambda x, i: sizes.append(i.size) or fun(x, i), *a, **k)

    monkeypatch.setattr(trim, "newton_elementwise_active", counting)
    axial_trim_collective(V, model.trim_thrust(V), **kw)
    # every speed at the first two iterates (start, then the check of the first step), then only those
    # whose collective still moves: the stalled-section speeds
    assert sizes[:2] == [V.size, V.size]
    assert sum(sizes) < 0.7 * len(sizes) * V.size


def test_trim_is_the_closed_form_root_of_the_affine_thrust_below_stall():
    """Linear polar, no stall reached: T is affine in the collective, theta_0 = (T/N - T_0) / T_1."""
    from tiltrotor.aero.polar import LinearPolar

    polar = LinearPolar(5.73, 0.0, (0.0125, 0.0, 0.0), 10.0, prandtl_glauert=True)   # c_l,max out of reach
    r = np.linspace(0.8, 3.8, 30)
    w = np.full(r.size, r[1] - r[0])
    chord, twist, omega, N, rho, a = np.full(r.size, 0.35), np.radians(-30.0) * (r / 3.8 - 0.75), 40.4, 3, 1.225, 340.3
    V = np.array([60.0, 120.0, 200.0])
    T = np.array([2000.0, 5000.0, 9000.0])
    theta = axial_trim_collective(V, T, r=r, weight=w, chord=chord, twist=twist, blades=N, rotor_speed=omega,
                                  airfoil=polar, density=rho, speed_of_sound=a, radius=3.8, strict=True)
    ut, up = omega * r[None, :], V[:, None]
    u2 = ut**2 + up**2
    phi, beta = np.arctan2(up, ut), np.sqrt(1.0 - u2 / a**2)
    q = 0.5 * rho * chord * u2
    cp, sp = ut / np.sqrt(u2), up / np.sqrt(u2)
    slope = N * np.sum(w * q * polar.lift_slope / beta * cp, axis=1)                     # dT/dtheta_0
    at_zero = N * np.sum(w * q * (polar.lift_slope * (twist - phi) / beta * cp - 0.0125 * sp), axis=1)
    np.testing.assert_allclose(theta, (T - at_zero) / slope, rtol=1e-12)


def test_active_newton_equals_newton_elementwise_bit_for_bit():
    """A smooth root (cube), a kinked one (piecewise linear) and one that cannot converge in 6 steps."""
    c = np.array([2.0, 5.0, 0.3, 7.0, -4.0])

    def f_all(x):
        kink = np.where(x > 1.0, 3.0 * (x - 1.0) + 1.0, x)           # slope 1, then 3 past x = 1
        f = np.where(np.arange(x.size) % 2 == 0, x**3 - c, kink - c)
        df = np.where(np.arange(x.size) % 2 == 0, 3.0 * x**2, np.where(x > 1.0, 3.0, 1.0))
        return f, df

    def f_some(x, index):
        full = np.zeros(c.size)
        full[index] = x
        f, df = f_all(full)
        return f[index], df[index]

    converged = {}
    for iterations in (40, 6):
        ref = newton_elementwise(f_all, np.ones(c.size), 1e-12, iterations, max_step=2.0)
        got = newton_elementwise_active(f_some, np.ones(c.size), 1e-12, iterations, max_step=2.0)
        for a, b in zip(got, ref):
            np.testing.assert_array_equal(a, b)
        converged[iterations] = ref[2]
    assert np.all(converged[40]) and not np.all(converged[6])         # both outcomes covered
