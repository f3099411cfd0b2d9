"""The conversion corridor: trim over mast angle x airspeed (seed §2.13, Figs 15-24).

The seed's grid: mast angles beta_M = 0, 2.5, ..., 90 deg and, at each, the 21
airspeeds V = beta_M[deg] x (1 m/s) + 0, 2.5, ..., 50 m/s: 777 points. Each
mast angle is one continuation line in speed (a trim starts from its
neighbour's unknowns); the lines advance together in one batched Newton
(blocks of lines per worker) or, for a per-point trim, run in parallel. A
point is marked ``trimmed = False`` when the trim fails (its error kept) and
``over_power`` when it trims above the installed power.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from tiltrotor.errors import InputError

from tiltrotor.performance.options import SEED_POWER_AVAILABLE
from tiltrotor.performance.power import is_trimmed, trim_unknowns
from tiltrotor.sweep import rows_to_csv, run_line_blocks, run_lines

SEED_MAST_ANGLES_DEG = tuple(np.arange(0.0, 90.0 + 1e-9, 2.5))
"""Mast angles of the seed's corridor [deg] (37)."""
SEED_SPEED_OFFSETS = tuple(np.arange(0.0, 50.0 + 1e-9, 2.5))
"""Speed offsets above beta_M[deg] x 1 m/s of the seed's corridor [m/s] (21)."""


def corridor_lines(mast_angles_deg=SEED_MAST_ANGLES_DEG, speed_offsets=SEED_SPEED_OFFSETS,
                   speed_per_deg: float = 1.0) -> list[list[dict]]:
    """One line per mast angle of points ``{"speed" [m/s], "mast_angle" [rad]}``, speeds ascending.

    The speeds are ``speed_per_deg x beta_M[deg] + offset`` (the seed: 1 m/s per deg; 0 gives the
    same absolute speeds at every mast angle, the grid of a small aircraft).
    """
    return [[{"speed": float(speed_per_deg * b + dv), "mast_angle": float(np.radians(b))} for dv in speed_offsets]
            for b in mast_angles_deg]


@dataclass(frozen=True)
class CorridorPoint:
    """One corridor point: mast angle [rad], speed [m/s], trim outcome and power [W]."""

    mast_angle: float
    speed: float
    trimmed: bool
    power: float
    over_power: bool
    error: str | None
    trim: object = None

    def to_dict(self) -> dict:
        row = {"mast_angle_deg": _deg(self.mast_angle), "speed_m_s": self.speed,
               "trimmed": self.trimmed, "power_W": self.power if self.trimmed else None,
               "over_power": self.over_power, "error": self.error}
        if self.trimmed and hasattr(self.trim, "controls"):
            row["controls_deg"] = {k: float(np.degrees(v)) for k, v in self.trim.controls.items()}
            row["pitch_attitude_deg"] = float(np.degrees(self.trim.pitch_attitude))
            row["roll_attitude_deg"] = float(np.degrees(self.trim.roll_attitude))
        return row


@dataclass(frozen=True)
class CorridorResult:
    """The conversion corridor.

    Attributes
    ----------
    points : tuple of CorridorPoint
        Mast angle major, speed minor, in the grid's order.
    power_available : float
        [W].
    wall_time_s : float
    engine : str
    """

    points: tuple[CorridorPoint, ...]
    power_available: float
    wall_time_s: float = 0.0
    engine: str = ""

    def arrays(self) -> dict[str, np.ndarray]:
        """Columns: mast_angle [rad], speed [m/s], trimmed, power [W] (NaN untrimmed), over_power."""
        p = self.points
        return {"mast_angle": np.array([q.mast_angle for q in p]), "speed": np.array([q.speed for q in p]),
                "trimmed": np.array([q.trimmed for q in p], dtype=bool),
                "power": np.array([q.power if q.trimmed else np.nan for q in p]),
                "over_power": np.array([q.over_power for q in p], dtype=bool)}

    def summary(self) -> dict:
        """Counts and the seed's two claims as checks (T1 all points to 90 m/s trim; T2 in tests/docs)."""
        a = self.arrays()
        feasible = a["trimmed"] & ~a["over_power"]
        angles = np.unique(a["mast_angle"])
        no_path = [_deg(b) for b in angles if not feasible[a["mast_angle"] == b].any()]
        low = a["speed"] <= 90.0 + 1e-9
        return {"n_points": int(a["speed"].size), "n_trimmed": int(a["trimmed"].sum()),
                "n_untrimmed": int((~a["trimmed"]).sum()), "n_over_power": int(a["over_power"].sum()),
                "all_trimmed_to_90_m_s": bool(a["trimmed"][low].all()),
                "mast_angles_without_feasible_point_deg": no_path}

    def to_dict(self) -> dict:
        return {"power_available_W": self.power_available, "wall_time_s": self.wall_time_s, "engine": self.engine,
                **self.summary(), "points": [q.to_dict() for q in self.points]}

    def to_csv(self) -> str:
        return rows_to_csv([q.to_dict() for q in self.points])


