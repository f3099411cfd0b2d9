"""Blade-section aerodynamics: the one quasi-steady strip-theory section of every rotor model.

A blade section sees the air at the in-plane velocity U_T (positive when the air
comes from the leading edge, i.e. the blade moves forward through it) and the
normal velocity U_P (positive when the air goes *down* through the rotor disk,
from the thrust side toward the wake), both relative to the section and normal
to the span. With the exact inflow angle (Johnson, *Rotorcraft Aeromechanics*,
§5.3; Leishman, *Principles of Helicopter Aerodynamics*, 2nd ed., §3.3)

    U^2 = U_T^2 + U_P^2,     phi = atan2(U_P, U_T),
    alpha = theta - phi      (wrapped into [-pi, pi): reverse flow U_T < 0),
    M = U / a,

the lift and drag per unit span are L = (1/2) rho U^2 c c_l(alpha, M) and
D = (1/2) rho U^2 c c_d(alpha, M), from any airfoil object with
``lift_drag(alpha, mach)`` (:class:`tiltrotor.aero.polar.LinearPolar`,
:class:`tiltrotor.aero.c81.C81Table`); compressibility and its Mach limit are
the airfoil's. Resolved on the blade:

    F_n  = L cos(phi) - D sin(phi)     normal to the disk, along the thrust,
    F_ip = L sin(phi) + D cos(phi)     in the disk plane, opposing the rotation
                                       (the in-plane drag; the force along the
                                       direction of rotation is -F_ip).

The derivatives with respect to (U_T, U_P, theta) follow from the chain rule,
dU/dU_T = U_T / U, dU/dU_P = U_P / U, dphi/dU_T = -U_P / U^2,
dphi/dU_P = U_T / U^2, dalpha = dtheta - dphi, dM = dU / a, with the airfoil's
own coefficient derivatives (``lift_drag_derivatives``: analytic for the linear
polar, those of the bilinear interpolant for a C81 table), so that the linear
whirl-flutter model and the trim Newton iterations differentiate exactly the
loads the time-domain simulator and the rotor solvers evaluate.

The small-angle option (verification) uses the linear textbook forms of a
linear polar (Johnson eq. 5.30 ff.):
F_n = (1/2) rho c a (U_T^2 theta - U_P U_T) and
F_ip = (1/2) rho c (a (U_P U_T theta - U_P^2) + c_d0 U_T^2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tiltrotor.errors import InputError

__all__ = ["SectionFlow", "SectionForces", "section_flow", "section_forces", "section_normal_force", "wrap_angle"]

_TWO_PI = 2.0 * np.pi


def wrap_angle(angle) -> np.ndarray:
    """Angle [rad] wrapped into [-pi, pi) (returned unchanged, without the modulo, when already inside)."""
    angle = np.asarray(angle, dtype=float)
    outside = (angle < -np.pi) | (angle >= np.pi)
    if not outside.any():
        return angle
    return np.where(outside, np.mod(angle + np.pi, _TWO_PI) - np.pi, angle)


@dataclass(frozen=True)
class SectionForces:
    """Section loads per unit span and the flow, with the broadcast shape of the inputs.

    Attributes
    ----------
    lift, drag : ndarray
        L, D [N/m] (the lift includes ``lift_factor``).
    normal, inplane : ndarray
        F_n along the thrust and F_ip opposing the rotation [N/m].
    alpha, phi : ndarray
        Angle of attack, wrapped into [-pi, pi), and inflow angle [rad].
    mach : ndarray
        Section Mach number U / a [-] (before any limit the airfoil applies).
    cl, cd : ndarray
        Section coefficients [-] (cl includes ``lift_factor``).
    d_lift, d_drag, d_normal, d_inplane : tuple of ndarray or None
        With ``derivatives=True``: the derivatives of L, D, F_n, F_ip with
        respect to (U_T [N s/m^2], U_P [N s/m^2], theta [N/m/rad]).
    """

    lift: np.ndarray
    drag: np.ndarray
    normal: np.ndarray
    inplane: np.ndarray
    alpha: np.ndarray
    phi: np.ndarray
    mach: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    d_lift: tuple | None = None
    d_drag: tuple | None = None
    d_normal: tuple | None = None
    d_inplane: tuple | None = None


def section_forces(u_t, u_p, theta, chord, density, speed_of_sound, airfoil, *, lift_factor=1.0,
                   derivatives: bool | str = False, small_angle: bool = False) -> SectionForces:
    """Quasi-steady blade-section loads (module docstring).

    Parameters
    ----------
    u_t, u_p : array_like
        In-plane velocity of the air relative to the section, from the leading
        edge, and normal velocity, down through the disk [m/s].
    theta : array_like
        Section pitch from the disk plane [rad].
    chord : array_like
        c [m].
    density, speed_of_sound : float
        rho [kg/m^3], a [m/s].
    airfoil : object
        ``lift_drag(alpha, mach) -> (cl, cd)``; with ``derivatives`` also
        ``lift_drag_derivatives(alpha, mach) -> (cl, cd, cl_alpha, cd_alpha,
        cl_mach, cd_mach)``; with ``small_angle`` ``lift_slope`` and
        ``drag_coefficients`` (a linear polar).
    lift_factor : array_like
        Factor on the lift coefficient only (e.g. the tip-loss factor).
    derivatives : bool or 'theta'
        Also return the derivatives with respect to (U_T, U_P, theta); with
        ``'theta'`` only the pitch derivatives (the U_T and U_P slots are None),
        which is all a collective trim needs.
    small_angle : bool
        Linear textbook forms (verification; zero-lift angle, stall and
        compressibility ignored).

    Returns
    -------
    SectionForces
    """
    u_t, u_p, theta = (np.asarray(v, dtype=float) for v in (u_t, u_p, theta))
    half_rho_c = 0.5 * density * np.asarray(chord, dtype=float)
    if small_angle:
        return _small_angle(u_t, u_p, theta, half_rho_c, speed_of_sound, airfoil, lift_factor, derivatives)
    flow = _flow(u_t, u_p, half_rho_c, speed_of_sound)
    u2, phi, speed, mach, cp, sp = flow.u2, flow.phi, flow.speed, flow.mach, flow.cos_phi, flow.sin_phi
    alpha = wrap_angle(theta - phi)
    if derivatives:
        if not hasattr(airfoil, "lift_drag_derivatives"):
            raise InputError(f"airfoil {type(airfoil).__name__} has no lift_drag_derivatives(alpha, mach)")
        cl, cd, cl_a, cd_a, cl_m, cd_m = airfoil.lift_drag_derivatives(alpha, mach)
        cl_a, cl_m = cl_a * lift_factor, cl_m * lift_factor
    else:
        cl, cd = airfoil.lift_drag(alpha, mach)
    cl = cl * lift_factor
    q = flow.dynamic_pressure
    lift, drag = q * cl, q * cd
    normal = lift * cp - drag * sp
    inplane = lift * sp + drag * cp
    if not derivatives:
        return SectionForces(lift, drag, normal, inplane, alpha, phi, mach, cl, cd)
    # chain rule through U, phi and M (module docstring); U = 0 has no direction: zero derivatives
    d_lift, d_drag, d_normal, d_inplane = [None] * 3, [None] * 3, [None] * 3, [None] * 3
    dl, dd = q * cl_a, q * cd_a                           # theta: dalpha = 1, dU = dphi = dM = 0
    d_lift[2], d_drag[2] = dl, dd
    d_normal[2], d_inplane[2] = dl * cp - dd * sp, dl * sp + dd * cp
    if derivatives != "theta":
        safe2 = np.where(u2 > 0.0, u2, 1.0)
        safe = np.sqrt(safe2)
        d_speed = (np.where(u2 > 0.0, u_t / safe, 0.0), np.where(u2 > 0.0, u_p / safe, 0.0))
        d_phi = (np.where(u2 > 0.0, -u_p / safe2, 0.0), np.where(u2 > 0.0, u_t / safe2, 0.0))
        for k, (du, dphi) in enumerate(zip(d_speed, d_phi)):
            dmach = du / speed_of_sound
            dl = half_rho_c * (2.0 * speed * du * cl + u2 * (-cl_a * dphi + cl_m * dmach))
            dd = half_rho_c * (2.0 * speed * du * cd + u2 * (-cd_a * dphi + cd_m * dmach))
            d_lift[k], d_drag[k] = dl, dd
            d_normal[k] = dl * cp - dd * sp - inplane * dphi
            d_inplane[k] = dl * sp + dd * cp + normal * dphi
    return SectionForces(lift, drag, normal, inplane, alpha, phi, mach, cl, cd, tuple(d_lift), tuple(d_drag),
                         tuple(d_normal), tuple(d_inplane))


@dataclass(frozen=True)
class SectionFlow:
    """The flow at blade sections that does not depend on their pitch (module docstring).

    Attributes
    ----------
    u_t, u_p : ndarray
        In-plane and normal velocity [m/s] (broadcast to one shape).
    u2, speed : ndarray
        U^2 [m^2/s^2] and U [m/s].
    phi : ndarray
        Inflow angle atan2(U_P, U_T) [rad].
    mach : ndarray
        U / a [-].
    cos_phi, sin_phi : ndarray
        U_T / U and U_P / U (0 where U = 0: no load, no direction).
    dynamic_pressure : ndarray
        (1/2) rho c U^2 [N/m] (per unit lift coefficient and span).
    """

    u_t: np.ndarray
    u_p: np.ndarray
    u2: np.ndarray
    speed: np.ndarray
    phi: np.ndarray
    mach: np.ndarray
    cos_phi: np.ndarray
    sin_phi: np.ndarray
    dynamic_pressure: np.ndarray

    def take(self, index) -> "SectionFlow":
        """The flow at the rows ``index`` of the first axis (a sub-set of flight states)."""
        return SectionFlow(*(getattr(self, k)[index] for k in self.__dataclass_fields__))


def section_flow(u_t, u_p, chord, density, speed_of_sound) -> SectionFlow:
    """The pitch-independent flow of :func:`section_forces`, for many pitches at the same velocities.

    Parameters
    ----------
    u_t, u_p : array_like
        In-plane and normal velocity of the air relative to the sections [m/s].
    chord : array_like
        c [m].
    density, speed_of_sound : float
        rho [kg/m^3], a [m/s].

    Returns
    -------
    SectionFlow
        With the broadcast shape of ``u_t``, ``u_p`` and ``chord``.
    """
    u_t, u_p = (np.asarray(v, dtype=float) for v in (u_t, u_p))
    flow = _flow(u_t, u_p, 0.5 * density * np.asarray(chord, dtype=float), speed_of_sound)
    shape = np.broadcast(u_t, u_p, flow.dynamic_pressure).shape
    return SectionFlow(*(np.broadcast_to(getattr(flow, k), shape) for k in SectionFlow.__dataclass_fields__))


def section_normal_force(flow: SectionFlow, theta, airfoil) -> tuple[np.ndarray, np.ndarray]:
    """F_n and dF_n/dtheta of :func:`section_forces` at pitch ``theta`` in a prepared ``flow``.

    The same operations as ``section_forces(..., derivatives='theta')`` (lift factor 1), so the
    same values bit for bit, without re-deriving the flow: what a collective trim evaluates at
    each iterate.

    Parameters
    ----------
    flow : SectionFlow
        From :func:`section_flow`.
    theta : array_like
        Section pitch [rad], broadcast against the flow.
    airfoil : object
        With ``lift_drag_derivatives(alpha, mach)``, or ``lift_drag_alpha_derivatives(alpha, mach)
        -> (cl, cd, cl_alpha, cd_alpha)`` (used when present).

    Returns
    -------
    normal : ndarray
        F_n [N/m].
    d_normal : ndarray
        dF_n/dtheta [N/m/rad].
    """
    alpha = wrap_angle(np.asarray(theta, dtype=float) - flow.phi)
    if hasattr(airfoil, "lift_drag_alpha_derivatives"):         # a pitch-only path (the linear polar)
        cl, cd, cl_a, cd_a = airfoil.lift_drag_alpha_derivatives(alpha, flow.mach)
    elif hasattr(airfoil, "lift_drag_derivatives"):
        cl, cd, cl_a, cd_a, _, _ = airfoil.lift_drag_derivatives(alpha, flow.mach)
    else:
        raise InputError(f"airfoil {type(airfoil).__name__} has no lift_drag_derivatives(alpha, mach)")
    q, cp, sp = flow.dynamic_pressure, flow.cos_phi, flow.sin_phi
    return (q * cl) * cp - (q * cd) * sp, (q * cl_a) * cp - (q * cd_a) * sp


def _flow(u_t, u_p, half_rho_c, speed_of_sound) -> SectionFlow:
    """U^2, U, phi, M, cos and sin of phi and (1/2) rho c U^2 (module docstring)."""
    u2 = u_t * u_t + u_p * u_p
    phi = np.arctan2(u_p, u_t)
    speed = np.sqrt(u2)
    mach = speed / speed_of_sound
    # cos(phi) = U_T / U, sin(phi) = U_P / U (no trig); U = 0: no load, no direction
    inv = np.divide(1.0, speed, out=np.zeros(np.shape(speed)), where=speed > 0.0)
    return SectionFlow(u_t, u_p, u2, speed, phi, mach, u_t * inv, u_p * inv, half_rho_c * u2)


def _small_angle(u_t, u_p, theta, half_rho_c, speed_of_sound, airfoil, lift_factor, derivatives) -> SectionForces:
    """Linear textbook section loads (module docstring) and their derivatives."""
    try:
        a, cd0 = float(airfoil.lift_slope), float(airfoil.drag_coefficients[0])
    except AttributeError:
        raise InputError("the small-angle section loads need a linear polar (lift_slope, drag_coefficients)") from None
    la = a * np.asarray(lift_factor, dtype=float)
    phi = u_p / np.where(np.abs(u_t) > 1e-9, u_t, 1e-9)
    alpha = theta - phi
    normal = half_rho_c * la * (u_t * u_t * theta - u_p * u_t)
    inplane = half_rho_c * (la * (u_p * u_t * theta - u_p * u_p) + cd0 * u_t * u_t)
    shape = np.broadcast(normal, inplane).shape
    drag = np.broadcast_to(half_rho_c * cd0 * u_t * u_t, shape)
    out = dict(lift=normal, drag=drag, normal=normal, inplane=inplane, alpha=alpha, phi=phi,
               mach=np.abs(u_t) / speed_of_sound, cl=np.broadcast_to(la * alpha, shape),
               cd=np.full(shape, cd0))
    if derivatives:
        zero = np.zeros(shape)
        d_normal = (half_rho_c * la * (2.0 * u_t * theta - u_p) + zero, -half_rho_c * la * u_t + zero,
                    half_rho_c * la * u_t * u_t + zero)
        d_inplane = (half_rho_c * (la * u_p * theta + 2.0 * cd0 * u_t) + zero,
                     half_rho_c * la * (u_t * theta - 2.0 * u_p) + zero, half_rho_c * la * u_p * u_t + zero)
        d_drag = (half_rho_c * 2.0 * cd0 * u_t + zero, zero, zero)
        out.update(d_lift=d_normal, d_drag=d_drag, d_normal=d_normal, d_inplane=d_inplane)
    return SectionForces(**out)
