"""The built-in tiltrotor-uav (the sized aircraft of the tiltrotor-UAV seed, Getu 2023; docs/uav-flight.md):
trim in hover and cruise, the kinematic rows of A against the trim attitude (closed form), the
stability-derivative signs against the seed's qualitative table, and its mode types against the
seed's description (hover: unstable longitudinal oscillation, lateral oscillation, roll subsidence,
a zero heading root; cruise: more stable)."""

import numpy as np
import pytest

from tiltrotor.analysis.flight_dynamics import linearize_aircraft
from tiltrotor.analysis.trim import trim_aircraft
from tiltrotor.models.loader import builtin_models, load_aircraft

AC = load_aircraft("tiltrotor-uav")
CRUISE = 18.0   # m/s, the sizing's cruise speed (assumption 'cruise_speed')


@pytest.fixture(scope="module")
def hover():
    return linearize_aircraft(AC, 0.0, 0.0)


@pytest.fixture(scope="module")
def cruise():
    return linearize_aircraft(AC, CRUISE, np.pi / 2)


def test_listed_and_flies_the_pilot_controls():
    assert "tiltrotor-uav" in builtin_models()
    assert AC.spec.airframe.controls.inputs == "pilot"
    assert {"elevator_chord_ratio", "rudder_chord_ratio", "aileron_chord_ratio"} <= set(
        k for k, v in AC.spec.airframe.controls.model_dump().items() if v is not None)


def test_every_annotated_assumption_is_in_the_file():
    names = set(AC.spec.assumptions)
    for key in ("sizing", "inertia", "nacelles", "tails", "control_mixing", "control_surfaces",
                "cruise_rotor_speed", "rotor_speed_held", "cruise_speed", "wing_slipstream", "rotation"):
        assert key in names, key


def test_hover_trim_power_against_momentum_theory():
    # Each rotor carries W/2 in hover (the wing is not in the rotor wake: rotor_download off).
    # Ideal power T^1.5/sqrt(2 rho A) per rotor; a small propeller's figure of merit lies in 0.5-0.8
    # (Leishman, Principles of Helicopter Aerodynamics, 2nd ed., sec. 2.7.1, and the sizing's FM 0.58).
    tr = trim_aircraft(AC, 0.0, 0.0)
    w = AC.spec.airframe.gross_mass * 9.80665
    r = AC.rotors[0].radius
    ideal = 2 * (w / 2) ** 1.5 / np.sqrt(2 * 1.225 * np.pi * r ** 2)
    fm = ideal / tr.power_W
    assert 0.5 < fm < 0.8
    assert abs(tr.pitch_attitude) < 1e-9 and abs(tr.roll_attitude) < 1e-9


def test_cruise_trim_power_and_elevator():
    # Airplane mode at 18 m/s on the cruise rotor speed: power well below hover (the sizing's
    # trim sweep gave 66.7 W at 0.7 of the hover rotor speed) and the elevator inside +-30 deg.
    hov = trim_aircraft(AC, 0.0, 0.0)
    tr = trim_aircraft(AC, CRUISE, np.pi / 2)
    assert tr.power_W < 0.4 * hov.power_W
    longitudinal = tr.controls["longitudinal"]
    assert abs(longitudinal) < np.radians(30.0)


def test_seed_speed_40_m_s_trims():
    # the seed linearises airplane mode at 40 m/s (another aircraft's point); this one trims there too
    tr = trim_aircraft(AC, 40.0, np.pi / 2)
    assert tr.power_W > 0.0


