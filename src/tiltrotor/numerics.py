"""Small vectorised numerical tools shared by the physics modules."""

from __future__ import annotations

from typing import Callable

import numpy as np


def bisect(fun: Callable[[np.ndarray], np.ndarray], lo, hi, iterations: int = 50):
    """Element-wise bisection for a function that is decreasing through its root.

    Parameters
    ----------
    fun : callable
        ``fun(x) -> residual`` evaluated element-wise on arrays of the shape of
        ``lo``/``hi``; expected ``fun(lo) >= 0 >= fun(hi)``.
    lo, hi : array_like
        Brackets (broadcast together).
    iterations : int
        Halvings; 50 reduces a bracket of 1 to 1e-15.

    Returns
    -------
    x : ndarray
        Midpoint of the final bracket (clipped to ``lo`` where ``fun(lo) < 0``
        and to ``hi`` where ``fun(hi) > 0``).
    bracketed : ndarray of bool
        False where the bracket held no sign change.
    """
    lo, hi = np.broadcast_arrays(np.asarray(lo, float), np.asarray(hi, float))
    lo, hi = lo.copy(), hi.copy()
    f_lo, f_hi = fun(lo), fun(hi)
    bracketed = (f_lo >= 0.0) & (f_hi <= 0.0)
    below = f_lo < 0.0
    above = f_hi > 0.0
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        positive = fun(mid) >= 0.0
        lo = np.where(positive, mid, lo)
        hi = np.where(positive, hi, mid)
    x = 0.5 * (lo + hi)
    x = np.where(below, lo, np.where(above, hi, x))
    return x, bracketed


ITP_SLACK = 10
"""Evaluations :func:`itp_root` may take beyond bisection (n0 of Oliveira & Takahashi): the room its
interpolation steps need when the first ones are worse than halving."""


def itp_root(fun: Callable[[np.ndarray], np.ndarray], lo, hi, xtol, f_lo=None, f_hi=None):
    """Element-wise bracketed root by the ITP method, for a function decreasing through its root.

    Interpolate (regula falsi), truncate toward the midpoint, project into the
    interval that keeps the bisection's worst case (Oliveira & Takahashi, ACM
    TOMS 47(1), 2020, Algorithm 1, with k1 = 0.2/(hi - lo), k2 = 2, n0 =
    :data:`ITP_SLACK`; the truncation is at least ``xtol/2`` so that the last
    interpolation step closes the bracket): superlinear on a smooth residual,
    never more than ``ITP_SLACK`` evaluations beyond bisection to the same width. Vectorised: every
    step works on, and evaluates, only the elements still iterating (see ``fun``).

    Parameters
    ----------
    fun : callable
        ``fun(x) -> residual`` element-wise on arrays of the shape of
        ``lo``/``hi``; expected ``fun(lo) >= 0 >= fun(hi)``. When it has a
        method ``fun.at(x, index)`` (the residual at only the flat indices
        ``index`` of that shape, ``x`` 1-D), each step calls that with the
        elements still iterating; otherwise ``fun`` gets the whole batch, the
        finished elements at ``lo`` (the same roots either way).
    lo, hi : array_like
        Brackets (broadcast together).
    xtol : float or array_like
        Final bracket width (broadcast with ``lo``): the answer, the midpoint of
        the final bracket, is within ``xtol/2`` of a sign change of ``fun``.
        ``(hi - lo) * 2**-n`` gives the accuracy of ``n`` bisection halvings.
    f_lo, f_hi : array_like, optional
        ``fun(lo)``, ``fun(hi)`` when the caller has them (saves two evaluations).

    Returns
    -------
    x : ndarray
        The root (``lo`` where ``fun(lo) < 0``, ``hi`` where ``fun(hi) > 0``, as :func:`bisect`).
    bracketed : ndarray of bool
        False where the bracket held no sign change.
    iterations : int
        Evaluations of ``fun`` after the two at the ends.
    """
    lo, hi = np.broadcast_arrays(np.asarray(lo, float), np.asarray(hi, float))
    shape = lo.shape
    at = _subset_caller(fun, lo)
    a, b = lo.ravel().copy(), hi.ravel().copy()
    every = np.arange(a.size)
    fa = at(a, every) if f_lo is None else np.broadcast_to(np.asarray(f_lo, float), shape).ravel().copy()
    fb = at(b, every) if f_hi is None else np.broadcast_to(np.asarray(f_hi, float), shape).ravel().copy()
    bracketed = (fa >= 0.0) & (fb <= 0.0)
    below, above = fa < 0.0, fb > 0.0
    eps = 0.5 * np.broadcast_to(np.asarray(xtol, float), shape).ravel()
    width0 = b - a
    n_max = np.ceil(np.log2(np.maximum(width0 / (2.0 * eps), 1.0))) + ITP_SLACK   # n_1/2 + n0
    k1 = 0.2 / np.where(width0 > 0.0, width0, 1.0)
    done = ~bracketed | (b - a <= 2.0 * eps) | (fa == 0.0) | (fb == 0.0)
    a = np.where(bracketed & (fb == 0.0) & (fa != 0.0), b, a)
    b = np.where(bracketed & (fa == 0.0), a, b)
    act = np.flatnonzero(~done)            # the elements still iterating, and their working arrays
    wa, wb, wfa, wfb, weps, wn, wk1 = a[act], b[act], fa[act], fb[act], eps[act], n_max[act], k1[act]
    j = 0
    while act.size:
        width = wb - wa
        mid = 0.5 * (wa + wb)
        r = weps * np.exp2(wn - j) - 0.5 * width
        delta = np.maximum(wk1 * width * width, weps)   # at least eps: the last step closes the bracket
        df = wfa - wfb
        xf = np.where(df > 0.0, (wb * wfa - wa * wfb) / np.where(df > 0.0, df, 1.0), mid)
        xf = np.where(np.isfinite(xf), xf, mid)
        sigma = np.sign(mid - xf)
        xt = np.where(delta <= np.abs(mid - xf), xf + sigma * delta, mid)
        x = np.where(np.abs(xt - mid) <= r, xt, mid - sigma * r)
        fx = at(x, act)
        j += 1
        up = fx > 0.0                    # root above x
        down = fx < 0.0
        zero = ~up & ~down               # exactly zero (or NaN: treated as the upper end, as bisect does)
        zero_exact = zero & (fx == 0.0)
        wa, wfa = np.where(up | zero_exact, x, wa), np.where(up | zero_exact, fx, wfa)
        wb, wfb = np.where(down | zero, x, wb), np.where(down | zero, fx, wfb)
        finished = zero_exact | (wb - wa <= 2.0 * weps) | (j >= wn + 1)
        if finished.any():
            a[act], b[act] = wa, wb
            going = ~finished
            act, wa, wb, wfa, wfb, weps, wn, wk1 = (v[going] for v in (act, wa, wb, wfa, wfb, weps, wn, wk1))
    x = 0.5 * (a + b)
    x = np.where(below, lo.ravel(), np.where(above, hi.ravel(), x))
    return x.reshape(shape), bracketed.reshape(shape), j


