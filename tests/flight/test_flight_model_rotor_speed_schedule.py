"""The flight model flies the model file's rotor-speed schedule (docs/uav-flight.md sections 1 and 5).

Cross-checks: at mast angles on and between the nodes of the transition schedule, the flight model of
the UAV's own vehicle (rotors at Omega(mast angle), continuous) gives the loads, the state derivatives
and the trim of the aircraft rebuilt at the scheduled speed (``scheduled_aircraft``, the trim
command's path) to 1e-9 relative, with body rates, dynamic flapping and dynamic inflow (mean and
Pitt-Peters) too. A model without a schedule is unchanged by construction (tests/flight/test_rotor_speed_per_row.py).
"""

from __future__ import annotations

import numpy as np
import pytest

from tiltrotor.analysis.flight_dynamics import aircraft_inertia
from tiltrotor.analysis.trim import trim_aircraft, vehicle_of
from tiltrotor.flight.dynamic_model import FlightDynamicsModel
from tiltrotor.flight.trim import trim_vehicle
from tiltrotor.models.build import rotor_speed_schedule, scheduled_aircraft
from tiltrotor.models.loader import load_aircraft

UAV = load_aircraft("tiltrotor-uav")
INERTIA = aircraft_inertia(UAV)
#: (mast angle [deg], speed [m/s]): hover, two nodes of the transition schedule and one between (52.5 deg)
POINTS = ((0.0, 0.0), (45.0, 14.0), (52.5, 14.75), (90.0, 18.0))


def _models(beta, trim, **kw):
    """(continuous-schedule model, rebuilt-aircraft model, x0, u0) at a trim."""
    cont, x0, u0 = FlightDynamicsModel.from_trim(vehicle_of(UAV), trim, INERTIA, **kw)
    fixed, x1, u1 = FlightDynamicsModel.from_trim(vehicle_of(scheduled_aircraft(UAV, beta)), trim, INERTIA, **kw)
    np.testing.assert_array_equal(x0, x1)
    return cont, fixed, x0, u0


@pytest.mark.parametrize("point", POINTS, ids=[f"{b:g}deg" for b, _ in POINTS])
def test_continuous_schedule_reproduces_the_rebuilt_aircraft(point):
    """Trim and loads of the continuous schedule equal those of scheduled_aircraft at the mast angle (1e-9 rel)."""
    b_deg, v = point
    beta = np.radians(b_deg)
    ref = trim_aircraft(UAV, v, beta, tol=1e-11)                      # the trim command's path
    ours = trim_vehicle(vehicle_of(UAV), v, beta, tol=1e-11)
    np.testing.assert_allclose(ours.unknowns, ref.unknowns, rtol=1e-9, atol=1e-12)
    assert ours.power_W == pytest.approx(ref.power_W, rel=1e-9)
    cont, fixed, x0, u0 = _models(beta, ref)
    omega = rotor_speed_schedule(UAV, beta)
    np.testing.assert_allclose(cont.rotor_speeds(u0), [omega[mr.rotor.name] for m in cont.vehicle.masts
                                                       for mr in m.rotors], rtol=1e-15)
    x = x0.copy()
    x[3:6] += [0.2, -0.15, 0.1]                                          # body rates reach the rotors over Omega
    for state in (x0, x):
        a, b = cont.loads(0.0, state, u0), fixed.loads(0.0, state, u0)
        for key in ("force", "moment", "power"):
            np.testing.assert_allclose(a[key], b[key], rtol=1e-9, atol=1e-12 * UAV.airframe.gross_mass * 9.81)
    np.testing.assert_allclose(cont.derivatives(0.0, x0, u0), fixed.derivatives(0.0, x0, u0), rtol=1e-9,
                               atol=1e-10)
    assert np.max(np.abs(cont.derivatives(0.0, x0, u0)[:6])) < 1e-7       # the trim is the model's equilibrium


@pytest.mark.parametrize("options", [dict(flap="dynamic", inflow="dynamic", hub_accelerations=True),
                                     dict(flap="dynamic", inflow="dynamic-pitt-peters")],
                         ids=["dynamic-flap-inflow", "pitt-peters"])
def test_rotor_states_run_on_the_scheduled_speed(options):
    """Dynamic flap states (d/dt = Omega d/d psi) and inflow lags (time scale M / Omega) use Omega of the mast
    angle: the derivatives at a perturbed state equal the rebuilt aircraft's at 52.5 deg (1e-9 rel)."""
    beta = np.radians(52.5)
    ref = trim_aircraft(UAV, 14.75, beta, tol=1e-11)
    cont = FlightDynamicsModel(vehicle_of(UAV), INERTIA, **options)
    fixed = FlightDynamicsModel(vehicle_of(scheduled_aircraft(UAV, beta)), INERTIA, **options)
    base, x0, u0 = FlightDynamicsModel.from_trim(vehicle_of(UAV), ref, INERTIA)
    rotor = np.asarray(ref.unknowns)[len(cont.vehicle.control_names) + 2:]
    rng = np.random.default_rng(7)
    extra = []
    for name in cont.state_names[12:]:
        value = rotor[cont.rotor_names.index(name)] if name in cont.rotor_names else 0.0
        extra.append(value + rng.normal(0.0, 0.01 if name.endswith("_dot") else 1e-3))
    x = np.concatenate([x0, extra])
    x[3:6] += [0.1, -0.05, 0.08]
    for model in (cont, fixed):
        model.rotor_guess = rotor.copy()
    np.testing.assert_allclose(cont.derivatives(0.0, x, u0), fixed.derivatives(0.0, x, u0), rtol=1e-9, atol=1e-9)
