"""The exponential Euler integrator and the chord warm start of the quasi-static rotor solve.

Closed form: on a linear model whose Jacobian is the frozen one the
exponential Euler step is exact (Hochbruck & Ostermann, Acta Numerica 2010,
eq. 2.29), so it must reproduce the exact zero-order-hold discretisation
('expm') for an input that is constant over each step.

Cross-check: the 24-state helicopter (tests/data/bo105-flybar.toml, 10 m/s) on
the benchmark's lateral-cyclic doublet (2e-4 rad, 0.5-1.0 s up, 1.0-1.5 s down),
exponential Euler at 0.1 s against classical RK4 at 0.0025 s run segment by
segment (constant input on each, so that no RK4 stage straddles a switch),
and against RK4 at 0.01 s (the simulation's RK4 default, whose own error on
this doublet is about 1-2 % of the peaks: its last stage of the step ending at
a switch already sees the new input, and h |lambda| = 2.3 for the tail
rotor's coning mode). The chord warm start against the cold start: the same
root within the solver tolerance.
"""

from pathlib import Path

import numpy as np
import pytest

from tiltrotor.analysis.flight_dynamics import helicopter_24_state, simulate_aircraft
from tiltrotor.dynamics import LinearModel, simulate
from tiltrotor.errors import InputError
from tiltrotor.models.loader import load_aircraft

FLYBAR = Path(__file__).resolve().parents[1] / "data" / "bo105-flybar.toml"
STATES = ("p", "q", "r", "phi", "theta", "psi")
AMPLITUDE = 2e-4
DURATION = 2.0


@pytest.fixture(scope="module")
def heli():
    return helicopter_24_state(load_aircraft(str(FLYBAR)), 10.0)


def doublet(res):
    k = list(res.linear.input_names).index("cyclic_sin")

    def du(t):
        d = np.zeros(res.u0.size)
        d[k] = AMPLITUDE * (1.0 if 0.5 <= t < 1.0 else (-1.0 if 1.0 <= t < 1.5 else 0.0))
        return d
    return du


def segment_reference(res, duration, h=0.0025, dt=0.02):
    """RK4 at step h with the doublet's constant input on each segment between its switches: (times, states)."""
    du, x = doublet(res), res.x0.copy()
    edges = [0.0, 0.5, 1.0, 1.5, duration]
    times, states = [], []
    model = res.model
    model.warm_start = "chord"
    try:
        for a, b in zip(edges[:-1], edges[1:]):
            t = a + dt * np.arange(int(round((b - a) / dt)) + 1)
            r = simulate(model, x, t, u=res.u0 + du(0.5 * (a + b)), method="rk4", substeps=int(round(dt / h)))
            times.append(t[:-1])
            states.append(r.states[:-1])
            x = r.states[-1]
    finally:
        model.warm_start = True
    return np.concatenate(times + [[duration]]), np.concatenate(states + [x[None]])


def peak_errors(hist, times, states, x0, names):
    """Peak |error| at the times both have over the reference's peak deviation from the trim, per state of STATES."""
    k = np.minimum(np.searchsorted(times, hist.times - 1e-9), times.size - 1)
    common = np.abs(times[k] - hist.times) < 1e-9
    assert np.count_nonzero(common) >= 10
    out = {}
    for s in STATES:
        j = names.index(s)
        err = np.abs(hist.states[common, j] - states[k[common], j])
        out[s] = float(np.max(err) / np.max(np.abs(states[:, j] - x0[j])))
    return out


