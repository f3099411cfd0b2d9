"""Rotor speed per batch row in the vehicle rotors (flight.rotors.rotor_batch ``rotor_speed``, docs/uav-flight.md sec. 1).

Closed forms: a hovering rotor at the same collective and nondimensional inflow has the same C_T at
Omega and 0.8 Omega, its thrust and torque scale as Omega^2 and its power as Omega^3 (uniform
inflow, no flap coupling, no compressibility: every section velocity is Omega R times the same
ratio); the flap residual of a spring blade differs between the two speeds by the change of its
rotating frequency nu^2 = 1 + e S/I + k/(I Omega^2) times the flap angle (the aerodynamic moment
over I Omega^2 is speed-independent). Cross-checks: a batch with one speed per row gives the
results of the rotor rebuilt at each speed (hingeless spring blade, forward flight, hub rates and
accelerations, dynamic flap rates); the default (no speed) and the rotor's own speed give the same
numbers; the scheduled speed of a mounted rotor is the formula of the trim command's schedule.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from tiltrotor.aero.polar import LinearPolar
from tiltrotor.flight.rotors import MountedRotor, RotorModelOptions, rotor_batch, scheduled_rotor_speed
from tiltrotor.models.build import rotor_speed_schedule
from tiltrotor.models.loader import load_aircraft
from tiltrotor.rotor.flap_equation import HubMotion
from tiltrotor.rotor.geometry import Rotor

OMEGA = 572.7                     # rad/s, the UAV's hover speed
RHO, SOUND = 1.225, 340.3


def _rotor(hub="articulated", hinge=0.0, spring=0.0, precone=0.0) -> Rotor:
    """A 3-bladed rotor of the UAV's size with an incompressible linear polar (no Mach dependence)."""
    return Rotor(name="r", blades=3, radius=0.2095, root_cutout=0.15, chord_r=(0.0, 1.0), chord_value=(0.022, 0.022),
                 twist_r=(0.0, 1.0), twist_value=(0.0, np.radians(-20.0)), rotor_speed=OMEGA, direction=1,
                 tip_loss="none", root_loss=False,
                 airfoil=LinearPolar(lift_slope=5.7, drag_coefficients=(0.011, 0.0, 0.3), max_lift_coefficient=1.6),
                 hub=hub, hinge_offset=hinge, flap_inertia=2.0e-5, flap_spring=spring, blade_mass=0.01,
                 precone=precone)


def _hover_rows(mr, speeds, beta0=0.0, lam0=0.05):
    b = len(speeds)
    wind = np.zeros((b, 3))
    controls = np.tile([np.radians(24.0), 0.0, 0.0], (b, 1))
    states = np.tile([beta0, 0.0, 0.0, lam0], (b, 1))
    opts = RotorModelOptions(inflow="uniform")
    return rotor_batch(mr, wind, controls, states, RHO, SOUND, opts, rotor_speed=np.asarray(speeds, float))


def test_hover_thrust_coefficient_is_speed_independent_and_thrust_scales_as_omega_squared():
    """Same collective and lambda_0 at Omega and 0.8 Omega: C_T equal, T and Q ratio 0.64, P ratio 0.512
    (closed form of the blade-element rotor without compressibility; tolerance round-off, 1e-12)."""
    mr = MountedRotor.make(_rotor(), 0.0, RotorModelOptions(inflow="uniform"))
    out = _hover_rows(mr, [OMEGA, 0.8 * OMEGA])
    assert out["ct"][0] > 1e-3
    assert out["ct"][1] == pytest.approx(out["ct"][0], rel=1e-12)
    assert out["thrust"][1] / out["thrust"][0] == pytest.approx(0.64, rel=1e-12)
    assert out["torque"][1] / out["torque"][0] == pytest.approx(0.64, rel=1e-12)
    assert out["power"][1] / out["power"][0] == pytest.approx(0.512, rel=1e-12)
    np.testing.assert_array_equal(out["rotor_speed"], [OMEGA, 0.8 * OMEGA])
    # so the momentum (inflow) equation lambda_0 = C_T / (2 lambda) and the flap residual are the same too
    np.testing.assert_allclose(out["flap"][1], out["flap"][0], rtol=1e-12, atol=1e-15)


