"""One rotor batch for the two wingtip proprotors (Vehicle.masts_alike, flight.rotors.alike_masts_loads).

Cross-check: the loads of the stacked batch equal those of one rotor batch per mast to round-off, in the
steady trim (no body rates), with body rates and accelerations (hub motion mirrored per row's sense of
rotation), and with flap rates and first-harmonic inflow states (dynamic flapping, Pitt-Peters). A model
whose masts differ (a helicopter's main and tail rotor) keeps one batch per mast.
"""

from __future__ import annotations

import numpy as np
import pytest

from tiltrotor.analysis.trim import vehicle_of
from tiltrotor.models.loader import load_aircraft


@pytest.fixture(scope="module")
def vehicle():
    return vehicle_of(load_aircraft("tiltrotor-uav"), ())


def _both(v, *args, **kw):
    try:
        v.__dict__["_masts_alike"] = True
        a = v.loads(*args, **kw)
        v.__dict__["_masts_alike"] = False
        b = v.loads(*args, **kw)
    finally:
        v.__dict__.pop("_masts_alike", None)
    return a, b


@pytest.mark.parametrize("motion", ["steady", "rates", "dynamic"])
def test_stacked_batch_equals_one_batch_per_mast(vehicle, motion):
    v, rng, b = vehicle, np.random.default_rng(3), 5
    assert v.masts_alike
    nz = len(v.rotor_state_names)
    z = np.tile([0.05, 0.01, -0.01, 0.06], nz // 4)[None] + 1e-3 * rng.standard_normal((b, nz))
    controls = 0.2 + 0.01 * rng.standard_normal((b, len(v.control_names)))
    v_body = np.array([-12.0, 0.5, -1.0]) + 0.1 * rng.standard_normal((b, 3))
    kw = {"gravity": False}
    if motion != "steady":
        kw.update(body_rates=0.1 * rng.standard_normal((b, 3)), body_accelerations=0.5 * rng.standard_normal((b, 3)))
    if motion == "dynamic":
        kw.update(flap_rates=0.01 * rng.standard_normal((b, 3 * len(v.masts))),
                  inflow_harmonics=0.01 * rng.standard_normal((b, 2 * len(v.masts))))
    a, ref = _both(v, controls, z, v_body, np.radians(40.0), **kw)
    for key in ("force", "moment", "rotor_residual", "power"):
        np.testing.assert_allclose(a[key], ref[key], rtol=1e-13, atol=1e-13 * np.max(np.abs(ref[key])))
    if motion == "dynamic":
        np.testing.assert_allclose(a["flap_accel"], ref["flap_accel"], rtol=1e-12, atol=1e-14)


def test_masts_of_different_rotors_keep_their_own_batches():
    v = vehicle_of(load_aircraft("bo105"), ())
    assert not v.masts_alike