def test_exponential_euler_is_exact_on_a_linear_model():
    """Closed form: a lightly damped oscillator and a fast mode, step input on the grid, against 'expm'."""
    a = np.array([[0.0, 1.0, 0.0], [-4.0, -0.2, 0.5], [0.0, 0.0, -300.0]])
    b = np.array([[0.0], [1.0], [50.0]])
    lin = LinearModel(a, b, np.eye(3), np.zeros((3, 1)), ("x", "v", "f"), ("u",), ("x", "v", "f"))
    t = np.arange(0.0, 5.0 + 1e-9, 0.1)
    u = lambda tt: np.array([1.0 if 1.0 <= tt < 2.0 else 0.0])    # noqa: E731
    ref = simulate(lin, [0.1, 0.0, 0.0], t, u=np.array([u(tt) for tt in t]), method="expm")
    exp = simulate(lin, [0.1, 0.0, 0.0], t, u=u, method="exponential", jacobian=a)
    assert np.max(np.abs(exp.states - ref.states)) < 1e-12


def test_dense_output_is_exact_on_a_linear_model():
    """Closed form: steps of 0.5 s with outputs every 0.1 s from the step's continuous form, against 'expm'."""
    a = np.array([[0.0, 1.0], [-9.0, -0.3]])
    b = np.array([[0.0], [1.0]])
    lin = LinearModel(a, b, np.eye(2), np.zeros((2, 1)), ("x", "v"), ("u",), ("x", "v"))
    t = np.arange(0.0, 4.0 + 1e-9, 0.1)
    u = lambda tt: np.array([1.0 if 1.0 <= tt < 2.5 else 0.0])    # noqa: E731
    ref = simulate(lin, [0.2, 0.0], t, u=np.array([u(tt) for tt in t]), method="expm")
    exp = simulate(lin, [0.2, 0.0], t, u=u, method="exponential", jacobian=a, outputs_per_step=5)
    assert np.max(np.abs(exp.states - ref.states)) < 1e-12
    with pytest.raises(InputError, match="outputs_per_step"):
        simulate(lin, [0.2, 0.0], t, u=u, method="exponential", jacobian=a, outputs_per_step=5, substeps=2)


def test_exponential_needs_a_jacobian():
    lin = LinearModel(-np.eye(2), np.zeros((2, 1)), np.eye(2), np.zeros((2, 1)), ("a", "b"), ("u",), ("a", "b"))
    with pytest.raises(InputError, match="jacobian"):
        simulate(lin, [1.0, 0.0], [0.0, 0.1], method="exponential")
    with pytest.raises(InputError, match="jacobian"):
        simulate(lin, [1.0, 0.0], [0.0, 0.1], method="exponential", jacobian=np.eye(3))


def test_exponential_euler_against_rk4_on_the_benchmark_doublet(heli):
    """Cross-check on the 24-state helicopter: peak errors over each state's peak deviation.

    Measured (2 s): against the segment-wise RK4 at 0.0025 s below 1e-3 (10 s,
    docs/flight-dynamics.md: 2e-5 .. 6e-4); RK4 at 0.01 s itself differs from
    that reference by 0.4-1.7 %.
    """
    names = list(heli.model.state_names)
    t_ref, x_ref = segment_reference(heli, DURATION)
    exp = simulate_aircraft(heli, DURATION, inputs=doublet(heli), dt=0.1, substeps=1, method="exponential")
    assert exp.metadata["integrator"] == "exponential"
    err = peak_errors(exp, t_ref, x_ref, heli.x0, names)
    assert max(err.values()) < 5e-3, err
    rk4 = simulate_aircraft(heli, DURATION, inputs=doublet(heli), dt=0.02, substeps=2)
    err_rk4 = peak_errors(rk4, t_ref, x_ref, heli.x0, names)
    assert max(err_rk4.values()) < 0.03, err_rk4
    # the exponential run against RK4 at 0.01 s: within RK4's own error plus its own
    against = peak_errors(exp, rk4.times, rk4.states, heli.x0, names)
    assert max(against.values()) < 0.03, against
    # steps of 0.25 s (the doublet's switches on the grid) with outputs every 0.05 s
    long = simulate_aircraft(heli, DURATION, inputs=doublet(heli), dt=0.05, step=0.25, method="exponential")
    err_long = peak_errors(long, t_ref, x_ref, heli.x0, names)
    assert max(err_long.values()) < 1e-2, err_long
    # a looser rotor tolerance (the simulation's option) moves the response by far less than the integrator error
    loose = simulate_aircraft(heli, DURATION, inputs=doublet(heli), dt=0.1, substeps=1, method="exponential",
                              rotor_tol=1e-9)
    moved = peak_errors(loose, exp.times, exp.states, heli.x0, names)
    assert max(moved.values()) < 1e-5, moved
    assert heli.model.rotor_tol == 1e-13 and heli.model.warm_start is True        # restored


