"""The transition flown by the exponential Euler method (tiltrotor.analysis.transition, method='exponential').

Cross-checks: the closed-loop Jacobians the method builds from the schedule's linear models equal the
central differences of the closed loop's derivatives at the hover and cruise trims; with every control
saturated the feedback leaves them (closed form: the open loop); the end trims stay equilibria of the
exponential step; and the whole 32 s hover-to-cruise transition at steps of 0.1 and 0.2 s matches the
classical Runge-Kutta run at 0.025 s (the converged reference: 0.05 s and 0.025 s agree to 1e-3,
tests/flight/test_uav_transition.py). Bad options: InputError (exit 2).
"""

from __future__ import annotations

import numpy as np
import pytest

from tiltrotor.analysis import transition as tr
from tiltrotor.errors import InputError
from tiltrotor.models.loader import load_aircraft


@pytest.fixture(scope="module")
def uav():
    return load_aircraft("tiltrotor-uav")


@pytest.fixture(scope="module")
def schedule(uav):
    return tr.transition_schedule(uav)


@pytest.fixture(scope="module")
def reference(uav, schedule):
    """The converged classical Runge-Kutta transition, 0.025 s."""
    return tr.fly_transition(uav, "cruise", schedule=schedule, step=0.025)


def _loop(uav, schedule, end):
    return tr.TransitionLoop(schedule, tr.control_limits(uav), lambda t: float(schedule.nacelle[end]))


@pytest.mark.parametrize("end", [0, -1], ids=["hover", "cruise"])
def test_jacobian_equals_differences_of_the_closed_loop(uav, schedule, end):
    """J[:12, :13] of the stepper at the end trims equals central differences of loop.derivatives over the 12
    rigid-body states and the nacelle angle (one-sided into the schedule for the nacelle at its ends, where
    the schedule is clamped), to 2e-4 of its largest entry (the difference steps of the linearisation)."""
    loop = _loop(uav, schedule, end)
    x = np.concatenate([schedule.x_trim[end], [schedule.nacelle[end]]])
    stepper = tr._ExponentialStepper(loop, 0.2)
    jac = stepper.jacobian(end % schedule.nacelle.size, np.zeros(4, bool))
    cols = []
    for i in range(13):
        h = 1e-6 * max(1.0, abs(x[i]))
        e = np.zeros(13)
        e[i] = h
        if i == 12:                                    # into the schedule: forward at hover, backward at cruise
            s = 1.0 if end == 0 else -1.0
            cols.append(s * (loop.derivatives(0.0, x + s * e) - loop.derivatives(0.0, x)) / h)
        else:
            cols.append((loop.derivatives(0.0, x + e) - loop.derivatives(0.0, x - e)) / (2.0 * h))
    fd = np.stack(cols, 1)
    scale = np.max(np.abs(jac[:12]))
    np.testing.assert_allclose(jac[:12, :12], fd[:12, :12], atol=2e-4 * scale)
    np.testing.assert_allclose(jac[:12, 12], fd[:12, 12], atol=2e-3 * scale)
    assert np.all(jac[12] == 0.0)                      # the servo is integrated apart (a ramp in the step)


def test_saturated_controls_leave_the_feedback(uav, schedule):
    """With all four controls on a limit the Jacobian is the open loop's (A and the mast-angle column of B)."""
    stepper = tr._ExponentialStepper(_loop(uav, schedule, 0), 0.2)
    lin = schedule.linear[3]
    jac = stepper.jacobian(3, np.ones(4, bool))
    np.testing.assert_array_equal(jac[:12, :12], lin.A[:12, :12])
    np.testing.assert_array_equal(jac[:12, 12], lin.B[:, list(lin.input_names).index("mast_angle")])


