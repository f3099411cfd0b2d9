"""`tiltrotor transition`: hover-to-cruise (or back) on the nonlinear model with the scheduled controller (issue 11)."""

from __future__ import annotations

from pathlib import Path

import click
import numpy as np

from tiltrotor.commands.common import MODEL_HELP, aircraft_from, emit_json, finite, set_option

#: corridor grid of the transition figure: mast angles [deg] and absolute speeds [m/s]
CORRIDOR_MAST_ANGLES_DEG = tuple(np.arange(0.0, 90.0 + 1e-9, 10.0))
CORRIDOR_SPEEDS = tuple(np.arange(0.0, 24.0 + 1e-9, 2.0))

_HELP = ("Fly the transition from the hover trim to the cruise trim (--to cruise) or back (--to hover) on the "
         "nonlinear 6-DOF model (quasi-static rotors), with an LQR on attitude, speed and altitude scheduled "
         "over nacelle angle (trims along the corridor schedule), the nacelle angle commanded through a "
         "rate-limited servo and every pilot control saturated at the model's [airframe.controls] limits "
         "(docs/uav-flight.md). Prints duration, final speed, largest altitude deviation, largest pitch, "
         "saturation time and whether the end trim was reached; --out writes transition.png (time histories), "
         "transition_corridor.png (the path over the conversion corridor) and transition.csv. Speeds m/s, "
         "angles deg, power W. Exit code 3 when a trim of the schedule fails, the aircraft departs or does not "
         "reach the end trim. --integrator exponential (first order) or exponential2 (second order; both one "
         "rotor solve per step with the schedule's closed-loop Jacobians; docs/uav-flight.md) run 20-60 times "
         "faster, at their default steps 0.2 s and 0.5 s, than the default classical Runge-Kutta at 0.05 s. "
         + MODEL_HELP)

#: the default step of each integrator [s] (docs/uav-flight.md, the transition's step convergence)
DEFAULT_STEP = {"rk4": 0.05, "exponential": 0.2, "exponential2": 0.5}
#: the integrators' names in the printout
INTEGRATOR_NAMES = {"rk4": "RK4", "exponential": "exponential Euler", "exponential2": "exponential Adams-Bashforth 2"}
#: the largest step accepted [s]
MAX_STEP = 1.0


@click.command("transition", help=_HELP)
@click.argument("model", default="tiltrotor-uav")
@click.option("--to", "to", type=click.Choice(["cruise", "hover"]), default="cruise", show_default=True,
              help="Direction: hover to cruise, or cruise to hover.")
@click.option("--json", "as_json", is_flag=True, help="Print exactly one JSON document on stdout (the summary; "
              "with --out the time histories go to transition.csv).")
@click.option("--out", type=click.Path(file_okay=False, path_type=Path),
              help="Write transition.png, transition_corridor.png, transition.csv and transition.json here.")
@click.option("--integrator", type=click.Choice(["rk4", "exponential", "exponential2"]), default="rk4",
              show_default=True,
              help="Classical Runge-Kutta (4 rotor solves per step), exponential Euler with the schedule's "
                   "closed-loop Jacobians (1 per step) or its second-order multistep form (1 per step).")
@click.option("--step", type=float, default=None,
              help="Integration step [s], 0 < S <= 1 (default 0.05 for rk4, 0.2 for exponential, 0.5 for "
                   "exponential2).")
@set_option
def transition_cmd(model, to, as_json, out, integrator, step, overrides) -> None:
    """`tiltrotor transition` (help text in _HELP)."""
    from tiltrotor.analysis.transition import fly_transition
    from tiltrotor.errors import ConvergenceError, InputError

    if step is None:
        step = DEFAULT_STEP[integrator]
    elif not 0.0 < step <= MAX_STEP:
        raise InputError(f"transition: --step must be > 0 and <= {MAX_STEP:g} s, got {step:g}")
    aircraft = aircraft_from(model, overrides)
    res = fly_transition(aircraft, to, step=step, method=integrator)
    summary = res.summary()
    if out is not None:
        import json

        from tiltrotor.analysis.trim import trim_aircraft
        from tiltrotor.performance.corridor import conversion_corridor
        from tiltrotor.report.transition_figures import transition_corridor_path, transition_time_histories
        from tiltrotor.sweep import rows_to_csv

        out.mkdir(parents=True, exist_ok=True)
        transition_time_histories(res, out / "transition.png")
        corridor = conversion_corridor(aircraft, trim_aircraft, mast_angles_deg=CORRIDOR_MAST_ANGLES_DEG,
                                       speed_offsets=CORRIDOR_SPEEDS, speed_per_deg=0.0)
        transition_corridor_path(res, corridor, out / "transition_corridor.png")
        th = res.to_dict()["time_history"]
        (out / "transition.csv").write_text(rows_to_csv([dict(zip(th, row)) for row in zip(*th.values())]),
                                            encoding="utf-8")
        (out / "transition.json").write_text(json.dumps(finite(res.to_dict()), indent=1), encoding="utf-8")
    if as_json:
        emit_json(finite(summary))
    else:
        s = summary
        click.echo(f"transition of {aircraft.name} to {to}: {s['duration_s']:.1f} s flown "
                   f"({INTEGRATOR_NAMES[integrator]}, step {s['step_s']:g} s)")
        click.echo(f"  final speed {s['final_speed_m_s']:.2f} m/s, mast angle {s['final_mast_angle_deg']:.1f} deg")
        click.echo(f"  largest altitude deviation {s['max_altitude_deviation_m']:.2f} m, largest pitch "
                   f"{s['max_pitch_deg']:.1f} deg, largest power {s['max_power_W']:.0f} W")
        click.echo(f"  controls saturated for {s['saturation_time_s']:.2f} s; end trim reached: {s['converged']}")
    if not res.converged:
        raise ConvergenceError(f"transition to {to}: the end trim was not reached", res.end_errors,
                               {"final_speed_m_s": summary["final_speed_m_s"],
                                "final_mast_angle_deg": summary["final_mast_angle_deg"]}, len(res.time))


COMMANDS = (transition_cmd,)
