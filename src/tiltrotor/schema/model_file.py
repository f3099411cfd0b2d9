"""Pydantic models of the TOML model file.

Every field carries a unit (``json_schema_extra={"unit": ...}``) and a
description. Keys ending in ``_deg`` hold degrees; every other key is SI.
Unknown keys are errors (``extra="forbid"``), so a typo is never silently
ignored. The schema holds the file's numbers as written; conversion to
radians and to physical objects happens in :mod:`tiltrotor.models.build`.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, field_validator, model_validator

from tiltrotor.schema.airframe import AirframeSpec
from tiltrotor.schema.base import Strict as _Strict
from tiltrotor.schema.base import spec_field as _f
from tiltrotor.schema.body import BodySpec
from tiltrotor.schema.structure import BladeStructureSpec, FlutterSpec, PylonSpec
from tiltrotor.schema.wing import WingSpec


def field_unit(model: type[BaseModel], name: str) -> str:
    """The unit string of a schema field ('' when dimensionless or textual)."""
    extra = model.model_fields[name].json_schema_extra or {}
    return str(extra.get("unit", ""))



class TableSpec(_Strict):
    """A spanwise table: ``value`` at stations ``r`` (fraction of the radius)."""

    r: list[float] = _f(..., "-", "stations, fraction of the rotor radius, ascending, in [0, 1]")
    value: list[float] = _f(..., "see key", "values at the stations, same length as r")

    @model_validator(mode="after")
    def _check(self) -> "TableSpec":
        if len(self.r) < 2:
            raise ValueError("a table needs at least two stations")
        if len(self.r) != len(self.value):
            raise ValueError(f"r has {len(self.r)} entries but value has {len(self.value)}")
        if any(b <= a for a, b in zip(self.r, self.r[1:])):
            raise ValueError("r must be strictly ascending")
        if self.r[0] < 0.0 or self.r[-1] > 1.0:
            raise ValueError("r must lie in [0, 1] (fraction of the radius)")
        return self


class AtmosphereSpec(_Strict):
    """Flight-condition air; ISA at ``altitude`` unless overridden."""

    altitude: float = _f(0.0, "m", "geopotential altitude of the ISA", ge=-1000.0, le=20000.0)
    density: float | None = _f(None, "kg/m^3", "air density, overrides the ISA value", gt=0.0)
    speed_of_sound: float | None = _f(None, "m/s", "speed of sound, overrides the ISA value", gt=0.0)


class AirfoilSpec(_Strict):
    """Section aerodynamics: an analytic polar, or a C81 table."""

    lift_slope: float = _f(5.73, "1/rad", "section lift-curve slope", gt=0.0, le=10.0)
    zero_lift_angle_deg: float = _f(0.0, "deg", "angle of attack of zero lift", ge=-20.0, le=20.0)
    drag_coefficients: list[float] = _f(
        [0.01, 0.0, 0.0], "-, 1/rad, 1/rad^2",
        "cd = d0 + d1*alpha + d2*alpha^2 with alpha in rad",
    )
    max_lift_coefficient: float = _f(1.4, "-", "end of the linear lift (stall)", gt=0.0, le=5.0)
    stall: Literal["drop", "clip"] = _f(
        "drop", "-",
        "beyond max_lift_coefficient the lift falls to the flat-plate lift ('drop') or holds there ('clip', "
        "the seed's no-stall reading with max_lift_coefficient = 5)")
    post_stall_width_deg: float = _f(8.0, "deg", "angle past stall over which 'drop' reaches the flat plate",
                                     gt=0.0, le=45.0)
    drag_divergence_mach: float | None = _f(
        None, "-", "drag-divergence Mach number M_dd of the fourth-power compressibility drag rise (none: no rise)",
        gt=0.3, le=1.2)
    compressibility: Literal["none", "prandtl-glauert"] = _f(
        "none", "-", "compressibility correction of the lift"
    )
    table: str | None = _f(None, "-", "C81 airfoil table, path relative to the model file")

    @field_validator("drag_coefficients")
    @classmethod
    def _three(cls, v: list[float]) -> list[float]:
        if len(v) != 3:
            raise ValueError(f"needs exactly three coefficients [d0, d1, d2], got {len(v)}")
        if v[0] < 0.0:
            raise ValueError("d0 (the minimum drag) cannot be negative")
        return v

    @model_validator(mode="after")
    def _table_or_polar(self) -> "AirfoilSpec":
        polar_keys = {"lift_slope", "zero_lift_angle_deg", "drag_coefficients", "max_lift_coefficient", "stall",
                      "post_stall_width_deg", "drag_divergence_mach"}
        clash = sorted(polar_keys & self.model_fields_set)
        if self.table is not None and clash:
            raise ValueError(f"give either 'table' or the polar keys, not both (found {', '.join(clash)})")
        return self


class StabiliserBarSpec(_Strict):
    """A Bell-Hiller stabiliser bar (flybar with two paddles) on this rotor's hub (flight dynamics only)."""

    paddle_inertia: float = _f(..., "kg m^2", "flap inertia of one paddle with its half of the bar about the teeter axis",
                               gt=0.0)
    paddle_inner_radius: float = _f(..., "m", "inner end of a paddle, from the shaft", ge=0.0)
    paddle_outer_radius: float = _f(..., "m", "outer end of a paddle, from the shaft", gt=0.0)
    paddle_chord: float = _f(..., "m", "paddle chord", gt=0.0)
    paddle_lift_slope: float = _f(5.73, "1/rad", "paddle section lift-curve slope", gt=0.0, le=10.0)
    paddle_pitch_gain: float = _f(1.0, "-", "paddle cyclic pitch per swashplate cyclic", gt=0.0, le=5.0)
    swashplate_gain: float = _f(1.0, "-", "direct blade cyclic per swashplate cyclic (R/C 'Bell' share)",
                                ge=0.0, le=5.0)
    bar_gain: float = _f(0.0, "-", "blade cyclic per bar flapping angle (R/C 'Hiller' share)", ge=0.0, le=5.0)

    @model_validator(mode="after")
    def _radii(self) -> "StabiliserBarSpec":
        if self.paddle_outer_radius <= self.paddle_inner_radius:
            raise ValueError(f"paddle_outer_radius ({self.paddle_outer_radius} m) must exceed paddle_inner_radius "
                             f"({self.paddle_inner_radius} m)")
        if self.swashplate_gain == 0.0 and self.bar_gain == 0.0:
            raise ValueError("swashplate_gain and bar_gain are both 0: the swashplate would not reach the blades")
        return self