def _subset_caller(fun, filler):
    """``at(x, index)``: ``fun`` at the flat indices ``index`` only (``fun.at``, or the whole batch at ``filler``)."""
    if hasattr(fun, "at"):
        return fun.at
    shape, base = filler.shape, filler.ravel()

    def at(x, index):
        full = base.copy()
        full[index] = x
        return np.broadcast_to(fun(full.reshape(shape)), shape).ravel()[index]

    return at


class _Subset:
    """``fun`` restricted to the flat indices ``index`` of its batch (a residual with ``at`` for a sub-solve)."""

    def __init__(self, at, index):
        self._at, self._index = at, index

    def __call__(self, x):
        return self._at(np.ravel(x), self._index).reshape(np.shape(x))

    def at(self, x, index):
        return self._at(x, self._index[index])


def solve_stacked(M: np.ndarray, B: np.ndarray) -> np.ndarray:
    """X with M[k] X[k] = B[k] for stacks M (n_k, n, n), B (n_k, n, m); one factorisation if M[k] never varies.

    When every M[k] equals M[0] (a speed-independent mass matrix over an airspeed sweep) the
    stack is solved as one LU factorisation of M[0] with n_k m right-hand sides (LAPACK gesv,
    the same algorithm as the stacked :func:`numpy.linalg.solve`, which factors each M[k];
    the answers agree to round-off); otherwise it is :func:`numpy.linalg.solve`.
    """
    M, B = np.asarray(M, float), np.asarray(B, float)
    if M.ndim == 3 and M.shape[0] > 1 and B.ndim == 3 and (M == M[:1]).all():
        k, n, m = B.shape
        X = np.linalg.solve(M[0], B.transpose(1, 0, 2).reshape(n, k * m))
        return X.reshape(n, k, m).transpose(1, 0, 2)
    return np.linalg.solve(M, B)


