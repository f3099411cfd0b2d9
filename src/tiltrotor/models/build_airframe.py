"""Schema -> airframe objects (Airframe, WingAero, flight components) and the trim Vehicle."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from tiltrotor.errors import InputError
from tiltrotor.flight.components import AeroSurface, AileronPair, Fuselage, flap_effectiveness
from tiltrotor.flight.control_mixing import ControlMixing
from tiltrotor.flight.rotors import Mast, MountedRotor, RotorModelOptions, tail_rotor_frame
from tiltrotor.flight.vehicle import Vehicle
from tiltrotor.models.aircraft import Airframe, WingAero

DEG = np.pi / 180.0


def trim_wing(w) -> WingAero:
    """The trim :class:`WingAero` of a validated ``[wing]`` table (degrees -> radians).

    Its lift slope, zero-lift angle, drag and moment coefficients are the same
    section polar the flutter strips use (:func:`tiltrotor.models.build_structure.wing_section`).
    """
    return WingAero(
        area=w.planform_area, span=w.full_span, tilting_fraction=w.tilting_fraction,
        area_in_slipstream=w.area_in_slipstream, download_drag_coefficient=w.download_drag_coefficient,
        incidence=w.incidence_deg * DEG, lift_slope=w.lift_slope, zero_lift_angle=w.zero_lift_angle_deg * DEG,
        profile_drag=w.profile_drag, span_efficiency=w.span_efficiency, moment_coefficient=w.moment_coefficient,
        moment_slope=w.moment_slope, position=tuple(w.position),
        stall_angle=None if w.stall_angle_deg is None else w.stall_angle_deg * DEG,
        stall_parts=w.stall_parts, rotor_download=w.rotor_download,
    )


def build_airframe(a, wing_spec=None) -> Airframe:
    """The :class:`Airframe` of a validated ``[airframe]`` table with the file's ``[wing]`` (degrees -> radians)."""
    wing = None if wing_spec is None else trim_wing(wing_spec)
    fus = None
    if a.fuselage is not None:
        f = a.fuselage
        fus = Fuselage(f.flat_plate_area, f.reference_area, f.reference_length, f.lift_slope,
                       f.zero_lift_angle_deg * DEG, f.moment_coefficient, f.moment_slope, np.array(f.position, float),
                       f.include_drag)
    inertia = None if a.inertia is None else (a.inertia.xx, a.inertia.yy, a.inertia.zz, a.inertia.xz)
    prop = None
    if a.propulsion is not None:
        p = a.propulsion
        prop = {"installed_power_W": p.installed_power, "fuel_mass_kg": p.fuel_mass,
                "specific_fuel_consumption_kg_per_Ws": p.specific_fuel_consumption}
    h_tail = _tail(a.horizontal_tail, "horizontal_tail", False)
    v_tail = _vertical_tail(a.vertical_tail)
    mixing, aileron, controls, limits = None, None, "rotor", None
    c = a.controls
    if c is not None:
        sym = lambda v: None if v is None else (-v * DEG, v * DEG)
        limits = {"collective": None if c.collective_limits_deg is None else tuple(v * DEG for v in c.collective_limits_deg),
                  "longitudinal": sym(c.longitudinal_limit_deg), "lateral": sym(c.lateral_limit_deg),
                  "pedal": sym(c.pedal_limit_deg),
                  "nacelle_rate": None if c.nacelle_rate_limit_deg_s is None else c.nacelle_rate_limit_deg_s * DEG}
        surfaces = []
        if c.elevator_chord_ratio is not None and h_tail is not None:
            h_tail = replace(h_tail, control_effectiveness=flap_effectiveness(c.elevator_chord_ratio)
                             * c.elevator_span_fraction)
            surfaces.append("elevator")
        if c.aileron_chord_ratio is not None and wing is not None:
            aileron = AileronPair(wing.area, wing.span, wing.lift_slope, c.aileron_chord_ratio, c.aileron_inner,
                                  c.aileron_outer)
            surfaces.append("aileron")
        if c.rudder_chord_ratio is not None and v_tail is not None:
            tau = flap_effectiveness(c.rudder_chord_ratio) * c.rudder_span_fraction
            v_tail = (tuple(replace(f, control_effectiveness=tau) for f in v_tail) if isinstance(v_tail, tuple)
                      else replace(v_tail, control_effectiveness=tau))     # twin fins: the rudder on each
            surfaces.append("rudder")
        mixing = ControlMixing(tuple(surfaces), c.schedule, c.collective_gain, c.longitudinal_gain, c.lateral_gain,
                               c.pedal_gain, c.elevator_gain, c.aileron_gain, c.rudder_gain)
        controls = c.inputs
    return Airframe(
        gross_mass=a.gross_mass, wing=wing, cg=tuple(a.cg), cg_travel=tuple(a.cg_travel), inertia=inertia,
        fuselage=fus, horizontal_tail=h_tail, vertical_tail=v_tail, mixing=mixing, controls=controls,
        aileron=aileron,
        control_limits=limits,
        nacelles=tuple((m.nacelle_mass, tuple(m.pivot), m.nacelle_cg_distance, m.shaft_tilt_deg * DEG)
                       for m in a.mast if m.nacelle_mass),
        masts=tuple((tuple(m.rotors), tuple(m.pivot), tuple(m.hub_distances), m.shaft_tilt_deg * DEG) for m in a.mast),
        propulsion=prop,
        tail_rotor=None if a.tail_rotor is None else (
            a.tail_rotor.rotor, tuple(a.tail_rotor.hub), 1.0 if a.tail_rotor.thrust_direction == "+y" else -1.0,
            a.tail_rotor.cant_deg * DEG),
        inflow_kx_factor=float(a.inflow_kx_factor),
    )


