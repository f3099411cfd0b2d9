"""Body freedom with the feedback, time-domain and unsteady-aerodynamics options (issue 10).

Body locked (x_f = z_f = theta_f = 0) must equal the cantilever model of issue 4 to round-off
with each option: the wingtip feedback (root locus versus a gain), the linear time response
and Theodorsen wing aerodynamics (R. T. Jones' lag states). The free model with lag states
must keep the quasi-steady static gains (C(0) = 1, Theodorsen 1935) and its free root locus
must start on the free airspeed sweep's roots.
"""

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from tiltrotor.aeroelastic import body_freedom as bf
from tiltrotor.aeroelastic import stability
from tiltrotor.dynamics import simulate
from tiltrotor.models.build_body import build_free_body_model
from tiltrotor.models.build_structure import build_whirl_flutter_model
from tiltrotor.models.loader import load_aircraft

SPEEDS = np.array([60.0, 150.0, 250.0])
GAINS = {"wcd": -0.02, "psd": 0.1, "usdd": 0.001}


@pytest.fixture(scope="module")
def aircraft():
    return load_aircraft("nasu-tm88315")


@pytest.fixture(scope="module", params=["quasi-steady", "theodorsen"])
def pair(request, aircraft):
    """(free model without trim, cantilever model) with the same wing aerodynamics."""
    aero = request.param
    return (build_free_body_model(aircraft, trim=False, aerodynamics=aero),
            build_whirl_flutter_model(aircraft, aerodynamics=aero))


def _match(a, b):
    cost = np.abs(a[:, None] - b[None, :])
    r, c = linear_sum_assignment(cost)
    return float(np.max(cost[r, c]))


@pytest.mark.parametrize("gains", [None, GAINS])
def test_locked_equals_cantilever_with_feedback_and_aerodynamics(pair, gains):
    free, cantilever = pair
    A, A0 = free.locked_state_matrix(SPEEDS, gains), cantilever.state_matrix(SPEEDS, gains)
    assert A.shape == A0.shape
    for p in range(SPEEDS.size):
        lam0 = np.linalg.eigvals(A0[p])
        assert _match(np.linalg.eigvals(A[p]), lam0) <= 1e-9 * np.max(np.abs(lam0))


def test_locked_root_locus_equals_cantilever(pair):
    free, cantilever = pair
    values = np.linspace(0.0, -0.05, 6)
    gs = stability.gain_sweep(lambda g: free.locked_state_matrix([150.0], {"wcd": g})[0], values, "wcd", 150.0)
    gs0 = stability.model_gain_sweep(cantilever, 150.0, "wcd", values)
    for p in range(values.size):
        lam0 = gs0.sweep.eigenvalues[p]
        assert _match(gs.sweep.eigenvalues[p], lam0) <= 1e-9 * np.max(np.abs(lam0))


def test_locked_time_response_equals_cantilever(pair):
    free, cantilever = pair
    lm = free.locked_linear_models([150.0], GAINS)[0]
    lm0 = cantilever.linear_model(150.0, GAINS)
    assert lm.state_names == lm0.state_names and lm.output_names == lm0.output_names
    x0 = np.zeros(lm.n_states)
    x0[lm.state_names.index("wing chord 1")] = 0.01
    t = np.arange(201) * 0.01
    y, y0 = (simulate(m, x0, t, method="expm").outputs for m in (lm, lm0))
    assert np.max(np.abs(y - y0)) <= 1e-9 * np.max(np.abs(y0))


def test_free_time_response_keeps_surge_and_heave_as_displacements(aircraft):
    free = build_free_body_model(aircraft)
    lm = free.linear_model(150.0, GAINS)
    lam = np.sort_complex(np.linalg.eigvals(lm.A))
    red = np.linalg.eigvals(free.reduced_state_matrix([150.0], GAINS)[0])
    # the full state adds exactly the two ignorable zero roots to the reduced ones
    assert np.sum(np.abs(lam) < 1e-8) == 2
    assert _match(lam[np.abs(lam) >= 1e-8], red) <= 1e-8 * np.max(np.abs(red))
    tr = stability.model_time_response(free, 150.0, GAINS, {"body pitch": 0.01}, 2.0, 0.01)
    assert np.all(np.isfinite(tr.outputs))


def test_theodorsen_keeps_the_static_gains(aircraft):
    # C(k = 0) = 1: the lag states change the dynamics, not the steady response to a constant input
    qs = build_free_body_model(aircraft, aerodynamics="quasi-steady").reduced_models([150.0])[0]
    th = build_free_body_model(aircraft, aerodynamics="theodorsen").reduced_models([150.0])[0]
    assert th.n_states > qs.n_states
    for inp in ("gust_w", "elevator", "collective"):
        i = bf.INPUTS.index(inp)
        outs = [bf.OUTPUTS.index(out) for out in ("pitch", "tip_beam", "root_bending")]
        g = np.array([[float(-m.C[o] @ np.linalg.solve(m.A, m.B[:, i])) for o in outs] for m in (qs, th)])
        # a gain that is zero by structure comes out as round-off of the solve (a few 1e-12 with numpy 2.4):
        # bound it by the input's largest gain, not absolutely
        scale = max(1.0, float(np.max(np.abs(g[0]))))
        np.testing.assert_allclose(g[1], g[0], rtol=1e-8, atol=1e-10 * scale)


def test_theodorsen_gust_reaches_the_lag_states(aircraft):
    th = build_free_body_model(aircraft, aerodynamics="theodorsen").reduced_models([150.0])[0]
    i = bf.INPUTS.index("gust_w")
    lag = [k for k, nm in enumerate(th.state_names) if nm.startswith("wing lag state")]
    assert np.max(np.abs(th.B[lag, i])) > 0


def test_free_root_locus_starts_on_the_airspeed_sweep(aircraft):
    free = build_free_body_model(aircraft)
    values = np.linspace(0.0, -0.05, 5)
    gs = bf.free_gain_sweep(free, 150.0, "wcd", values)
    sweep = bf.free_flutter_sweep(free, [150.0])
    assert _match(gs.sweep.eigenvalues[0], sweep.sweep.eigenvalues[0]) <= 1e-9 * np.max(np.abs(gs.sweep.eigenvalues))
    assert "short period" in gs.sweep.labels and "phugoid" in gs.sweep.labels
    assert gs.to_dict()["stable_gain_range"] is not None
