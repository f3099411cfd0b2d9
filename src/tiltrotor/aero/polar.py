"""Analytic airfoil section polar.

The section lift is linear in angle of attack up to the maximum lift
coefficient, with an optional Prandtl-Glauert factor; beyond it either the lift
holds at its maximum ('clip', the crude model that keeps the seed's no-stall
reading when c_l,max is out of reach) or it falls to the flat-plate lift
('drop', the default of the model file):

    cl_lin = a (alpha - alpha_0) / beta,   beta = sqrt(1 - M^2)  (M clipped at ``MACH_CLIP``)
    clip:  cl = clip(cl_lin, -cl_max, cl_max)
    drop:  cl = (1 - w) clip(cl_lin, -cl_max, cl_max) + w sin(2 (alpha - alpha_0)),
           w = min(e / dalpha, 1),  e = |alpha - alpha_0| - cl_max beta / a  (angle past stall, >= 0)
    cd = d0 + d1 alpha + d2 alpha^2  [+ w 2 sin^2(alpha - alpha_0)]  [+ 20 (|M| - M_cr)^4, |M| > M_cr]

The post-stall lift and drag are those of a flat plate, normal force 2 sin(alpha)
(lift sin 2 alpha, drag 2 sin^2 alpha; Leishman, *Principles of Helicopter
Aerodynamics*, 2nd ed., §7.7 and §7.10 on the airfoil characteristics at high
angles of attack), reached linearly over ``post_stall_width`` past the stall
angle. The drag rise above the critical Mach number is Lock's fourth-power law
with M_cr = M_dd - (0.1/80)^(1/3), so that dc_d/dM = 0.1 at the drag-divergence
Mach number M_dd (Leishman §7.6 on drag divergence of rotor airfoils; the same
law as used with Korn's equation M_dd = kappa_A - t/c - c_l/10 to estimate M_dd).

References: Leishman, *Principles of Helicopter Aerodynamics*, 2nd ed., §7.3
(linear lift, quadratic drag) and §7.6 (Prandtl-Glauert).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

MACH_CLIP = 0.95  # Prandtl-Glauert is singular at M = 1; clip below it


@dataclass(frozen=True)
class LinearPolar:
    """Linear lift, polynomial drag, stall clipping, optional Prandtl-Glauert.

    Attributes
    ----------
    lift_slope : float
        Section lift-curve slope a [1/rad].
    zero_lift_angle : float
        alpha_0 [rad].
    drag_coefficients : tuple of float
        (d0, d1, d2): cd = d0 + d1 alpha + d2 alpha^2, alpha in rad.
    max_lift_coefficient : float
        Stall: the linear lift ends at +/- this value.
    prandtl_glauert : bool
        Divide the lift by sqrt(1 - M^2).
    stall : {'clip', 'drop'}
        Beyond c_l,max the lift holds there ('clip') or falls to the flat-plate lift ('drop').
    post_stall_width : float
        Angle past stall over which 'drop' reaches the flat plate [rad].
    drag_divergence_mach : float or None
        M_dd of the fourth-power compressibility drag rise; None: no drag rise.
    """

    lift_slope: float = 2 * np.pi
    zero_lift_angle: float = 0.0
    drag_coefficients: tuple[float, float, float] = (0.01, 0.0, 0.0)
    max_lift_coefficient: float = 1.4
    prandtl_glauert: bool = False
    stall: str = "clip"
    post_stall_width: float = float(np.radians(8.0))
    drag_divergence_mach: float | None = None

    def _post_stall(self, alpha_e, raw, clipped, beta, mach, mach_derivative=True):
        """Blend weight w, its alpha and Mach derivatives, and the flat-plate lift and drag (module docstring).

        Without ``mach_derivative`` the Mach derivative of w is None (not computed).
        """
        cmax, a = self.max_lift_coefficient, self.lift_slope
        e = np.abs(alpha_e) - cmax * beta / a
        ramp = (e > 0.0) & (e < self.post_stall_width)
        w = np.clip(e / self.post_stall_width, 0.0, 1.0)
        w_alpha = np.where(ramp, np.sign(alpha_e) / self.post_stall_width, 0.0)
        if not mach_derivative:
            return w, w_alpha, None, np.sin(2.0 * alpha_e), 2.0 * np.sin(alpha_e) ** 2
        if self.prandtl_glauert:
            m = np.minimum(np.abs(mach), MACH_CLIP)
            dbeta = np.where(np.abs(mach) < MACH_CLIP, -np.sign(mach) * m / beta, 0.0)
        else:
            dbeta = np.zeros(np.shape(alpha_e))
        w_mach = np.where(ramp, -cmax * dbeta / a / self.post_stall_width, 0.0)
        return w, w_alpha, w_mach, np.sin(2.0 * alpha_e), 2.0 * np.sin(alpha_e) ** 2

    def _drag_rise(self, mach):
        """Lock's fourth-power drag rise and its Mach derivative (module docstring)."""
        if self.drag_divergence_mach is None:
            return 0.0, 0.0
        m_cr = self.drag_divergence_mach - (0.1 / 80.0) ** (1.0 / 3.0)
        over = np.maximum(np.abs(mach) - m_cr, 0.0)
        return 20.0 * over**4, 80.0 * over**3 * np.sign(mach)

    def lift_drag(self, alpha, mach=0.0):
        """Section lift and drag coefficients.

        Parameters
        ----------
        alpha : array_like
            Angle of attack [rad], measured from the chord line.
        mach : array_like
            Section Mach number [-]; broadcast against ``alpha``.

        Returns
        -------
        cl, cd : ndarray
            Lift and drag coefficients [-] with the broadcast shape.
        """
        if self.stall != "clip" or self.drag_divergence_mach is not None:
            return self._values(alpha, mach)
        alpha = np.asarray(alpha, dtype=float)
        cl = self.lift_slope * (alpha - self.zero_lift_angle)
        if self.prandtl_glauert:
            m = np.minimum(np.abs(np.asarray(mach, dtype=float)), MACH_CLIP)
            cl = cl / np.sqrt(1.0 - m * m)
        cmax = self.max_lift_coefficient
        cl = np.minimum(np.maximum(cl, -cmax), cmax)   # np.clip, without its overhead on small arrays
        d0, d1, d2 = self.drag_coefficients
        cd = d0 + d1 * alpha + d2 * alpha * alpha
        return cl, (cd if cd.shape == cl.shape else np.broadcast_to(cd, cl.shape))

    def _values(self, alpha, mach):
        """(cl, cd) of :meth:`lift_drag_derivatives` without the derivatives (the same operations, in its order)."""
        alpha, mach = np.asarray(alpha, dtype=float), np.asarray(mach, dtype=float)
        if alpha.shape != mach.shape:
            alpha, mach = np.broadcast_arrays(alpha, mach)
        alpha_e = alpha - self.zero_lift_angle
        raw = self.lift_slope * alpha_e
        cmax, a = self.max_lift_coefficient, self.lift_slope
        if self.prandtl_glauert:
            m = np.minimum(np.abs(mach), MACH_CLIP)
            beta = np.sqrt(1.0 - m * m)
            raw = raw / beta
            edge = cmax * beta / a
        else:
            edge = cmax * 1.0 / a                         # beta = 1
        cl = np.minimum(np.maximum(raw, -cmax), cmax)     # np.clip, without its overhead on small arrays
        d0, d1, d2 = self.drag_coefficients
        cd = d0 + d1 * alpha + d2 * alpha * alpha
        if self.stall == "drop":
            w = np.minimum(np.maximum((np.abs(alpha_e) - edge) / self.post_stall_width, 0.0), 1.0)
            past = w > 0.0           # the blend only where past stall (w = 0 leaves cl and cd bit for bit)
            if past.all() or cl.ndim == 0:
                cl = (1.0 - w) * cl + w * np.sin(2.0 * alpha_e)
                cd = cd + w * (2.0 * np.sin(alpha_e) ** 2)
            elif past.any():
                w, ae = w[past], alpha_e[past]
                cl, cd = cl.copy(), np.array(cd, copy=True)
                cl[past] = (1.0 - w) * cl[past] + w * np.sin(2.0 * ae)
                cd[past] = cd[past] + w * (2.0 * np.sin(ae) ** 2)
        rise, _ = self._drag_rise(mach)
        return cl, cd + rise

    def lift_drag_derivatives(self, alpha, mach=0.0):
        """Lift and drag coefficients and their exact partial derivatives.

        The derivatives are those of :meth:`lift_drag` itself: the lift slope
        vanishes where the lift is clipped at ``max_lift_coefficient`` and the
        Mach derivative of the Prandtl-Glauert factor vanishes above
        ``MACH_CLIP`` (d/dM of (1 - M^2)^(-1/2) = M (1 - M^2)^(-3/2),
        Leishman §7.6).

        Parameters
        ----------
        alpha : array_like
            Angle of attack [rad].
        mach : array_like
            Section Mach number [-].

        Returns
        -------
        cl, cd, cl_alpha, cd_alpha, cl_mach, cd_mach : ndarray
            Coefficients [-], derivatives per rad [1/rad] and per unit Mach
            number [-], with the broadcast shape of ``alpha`` and ``mach``.
        """
        alpha, mach = np.broadcast_arrays(np.asarray(alpha, dtype=float), np.asarray(mach, dtype=float))
        alpha_e = alpha - self.zero_lift_angle
        raw = self.lift_slope * alpha_e
        slope = np.full(alpha.shape, float(self.lift_slope))
        cl_mach = np.zeros(alpha.shape)
        beta = np.ones(alpha.shape)
        if self.prandtl_glauert:
            m = np.minimum(np.abs(mach), MACH_CLIP)
            beta = np.sqrt(1.0 - m * m)
            raw, slope = raw / beta, slope / beta
            cl_mach = np.where(np.abs(mach) < MACH_CLIP, raw * np.sign(mach) * m / (1.0 - m * m), 0.0)
        cmax = self.max_lift_coefficient
        free = np.abs(raw) < cmax
        cl = np.clip(raw, -cmax, cmax)
        cl_alpha, cl_mach = np.where(free, slope, 0.0), np.where(free, cl_mach, 0.0)
        d0, d1, d2 = self.drag_coefficients
        cd = d0 + d1 * alpha + d2 * alpha * alpha
        cd_alpha, cd_mach = d1 + 2.0 * d2 * alpha, np.zeros(alpha.shape)
        if self.stall == "drop":
            w, w_a, w_m, cl_fp, cd_fp = self._post_stall(alpha_e, raw, cl, beta, mach)
            gap = cl_fp - cl
            cl_alpha = (1.0 - w) * cl_alpha + w * 2.0 * np.cos(2.0 * alpha_e) + w_a * gap
            cl_mach = (1.0 - w) * cl_mach + w_m * gap
            cl = (1.0 - w) * cl + w * cl_fp
            cd_alpha = cd_alpha + w * 2.0 * np.sin(2.0 * alpha_e) + w_a * cd_fp
            cd_mach = cd_mach + w_m * cd_fp
            cd = cd + w * cd_fp
        rise, rise_m = self._drag_rise(mach)
        return cl, cd + rise, cl_alpha, cd_alpha, cl_mach, cd_mach + rise_m

    def lift_drag_alpha_derivatives(self, alpha, mach=0.0):
        """Lift and drag coefficients and their angle-of-attack derivatives only.

        The first four results of :meth:`lift_drag_derivatives`, by the same operations (the
        same values bit for bit), without the Mach derivatives: what a pitch-only linearisation
        (a collective trim) needs.

        Parameters
        ----------
        alpha : array_like
            Angle of attack [rad].
        mach : array_like
            Section Mach number [-].

        Returns
        -------
        cl, cd, cl_alpha, cd_alpha : ndarray
            Coefficients [-] and derivatives per rad [1/rad], with the broadcast shape of
            ``alpha`` and ``mach``.
        """
        alpha, mach = np.broadcast_arrays(np.asarray(alpha, dtype=float), np.asarray(mach, dtype=float))
        alpha_e = alpha - self.zero_lift_angle
        raw = self.lift_slope * alpha_e
        slope = float(self.lift_slope)
        beta = np.ones(alpha.shape) if self.stall == "drop" else 1.0
        if self.prandtl_glauert:
            m = np.minimum(np.abs(mach), MACH_CLIP)
            beta = np.sqrt(1.0 - m * m)
            raw, slope = raw / beta, slope / beta
        cmax = self.max_lift_coefficient
        cl = np.clip(raw, -cmax, cmax)
        cl_alpha = np.where(np.abs(raw) < cmax, slope, 0.0)
        d0, d1, d2 = self.drag_coefficients
        cd = d0 + d1 * alpha + d2 * alpha * alpha
        cd_alpha = d1 + 2.0 * d2 * alpha
        if self.stall == "drop":
            w, w_a, _, cl_fp, cd_fp = self._post_stall(alpha_e, raw, cl, beta, mach, mach_derivative=False)
            cl_alpha = (1.0 - w) * cl_alpha + w * 2.0 * np.cos(2.0 * alpha_e) + w_a * (cl_fp - cl)
            cl = (1.0 - w) * cl + w * cl_fp
            cd_alpha = cd_alpha + w * 2.0 * np.sin(2.0 * alpha_e) + w_a * cd_fp
            cd = cd + w * cd_fp
        rise, _ = self._drag_rise(mach)
        return cl, cd + rise, cl_alpha, np.broadcast_to(cd_alpha, cl.shape)

    def moment(self, alpha, mach=0.0):
        """Section moment coefficient about the quarter chord [-]: zero here."""
        return np.zeros(np.broadcast(np.asarray(alpha), np.asarray(mach)).shape)