def _tail(t, name: str, vertical: bool):
    if t is None:
        return None
    return AeroSurface(
        name=name, area=t.area, span=t.span, aspect_ratio=t.span**2 / t.area, incidence=t.incidence_deg * DEG,
        lift_slope=t.lift_slope, zero_lift_angle=t.zero_lift_angle_deg * DEG, profile_drag=t.profile_drag,
        span_efficiency=t.span_efficiency, position=np.array(t.position, float), chord=t.area / t.span,
        vertical=vertical, downwash_gradient=t.downwash_gradient,
    )


def _vertical_tail(t):
    """One fin (:class:`AeroSurface` ``vertical_tail``), or twin fins (right, left) at position +- lateral_offset in y.

    Each twin fin is a surface of its own (the file's area and span are each fin's), named
    ``vertical_tail_right`` / ``vertical_tail_left`` and taking the rudder of ``vertical_tail``.
    """
    fin = _tail(t, "vertical_tail", True)
    if fin is None or t.count == 1:
        return fin
    fins = []
    for side, sign in (("right", 1.0), ("left", -1.0)):
        pos = fin.position + np.array([0.0, sign * t.lateral_offset, 0.0])
        fins.append(replace(fin, name=f"vertical_tail_{side}", position=pos, control_group="vertical_tail"))
    return tuple(fins)


def wing_parts(w: WingAero) -> tuple[AeroSurface, ...]:
    """The fixed outboard and tilting inboard parts of the wing (seed: half tilt-wing).

    Both use the whole wing's aspect ratio for the induced drag; the tilting
    part's incidence grows by (90 deg - beta_M). The slipstream fractions are
    the tilting part's (all of it) and area_in_slipstream over the fixed area.
    """
    parts = []
    tilt = w.tilting_fraction
    s_wake = w.area if w.area_in_slipstream is None else w.area_in_slipstream
    common = dict(aspect_ratio=w.aspect_ratio, incidence=w.incidence, lift_slope=w.lift_slope,
                  zero_lift_angle=w.zero_lift_angle, profile_drag=w.profile_drag, span_efficiency=w.span_efficiency,
                  position=np.array(w.position, float), moment_coefficient=w.moment_coefficient,
                  moment_slope=w.moment_slope, chord=w.chord, stall_angle=w.stall_angle,
                  normal_force_coefficient=w.download_drag_coefficient)
    if tilt < 1.0:
        fixed_area = w.area * (1.0 - tilt)
        frac = min(1.0, s_wake * (1.0 - tilt) / fixed_area) if fixed_area > 0 else 0.0
        fixed = dict(common, stall_angle=None) if w.stall_parts == "tilting" else common
        parts.append(AeroSurface(name="wing_fixed", area=fixed_area, span=w.span * (1 - tilt),
                                 slipstream_fraction=frac, **fixed))
    if tilt > 0.0:
        parts.append(AeroSurface(name="wing_tilting", area=w.area * tilt, span=w.span * tilt, tilting=True,
                                 slipstream_fraction=1.0, **common))
    return tuple(parts)


