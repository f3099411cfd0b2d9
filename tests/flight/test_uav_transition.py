"""Hover-to-cruise transition of the tiltrotor UAV (tiltrotor.analysis.transition, docs/uav-flight.md sec. 5).

Closed forms: the rate-limited nacelle servo and the input saturation. Cross-checks: the closed
loop's equilibrium at both ends of the schedule is the trim of that point (derivatives zero, the
linearised closed loop stable), the flown transition ends on the cruise trim, the closed loop's
numerical linearisation equals A - B K of the schedule's design, and the Runge-Kutta step of the
transition is converged (0.05 s against 0.025 s). Failures: a trim on the schedule that fails and
a departure both raise ConvergenceError (exit 3), a model without limits InputError (exit 2).
"""

from __future__ import annotations

import numpy as np
import pytest

from tiltrotor.analysis import transition as tr
from tiltrotor.dynamics.solve import rk4_step
from tiltrotor.errors import ConvergenceError, InputError
from tiltrotor.models.loader import load_aircraft


@pytest.fixture(scope="module")
def uav():
    return load_aircraft("tiltrotor-uav")


@pytest.fixture(scope="module")
def schedule(uav):
    return tr.transition_schedule(uav)


@pytest.fixture(scope="module")
def to_cruise(uav, schedule):
    return tr.fly_transition(uav, "cruise", schedule=schedule)


def test_nacelle_servo_step_is_a_ramp_then_an_exponential():
    """beta_dot = sat_r(k (beta_c - beta)): ramp at r until the error is r/k at t1 = (D - r/k)/r, then
    D - (r/k) exp(-k (t - t1)) (closed form of the rate-limited first-order servo)."""
    r, k, D = np.radians(7.5), 2.0, np.radians(90.0)
    assert tr.nacelle_rate(D, 0.0, r, k) == r and tr.nacelle_rate(-D, 0.0, r, k) == -r
    assert tr.nacelle_rate(0.01, 0.0, r, k) == pytest.approx(2.0 * 0.01, rel=1e-15)
    t1 = (D - r / k) / r
    h, b, t = 1e-3, 0.0, 0.0
    f = lambda t, y: np.array([tr.nacelle_rate(D, y[0], r, k)])
    y = np.array([0.0])
    times = np.arange(1, 16001) * h
    for tt in times:
        y = rk4_step(f, tt - h, y, h)
        exact = r * tt if tt <= t1 else D - (r / k) * np.exp(-k * (tt - t1))
        assert y[0] == pytest.approx(exact, abs=1e-6), tt


def test_saturation_clips_each_control_to_its_limits(uav, schedule):
    """saturate() is np.clip; the loop's controls are the unsaturated law u_s - K e inside the limits and the
    limit itself outside."""
    low, high = np.array([0.0, -1.0, -2.0, -3.0]), np.array([1.0, 1.0, 2.0, 3.0])
    np.testing.assert_array_equal(tr.saturate([-5.0, 0.5, 9.0, -3.0], low, high), [0.0, 0.5, 2.0, -3.0])
    lim = tr.control_limits(uav)
    np.testing.assert_allclose(np.degrees(lim["low"]), [0.0, -30.0, -30.0, -30.0])
    np.testing.assert_allclose(np.degrees(lim["high"]), [40.0, 30.0, 30.0, 30.0])
    assert np.degrees(lim["nacelle_rate"]) == pytest.approx(7.5)
    loop = tr.TransitionLoop(schedule, lim, lambda t: 0.0)
    x = np.concatenate([schedule.x_trim[0], [0.0]])
    x[7] += np.radians(1.0)                        # a small pitch error: inside the limits
    K, xs, us = schedule.at(0.0)
    e = x[:12] - xs
    np.testing.assert_allclose(loop.controls(x), us[:4] - K @ e, atol=1e-15)
    x[7] += np.radians(80.0)                       # a huge one: the longitudinal control at its limit
    u = loop.controls(x)
    raw = us[:4] - K @ (x[:12] - xs)
    sat = (raw < lim["low"]) | (raw > lim["high"])
    assert sat.any()
    np.testing.assert_array_equal(u[sat], np.clip(raw, lim["low"], lim["high"])[sat])