def newton_batched(fun: Callable[[np.ndarray], np.ndarray], z0: np.ndarray, caps: np.ndarray, tol: float,
                   max_iter: int, clip: Callable[[np.ndarray], np.ndarray] | None = None):
    """Newton iteration with a batched forward-difference Jacobian and a backtracking line search.

    ``fun`` maps a batch of unknown vectors (B, n) to residuals (B, n); every
    iteration evaluates all Jacobian columns as ONE batch, which costs about
    two single evaluations when the residual is a vectorised grid computation.
    The step is scaled so that no component exceeds ``caps``, optionally
    clipped into a physical box by ``clip``, and halved until the residual
    norm falls.

    Returns
    -------
    z, residual, iterations, converged
    """
    z = np.array(z0, float)
    res = fun(z[None])[0]
    for it in range(1, max_iter + 1):
        if _converged(res, tol):
            return z, res, it - 1, True
        h = _fd_steps(z)
        jac = (fun(z[None] + np.diag(h)) - res[None]).T / h[None]
        step = _newton_step(jac, res, caps)
        alpha, norm0 = 1.0, np.linalg.norm(res)
        for _ in range(_LINE_SEARCH):
            trial = z + alpha * step
            trial = clip(trial) if clip is not None else trial
            new = fun(trial[None])[0]
            if _decreased(new, norm0, alpha):
                break
            alpha *= 0.5
        z, res = trial, new
    return z, res, max_iter, _converged(res, tol)


_LINE_SEARCH = 12
"""Trial steps of the backtracking line search (halving), the last one taken whatever its residual."""


def _converged(res: np.ndarray, tol: float) -> bool:
    return bool(np.all(np.isfinite(res)) and np.max(np.abs(res)) < tol)


def _fd_steps(z: np.ndarray) -> np.ndarray:
    """Forward-difference steps 1e-7 max(1, |z|) of the Jacobian columns."""
    return 1e-7 * np.maximum(1.0, np.abs(z))


def _newton_step(jac: np.ndarray, res: np.ndarray, caps: np.ndarray) -> np.ndarray:
    """The Newton step -J^-1 r (least squares if J is singular), scaled so that |step| <= caps."""
    try:
        step = np.linalg.solve(jac, -res)
    except np.linalg.LinAlgError:
        step = np.linalg.lstsq(jac, -res, rcond=None)[0]
    scale = np.max(np.abs(step) / caps)
    return step / scale if scale > 1.0 else step


def _decreased(new: np.ndarray, norm0: float, alpha: float) -> bool:
    """Armijo-type acceptance of a trial residual: finite and |r| < |r_0| (1 - 1e-4 alpha)."""
    return bool(np.all(np.isfinite(new)) and np.linalg.norm(new) < norm0 * (1 - 1e-4 * alpha))


