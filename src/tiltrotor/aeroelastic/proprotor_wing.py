"""Linear proprotor-pylon-wing model in multiblade coordinates (NASA TM 88315).

Frame (TM 88315 section 1.2, docs/whirl-flutter.md): X up, Y outboard along the
wing elastic axis, Z forward; the free stream is -V e_Z. The rotor spins at
Omega about +Z (clockwise seen from behind, TM 88315). Blade n sits at azimuth
psi_n = Omega t + 2 pi n / N measured from +X toward +Y, with the rotating unit
vectors e_r = (cos psi, sin psi, 0), e_t = (-sin psi, cos psi, 0), e_z = (0, 0, 1).
Lag v is along e_t (direction of rotation), flap w along e_z (forward, thrust).

Coordinates x = (support coordinates s, blade coordinates): the support is the
wing (its natural modes with the pylon and the rigid rotor as tip bodies) or a
pylon on pitch and yaw springs; each blade mode i has the multiblade
coordinates (collective, cos, sin): q_ni = q_i0 + q_ic cos psi_n + q_is sin psi_n.

Kinetic energy of the blades (to second order, docs/whirl-flutter.md section 3):
the position of a blade point is R = d + Rot(Theta)(h e_z + r e_r + v e_t + w e_z)
with the tip translation d and rotation Theta linear in s. With R1, R2 its
first- and second-order parts, T2 = 1/2 m |R1_dot|^2 + m Omega^2 r e_r . R2 (a
total time derivative dropped; tools/derive_whirl_coupling.py derives the same
matrices symbolically). Summing over N >= 3 blades of quadratic forms whose
harmonics are at most 2 per rev equals N times the azimuthal mean, so the
matrices are constant; the mean is taken exactly on ``n_azimuth`` points.

Air loads: blade quasi-steady strip theory (:mod:`tiltrotor.aero.section`, the
rotor's airfoil: linear polar with Prandtl-Glauert or a C81 table) at the trimmed
collective (exact inflow angle; :mod:`tiltrotor.aeroelastic.trim`), linearised
with the section module's exact derivatives in the in-plane and axial relative
velocities and the pitch; wing quasi-steady strip theory with the angle of
attack at the three-quarter chord plus the non-circulatory (apparent-mass and pitch-rate)
loads of thin-aerofoil theory (:mod:`tiltrotor.aero.wing_strips`). The virtual work includes the rotation of
the steady blade loads with the pylon (follower terms).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from tiltrotor.aero.section import section_forces
from tiltrotor.aero.wing_strips import WingSection
from tiltrotor.aeroelastic.trim import axial_trim_collective
from tiltrotor.errors import InputError
from tiltrotor.numerics import solve_stacked

#: Section points per block of speeds in the blade-load evaluation (temporaries of about 64 kB).
_BLOCK_POINTS = 8192

__all__ = ["BladeSet", "Support", "WingAeroStrips", "WhirlFlutterModel", "feedback_matrices", "GAIN_NAMES",
           "READINGS", "READING_TERMS"]

GAIN_NAMES = ("usd", "usdd", "wsd", "wsdd", "psd", "psdd", "ucd", "ucdd", "wcd", "wcdd", "pcd", "pcdd")

#: Terms of the blade air loads that a reading of the equations may drop (docs/whirl-flutter.md,
#: "The paper's reading"): 'V upsilon_p' and 'V upsilon_y', the free stream entering the disc tilted by
#: pylon pitch (Theta_Y) and yaw (Theta_X), i.e. the two components of V Theta.e_r in dU_T (TM 88315
#: eqs. 73, 162); 'h F_X', the moment about the pivot of the perturbed in-plane hub force through the
#: mast height h (the work of the blades' in-plane loads on the hub displacement Theta x h e_z);
#: 'h velocity', the hub velocity Theta_dot x h e_z in the blades' in-plane air speed.
READING_TERMS = ("V upsilon_p", "V upsilon_y", "h F_X", "h velocity")

#: The named readings of the whirl-flutter equations: the terms each one drops. 'full' is the
#: rebuilt physics; 'tm88315' is the reading whose results reproduce the surviving numbers of
#: TM 88315 best (docs/whirl-flutter.md, table of candidate readings; tools/tm88315_readings.py).
READINGS = {"full": (), "tm88315": ("V upsilon_p",)}


def _skew(v):
    """Cross-product matrices of vectors v (..., 3) -> (..., 3, 3)."""
    v = np.asarray(v, float)
    z = np.zeros(v.shape[:-1])
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([np.stack([z, -w, y], -1), np.stack([w, z, -x], -1), np.stack([-y, x, z], -1)], -2)


@dataclass(frozen=True, eq=False)
class BladeSet:
    """The N blades of the rotor, sampled at radial quadrature points.

    Attributes
    ----------
    blades : int
        N (>= 3 for the multiblade model).
    radius, rotor_speed : float
        R [m], Omega [rad/s].
    r, weight : ndarray, shape (ng,)
        Radial quadrature points [m] and weights [m] over the blade mass span.
    mass : ndarray, shape (ng,)
        Mass per length [kg/m].
    chord, twist : ndarray, shape (ng,)
        Chord [m] and twist [rad] (pitch = collective + twist).
    lifting : ndarray of bool, shape (ng,)
        Points on the airfoil (r >= root cutout).
    airfoil : object
        The rotor's section airfoil (``lift_drag`` and ``lift_drag_derivatives``:
        :class:`~tiltrotor.aero.polar.LinearPolar` or
        :class:`~tiltrotor.aero.c81.C81Table`).
    flap, lag : ndarray, shape (ng, nb)
        Mass-normalised mode shapes W_i(r), V_i(r) [m per unit q].
    frequencies : ndarray, shape (nb,)
        Rotating natural frequencies [rad/s].
    modal_stiffness : ndarray, shape (nb, nb)
        Elastic plus centrifugal-tension stiffness of one blade in its modes
        (omega_i^2 plus Omega^2 int m V_i V_j: the centrifugal softening comes
        from the kinetic energy here).
    labels : tuple of str
    structural_damping : float
        g of every blade mode.
    """

    blades: int
    radius: float
    rotor_speed: float
    r: np.ndarray
    weight: np.ndarray
    mass: np.ndarray
    chord: np.ndarray
    twist: np.ndarray
    lifting: np.ndarray
    airfoil: object
    flap: np.ndarray
    lag: np.ndarray
    frequencies: np.ndarray
    modal_stiffness: np.ndarray
    labels: tuple
    structural_damping: float = 0.0

    @property
    def n_modes(self) -> int:
        return self.frequencies.size

    @property
    def mass_total(self) -> float:
        """Mass of one blade [kg]."""
        return float(np.sum(self.weight * self.mass))

    @property
    def polar_inertia(self) -> float:
        """Moment of inertia of one blade about the shaft [kg m^2]."""
        return float(np.sum(self.weight * self.mass * self.r**2))


@dataclass(frozen=True, eq=False)
class WingAeroStrips:
    """Wing strips on the support modes; the section loads are :class:`tiltrotor.aero.wing_strips.WingSection`'s.

    Attributes
    ----------
    y, weight : ndarray, shape (nq,)
        Spanwise points [m] and weights [m].
    beam, chord, torsion : ndarray, shape (nq, ns)
        Support-coordinate shapes u [m], w [m], p [rad] at the points (frame of the
        module docstring: u up, w forward, p nose up about the outboard elastic axis).
    section : WingSection
        Chord, elastic axis, polar, steady angle of attack, apparent mass on/off.
    """

    y: np.ndarray
    weight: np.ndarray
    beam: np.ndarray
    chord: np.ndarray
    torsion: np.ndarray
    section: WingSection

    chord_length = property(lambda self: self.section.chord, doc="c [m]")
    elastic_axis = property(lambda self: self.section.elastic_axis, doc="x_ea / c [-]")
    lift_slope = property(lambda self: self.section.lift_slope, doc="c_la [1/rad]")
    angle_of_attack = property(lambda self: self.section.angle_of_attack, doc="theta_w [rad]")

    def point_matrices(self, density: float):
        """Per-length force (f_X, f_Z, m_EA) = V C (u_dot, w_dot, p_dot) + V^2 K (u, w, p).

        Quasi-steady circulatory strip theory, angle of attack at the 3/4 chord (TM 88315
        eqs. 137-138), lift tilted with the relative wind, dynamic-pressure perturbation
        by the forward velocity w_dot, plus the non-circulatory pitch-rate terms
        (Theodorsen 1935); returns C, K (3, 3). The apparent mass is in :meth:`generalised`.
        """
        _, C, K = self.section.load_matrices(density)
        return C, K

    def shapes(self) -> np.ndarray:
        """(nq, 3, ns): (u, w, p) of every support coordinate at the strip points."""
        return np.stack([self.beam, self.chord, self.torsion], 1)

    def _project(self, point):
        phi = self.shapes()
        return np.einsum("q,qai,ab,qbj->ij", self.weight, phi, point, phi)

    def generalised(self, density: float, speeds):
        """Generalised aerodynamic matrices on the support coordinates, equation side.

        ``M_a q'' + C_a q' + K_a q`` on the left of the equations of motion (the loads with
        the opposite sign).

        Returns
        -------
        M_a : ndarray (ns, ns)
            Apparent mass [kg, ...] (speed independent).
        C_a, K_a : ndarray (nV, ns, ns)
            Damping and stiffness at the airspeeds V [m/s].
        """
        V = np.atleast_1d(np.asarray(speeds, float))
        ma, cp, kp = self.section.load_matrices(density)
        return (self._project(ma), -V[:, None, None] * self._project(cp),
                -(V**2)[:, None, None] * self._project(kp))


@dataclass(frozen=True, eq=False)
class Support:
    """What carries the rotor: wing modes with tip bodies, or a pylon on springs.

    Attributes
    ----------
    names : tuple of str
        Coordinate names.
    mass, stiffness, damping : ndarray, shape (ns, ns)
        Support matrices *without* the rotor blades (their inertia is added
        from the blade kinetic energy).
    translation, rotation : ndarray, shape (3, ns)
        Tip (pivot) translation [m] and small rotation about X, Y, Z [rad] per
        unit coordinate.
    tip_motion : ndarray, shape (3, ns)
        Wingtip beam u [m], chord w [m], torsion p [rad] (the feedback sensors).
    mast_height : float
        Hub forward of the tip point [m].
    wing_aero : WingAeroStrips or None
    frequencies : ndarray
        Natural frequencies of the support modes (with the rigid rotor) [rad/s].
    labels : tuple of str
    """

    names: tuple
    mass: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    translation: np.ndarray
    rotation: np.ndarray
    tip_motion: np.ndarray
    mast_height: float
    wing_aero: WingAeroStrips | None = None
    frequencies: np.ndarray = field(default_factory=lambda: np.zeros(0))
    labels: tuple = ()


def feedback_matrices(gains: dict | None):
    """Gain matrices (2, 3): rows (sine, cosine) cyclic, columns (beam u, chord w, torsion p).

    Returns
    -------
    rate, acceleration : ndarray, shape (2, 3)
        [rad per m/s or rad/s], [rad per m/s^2 or rad/s^2] (TM 88315 eqs. 116-117).
    """
    gains = dict(gains or {})
    unknown = sorted(set(gains) - set(GAIN_NAMES))
    if unknown:
        raise InputError(f"unknown feedback gain(s) {', '.join(unknown)}; names: {', '.join(GAIN_NAMES)}")
    g = lambda k: float(gains.get(k, 0.0))
    rate = np.array([[g("usd"), g("wsd"), g("psd")], [g("ucd"), g("wcd"), g("pcd")]])
    acc = np.array([[g("usdd"), g("wsdd"), g("psdd")], [g("ucdd"), g("wcdd"), g("pcdd")]])
    return rate, acc


class WhirlFlutterModel:
    """Coupled proprotor-pylon-wing linear model (see the module docstring).

    Parameters
    ----------
    support : Support
    blades : BladeSet or None
        None for a wing without a rotor.
    density, speed_of_sound : float
        [kg/m^3], [m/s].
    thrust : callable
        ``thrust(speeds) -> trim thrust [N]`` (vectorised).
    aerodynamics : str
        Wing aerodynamics, 'quasi-steady' or 'theodorsen' (hook for
        :mod:`tiltrotor.aeroelastic.unsteady`).
    blade_linearisation : str
        'full' (speed, angle and direction perturbations) or 'angle' (angle of
        attack only with dynamic pressure and inflow angle frozen, as TM 88315).
    rotor_inertia_in_support : ndarray (ns, ns) or None
        The rigid-rotor inertia already contained in ``support.mass`` (wing modes
        computed with the rotor as a tip body); it is removed so that the blade
        kinetic energy supplies it.
    n_azimuth : int
        Azimuth points of the exact blade average (>= 5).
    assumptions : dict
    reading : str
        Reading of the equations (:data:`READINGS`): 'full' (default, the rebuilt physics) or
        'tm88315' (the terms TM 88315's results imply it dropped, docs/whirl-flutter.md).
    dropped_terms : sequence of str or None
        For studies of the readings only: drop these :data:`READING_TERMS` instead of the
        named reading's (the attribute :attr:`reading` then reads 'custom').
    """

    def __init__(self, support: Support, blades: BladeSet | None, density: float, speed_of_sound: float,
                 thrust, aerodynamics: str = "quasi-steady", blade_linearisation: str = "full",
                 rotor_inertia_in_support=None, n_azimuth: int = 8, assumptions: dict | None = None,
                 wing_modes=None, blade_modes=None, reading: str = "full", dropped_terms=None):
        if aerodynamics not in ("quasi-steady", "theodorsen"):
            raise InputError(f"aerodynamics must be 'quasi-steady' or 'theodorsen', not {aerodynamics!r}")
        if blade_linearisation not in ("full", "angle"):
            raise InputError("blade_linearisation must be 'full' or 'angle'")
        if blades is not None and blades.blades < 3:
            raise InputError("the multiblade whirl-flutter model needs N >= 3 blades")
        if reading not in READINGS:
            raise InputError(f"reading must be one of {', '.join(repr(k) for k in READINGS)}, not {reading!r}")
        if dropped_terms is None:
            dropped_terms = READINGS[reading]
        else:
            unknown = sorted(set(dropped_terms) - set(READING_TERMS))
            if unknown:
                raise InputError(f"unknown dropped term(s) {', '.join(unknown)}; terms: {', '.join(READING_TERMS)}")
            reading = next((k for k, v in READINGS.items() if set(v) == set(dropped_terms)), "custom")
        self.reading, self.dropped_terms = reading, tuple(t for t in READING_TERMS if t in dropped_terms)
        self.support, self.blades = support, blades
        self.density, self.speed_of_sound = float(density), float(speed_of_sound)
        self._thrust, self.aerodynamics, self.blade_linearisation = thrust, aerodynamics, blade_linearisation
        self.assumptions = dict(assumptions or {})
        self._wing_modes, self._blade_modes = wing_modes, blade_modes
        ns = len(support.names)
        nb = 0 if blades is None else blades.n_modes
        self.n = ns + 3 * nb
        names = list(support.names)
        if blades is not None:
            for lab in blades.labels:
                names += [f"blade {lab} {k}" for k in ("collective", "cos", "sin")]
        self.coordinate_names = tuple(names)
        self._psi = 2.0 * np.pi * np.arange(n_azimuth) / n_azimuth
        self._build_structure(rotor_inertia_in_support)

    # ------------------------------------------------------------------ kinematics
    def _harmonics(self, psi):
        """Rows H (K, nb, n) mapping x to the blade-mode coordinates q_n at psi, and dH/dpsi."""
        ns, nb = len(self.support.names), self.blades.n_modes
        K = psi.size
        H = np.zeros((K, nb, self.n))
        Hp = np.zeros_like(H)
        for i in range(nb):
            c0 = ns + 3 * i
            H[:, i, c0] = 1.0
            H[:, i, c0 + 1], H[:, i, c0 + 2] = np.cos(psi), np.sin(psi)
            Hp[:, i, c0 + 1], Hp[:, i, c0 + 2] = -np.sin(psi), np.cos(psi)
        return H, Hp

    def _kinematics(self, psi):
        """Position map P, its azimuth derivative, unit vectors and deflection rows at (psi, r)."""
        b, s = self.blades, self.support
        ns = len(s.names)
        K, ng = psi.size, b.r.size
        D = np.zeros((3, self.n))
        Th = np.zeros((3, self.n))
        D[:, :ns], Th[:, :ns] = s.translation, s.rotation
        cp, sp = np.cos(psi), np.sin(psi)
        zero, one = np.zeros(K), np.ones(K)
        er = np.stack([cp, sp, zero], -1)[:, None, :]            # (K, 1, 3)
        et = np.stack([-sp, cp, zero], -1)[:, None, :]
        ez = np.stack([zero, zero, one], -1)[:, None, :]
        H, Hp = self._harmonics(psi)
        vrow = np.einsum("gi,kin->kgn", b.lag, H)                  # (K, ng, n)
        wrow = np.einsum("gi,kin->kgn", b.flap, H)
        vrow_p = np.einsum("gi,kin->kgn", b.lag, Hp)
        wrow_p = np.einsum("gi,kin->kgn", b.flap, Hp)
        rho0 = s.mast_height * ez + b.r[None, :, None] * er       # (K, ng, 3)
        shape = (K, ng, 3, self.n)
        P = (np.broadcast_to(D, shape) - np.einsum("kgab,bn->kgan", _skew(rho0), Th)
             + et[..., None] * vrow[:, :, None, :] + ez[..., None] * wrow[:, :, None, :])
        Pp = (-np.einsum("kgab,bn->kgan", _skew(b.r[None, :, None] * et), Th)
              - er[..., None] * vrow[:, :, None, :] + et[..., None] * vrow_p[:, :, None, :]
              + ez[..., None] * wrow_p[:, :, None, :])
        er, et, ez = (np.broadcast_to(e, (K, ng, 3)) for e in (er, et, ez))
        return dict(P=P, Pp=Pp, er=er, et=et, ez=ez, rho0=rho0, vrow=vrow, wrow=wrow, Th=Th, H=H, Hp=Hp)

    def _second_order_form(self, kin, force):
        """Z (K, ng, n, n) with force . R2 = x^T Z x for a force (K, ng, 3) at each blade point."""
        Th, rho0 = kin["Th"], kin["rho0"]
        fr = np.einsum("kga,kgb->kgab", force, rho0)
        dot = np.einsum("kga,kga->kg", force, rho0)
        inner = 0.5 * (fr + np.swapaxes(fr, -1, -2)) - dot[..., None, None] * np.eye(3)
        Z = 0.5 * np.einsum("an,kgab,bm->kgnm", Th, inner, Th)
        defl = kin["et"][..., None] * kin["vrow"][:, :, None, :] + kin["ez"][..., None] * kin["wrow"][:, :, None, :]
        Z = Z - np.einsum("an,kgab,kgbm->kgnm", Th, _skew(force), defl)
        return Z

    def _blade_sum(self, per_point, radial_weight):
        """N x azimuth mean x radial sum of per-point matrices (K, ng, ...)."""
        return self.blades.blades * np.einsum("kg...,g->...", per_point, radial_weight) / self._psi.size

    # ------------------------------------------------------------------ structure
    def _build_structure(self, rotor_inertia_in_support):
        s, n, ns = self.support, self.n, len(self.support.names)
        M, G, K, C = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        M[:ns, :ns] += s.mass
        K[:ns, :ns] += s.stiffness
        C[:ns, :ns] += s.damping
        if rotor_inertia_in_support is not None:
            M[:ns, :ns] -= rotor_inertia_in_support
        if self.blades is not None:
            b, om = self.blades, self.blades.rotor_speed
            kin = self._kinematics(self._psi)
            self._kin = kin
            wm = b.weight * b.mass
            P, B = kin["P"], om * kin["Pp"]
            M += self._blade_sum(np.einsum("kgan,kgam->kgnm", P, P), wm)
            g1 = self._blade_sum(np.einsum("kgan,kgam->kgnm", P, B), wm)
            centrifugal = om**2 * b.r[None, :, None] * kin["er"]
            Zc = self._second_order_form(kin, centrifugal)
            kt = self._blade_sum(np.einsum("kgan,kgam->kgnm", B, B) + (Zc + np.swapaxes(Zc, -1, -2)), wm)
            G += g1 - g1.T
            K -= kt
            H, Hp = kin["H"], kin["Hp"]
            nbl = b.blades / self._psi.size
            K += nbl * np.einsum("kin,ij,kjm->nm", H, b.modal_stiffness, H)
            cg = b.structural_damping * np.diag(b.frequencies)
            C += nbl * np.einsum("kin,ij,kjm->nm", H, cg, H)
            K += nbl * np.einsum("kin,ij,kjm->nm", H, cg, om * Hp)
        self.mass_matrix = 0.5 * (M + M.T)
        self.gyroscopic_matrix = G
        self.structural_damping_matrix = C
        self.structural_stiffness_matrix = K
        self._blade_aero_cache = None

    # ------------------------------------------------------------------ trim
    def trim_thrust(self, speeds) -> np.ndarray:
        """Trim thrust T(V) [N] (TM 88315: 7000 N at V/(Omega R) = 0.7, scaling with V^2)."""
        return np.asarray(self._thrust(np.atleast_1d(np.asarray(speeds, float))), float)

    def trim_collective(self, speeds, tol: float = 1e-9, iterations: int = 40, strict: bool = False) -> np.ndarray:
        """Collective (pitch at the axis, rad) giving the trim thrust, exact inflow angles, no induced velocity.

        Speeds where the Newton iteration on the thrust does not converge get NaN
        (their model matrices are then NaN, which sweeps record as failed points).

        Raises
        ------
        ConvergenceError
            With ``strict``, if any speed does not converge.
        """
        b = self.blades
        V = np.atleast_1d(np.asarray(speeds, float))
        lift = b.lifting
        thrust = self.trim_thrust(V)
        # one Newton solve per set of airspeeds: assemblies at the same speeds (state, control and
        # linear models of one sweep) reuse it; the key holds every input that can change
        key = (V.tobytes(), thrust.tobytes(), self.density, self.speed_of_sound, tol, iterations, strict)
        cache = self.__dict__.setdefault("_collective_cache", {})
        if key not in cache:
            if len(cache) >= 8:
                cache.clear()
            cache[key] = axial_trim_collective(V, thrust, r=b.r[lift], weight=b.weight[lift],
                                               chord=b.chord[lift], twist=b.twist[lift], blades=b.blades,
                                               rotor_speed=b.rotor_speed, airfoil=b.airfoil, density=self.density,
                                               speed_of_sound=self.speed_of_sound, radius=b.radius, tol=tol,
                                               iterations=iterations, strict=strict)
        return cache[key].copy()

    def _section_derivatives(self, V):
        """Steady loads (p_t, p_z) and their derivatives at trim, arrays (nV, ng).

        p_t = -F_ip along the direction of rotation e_t, p_z = F_n along the
        thrust e_z (:func:`tiltrotor.aero.section.section_forces`); derivatives
        with respect to U_T, U_P [N s/m^2] and theta [N/m/rad].
        """
        theta = self.trim_collective(V)[:, None] + self.blades.twist
        # blocks of speeds: the section module's temporaries stay small (cache, no fresh pages); elementwise,
        # so the same values as one call
        rows = max(1, _BLOCK_POINTS // theta.shape[1])
        parts = [self._section_derivatives_block(V[k:k + rows], theta[k:k + rows]) for k in range(0, V.size, rows)]
        if len(parts) == 1:
            return parts[0]
        return tuple([np.concatenate([q[i][j] for q in parts]) for j in range(2)] for i in range(4))

    def _section_derivatives_block(self, V, theta):
        """:meth:`_section_derivatives` at the speeds ``V`` with the section pitches ``theta`` (nV, ng)."""
        b = self.blades
        ut = np.broadcast_to(b.rotor_speed * b.r, theta.shape)
        up = np.broadcast_to(V[:, None], theta.shape)
        f = section_forces(ut, up, theta, b.chord, self.density, self.speed_of_sound, b.airfoil, derivatives=True)
        p0 = [-f.inplane, f.normal]
        d_ut, d_up, d_th = ([-f.d_inplane[k], f.d_normal[k]] for k in range(3))
        if self.blade_linearisation == "angle":
            phi = f.phi
            u = np.hypot(ut, up)
            qa = f.d_lift[2]                    # q c dcl/dalpha
            d_th = [-qa * np.sin(phi), qa * np.cos(phi)]
            d_ut = [d * np.sin(phi) / u for d in d_th]
            d_up = [-d * np.cos(phi) / u for d in d_th]
        return p0, d_ut, d_up, d_th

    def _blade_aero_parts(self):
        """Speed-independent per-point matrices of the blade air loads (cached)."""
        if self._blade_aero_cache is None:
            kin, b = self._kin, self.blades
            om = b.rotor_speed
            Et = np.einsum("kga,kgan->kgn", kin["et"], kin["P"])
            Ez = np.einsum("kga,kgan->kgn", kin["ez"], kin["P"])
            Etp = np.einsum("kga,kgan->kgn", kin["et"], om * kin["Pp"])
            Ezp = np.einsum("kga,kgan->kgn", kin["ez"], om * kin["Pp"])
            rot_er = np.einsum("kga,an->kgn", kin["er"], kin["Th"])       # Theta . e_r
            # dU_T = (Et_psi + V Theta.e_r) x + Et x_dot;  dU_P = (Ez_psi - Omega r Theta.e_r) x + Ez x_dot
            aT = Etp
            aP = Ezp - om * b.r[None, :, None] * rot_er
            # the reading's dropped terms (READING_TERMS); 'full' drops none and leaves these unchanged
            dropped = self.dropped_terms
            keep = np.array([0.0 if "V upsilon_y" in dropped else 1.0, 0.0 if "V upsilon_p" in dropped else 1.0, 1.0])
            bT = np.einsum("kga,a,an->kgn", kin["er"], keep, kin["Th"]) if len(dropped) else rot_er
            # in-plane part of the hub displacement Theta x (h e_z): e_t . (-[h e_z x] Theta)
            hub_t = -np.einsum("kga,ab,bn->kgn", kin["et"], _skew(np.array([0.0, 0.0, self.support.mast_height])),
                               kin["Th"])
            Et_work = Et - hub_t if "h F_X" in dropped else Et            # factor of the virtual work
            Et_speed = Et - hub_t if "h velocity" in dropped else Et      # factor of the air speed
            outer = lambda X, Y: np.einsum("kgn,kgm->kgnm", X, Y)
            parts = {}
            for fx, F in (("t", Et_work), ("z", Ez)):
                parts[f"C{fx}T"], parts[f"C{fx}P"] = outer(F, Et_speed), outer(F, Ez)
                parts[f"K{fx}T"], parts[f"K{fx}TV"], parts[f"K{fx}P"] = outer(F, aT), outer(F, bT), outer(F, aP)
            # follower terms of the steady loads: rotation of the force and force . R2
            for fx, e in (("t", kin["et"]), ("z", kin["ez"])):
                rotF = np.einsum("kgan,kgab,bm->kgnm", kin["P"], _skew(e), kin["Th"])
                Z = self._second_order_form(kin, e)
                parts[f"F{fx}"] = rotF - (Z + np.swapaxes(Z, -1, -2))
            psi = self._psi[:, None, None]
            parts["Dts"], parts["Dtc"] = np.sin(psi) * Et_work, np.cos(psi) * Et_work
            parts["Dzs"], parts["Dzc"] = np.sin(psi) * Ez, np.cos(psi) * Ez
            w = b.weight * b.lifting
            nk = b.blades / self._psi.size
            self._blade_aero_cache = {k: nk * np.einsum("kg...,g->g...", v, w) for k, v in parts.items()}
        return self._blade_aero_cache

    def _blade_aero(self, V):
        """Aerodynamic damping, stiffness (nV, n, n) and control (nV, n, 2) of the blades.

        Assembled in blocks of speeds (:meth:`_blade_aero_block`): every row of the result depends
        on its own speed only, and the blocks keep the temporaries small.
        """
        theta = self.trim_collective(V)[:, None] + self.blades.twist
        rows = max(1, _BLOCK_POINTS // theta.shape[1])
        if V.size <= rows:
            return self._blade_aero_block(V, theta)
        C, K, D = np.empty((V.size, self.n, self.n)), np.empty((V.size, self.n, self.n)), np.empty((V.size, self.n, 2))
        for k in range(0, V.size, rows):
            C[k:k + rows], K[k:k + rows], D[k:k + rows] = self._blade_aero_block(V[k:k + rows], theta[k:k + rows])
        return C, K, D

    def _blade_aero_block(self, V, theta):
        """:meth:`_blade_aero` at the speeds ``V`` with the section pitches at trim ``theta`` (nV, ng)."""
        p = self._blade_aero_parts()
        p0, dut, dup, dth = self._section_derivatives_block(V, theta)
        Vg = V[:, None]

        def combine(terms):
            # one BLAS product: coefficients (nV, ng * k) @ per-point matrices (ng * k, ...), cached
            keys = tuple(k for _, k in terms)
            if keys not in p:
                p[keys] = np.stack([p[k] for k in keys], 1)
            mats = p[keys]
            coef = np.stack([c for c, _ in terms], -1).reshape(V.size, -1)
            return (coef @ mats.reshape(coef.shape[1], -1)).reshape((V.size,) + mats.shape[2:])

        C = -combine([(dut[0], "CtT"), (dup[0], "CtP"), (dut[1], "CzT"), (dup[1], "CzP")])
        K = combine([(-dut[0], "KtT"), (-dut[0] * Vg, "KtTV"), (-dup[0], "KtP"), (-dut[1], "KzT"),
                     (-dut[1] * Vg, "KzTV"), (-dup[1], "KzP"), (p0[0], "Ft"), (p0[1], "Fz")])
        D = np.stack([combine([(dth[0], "Dts"), (dth[1], "Dzs")]), combine([(dth[0], "Dtc"), (dth[1], "Dzc")])], -1)
        return C, K, D

    def _wing_aero(self, V):
        """Wing aerodynamic damping and stiffness (nV, n, n), quasi-steady circulatory plus non-circulatory."""
        n, ns = self.n, len(self.support.names)
        C, K = np.zeros((V.size, n, n)), np.zeros((V.size, n, n))
        wa = self.support.wing_aero
        if wa is None:
            return C, K
        _, cw, kw = wa.generalised(self.density, V)
        C[:, :ns, :ns] = cw
        K[:, :ns, :ns] = kw
        return C, K

    def wing_added_mass(self) -> np.ndarray:
        """Apparent (non-circulatory) air mass of the wing strips on the coordinates, (n, n)."""
        M = np.zeros((self.n, self.n))
        wa = self.support.wing_aero
        if wa is not None:
            ns = len(self.support.names)
            M[:ns, :ns] = wa.generalised(self.density, [1.0])[0]
        return M

    # ------------------------------------------------------------------ public interface
    #: inputs of :meth:`linear_model`: sine and cosine cyclic pitch [rad] (TM 88315 eq. 116)
    INPUT_NAMES = ("theta_s", "theta_c")
    #: outputs of :meth:`linear_model`: wingtip beam u (up), chord w (forward), torsion p, their rates and
    #: accelerations (the feedback sensors of TM 88315 eqs. 116-117)
    OUTPUT_NAMES = ("tip_beam", "tip_chord", "tip_torsion", "tip_beam_rate", "tip_chord_rate", "tip_torsion_rate",
                    "tip_beam_acceleration", "tip_chord_acceleration", "tip_torsion_acceleration")
    OUTPUT_UNITS = ("m", "m", "rad", "m/s", "m/s", "rad/s", "m/s^2", "m/s^2", "rad/s^2")

    @functools.cached_property
    def coordinates(self) -> tuple:
        """Typed coordinates (:class:`tiltrotor.dynamics.Coordinate`) of :attr:`coordinate_names`.

        Support: kind 'wing-<beam|chord|torsion>' of a wing mode (modal amplitude, unit
        generalised mass) or 'pylon-<pitch|yaw>' [rad], from the support's mode labels.
        Blades: mode i has the multiblade coordinates (collective, cos, sin), kind
        'blade-<flap|lag>', the cos and sin one partners of each other.
        """
        from tiltrotor.dynamics import Coordinate

        s, names = self.support, self.coordinate_names
        out = []
        for k, name in enumerate(s.names):
            words = name.split()                          # 'wing beam 1', 'pylon pitch' (Support names)
            body = words[0] if words[0] in ("wing", "pylon") else "support"
            label = s.labels[k] if len(s.labels) == len(s.names) else " ".join(words[1:]) or name
            dof = label.split()[-1] if body == "pylon" else label.split()[0]
            out.append(Coordinate(name, f"{body}-{dof}", k, unit="rad" if body == "pylon" else ""))
        if self.blades is not None:
            for i, lab in enumerate(self.blades.labels):
                c0 = len(s.names) + 3 * i
                kind = f"blade-{lab.split()[0]}"
                out.append(Coordinate(names[c0], kind, c0, "collective"))
                out.append(Coordinate(names[c0 + 1], kind, c0 + 1, "cos", c0 + 2, "", f"blade {lab} cyclic"))
                out.append(Coordinate(names[c0 + 2], kind, c0 + 2, "sin", c0 + 1, "", f"blade {lab} cyclic"))
        return tuple(out)

    def second_order(self, speeds):
        """Second-order matrices M x_ddot + C x_dot + K x = 0 at each airspeed.

        M includes the wing's apparent air mass (:meth:`wing_added_mass`).

        Parameters
        ----------
        speeds : array_like, shape (n_V,)
            Airspeed V [m/s].

        Returns
        -------
        M, C, K : ndarray, shape (n_V, n, n)
            SI over :attr:`coordinate_names`; C includes the gyroscopic matrix.
        """
        return self._open_loop(speeds)[:3]

    def _open_loop(self, speeds):
        """(M, C, K, D) at each airspeed; D (n_V, n, 2) the generalised force per rad of (sine, cosine) cyclic."""
        V = np.atleast_1d(np.asarray(speeds, float))
        if np.any(V <= 0):
            raise InputError("airspeeds must be positive")
        n = self.n
        M = np.broadcast_to(self.mass_matrix + self.wing_added_mass(), (V.size, n, n)).copy()
        C = np.broadcast_to(self.gyroscopic_matrix + self.structural_damping_matrix, (V.size, n, n)).copy()
        K = np.broadcast_to(self.structural_stiffness_matrix, (V.size, n, n)).copy()
        cw, kw = self._wing_aero(V)
        C += cw
        K += kw
        D = np.zeros((V.size, n, 2))
        if self.blades is not None:
            cb, kb, D = self._blade_aero(V)
            C += cb
            K += kb
        return M, C, K, D

    def control_matrix(self, speeds) -> np.ndarray:
        """Generalised forces per rad of (sine, cosine) cyclic pitch, shape (n_V, n, 2) [N or N m per rad]."""
        V = np.atleast_1d(np.asarray(speeds, float))
        if self.blades is None:
            return np.zeros((V.size, self.n, 2))
        return self._blade_aero(V)[2]

    def tip_motion_matrix(self) -> np.ndarray:
        """(3, n): wingtip beam u [m], chord w [m], torsion p [rad] from the coordinates."""
        T = np.zeros((3, self.n))
        T[:, :len(self.support.names)] = self.support.tip_motion
        return T

    def closed_loop(self, speeds, gains=None):
        """(M, C, K) with wingtip rate and acceleration feedback to cyclic pitch (TM 88315 eq. 118)."""
        return self._closed_loop(speeds, gains)[:3]

    def _closed_loop(self, speeds, gains):
        M, C, K, D = self._open_loop(speeds)
        rate, acc = feedback_matrices(gains)
        if np.any(rate) or np.any(acc):
            T = self.tip_motion_matrix()
            M = M - D @ (acc @ T)
            C = C - D @ (rate @ T)
        return M, C, K, D

    def state_matrix(self, speeds, gains=None) -> np.ndarray:
        """First-order state matrix A (n_V, 2n, 2n) for the state (x, x_dot) (TM 88315 eq. 127).

        Parameters
        ----------
        speeds : array_like
            Airspeeds [m/s].
        gains : dict or None
            Feedback gains by name (:data:`GAIN_NAMES`), rad per m/s, m/s^2, rad/s, rad/s^2.
        """
        return self._first_order(speeds, gains)[0]

    def _first_order(self, speeds, gains):
        """A (n_V, m, m), input matrix (n_V, m, 2) and the closed-loop (M, C, K, D)."""
        M, C, K, D = self._closed_loop(speeds, gains)
        n = self.n
        ok = np.all(np.isfinite(M) & np.isfinite(C) & np.isfinite(K), axis=(1, 2))
        M_safe = np.where(ok[:, None, None], M, np.eye(n))
        # one solve (one LU factorisation over the sweep when M does not vary with the airspeed)
        both = solve_stacked(M_safe, np.concatenate([K, C, np.where(ok[:, None, None], D, 0.0)], axis=2))
        both[~ok] = np.nan
        rhs, control = both[:, :, :2 * n], both[:, :, 2 * n:]
        A = np.zeros((M.shape[0], 2 * n, 2 * n))
        A[:, :n, n:] = np.eye(n)
        A[:, n:] = -rhs
        if self.aerodynamics == "theodorsen":
            from tiltrotor.aeroelastic import unsteady

            A = unsteady.augment_state_matrix(self, np.atleast_1d(np.asarray(speeds, float)), A, gains)
        B = np.zeros((M.shape[0], A.shape[1], 2))
        B[:, n:2 * n] = control
        return A, B, (M, C, K, D)

    def linear_model(self, speed: float, gains=None):
        """The model at one airspeed as a :class:`tiltrotor.dynamics.LinearModel`.

        States (q, q_dot, [Jones lag states of the wing strips with aerodynamics='theodorsen']);
        inputs :attr:`INPUT_NAMES` (sine, cosine cyclic pitch [rad], added to the feedback);
        outputs :attr:`OUTPUT_NAMES` (wingtip u, w [m], p [rad], rates and accelerations).
        With ``gains`` the wingtip feedback (TM 88315 eq. 118) is closed; A equals
        :meth:`state_matrix` and ``second_order`` holds the closed-loop M, C, K and D.
        """
        return self.linear_models(np.array([float(speed)]), gains)[0]

    def linear_models(self, speeds, gains=None) -> list:
        """:meth:`linear_model` at each airspeed (one vectorised assembly)."""
        from tiltrotor.dynamics import LinearModel, SecondOrder

        A, B, (M, C, K, D) = self._first_order(speeds, gains)
        n, coords = self.n, self.coordinates
        T = self.tip_motion_matrix()
        names = tuple(c.name for c in coords) + tuple(f"{c.name} rate" for c in coords)
        units = tuple(c.unit for c in coords) + tuple(f"{c.unit}/s" if c.unit else "1/s" for c in coords)
        extra = A.shape[1] - 2 * n
        names += tuple(f"wing lag state {j + 1}" for j in range(extra))
        units += ("m",) * extra          # Jones lag states: time integrals of the downwash (unsteady.add_lag_states)
        out = []
        for p in range(A.shape[0]):
            Cy = np.zeros((9, A.shape[1]))
            Cy[0:3, :n], Cy[3:6, n:2 * n], Cy[6:9] = T, T, T @ A[p, n:2 * n]
            Dy = np.zeros((9, 2))
            Dy[6:9] = T @ B[p, n:2 * n]
            out.append(LinearModel(A[p], B[p], Cy, Dy, names, self.INPUT_NAMES, self.OUTPUT_NAMES, units,
                                   ("rad", "rad"), self.OUTPUT_UNITS, coords, SecondOrder(M[p], C[p], K[p], D[p])))
        return out

    def wing_modes(self):
        """The structural support modes used: tuple of (label, frequency [rad/s])."""
        return tuple(zip(self.support.labels, np.asarray(self.support.frequencies, float).tolist()))

    def blade_modes(self):
        """The blade modes used: tuple of (label, rotating frequency [rad/s])."""
        if self.blades is None:
            return ()
        return tuple(zip(self.blades.labels, self.blades.frequencies.tolist()))
