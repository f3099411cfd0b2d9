"""Coaxial rotor BEMT in hover and axial climb, with torque balance.

The upper rotor is solved as an isolated rotor. Its slipstream reaches the
lower rotor contracted to the area A/f (f = ``wake_contraction``): the
upper annulus at radius r_u lands at r_u/sqrt(f) on the lower disk and, by
continuity, arrives with f times its induced velocity. Inboard of the wake
boundary the lower rotor's annuli therefore see an extra axial inflow
f lambda_iu(x sqrt(f) R_l/R_u); outboard they see the climb ratio only
(Leishman & Ananthan, AHS Forum 62, 2006, "Aerodynamic optimization of a
coaxial proprotor"; Leishman, 2nd ed., §6.13).

The upper rotor in turn sits in the lower rotor's inflow: with
``upper_interference`` on, the lower rotor's area-mean induced inflow,
decayed upstream over the spacing as on the axis of an actuator disk, is
added to the upper rotor's inflow, and the two rotors are iterated to a fixed
point. Leishman & Ananthan leave it out; at Harrington's spacing (0.19 R) it
is 82 % of the lower rotor's induced velocity and it is what brings the
coaxial power up to the measurements (docs/validation.md). Swirl is neglected.

Torque balance (no net yaw moment) is reached by a differential collective:
theta_u = theta_mean + delta/2, theta_l = theta_mean - delta/2, with delta
found by a vectorised secant iteration so that C_Qu = C_Ql. Each step evaluates
only the points not yet balanced; a point whose residual has stopped falling
(:data:`STALL_STEPS` steps without a new smallest |C_Qu - C_Ql|: no root near,
its differential collective runs away) stops and is reported failed with that
reason instead of being iterated to ``max_iter``. The secant's iterates are
those of the plain evaluation; each evaluation of a point only starts closer:
from the extrapolation, in the differential collective, of the point's last
two evaluations (interference inflow and both rotors' induced inflows), with a
Newton step on the fixed point's last slope and annulus brackets sized by the
change the extrapolation predicts; from the third pass of the fixed point each
rotor's inflow is extrapolated in the upper-disk inflow. A clipped secant step
that returns to a differential collective the point was evaluated at (a point
that runs away) recalls that evaluation (``warm_start``; docs/speed.md). The
passes solve only the annulus roots; each point's sections are evaluated once,
at its last pass.

C_Qu - C_Ql = 0 can have a second root on which the rotors fight: one rotor
pushes against the other (e.g. upper -44 kN, lower +41 kN for a net -4 kN),
each torque large because each thrust is. Near zero net thrust it is often
the only root, because the lower rotor at low pitch windmills in the upper
wake (its inflow angle exceeds its pitch, the lift tilts forward and drives
it), so no differential collective balances the torques with both rotors
thrusting. The physical branch is the one on which both thrusts have the sign
of the total: a point that lands on the other one is restarted once from the
differential collective of the nearest physical point of the batch
(continuation in collective), and if it lands there again it is marked failed
with that reason (``failure``) rather than reported.

Coefficients of the pair are system totals on ONE disk area (Harrington's
convention): C_T = (T_u + T_l)/(rho A (Omega R)^2), with the upper rotor's
A and Omega R.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from tiltrotor.errors import ConvergenceError
from tiltrotor.rotor.bemt import GUESS_WIDTH, AxialBEMTSolution, annulus_roots, solution_at
from tiltrotor.rotor.geometry import CoaxialPair, radial_stations

#: Bracket of a fixed-point pass's annulus solves about the previous pass's induced inflow: half-width
#: WIDTH_FACTOR times the change of that rotor's external inflow since then, plus WIDTH_FLOOR. Where it
#: does not bracket the root the full bracket is solved: the width changes the cost, not the root.
WIDTH_FACTOR = 1.5
WIDTH_FLOOR = 1e-9
#: Bracket half-width of the first pass's annulus solves about the extrapolation of a point's last two
#: evaluations: this fraction of the change it predicts plus PREDICTION_FLOOR.
PREDICTION_FRACTION = 0.3
PREDICTION_FLOOR = 1e-9
#: Accuracy of the torque balance's annulus roots, as that many halvings of the full bracket
#: (1.7e-13 in lambda_i, below the interference fixed point's 1e-12).
ROOT_HALVINGS = 44


@dataclass(frozen=True)
class CoaxialBEMTSolution:
    """Upper and lower BEMT solutions of a coaxial pair for a batch of points.

    Attributes
    ----------
    upper, lower : AxialBEMTSolution
        Each on its own disk and tip speed.
    differential_collective : ndarray
        theta_u - theta_l [rad].
    torque_residual : ndarray
        C_Qu - C_Ql [-] left by the balance (0 when not balanced on purpose).
    converged : ndarray of bool
        Torque balance (when asked) and the upper/lower interference both converged.
    upper_inflow_from_lower : ndarray
        The lower rotor's induced inflow added at the upper disk [-] (a warm start).
    interference_change : ndarray
        Change of that inflow in the last fixed-point pass [-].
    """

    pair: CoaxialPair
    upper: AxialBEMTSolution
    lower: AxialBEMTSolution
    differential_collective: np.ndarray
    torque_residual: np.ndarray
    converged: np.ndarray
    upper_inflow_from_lower: np.ndarray
    interference_change: np.ndarray
    failure: tuple = ()
    """Per point: None, or why the point is not converged (the torque balance, or rotors fighting)."""

    def _scale(self, rotor, exponent: int) -> np.ndarray:
        ref = self.pair.upper
        return (rotor.radius / ref.radius) ** 2 * (rotor.tip_speed / ref.tip_speed) ** exponent

    @property
    def thrust_coefficient(self) -> np.ndarray:
        """System C_T on one (upper) disk [-]."""
        return (self.upper.thrust_coefficient
                + self.lower.thrust_coefficient * self._scale(self.pair.lower, 2))

    @property
    def power_coefficient(self) -> np.ndarray:
        """System C_P on one (upper) disk [-]."""
        return (self.upper.torque_coefficient
                + self.lower.torque_coefficient * self._scale(self.pair.lower, 3))


def solve_coaxial_bemt(pair: CoaxialPair, collective_upper, collective_lower, climb_ratio=0.0, *,
                       from_lower=None, passes: int | None = None, interference_tol: float = 1e-12,
                       initial=None, **bemt_options) -> CoaxialBEMTSolution:
    """Coaxial BEMT at given upper and lower collectives (no balance).

    The upper and lower rotors are iterated to a fixed point of the lower
    rotor's inflow at the upper disk (when ``pair.upper_interference``); a
    point stops iterating when its inflow changes by less than
    ``interference_tol`` (the others go on), and each pass starts its annulus
    root solves from the previous pass's inflow.

    Parameters
    ----------
    pair : CoaxialPair
    collective_upper, collective_lower : array_like (n_points,)
        Pitch of each rotor's twist line at the axis [rad].
    climb_ratio : float
        V_c / (Omega_u R_u) >= 0.
    from_lower : array_like (n_points,), optional
        Warm start of the lower rotor's inflow at the upper disk.
    passes : int, optional
        Fixed number of upper/lower passes; default: until the inflow changes
        by less than ``interference_tol`` (at most 40 passes).
    initial : tuple (upper induced, lower induced), optional
        Guesses of each rotor's induced inflow, (n_points, n_elements) each (a
        nearby solution): the first pass's annulus root solves start from them
        (:func:`~tiltrotor.rotor.bemt.solve_axial_bemt` ``initial``). Only the
        number of root-solve evaluations depends on them, not the answer.
    **bemt_options
        Passed to :func:`~tiltrotor.rotor.bemt.solve_axial_bemt`.
    """
    return _solve_pair(pair, collective_upper, collective_lower, climb_ratio, from_lower, passes,
                       interference_tol, initial, None, bemt_options)[0]


def _solve_pair(pair, collective_upper, collective_lower, climb_ratio, from_lower, passes, interference_tol,
                initial, slope0, bemt_options, initial_width=None, sized=True):
    """:func:`solve_coaxial_bemt`, also taking and returning the fixed point's slope per point.

    ``slope0`` (n_points,), optional: d(residual)/d(inflow) of the interference fixed point
    (residual = lower rotor's inflow at the upper disk minus the inflow assumed), e.g. from a
    nearby point's last passes; the first pass then takes a Newton step with it instead of a
    plain substitution. ``initial_width`` (n_points,), or a pair (upper, lower) of half-widths
    broadcasting to (n_points, n_elements): the first pass's brackets about ``initial``; ``sized``
    False: the later passes' brackets of the fixed half-width bemt.GUESS_WIDTH (the reference path).
    Returns (solution, slope), slope NaN where no secant slope was formed.
    """
    up, lo = pair.upper, pair.lower
    n = np.atleast_1d(np.asarray(collective_upper, float)).size
    climb_lower = np.asarray(climb_ratio, float) * up.tip_speed / lo.tip_speed
    x_lower, _ = radial_stations(lo.root_cutout, bemt_options.get("elements", 50),
                                 bemt_options.get("spacing", "cosine"))
    inflow = np.zeros(n) if from_lower is None else np.broadcast_to(np.asarray(from_lower, float), (n,)).copy()
    limit = passes or (40 if pair.upper_interference else 1)
    change = np.zeros(n)
    theta_u = np.broadcast_to(np.atleast_1d(np.asarray(collective_upper, float)), (n,))
    theta_l = np.broadcast_to(np.atleast_1d(np.asarray(collective_lower, float)), (n,))
    climb_u = np.broadcast_to(np.asarray(climb_ratio, float), (n,))
    climb_l = np.broadcast_to(climb_lower, (n,))
    prev_inflow, prev_resid = np.zeros(n), np.zeros(n)  # previous pass, for the secant (Aitken) step
    slope_out = np.full(n, np.nan)
    known = None if slope0 is None else np.asarray(slope0, float)
    # each point's last pass: both rotors' induced inflows and bracketing, the upper wake at the
    # lower rotor and the inflow assumed at the upper disk (the solutions are formed from them at the end)
    lam_u = lam_l = ok_u = ok_l = None
    wake_before, used = None, np.zeros(n)
    guess_u, guess_l = (None, None) if initial is None else initial
    if initial_width is None or isinstance(initial_width, tuple):
        width0 = initial_width
    else:
        width0 = (np.broadcast_to(np.asarray(initial_width, float), (n,))[:, None],) * 2
    act = np.arange(n)              # the points still iterating; a converged point keeps its last pass
    for k in range(limit):
        # each pass starts its annulus solves from the previous pass's induced inflows, in a bracket
        # of half-width a little over the change of the inflow each rotor sees (an annulus's induced
        # inflow moves by less than its external inflow does: d lambda_i / d lambda_ext in (-1, 0))
        first = lam_u is None
        start_u = start_l = None
        if first:
            width_u, width_l = (None, None) if guess_u is None or width0 is None else (w[act] for w in width0)
            start_u = None if guess_u is None else guess_u[act]
            start_l = None if guess_l is None else guess_l[act]
        elif sized and k > 1:
            # from the third pass each rotor's induced inflow is extrapolated linearly in the inflow
            # assumed at the upper disk, from the last two passes, in a bracket of a fraction of the
            # change predicted (the fixed point's steps fall superlinearly, the extrapolation's
            # error with the product of the last two)
            start_u, width_u, start_l, width_l = _extrapolate(inflow[act], used[act], before_used[act],
                                                              (lam_u[act], before_u[act]),
                                                              (lam_l[act], before_l[act]))
        else:
            width_u = (WIDTH_FACTOR * np.abs(inflow[act] - used[act]) + WIDTH_FLOOR)[:, None] if sized else None
        _, x_u, _, _, _, sub_u, val_u = annulus_roots(
            up, theta_u[act], climb_u[act], inflow[act, None],
            initial=lam_u[act] if start_u is None and not first else start_u,
            initial_width=width_u, **bemt_options)
        wake = _upper_wake_at_lower(sub_u, x_u, pair, x_lower)
        if not first and start_l is None:
            width_l = ((WIDTH_FACTOR * np.max(np.abs(wake - wake_before[act]), axis=1) + WIDTH_FLOOR)[:, None]
                       if sized else None)
        _, x_l, dx_l, _, _, sub_l, val_l = annulus_roots(
            lo, theta_l[act], climb_l[act], wake,
            initial=lam_l[act] if start_l is None and not first else start_l,
            initial_width=width_l, **bemt_options)
        if sized and not first:
            before_u[act], before_l[act], before_used[act] = lam_u[act], lam_l[act], used[act]
        if first:
            wake_before = np.zeros((n, wake.shape[1]))
            lam_u, ok_u = np.zeros((n, sub_u.shape[1])), np.zeros((n, sub_u.shape[1]), bool)
            lam_l, ok_l = np.zeros((n, sub_l.shape[1])), np.zeros((n, sub_l.shape[1]), bool)
            before_u, before_l, before_used = np.zeros_like(lam_u), np.zeros_like(lam_l), np.zeros(n)
        wake_before[act], used[act] = wake, inflow[act]
        lam_u[act], ok_u[act], lam_l[act], ok_l[act] = sub_u, val_u, sub_l, val_l
        if not pair.upper_interference:
            break
        resid = _lower_induced_at_upper(sub_l, x_l, dx_l, pair) - inflow[act]
        change[act] = np.abs(resid)
        going = np.abs(resid) >= interference_tol if passes is None else np.ones(act.size, bool)
        if not going.any():
            break
        step = resid
        if k > 0:  # secant on the fixed-point residual: the plain pass contracts by only ~0.2
            d_inflow = inflow[act] - prev_inflow[act]
            slope = (resid - prev_resid[act]) / np.where(d_inflow != 0.0, d_inflow, np.inf)  # d(resid)/d(inflow)
            good = slope < -0.1
            slope_out[act[good]] = slope[good]
            step = np.where(good, -resid / np.where(good, slope, -1.0), resid)
        elif known is not None:  # a Newton step with the slope of a nearby solution
            s0 = known[act]
            good = s0 < -0.1
            step = np.where(good, -resid / np.where(good, s0, -1.0), resid)
        act, step, resid = act[going], step[going], resid[going]
        prev_inflow[act], prev_resid[act] = inflow[act], resid
        inflow[act] = inflow[act] + step
    # each point's sections at its last pass (the annulus roots' own evaluation, once per point)
    upper = solution_at(up, theta_u, climb_u, used[:, None], lam_u, ok_u, **bemt_options)
    lower = solution_at(lo, theta_l, climb_l, wake_before, lam_l, ok_l, **bemt_options)
    return CoaxialBEMTSolution(pair, upper, lower,
                               upper.collective - lower.collective,
                               upper.torque_coefficient - _lower_torque_on_upper(lower, pair),
                               change < max(interference_tol, 1e-10), inflow, change), slope_out


#: Bracket half-width of the extrapolated induced inflows (third pass on): this fraction of the change
#: the extrapolation predicts, plus EXTRAPOLATION_FLOOR (about the roots' accuracy, 1.7e-13).
EXTRAPOLATION_FRACTION = 0.05
EXTRAPOLATION_FLOOR = 2e-13


def _extrapolate(inflow, used, before, upper, lower):
    """Guesses and bracket half-widths of both rotors' induced inflows at the upper-disk inflow ``inflow``.

    Linear in that inflow through the last two passes (``used``, ``before``; ``upper``, ``lower``:
    (last, before last) induced inflows, (n_points, n_elements)).
    """
    step = used - before
    w = np.where(step != 0.0, (inflow - used) / np.where(step != 0.0, step, 1.0), 0.0)[:, None]
    out = []
    for last, prior in (upper, lower):
        change = w * (last - prior)
        out += [last + change, EXTRAPOLATION_FRACTION * np.abs(change) + EXTRAPOLATION_FLOOR]
    return tuple(out)


def _upper_wake_at_lower(induced: np.ndarray, x_upper: np.ndarray, pair: CoaxialPair,
                         x_lower: np.ndarray) -> np.ndarray:
    """Extra inflow ratio (on the lower rotor's Omega R) at the lower stations, (n_points, n_x).

    ``induced`` (n_points, n_upper): the upper rotor's induced inflow at its stations ``x_upper``.
    """
    f = pair.wake_contraction
    up, lo = pair.upper, pair.lower
    x_up = x_lower * np.sqrt(f) * lo.radius / up.radius      # upper station feeding each lower station
    inside = x_up <= 1.0
    wake = _interp_rows(x_up, x_upper, induced)
    wake = np.maximum(wake, 0.0) * f * up.tip_speed / lo.tip_speed
    return np.where(inside, wake, 0.0)


def _interp_rows(x, xp, fp):
    """``np.interp(x, xp, row)`` for every row of ``fp`` (n_rows, n_xp) at once (its formula, ends held)."""
    j = np.searchsorted(xp, x, side="right") - 1
    inner = (j >= 0) & (j < xp.size - 1)
    jj = np.clip(j, 0, xp.size - 2)
    slope = (fp[:, jj + 1] - fp[:, jj]) / (xp[jj + 1] - xp[jj])
    out = slope * (x - xp[jj]) + fp[:, jj]
    at_node = inner & (x == xp[jj])
    out = np.where(at_node, fp[:, jj], out)
    return np.where(inner, out, np.where(j < 0, fp[:, :1], fp[:, -1:]))


def _lower_induced_at_upper(induced: np.ndarray, x: np.ndarray, dx: np.ndarray, pair: CoaxialPair) -> np.ndarray:
    """Mean induced inflow of the lower rotor felt at the upper disk (upper Omega R), (n_points,).

    ``induced`` (n_points, n_lower): the lower rotor's induced inflow at its stations ``x``
    (widths ``dx``). Its own induced inflow, area-averaged over its disk, is
    carried upstream by the on-axis decay of an actuator disk,
    v(z)/v_0 = 1 - z/sqrt(z^2 + R^2) at a distance z ahead of it (Leishman,
    2nd ed., §2.8 / eq. 2.93 reflected upstream), applied uniformly.
    """
    up, lo = pair.upper, pair.lower
    mean = 2.0 * (induced * x) @ dx / (1.0 - lo.root_cutout**2)
    s = pair.spacing / lo.radius
    return np.maximum(mean, 0.0) * (1.0 - s / np.hypot(s, 1.0)) * lo.tip_speed / up.tip_speed


def _lower_torque_on_upper(lower: AxialBEMTSolution, pair: CoaxialPair) -> np.ndarray:
    """Lower-rotor torque expressed as a C_Q on the upper rotor's reference."""
    up, lo = pair.upper, pair.lower
    scale = (lo.radius / up.radius) ** 3 * (lo.tip_speed / up.tip_speed) ** 2
    return lower.torque_coefficient * scale


def torque_balanced_coaxial(pair: CoaxialPair, collective_mean, climb_ratio=0.0, *, tol: float = 1e-10,
                            max_iter: int = 30, raise_on_failure: bool = False, warm_start: bool = True,
                            **bemt_options) -> CoaxialBEMTSolution:
    """Coaxial BEMT trimmed to zero net torque by differential collective.

    Parameters
    ----------
    pair : CoaxialPair
    collective_mean : array_like (n_points,)
        (theta_u + theta_l)/2 [rad].
    climb_ratio : float
    tol : float
        Converged when |C_Qu - C_Ql| < tol (1e-10 is ~1e-6 of a typical C_Q).
    max_iter : int
    raise_on_failure : bool
        Raise ConvergenceError instead of flagging points as not converged.
    warm_start : bool
        Start each evaluation of the balance from the extrapolation of the
        point's last two (interference inflow, induced inflows, fixed-point
        slope; annulus brackets sized by the change of each rotor's inflow,
        roots to :data:`ROOT_HALVINGS` halvings). False: the reference path
        (each evaluation from the last interference inflow only, fixed-width
        brackets after the first pass, 52 halvings), for benchmarks and tests;
        both converge the same fixed point to the same tolerance.

    Returns
    -------
    CoaxialBEMTSolution
        ``converged`` marks the points whose torque balance met ``tol``.
    """
    mean = np.atleast_1d(np.asarray(collective_mean, float))
    climb = np.broadcast_to(np.asarray(climb_ratio, float), mean.shape)
    # Each point's last two evaluations (differential collective, interference inflow, induced
    # inflows) and its fixed-point slope: the next evaluation of the point starts from their linear
    # extrapolation in the differential collective and takes a Newton step with that slope. The
    # fixed point is converged as before (1e-12), so only the number of passes changes.
    warm = _Warm(mean.size)
    # annulus roots to 2**-ROOT_HALVINGS of the full bracket (1.7e-13 in lambda_i), below the fixed
    # point's 1e-12: the torque residual moves by ~1e-14, far inside the balance tolerance
    options = ({"iterations": ROOT_HALVINGS, "root_method": "anderson-bjorck", **bemt_options} if warm_start
               else bemt_options)

    def evaluate(delta, idx):
        from_lower, initial, slope, width = warm.predict(delta, idx)
        if not warm_start:
            from_lower, initial, slope, width = (None if initial is None else warm.inflow[0, idx]), None, None, None
        m = mean[idx]
        s, slope_new = _solve_pair(pair, m + 0.5 * delta, m - 0.5 * delta, climb[idx], from_lower, None, 1e-12,
                                   initial, slope, options, width, warm_start)
        warm.store(delta, idx, s, slope_new)
        return s

    # a point's evaluation at a differential collective it has been evaluated at already (the clipped
    # steps of a point that runs away return to the same iterates) is that evaluation (warm_start)
    torque = _Recall(evaluate, mean.size) if warm_start else (lambda d, i, recall=None: (
        lambda s: (s, s.torque_residual))(evaluate(d, i)))

    every = np.arange(mean.size)
    d0, d1 = np.zeros_like(mean), np.full_like(mean, np.radians(1.0))
    sol, d1, r1, stalled = _secant(torque, every, d0, d1, tol, max_iter)
    fighting = _fighting(sol)
    physical = (np.abs(r1) < tol) & sol.converged & ~fighting
    if fighting.any() and physical.any():
        # continuation: restart each fighting point from the nearest physical point's differential collective
        near = np.flatnonzero(physical)[np.argmin(np.abs(mean[:, None] - mean[physical][None, :]), axis=1)]
        again = np.flatnonzero(fighting)
        start = d1[near][again]
        if warm_start:    # the restart's evaluations start from the nearest physical point's last one
            warm.adopt(again, near[again])
        part, d1_again, r1_again, stalled_again = _secant(torque, again, start, start + np.radians(0.5), tol,
                                                          max_iter)
        sol = _scatter(sol, again, part)
        d1, r1, stalled = d1.copy(), r1.copy(), stalled.copy()
        d1[again], r1[again], stalled[again] = d1_again, r1_again, stalled_again
        fighting = _fighting(sol)
    balanced = (np.abs(r1) < tol) & sol.converged
    converged = balanced & ~fighting
    failure = tuple(None if c else ("rotors fighting: the only torque balance found has the upper and lower "
                                    "thrusts of opposite sign (no balance with both rotors thrusting)" if b
                                    else f"no torque balance: the differential collective runs away (last iterate "
                                    f"{np.degrees(d):.3g} deg, |C_Qu - C_Ql| = {abs(r):.2g}; the residual has "
                                    f"not fallen for {STALL_STEPS} secant steps, tolerance {tol:g})" if st
                                    else "coaxial torque balance not converged")
                    for c, b, st, d, r in zip(converged, balanced, stalled, d1, r1))
    if raise_on_failure and not converged.all():
        bad = int(np.argmax(~converged))
        raise ConvergenceError("coaxial torque balance" + (" (rotors fighting)" if balanced[bad] else
                                                           " (differential collective runs away)" if stalled[bad]
                                                           else ""),
                               residuals={"C_Qu - C_Ql": float(r1[bad])},
                               last_iterate={"collective_mean_deg": float(np.degrees(mean[bad])),
                                             "differential_deg": float(np.degrees(d1[bad])),
                                             "C_T_upper": float(sol.upper.thrust_coefficient[bad]),
                                             "C_T_lower": float(sol.lower.thrust_coefficient[bad])},
                               iterations=max_iter)
    return CoaxialBEMTSolution(pair, sol.upper, sol.lower, d1, r1, converged,
                               sol.upper_inflow_from_lower, sol.interference_change, failure)


class _Recall:
    """``torque(delta, idx, recall)`` of the balance, recalling evaluations at a delta already tried.

    ``evaluate(delta, idx) -> CoaxialBEMTSolution``; a point marked in ``recall`` (its secant
    step was clipped: the steps of a point that runs away return, 5 deg back, to an iterate
    already tried) whose ``delta`` is within :data:`RECALL_TOL` of one it was evaluated at gets
    that evaluation's solution instead of a new one (the same equations at the same delta).
    Only clipped steps: near zero thrust an evaluation can depend on its start (a flat annulus
    balance), and an unclipped step back to a delta already tried is re-evaluated as before.
    """

    def __init__(self, evaluate, n: int):
        self._evaluate = evaluate
        self._seen = [[] for _ in range(n)]       # per point: (delta, solution, row)

    def __call__(self, delta, idx, recall=None):
        delta = np.asarray(delta, float)
        ask = np.zeros(idx.size, bool) if recall is None else recall
        found = [next(((sol, row) for d, sol, row in self._seen[i] if abs(d - di) <= RECALL_TOL), None) if a
                 else None for i, di, a in zip(idx, delta, ask)]
        new = np.array([f is None for f in found], bool)
        if new.all():
            out = self._evaluate(delta, idx)
            self._remember(delta, idx, out)
            return out, out.torque_residual
        pieces, order = [], []
        if new.any():
            part = self._evaluate(delta[new], idx[new])
            self._remember(delta[new], idx[new], part)
            pieces.append(part)
            order.extend(np.flatnonzero(new))
        for k in np.flatnonzero(~new):
            sol, row = found[k]
            pieces.append(_take(sol, np.array([row])))
            order.append(k)
        out = _take(_concatenate(pieces), np.argsort(np.array(order)))
        return out, out.torque_residual

    def _remember(self, delta, idx, sol):
        for row, (i, d) in enumerate(zip(idx, delta)):
            self._seen[i].append((float(d), sol, row))


#: Differential collectives [rad] this close are the same iterate (:class:`_Recall`).
RECALL_TOL = 1e-13


def _take(sol, rows: np.ndarray):
    """The points ``rows`` of a Coaxial or Axial BEMT solution."""
    if isinstance(sol, CoaxialBEMTSolution):
        arrays = ("differential_collective", "torque_residual", "converged", "upper_inflow_from_lower",
                  "interference_change")
        return replace(sol, upper=_take(sol.upper, rows), lower=_take(sol.lower, rows),
                       **{k: np.asarray(getattr(sol, k))[rows] for k in arrays})
    return replace(sol, **{f.name: np.asarray(getattr(sol, f.name))[rows]
                           for f in fields(sol) if f.name not in ("x", "dx")})


def _concatenate(sols):
    """Coaxial or Axial BEMT solutions of several batches as one (points in the order given)."""
    first = sols[0]
    if isinstance(first, CoaxialBEMTSolution):
        arrays = ("differential_collective", "torque_residual", "converged", "upper_inflow_from_lower",
                  "interference_change")
        return replace(first, upper=_concatenate([s.upper for s in sols]),
                       lower=_concatenate([s.lower for s in sols]),
                       **{k: np.concatenate([np.atleast_1d(getattr(s, k)) for s in sols]) for k in arrays})
    return replace(first, **{f.name: np.concatenate([getattr(s, f.name) for s in sols])
                             for f in fields(first) if f.name not in ("x", "dx")})


class _Warm:
    """Warm starts of the torque balance's evaluations, per point (see :func:`torque_balanced_coaxial`)."""

    def __init__(self, n: int):
        self.count = np.zeros(n, int)     # evaluations stored (0, 1, 2 = both slots)
        self.delta = np.zeros((2, n))     # [last, before last]
        self.inflow = np.zeros((2, n))
        self.upper = self.lower = None    # (2, n, n_elements)
        self.slope = np.full(n, np.nan)

    def predict(self, delta, idx):
        count = self.count[idx]
        if not (count > 0).all():
            return None, None, None, None
        d1, d0 = self.delta[0, idx], self.delta[1, idx]
        dd = d1 - d0
        two = (count > 1) & (dd != 0.0)
        w = np.where(two, (delta - d1) / np.where(two, dd, 1.0), 0.0)    # linear extrapolation weight
        inflow = self.inflow[0, idx] + w * (self.inflow[0, idx] - self.inflow[1, idx])
        upper = self.upper[0, idx] + w[:, None] * (self.upper[0, idx] - self.upper[1, idx])
        lower = self.lower[0, idx] + w[:, None] * (self.lower[0, idx] - self.lower[1, idx])
        change_u = w[:, None] * (self.upper[0, idx] - self.upper[1, idx])
        change_l = w[:, None] * (self.lower[0, idx] - self.lower[1, idx])
        # bracket half-width about the guess: about an extrapolation PREDICTION_FRACTION of the change
        # it predicts plus PREDICTION_FLOOR; without one GUESS_WIDTH plus, as each rotor's collective
        # has moved by |delta - d1|/2 and an annulus's lambda_i by less than x times that, 0.75 |delta - d1|
        one = (GUESS_WIDTH + 0.75 * np.abs(delta - d1))[:, None]
        width = tuple(np.where(two[:, None], PREDICTION_FRACTION * np.abs(c) + PREDICTION_FLOOR, one)
                      for c in (change_u, change_l))
        return np.maximum(inflow, 0.0), (upper, lower), self.slope[idx], width

    def adopt(self, idx, source):
        """Points ``idx`` start over from the last evaluation of the points ``source`` (one evaluation known)."""
        for arr in (self.delta, self.inflow, self.upper, self.lower):
            arr[:, idx] = arr[0, source][None]
        self.count[idx] = 1
        self.slope[idx] = self.slope[source]

    def store(self, delta, idx, sol, slope):
        if self.upper is None:
            n = self.count.size
            self.upper = np.zeros((2, n, sol.upper.induced.shape[1]))
            self.lower = np.zeros((2, n, sol.lower.induced.shape[1]))
        for arr, new in ((self.delta, delta), (self.inflow, sol.upper_inflow_from_lower),
                         (self.upper, sol.upper.induced), (self.lower, sol.lower.induced)):
            arr[1, idx] = arr[0, idx]
            arr[0, idx] = new
        self.count[idx] = np.minimum(self.count[idx] + 1, 2)
        self.slope[idx] = np.where(np.isfinite(slope), slope, self.slope[idx])


#: A point whose best |C_Qu - C_Ql| has not fallen for this many secant steps cannot balance
#: (no root near: its differential collective runs away); it stops and is reported failed.
STALL_STEPS = 8


def _scatter(full, idx: np.ndarray, part):
    """``full`` (a Coaxial or Axial BEMT solution) with the points ``idx`` replaced by those of ``part``."""
    if isinstance(full, CoaxialBEMTSolution):
        arrays = ("differential_collective", "torque_residual", "converged", "upper_inflow_from_lower",
                  "interference_change")
        return replace(full, upper=_scatter(full.upper, idx, part.upper), lower=_scatter(full.lower, idx, part.lower),
                       **{k: _put(getattr(full, k), idx, getattr(part, k)) for k in arrays})
    return replace(full, **{f.name: _put(getattr(full, f.name), idx, getattr(part, f.name))
                            for f in fields(full) if f.name not in ("x", "dx")})


def _put(array, idx, values):
    out = np.array(array, copy=True)
    out[idx] = values
    return out


def _fighting(sol: CoaxialBEMTSolution) -> np.ndarray:
    """Points whose upper and lower thrusts have opposite signs (a few 1e-6 of C_T count as zero)."""
    tu = sol.upper.thrust_coefficient
    tl = sol.lower.thrust_coefficient * sol._scale(sol.pair.lower, 2)
    small = 1e-6
    return ((tu > small) & (tl < -small)) | ((tu < -small) & (tl > small))


def _secant(torque, idx, d0, d1, tol, max_iter):
    """Vectorised secant on the torque residual of the points ``idx`` from the pair (d0, d1).

    Only the points not yet converged are evaluated at each step (``torque(delta, idx)``);
    a point whose best residual has not fallen for :data:`STALL_STEPS` steps stops (stalled).
    Returns (solution, delta, residual, stalled) over ``idx``.
    """
    d0, d1 = np.array(d0, float), np.array(d1, float)
    _, r0 = torque(d0, idx)
    sol, r1 = torque(d1, idx)
    r1 = np.array(r1, float)
    best = np.abs(r1)
    since = np.zeros(idx.size, int)
    stalled = np.zeros(idx.size, bool)
    for _ in range(max_iter):
        active = np.flatnonzero((np.abs(r1) >= tol) & ~stalled)
        if active.size == 0:
            break
        dr, dd = r1[active] - r0[active], d1[active] - d0[active]
        ok = (dr != 0.0) & (dd != 0.0)
        step = np.where(ok, -r1[active] * dd / np.where(ok, dr, 1.0), 0.0)
        clipped = np.abs(step) > np.radians(5.0)
        step = np.clip(step, -np.radians(5.0), np.radians(5.0))
        d0[active], r0[active] = d1[active], r1[active]
        d1[active] = d1[active] + step
        part, r = torque(d1[active], idx[active], clipped)
        sol = part if active.size == idx.size else _scatter(sol, active, part)
        r1[active] = r
        # an improvement by round-off only (a step back to a differential collective already tried,
        # as a runaway point's clipped steps do) does not count
        improved = np.abs(r) < best[active] * (1.0 - 1e-9)
        best[active] = np.minimum(best[active], np.abs(r))
        since[active] = np.where(improved, 0, since[active] + 1)
        stalled[active] = (since[active] >= STALL_STEPS) & (np.abs(r) >= tol)
    return sol, d1, r1, stalled