def newton_many(evaluate: Callable, start: Callable, finish: Callable, caps: np.ndarray, tol: float,
                max_iter: int) -> None:
    """Many independent :func:`newton_batched` iterations advanced together, one batch per round.

    Each problem follows exactly the iteration of :func:`newton_batched` (the
    same forward-difference Jacobian, step, caps and line search, so the same
    iterates to round-off), but the evaluations of every active problem are
    gathered into one call per round:

    * a Newton trial point comes with the Jacobian columns about it
      (speculatively: when the trial is accepted they are the next Jacobian,
      so an iteration costs one round), unless the last two residuals predict
      that the trial converges (quadratic convergence, r_next ~ r^3 / r_prev^2
      below tol / 10): then the trial alone, and the columns in a round of
      their own if it does not;
    * a rejected trial is followed by all the remaining halvings of the line
      search in one round; the first that decreases the residual is taken
      (the last if none does), as the sequential search would.

    A problem that ends (converged, or ``max_iter`` steps) leaves the batch and
    ``start`` may add new ones (e.g. the next point of a continuation line,
    from this one's solution).

    Parameters
    ----------
    evaluate : callable
        ``evaluate(keys, Z) -> (residual (M, n), payload)`` with ``keys[i]`` the
        problem of row ``i`` of ``Z`` (M, n); ``payload`` is handed back to ``finish``.
    start : callable
        ``start() -> list of (key, z0)``: problems to join the next round ([] for none);
        called before every round, the iteration ends when no problem is active.
    finish : callable
        ``finish(key, z, residual, iterations, converged, payload, row)`` when a problem
        ends, ``row`` its row of the last ``evaluate`` (its residual there is ``residual``);
        ``finish(key, None, None, 0, False, exception, None)`` for every problem of a round
        whose ``evaluate`` raised, and for a problem whose step raised (where
        :func:`newton_batched` would raise).
    caps, tol, max_iter
        As in :func:`newton_batched` (``caps`` common to all problems).
    """
    active: dict = {}
    halvings = 0.5 ** np.arange(1, _LINE_SEARCH)             # the line search's alphas after the first
    while True:
        for key, z0 in start():
            active[key] = {"mode": "start", "z": np.array(z0, float), "it": 0, "r_prev": None, "caps": caps}
        if not active:
            return
        keys, rows = [], []
        for key, p in active.items():
            z = p["z"]
            if p["mode"] in ("start", "trial"):
                t = z if p["mode"] == "start" else p["trial"]
                block = [t[None]]
                if p["mode"] == "start" or not p["predict"]:
                    p["h"] = _fd_steps(t)
                    block.append(t[None] + np.diag(p["h"]))
            elif p["mode"] == "search":
                block = [z + a * p["step"] for a in halvings]
            else:                                             # "jacobian" about the accepted z
                p["h"] = _fd_steps(z)
                block = [z[None] + np.diag(p["h"])]
            block = np.vstack(block)
            keys += [key] * block.shape[0]
            rows.append(block)
        try:
            res_all, payload = evaluate(keys, np.concatenate(rows))
        except Exception as exc:  # noqa: BLE001  (handed to finish; the other problems go on)
            for key in list(active):
                finish(key, None, None, 0, False, exc, None)
            active.clear()
            continue
        row = 0
        for key, block in zip(list(active), rows):
            p = active[key]
            r = res_all[row:row + block.shape[0]]
            ended, at = False, row
            try:
                if p["mode"] == "start":
                    ended = _accept(p, p["z"], r[0], r[1:], False, tol, max_iter)
                elif p["mode"] == "trial":
                    if _decreased(r[0], p["norm0"], 1.0):
                        ended = _accept(p, p["trial"], r[0], r[1:] if len(r) > 1 else None, True, tol, max_iter)
                    else:
                        p["mode"] = "search"
                elif p["mode"] == "search":
                    k = next((i for i, a in enumerate(halvings) if _decreased(r[i], p["norm0"], a)),
                             len(halvings) - 1)
                    ended = _accept(p, block[k], r[k], None, True, tol, max_iter)
                    at = row + k
                else:
                    _step(p, r, tol)
            except Exception as exc:  # noqa: BLE001  (e.g. lstsq on a non-finite Jacobian: this problem only)
                finish(key, None, None, 0, False, exc, None)
                del active[key]
                row += block.shape[0]
                continue
            if ended:
                finish(key, p["z"], p["res"], p["it"], _converged(p["res"], tol), payload, at)
                del active[key]
            row += block.shape[0]


def _accept(p: dict, z, res, cols, stepped: bool, tol: float, max_iter: int) -> bool:
    """Take ``z`` as the iterate of problem ``p``; True when the problem ends (converged or max_iter)."""
    if stepped:
        p["r_prev"] = float(np.max(np.abs(p["res"])))
        p["it"] += 1
    p["z"], p["res"] = z, res
    if _converged(res, tol) or p["it"] == max_iter:
        return True
    if cols is None:
        p["mode"] = "jacobian"
    else:
        _step(p, cols, tol)
    return False


def _step(p: dict, cols, tol: float) -> None:
    """The Newton step of problem ``p`` from its Jacobian columns; the next mode is its trial."""
    z, res, h = p["z"], p["res"], p["h"]
    jac = (cols - res[None]).T / h[None]
    p["step"] = _newton_step(jac, res, p["caps"])
    p["norm0"] = np.linalg.norm(res)
    p["trial"] = z + 1.0 * p["step"]
    r, r_prev = float(np.max(np.abs(res))), p["r_prev"]
    p["predict"] = bool(r_prev is not None and np.isfinite(r) and r_prev > 0 and r**3 < 0.1 * tol * r_prev**2)
    p["mode"] = "trial"