@pytest.mark.parametrize("end", [0, -1], ids=["hover", "cruise"])
def test_closed_loop_equilibrium_at_the_ends_is_the_trim(uav, schedule, end):
    """At the schedule's hover and cruise points the trim is the closed loop's equilibrium (x_dot ~ 0 with the
    nacelle command held there), the controls are the trim's, and the linearised closed loop equals
    A - B K of the design there (central differences) and is stable."""
    loop = tr.TransitionLoop(schedule, tr.control_limits(uav), lambda t: float(schedule.nacelle[end]))
    x = np.concatenate([schedule.x_trim[end], [schedule.nacelle[end]]])
    xd = loop.derivatives(0.0, x)
    assert np.max(np.abs(xd[:6])) < 1e-7, xd
    np.testing.assert_allclose(loop.controls(x), schedule.u_trim[end][:4], atol=1e-14)
    cols = []
    for i in range(13):                                    # central differences of the closed loop
        h = 1e-6 * max(1.0, abs(x[i]))
        e = np.zeros(13)
        e[i] = h
        cols.append((loop.derivatives(0.0, x + e) - loop.derivatives(0.0, x - e)) / (2.0 * h))
    a_loop = np.stack(cols, 1)
    open_loop = schedule.linear[end]
    acl = open_loop.A - open_loop.B[:, :4] @ schedule.gain[end]
    np.testing.assert_allclose(a_loop[:12, :12], acl, atol=2e-4 * np.max(np.abs(acl)))
    ev = np.linalg.eigvals(a_loop)
    assert np.max(ev.real) < 1e-6, ev        # x, y (and heading-free drift) neutral, the rest stable


def test_transition_to_cruise_ends_on_the_cruise_trim(to_cruise, schedule):
    """The flown transition settles on the cruise trim of the schedule (speed, pitch, controls) within
    0.01 m/s, 0.01 deg, 0.02 deg, without departing or saturating, within 1 m of its altitude."""
    r = to_cruise
    assert r.converged
    tr_end = schedule.trims[-1]
    assert r.speed[-1] == pytest.approx(tr_end.speed_m_s, abs=0.01)
    assert np.degrees(r.states[-1, 7]) == pytest.approx(np.degrees(tr_end.pitch_attitude), abs=0.01)
    np.testing.assert_allclose(np.degrees(r.controls[-1]), np.degrees(schedule.u_trim[-1][:4]), atol=0.02)
    assert np.degrees(r.states[-1, 12]) == pytest.approx(90.0, abs=1e-3)
    s = r.summary()
    assert s["max_altitude_deviation_m"] < 1.0 and s["max_roll_deg"] < 0.01      # symmetric manoeuvre
    assert s["max_pitch_deg"] < 15.0
    rate = np.degrees(np.diff(r.states[:, 12]) / np.diff(r.time))
    assert np.max(np.abs(rate)) <= 7.5 + 1e-9                    # the nacelle rate limit holds


def test_runge_kutta_step_converged(uav, schedule):
    """The first 6 s of a fast (1.5 m/s^2) transition at 0.05 s and at 0.025 s agree to 1e-3 m/s, 1e-3 m and
    0.01 deg: 0.05 s is converged for the closed loop (fastest root about 26 1/s, |lambda| h = 1.3)."""
    runs = [tr.fly_transition(uav, "cruise", schedule=schedule, acceleration=1.5, step=h, record=0.1,
                              duration=6.0) for h in (0.05, 0.025)]
    a, b = runs
    assert np.max(np.abs(a.speed - b.speed)) < 1e-3
    assert np.max(np.abs(a.altitude - b.altitude)) < 1e-3
    assert np.degrees(np.max(np.abs(a.states[:, 7] - b.states[:, 7]))) < 0.01
    assert np.max(a.speed) > 4.0                   # the aircraft did accelerate in the compared window


def test_schedule_fastest_roots(schedule):
    """The Bryson maxima keep every closed-loop root of the schedule under 30 1/s and in the left half plane."""
    for p in schedule.poles:
        assert np.max(np.abs(p)) < 30.0 and np.max(p.real) < 0.0


def test_failed_schedule_trim_is_a_convergence_error(uav):
    with pytest.raises(ConvergenceError, match="mast angle 90 deg, 2 m/s"):
        tr.transition_schedule(uav, points=((0.0, 0.0), (90.0, 2.0)))


def test_departure_is_a_convergence_error(uav, schedule):
    """With the collective limited to 5 deg the aircraft cannot hover: it departs, ConvergenceError (exit 3)."""
    import dataclasses

    spec = uav.spec
    ctl = spec.airframe.controls.model_copy(update={"collective_limits_deg": [0.0, 5.0]})
    from tiltrotor.models.build import build_aircraft

    weak = build_aircraft(spec.model_copy(update={"airframe": spec.airframe.model_copy(update={"controls": ctl})}),
                          uav.source)
    assert dataclasses.is_dataclass(weak)
    with pytest.raises(ConvergenceError, match="departed"):
        tr.fly_transition(weak, "cruise", schedule=schedule)


