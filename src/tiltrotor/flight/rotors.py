"""Rotors on tilting masts: single, coaxial pair (seed case-4 inflow), side-by-side pair.

Each rotor's periodic state is carried as unknowns of the vehicle trim
(flap harmonics beta_0, beta_nc, beta_ns and the mean induced inflow
lambda_0), so the whole trim is one Newton iteration whose Jacobian columns
are evaluated as one batch on the azimuth x radius grid (the method of
:func:`tiltrotor.rotor.forward_flight.solve_rotor`, whose blade-element,
flapping and hub-load formulas this module reuses; docs/forward-flight.md).

Inflow per rotor: lambda(x, psi) = mu_z + lambda_0 [1 + k_x x cos(psi - psi_w)
+ k_y x sin(psi - psi_w)] with Drees' k_x, k_y (seed eqs. 77-78). The single
rotor and the upper rotor of a coaxial pair obey Glauert's momentum equation
lambda_0 2 sqrt(mu^2 + lambda^2) = C_T (seed eqs. 22-24); the lower rotor
of a pair sees the mass-averaged lambda_0 = lambda_iu + lambda_il with
lambda_il from the seed's case-4 momentum balance, eq. (31) rebuilt in its
docs/seeds/coaxial-tiltrotor.md §2.3 (the equation of :func:`tiltrotor.rotor.momentum.lower_rotor_induced`,
solved here inside the trim's Newton iteration).

The flap equation and the hub-load reduction are those of
:mod:`tiltrotor.rotor.flap_equation`, with the body angular velocity and
acceleration resolved in each hub frame (gyroscopic and angular-acceleration
flap moments, the hub rotation's velocity through the blades, and the hub's
velocity omega x r about the c.g.); the steady trim passes none (zero rates).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tiltrotor.errors import InputError
from tiltrotor.flight.components import cross
from tiltrotor.flight.frames import hub_to_body
from tiltrotor.rotor.blade_element import BladeGrid, lift_weight, section_loads
from tiltrotor.rotor.flap_equation import NO_MOTION, FlapEquation, HubMotion
from tiltrotor.rotor.flapping import (FlapProperties, flap_properties, harmonic_projection, harmonic_series,
                                     harmonic_trig, mean_last)
from tiltrotor.rotor.geometry import Rotor
from tiltrotor.rotor.inflow import PITT_PETERS_L_MATRIX, drees_factors, skew_tangent


#: Values of :attr:`RotorModelOptions.inflow`.
INFLOW_DISTRIBUTIONS = ("drees", "uniform", "pitt-peters")


@dataclass(frozen=True)
class RotorModelOptions:
    """Discretisation of the rotors inside the trim.

    Attributes
    ----------
    harmonics : int
        Flapping harmonics (1: beta_0, beta_1c, beta_1s).
    azimuths, elements : int
        Grid size (azimuths > 4 harmonics).
    inflow : {'drees', 'uniform', 'pitt-peters'}
        Linear inflow distribution lambda_0 (1 + k_x x cos psi + k_y x sin psi) about
        the Glauert mean lambda_0 (seed: Drees; 'pitt-peters' the static Pitt & Peters
        1981 gradient k_x = K tan(chi/2), k_y = 0, of :mod:`tiltrotor.rotor.inflow`).
    pitt_peters_constant : float
        K of 'pitt-peters': :data:`~tiltrotor.rotor.inflow.PITT_PETERS_L_MATRIX` = 15 pi/32
        (default) or :data:`~tiltrotor.rotor.inflow.PITT_PETERS_TEXTBOOK` = 15 pi/23
        (Leishman's table, the helicopter-downwash seed).
    tip_loss : bool
        Prandtl's factor B = 1 - sqrt(2 C_T)/N_b (the seed has none).
    """

    harmonics: int = 1
    azimuths: int = 24
    elements: int = 20
    inflow: str = "drees"
    tip_loss: bool = False
    pitt_peters_constant: float = PITT_PETERS_L_MATRIX

    def __post_init__(self):
        if self.inflow not in INFLOW_DISTRIBUTIONS:
            raise InputError(f"RotorModelOptions.inflow must be one of {', '.join(INFLOW_DISTRIBUTIONS)}, "
                             f"got {self.inflow!r}")


def scheduled_rotor_speed(hover_speed: float, airplane_speed: float, mast_angle):
    """Omega [rad/s] of a rotor scheduled linearly in the mast angle between two modes.

    Omega = (1 - f) Omega_0 + f Omega_90 with f = beta_M / (pi/2) clipped to [0, 1]:
    ``hover_speed`` Omega_0 at mast angle 0 (helicopter mode), ``airplane_speed`` Omega_90 at
    90 deg (the model file's ``rotor_speed`` and ``rotor_speed_airplane``). ``mast_angle`` [rad]
    is a float (a float is returned) or an array (B,) (an array). The one formula of the schedule:
    :func:`tiltrotor.models.build.rotor_speed_schedule` (the trim command's rotor variants) and the
    flight model (:meth:`MountedRotor.rotor_speed_at`) both call it, so the two agree to the bit.
    """
    if np.ndim(mast_angle) == 0:
        f = min(max(float(mast_angle) / (0.5 * np.pi), 0.0), 1.0)
    else:
        f = np.clip(np.asarray(mast_angle, float) / (0.5 * np.pi), 0.0, 1.0)
    return (1.0 - f) * hover_speed + f * airplane_speed


@dataclass(frozen=True)
class MountedRotor:
    """A rotor, its flap properties and grid, and its hub distance from the mast pivot [m].

    Attributes
    ----------
    rotor : Rotor
        Its ``rotor_speed`` is the helicopter-mode Omega_0 [rad/s].
    flap : FlapProperties
        Of the blade (no rotor-speed dependence: the flap equation takes Omega at each call).
    grid : BladeGrid
        Nondimensional azimuth x radius grid (no rotor-speed dependence).
    distance : float
        Hub from the mast pivot [m].
    airplane_speed : float, optional
        Omega_90 [rad/s] at mast angle 90 deg: the rotor then turns at
        :func:`scheduled_rotor_speed` of the mast angle (the motor or governor is taken to hold the
        scheduled speed exactly; no drive-train dynamics). None: ``rotor.rotor_speed`` at every
        mast angle.
    """

    rotor: Rotor
    flap: FlapProperties
    grid: BladeGrid
    distance: float
    airplane_speed: float | None = None

    @classmethod
    def make(cls, rotor: Rotor, distance: float, options: RotorModelOptions,
             airplane_speed: float | None = None) -> "MountedRotor":
        return cls(rotor, flap_properties(rotor), BladeGrid.make(rotor, options.azimuths, options.elements), distance,
                   None if airplane_speed is None else float(airplane_speed))

    @property
    def scheduled(self) -> bool:
        """The rotor speed follows the mast angle (``airplane_speed`` given)."""
        return self.airplane_speed is not None

    def rotor_speed_at(self, mast_angle):
        """Omega [rad/s] at ``mast_angle`` [rad] (float or (B,)), or None when the rotor keeps ``rotor.rotor_speed``."""
        if self.airplane_speed is None:
            return None
        return scheduled_rotor_speed(self.rotor.rotor_speed, self.airplane_speed, mast_angle)

    def speed_at(self, mast_angle):
        """Omega [rad/s] at ``mast_angle`` [rad]: :meth:`rotor_speed_at`, or the rotor's own speed."""
        om = self.rotor_speed_at(mast_angle)
        return self.rotor.rotor_speed if om is None else om


@dataclass(frozen=True)
class Mast:
    """A tilting mast (or nacelle) with one rotor or a coaxial pair.

    Attributes
    ----------
    rotors : tuple of MountedRotor
        One rotor, or (upper, lower) of a coaxial pair (upper: nearer the hub end
        of the mast, the front rotor in airplane mode).
    pivot : ndarray (3,)
        Tilt pivot from the reference point, body axes [m].
    wake_contraction : float
        f_c = A/A_c of the coaxial lower rotor (seed case 4: 2).
    shaft_tilt : float
        Fixed forward tilt of the shaft added to the mast angle [rad] (a
        helicopter's shaft tilt; the hub frame is T_NR->B(beta_M + tilt)).
    fixed_frame : ndarray (3, 3), optional
        A hub frame that does not tilt with the mast angle: T_NR->B with columns
        the hub x, y, z (shaft) axes in body axes (a tail rotor,
        :func:`tail_rotor_frame`). None: the tilting mast of
        :func:`~tiltrotor.flight.frames.hub_to_body`.
    """

    rotors: tuple[MountedRotor, ...]
    pivot: np.ndarray
    wake_contraction: float = 2.0
    shaft_tilt: float = 0.0
    fixed_frame: np.ndarray | None = None

    @property
    def coaxial(self) -> bool:
        return len(self.rotors) == 2

    @property
    def is_tail_rotor(self) -> bool:
        return self.fixed_frame is not None

    def frame(self, mast_angle: float) -> np.ndarray:
        """T_NR->B, hub to body axes: v_B = T v_NR."""
        if self.fixed_frame is not None:
            return np.asarray(self.fixed_frame, float)
        if np.ndim(mast_angle) != 0:
            return hub_to_body(mast_angle + self.shaft_tilt)
        cache = self.__dict__.setdefault("_frames", {})     # per mast angle: the frame is built once
        key = float(mast_angle)
        t = cache.get(key)
        if t is None:
            if len(cache) > 64:
                cache.clear()
            t = hub_to_body(mast_angle + self.shaft_tilt)
            t.flags.writeable = False
            cache[key] = t
        return t

    @property
    def same_geometry(self) -> bool:
        """A coaxial pair whose rotors differ at most in name and sense (one batch serves both); cached."""
        hit = self.__dict__.get("_same_geometry")
        if hit is None:
            hit = self.coaxial and _same_geometry(*self.rotors)
            self.__dict__["_same_geometry"] = hit
        return hit

    def hub_position(self, index: int, mast_angle: float) -> np.ndarray:
        """Hub of rotor ``index`` from the reference point, body axes [m]."""
        return self.pivot + self.rotors[index].distance * self.frame(mast_angle)[..., :, 2]


def tail_rotor_frame(thrust_sign: float, cant: float = 0.0) -> np.ndarray:
    """Hub frame of a tail rotor, T_NR->B (columns: hub x, y, z in body axes).

    The shaft (hub z, the thrust direction) is body ``thrust_sign`` y, canted by
    ``cant`` [rad] about body x towards body -z (up: a canted tail rotor lifts);
    hub x is aft (body -x), the plane of the advance ratio as on a main rotor,
    and hub y = z x x completes the right-handed frame. The rotor's own
    ``rotation`` key is its sense about the hub z (the thrust) axis.
    """
    s = 1.0 if thrust_sign >= 0 else -1.0
    z = np.array([0.0, s * np.cos(cant), -np.sin(cant)])
    x = np.array([-1.0, 0.0, 0.0])
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1)


def n_rotor_states(options: RotorModelOptions) -> int:
    """Unknowns per rotor: 1 + 2 harmonics flap coefficients and lambda_0."""
    return 2 + 2 * options.harmonics


def rotor_batch(mr: MountedRotor, wind: np.ndarray, controls: np.ndarray, states: np.ndarray, density: float,
                speed_of_sound: float, options: RotorModelOptions, direction=None,
                hub_motion: HubMotion = NO_MOTION, flap_rates: np.ndarray | None = None,
                inflow_harmonics: np.ndarray | None = None, rotor_speed=None) -> dict:
    """Flap residuals, thrust and hub loads of one rotor for a batch.

    Parameters
    ----------
    mr : MountedRotor
    wind : ndarray (B, 3)
        Air velocity relative to the hub, hub frame (x aft, y right, z up) [m/s].
    controls : ndarray (B, 3)
        Collective, cyclic cos, cyclic sin in the rotor's own azimuth [rad].
    states : ndarray (B, 2 + 2 H)
        Flap harmonics [rad] and lambda_0 [-].
    density, speed_of_sound : float
    options : RotorModelOptions
    direction : ndarray (B,), optional
        Sense of rotation per batch row (+1 CCW, -1 CW), to evaluate two rotors of
        identical geometry in one batch; default the rotor's own.
    hub_motion : HubMotion, optional
        Hub angular velocity and acceleration in the (right-handed) hub frame,
        entries float or (B,); default at rest.
    flap_rates : ndarray (B, 1 + 2H), optional
        d/d psi of the flap harmonics (their time rates over Omega) [rad]: the
        harmonics become multiblade coordinates that vary slowly over a
        revolution (constant-coefficient approximation, Johnson, *Rotorcraft
        Aeromechanics*, sec. 16.3). The blade's flap rate and acceleration are
        beta' = sum(a_k phi_k' + a_k' phi_k) and beta'' = sum(a_k phi_k'' +
        2 a_k' phi_k' + a_k'' phi_k); the a_k'' that satisfy the projected flap
        equation are returned as ``flap_accel`` and the hub loads use them.
        None: the steady periodic flapping of the trim.
    inflow_harmonics : ndarray (B, 2), optional
        First-harmonic induced inflow (lambda_1c, lambda_1s) in the rotor's own
        azimuth [-] (dynamic Pitt-Peters states): the inflow is then
        mu_z + lambda_0 + x (lambda_1c cos psi + lambda_1s sin psi). None: the
        harmonics of the static distribution of ``options.inflow``,
        :func:`inflow_harmonics_static` (the one formula both feed).
    rotor_speed : float or ndarray (B,), optional
        Omega [rad/s], one for the batch or one per row; default ``mr.rotor.rotor_speed``. Every
        Omega of the rotor follows it: the tip speed Omega R of the advance ratios, C_T, the
        section velocities and the first moments; the hub rates over Omega; the flap equation's
        I Omega^2 and centrifugal (I + e S) Omega^2 against the Omega-free spring k, i.e. the
        rotating flap frequency nu^2 = 1 + e S/I + k/(I Omega^2) of a hingeless or spring blade
        (:class:`~tiltrotor.rotor.flap_equation.FlapEquation`); the power Q Omega. ``states``,
        ``flap_rates`` and the results stay nondimensional in Omega of the row (lambda_0 over
        Omega R, d/d psi = (1/Omega) d/dt).

    Returns
    -------
    dict
        ``flap`` (B, 1+2H) flap residuals over I Omega^2; ``ct``, ``lam0``,
        ``mu``, ``mu_z`` (B,); ``force``, ``moment`` (B, 3) on the hub in the
        hub frame (moment z: the torque reaction -direction Q); ``power`` (B,) [W]; ``alpha`` and
        ``u_t`` (B, n_psi, n_x) the section angle of attack [rad] and in-plane velocity [m/s];
        with ``flap_rates``, ``flap_accel`` (B, 1 + 2H) d^2/d psi^2 of the harmonics [rad];
        ``inflow_harmonics`` (B, 2) the (lambda_1c, lambda_1s) used; ``first_moments``
        (B, 2) the aerodynamic thrust loading's first moments (C_1c, C_1s) =
        N_b <int F_z r (cos psi, sin psi) dr> / (rho A (Omega R)^2 R), own azimuth
        (the forcing of :class:`~tiltrotor.rotor.inflow.DynamicPittPeters`; C_1c > 0
        is more thrust over psi = 0); ``mu_x``, ``mu_y`` (B,); ``rotor_speed`` (B,) Omega [rad/s].
    """
    r, fp, g = mr.rotor, mr.flap, mr.grid
    b3 = (slice(None), None, None)
    if rotor_speed is None:
        om = om_grid = r.rotor_speed
        vt = r.tip_speed
    else:
        om = np.asarray(rotor_speed, float)
        om = float(om) if om.ndim == 0 else np.broadcast_to(om, wind.shape[:1])
        vt = om * r.radius
        om_grid = om if np.ndim(om) == 0 else om[b3]
    sign = float(r.direction) if direction is None else np.asarray(direction, float)
    mu_x, mu_y, mu_z = wind[:, 0] / vt, sign * wind[:, 1] / vt, -wind[:, 2] / vt
    mu = np.hypot(mu_x, mu_y)
    coeffs, lam0 = states[:, :-1], states[:, -1]
    psi = g.psi
    beta, d1, d2 = harmonic_series(coeffs, psi)
    if flap_rates is not None:
        rate_series = harmonic_series(np.asarray(flap_rates, float), psi)
        d1 = d1 + rate_series[0]
        d2 = d2 + 2.0 * rate_series[1]
    lam = mu_z + lam0
    if inflow_harmonics is None:
        l1c, l1s = inflow_harmonics_static(options, mu_x, mu_y, lam0, mu_z)
    else:
        harm = np.asarray(inflow_harmonics, float)
        l1c, l1s = harm[:, 0], harm[:, 1]
    pc = psi[None, :, None]
    cos_pc, sin_pc = harmonic_trig(pc, 1)
    inflow = mu_z[b3] + lam0[b3] + g.x * (l1c[b3] * cos_pc + l1s[b3] * sin_pc)
    pitch = controls[:, 0][b3] + r.twist(g.x) + controls[:, 1][b3] * cos_pc + controls[:, 2][b3] * sin_pc
    if options.tip_loss:
        ct_guess = np.abs(lam0) * 2.0 * np.hypot(mu, lam)
        weight = lift_weight(g.x, g.dx, (1.0 - np.sqrt(2.0 * ct_guess) / r.blades)[b3])
    else:
        weight = 1.0
    hub = hub_motion.mirrored(sign)
    rates = tuple(np.asarray(w, float)[..., None, None] for w in hub.rate_ratios(om))
    loads = section_loads(r, g.x, psi[:, None], pitch, beta[..., None], d1[..., None], inflow,
                          mu_x[b3], mu_y[b3], rates, density=density, speed_of_sound=speed_of_sound,
                          lift_weight=weight, tip_speed=None if rotor_speed is None else om_grid * r.radius)
    eq = FlapEquation(r, fp) if rotor_speed is None else FlapEquation(r, fp, om)
    m_aero = eq.aerodynamic_moment(loads.normal, g.x, g.dx)
    flap = harmonic_projection(eq.residual(psi, beta, d2, m_aero, hub) / eq.scale, psi, options.harmonics)
    accel = None
    if flap_rates is not None:
        # the residual is I Omega^2 beta'' + ...: the projected a_k'' that zero it are -flap (scale I Omega^2)
        accel = -flap
        d2 = d2 + harmonic_series(accel, psi)[0]
        flap = harmonic_projection(eq.residual(psi, beta, d2, m_aero, hub) / eq.scale, psi, options.harmonics)
    loads_hub = eq.hub_loads(loads, g.x, g.dx, psi, beta, d2, hub, reduce="mean").mirrored(sign)
    thrust, torque = loads_hub.aerodynamic_thrust, loads_hub.torque
    force, hub_moment = loads_hub.force, loads_hub.moment
    ct = thrust / (density * r.disk_area * vt * vt)
    moment_arm = (loads.normal * (g.x * r.radius)) @ (g.dx * r.radius)          # int F_z r dr, (B, n_psi)
    cos_psi, sin_psi = harmonic_trig(psi, 1)
    first = np.empty(moment_arm.shape[:-1] + (2,))
    first[..., 0], first[..., 1] = mean_last(moment_arm * cos_psi), mean_last(moment_arm * sin_psi)
    first = r.blades * first
    vt_col = vt if np.ndim(vt) == 0 else vt[:, None]
    first = first / (density * r.disk_area * vt_col * vt_col * r.radius)
    out = {"flap": flap, "ct": ct, "lam0": lam0, "lam": lam, "mu": mu, "mu_z": mu_z, "force": force,
           "moment": hub_moment, "power": torque * om, "thrust": thrust, "torque": torque,
           "rotor_speed": np.broadcast_to(np.asarray(om, float), lam0.shape),
           "mu_x": mu_x, "mu_y": mu_y, "inflow_harmonics": np.stack([l1c, l1s], -1), "first_moments": first,
           "alpha": loads.alpha, "u_t": np.broadcast_to(loads.u_t, loads.alpha.shape)}  # (B, psi, x), for limit checks
    if accel is not None:
        out["flap_accel"] = accel
    return out


def single_rotor_masts_alike(masts) -> bool:
    """Two or more masts of one rotor each, all of one geometry and rotor-speed schedule (at most the sense
    differs): one batch serves all."""
    return (len(masts) > 1 and all(len(m.rotors) == 1 for m in masts)
            and all(_same_geometry(masts[0].rotors[0], m.rotors[0]) for m in masts[1:]))


def alike_masts_loads(masts, mast_angle: float, v_body: np.ndarray, controls: list, states: list, cg,
                      density: float, speed_of_sound: float, options: RotorModelOptions,
                      body_rates: np.ndarray | None = None, body_accelerations: np.ndarray | None = None,
                      flap_rates: list | None = None, inflow_harmonics: list | None = None) -> list:
    """:func:`mast_loads` of each of several masts that :func:`single_rotor_masts_alike` accepts, in one rotor batch.

    The masts' rows are stacked into one :func:`rotor_batch` call, the sense of
    rotation per row (as for a coaxial pair of one geometry): a row's result
    does not depend on the other rows, so each mast's loads are those of its
    own call to round-off, at the per-call cost of one rotor (e.g. the two
    wingtip proprotors of a tiltrotor). ``controls``, ``states``, ``flap_rates``,
    ``inflow_harmonics``: per mast, each a list of its one rotor's array.

    Returns
    -------
    list of tuple
        Per mast, :func:`mast_loads`'s (force, moment, residuals, results).
    """
    b = v_body.shape[0]
    ins = [_hub_inputs(m, mast_angle, v_body, cg, body_rates, body_accelerations) for m in masts]
    cat = lambda parts: np.concatenate([p[0] for p in parts])  # noqa: E731
    wind, ctrl, st = np.concatenate([w[0] for _, w, _ in ins]), cat(controls), cat(states)
    signs = np.repeat([float(m.rotors[0].rotor.direction) for m in masts], b)
    mr = masts[0].rotors[0]
    om = mr.rotor_speed_at(mast_angle)          # the same schedule on every mast (single_rotor_masts_alike)
    if np.ndim(om) > 0:
        om = np.concatenate([np.broadcast_to(om, (b,))] * len(masts))
    if ins[0][2] is NO_MOTION and flap_rates is None and inflow_harmonics is None:
        both = _rotor_batch_distinct(mr, wind, ctrl, st, density, speed_of_sound, options, signs, rotor_speed=om)
    else:
        hub = NO_MOTION
        if ins[0][2] is not NO_MOTION:
            hubs = [h for _, _, h in ins]
            hub = HubMotion(*(tuple(np.concatenate([np.broadcast_to(getattr(h, name)[j], (b,)) for h in hubs])
                                    for j in range(2)) for name in ("rate", "acceleration")),
                            axial_rate=np.concatenate([np.broadcast_to(h.axial_rate, (b,)) for h in hubs]))
        both = rotor_batch(mr, wind, ctrl, st, density, speed_of_sound, options, direction=signs, hub_motion=hub,
                           flap_rates=None if flap_rates is None else cat(flap_rates),
                           inflow_harmonics=None if inflow_harmonics is None else cat(inflow_harmonics),
                           rotor_speed=om)
    return [_mast_sums(m, mast_angle, t, cg, v_body, [{k: v[i * b:(i + 1) * b] for k, v in both.items()}])
            for i, (m, (t, _, _)) in enumerate(zip(masts, ins))]


def inflow_harmonics_static(options: RotorModelOptions, mu_x, mu_y, lambda_0, mu_z):
    """(lambda_1c, lambda_1s) of the static linear distribution of ``options.inflow``, own azimuth [-].

    lambda_0 [1 + k_x x cos(psi - psi_w) + k_y x sin(psi - psi_w)] with psi_w =
    atan2(mu_y, mu_x) the direction the free stream leaves the disc towards
    equals lambda_0 + x (lambda_1c cos psi + lambda_1s sin psi) with
    lambda_1c = lambda_0 (k_x cos psi_w - k_y sin psi_w),
    lambda_1s = lambda_0 (k_x sin psi_w + k_y cos psi_w);
    k_x, k_y of Drees, static Pitt-Peters K tan(chi/2) (K =
    ``options.pitt_peters_constant``) or uniform (0).
    """
    mu_x, mu_y = np.asarray(mu_x, float), np.asarray(mu_y, float)
    lam0 = np.asarray(lambda_0, float)
    mu, lam = np.hypot(mu_x, mu_y), np.asarray(mu_z, float) + lam0
    if options.inflow == "drees":
        kx, ky = drees_factors(mu, lam)
    elif options.inflow == "pitt-peters":
        kx = options.pitt_peters_constant * skew_tangent(mu, lam)
        ky = np.zeros_like(kx)
    else:
        kx, ky = np.zeros_like(lam), np.zeros_like(lam)
    psi_w = np.arctan2(mu_y, mu_x)
    c, s = np.cos(psi_w), np.sin(psi_w)
    return lam0 * (kx * c - ky * s), lam0 * (kx * s + ky * c)


def lower_inflow_residual(ct_lower, lambda_iu, lambda_0l, mu, mu_z, wake_contraction: float = 2.0):
    """Seed eq. (31) (rebuilt, docs/seeds/coaxial-tiltrotor.md §2.3) as an implicit equation for lambda_0l = lambda_iu + lambda_il.

    [(C_Tl + f lambda_iu^2)^2 / (2 m) - f^2 lambda_iu^3 / 2] / C_Tl - lambda_0l, with
    m = sqrt((lambda_l + (f-1) lambda_iu)^2 + mu^2)/f + (1 - 1/f) sqrt((lambda_l - lambda_iu)^2 + mu^2),
    lambda_l = mu_z + lambda_0l: the same balance that
    :func:`tiltrotor.rotor.momentum.lower_rotor_induced` solves by bisection
    (a test checks the two agree), here left to the trim's Newton iteration.
    """
    f = wake_contraction
    lam = mu_z + lambda_0l
    m = (np.sqrt((lam + (f - 1.0) * lambda_iu) ** 2 + mu * mu) / f
         + (1.0 - 1.0 / f) * np.sqrt((lam - lambda_iu) ** 2 + mu * mu))
    ct = np.maximum(ct_lower, 1e-6)
    rhs = (ct + f * lambda_iu**2) ** 2 / (2.0 * np.maximum(m, 1e-12)) - 0.5 * f * f * lambda_iu**3
    return rhs / ct - lambda_0l


def _same_geometry(a: MountedRotor, b: MountedRotor) -> bool:
    """Rotors that differ at most in name and sense of rotation (one batch serves both)."""
    import dataclasses

    ra = dataclasses.replace(a.rotor, name=b.rotor.name, direction=b.rotor.direction)
    try:
        same = bool(ra == b.rotor and a.flap == b.flap)
    except ValueError:          # airfoil tables holding arrays: compare the objects themselves
        same = a.rotor.airfoil is b.rotor.airfoil and a.flap == b.flap and bool(
            dataclasses.replace(ra, airfoil=b.rotor.airfoil) == b.rotor)
    return same and a.airplane_speed == b.airplane_speed and np.array_equal(a.grid.x, b.grid.x) \
        and np.array_equal(a.grid.psi, b.grid.psi)


DISTINCT_ROWS_FROM = 64
"""Batches of at least this many steady rotor rows are evaluated once per distinct row (:func:`_rotor_batch_distinct`)."""


def _rotor_batch_distinct(mr: MountedRotor, wind, controls, states, density, speed_of_sound, options, direction,
                          rotor_speed=None):
    """:func:`rotor_batch` of a steady batch (no hub motion), each distinct input row evaluated once.

    The forward-difference Jacobian of a trim repeats rows: a column that
    perturbs one coaxial rotor's collective or states leaves the other
    rotor's wind, controls and states, hence its loads, as in the base row.
    A row's result does not depend on the other rows of the batch, so
    evaluating the distinct rows and copying gives the same numbers.
    """
    b = wind.shape[0]
    per_row = np.ndim(rotor_speed) > 0
    if b >= DISTINCT_ROWS_FROM:
        cols = [wind, controls, states, np.broadcast_to(direction, (b,))]
        key = np.column_stack(cols + [np.asarray(rotor_speed, float)] if per_row else cols)
        _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
        if first.size < 0.9 * b:
            inverse = inverse.reshape(-1)
            part = rotor_batch(mr, wind[first], controls[first], states[first], density, speed_of_sound, options,
                               direction=np.asarray(direction)[first] if np.ndim(direction) else direction,
                               rotor_speed=np.asarray(rotor_speed)[first] if per_row else rotor_speed)
            return {k: v[inverse] for k, v in part.items()}
    return rotor_batch(mr, wind, controls, states, density, speed_of_sound, options, direction=direction,
                       rotor_speed=rotor_speed)


def mast_loads(mast: Mast, mast_angle: float, v_body: np.ndarray, controls: list[np.ndarray], states: list[np.ndarray],
               cg: np.ndarray, density: float, speed_of_sound: float, options: RotorModelOptions,
               body_rates: np.ndarray | None = None, body_accelerations: np.ndarray | None = None,
               flap_rates: list | None = None, inflow_harmonics: list | None = None):
    """Body-axes force and moment about the c.g. of the rotors of a mast, and their state residuals.

    Forces F_B = T_NR->B F_NR, moments M_B = T_NR->B M_NR + r x F_B (seed eqs. 105-108).
    A rotor with a speed schedule (:attr:`MountedRotor.airplane_speed`) turns at Omega of the mast
    angle of each row (:meth:`MountedRotor.rotor_speed_at`, passed to :func:`rotor_batch`).

    Parameters
    ----------
    mast_angle : float or ndarray (B,)
        beta_M [rad], one for the batch or one per row (then ``cg`` may be (B, 3)).
    v_body : ndarray (B, 3)
        Air velocity relative to the aircraft at the c.g., body axes [m/s].
    controls, states : list of ndarray (B, 3), (B, 2 + 2H)
        Per rotor of the mast.
    cg : ndarray (3,) or (B, 3)
        c.g. from the reference point [m].
    body_rates, body_accelerations : ndarray (B, 3), optional
        Body angular velocity (p, q, r) [rad/s] and its derivative [rad/s^2],
        body axes; default zero (steady trim). Resolved in each hub frame,
        omega_NR = T_NR->B^T omega_B, for the flap equation (the mast fixed to
        the body), its z component along the shaft as the hub's axial rate
        (:class:`~tiltrotor.rotor.flap_equation.HubMotion`; it adds to the
        blades' speed relative to the air, mirrored for a clockwise rotor by
        :func:`rotor_batch`: the torque-speed yaw damping of a coaxial pair in
        hover, the roll damping of a proprotor in airplane mode), and the air
        at each hub is v_body - omega_B x (r_hub - r_cg).
    flap_rates : list of ndarray (B, 1 + 2H), optional
        Per rotor, d/d psi of its flap harmonics (:func:`rotor_batch`); the
        results then carry ``flap_accel``.
    inflow_harmonics : list of ndarray (B, 2), optional
        Per rotor, its first-harmonic inflow (lambda_1c, lambda_1s) (:func:`rotor_batch`).

    Returns
    -------
    force, moment : ndarray (B, 3)
    residuals : ndarray (B, n_rotors (2 + 2H))
        Flap residuals and the inflow equation of each rotor.
    results : list of dict
        :func:`rotor_batch` output per rotor.
    """
    t, winds, hub = _hub_inputs(mast, mast_angle, v_body, cg, body_rates, body_accelerations)
    speeds = [mr.rotor_speed_at(mast_angle) for mr in mast.rotors]     # None: the rotor's own speed
    if mast.same_geometry:
        b = v_body.shape[0]
        om = speeds[0]
        if np.ndim(om) > 0:
            om = np.concatenate([np.broadcast_to(om, (b,))] * 2)
        signs = np.repeat([float(m.rotor.direction) for m in mast.rotors], b)
        if hub is not NO_MOTION:
            hub = HubMotion(*(tuple(np.concatenate([c, c]) for c in pair) for pair in (hub.rate, hub.acceleration)),
                            axial_rate=np.concatenate([hub.axial_rate, hub.axial_rate]))
        if hub is NO_MOTION and flap_rates is None and inflow_harmonics is None:
            both = _rotor_batch_distinct(mast.rotors[0], np.concatenate(winds), np.concatenate(controls),
                                         np.concatenate(states), density, speed_of_sound, options, signs,
                                         rotor_speed=om)
        else:
            both = rotor_batch(mast.rotors[0], np.concatenate(winds), np.concatenate(controls),
                               np.concatenate(states), density, speed_of_sound, options, direction=signs,
                               hub_motion=hub, flap_rates=None if flap_rates is None else np.concatenate(flap_rates),
                               inflow_harmonics=None if inflow_harmonics is None else np.concatenate(inflow_harmonics),
                               rotor_speed=om)
        batches = [{k: v[:b] for k, v in both.items()}, {k: v[b:] for k, v in both.items()}]
    else:
        batches = [rotor_batch(mr, winds[i], controls[i], states[i], density, speed_of_sound, options,
                               hub_motion=hub, flap_rates=None if flap_rates is None else flap_rates[i],
                               inflow_harmonics=None if inflow_harmonics is None else inflow_harmonics[i],
                               rotor_speed=speeds[i])
                   for i, mr in enumerate(mast.rotors)]
    return _mast_sums(mast, mast_angle, t, cg, v_body, batches)


def _hub_inputs(mast: Mast, mast_angle, v_body: np.ndarray, cg, body_rates, body_accelerations):
    """(T_NR->B, the air velocity at each hub in its hub frame (B, 3) per rotor, the hub motion) of a mast."""
    t = mast.frame(mast_angle)                 # (3, 3), or (B, 3, 3) for a mast angle per row
    to_hub = (lambda v: v @ t) if t.ndim == 2 else (lambda v: (v[:, None, :] @ t)[:, 0])   # same bits
    if body_rates is None and body_accelerations is None:
        return t, [to_hub(v_body)] * len(mast.rotors), NO_MOTION             # rows: T^T v
    rates = np.zeros_like(v_body) if body_rates is None else np.asarray(body_rates, float)
    accel = np.zeros_like(v_body) if body_accelerations is None else np.asarray(body_accelerations, float)
    winds = [to_hub(v_body - cross(rates, mast.hub_position(i, mast_angle) - cg)) for i in range(len(mast.rotors))]
    w_hub, a_hub = to_hub(rates), to_hub(accel)
    return t, winds, HubMotion((w_hub[:, 0], w_hub[:, 1]), (a_hub[:, 0], a_hub[:, 1]), axial_rate=w_hub[:, 2])


def _mast_sums(mast: Mast, mast_angle, t: np.ndarray, cg, v_body: np.ndarray, batches: list):
    """(force, moment, residuals, results) of a mast from its rotors' :func:`rotor_batch` results (:func:`mast_loads`)."""
    force = np.zeros_like(v_body)
    moment = np.zeros_like(v_body)
    res, out = [], []
    for i, rb in enumerate(batches):
        f_b, m_b = (rb["force"] @ t.T, rb["moment"] @ t.T) if t.ndim == 2 else \
            ((t @ rb["force"][..., None])[..., 0], (t @ rb["moment"][..., None])[..., 0])
        arm = mast.hub_position(i, mast_angle) - cg
        force += f_b
        moment += m_b + cross(arm, f_b)
        out.append(rb)
    for i, rb in enumerate(out):
        if i == 0:
            induced = rb["ct"] / (2.0 * np.maximum(np.hypot(rb["mu"], rb["lam"]), 1e-9))
            eq = (rb["lam0"] - induced) * 10.0
        else:
            eq = lower_inflow_residual(rb["ct"], out[0]["lam0"], rb["lam0"], rb["mu"], rb["mu_z"],
                                       mast.wake_contraction) * 10.0
        res.append(np.concatenate([rb["flap"], eq[:, None]], axis=-1))
    return force, moment, np.concatenate(res, axis=-1), out