def newton_speculative(fun: Callable[[np.ndarray], np.ndarray], z0: np.ndarray, caps: np.ndarray, tol: float,
                       max_iter: int):
    """:func:`newton_batched` with each trial point evaluated in one batch with the Jacobian columns about it.

    The iterates are those of :func:`newton_batched` (the same forward-difference
    Jacobian, caps, line search; to round-off), computed by :func:`newton_many`
    for one problem: a Newton iteration costs one call of ``fun`` (n + 1 rows)
    instead of two (1 row, then n rows), and the last trial point, when the
    quadratic convergence predicts that it converges, is evaluated alone. For a
    ``fun`` whose cost is mostly per call (small batches), about half the time.

    Returns
    -------
    z, residual, iterations, converged
        As :func:`newton_batched`; a ``fun`` that raises ends the iteration not
        converged with the last iterate (residual NaN).
    """
    z_start = np.array(z0, float)
    box: dict = {}
    pending = [(0, z_start)]

    def start():
        out = list(pending)
        pending.clear()
        return out

    def finish(key, z, residual, iterations, converged, payload, row):
        box.update(z=z, res=residual, it=iterations, ok=converged)

    newton_many(lambda keys, zz: (fun(zz), None), start, finish, caps, tol, max_iter)
    if box.get("z") is None:
        return z_start, np.full(z_start.shape, np.nan), 0, False
    return box["z"], box["res"], box["it"], bool(box["ok"])


def newton_elementwise(fun: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]], x0, tolerance, max_iter: int,
                       max_step: float = np.inf):
    """Independent scalar Newton iterations, one per array element, with an analytic derivative.

    The elementwise counterpart of :func:`newton_batched` for problems that
    decouple into one unknown per point (e.g. a trim collective per airspeed):
    ``fun(x) -> (f, df/dx)`` on the whole array at once, each step clipped to
    ``max_step``; every element iterates until all satisfy ``|f| < tolerance``.

    Parameters
    ----------
    fun : callable
        ``fun(x) -> (residual, derivative)``, arrays of the shape of ``x``.
    x0 : array_like
        Initial iterate.
    tolerance : array_like
        Absolute residual bound per element (broadcast against ``x0``).
    max_iter : int
        Newton steps at most.
    max_step : float
        Largest step [units of x]; a zero derivative takes the full clipped step.

    Returns
    -------
    x : ndarray
        Last iterate.
    residual : ndarray
        Residual at ``x`` (``inf`` if no evaluation was made).
    converged : ndarray of bool
    """
    x = np.array(x0, dtype=float)
    f = np.full(x.shape, np.inf)
    for _ in range(max_iter):
        f, df = fun(x)
        if np.all(np.abs(f) < tolerance):
            return x, f, np.ones(x.shape, dtype=bool)
        with np.errstate(divide="ignore", invalid="ignore"):
            x = x - np.clip(f / df, -max_step, max_step)
    return x, f, np.abs(f) < tolerance


def newton_elementwise_active(fun: Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]], x0, tolerance,
                              max_iter: int, max_step: float = np.inf):
    """:func:`newton_elementwise`, evaluating only the elements whose iterate still moves.

    The same iteration and the same results, bit for bit, for an elementwise ``fun`` (the value
    at an element depends on that element's iterate only): an element whose step leaves its
    iterate unchanged in floating point (``x - step == x``) is at a fixed point of the
    iteration, so every later evaluation would return the same residual and the same zero
    step; it is not evaluated again and keeps its last residual. Every element still iterates
    until all satisfy ``|f| < tolerance`` (stopping converged elements early would move their
    answers by up to the tolerance).

    Parameters
    ----------
    fun : callable
        ``fun(x, index) -> (residual, derivative)``: the residual and derivative at the
        elements ``index`` (integer indices into the flattened ``x0``) with iterates ``x``,
        1-D arrays of the length of ``index``.
    x0, tolerance, max_iter, max_step
        As :func:`newton_elementwise`.

    Returns
    -------
    x, residual, converged : ndarray
        As :func:`newton_elementwise`, with the shape of ``x0``.
    """
    x0 = np.asarray(x0, dtype=float)
    shape = x0.shape
    x = x0.ravel().copy()
    tol = np.broadcast_to(np.asarray(tolerance, dtype=float), shape).ravel()
    f = np.full(x.shape, np.inf)
    active = np.arange(x.size)
    for _ in range(max_iter):
        fa, dfa = fun(x[active], active)
        f[active] = fa
        if np.all(np.abs(f) < tol):
            return x.reshape(shape), f.reshape(shape), np.ones(shape, dtype=bool)
        with np.errstate(divide="ignore", invalid="ignore"):
            moved = x[active] - np.clip(fa / dfa, -max_step, max_step)
        keep = moved != x[active]          # NaN iterates stay active, as in newton_elementwise
        x[active] = moved
        active = active[keep]
        if active.size == 0:               # every element at a fixed point: further steps change nothing
            break
    return x.reshape(shape), f.reshape(shape), (np.abs(f) < tol).reshape(shape)


