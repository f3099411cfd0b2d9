"""Report section of the UAV transition (issue 11): a hover-to-cruise conversion on the nonlinear model.

Kept short for the report: the commanded speed ramps at 1.5 m/s^2 (twice the command's default, so
the nacelle rate limit is met) and the flight ends 8 s after the ramp; the corridor behind the path
is a coarse grid (mast angle every 30 deg, speed every 4 m/s). ``tiltrotor transition`` flies the
full default (docs/uav-flight.md, section 5).
"""

from __future__ import annotations

import numpy as np

#: the report's short transition: commanded acceleration [m/s^2] and flight after the ramp [s]
REPORT_ACCELERATION, REPORT_SETTLE = 1.5, 8.0
#: its integrator and step [s]: the second-order exponential method (docs/uav-flight.md section 5: at 0.2 s
#: within 8e-3 m/s and 0.06 deg of the converged Runge-Kutta run, 15 times faster than RK4 at 0.05 s)
REPORT_METHOD, REPORT_STEP = "exponential2", 0.2
CORRIDOR_MAST_ANGLES_DEG = tuple(np.arange(0.0, 90.0 + 1e-9, 30.0))
CORRIDOR_SPEEDS = tuple(np.arange(0.0, 24.0 + 1e-9, 4.0))


def sections(aircraft, out):
    """[(title, build)]; only for a model with pilot controls, masts, inertia and transition limits."""
    af = aircraft.airframe
    lim = None if af is None else getattr(af, "control_limits", None)
    if af is None or af.inertia is None or af.controls != "pilot" or not af.masts or not lim \
            or lim.get("nacelle_rate") is None or any(lim.get(k) is None for k in ("collective", "longitudinal",
                                                                                    "lateral", "pedal")):
        return []
    return [("UAV transition", lambda: _section(aircraft, out))]


def _section(aircraft, out) -> str:
    from tiltrotor.analysis.transition import fly_transition
    from tiltrotor.analysis.trim import trim_aircraft
    from tiltrotor.performance.corridor import conversion_corridor
    from tiltrotor.report.html_parts import Finding, img, section, table
    from tiltrotor.report.transition_figures import transition_corridor_path, transition_time_histories

    res = fly_transition(aircraft, "cruise", acceleration=REPORT_ACCELERATION, settle=REPORT_SETTLE,
                         method=REPORT_METHOD, step=REPORT_STEP, record=REPORT_STEP)
    s = res.summary()
    transition_time_histories(res, out / "transition.png")
    corridor = conversion_corridor(aircraft, trim_aircraft, mast_angles_deg=CORRIDOR_MAST_ANGLES_DEG,
                                   speed_offsets=CORRIDOR_SPEEDS, speed_per_deg=0.0)
    transition_corridor_path(res, corridor, out / "transition_corridor.png")
    rows = [["duration [s]", s["duration_s"]], ["final speed [m/s]", s["final_speed_m_s"]],
            ["final mast angle [deg]", s["final_mast_angle_deg"]],
            ["largest altitude deviation [m]", s["max_altitude_deviation_m"]],
            ["largest pitch attitude [deg]", s["max_pitch_deg"]], ["largest shaft power [W]", s["max_power_W"]],
            ["time with a control saturated [s]", s["saturation_time_s"]],
            ["end trim reached", "yes" if s["converged"] else "no"]]
    pts = [[round(p["mast_angle_deg"], 6), p["speed_m_s"], p["power_W"], round(p["pitch_attitude_deg"], 6),
            p["fastest_pole_1_s"]]
           for p in res.schedule.to_dict()["points"]]
    findings = [Finding("transition to cruise: end trim reached", "yes" if s["converged"] else "no"),
                Finding("largest altitude deviation [m]", f"{s['max_altitude_deviation_m']:.2f}")]
    body = ("<h2>UAV transition</h2><p>Hover to cruise on the nonlinear 6-DOF model (quasi-static rotors), "
            "flown by an LQR on attitude, speed and altitude scheduled over the nacelle angle (trims along the "
            "schedule below, gains interpolated), the nacelle driven by a rate-limited servo "
            f"({np.degrees(res.limits['nacelle_rate']):g} deg/s) and every pilot control saturated at the model's "
            f"limits; commanded speed ramp {REPORT_ACCELERATION:g} m/s^2, rotor speed on the model file's "
            f"schedule over the nacelle angle; integrated by the second-order exponential method at "
            f"{REPORT_STEP:g} s (docs/uav-flight.md, section 5).</p>"
            + table(["quantity", "value"], rows)
            + table(["mast angle [deg]", "speed [m/s]", "trim power [W]", "trim pitch [deg]",
                     "fastest closed-loop root [1/s]"], pts, significant=True)
            + img("transition.png", "Time histories: speed, altitude, pitch, nacelle angle, pilot controls, power.")
            + img("transition_corridor.png", "The flown path over the conversion corridor (trims on the "
                                             "rotor-speed schedule) and the schedule."))
    return section(body, findings)