def test_spring_blade_flap_residual_follows_the_rotating_flap_frequency():
    """Hingeless blade (e, k, precone) coned at beta_0 in hover: residual(0.8 Omega) - residual(Omega) =
    [nu^2(0.8 Omega) - nu^2(Omega)] (beta_0 - beta_p)... with the spring term k beta_p/(I Omega^2) on the same
    footing: (k / I) (beta_0 - beta_p) (1/(0.8 Omega)^2 - 1/Omega^2) (closed form, round-off 1e-12)."""
    rotor = _rotor(hub="hingeless", hinge=0.08, spring=40.0, precone=np.radians(2.0))
    mr = MountedRotor.make(rotor, 0.0, RotorModelOptions(inflow="uniform"))
    beta0 = np.radians(4.0)
    out = _hover_rows(mr, [OMEGA, 0.8 * OMEGA], beta0=beta0)
    fp = mr.flap
    nu2 = [fp.frequency_squared(w) for w in (OMEGA, 0.8 * OMEGA)]
    assert nu2[1] - nu2[0] > 0.01                                  # the spring matters at this size
    expected = fp.spring / fp.inertia * (beta0 - fp.precone) * (1.0 / (0.8 * OMEGA) ** 2 - 1.0 / OMEGA**2)
    assert out["flap"][1, 0] - out["flap"][0, 0] == pytest.approx(expected, rel=1e-10)
    # nu^2 (beta_0 - beta_p) is its structural part: the difference of nu^2 times the flap angle from precone
    assert expected == pytest.approx((nu2[1] - nu2[0]) * (beta0 - fp.precone), rel=1e-12)


@pytest.mark.parametrize("hub", ["hingeless", "gimballed"])
def test_speed_per_row_equals_the_rotor_rebuilt_at_each_speed(hub):
    """Forward flight with hub rates and accelerations and dynamic flap rates: a batch at three speeds equals
    three batches of the rotor rebuilt with that ``rotor_speed`` (cross-check of every Omega inside: tip speed,
    advance ratios, hub rate ratios, flap equation, hub loads, power; round-off, 1e-12 relative)."""
    rotor = _rotor(hub=hub, hinge=0.06 if hub == "hingeless" else 0.0, spring=25.0)
    opts = RotorModelOptions(inflow="drees", tip_loss=True)
    mr = MountedRotor.make(rotor, 0.1, opts)
    speeds = np.array([OMEGA, 0.85 * OMEGA, 0.7 * OMEGA])
    rng = np.random.default_rng(3)
    wind = np.array([[12.0, 1.5, -3.0]] * 3) + rng.normal(0.0, 0.5, (3, 3))
    controls = np.tile([np.radians(16.0), np.radians(1.0), np.radians(-2.0)], (3, 1))
    states = np.tile([np.radians(3.0), np.radians(0.5), np.radians(-0.4), 0.04], (3, 1))
    hub_motion = HubMotion((np.array([0.3, -0.2, 0.1]), np.array([0.1, 0.25, -0.3])),
                           (np.array([1.0, -2.0, 0.5]), np.array([0.3, 0.4, -1.0])),
                           axial_rate=np.array([0.2, -0.1, 0.05]))
    flap_rates = np.tile([0.01, -0.02, 0.015], (3, 1))
    together = rotor_batch(mr, wind, controls, states, RHO, SOUND, opts, hub_motion=hub_motion,
                           flap_rates=flap_rates, rotor_speed=speeds)
    for i, w in enumerate(speeds):
        alone = replace(mr, rotor=replace(rotor, rotor_speed=float(w)))
        row = HubMotion((hub_motion.rate[0][i:i + 1], hub_motion.rate[1][i:i + 1]),
                        (hub_motion.acceleration[0][i:i + 1], hub_motion.acceleration[1][i:i + 1]),
                        axial_rate=hub_motion.axial_rate[i:i + 1])
        ref = rotor_batch(alone, wind[i:i + 1], controls[i:i + 1], states[i:i + 1], RHO, SOUND, opts,
                          hub_motion=row, flap_rates=flap_rates[i:i + 1])
        for key in ("flap", "ct", "mu", "mu_z", "force", "moment", "power", "torque", "flap_accel",
                    "first_moments", "inflow_harmonics", "alpha"):
            np.testing.assert_allclose(together[key][i], ref[key][0], rtol=1e-12, atol=1e-14 * np.max(
                np.abs(ref[key][0])), err_msg=f"{key} at {w:.1f} rad/s")