@pytest.mark.parametrize("end", [0, -1], ids=["hover", "cruise"])
def test_end_trims_stay_equilibria_of_the_exponential_step(uav, schedule, end):
    """From the hover and the cruise trim with the nacelle command held there, one exponential step of 0.2 s
    moves the state by under 1e-8 (x_dot ~ 1e-9 there) but for the position (the flight speed times the step:
    north u cos(theta) + w sin(theta), no sideslip) and the nacelle by under 1e-15 rad."""
    loop = _loop(uav, schedule, end)
    x = np.concatenate([schedule.x_trim[end], [schedule.nacelle[end]]])
    stepper = tr._ExponentialStepper(loop, 0.2)
    y = stepper.step(0.0, x)
    still = [0, 1, 2, 3, 4, 5, 6, 7, 8, 11]            # all but the position x, y
    assert np.max(np.abs(y[still] - x[still])) < 1e-8
    u, w, theta = x[0], x[2], x[7]
    np.testing.assert_allclose(y[9:11] - x[9:11], [0.2 * (u * np.cos(theta) + w * np.sin(theta)), 0.0], atol=1e-9)
    assert abs(y[12] - x[12]) < 1e-15


@pytest.mark.parametrize("step, tol", [(0.1, {"speed": 0.025, "pitch_deg": 0.08, "altitude": 0.02, "nacelle_deg": 1e-5}),
                                       (0.2, {"speed": 0.05, "pitch_deg": 0.15, "altitude": 0.04, "nacelle_deg": 1e-5})],
                         ids=["0.1s", "0.2s"])
def test_exponential_transition_matches_runge_kutta(uav, schedule, reference, step, tol):
    """The full hover-to-cruise transition (0.75 m/s^2 ramp, 8 s to settle, 32 s) by exponential Euler at 0.1 and
    0.2 s against classical Runge-Kutta at 0.025 s, compared at the exponential run's output times.

    Measured differences (largest over the time history of speed, pitch, altitude, nacelle angle; then of the
    final speed, the largest altitude deviation and the largest pitch):

    * 0.1 s: 1.43e-2 m/s, 0.051 deg, 1.15e-2 m, 6e-15 deg; 4.8e-6 m/s, 5.8e-4 m, 0.033 deg;
    * 0.2 s: 2.86e-2 m/s, 0.107 deg, 2.34e-2 m, 1.3e-14 deg; 9.5e-6 m/s, 6.4e-4 m, 0.070 deg

    (first order in the step, as the method is; RK4 at 0.05 s differs from the reference by 6.7e-5 m/s and
    2.9e-4 deg, so RK4 stays the default). The nacelle angle is the reference's to round-off: the servo is
    integrated apart by RK4 substeps of at most 0.025 s, the reference's step. Tolerances: 1.4-2 times the
    measured differences.
    """
    r = tr.fly_transition(uav, "cruise", schedule=schedule, step=step, method="exponential")
    assert r.converged and r.summary()["integrator"] == "exponential"
    idx = np.searchsorted(np.round(reference.time, 6), np.round(r.time, 6))
    np.testing.assert_allclose(reference.time[idx], r.time, atol=1e-9)
    ref = lambda a: a[idx]
    assert np.max(np.abs(r.speed - ref(reference.speed))) < tol["speed"]
    assert np.degrees(np.max(np.abs(r.states[:, 7] - ref(reference.states[:, 7])))) < tol["pitch_deg"]
    assert np.max(np.abs(r.altitude - ref(reference.altitude))) < tol["altitude"]
    assert np.degrees(np.max(np.abs(r.states[:, 12] - ref(reference.states[:, 12])))) < tol["nacelle_deg"]
    a, b = r.summary(), reference.summary()
    assert abs(a["final_speed_m_s"] - b["final_speed_m_s"]) < 1e-3
    assert abs(a["max_altitude_deviation_m"] - b["max_altitude_deviation_m"]) < tol["altitude"]
    assert abs(a["max_pitch_deg"] - b["max_pitch_deg"]) < tol["pitch_deg"]
    # the recorded power is the step's own rotor solve at the recorded state (no extra solve): the same loads
    x, u = r.states[5], r.controls[5]
    p = float(np.ravel(schedule.model.loads(0.0, x[:12], np.concatenate([u, [x[12]]]))["power"])[0])
    assert r.power[5] == pytest.approx(p, rel=1e-9)


def test_unknown_integrator_is_an_input_error(uav, schedule):
    with pytest.raises(InputError, match="integrator"):
        tr.fly_transition(uav, "cruise", schedule=schedule, method="euler")


