"""Blade-element section loads over an azimuth x radius grid (forward and axial flight).

Velocities over Omega R at a blade element of the reference (counter-clockwise)
rotor, azimuth psi from downstream, in the non-rotating hub frame
(:mod:`tiltrotor.rotor.kinematics`; Johnson, *Rotorcraft Aeromechanics*, §5.3):

    u_T = x (1 + w_z) + mu_x sin(psi) - mu_y cos(psi)       (tangential, from the leading edge)
    u_R = mu_x cos(psi) + mu_y sin(psi)                     (radial, outward)
    u_P = lambda(x, psi) + (x - e) beta' + u_R beta
          + x (w_x sin(psi) - w_y cos(psi))                 (down through the blade)

with beta' = d(beta)/d(psi), w = hub angular velocity / Omega (w_z about the
shaft: the blades turn at Omega (1 + w_z) relative to the air, so the
section loads, thrust and torque change as with the rotor speed at the same
dimensional inflow; neglected: the centrifugal change of the flap equation
with Omega + w_z, :class:`~tiltrotor.rotor.flap_equation.HubMotion`). This module is
the kinematics only: the section loads at (Omega R u_T, Omega R u_P, theta) come
from :func:`tiltrotor.aero.section.section_forces` (exact inflow angle
phi = atan2(u_P, u_T), so the reverse-flow region u_T < 0 and proprotor inflow
angles of 40-60 deg are handled; alpha = theta - phi wrapped into [-pi, pi);
the small-angle option gives the linear textbook forms, Johnson eq. 5.30 ff.).
Per unit span:

    F_z  = L cos(phi) - D sin(phi)    normal to the blade, up
    D_ip = L sin(phi) + D cos(phi)    in the disk plane, opposing the rotation
    F_r  = -F_z beta                  radial, from the tilt of the normal force
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tiltrotor.aero.section import section_forces
from tiltrotor.rotor.flapping import harmonic_trig
from tiltrotor.rotor.geometry import Rotor, radial_stations


@dataclass(frozen=True)
class BladeGrid:
    """Azimuth x radius grid.

    Attributes
    ----------
    psi : ndarray (n_psi,)
        Uniform azimuths [rad], starting at 0.
    x, dx : ndarray (n_x,)
        Element midpoints and widths, fraction of R.
    """

    psi: np.ndarray
    x: np.ndarray
    dx: np.ndarray

    @classmethod
    def make(cls, rotor: Rotor, azimuths: int = 36, elements: int = 50, spacing: str = "cosine",
             start: float | None = None) -> "BladeGrid":
        """Grid over the lifting span [max(root cutout, hinge), 1]."""
        x0 = max(rotor.root_cutout, rotor.hinge_offset) if start is None else start
        x, dx = radial_stations(x0, elements, spacing)
        return cls(2 * np.pi * np.arange(azimuths) / azimuths, x, dx)


def lift_weight(x, dx, lift_end):
    """Fraction of each element inboard of r/R = B (1 inside, 0 outside, linear across).

    Spreading the tip-loss cut over the element it falls in keeps the loads
    continuous in B, so Newton iterations that move B stay smooth.
    """
    lift_end = np.asarray(lift_end, float)
    return np.clip((lift_end - (x - 0.5 * dx)) / dx, 0.0, 1.0)


@dataclass(frozen=True)
class SectionLoads:
    """Section loads per unit span [N/m] and the flow, shape (..., n_psi, n_x)."""

    normal: np.ndarray
    inplane_drag: np.ndarray
    radial: np.ndarray
    alpha: np.ndarray
    mach: np.ndarray
    u_t: np.ndarray
    u_p: np.ndarray


def section_loads(rotor: Rotor, x, psi, pitch, beta, beta_prime, inflow, mu_x, mu_y, rates=(0.0, 0.0), *,
                  density: float, speed_of_sound: float, lift_weight=1.0, small_angle: bool = False,
                  tip_speed=None) -> SectionLoads:
    """Blade-element loads of the reference rotor.

    Parameters
    ----------
    rotor : Rotor
    x : array_like (n_x,)
        Radial stations r/R.
    psi : array_like
        Azimuths [rad], broadcast as (..., n_psi, 1).
    pitch : array_like
        theta [rad], broadcast to (..., n_psi, n_x).
    beta, beta_prime : array_like
        Flap angle [rad] and d(beta)/d(psi), (..., n_psi, 1).
    inflow : array_like
        Total inflow ratio lambda (down through the disk), (..., n_psi, n_x).
    mu_x, mu_y : float or array_like
        In-plane free-stream ratios in the reference rotor's hub frame.
    rates : tuple
        (w_x, w_y) or (w_x, w_y, w_z): hub angular velocity over Omega about
        hub x, y and the shaft z [-] (w_z default 0), broadcast as (..., n_psi, 1).
    density, speed_of_sound : float
        [kg/m^3], [m/s].
    lift_weight : float or array_like
        Factor on the section lift, broadcast to (..., n_psi, n_x): the
        tip-loss factor B as :func:`lift_weight` spreads it over the elements.
    small_angle : bool
        Linear textbook forms (verification).
    tip_speed : float or array_like, optional
        Omega R [m/s] that scales the velocity ratios, broadcast to (..., n_psi, n_x) (one per
        batch member for rotors at different speeds); default ``rotor.tip_speed``.
    """
    e = rotor.hinge_offset
    mu_x, mu_y = np.asarray(mu_x, float), np.asarray(mu_y, float)
    c, s = harmonic_trig(psi, 1)
    w_z = rates[2] if len(rates) > 2 else 0.0
    u_t = x * (1.0 + w_z) + mu_x * s - mu_y * c
    u_r = mu_x * c + mu_y * s
    u_p = inflow + (x - e) * beta_prime + u_r * beta + x * (rates[0] * s - rates[1] * c)
    vt = rotor.tip_speed if tip_speed is None else tip_speed
    f = section_forces(u_t * vt, u_p * vt, pitch, rotor.chord(x), density, speed_of_sound, rotor.airfoil,
                       lift_factor=lift_weight, small_angle=small_angle)
    normal = f.normal
    return SectionLoads(normal, f.inplane, -normal * beta, f.alpha, f.mach, np.broadcast_to(u_t, normal.shape), u_p)