@pytest.mark.parametrize("point", ["hover", "cruise"])
def test_kinematic_rows_of_A_match_the_trim_attitude(point, request):
    # Euler-angle kinematics phi_dot = p + (q sin phi + r cos phi) tan theta, theta_dot = q cos phi - r sin phi,
    # psi_dot = (q sin phi + r cos phi)/cos theta (Etkin & Reid, Dynamics of Flight, eq. 4.4,4), linearised
    # about zero rates: the rows are exact closed forms of the trim attitude.
    lin = request.getfixturevalue(point)
    a, names = lin.linear.A, lin.linear.state_names
    phi0 = lin.x0[names.index("phi")]
    th0 = lin.x0[names.index("theta")]
    k = names.index
    closed = {("phi", "p"): 1.0, ("phi", "q"): np.sin(phi0) * np.tan(th0), ("phi", "r"): np.cos(phi0) * np.tan(th0),
              ("theta", "q"): np.cos(phi0), ("theta", "r"): -np.sin(phi0),
              ("psi", "q"): np.sin(phi0) / np.cos(th0), ("psi", "r"): np.cos(phi0) / np.cos(th0),
              ("phi", "phi"): 0.0, ("phi", "theta"): 0.0, ("theta", "phi"): 0.0, ("psi", "theta"): 0.0}
    for (row, col), value in closed.items():
        assert a[k(row), k(col)] == pytest.approx(value, abs=1e-7), (row, col)
    for row in ("phi", "theta", "psi"):
        for col in ("u", "v", "w", "psi"):
            assert abs(a[k(row), k(col)]) < 1e-7


def test_cruise_trim_pitch_attitude_is_the_nontrivial_case(cruise):
    assert np.degrees(cruise.trim.pitch_attitude) > 1.0


def test_hover_derivative_signs_against_the_seed(hover):
    # seed Sec. 6.1.1.1 (qualitative, another aircraft): X_u < 0 (rotor flaps back), Z_w < 0,
    # M_u > 0 (pitch-up), M_q < 0, M_w ~ 0 (hub close to the c.g.).
    d = hover.derivatives
    assert d["Xu"] < 0 and d["Zw"] < 0 and d["Mu"] > 0 and d["Mq"] < 0
    assert abs(d["Mw"]) < 1e-3 * abs(d["Mu"])


def test_cruise_derivative_signs_against_the_seed(cruise):
    # seed Sec. 6.1.2.1 (flight mode): X_u < 0, Z_u < 0, X_w > 0, Z_w < 0, M_u > 0, M_w < 0, M_q < 0
    d = cruise.derivatives
    assert d["Xu"] < 0 and d["Zu"] < 0 and d["Xw"] > 0 and d["Zw"] < 0
    assert d["Mu"] > 0 and d["Mw"] < 0 and d["Mq"] < 0


def test_hover_mode_types_as_the_seed(hover):
    # seed Table 6.3 (types, not numbers): an unstable longitudinal oscillation, a lateral
    # oscillation, a roll subsidence and a zero heading root.
    modes = {m.name: m for m in hover.modes}
    lo = modes["longitudinal hover oscillation"].eigenvalue
    assert lo.real > 0 and lo.imag > 0
    assert modes["lateral hover oscillation"].eigenvalue.imag > 0
    roll = modes["roll subsidence"].eigenvalue
    assert roll.real < 0 and abs(roll.imag) < 1e-9
    names = hover.linear.state_names
    idx = [names.index(s) for s in ("v", "p", "r", "phi", "psi")]
    eig = np.linalg.eigvals(hover.linear.A[np.ix_(idx, idx)])
    assert np.min(np.abs(eig)) < 1e-9


def test_cruise_is_more_stable_than_hover(hover, cruise):
    names = {m.name for m in cruise.modes}
    assert {"phugoid", "short period", "Dutch roll"} <= names
    short = next(m for m in cruise.modes if m.name == "short period").eigenvalue
    assert short.real < 0
    worst = lambda lin: max(m.eigenvalue.real for m in lin.modes)
    assert worst(cruise) < 0.2 * worst(hover)


def test_linearisation_trims_on_the_scheduled_rotor_speed(cruise):
    # linearize_aircraft flies the rotor speed of the mast angle (rotor_speed_airplane at 90 deg),
    # as the trim command does: the same trim power
    tr = trim_aircraft(AC, CRUISE, np.pi / 2)
    assert cruise.trim.power_W == pytest.approx(tr.power_W, rel=1e-9)


def test_every_cruise_mode_is_stable(cruise):
    assert all(m.eigenvalue.real < 0 for m in cruise.modes)


def test_hover_sweep_of_the_side_by_side_pair_takes_one_rotor():
    # one rotor on each mast, no coaxial pair, no tail rotor: the hover sweep is of the first rotor
    from tiltrotor.analysis.hover import main_rotor

    assert main_rotor(AC) == "right"
