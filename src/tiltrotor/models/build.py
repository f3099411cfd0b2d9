"""Schema -> physical objects: degrees to radians, tables to arrays, ISA."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from tiltrotor.aero.polar import LinearPolar
from tiltrotor.flight.rotors import scheduled_rotor_speed
from tiltrotor.models.aircraft import Aircraft, CoaxialPair
from tiltrotor.models.build_airframe import build_airframe
from tiltrotor.physics.atmosphere import isa
from tiltrotor.rotor.geometry import Rotor
from tiltrotor.schema import AirfoilSpec, ModelFile, RotorSpec

DEG = np.pi / 180.0


def build_aircraft(spec: ModelFile, source: Path | str) -> Aircraft:
    """Build the :class:`Aircraft` of a validated model file.

    Parameters
    ----------
    spec : ModelFile
    source : path
        The model file; C81 tables are found relative to its folder.
    """
    base = Path(source).parent
    air = isa(spec.atmosphere.altitude)
    if spec.atmosphere.density is not None:
        air = replace(air, density=spec.atmosphere.density)
    if spec.atmosphere.speed_of_sound is not None:
        air = replace(air, speed_of_sound=spec.atmosphere.speed_of_sound)
    rotors = tuple(_rotor(r, i, base, source) for i, r in enumerate(spec.rotor))
    by_name = {r.name: r for r in rotors}
    coax = None
    if spec.coaxial is not None:
        c = spec.coaxial
        coax = CoaxialPair(by_name[c.upper], by_name[c.lower], c.spacing, c.wake_contraction,
                           c.upper_interference)
    airframe = None
    if spec.airframe is not None:
        airframe = build_airframe(spec.airframe, spec.wing)
    return Aircraft(
        name=spec.name, description=spec.description, atmosphere=air, rotors=rotors,
        coaxial=coax, airframe=airframe, radial_elements=spec.numerics.radial_elements,
        radial_spacing=spec.numerics.radial_spacing, assumptions=dict(spec.assumptions),
        source=str(source), spec=spec,
    )


def _rotor(r: RotorSpec, index: int, base: Path, source) -> Rotor:
    chord_r, chord_v = _chord(r)
    if r.twist_table_deg is not None:
        twist_r, twist_v = tuple(r.twist_table_deg.r), tuple(v * DEG for v in r.twist_table_deg.value)
    else:
        twist_r, twist_v = (0.0, 1.0), (0.0, (r.twist_deg or 0.0) * DEG)
    return Rotor(
        name=r.name, blades=r.blades, radius=r.radius, root_cutout=r.root_cutout,
        chord_r=chord_r, chord_value=chord_v, twist_r=twist_r, twist_value=twist_v,
        rotor_speed=r.rotor_speed, direction=1 if r.rotation == "ccw" else -1,
        tip_loss=r.tip_loss, root_loss=r.root_loss,
        airfoil=_airfoil(r.airfoil, base, source, f"rotor.{r.name}.airfoil.table"),
        hub=r.hub, hinge_offset=r.hinge_offset, flap_inertia=r.flap_inertia,
        flap_spring=r.flap_spring, blade_mass=r.blade_mass, precone=r.precone_deg * DEG,
        stabiliser_bar=_stabiliser_bar(r),
    )


def _stabiliser_bar(r: RotorSpec):
    """The rotor's :class:`~tiltrotor.rotor.stabiliser_bar.StabiliserBar`, or None."""
    from tiltrotor.rotor.stabiliser_bar import StabiliserBar

    b = r.stabiliser_bar
    if b is None:
        return None
    return StabiliserBar(b.paddle_inertia, b.paddle_inner_radius, b.paddle_outer_radius, b.paddle_chord,
                         b.paddle_lift_slope, b.paddle_pitch_gain, b.swashplate_gain, b.bar_gain)


def _chord(r: RotorSpec) -> tuple[tuple[float, ...], tuple[float, ...]]:
    if r.chord is not None:
        return (0.0, 1.0), (r.chord, r.chord)
    if r.chord_table is not None:
        return tuple(r.chord_table.r), tuple(r.chord_table.value)
    return (0.0, 1.0), (r.chord_root, r.chord_tip)


def _airfoil(a: AirfoilSpec, base: Path, source, key: str):
    if a.table is not None:
        from tiltrotor.aero.c81 import read_c81
        from tiltrotor.errors import ModelFileError

        path = (base / a.table).resolve()
        if not path.is_file():
            raise ModelFileError(str(source), key, f"C81 table '{a.table}' not found (looked at {path})")
        return read_c81(path)
    return LinearPolar(
        lift_slope=a.lift_slope, zero_lift_angle=a.zero_lift_angle_deg * DEG,
        drag_coefficients=tuple(a.drag_coefficients), max_lift_coefficient=a.max_lift_coefficient,
        prandtl_glauert=a.compressibility == "prandtl-glauert", stall=a.stall,
        post_stall_width=a.post_stall_width_deg * DEG, drag_divergence_mach=a.drag_divergence_mach,
    )


