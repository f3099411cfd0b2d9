"""Rotor geometry and the physical rotor object.

Frames and conventions (Johnson, *Rotorcraft Aeromechanics*, ch. 2):
x = r/R is the nondimensional radius from the rotation axis; the blade pitch
is theta(x) = theta_0 + theta_tw(x), where theta_0 (the collective) is the
pitch of the twist line at the rotation axis (x = 0) and theta_tw(0) = 0 for a
linear twist. Angles are radians.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Protocol

import numpy as np

from tiltrotor.rotor.stabiliser_bar import StabiliserBar


class SectionAirfoil(Protocol):
    """What the blade-element code asks of an airfoil."""

    def lift_drag(self, alpha, mach): ...  # -> (cl, cd)


@dataclass(frozen=True)
class Rotor:
    """A rotor, immutable; variants come from :func:`dataclasses.replace`.

    Attributes
    ----------
    name : str
    blades : int
    radius : float
        Tip radius R [m].
    root_cutout : float
        Start of the lifting blade, fraction of R.
    chord_r, chord_value : tuple of float
        Chord [m] tabulated at stations r/R (linear interpolation, flat
        extrapolation). A constant chord has two equal entries.
    twist_r, twist_value : tuple of float
        Twist [rad] at stations r/R, added to the collective.
    rotor_speed : float
        Omega [rad/s].
    direction : int
        +1 counter-clockwise seen from above (Johnson's reference), -1 clockwise.
    tip_loss : str or float
        'prandtl', 'none', or B (lift vanishes outboard of x = B).
    root_loss : bool
        Prandtl loss at the root cutout.
    airfoil : SectionAirfoil
    hub, hinge_offset, flap_inertia, flap_spring, blade_mass, precone :
        Hub data for the flapping model [-, -, kg m^2, N m/rad, kg, rad].
    stabiliser_bar : StabiliserBar, optional
        A Bell-Hiller stabiliser bar on the hub (:mod:`tiltrotor.rotor.stabiliser_bar`); flight dynamics only.
    """

    name: str
    blades: int
    radius: float
    root_cutout: float
    chord_r: tuple[float, ...]
    chord_value: tuple[float, ...]
    twist_r: tuple[float, ...]
    twist_value: tuple[float, ...]
    rotor_speed: float
    direction: int
    tip_loss: str | float
    root_loss: bool
    airfoil: SectionAirfoil = field(repr=False)
    hub: str = "articulated"
    hinge_offset: float = 0.0
    flap_inertia: float | None = None
    flap_spring: float = 0.0
    blade_mass: float | None = None
    precone: float = 0.0
    stabiliser_bar: StabiliserBar | None = None

    @property
    def tip_speed(self) -> float:
        """Omega R [m/s]."""
        return self.rotor_speed * self.radius

    @property
    def disk_area(self) -> float:
        """pi R^2 [m^2] of one disk."""
        return np.pi * self.radius**2

    def chord(self, x) -> np.ndarray:
        """Chord [m] at nondimensional radius ``x``."""
        return self._stations("chord", x, self.chord_r, self.chord_value)

    def twist(self, x) -> np.ndarray:
        """Twist [rad] at ``x``, relative to the collective."""
        return self._stations("twist", x, self.twist_r, self.twist_value)

    def _stations(self, kind, x, xp, fp) -> np.ndarray:
        """np.interp(x, xp, fp), remembered for the last few small station arrays (a blade grid; read-only)."""
        if np.ndim(x) == 0 or np.size(x) > 1024:
            return np.interp(x, xp, fp)
        x = np.asarray(x, float)
        cache = self.__dict__.setdefault("_station_cache", {})
        key = (kind, x.shape, x.tobytes())
        hit = cache.get(key)
        if hit is None:
            if len(cache) > 32:
                cache.clear()
            hit = np.asarray(np.interp(x, xp, fp), float)
            hit.flags.writeable = False
            cache[key] = hit
        return hit

    def local_solidity(self, x) -> np.ndarray:
        """sigma(x) = N_b c(x) / (pi R) [-]."""
        return self.blades * self.chord(x) / (np.pi * self.radius)

    @property
    def solidity(self) -> float:
        """Geometric solidity: blade area over disk area, chord taken from axis to tip.

        sigma = N_b/(pi R^2) * int_0^R c dr, so that sigma = N_b c/(pi R) for a
        constant chord (the convention of Johnson and Leishman).
        """
        x = np.linspace(0.0, 1.0, 2001)
        return float(np.trapezoid(self.local_solidity(x), x))

    @property
    def thrust_weighted_solidity(self) -> float:
        """sigma_e = 3 int_0^1 sigma(x) x^2 dx (Leishman, 2nd ed., eq. 3.179)."""
        x = np.linspace(0.0, 1.0, 2001)
        return float(np.trapezoid(3.0 * self.local_solidity(x) * x * x, x))

    def collective_at_75(self, collective) -> np.ndarray:
        """Pitch at 0.75 R [rad] for a collective (pitch of the twist line at the axis)."""
        return np.asarray(collective) + float(self.twist(0.75))

    def collective_from_75(self, pitch_75) -> np.ndarray:
        """Collective at the axis [rad] that gives ``pitch_75`` at 0.75 R."""
        return np.asarray(pitch_75) - float(self.twist(0.75))


def radial_stations(root_cutout: float, n: int, spacing: str = "cosine") -> tuple[np.ndarray, np.ndarray]:
    """Element midpoints and widths over the lifting span [root_cutout, 1].

    Parameters
    ----------
    root_cutout : float
        Inner end of the lifting span, fraction of R.
    n : int
        Number of elements.
    spacing : {'cosine', 'uniform'}
        'cosine' clusters elements at both ends, where the loss factors vary fast.

    Returns
    -------
    x, dx : ndarray, shape (n,)
        Midpoints and widths (sum of dx = 1 - root_cutout).
    """
    return _stations_of(float(root_cutout), int(n), spacing)


@lru_cache(maxsize=64)
def _stations_of(root_cutout: float, n: int, spacing: str) -> tuple[np.ndarray, np.ndarray]:
    """:func:`radial_stations`, computed once per grid (read-only arrays)."""
    s = np.linspace(0.0, 1.0, n + 1)
    if spacing == "cosine":
        s = 0.5 * (1.0 - np.cos(np.pi * s))
    edges = root_cutout + (1.0 - root_cutout) * s
    x, dx = 0.5 * (edges[1:] + edges[:-1]), np.diff(edges)
    x.flags.writeable = dx.flags.writeable = False
    return x, dx


@dataclass(frozen=True)
class CoaxialPair:
    """Two counter-rotating rotors on one axis.

    Attributes
    ----------
    upper, lower : Rotor
    spacing : float
        Distance between the hub planes [m].
    wake_contraction : float
        A / A_c: area ratio of the upper wake at the lower rotor [-].
    upper_interference : bool
        Add the lower rotor's induced inflow at the upper rotor.
    """

    upper: Rotor
    lower: Rotor
    spacing: float
    wake_contraction: float = 2.0
    upper_interference: bool = True