def test_model_without_limits_is_an_input_error():
    with pytest.raises(InputError, match="nacelle_rate_limit_deg_s"):
        tr.fly_transition(load_aircraft("coaxial-tiltrotor"))


def test_inertia_moves_with_the_nacelles_as_the_sizing_says(uav):
    """Parallel-axis shift of the two 0.3215 kg nacelles (c.g. 0.06 m up the mast): helicopter mode is the model
    file's inertia; airplane mode reproduces the sizing's own airplane-mode estimate (its component model,
    tiltrotor.sizing.design) to 2e-4 kg m^2 (the model file's 4-digit rounding), and the c.g. shift implied is
    the model file's cg_travel (15.87 mm forward and down)."""
    from tiltrotor.models.sizing_requirements import load_requirements
    from tiltrotor.sizing.design import size_aircraft

    i0, i90 = tr.nacelle_inertia(uav, 0.0), tr.nacelle_inertia(uav, np.pi / 2)
    np.testing.assert_allclose(np.diag(i0), [0.2371, 0.1154, 0.3285], atol=1e-12)
    assert -i0[0, 2] == pytest.approx(0.0008466, abs=1e-12)
    sized = size_aircraft(load_requirements("uav-requirements")[0]).inertia_airplane
    expected = [sized[k] for k in ("xx", "yy", "zz")]
    np.testing.assert_allclose(np.diag(i90), expected, atol=2e-4)
    assert -i90[0, 2] == pytest.approx(sized["xz"], abs=2e-5)     # the product of inertia changes sign
    np.testing.assert_allclose(i90, i90.T, atol=1e-15)
    m = sum(n[0] for n in uav.airframe.nacelles)
    d = uav.airframe.nacelles[0][2]
    shift = m * d / uav.airframe.gross_mass           # forward and down, from the nacelle point masses
    np.testing.assert_allclose(uav.airframe.cg_travel, [shift, 0.0, shift], atol=1e-5)


def test_schedule_trims_are_the_trim_commands_on_the_rotor_speed_schedule(uav, schedule):
    """Each schedule trim is ``tiltrotor trim``'s (trim_aircraft: the aircraft rebuilt at the scheduled rotor
    speed, models.build.scheduled_aircraft) from the same neighbour, to 1e-9 (cross-check; the schedule's
    vehicle turns its rotors at Omega(mast angle) continuously), and the flight model of the schedule turns the
    rotors at 572.7 rad/s in hover and 400.9 rad/s (rotor_speed_airplane) in cruise."""
    from tiltrotor.analysis.trim import trim_aircraft
    from tiltrotor.models.build import rotor_speed_schedule

    guess = None
    for beta, v, t in zip(schedule.nacelle, schedule.speed, schedule.trims):
        ref = trim_aircraft(uav, float(v), float(beta), initial=guess, tol=1e-11)
        guess = ref.unknowns
        np.testing.assert_allclose(t.unknowns, ref.unknowns, rtol=1e-9, atol=1e-12)
        assert t.power_W == pytest.approx(ref.power_W, rel=1e-9)
        for name, rotor in t.rotors.items():
            assert rotor["rotor_speed_rad_s"] == pytest.approx(rotor_speed_schedule(uav, float(beta))[name], rel=1e-15)
    speeds = [schedule.model.rotor_speeds(u) for u in (schedule.u_trim[0], schedule.u_trim[-1])]
    np.testing.assert_allclose(speeds, [[572.7, 572.7], [400.9, 400.9]], rtol=1e-15)


def test_transition_cruise_power_is_the_trim_commands_cruise_power(to_cruise, schedule):
    """The transition's cruise power is ``tiltrotor trim tiltrotor-uav --speed 18 --mast-angle-deg 90``'s
    71.44 W (cross-check, no published number; it was 128.6 W with the rotor at its hover speed): the flight
    model's power at the scheduled cruise trim to 1e-9, and the flown end state's within 0.005 W (the loop
    is still settling 8 s after the ramp: speed 3e-5 m/s and altitude 1e-4 m off the trim, 2e-3 W)."""
    from tiltrotor.analysis.trim import trim_aircraft

    cruise = trim_aircraft(load_aircraft("tiltrotor-uav"), 18.0, np.pi / 2)
    assert cruise.power_W == pytest.approx(71.44, abs=0.01)
    at_trim = float(np.ravel(schedule.model.loads(0.0, schedule.x_trim[-1], schedule.u_trim[-1])["power"])[0])
    assert at_trim == pytest.approx(cruise.power_W, rel=1e-9)
    assert to_cruise.power[-1] == pytest.approx(cruise.power_W, abs=0.005)