def _airplane_speeds(aircraft) -> dict:
    """Rotor name -> the model file's ``rotor_speed_airplane`` [rad/s] (rotors that have one; none without a file)."""
    spec = getattr(aircraft, "spec", None)
    if spec is None:
        return {}
    return {r.name: float(r.rotor_speed_airplane) for r in spec.rotor if r.rotor_speed_airplane is not None}


def build_vehicle(aircraft, exclude: tuple = (), options: RotorModelOptions | None = None) -> Vehicle:
    """The trim :class:`~tiltrotor.flight.vehicle.Vehicle` of an Aircraft.

    A rotor with ``rotor_speed_airplane`` in the model file is mounted with that speed at mast angle
    90 deg (:attr:`~tiltrotor.flight.rotors.MountedRotor.airplane_speed`): the vehicle's loads, and
    so its trim and the flight model, then turn it at the speed scheduled by the mast angle of each
    evaluation, the schedule of :func:`tiltrotor.models.build.rotor_speed_schedule`
    (:meth:`~tiltrotor.flight.vehicle.Vehicle.without_rotor_speed_schedule` holds the hover speed).

    Raises
    ------
    InputError
        No ``[airframe]`` or no ``[[airframe.mast]]``, or a mast naming an unknown rotor.
    """
    af = aircraft.airframe
    if af is None:
        raise InputError(f"model {aircraft.name} has no [airframe]: nothing to trim")
    if not af.masts:
        raise InputError(f"model {aircraft.name}: [airframe] has no [[airframe.mast]] carrying the rotors")
    options = options or RotorModelOptions(pitt_peters_constant=af.inflow_kx_factor)
    f_c = aircraft.coaxial.wake_contraction if aircraft.coaxial is not None else 2.0
    airplane = _airplane_speeds(aircraft)
    masts = []
    for names, pivot, dists, tilt in af.masts:
        if len(names) != len(dists):
            raise InputError(f"model {aircraft.name}: a mast lists {len(names)} rotors but {len(dists)} hub distances")
        mounted = tuple(MountedRotor.make(aircraft.rotor(n), d, options, airplane.get(n)) for n, d in zip(names, dists))
        masts.append(Mast(mounted, np.array(pivot, float), f_c, shaft_tilt=tilt))
    if af.tail_rotor is not None:
        name, hub, sign, cant = af.tail_rotor
        if len(masts) != 1 or len(masts[0].rotors) != 1:
            raise InputError(f"model {aircraft.name}: [airframe.tail_rotor] needs exactly one mast with one main rotor")
        masts.append(Mast((MountedRotor.make(aircraft.rotor(name), 0.0, options),), np.array(hub, float), f_c,
                          fixed_frame=tail_rotor_frame(sign, cant)))
    comps = []
    if af.wing is not None:
        comps += list(wing_parts(af.wing))
    fins = af.vertical_tail if isinstance(af.vertical_tail, tuple) else (af.vertical_tail,)
    for c in (af.fuselage, af.horizontal_tail, *fins, getattr(af, "aileron", None)):
        if c is not None:
            comps.append(c)
    comps = [c for c in comps if not any(c.name.startswith(e) for e in exclude)]
    air = aircraft.atmosphere
    mixing = getattr(af, "mixing", None)
    if mixing is not None and any(s == "aileron" for s in mixing.surfaces) \
            and not any(c.name == "wing_aileron" for c in comps):
        mixing = replace(mixing, surfaces=tuple(s for s in mixing.surfaces if s != "aileron"))   # wing left out
    return Vehicle(name=aircraft.name, mass=af.gross_mass, cg=np.array(af.cg, float),
                   cg_travel=np.array(af.cg_travel, float), masts=tuple(masts), components=tuple(comps),
                   density=air.density, speed_of_sound=air.speed_of_sound, options=options,
                   rotor_download=bool(af.wing is not None and af.wing.rotor_download), mixing=mixing,
                   controls=getattr(af, "controls", "rotor"))