def conversion_corridor(aircraft, trim: Callable, *, mast_angles_deg=SEED_MAST_ANGLES_DEG,
                        speed_offsets=SEED_SPEED_OFFSETS, power_available: float = SEED_POWER_AVAILABLE,
                        executor=None, progress: bool = False, batch: bool = True,
                        speed_per_deg: float = 1.0) -> CorridorResult:
    """Trim every corridor point; one continuation line per mast angle, lines in parallel.

    When ``trim`` offers a line-batched form ``trim.lines(aircraft, lines)``
    (:func:`tiltrotor.analysis.trim.trim_aircraft` does:
    :func:`~tiltrotor.analysis.trim.trim_aircraft_lines`) and ``batch`` is True,
    the lines advance together (one batched Newton over the current point of
    every line, :func:`tiltrotor.flight.trim.trim_lines`), in one block of lines
    per worker (:func:`tiltrotor.sweep.run_line_blocks`): the same trims, to
    round-off, 3-4 times faster. Otherwise each line is a task of
    :func:`tiltrotor.sweep.run_lines` and ``trim`` is called point by point.

    Parameters
    ----------
    aircraft : Aircraft
    trim : callable
        ``trim(aircraft, speed, mast_angle, climb_angle=0.0, *, initial=None)`` (e.g.
        :func:`tiltrotor.analysis.trim.trim_aircraft`), a top-level function for process executors.
    mast_angles_deg : sequence of float
        Mast angles [deg] (default the seed's 37).
    speed_offsets : sequence of float
        Speeds above beta_M[deg] x 1 m/s [m/s] (default the seed's 21).
    power_available : float
        [W]; trimmed points above it are marked ``over_power``.
    executor : Executor, optional
        Serial by default; see :mod:`tiltrotor.sweep.executors`.
    batch : bool
        Use ``trim.lines`` when there is one (default); False trims point by point.
    speed_per_deg : float
        Speed added per degree of mast angle [m/s/deg] (seed 1; 0 for absolute speeds, :func:`corridor_lines`).
    """
    if aircraft.airframe is None:
        raise InputError(f"model {aircraft.name} has no [airframe]: no conversion corridor to trim")
    if not (np.isfinite(speed_per_deg) and speed_per_deg >= 0.0):
        raise InputError(f"conversion corridor: speed_per_deg must be >= 0 m/s per deg, got {speed_per_deg}")
    lines = corridor_lines(mast_angles_deg, speed_offsets, speed_per_deg)
    batched = getattr(trim, "lines", None) if batch else None
    if batched is not None:
        sweep = run_line_blocks(batched, lines, executor, args=(aircraft,), title="conversion corridor",
                                progress=progress)
    else:
        sweep = run_lines(trim, lines, executor, args=(aircraft,), carry=trim_unknowns, title="conversion corridor",
                          progress=progress)
    points = []
    for p in sweep.points:
        ok = is_trimmed(p)
        power = float(p.value.power_W) if ok else float("nan")
        points.append(CorridorPoint(p.parameters["mast_angle"], p.parameters["speed"], ok, power,
                                    bool(ok and power > power_available),
                                    None if ok else (p.error or "trim not converged"), p.value if ok else None))
    return CorridorResult(tuple(points), power_available, sweep.wall_time_s, sweep.engine)


def _deg(angle: float) -> float:
    """[rad] -> [deg], rounded to 1e-9 deg so that grid values print as given (7.5, not 7.4999...)."""
    return round(float(np.degrees(angle)), 9)


def power_against_mast_angle(result: CorridorResult, speed: float) -> tuple[np.ndarray, np.ndarray]:
    """Trimmed (mast angle [rad], power [W]) at one grid speed [m/s], mast angle ascending (seed claim T2)."""
    a = result.arrays()
    sel = np.isclose(a["speed"], speed) & a["trimmed"]
    order = np.argsort(a["mast_angle"][sel])
    return a["mast_angle"][sel][order], a["power"][sel][order]


def trim_at_hover_rotor_speed(aircraft, speed: float, mast_angle: float, climb_angle: float = 0.0, *, initial=None):
    """:func:`~tiltrotor.analysis.trim.trim_aircraft` of the aircraft's own vehicle, without the rotor-speed schedule.

    Every rotor turns at its helicopter-mode ``rotor_speed`` at every mast angle, whatever the model
    file's ``rotor_speed_airplane`` (:meth:`~tiltrotor.flight.vehicle.Vehicle.without_rotor_speed_schedule`);
    a top-level function, for process executors.
    """
    from tiltrotor.analysis.trim import trim_aircraft, vehicle_of

    return trim_aircraft(vehicle_of(aircraft).without_rotor_speed_schedule(), speed, mast_angle, climb_angle,
                         initial=initial)
