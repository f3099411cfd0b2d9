"""The rigid flapping blade on a moving hub: the flap equation and the hub-load reduction.

One blade, rigid, hinged at e from the rotation axis with a spring k about
the precone beta_p, on a hub that turns at Omega and also rotates and
accelerates with the vehicle. This module is the one place the flap equation
and the reduction of blade loads to hub loads are written; the harmonic
balance (:mod:`tiltrotor.rotor.forward_flight`), the vehicle-trim rotors
(:mod:`tiltrotor.flight.rotors`) and the individual-blade time march
(:mod:`tiltrotor.rotor.flap_dynamics`) all call it.

Frame
-----
The non-rotating hub frame of :mod:`tiltrotor.rotor.kinematics` (Johnson,
*Rotorcraft Aeromechanics*, §2.3): x downstream (aft in helicopter mode), y
right, z up the shaft; the reference rotor turns counter-clockwise about +z at
Omega, blade azimuth psi = Omega t from +x. The frame moves with the hub: its
origin accelerates with a_0 and it rotates with the hub angular velocity
omega = (omega_x, omega_y, omega_z) (the vehicle's body rates resolved in it; a body
roll rate p is -p about hub x and a pitch rate q is +q about hub y in
helicopter mode). The shaft component omega_z only changes the blades' speed
relative to the air to Omega + omega_z: it enters the blade-element
tangential velocity, not the flap equation below (:class:`HubMotion`). A
clockwise rotor uses the mirror image (:meth:`HubMotion.mirrored`).

Derivation
----------
With e_r = (cos psi, sin psi, 0), e_psi = (-sin psi, cos psi, 0), a blade
element at rho = r - e outboard of the hinge is at
P = e e_r + rho (cos beta e_r + sin beta e_z). Its inertial acceleration is
a = a_0 + P''_rel + 2 omega x P'_rel + omega_dot x P + omega x (omega x P),
where ``rel`` differentiates P's hub-frame components (the blade turning at
Omega and flapping). Flap-up beta turns the blade about -e_psi; the moment
about that hinge axis of the element's inertial force, of its aerodynamic
normal force F_z and of the spring, summed over the blade,
int rho (n x (F - a dm)) . (-e_psi) - k (beta - beta_p) = 0 with
n = cos beta e_r + sin beta e_z, gives, to first order in the flap angle and
in the hub motion (products of the two and omega^2 dropped; 1g and the
blade weight enter through a_0 - g):

    I beta_tt + (I + e S) Omega^2 beta + k (beta - beta_p)
      + (I + e S) [2 Omega (omega_x cos psi + omega_y sin psi)
                   + (omega_dot_x sin psi - omega_dot_y cos psi)]
      + S (a_0 - g) . e_z  =  M_aero = int (r - e) F_z dr

with I = int rho^2 dm, S = int rho dm, M = int dm the blade's flap inertia,
first moment and mass outboard of the hinge (:mod:`tiltrotor.rotor.flapping`).
The first line is Omega^2 I (beta'' + nu_beta^2 beta) with ' = d/dpsi and
nu_beta^2 = 1 + e S / I + k / (I Omega^2) (Johnson, *Rotorcraft
Aeromechanics*, ch. 5, the flap equation with hub pitch and roll; Padfield,
*Helicopter Flight Dynamics*, §3.2.1; each text in its own axes). With
the body roll rate p (right side down) and pitch rate q (nose up) of a
helicopter-mode hub, omega_x = -p and omega_y = q, and a central hinge, the
hub-motion terms moved to the right side read
+2 Omega I (p cos psi - q sin psi) + I (p_dot sin psi + q_dot cos psi): the
gyroscopic and angular-acceleration moments. Their aerodynamic
companion, the hub rotation's velocity r (omega_x sin psi - omega_y cos psi)
through the blade, is in :func:`tiltrotor.rotor.blade_element.section_loads`.

Hub loads
---------
The vertical shear the hinge passes to the hub is the blade's aerodynamic
normal force less its vertical inertial force,
S_z = int F_z dr - [S beta_tt + (e M + S)(2 Omega (omega_x cos psi + omega_y sin psi)
+ omega_dot_x sin psi - omega_dot_y cos psi) + M (a_0 - g) . e_z],
and the flap moment on the hub about e_psi is -(k (beta - beta_p) + e S_z),
so one blade puts on the hub the moment [k (beta - beta_p) + e S_z] (sin psi,
-cos psi, 0). The in-plane forces are the aerodynamic ones, F_r = -F_z beta
and the in-plane drag (their inertial part averages to zero over a steady
periodic revolution: the rotor's momentum returns to its value), and the
shaft torque Q = int r D_ip dr. Summed over the blades at one instant
(``reduce='sum'``, the time march) or N_b times the mean over one blade's
revolution (``reduce='mean'``, the harmonic balance).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tiltrotor.rotor.flapping import FlapProperties, flap_properties, harmonic_trig
from tiltrotor.rotor.geometry import Rotor


def _column(value):
    """A batch quantity (..., ) as (..., 1) to broadcast against azimuth (..., n_psi); scalars unchanged."""
    a = np.asarray(value, float)
    return a[..., None] if a.ndim else a


@dataclass(frozen=True)
class HubMotion:
    """Angular velocity, angular acceleration and heave of the hub, non-rotating hub frame.

    Each entry is a float or an array over a batch (shape (...,)), broadcast
    against the azimuths as (..., 1).

    Attributes
    ----------
    rate : tuple
        (omega_x, omega_y), hub angular velocity about hub x and y [rad/s].
    acceleration : tuple
        (d omega_x/dt, d omega_y/dt) [rad/s^2].
    heave : float or ndarray
        (a_0 - g) . z_hub, the hub's acceleration relative to free fall along
        the shaft [m/s^2]: 0 leaves the blade weight out (the rotor models
        here); a hovering rotor with its weight in is +9.81.
    axial_rate : float or ndarray
        omega_z, hub angular velocity about the shaft (hub z) [rad/s]: the
        blades turn at Omega + omega_z relative to the air (the reference
        rotor turning about +z), which
        :func:`~tiltrotor.rotor.blade_element.section_loads` adds to the
        tangential velocity. It is left out of the flap equation: its
        centrifugal change (I + e S) 2 Omega omega_z beta is a product of hub
        motion and flap angle, the order the flap equation drops (module
        docstring).
    """

    rate: tuple = (0.0, 0.0)
    acceleration: tuple = (0.0, 0.0)
    heave: float | np.ndarray = 0.0
    axial_rate: float | np.ndarray = 0.0

    def mirrored(self, sign=-1.0) -> "HubMotion":
        """The motion seen by the reference rotor of a rotor turning with ``sign`` (+1 CCW, -1 CW).

        The mirror image in the hub x-z plane changes the x and z components
        of the axial vectors omega and omega_dot (a shaft rate omega_z adds to
        a clockwise rotor's speed when it is negative); heave is unchanged.
        """
        s = np.asarray(sign, float)
        return HubMotion((s * np.asarray(self.rate[0], float), self.rate[1]),
                         (s * np.asarray(self.acceleration[0], float), self.acceleration[1]), self.heave,
                         s * np.asarray(self.axial_rate, float))

    def rate_ratios(self, rotor_speed: float) -> tuple:
        """(omega_x, omega_y, omega_z) / Omega [-], the hub rates of :func:`~tiltrotor.rotor.blade_element.section_loads`."""
        return self.rate[0] / rotor_speed, self.rate[1] / rotor_speed, self.axial_rate / rotor_speed

    def angular_forcing(self, psi, rotor_speed: float):
        """[2 Omega (omega_x cos psi + omega_y sin psi) + omega_dot_x sin psi - omega_dot_y cos psi] / Omega^2 [-].

        The vertical acceleration over Omega^2 r of a blade point at radius r
        from the hub rotation: Coriolis and angular acceleration (module docstring).
        """
        om = rotor_speed
        c, s = harmonic_trig(psi, 1)
        wx, wy = _column(self.rate[0]) / om, _column(self.rate[1]) / om
        ax, ay = _column(self.acceleration[0]) / om**2, _column(self.acceleration[1]) / om**2
        return 2.0 * (wx * c + wy * s) + (ax * s - ay * c)


NO_MOTION = HubMotion()


def _vector3(x, y, z) -> np.ndarray:
    """np.stack([x, y, z], axis=-1) of three arrays, without its overhead."""
    x, y, z = np.asarray(x), np.asarray(y), np.asarray(z)
    shape = x.shape if x.shape == y.shape == z.shape else np.broadcast_shapes(x.shape, y.shape, z.shape)
    out = np.empty(shape + (3,), np.result_type(x, y, z, float))
    out[..., 0], out[..., 1], out[..., 2] = x, y, z
    return out


@dataclass(frozen=True)
class HubLoads:
    """Hub force and moment of one rotor, non-rotating hub frame.

    Attributes
    ----------
    force : ndarray (..., 3)
        (H, Y, T): aft, right, up the shaft [N].
    moment : ndarray (..., 3)
        Moment on the hub [N m]; z is the torque reaction -direction Q.
    torque : ndarray (...)
        Shaft (drive) torque Q > 0 in the rotor's own sense; power P = Omega Q [N m].
    aerodynamic_thrust : ndarray (...)
        int F_z dr summed over the blades [N]: force z less the blades' inertia
        (equal to it over a steady periodic revolution without heave); the
        thrust of C_T and of the momentum inflow.
    """

    force: np.ndarray
    moment: np.ndarray
    torque: np.ndarray
    aerodynamic_thrust: np.ndarray

    @property
    def roll(self):
        """About the forward axis (-x_hub), right side down positive [N m]."""
        return -self.moment[..., 0]

    @property
    def pitch(self):
        """About +y_hub, nose up positive [N m]."""
        return self.moment[..., 1]

    def mirrored(self, sign) -> "HubLoads":
        """Loads of a rotor turning with ``sign`` from those of its reference (CCW) image.

        The mirror in the x-z plane flips force y and moment x and z.
        """
        s = np.asarray(sign, float)
        f, m = self.force, self.moment
        return HubLoads(_vector3(f[..., 0], s * f[..., 1], f[..., 2]),
                        _vector3(s * m[..., 0], m[..., 1], s * m[..., 2]), self.torque,
                        self.aerodynamic_thrust)


@dataclass(frozen=True)
class FlapEquation:
    """The flap equation of one rigid blade of ``rotor`` and the reduction of its loads to the hub.

    Attributes
    ----------
    rotor : Rotor
    flap : FlapProperties
        Default :func:`~tiltrotor.rotor.flapping.flap_properties` of ``rotor``.
    rotor_speed : float or ndarray (...), optional
        Omega [rad/s] in place of ``rotor.rotor_speed``: one value, or one per batch member
        (shape (...,) of the batch, broadcast against the azimuths as (..., 1)). The flap
        properties (I, S, M, e, k) do not depend on Omega; the centrifugal stiffness
        (I + e S) Omega^2 and the inertial scale I Omega^2 do, so the nondimensional
        rotating frequency nu^2 = 1 + e S/I + k/(I Omega^2) follows the speed of each member.
    """

    rotor: Rotor
    flap: FlapProperties
    rotor_speed: float | np.ndarray | None = None

    @classmethod
    def of(cls, rotor: Rotor, flap: FlapProperties | None = None, rotor_speed=None) -> "FlapEquation":
        return cls(rotor, flap_properties(rotor) if flap is None else flap, rotor_speed)

    @property
    def omega(self):
        """Omega [rad/s]: ``rotor.rotor_speed``, or ``rotor_speed`` as (..., 1) against the azimuths."""
        return self.rotor.rotor_speed if self.rotor_speed is None else _column(self.rotor_speed)

    @property
    def scale(self) -> float:
        """I_beta Omega^2 [N m], the unit of the nondimensional flap moments."""
        return self.flap.inertia * self.omega**2

    def aerodynamic_moment(self, normal, x, dx):
        """M_aero = int (r - e) F_z dr over the elements [N m], F_z (..., n_x) [N/m]."""
        r = self.rotor.radius
        return (normal * (x * r - self.flap.hinge)) @ (dx * r)

    def _structural(self, beta):
        """(I + e S) Omega^2 beta + k (beta - beta_p) [N m]."""
        fp, om2 = self.flap, self.omega**2
        return (fp.inertia + fp.hinge * fp.first_moment) * om2 * beta + fp.spring * (beta - fp.precone)

    def hub_motion_moment(self, psi, hub: HubMotion = NO_MOTION):
        """Flap moment of the hub motion on the left side [N m]: (I + e S) Omega^2 (angular forcing) + S heave."""
        fp, om = self.flap, self.omega
        out = (fp.inertia + fp.hinge * fp.first_moment) * om**2 * hub.angular_forcing(psi, om)
        if np.any(np.asarray(hub.heave) != 0.0):
            out = out + fp.first_moment * _column(hub.heave)
        return out

    def residual(self, psi, beta, beta_second, aero_moment, hub: HubMotion = NO_MOTION):
        """Left minus right side of the flap equation [N m].

        Parameters
        ----------
        psi : array_like (..., n_psi)
            Blade azimuth [rad].
        beta, beta_second : array_like (..., n_psi)
            Flap angle [rad] and d^2 beta / d psi^2 [rad].
        aero_moment : array_like (..., n_psi)
            M_aero about the hinge [N m] (:meth:`aerodynamic_moment`).
        hub : HubMotion
            Batch entries of shape (...,).

        Returns
        -------
        ndarray (..., n_psi)
            I Omega^2 beta'' + (I + e S) Omega^2 beta + k (beta - beta_p)
            + hub-motion moment - M_aero.
        """
        return (self.scale * beta_second + self._structural(beta) + self.hub_motion_moment(psi, hub)
                - aero_moment)

    def acceleration(self, psi, beta, aero_moment, hub: HubMotion = NO_MOTION):
        """beta'' = d^2 beta / d psi^2 [rad] that satisfies the flap equation (beta_tt = Omega^2 beta'')."""
        return (aero_moment - self._structural(beta) - self.hub_motion_moment(psi, hub)) / self.scale

    def hub_loads(self, loads, x, dx, psi, beta, beta_second, hub: HubMotion = NO_MOTION,
                  reduce: str = "mean") -> HubLoads:
        """Hub force and moment of the reference rotor from the blades' section loads.

        Parameters
        ----------
        loads : SectionLoads
            Of :func:`~tiltrotor.rotor.blade_element.section_loads`, shape (..., n_psi, n_x).
        x, dx : ndarray (n_x,)
            Element midpoints and widths, r/R.
        psi, beta, beta_second : array_like (..., n_psi)
            Azimuth [rad], flap angle [rad] and d^2 beta / d psi^2.
        hub : HubMotion
        reduce : {'mean', 'sum'}
            'mean': the last axis is one blade's revolution on a uniform grid,
            the loads are N_b times its mean (harmonic balance, steady
            periodic). 'sum': the last axis holds the blades at one instant.

        Returns
        -------
        HubLoads
            Of the reference (counter-clockwise) rotor; mirror with
            :meth:`HubLoads.mirrored` for a clockwise one.
        """
        fp, r = self.flap, self.rotor
        om = self.omega
        om2 = om**2
        dr, rad = dx * r.radius, x * r.radius
        fz = loads.normal @ dr
        inertial = fp.first_moment * om2 * beta_second + (fp.hinge * fp.mass + fp.first_moment) * om2 * \
            hub.angular_forcing(psi, om)
        if np.any(np.asarray(hub.heave) != 0.0):
            inertial = inertial + fp.mass * _column(hub.heave)
        shear = fz - inertial
        flap_moment = fp.spring * (beta - fp.precone) + fp.hinge * shear
        c, s = harmonic_trig(psi, 1)
        fr, dip = loads.radial @ dr, loads.inplane_drag @ dr
        if reduce == "mean":
            n = r.blades

            def total(v):
                return n * (np.add.reduce(v, -1) / v.shape[-1])     # N_b times the mean
        elif reduce == "sum":
            def total(v):
                return v.sum(-1)
        else:
            raise ValueError(f"reduce must be 'mean' or 'sum', not {reduce!r}")
        torque = total((loads.inplane_drag * rad) @ dr)
        force = _vector3(total(fr * c + dip * s), total(fr * s - dip * c), total(shear))
        moment = _vector3(total(flap_moment * s), -total(flap_moment * c), -torque)
        return HubLoads(force, moment, torque, total(fz))


__all__ = ["FlapEquation", "HubMotion", "HubLoads", "NO_MOTION"]