def test_chord_warm_start_finds_the_same_root(heli):
    """Derivatives with the chord warm start equal the cold start's within the rotor tolerance."""
    m, rng = heli.model, np.random.default_rng(1)
    scale = np.maximum(np.abs(heli.x0), 1e-2)
    xs = [heli.x0 + 1e-3 * scale * rng.standard_normal(heli.x0.size) for _ in range(6)]
    try:
        m.warm_start = False
        cold = [m.derivatives(0.0, x, heli.u0) for x in xs]
        m.warm_start = "chord"
        chord = [m.derivatives(0.0, x, heli.u0) for x in xs]
    finally:
        m.warm_start = True
    f_scale = np.maximum(np.max(np.abs(cold), axis=0), 1.0)
    assert np.max(np.abs(np.array(chord) - np.array(cold)) / f_scale) < 1e-9


def test_speculative_rotor_newton_finds_the_same_root_in_fewer_calls(heli):
    """rotor_newton='speculative' (trial point and Jacobian columns in one batch): the derivatives equal the
    sequential Newton's to 1e-12 of their scale (the same iterates), in fewer vehicle evaluations."""
    from tiltrotor.flight.vehicle import Vehicle

    m, rng = heli.model, np.random.default_rng(2)
    scale = np.maximum(np.abs(heli.x0), 1e-2)
    xs = [heli.x0 + 1e-3 * scale * rng.standard_normal(heli.x0.size) for _ in range(4)]
    calls = {"n": 0}
    orig = Vehicle.loads

    def counted(self, *a, **k):
        calls["n"] += 1
        return orig(self, *a, **k)

    out = {}
    try:
        Vehicle.loads = counted
        for mode in ("sequential", "speculative"):
            m.rotor_newton, m.warm_start, calls["n"] = mode, False, 0
            out[mode] = ([m.derivatives(0.0, x, heli.u0) for x in xs], calls["n"])
    finally:
        Vehicle.loads, m.rotor_newton, m.warm_start = orig, "sequential", True
    f_scale = np.maximum(np.max(np.abs(out["sequential"][0]), axis=0), 1.0)
    assert np.max(np.abs(np.array(out["speculative"][0]) - np.array(out["sequential"][0])) / f_scale) < 1e-12
    assert out["speculative"][1] < out["sequential"][1]


def test_bad_rotor_newton_is_an_input_error(heli):
    from tiltrotor.flight.dynamic_model import FlightDynamicsModel

    with pytest.raises(InputError, match="rotor_newton"):
        FlightDynamicsModel(heli.model.vehicle, heli.model.inertia, rotor_newton="fast")


def test_bad_simulation_options(heli):
    with pytest.raises(InputError, match="method"):
        simulate_aircraft(heli, 0.1, method="euler")
    with pytest.raises(InputError, match="warm_start"):
        simulate_aircraft(heli, 0.1, warm_start="maybe")
    with pytest.raises(InputError, match="rotor_tol"):
        simulate_aircraft(heli, 0.1, rotor_tol=0.5)
    with pytest.raises(InputError, match="step"):
        simulate_aircraft(heli, 0.5, dt=0.02, step=0.25, method="exponential")
    with pytest.raises(InputError, match="step"):
        simulate_aircraft(heli, 0.5, dt=0.05, step=0.25)
