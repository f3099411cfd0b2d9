"""Whirl-flutter trim: the collective giving a thrust on the rigid rotor in axial flight.

Both whirl-flutter models (the multiblade eigen-model,
:mod:`tiltrotor.aeroelastic.proprotor_wing`, and the individual-blade simulator,
:mod:`tiltrotor.aeroelastic.time_domain`) trim with this one function, on the
section loads of :mod:`tiltrotor.aero.section`: undeformed blades at rotor speed
Omega in axial flight at V, no induced velocity (TM 88315's control-design
model), so U_T = Omega r, U_P = V at every section and

    T(theta_0) = N sum_g w_g F_n(Omega r_g, V, theta_0 + theta_tw(r_g)) = T_target,

solved by the elementwise Newton of :mod:`tiltrotor.numerics` over the flight speeds, with the exact
dT/dtheta_0 = N sum_g w_g dF_n/dtheta of the section module (Johnson,
*Rotorcraft Aeromechanics*, §5.3 for the blade-element thrust). The flow at the sections
(U, phi, M, the dynamic pressure) does not depend on the collective and is prepared once; each
iterate evaluates only the airfoil and the resolution on the normal, and only at the speeds whose
collective still moves (:func:`tiltrotor.numerics.newton_elementwise_active`: the same iterates,
bit for bit, as evaluating every speed at every iterate).
"""

from __future__ import annotations

import numpy as np

from tiltrotor.aero.section import section_flow, section_normal_force
from tiltrotor.errors import ConvergenceError
from tiltrotor.numerics import newton_elementwise_active

__all__ = ["axial_trim_collective"]

#: Section points per block of speeds in the trim's evaluations: temporaries of about 64 kB stay in
#: the cache and below the allocator's fresh-mapping threshold (arrays of 1000 speeds x 80 points,
#: mapped afresh at every operation, spent more time in page faults than in arithmetic).
_BLOCK_POINTS = 8192


def axial_trim_collective(speeds, thrust, *, r, weight, chord, twist, blades: int, rotor_speed: float, airfoil,
                          density: float, speed_of_sound: float, radius: float, tol: float = 1e-9,
                          iterations: int = 40, strict: bool = False) -> np.ndarray:
    """Collective (pitch of the twist line at the axis) giving ``thrust`` in axial flight [rad].

    Parameters
    ----------
    speeds, thrust : array_like, shape (n_V,)
        Axial flight speed V [m/s] and target thrust [N].
    r, weight : ndarray, shape (ng,)
        Radial quadrature points [m] and weights [m] over the lifting span.
    chord, twist : ndarray, shape (ng,)
        Chord [m] and twist [rad] at the points (pitch = collective + twist).
    blades : int
        N.
    rotor_speed, radius : float
        Omega [rad/s], R [m] (the initial guess is the inflow angle at 0.75 R).
    airfoil : object
        Section airfoil (:func:`tiltrotor.aero.section.section_forces`).
    density, speed_of_sound : float
        [kg/m^3], [m/s].
    tol : float
        Thrust tolerance relative to max(T, 1 N).
    iterations : int
        Newton iterations (each step clipped to 0.2 rad).
    strict : bool
        Raise instead of returning NaN.

    Returns
    -------
    ndarray, shape (n_V,)
        Collective [rad]; NaN where the iteration did not converge (sweeps record
        those as failed points).

    Raises
    ------
    ConvergenceError
        With ``strict``, if any speed does not converge.
    """
    V = np.atleast_1d(np.asarray(speeds, float))
    target = np.broadcast_to(np.asarray(thrust, float), V.shape)
    ut, up = rotor_speed * r[None, :], V[:, None]       # U_T, U_P of (speed, point): broadcast by the flow
    theta0 = np.arctan2(V, 0.75 * rotor_speed * radius) - np.interp(0.75 * radius, r, twist)
    scale = np.maximum(target, 1.0)

    flow = section_flow(ut, up, chord, density, speed_of_sound)     # the same at every iterate
    rows = max(1, _BLOCK_POINTS // max(r.size, 1))

    def residual(theta0, index):
        f, df = np.empty(index.size), np.empty(index.size)
        every = index.size == V.size                                # all speeds: blocks are views
        for lo in range(0, index.size, rows):
            k, block = slice(lo, lo + rows), index[lo:lo + rows]
            normal, d_normal = section_normal_force(flow.take(k if every else block), theta0[k, None] + twist,
                                                    airfoil)
            f[k] = blades * np.sum(weight * normal, axis=1) - target[block]
            df[k] = blades * np.sum(weight * d_normal, axis=1)      # fully stalled blade: dT/dtheta = 0
        return f, df

    theta0, f, ok = newton_elementwise_active(residual, theta0, tol * scale, iterations, max_step=0.2)
    if strict and not np.all(ok):
        raise ConvergenceError("whirl-flutter trim", {"thrust_N": float(np.nanmax(np.abs(f)))},
                               {"collective_rad": theta0.tolist()}, iterations)
    return np.where(ok, theta0, np.nan)