def airframe_variant(aircraft: Aircraft, **changes) -> Aircraft:
    """The aircraft rebuilt with keys of its airframe replaced, so that every object built from them sees the change.

    Parameters
    ----------
    aircraft : Aircraft
        With an airframe.
    **changes
        Airframe keys and their new values (SI units, as in the model file): ``gross_mass=4800.0``,
        ``wing=None``; a dict updates the keys of that sub-table, e.g. ``fuselage={"include_drag": False}``.
        An aircraft built without a model file gets the same changes on its :class:`Airframe`
        (``fuselage`` then takes the changed fields of the Fuselage object).

    Returns
    -------
    Aircraft
    """
    spec = aircraft.spec
    if spec is None:  # built by hand, without a model file
        af = aircraft.airframe
        fields = {k: (replace(getattr(af, k), **v) if isinstance(v, dict) else v) for k, v in changes.items()}
        return replace(aircraft, airframe=replace(af, **fields))
    airframe = spec.airframe
    update = {k: (getattr(airframe, k).model_copy(update=v) if isinstance(v, dict) else v) for k, v in changes.items()}
    return build_aircraft(spec.model_copy(update={"airframe": airframe.model_copy(update=update)}), aircraft.source)


def without_wing_variant(aircraft: Aircraft) -> Aircraft:
    """The aircraft rebuilt without its ``[wing]`` (trim and flutter read the one table).

    An aircraft built without a model file loses its airframe wing object instead.
    """
    spec = aircraft.spec
    if spec is None:  # built by hand, without a model file
        return replace(aircraft, airframe=replace(aircraft.airframe, wing=None))
    return build_aircraft(spec.model_copy(update={"wing": None}), aircraft.source)


_SCHEDULED: dict = {}


def rotor_speed_schedule(aircraft: Aircraft, mast_angle: float) -> dict:
    """Rotor name -> Omega [rad/s] at ``mast_angle`` [rad] by the model file's schedule.

    ``rotor.rotor_speed`` holds at mast angle 0 (helicopter mode) and ``rotor.rotor_speed_airplane``
    at 90 deg; in between Omega is linear in the mast angle (tiltrotors slow their rotors during
    conversion: the XV-15 turns 589 rpm in hover and 517 rpm in cruise, Maisel et al., NASA
    SP-2000-4517, 2000). Rotors without ``rotor_speed_airplane`` keep their speed. The formula is
    :func:`tiltrotor.flight.rotors.scheduled_rotor_speed`, the one the vehicle's loads use for a rotor
    mounted with its airplane-mode speed (:func:`tiltrotor.models.build_airframe.build_vehicle`), so the
    trim command's rebuilt aircraft and the flight model's continuous schedule turn at the same Omega.
    """
    spec = aircraft.spec
    out = {r.name: r.rotor_speed for r in aircraft.rotors}
    if spec is None:
        return out
    for r in spec.rotor:
        if r.rotor_speed_airplane is not None:
            out[r.name] = scheduled_rotor_speed(r.rotor_speed, r.rotor_speed_airplane, float(mast_angle))
    return out


def scheduled_aircraft(aircraft: Aircraft, mast_angle: float) -> Aircraft:
    """The aircraft with each rotor at its scheduled speed for ``mast_angle`` [rad] (:func:`rotor_speed_schedule`).

    Returns ``aircraft`` itself when no rotor has a schedule; the variants are cached per aircraft and
    mast angle, so a trim sweep at one mast angle builds its vehicle once.
    """
    spec = aircraft.spec
    if spec is None or all(r.rotor_speed_airplane is None for r in spec.rotor):
        return aircraft
    key = (id(aircraft), round(float(mast_angle), 12))
    hit = _SCHEDULED.get(key)
    if hit is not None and hit[0] is aircraft:
        return hit[1]
    speeds = rotor_speed_schedule(aircraft, mast_angle)
    rotors = [r.model_copy(update={"rotor_speed": speeds[r.name], "rotor_speed_airplane": None}) for r in spec.rotor]
    variant = build_aircraft(spec.model_copy(update={"rotor": rotors}), aircraft.source)
    if len(_SCHEDULED) > 64:
        _SCHEDULED.clear()
    _SCHEDULED[key] = (aircraft, variant)
    return variant