@pytest.mark.parametrize("step, tol", [(0.2, {"speed": 0.015, "pitch_deg": 0.11, "altitude": 0.013}),
                                       (0.5, {"speed": 0.05, "pitch_deg": 0.35, "altitude": 0.04})],
                         ids=["0.2s", "0.5s"])
def test_second_order_exponential_transition_matches_runge_kutta(uav, schedule, reference, step, tol):
    """The full transition by the second-order exponential method (``method='exponential2'``) at 0.2 s and at
    its CLI default 0.5 s against classical Runge-Kutta at 0.025 s, at the exponential run's output times.

    Measured on the rotor-speed schedule (largest over the time history of speed, pitch, altitude): 0.1 s:
    2.3e-3 m/s, 0.017 deg, 1.0e-3 m; 0.2 s: 8.2e-3 m/s, 0.061 deg, 4.9e-3 m; 0.4 s: 2.7e-2 m/s, 0.178 deg,
    1.4e-2 m; 0.5 s: 3.2e-2 m/s, 0.234 deg, 2.6e-2 m (second order; the pitch peaks where the nacelles pass
    the 75 deg schedule point, t = 23.2 s, where the pitch rate turns from -0.9 to +0.8 deg/s in 0.2 s).
    Tolerances 1.5-2.7 times these.
    """
    r = tr.fly_transition(uav, "cruise", schedule=schedule, step=step, method="exponential2", record=step)
    assert r.converged and r.summary()["integrator"] == "exponential2"
    idx = np.searchsorted(np.round(reference.time, 6), np.round(r.time, 6))
    np.testing.assert_allclose(reference.time[idx], r.time, atol=1e-9)
    assert np.max(np.abs(r.speed - reference.speed[idx])) < tol["speed"]
    assert np.degrees(np.max(np.abs(r.states[:, 7] - reference.states[idx, 7]))) < tol["pitch_deg"]
    assert np.max(np.abs(r.altitude - reference.altitude[idx])) < tol["altitude"]
    assert abs(r.summary()["final_speed_m_s"] - reference.summary()["final_speed_m_s"]) < 1e-3


def test_second_order_method_beats_exponential_euler_at_the_same_step(uav, schedule, reference):
    """At the same 0.2 s step the second-order method's errors are below exponential Euler's: speed 9.4e-3 against
    2.86e-2 m/s, altitude 8.5e-3 against 2.34e-2 m, pitch 0.072 against 0.107 deg (measured)."""
    runs = {m: tr.fly_transition(uav, "cruise", schedule=schedule, step=0.2, method=m, record=0.2)
            for m in ("exponential", "exponential2")}
    idx = np.searchsorted(np.round(reference.time, 6), np.round(runs["exponential"].time, 6))
    err = {m: (np.max(np.abs(r.speed - reference.speed[idx])), np.max(np.abs(r.altitude - reference.altitude[idx])),
               np.max(np.abs(r.states[:, 7] - reference.states[idx, 7]))) for m, r in runs.items()}
    assert err["exponential2"][0] < 0.5 * err["exponential"][0]
    assert err["exponential2"][1] < 0.5 * err["exponential"][1]
    assert err["exponential2"][2] < 0.8 * err["exponential"][2]


def test_transition_leaves_the_flight_models_rotor_solver_as_it_was(uav, schedule):
    """The flight runs the speculative rotor Newton (and an optional rotor tolerance) and restores both."""
    m = schedule.model
    before = (m.rotor_newton, m.rotor_tol)
    tr.fly_transition(uav, "cruise", schedule=schedule, step=0.4, method="exponential2", duration=2.0,
                      rotor_tol=1e-9)
    assert (m.rotor_newton, m.rotor_tol) == before


@pytest.mark.parametrize("bad", [0.0, -1e-9, 1.0, float("nan")])
def test_bad_rotor_tolerance_is_an_input_error(uav, schedule, bad):
    with pytest.raises(InputError, match="rotor_tol"):
        tr.fly_transition(uav, "cruise", schedule=schedule, method="exponential2", rotor_tol=bad)