class RotorSpec(_Strict):
    """One rotor: geometry, speed, airfoil and hub."""

    name: str = _f(..., "-", "name used by [coaxial] and by --rotor", min_length=1)
    blades: int = _f(..., "-", "number of blades", ge=1, le=12)
    radius: float = _f(..., "m", "tip radius", gt=0.0)
    root_cutout: float = _f(0.0, "-", "fraction of the radius where the lifting blade starts", ge=0.0, lt=1.0)
    chord: float | None = _f(None, "m", "constant chord", gt=0.0)
    chord_root: float | None = _f(None, "m", "chord of a linear taper, extrapolated to the rotation axis", gt=0.0)
    chord_tip: float | None = _f(None, "m", "chord of a linear taper at the tip", gt=0.0)
    chord_table: TableSpec | None = _f(None, "m", "chord [m] versus r/R")
    twist_deg: float | None = _f(None, "deg", "linear twist, pitch at the tip minus pitch at the axis")
    twist_table_deg: TableSpec | None = _f(None, "deg", "twist [deg] versus r/R, added to the collective")
    rotor_speed: float = _f(..., "rad/s", "rotational speed", gt=0.0)
    rotor_speed_airplane: float | None = _f(
        None, "rad/s",
        "rotor speed at mast angle 90 deg (airplane mode); trim and flight model schedule Omega linearly in mast "
        "angle from rotor_speed at 0 deg, held exactly (default: rotor_speed in every mode)", gt=0.0)
    rotation: Literal["ccw", "cw"] = _f("ccw", "-", "sense of rotation seen from above in helicopter mode")
    tip_loss: Literal["prandtl", "none"] | float = _f(
        "prandtl", "-",
        "'prandtl', 'none', or B: the outer (1 - B) of the span has drag but no lift",
    )
    root_loss: bool = _f(False, "-", "apply Prandtl's loss factor at the root cutout too")
    airfoil: AirfoilSpec = _f(AirfoilSpec(), "-", "section aerodynamics")
    hub: Literal["articulated", "hingeless", "gimballed", "teetering"] = _f(
        "articulated", "-", "hub type (used by the forward-flight model)"
    )
    hinge_offset: float = _f(0.0, "-", "flap hinge offset, fraction of the radius", ge=0.0, lt=0.5)
    flap_inertia: float | None = _f(None, "kg m^2", "blade flap inertia about the hinge", gt=0.0)
    flap_spring: float = _f(0.0, "N m/rad", "flap spring at the hinge", ge=0.0)
    blade_mass: float | None = _f(None, "kg", "mass of one blade", gt=0.0)
    precone_deg: float = _f(0.0, "deg", "built-in coning of the blade", ge=-15.0, le=15.0)
    structure: BladeStructureSpec | None = _f(None, "-", "blade structural data for the aeroelastic models")
    stabiliser_bar: StabiliserBarSpec | None = _f(None, "-", "Bell-Hiller stabiliser bar on the hub (none by default)")

    @field_validator("tip_loss")
    @classmethod
    def _tip_loss_number(cls, v: Any) -> Any:
        if isinstance(v, float) and not 0.5 <= v <= 1.0:
            raise ValueError("a numeric tip-loss factor B must lie in [0.5, 1]")
        return v

    @model_validator(mode="after")
    def _one_chord_one_twist(self) -> "RotorSpec":
        chords = [self.chord is not None, self.chord_root is not None or self.chord_tip is not None,
                  self.chord_table is not None]
        if sum(chords) != 1:
            raise ValueError("give exactly one of: chord; chord_root and chord_tip; chord_table")
        if chords[1] and (self.chord_root is None or self.chord_tip is None):
            raise ValueError("a linear taper needs both chord_root and chord_tip")
        if self.twist_deg is not None and self.twist_table_deg is not None:
            raise ValueError("give twist_deg or twist_table_deg, not both")
        tip_speed = max(self.rotor_speed, self.rotor_speed_airplane or 0.0) * self.radius
        if tip_speed > MAX_TIP_SPEED:
            raise ValueError(f"rotor_speed x radius is a tip speed of {tip_speed:.4g} m/s; above "
                             f"{MAX_TIP_SPEED:.0f} m/s (tip Mach about 2) no model here applies")
        return self


