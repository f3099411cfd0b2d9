"""The vehicle: rotors on masts, airframe components and gravity, summed about the c.g.

Body axes x forward, y right, z down. Equilibrium of the coaxial-tiltrotor
seed (Rawal & Abhishek 2015, eqs. 129-130): F_B = sum of rotor, wing,
fuselage, tail forces + T_GB (0, 0, m g) = 0 and M_B = sum of moments about
the c.g. = 0. The vehicle's trim unknowns are its rotor controls (names in
:attr:`Vehicle.control_names`) followed by the pitch and roll attitude; each
rotor's flap harmonics and mean inflow follow as extra unknowns.

A single main rotor with a tail rotor: the tail rotor is a mast with a fixed
hub frame whose shaft lies along body +-y (:func:`~tiltrotor.flight.rotors.tail_rotor_frame`);
its loads come from the same blade-element rotor (:func:`~tiltrotor.flight.rotors.rotor_batch`)
in that frame, and its collective is the fourth control, balancing the yaw equation.

Pilot controls (option ``controls='pilot'`` with a :class:`~tiltrotor.flight.control_mixing.ControlMixing`):
the controls are then ``collective, longitudinal, lateral, pedal``, mixed
by nacelle angle into the rotor controls and the control-surface deflections
(elevator, aileron, rudder) in :meth:`Vehicle.loads`; the trim solves for
them instead of the rotor controls. ``controls='rotor'`` (default) keeps the
rotor controls as the inputs.

Rotor speed: a rotor mounted with an airplane-mode speed
(:attr:`~tiltrotor.flight.rotors.MountedRotor.airplane_speed`, the model file's
``rotor_speed_airplane``) turns at Omega(beta_M), linear in the mast angle of each
evaluation (:func:`~tiltrotor.flight.rotors.scheduled_rotor_speed`), held exactly by its
motor; the trim, the flight model and its linearisation all see that speed. Any other
rotor turns at its ``rotor_speed``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from tiltrotor.errors import InputError
from tiltrotor.flight.components import cross, vector3
from tiltrotor.flight.frames import gravity_to_body, mast_axis, relative_wind_gravity
from tiltrotor.flight.rotors import (Mast, RotorModelOptions, alike_masts_loads, mast_loads, n_rotor_states,
                                    single_rotor_masts_alike)
from tiltrotor.physics.atmosphere import G0


def _rows(a, shape) -> np.ndarray:
    """``a`` as a float array broadcast to ``shape`` (read-only view; no copy, no call when it has the shape)."""
    a = np.asarray(a, float)
    if a.shape == shape:
        if a.flags.writeable:
            a = a.view()
            a.flags.writeable = False
        return a
    return np.broadcast_to(a, shape)


@dataclass(frozen=True)
class Vehicle:
    """Everything the trim needs, SI units.

    Attributes
    ----------
    name : str
    mass : float
        [kg].
    cg, cg_travel : ndarray (3,)
        c.g. at mast angle 0 and its shift to mast angle 90 deg, body axes [m].
    masts : tuple of Mast
    components : tuple of AeroSurface or Fuselage
    density, speed_of_sound : float
    options : RotorModelOptions
    rotor_download : bool
        Surfaces with a slipstream fraction see the rotor wake (far-wake speed
        2 lambda_0 Omega R of the mast's last rotor, along -mast axis).
    mixing : ControlMixing or None
        The pilot-control mixing by nacelle angle (:mod:`tiltrotor.flight.control_mixing`).
    controls : {'rotor', 'pilot'}
        Inputs of :meth:`loads` and unknowns of the trim: the rotor controls
        (default) or the pilot controls through ``mixing``.
    """

    name: str
    mass: float
    cg: np.ndarray
    cg_travel: np.ndarray
    masts: tuple[Mast, ...]
    components: tuple
    density: float
    speed_of_sound: float
    options: RotorModelOptions = field(default_factory=RotorModelOptions)
    rotor_download: bool = False
    mixing: object = None
    controls: str = "rotor"

    def __post_init__(self):
        if self.controls not in ("rotor", "pilot"):
            raise InputError(f"vehicle {self.name}: controls must be 'rotor' or 'pilot', got {self.controls!r}")
        if self.controls == "pilot" and self.mixing is None:
            raise InputError(f"vehicle {self.name}: pilot controls need a control mixing "
                             "([airframe.controls] in the model file)")

    def with_controls(self, controls: str | None) -> "Vehicle":
        """A copy with ``controls`` 'rotor' or 'pilot' (None: this vehicle); pilot controls without a
        mixing of the model file get the default :class:`ControlMixing` (no control surfaces)."""
        if controls is None or controls == self.controls:
            return self
        mixing = self.mixing
        if controls == "pilot" and mixing is None:
            from tiltrotor.flight.control_mixing import ControlMixing

            mixing = ControlMixing()
        return replace(self, controls=controls, mixing=mixing)

    # ---- configuration --------------------------------------------------------
    @property
    def configuration(self) -> str:
        """'coaxial', 'side-by-side', 'tail-rotor' (one main rotor and a tail rotor) or 'single'."""
        tails = [m for m in self.masts if m.is_tail_rotor]
        if tails:
            if len(tails) == 1 and len(self.masts) == 2 and not self.masts[0].is_tail_rotor \
                    and len(self.masts[0].rotors) == 1 and len(tails[0].rotors) == 1:
                return "tail-rotor"
            raise InputError(f"vehicle {self.name}: a tail rotor needs exactly one single main rotor before it")
        if len(self.masts) == 1 and self.masts[0].coaxial:
            return "coaxial"
        if len(self.masts) == 2 and all(len(m.rotors) == 1 for m in self.masts):
            return "side-by-side"
        if len(self.masts) == 1:
            return "single"
        raise InputError(f"vehicle {self.name}: unsupported rotor arrangement ({len(self.masts)} masts)")

    @property
    def masts_alike(self) -> bool:
        """Masts of one rotor each, all of one geometry (a side-by-side tiltrotor): their rotors in one batch; cached.

        :func:`~tiltrotor.flight.rotors.alike_masts_loads`: the same loads to round-off, about half the
        rotors' per-call cost for the small batches of a simulation.
        """
        hit = self.__dict__.get("_masts_alike")
        if hit is None:
            hit = single_rotor_masts_alike(self.masts)
            self.__dict__["_masts_alike"] = hit
        return hit

    @property
    def control_names(self) -> tuple[str, ...]:
        """Inputs: :attr:`rotor_control_names`, or the pilot controls with ``controls='pilot'``."""
        if self.controls == "pilot":
            return tuple(self.mixing.pilot_names)
        return self.rotor_control_names

    @property
    def upper_direction(self) -> int:
        """Rotation (+1 counter-clockwise from above) of the first rotor (the coaxial upper one)."""
        return int(self.masts[0].rotors[0].rotor.direction)

    def mixing_matrix(self, mast_angle: float) -> np.ndarray:
        """The pilot-to-rotor-and-surface matrix at beta_M (:meth:`ControlMixing.matrix`)."""
        return self.mixing.matrix(self.configuration, self.rotor_control_names, mast_angle, self.upper_direction)

    @property
    def rotor_control_names(self) -> tuple[str, ...]:
        """The rotor controls of the configuration [rad]."""
        kind = self.configuration
        if kind == "coaxial":
            return ("collective_upper", "collective_lower", "cyclic_cos", "cyclic_sin")
        if kind == "side-by-side":
            return ("collective", "collective_differential", "cyclic_sin", "cyclic_sin_differential")
        if kind == "tail-rotor":
            return ("collective", "cyclic_cos", "cyclic_sin", "collective_tail")
        return ("collective", "cyclic_cos", "cyclic_sin")          # a single rotor (flight dynamics only)

    @property
    def rotor_state_names(self) -> list[str]:
        """Names of the rotor states: per rotor ``<rotor>.beta_0``, ``beta_<k>c``, ``beta_<k>s``, ``lambda_0``."""
        h = self.options.harmonics
        flap = ["beta_0"] + [f"beta_{k}{t}" for k in range(1, h + 1) for t in ("c", "s")] + ["lambda_0"]
        return [f"{mr.rotor.name}.{n}" for m in self.masts for mr in m.rotors for n in flap]

    @property
    def unknown_names(self) -> list[str]:
        if self.configuration == "single":
            raise InputError(f"vehicle {self.name}: a single rotor cannot balance its torque without a tail rotor; "
                             "trim needs a coaxial or side-by-side pair or an [airframe.tail_rotor]")
        h = self.options.harmonics
        flap = ["beta_0"] + [f"beta_{k}{t}" for k in range(1, h + 1) for t in ("c", "s")] + ["lambda_0"]
        rotor = [f"{mr.rotor.name}.{n}" for m in self.masts for mr in m.rotors for n in flap]
        return list(self.control_names) + ["pitch_attitude", "roll_attitude"] + rotor

    @property
    def weight(self) -> float:
        return self.mass * G0

    @property
    def reference_radius(self) -> float:
        return self.masts[0].rotors[0].rotor.radius

    @property
    def rotor_speed_scheduled(self) -> bool:
        """Some rotor's speed follows the mast angle (:attr:`~tiltrotor.flight.rotors.MountedRotor.airplane_speed`)."""
        return any(mr.scheduled for m in self.masts for mr in m.rotors)

    def rotor_speeds(self, mast_angle) -> list:
        """Omega [rad/s] of every rotor (masts in order) at ``mast_angle`` [rad]: float, or (B,) for beta_M (B,).

        The scheduled speed of a rotor with ``airplane_speed``
        (:func:`~tiltrotor.flight.rotors.scheduled_rotor_speed`), else its ``rotor_speed``.
        """
        return [mr.speed_at(mast_angle) for m in self.masts for mr in m.rotors]

    def without_rotor_speed_schedule(self) -> "Vehicle":
        """A copy whose rotors keep their helicopter-mode ``rotor_speed`` at every mast angle (cached); this
        vehicle when none is scheduled."""
        if not self.rotor_speed_scheduled:
            return self
        hit = self.__dict__.get("_unscheduled")
        if hit is None:
            masts = tuple(replace(m, rotors=tuple(replace(mr, airplane_speed=None) for mr in m.rotors))
                          for m in self.masts)
            hit = replace(self, masts=masts)
            self.__dict__["_unscheduled"] = hit
        return hit

    def cg_at(self, mast_angle: float) -> np.ndarray:
        """c.g. from the reference point at mast angle beta_M [m] (linear travel); (B, 3) for beta_M (B,)."""
        return self.cg + self.cg_travel * (np.asarray(mast_angle, float)[..., None] / (0.5 * np.pi))

    def without(self, *names: str) -> "Vehicle":
        """A copy without the components whose name starts with any of ``names`` (e.g. 'wing')."""
        keep = tuple(c for c in self.components if not any(c.name.startswith(n) for n in names))
        return replace(self, components=keep)

    def rotor_controls(self, c: np.ndarray) -> list[list[np.ndarray]]:
        """Per mast, per rotor: (B, 3) collective, cyclic cos, cyclic sin in the rotor's own azimuth.

        Single rotor: (collective, cyclic_cos, cyclic_sin) as they are; with a tail
        rotor, its collective ``collective_tail`` and no cyclic.
        Coaxial: the cyclics are common to both rotors in the sense of one fixed-frame
        disk tilt; the counter-rotating rotor's own-azimuth lateral cyclic is therefore
        -theta_1c (its azimuth runs the other way). Side-by-side: the rotor on the right
        (y > 0) gets collective + differential and cyclic_sin + differential.
        """
        z = np.zeros(c.shape[0])
        if self.configuration == "coaxial":
            (m,) = self.masts
            d0 = m.rotors[0].rotor.direction
            d1 = m.rotors[1].rotor.direction
            return [[vector3(c[:, 0], c[:, 2], c[:, 3]),
                     vector3(c[:, 1], (d0 * d1) * c[:, 2], c[:, 3])]]
        if self.configuration == "single":
            return [[vector3(c[:, 0], c[:, 1], c[:, 2])]]
        if self.configuration == "tail-rotor":
            return [[vector3(c[:, 0], c[:, 1], c[:, 2])], [vector3(c[:, 3], z, z)]]
        out = []
        for m in self.masts:
            s = 1.0 if m.pivot[1] > 0 else -1.0
            out.append([vector3(c[:, 0] + s * c[:, 1], z, c[:, 2] + s * c[:, 3])])
        return out

    # ---- equilibrium --------------------------------------------------------------
    def evaluate(self, unknowns: np.ndarray, speed: float, mast_angle: float, climb_angle: float = 0.0) -> dict:
        """Residuals and loads of a batch of trim unknown vectors.

        The steady straight flight of the trim: the air velocity
        ``T_GB V_G(speed, climb_angle)`` in body axes, no body rates, the
        attitude from the unknowns; the force and moment sum is
        :meth:`loads` (the one the flight-dynamics model integrates).

        Parameters
        ----------
        unknowns : ndarray (B, n)
            Layout of :attr:`unknown_names`.
        speed, mast_angle, climb_angle : float
            [m/s], beta_M [rad], flight-path angle [rad]; ``speed`` and ``mast_angle``
            may also be (B,), one per row (rotor controls only: the pilot mixing takes one
            mast angle), so that several flight conditions share one batch.

        Returns
        -------
        dict
            ``residual`` (B, n): forces over the weight, moments over weight x
            rotor radius, then the rotor state equations; ``force``, ``moment``
            (B, 3); ``power`` (B,) [W]; ``rotors`` list of per-rotor dicts;
            ``components`` name -> (force, moment) of the first batch member.
        """
        z = np.atleast_2d(unknowns)
        nc = len(self.control_names)
        c, pitch, roll = z[:, :nc], z[:, nc], z[:, nc + 1]
        tgb = gravity_to_body(roll, pitch)                                   # (B, 3, 3)
        v_g = relative_wind_gravity(speed, climb_angle)
        v_body = tgb @ v_g if v_g.ndim == 1 else (tgb @ v_g[..., None])[..., 0]   # (B, 3)
        return self.loads(c, z[:, nc + 2:], v_body, mast_angle, roll=roll, pitch=pitch)

    def loads(self, controls: np.ndarray, rotor_states: np.ndarray, v_body: np.ndarray, mast_angle: float,
              roll=0.0, pitch=0.0, body_rates: np.ndarray | None = None, gravity: bool = True,
              body_accelerations: np.ndarray | None = None, flap_rates: np.ndarray | None = None,
              inflow_harmonics: np.ndarray | None = None, airframe: bool = True) -> dict:
        """Force and moment about the c.g. of rotors, airframe and (optionally) gravity, for a batch.

        The one force and moment sum of the vehicle, used by the trim
        (:meth:`evaluate`) and the flight-dynamics model
        (:class:`tiltrotor.flight.dynamic_model.FlightDynamicsModel`).

        Parameters
        ----------
        controls : ndarray (B, n_c)
            The controls of :attr:`control_names` [rad]: the rotor controls, or the
            pilot controls, mixed at ``mast_angle`` into rotor controls and
            control-surface deflections (``controls='pilot'``).
        rotor_states : ndarray (B, n_rotors (2 + 2H))
            Each rotor's flap harmonics [rad] and mean induced inflow lambda_0 [-].
        v_body : ndarray (B, 3)
            Air velocity relative to the aircraft at the c.g., body axes [m/s]
            (-(u, v, w) in still air).
        mast_angle : float
            beta_M [rad] (also the rotor speed of scheduled rotors, :meth:`rotor_speeds`).
        roll, pitch : float or ndarray (B,)
            phi, theta [rad], for the weight in body axes.
        body_rates : ndarray (B, 3), optional
            (p, q, r) [rad/s]: passed to :func:`~tiltrotor.flight.rotors.mast_loads`
            (hub motion in the flap equation, hub velocity omega x r) and giving
            each airframe component the local air velocity
            v_body - omega x (r_component - r_cg). None: no rates (the trim).
        gravity : bool
            Include the weight T_GB (0, 0, m g) in the force (the trim does;
            the dynamic model leaves gravity to the rigid-body equations).
        body_accelerations : ndarray (B, 3), optional
            (p_dot, q_dot, r_dot) [rad/s^2] for the hub angular-acceleration
            terms of the flap equation (:func:`~tiltrotor.flight.rotors.mast_loads`);
            None: none.
        flap_rates : ndarray (B, n_rotors (1 + 2H)), optional
            d/d psi of each rotor's flap harmonics, rotors in order (dynamic
            flapping, :func:`~tiltrotor.flight.rotors.rotor_batch`); the result
            then has ``flap_accel`` (B, n_rotors (1 + 2H)), d^2/d psi^2.
        inflow_harmonics : ndarray (B, 2 n_rotors), optional
            Each rotor's first-harmonic inflow (lambda_1c, lambda_1s), own azimuth,
            rotors in order (dynamic Pitt-Peters, :func:`~tiltrotor.flight.rotors.rotor_batch`);
            None: the static distribution of ``options.inflow``.
        airframe : bool
            False leaves the airframe components out of ``force``, ``moment``
            and ``components`` (the rotor equations do not depend on them: the
            quasi-static rotor solve's Jacobian needs only ``rotor_residual``).

        Returns
        -------
        dict
            As :meth:`evaluate`: ``residual``, ``force``, ``moment``, ``power``,
            ``rotors``, ``components``, ``v_body``; plus ``rotor_residual``
            (B, n_rotor_states), the rotor flap and inflow equations alone, and
            ``component_rows`` name -> (force, moment) (B, 3) of every batch member.
        """
        c = np.atleast_2d(controls)
        b = c.shape[0]
        v_body = _rows(v_body, (b, 3))
        z_rot = _rows(rotor_states, (b, np.shape(rotor_states)[-1]))
        roll = _rows(roll, (b,))
        pitch = _rows(pitch, (b,))
        rates = None if body_rates is None else _rows(body_rates, (b, 3))
        accel = None if body_accelerations is None else _rows(body_accelerations, (b, 3))
        if accel is not None and rates is None:
            rates = np.zeros((b, 3))
        deflections = {}
        if self.controls == "pilot":
            c, surf = self.mixing.apply(c, self.configuration, self.rotor_control_names, mast_angle,
                                        self.upper_direction)
            from tiltrotor.flight.control_mixing import SURFACE_COMPONENTS

            deflections = {SURFACE_COMPONENTS[k]: v for k, v in surf.items()}
        cg = self.cg_at(mast_angle)
        if gravity:
            force = (gravity_to_body(roll, pitch) @ np.array([0.0, 0.0, self.weight]))
        else:
            force = np.zeros((b, 3))
        moment = np.zeros_like(force)
        ns = n_rotor_states(self.options)
        nf = ns - 1
        k = 0
        kf = 0
        rates_f = None if flap_rates is None else _rows(flap_rates, (b, np.shape(flap_rates)[-1]))
        ctrl = self.rotor_controls(c)
        harm = None if inflow_harmonics is None else _rows(inflow_harmonics, (b, np.shape(inflow_harmonics)[-1]))
        kh = 0
        rotor_res, rotors, wake = [], [], []
        per_mast = []                                  # each mast's rotor states, flap rates, inflow harmonics
        for m in self.masts:
            states, frates, harms = [], [], []
            for _ in m.rotors:
                states.append(z_rot[:, k:k + ns])
                k += ns
                if rates_f is not None:
                    frates.append(rates_f[:, kf:kf + nf])
                    kf += nf
                if harm is not None:
                    harms.append(harm[:, kh:kh + 2])
                    kh += 2
            per_mast.append((states, frates if rates_f is not None else None, harms if harm is not None else None))
        kw = dict(body_rates=rates, body_accelerations=accel)
        if self.masts_alike:
            sums = alike_masts_loads(self.masts, mast_angle, v_body, ctrl, [p[0] for p in per_mast], cg,
                                     self.density, self.speed_of_sound, self.options,
                                     flap_rates=None if rates_f is None else [p[1] for p in per_mast],
                                     inflow_harmonics=None if harm is None else [p[2] for p in per_mast], **kw)
        else:
            sums = [mast_loads(m, mast_angle, v_body, ctrl[mi], p[0], cg, self.density, self.speed_of_sound,
                               self.options, flap_rates=p[1], inflow_harmonics=p[2], **kw)
                    for mi, (m, p) in enumerate(zip(self.masts, per_mast))]
        for m, (f, mo, res, out) in zip(self.masts, sums):
            force, moment = force + f, moment + mo
            rotor_res.append(res)
            rotors += out
            if not m.is_tail_rotor:
                last = m.rotors[-1]
                om = last.rotor_speed_at(mast_angle)
                wake.append(2.0 * out[-1]["lam0"] * (last.rotor.tip_speed if om is None else om * last.rotor.radius))
        comp, comp_rows = {}, {}
        axis = mast_axis(mast_angle)
        wake_speed = np.add.reduce(np.asarray(wake), 0) / len(wake) if wake else None     # their mean
        for cpt in (self.components if airframe else ()):
            v_local = v_body if rates is None else v_body - cross(rates, np.asarray(cpt.position, float) - cg)
            f, mo = self._component_loads(cpt, v_local, mast_angle, wake_speed, axis, cg,
                                          deflections.get(getattr(cpt, "control_group", "") or cpt.name))
            force = force + f
            moment = moment + mo
            comp[cpt.name] = (f[0], mo[0])
            comp_rows[cpt.name] = (f, mo)
        w = self.weight
        residual = np.concatenate([force / w, moment / (w * self.reference_radius)] + rotor_res, axis=-1)
        power = sum(r["power"] for r in rotors)
        out = {"residual": residual, "force": force, "moment": moment, "power": power, "rotors": rotors,
               "components": comp, "component_rows": comp_rows, "v_body": v_body, "rotor_residual": residual[:, 6:]}
        if rates_f is not None:
            out["flap_accel"] = np.concatenate([r["flap_accel"] for r in rotors], axis=-1)
        return out

    def _component_loads(self, cpt, v_air, mast_angle, wake_speed, axis, cg, deflection=None):
        """Component force and moment about the c.g. for a batch (B, 3); ``deflection`` (B,) of its control surface."""
        frac = getattr(cpt, "slipstream_fraction", 0.0) if self.rotor_download else 0.0
        kw = {} if deflection is None else {"deflection": deflection}
        f, m = cpt.loads(v_air, self.density, mast_angle, **kw)
        if frac > 0.0:
            f2, m2 = cpt.loads(v_air - wake_speed[:, None] * axis, self.density, mast_angle, **kw)
            f, m = (1 - frac) * f + frac * f2, (1 - frac) * m + frac * m2
        return f, m - cross(cg, f)