def test_no_speed_and_the_rotors_own_speed_give_the_same_numbers():
    """rotor_speed=None (every existing caller) and rotor_speed=rotor.rotor_speed: equal to the last bit here."""
    rotor = _rotor(hub="hingeless", hinge=0.06, spring=25.0)
    opts = RotorModelOptions()
    mr = MountedRotor.make(rotor, 0.0, opts)
    wind = np.array([[10.0, 0.5, -2.0], [3.0, 0.0, 1.0]])
    controls = np.tile([np.radians(12.0), 0.01, -0.02], (2, 1))
    states = np.tile([0.04, 0.01, -0.01, 0.05], (2, 1))
    a = rotor_batch(mr, wind, controls, states, RHO, SOUND, opts)
    for speed in (OMEGA, np.full(2, OMEGA)):
        b = rotor_batch(mr, wind, controls, states, RHO, SOUND, opts, rotor_speed=speed)
        for key, v in a.items():
            np.testing.assert_array_equal(b[key], v, err_msg=key)


def test_mounted_rotor_schedule_is_the_trim_commands_schedule():
    """The UAV's mounted rotors turn at rotor_speed_schedule's Omega at every mast angle (the same formula, bit
    for bit), clamped outside 0-90 deg; per-row mast angles give per-row speeds; unscheduled rotors give None."""
    from tiltrotor.analysis.trim import vehicle_of

    uav = load_aircraft("tiltrotor-uav")
    veh = vehicle_of(uav)
    assert veh.rotor_speed_scheduled
    angles = np.radians([-5.0, 0.0, 12.5, 37.0, 52.5, 90.0, 95.0])
    for beta in angles:
        sched = rotor_speed_schedule(uav, beta)
        assert veh.rotor_speeds(float(beta)) == [sched[mr.rotor.name] for m in veh.masts for mr in m.rotors]
    mr = veh.masts[0].rotors[0]
    np.testing.assert_array_equal(mr.rotor_speed_at(angles), [mr.rotor_speed_at(float(b)) for b in angles])
    assert scheduled_rotor_speed(572.7, 400.9, np.pi / 4) == pytest.approx(0.5 * (572.7 + 400.9), rel=1e-15)
    assert mr.rotor_speed_at(np.pi / 2) == 400.9 and mr.rotor_speed_at(0.0) == 572.7
    fixed = veh.without_rotor_speed_schedule()
    assert not fixed.rotor_speed_scheduled and fixed.rotor_speeds(np.pi / 2) == [572.7, 572.7]
    coax = vehicle_of(load_aircraft("coaxial-tiltrotor"))
    assert not coax.rotor_speed_scheduled and coax.without_rotor_speed_schedule() is coax
    assert coax.masts[0].rotors[0].rotor_speed_at(1.0) is None


def test_rows_at_different_mast_angles_turn_at_their_own_scheduled_speed():
    """A scheduled coaxial pair (one batch for both rotors, the distinct-row path at >= 64 rows): a batch of trim
    evaluations at 70 rows of 5 mast angles equals each mast angle's rows alone and the rebuilt aircraft
    (scheduled_aircraft) at that angle (cross-check; round-off, 1e-12 of each column's scale)."""
    from tiltrotor.analysis.trim import trim_aircraft, vehicle_of
    from tiltrotor.flight.rotors import DISTINCT_ROWS_FROM
    from tiltrotor.models.build import scheduled_aircraft

    coax = load_aircraft("coaxial-tiltrotor", [f"rotor.{n}.rotor_speed_airplane=54.14" for n in ("upper", "lower")])
    veh = vehicle_of(coax)
    assert veh.rotor_speed_scheduled and veh.masts[0].same_geometry
    z0 = trim_aircraft(coax, 60.0, 0.6).unknowns
    angles = np.repeat(np.radians([0.0, 20.0, 34.4, 60.0, 90.0]), 14)
    assert angles.size >= DISTINCT_ROWS_FROM
    rng = np.random.default_rng(1)
    z = np.repeat(z0[None], angles.size, 0)
    z[::2] += rng.normal(0.0, 1e-3, z[::2].shape)          # half the rows repeat: distinct rows evaluated once
    together = veh.evaluate(z, 60.0, angles)["residual"]
    scale = np.max(np.abs(together), axis=0)
    for beta in np.unique(angles):
        rows = angles == beta
        alone = veh.evaluate(z[rows], 60.0, float(beta))["residual"]
        rebuilt = vehicle_of(scheduled_aircraft(coax, float(beta))).evaluate(z[rows], 60.0, float(beta))["residual"]
        for ref in (alone, rebuilt):
            assert np.all(np.abs(together[rows] - ref) <= 1e-12 * scale), np.degrees(beta)