MAX_TIP_SPEED = 700.0
"""Largest accepted rotor tip speed [m/s]: Mach 2 at sea level; rotors run at 150-250 m/s."""


class CoaxialSpec(_Strict):
    """Two rotors of the file forming a coaxial, counter-rotating pair."""

    upper: str = _f(..., "-", "name of the upper rotor")
    lower: str = _f(..., "-", "name of the lower rotor")
    spacing: float = _f(..., "m", "distance between the hub planes", gt=0.0)
    wake_contraction: float = _f(
        2.0, "-",
        "area ratio A/A_c of the upper wake where it meets the lower rotor (2 = fully contracted)",
        ge=1.0, le=2.0,
    )
    upper_interference: bool = _f(
        True, "-", "add the lower rotor's induced inflow, decayed over the spacing, at the upper rotor"
    )


class NumericsSpec(_Strict):
    """Discretisation choices."""

    radial_elements: int = _f(50, "-", "blade elements along the span", ge=5, le=1000)
    radial_spacing: Literal["uniform", "cosine"] = _f(
        "cosine", "-", "element spacing; 'cosine' clusters elements at the root and the tip"
    )


class ModelFile(_Strict):
    """A whole model file."""

    name: str = _f(..., "-", "model name", min_length=1)
    description: str = _f("", "-", "one line")
    atmosphere: AtmosphereSpec = _f(AtmosphereSpec(), "-", "flight-condition air")
    rotor: list[RotorSpec] = _f([], "-", "the rotors (none for a wing-only flutter model)")
    coaxial: CoaxialSpec | None = _f(None, "-", "a coaxial pair")
    airframe: AirframeSpec | None = _f(None, "-", "the aircraft around the rotors")
    wing: WingSpec | None = _f(None, "-", "the wing: geometry and polar (trim and flutter), trim layout, elastic semispan (flutter)")
    pylon: PylonSpec | None = _f(None, "-", "pylon (nacelle) at the wingtip, or on springs without a wing")
    flutter: FlutterSpec | None = _f(None, "-", "whirl-flutter operating condition and feedback gains")
    numerics: NumericsSpec = _f(NumericsSpec(), "-", "discretisation")
    body: BodySpec | None = _f(None, "-", "the symmetric aircraft for the body-freedom flutter model")
    assumptions: dict[str, str] = _f({}, "-", "each gap in the sources and what fills it")

    @model_validator(mode="after")
    def _names(self) -> "ModelFile":
        names = [r.name for r in self.rotor]
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise ValueError(f"rotor names must be unique; repeated: {', '.join(dupes)}")
        if self.coaxial is not None:
            for role in ("upper", "lower"):
                if getattr(self.coaxial, role) not in names:
                    raise ValueError(
                        f"coaxial.{role} = '{getattr(self.coaxial, role)}' names no rotor "
                        f"(rotors: {', '.join(names)})"
                    )
            if self.coaxial.upper == self.coaxial.lower:
                raise ValueError("coaxial.upper and coaxial.lower must be different rotors")
        if self.airframe is not None:
            refs = [(f"airframe.mast.{i}.rotors", n) for i, m in enumerate(self.airframe.mast) for n in m.rotors]
            if self.airframe.tail_rotor is not None:
                refs.append(("airframe.tail_rotor.rotor", self.airframe.tail_rotor.rotor))
            for key, name in refs:
                if name not in names:
                    raise ValueError(f"{key}: '{name}' names no rotor (rotors: {', '.join(names) or 'none'})")
        return self
