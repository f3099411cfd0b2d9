"""Blade element momentum theory (BEMT) for a rotor in hover and axial climb.

Each annulus balances the blade-element thrust against the momentum-theory
thrust of that annulus (Leishman, *Principles of Helicopter Aerodynamics*,
2nd ed., §3.2; Johnson, *Rotorcraft Aeromechanics*, §7.3):

    (sigma(x)/2) u^2 (cl cos(phi) - cd sin(phi)) = 4 F x |lambda| lambda_i

with lambda = lambda_ext + lambda_i the total inflow ratio (positive down
through the disk), lambda_ext the climb ratio V_c/(Omega R) plus any wake of
another rotor (coaxial lower rotor), phi = atan2(lambda, x) the full inflow
angle, u^2 = x^2 + lambda^2 and F Prandtl's loss factor. Swirl is neglected.
The root is found per element by a bracketed root solve (ITP: regula falsi
with bisection's worst case; the residual falls monotonically through it),
vectorised over collectives x elements.

The small-angle option (phi = lambda/x, u = x, cos(phi) = 1) reproduces the
textbook closed form lambda(x) = (sigma a/16)[sqrt(1 + 32 theta x/(sigma a)) - 1]
(Leishman eq. 3.63) exactly and exists for verification.

Coefficients use one disk: C_T = T/(rho pi R^2 (Omega R)^2),
C_Q = Q/(rho pi R^2 (Omega R)^2 R) = C_P.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from tiltrotor.aero.section import section_forces
from tiltrotor.numerics import anderson_bjorck_root, itp_root
from tiltrotor.rotor.geometry import Rotor, radial_stations

LAMBDA_MAX = 2.5   # upper bracket of the induced inflow ratio
LAMBDA_MIN = -0.5  # lower bracket in hover (upwash through a negatively loaded annulus)
GUESS_WIDTH = 2e-3  # half-width of the bracket about a guess of lambda_i (solve_axial_bemt ``initial``)


@dataclass(frozen=True)
class AxialBEMTSolution:
    """Converged annulus solution for a batch of collectives.

    Arrays of spanwise quantities have shape (n_points, n_elements); totals
    have shape (n_points,). All ratios are to Omega R; angles in rad.

    Attributes
    ----------
    x, dx : ndarray (n_elements,)
        Element midpoints and widths, fraction of R.
    collective : ndarray (n_points,)
        Pitch of the twist line at the rotation axis [rad].
    inflow, induced : ndarray
        Total lambda and induced lambda_i [-].
    inflow_angle, alpha, cl, cd, mach, loss : ndarray
        phi [rad], angle of attack [rad], section coefficients, Mach, F.
    thrust_gradient, torque_gradient : ndarray
        dC_T/dx and dC_Q/dx [-].
    valid : ndarray of bool
        True where the annulus balance was bracketed and solved.
    turbulent_wake : ndarray of bool
        Elements loaded past the momentum-theory limit (negative thrust with
        lambda_i < -lambda_ext/2), solved on the extended branch of
        :func:`momentum_flux`.
    """

    x: np.ndarray
    dx: np.ndarray
    collective: np.ndarray
    inflow: np.ndarray
    induced: np.ndarray
    inflow_angle: np.ndarray
    alpha: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    mach: np.ndarray
    loss: np.ndarray
    thrust_gradient: np.ndarray
    torque_gradient: np.ndarray
    induced_torque_gradient: np.ndarray
    valid: np.ndarray
    turbulent_wake: np.ndarray

    @property
    def thrust_coefficient(self) -> np.ndarray:
        """C_T [-] of one rotor on its own disk."""
        return self.thrust_gradient @ self.dx

    @property
    def torque_coefficient(self) -> np.ndarray:
        """C_Q = C_P [-]."""
        return self.torque_gradient @ self.dx

    @property
    def induced_power_coefficient(self) -> np.ndarray:
        """Part of C_P from the lift tilted by the inflow angle [-]."""
        return self.induced_torque_gradient @ self.dx

    @property
    def profile_power_coefficient(self) -> np.ndarray:
        """Part of C_P from section drag [-]."""
        return self.torque_coefficient - self.induced_power_coefficient


def momentum_flux(induced, external):
    """Annulus momentum flux lambda_i |lambda| per unit 4 x dx, extended past its minimum.

    For lambda_i >= -lambda_ext/2 this is lambda_i (lambda_ext + lambda_i), the
    classic annulus momentum balance (normal working and windmill states). Below,
    where the far wake would reverse and momentum theory fails (turbulent-wake
    state), it continues as -lambda_ext^2/4 - (lambda_i + lambda_ext/2)^2, which
    keeps the balance monotonic and C^1 (in the spirit of Glauert's empirical
    extension; Leishman, 2nd ed., §2.14). Such elements are reported in
    ``AxialBEMTSolution.turbulent_wake``. With lambda_ext = 0 the two branches
    are lambda_i |lambda_i|.
    """
    half = 0.5 * external
    normal = induced * (external + induced)
    extended = -half * half - (induced + half) ** 2
    return np.where(induced >= -half, normal, extended)


def prandtl_loss(x, phi, blades: int, root_cutout: float, tip: bool = True, root: bool = False):
    """Prandtl's tip (and root) loss factor F in [0, 1].

    F = (2/pi) arccos(exp(-f)), f = (N_b/2)(1 - x)/(x |sin phi|) at the tip and
    f = (N_b/2)(x - x_0)/(x_0 |sin phi|) at the root cutout x_0
    (Leishman, 2nd ed., eq. 3.126; the root form as in Glauert/AeroDyn).

    Parameters
    ----------
    x : array_like
        Nondimensional radius [-].
    phi : array_like
        Inflow angle [rad].
    blades : int
    root_cutout : float
        x_0 [-].
    """
    s = np.maximum(np.abs(np.sin(phi)), 1e-9)
    if tip:                  # (2/pi) arccos(...): as 1 * (2/pi) * arccos(...), bit for bit
        f = 0.5 * blades * (1.0 - x) / (x * s)
        loss = (2.0 / np.pi) * np.arccos(np.exp(-np.minimum(f, 50.0)))
    else:
        loss = np.ones(np.broadcast(x, phi).shape)
    if root and root_cutout > 0.0:
        f = 0.5 * blades * (x - root_cutout) / (root_cutout * s)
        loss = loss * (2.0 / np.pi) * np.arccos(np.exp(-np.minimum(f, 50.0)))
    return loss


def solve_axial_bemt(
    rotor: Rotor,
    collective,
    climb_ratio=0.0,
    *,
    external_inflow=None,
    elements: int = 50,
    spacing: str = "cosine",
    speed_of_sound: float = 340.294,
    small_angle: bool = False,
    tip_loss: bool | None = None,
    iterations: int = 52,
    initial=None,
    initial_width=None,
    root_method: str = "itp",
) -> AxialBEMTSolution:
    """Annulus BEMT of one rotor in hover or axial climb, batched over collectives.

    Parameters
    ----------
    rotor : Rotor
    collective : array_like, shape (n_points,)
        Pitch of the twist line at the rotation axis [rad].
    climb_ratio : float or array_like (n_points,)
        V_c / (Omega R) >= 0, free stream along the axis, down through the disk.
    external_inflow : array_like, optional
        Extra axial inflow ratio at each element, shape (n_elements,) or
        (n_points, n_elements): the upper rotor's wake at a coaxial lower rotor.
    elements : int
        Number of blade elements.
    spacing : {'cosine', 'uniform'}
    speed_of_sound : float
        [m/s], for the section Mach number.
    small_angle : bool
        Small-angle inflow (phi = lambda/x, u = x); for verification only.
    tip_loss : bool, optional
        Override the rotor's Prandtl tip-loss setting (None: use the rotor's).
    iterations : int
        Accuracy of the root as that many bisection halvings of the bracket: the
        root is found by the bracketed ITP method (:func:`tiltrotor.numerics.itp_root`,
        superlinear, 8-12 residual evaluations instead of 52).
    initial : array_like (n_points, n_elements), optional
        A guess of the induced inflow lambda_i (a previous solution nearby: the
        coaxial fixed point's last pass). Where lambda_i -/+ :data:`GUESS_WIDTH`
        brackets the root that narrower bracket is solved (fewer evaluations,
        the same root to the same accuracy); elsewhere a bracket about the secant
        root of its two ends (:func:`_rebracket`), the full one's end on a side
        no evaluated point lies.
    initial_width : float or array_like, optional
        Half-width of that bracket about ``initial`` (broadcast to (n_points,
        n_elements), e.g. (n_points, 1)); default :data:`GUESS_WIDTH`. A width
        that does not bracket the root costs the full bracket, never accuracy.
    root_method : {'itp', 'anderson-bjorck'}
        Root solve of the brackets about ``initial``: ITP, or regula falsi with
        the Anderson-Bjorck end scaling finished by ITP
        (:func:`tiltrotor.numerics.anderson_bjorck_root`; fewer evaluations from
        a close guess, the same final bracket width). The full bracket is
        always solved by ITP.

    Returns
    -------
    AxialBEMTSolution
    """
    theta0, x, dx, ext, blade, lam_i, bracketed = annulus_roots(
        rotor, collective, climb_ratio, external_inflow, elements=elements, spacing=spacing,
        speed_of_sound=speed_of_sound, small_angle=small_angle, tip_loss=tip_loss, iterations=iterations,
        initial=initial, initial_width=initial_width, root_method=root_method)
    return _solution(blade.evaluate(ext + lam_i), x, dx, theta0, lam_i, bracketed, lam_i < -0.5 * ext)


def annulus_roots(rotor: Rotor, collective, climb_ratio=0.0, external_inflow=None, *, elements: int = 50,
                  spacing: str = "cosine", speed_of_sound: float = 340.294, small_angle: bool = False,
                  tip_loss: bool | None = None, iterations: int = 52, initial=None, initial_width=None,
                  root_method: str = "itp"):
    """The annulus roots of :func:`solve_axial_bemt` without its final section evaluation.

    Arguments as :func:`solve_axial_bemt`. For a caller that needs only the induced inflow of
    most solves (the coaxial fixed point's passes) and forms the solution of the last one with
    :func:`solution_at`.

    Returns
    -------
    theta0 (n_points, 1), x, dx (n_elements,), ext (n_points, n_elements), blade sections,
    induced inflow lambda_i and bracketed (n_points, n_elements)
    """
    theta0, x, dx, ext = _setup(rotor, collective, climb_ratio, external_inflow, elements, spacing)
    blade = _BladeSections(rotor, x, theta0 + rotor.twist(x), speed_of_sound, small_angle,
                           rotor.tip_loss == "prandtl" if tip_loss is None else tip_loss)
    residual = _Residual(blade, ext)
    lo = LAMBDA_MIN - 0.5 * ext
    hi = np.full_like(lo, LAMBDA_MAX)
    xtol = (hi - lo) * 2.0**-iterations
    f_lo = f_hi = None
    if initial is not None:
        guess = np.broadcast_to(np.asarray(initial, float), lo.shape)
        half = GUESS_WIDTH if initial_width is None else np.asarray(initial_width, float)
        g_lo = np.clip(guess - half, lo, hi)
        g_hi = np.clip(guess + half, lo, hi)
        r_lo, r_hi = residual(np.stack((g_lo, g_hi)))       # both ends in one evaluation
        miss = np.flatnonzero(~((r_lo >= 0.0) & (r_hi <= 0.0)))
        if miss.size:              # where the guess does not bracket the root: a bracket near it
            _rebracket(residual, miss, lo, hi, g_lo, g_hi, r_lo, r_hi)
        lo, hi, f_lo, f_hi = g_lo, g_hi, r_lo, r_hi
    if initial is not None and root_method == "anderson-bjorck":
        lam_i, bracketed, _ = anderson_bjorck_root(residual, lo, hi, xtol, f_lo, f_hi)
    else:
        lam_i, bracketed, _ = itp_root(residual, lo, hi, xtol, f_lo, f_hi)
    return theta0, x, dx, ext, blade, lam_i, bracketed


def _rebracket(residual, miss, lo, hi, a, b, fa, fb) -> None:
    """Brackets, in place in ``a``, ``b`` (residuals ``fa``, ``fb``), of the annuli ``miss`` whose guess missed.

    The residual falls through its root, so of the points evaluated the highest with a residual
    >= 0 and the next one above it with a residual <= 0 bracket it: the guess's two ends, and
    two about their secant's root (half-width that of the guess bracket plus a tenth of the
    secant's step), then the full bracket's end (``lo``, ``hi``) on a side where none of them
    lies. The root of a bracket is its own, so only the evaluations a miss costs depend on this.
    """
    flat = (a.reshape(-1), b.reshape(-1), fa.reshape(-1), fb.reshape(-1))
    ga, gb, ra, rb = (v[miss] for v in flat)
    full_lo, full_hi = lo.reshape(-1)[miss], hi.reshape(-1)[miss]
    dr, dg = rb - ra, gb - ga
    secant = (dr < 0.0) & (dg > 0.0)
    mid = 0.5 * (ga + gb)
    root = np.where(secant, ga - ra * dg / np.where(secant, dr, -1.0), mid)
    half = 0.5 * dg + 0.1 * np.abs(root - mid)
    c_lo = np.clip(root - half, full_lo, full_hi)
    c_hi = np.clip(root + half, full_lo, full_hi)
    r_c = residual.at(np.concatenate((c_lo, c_hi)), np.concatenate((miss, miss)))
    points, res = np.stack((ga, gb, c_lo, c_hi)), np.stack((ra, rb, r_c[:miss.size], r_c[miss.size:]))
    cols = np.arange(miss.size)
    below = np.where(res >= 0.0, points, -np.inf)
    k = np.argmax(below, axis=0)
    new_a, new_fa = below[k, cols], res[k, cols]
    above = np.where((res <= 0.0) & (points >= new_a), points, np.inf)
    k = np.argmin(above, axis=0)
    new_b, new_fb = above[k, cols], res[k, cols]
    need_a, need_b = np.flatnonzero(~np.isfinite(new_a)), np.flatnonzero(~np.isfinite(new_b))
    if need_a.size or need_b.size:     # the full bracket's end on the side no point lies
        new_a[need_a], new_b[need_b] = full_lo[need_a], full_hi[need_b]
        r_end = residual.at(np.concatenate((new_a[need_a], new_b[need_b])),
                            np.concatenate((miss[need_a], miss[need_b])))
        new_fa[need_a], new_fb[need_b] = r_end[:need_a.size], r_end[need_a.size:]
    for v, new in zip(flat, (new_a, new_b, new_fa, new_fb)):
        v[miss] = new


def solution_at(rotor: Rotor, collective, climb_ratio, external_inflow, induced, valid, *, elements: int = 50,
                spacing: str = "cosine", speed_of_sound: float = 340.294, small_angle: bool = False,
                tip_loss: bool | None = None, **_root_options) -> AxialBEMTSolution:
    """The :class:`AxialBEMTSolution` at given induced inflows (roots from :func:`annulus_roots`).

    The same section evaluation as the end of :func:`solve_axial_bemt` (the arguments as there;
    the root solve's options are ignored), for rows collected from several :func:`annulus_roots`
    calls. ``valid``: their ``bracketed``.
    """
    theta0, x, dx, ext = _setup(rotor, collective, climb_ratio, external_inflow, elements, spacing)
    blade = _BladeSections(rotor, x, theta0 + rotor.twist(x), speed_of_sound, small_angle,
                           rotor.tip_loss == "prandtl" if tip_loss is None else tip_loss)
    lam_i = np.asarray(induced, float)
    return _solution(blade.evaluate(ext + lam_i), x, dx, theta0, lam_i, valid, lam_i < -0.5 * ext)


class _Residual:
    """The annulus balance g(lambda_i) = dC_T/dx - 4 F x lambda_i |lambda| of one batch (module docstring).

    Called on arrays broadcasting with the batch (n_points, n_elements); ``at(lam_i, index)``
    evaluates only the flat indices ``index`` of the batch (the root solves' unconverged elements).
    """

    def __init__(self, blade, ext):
        self.blade, self.ext = blade, ext
        self._flat = None

    def __call__(self, lam_i):
        thrust, loss = self.blade.thrust_and_loss(self.ext + lam_i)
        return thrust - 4.0 * loss * self.blade.x * momentum_flux(lam_i, self.ext)

    def at(self, lam_i, index):
        if self._flat is None:
            b, shape = self.blade, self.ext.shape
            self._flat = tuple(np.broadcast_to(v, shape).ravel() for v in
                               (b.x, b.pitch, b.rotor.local_solidity(b.x), b.lifting(), self.ext))
        x, pitch, sigma, lifting, ext = (v[index] for v in self._flat)
        sub = replace(self.blade, x=x, pitch=pitch, sigma=sigma, lift_weight=lifting)
        thrust, loss = sub.thrust_and_loss(ext + lam_i)
        return thrust - 4.0 * loss * x * momentum_flux(lam_i, ext)


def solve_axial_bet(
    rotor: Rotor,
    collective,
    climb_ratio=0.0,
    inflow=None,
    *,
    elements: int = 50,
    spacing: str = "cosine",
    speed_of_sound: float = 340.294,
    tol: float = 1e-12,
    max_iter: int = 200,
) -> AxialBEMTSolution:
    """Blade-element theory with one global inflow model, hover and axial climb.

    The inflow is lambda = lambda_c + lambda_i0 over the whole disk, with
    lambda_i0 from the inflow model at the rotor's C_T (uniform momentum by
    default; in axial flow every model of :mod:`tiltrotor.rotor.inflow` is
    uniform). Tip loss cannot act per annulus here: 'prandtl' becomes
    Prandtl's tip-loss factor B = 1 - sqrt(2 C_T)/N_b (Leishman, 2nd ed.,
    eq. 3.137), lift vanishing outboard of x = B. A cross-check of the
    annulus BEMT, identical to it for an ideally twisted rotor.

    Parameters
    ----------
    rotor : Rotor
    collective : array_like (n_points,)
        Pitch of the twist line at the axis [rad].
    climb_ratio : float
        V_c/(Omega R) >= 0.
    inflow : InflowModel, optional
        Default :class:`~tiltrotor.rotor.inflow.UniformInflow`.
    tol, max_iter :
        Fixed-point tolerance on lambda_i0 and iteration limit.

    Raises
    ------
    ConvergenceError
        When the fixed point does not converge.
    """
    from tiltrotor.errors import ConvergenceError
    from tiltrotor.rotor.inflow import UniformInflow

    model = UniformInflow() if inflow is None else inflow
    theta0, x, dx, ext = _setup(rotor, collective, climb_ratio, None, elements, spacing)
    climb = ext[:, :1]
    prandtl = rotor.tip_loss == "prandtl"
    lam_i = np.full_like(climb, 0.05)
    ct = np.zeros(theta0.shape[0])
    for iteration in range(1, max_iter + 1):
        end = 1.0 - np.sqrt(2.0 * np.maximum(ct, 0.0))[:, None] / rotor.blades if prandtl else 1.0
        blade = _BladeSections(rotor, x, theta0 + rotor.twist(x), speed_of_sound, False, False, end)
        sec = blade.evaluate(np.broadcast_to(climb + lam_i, (theta0.shape[0], x.size)))
        ct = sec.thrust_gradient @ dx
        new = np.asarray(model.solve(ct, 0.0, climb[:, 0]).induced, float).reshape(-1, 1)
        change = np.max(np.abs(new - lam_i))
        lam_i = 0.5 * (lam_i + new)
        if change < tol:
            break
    else:
        raise ConvergenceError("uniform-inflow blade-element theory", residuals={"lambda_i change": change},
                               last_iterate={"lambda_i0": float(lam_i.max())}, iterations=max_iter)
    lam_i = np.broadcast_to(lam_i, sec.inflow.shape)
    return _solution(sec, x, dx, theta0, lam_i, np.ones(lam_i.shape, bool), np.zeros(lam_i.shape, bool))


def _setup(rotor, collective, climb_ratio, external_inflow, elements, spacing):
    theta0 = np.atleast_1d(np.asarray(collective, float))[:, None]
    x, dx = radial_stations(rotor.root_cutout, elements, spacing)
    climb = np.atleast_1d(np.asarray(climb_ratio, float))
    if np.any(climb < 0.0):
        raise ValueError("climb_ratio must be >= 0 (axial descent is outside annulus momentum theory)")
    ext = climb[:, None] + (0.0 if external_inflow is None else np.asarray(external_inflow, float))
    return theta0, x, dx, np.broadcast_to(ext, (theta0.shape[0], x.size))


@dataclass(frozen=True)
class _Sections:
    inflow: np.ndarray
    inflow_angle: np.ndarray
    alpha: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    mach: np.ndarray
    loss: np.ndarray
    lift_term: np.ndarray       # (sigma/2) u^2 cl
    drag_term: np.ndarray       # (sigma/2) u^2 cd
    thrust_gradient: np.ndarray  # dC_T/dx = lift_term cos(phi) - drag_term sin(phi)
    inplane_term: np.ndarray     # lift_term sin(phi) + drag_term cos(phi) (dC_Q/dx over x)


@dataclass(frozen=True)
class _BladeSections:
    """Section aerodynamics of a blade at given pitch, for any inflow ratio."""

    rotor: Rotor
    x: np.ndarray
    pitch: np.ndarray
    speed_of_sound: float
    small_angle: bool
    prandtl: bool
    lift_end: float | np.ndarray = 1.0
    sigma: np.ndarray | None = None     # local solidity at ``x`` (default: the rotor's, computed)
    lift_weight: np.ndarray | None = None   # :meth:`lifting` at ``x`` (default: computed)

    def lifting(self) -> np.ndarray:
        """1 at the stations that lift (inboard of a tip-loss radius), 0 elsewhere."""
        if self.lift_weight is not None:
            return self.lift_weight
        end = float(self.rotor.tip_loss) if isinstance(self.rotor.tip_loss, float) else self.lift_end
        return np.where(self.x <= end, 1.0, 0.0)

    def thrust_and_loss(self, lam):
        """dC_T/dx and the loss factor F of :meth:`evaluate` at ``lam`` (its operations, nothing else)."""
        if self.small_angle:
            sec = self.evaluate(lam)
            return sec.thrust_gradient, sec.loss
        r, x = self.rotor, self.x
        sigma = r.local_solidity(x) if self.sigma is None else self.sigma
        sec = section_forces(x, lam, self.pitch, 1.0, 1.0, self.speed_of_sound / r.tip_speed, r.airfoil,
                             lift_factor=self.lifting())
        return sigma * sec.normal, prandtl_loss(x, sec.phi, r.blades, r.root_cutout, self.prandtl, r.root_loss)

    def evaluate(self, lam) -> _Sections:
        """Sections at the inflow ratio ``lam`` (velocities over Omega R, so chord -> local solidity).

        The exact-angle path is the project's one section model
        (:func:`tiltrotor.aero.section.section_forces`, U_T = x, U_P = lambda,
        unit density and chord, speed of sound over Omega R); the small-angle
        path keeps the hover BEMT's own closed-form approximation
        (phi = lambda / x, U^2 = x^2; Leishman eq. 3.47 ff.) for verification.
        """
        r, x = self.rotor, self.x
        lifting = self.lifting()
        sigma = r.local_solidity(x) if self.sigma is None else self.sigma
        if self.small_angle:
            phi = lam / x
            u2, cphi, sphi = np.broadcast_to(x * x, lam.shape), np.ones_like(lam), phi
            f = 0.5 * r.blades * (1 - x) / np.maximum(np.abs(lam), 1e-9)
            loss = (2 / np.pi) * np.arccos(np.exp(-np.minimum(f, 50.0))) if self.prandtl else np.ones_like(lam)
            alpha = self.pitch - phi
            mach = np.sqrt(u2) * r.tip_speed / self.speed_of_sound
            cl, cd = r.airfoil.lift_drag(alpha, mach)
            cl = cl * lifting
            lift, drag = 0.5 * sigma * u2 * cl, 0.5 * sigma * u2 * cd
            return _Sections(lam, phi, alpha, cl, np.broadcast_to(cd, lam.shape), mach,
                             np.broadcast_to(loss, lam.shape), lift, drag, lift * cphi - drag * sphi,
                             lift * sphi + drag * cphi)
        sec = section_forces(x, lam, self.pitch, 1.0, 1.0, self.speed_of_sound / r.tip_speed, r.airfoil,
                             lift_factor=lifting)
        loss = prandtl_loss(x, sec.phi, r.blades, r.root_cutout, self.prandtl, r.root_loss)
        return _Sections(lam, sec.phi, sec.alpha, sec.cl, _full(sec.cd, lam.shape), sec.mach,
                         _full(loss, lam.shape), sigma * sec.lift, sigma * sec.drag, sigma * sec.normal,
                         sigma * sec.inplane)


def _full(array, shape):
    """``array`` broadcast to ``shape`` (itself when it has that shape already)."""
    return array if np.shape(array) == shape else np.broadcast_to(array, shape)


def _solution(sec: _Sections, x, dx, theta0, lam_i, valid, turbulent) -> AxialBEMTSolution:
    return AxialBEMTSolution(
        x=x, dx=dx, collective=theta0[:, 0], inflow=sec.inflow, induced=lam_i, inflow_angle=sec.inflow_angle,
        alpha=sec.alpha, cl=sec.cl, cd=sec.cd, mach=sec.mach, loss=sec.loss,
        thrust_gradient=sec.thrust_gradient,
        torque_gradient=sec.inplane_term * x,
        induced_torque_gradient=sec.lift_term * np.sin(sec.inflow_angle) * x,
        valid=valid, turbulent_wake=turbulent,
    )