def anderson_bjorck_root(fun: Callable[[np.ndarray], np.ndarray], lo, hi, xtol, f_lo, f_hi, max_iter: int = 12):
    """Element-wise bracketed root by regula falsi with the Anderson-Bjorck end scaling, then ITP.

    For a function decreasing through its root in a narrow bracket about a good
    guess: each step interpolates linearly between the ends (kept at least
    ``xtol/2`` inside them), and an end kept twice in a row has its residual scaled
    by ``1 - f_new/f_old`` (0.5 where that is not positive), so that both ends
    converge (Anderson & Bjorck, BIT 13, 1973; superlinear, order about 1.7). After
    ``max_iter`` steps the elements not yet converged finish by :func:`itp_root`
    on their current bracket, which keeps bisection's worst case. Each step works on,
    and evaluates, only the elements still iterating (``fun.at`` as in :func:`itp_root`).
    Arguments and results as :func:`itp_root` (``f_lo``, ``f_hi`` required; ``iterations``
    counts both stages).
    """
    lo, hi = np.broadcast_arrays(np.asarray(lo, float), np.asarray(hi, float))
    shape = lo.shape
    fa = np.broadcast_to(np.asarray(f_lo, float), shape).ravel().copy()
    fb = np.broadcast_to(np.asarray(f_hi, float), shape).ravel().copy()
    bracketed = (fa >= 0.0) & (fb <= 0.0)
    if not bracketed.all():
        return itp_root(fun, lo, hi, xtol, f_lo, f_hi)
    at = _subset_caller(fun, lo)
    a, b = lo.ravel().copy(), hi.ravel().copy()
    eps = 0.5 * np.broadcast_to(np.asarray(xtol, float), shape).ravel()
    done = (b - a <= 2.0 * eps) | (fa == 0.0) | (fb == 0.0)
    a = np.where(fb == 0.0, b, a)
    b = np.where(fa == 0.0, a, b)
    act = np.flatnonzero(~done)            # the elements still iterating, and their working arrays
    wa, wb, wfa, wfb, weps = a[act], b[act], fa[act], fb[act], eps[act]
    wga, wgb = wfa.copy(), wfb.copy()      # the scaled end residuals used for the interpolation
    kept = np.zeros(act.size, np.int8)     # +1: a was replaced last (b kept), -1: b was replaced last
    j = 0
    while act.size and j < max_iter:
        # ga > 0 > gb on every element still iterating (an end's residual is replaced by a nonzero
        # one of its sign and only ever scaled by a positive factor), so ga - gb > 0
        x = (wb * wga - wa * wgb) / (wga - wgb)
        x = np.minimum(np.maximum(x, wa + weps), wb - weps)
        fx = at(x, act)
        j += 1
        up = fx > 0.0                       # root above x: x replaces a
        down = fx < 0.0
        a_new = ~down                       # x replaces a where the root is above it or fx = 0 (or NaN)
        b_new = ~up
        # the end kept twice in a row has its residual scaled (Anderson-Bjorck)
        scale_b = up & (kept == 1)
        if scale_b.any():
            m = 1.0 - fx[scale_b] / wga[scale_b]
            wgb[scale_b] *= np.where(m > 0.0, m, 0.5)
        scale_a = down & (kept == -1)
        if scale_a.any():
            m = 1.0 - fx[scale_a] / wgb[scale_a]
            wga[scale_a] *= np.where(m > 0.0, m, 0.5)
        np.copyto(wa, x, where=a_new)
        np.copyto(wfa, fx, where=a_new)
        np.copyto(wga, fx, where=a_new)
        np.copyto(wb, x, where=b_new)
        np.copyto(wfb, fx, where=b_new)
        np.copyto(wgb, fx, where=b_new)
        kept[up] = 1
        kept[down] = -1
        finished = (a_new & b_new) | (wb - wa <= 2.0 * weps)
        if finished.any():
            a[act], b[act] = wa, wb
            going = ~finished
            act, wa, wb, wfa, wfb, weps, wga, wgb, kept = (
                v[going] for v in (act, wa, wb, wfa, wfb, weps, wga, wgb, kept))
    if act.size:
        x_left, _, k = itp_root(_Subset(at, act), wa, wb, 2.0 * weps, wfa, wfb)
        out = 0.5 * (a + b)
        out[act] = x_left
        return out.reshape(shape), bracketed.reshape(shape), j + k
    return (0.5 * (a + b)).reshape(shape), bracketed.reshape(shape), j
