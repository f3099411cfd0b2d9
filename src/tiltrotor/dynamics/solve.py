"""Simulation, linearisation and trim of any :class:`~tiltrotor.dynamics.DynamicModel`."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from tiltrotor.dynamics.linear import LinearModel
from tiltrotor.dynamics.response import TimeResponse
from tiltrotor.dynamics.system import _indices, units_of
from tiltrotor.errors import ConvergenceError, InputError
from tiltrotor.numerics import newton_batched

METHODS = ("rk4", "exponential", "expm", "RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


def rk4_step(f: Callable, t: float, y: np.ndarray, h: float) -> np.ndarray:
    """One classical Runge-Kutta step of ``y' = f(t, y)`` (Hairer, Norsett & Wanner, *Solving ODE I*, II.1)."""
    k1 = f(t, y)
    k2 = f(t + 0.5 * h, y + 0.5 * h * k1)
    k3 = f(t + 0.5 * h, y + 0.5 * h * k2)
    k4 = f(t + h, y + h * k3)
    return y + (h / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)


def exponential_euler_matrix(jacobian: np.ndarray, h: float) -> np.ndarray:
    """h phi_1(h A) = int_0^h exp(s A) ds of the exponential Euler step, (n, n).

    From the matrix exponential of the augmented matrix [[h A, h I], [0, 0]],
    whose upper-right block is h phi_1(h A) (Van Loan, *Computing integrals
    involving the matrix exponential*, IEEE TAC 23(3), 1978), so a singular A
    (free position and heading states) needs no inverse.
    """
    from scipy.linalg import expm

    a = np.asarray(jacobian, float)
    n = a.shape[0]
    big = np.zeros((2 * n, 2 * n))
    big[:n, :n], big[:n, n:] = a * h, np.eye(n) * h
    return expm(big)[:n, n:]


def exponential_phi_matrices(jacobian: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """(h phi_1(h A), h phi_2(h A)) of the second-order exponential multistep step, each (n, n).

    phi_1(z) = (e^z - 1) / z and phi_2(z) = (e^z - 1 - z) / z^2, from one matrix exponential of
    h [[A, I, 0], [0, 0, I], [0, 0, 0]], whose first block row is [exp(h A), h phi_1(h A), h^2 phi_2(h A)]
    (Van Loan, IEEE TAC 23(3), 1978; Hochbruck & Ostermann, Acta Numerica 19 (2010), sec. 2.1): no
    inverse of A, which may be singular. The first block equals :func:`exponential_euler_matrix` to round-off.
    """
    from scipy.linalg import expm

    a = np.asarray(jacobian, float)
    n = a.shape[0]
    big = np.zeros((3 * n, 3 * n))
    big[:n, :n], big[:n, n:2 * n], big[n:2 * n, 2 * n:] = a * h, np.eye(n) * h, np.eye(n) * h
    e = expm(big)
    return e[:n, n:2 * n], e[:n, 2 * n:] / h


def exponential_euler_step(f: Callable, t: float, y: np.ndarray, h: float, phi_h: np.ndarray) -> np.ndarray:
    """One exponential Euler step y + h phi_1(h A) f(t, y) with a frozen Jacobian A (:func:`exponential_euler_matrix`).

    Hochbruck & Ostermann, *Exponential integrators*, Acta Numerica 19 (2010),
    eq. (2.29) for y' = A y + g(y) written with f = A y + g: exact for a
    linear model whose Jacobian is A (the stiff rotor modes are propagated by
    exp(h A) at any step), first order in the remainder g otherwise.
    """
    return y + phi_h @ f(t, y)


def _input_function(u, times: np.ndarray, nu: int) -> Callable[[float], np.ndarray]:
    """u(t): None (zero), a constant (n_u,), samples (n_t, n_u) at ``times`` (linear between) or a callable."""
    if u is None:
        zero = np.zeros(nu)
        return lambda t: zero
    if callable(u):
        return lambda t: np.asarray(u(t), float).reshape(nu)
    arr = np.asarray(u, float)
    if arr.shape == (nu,):
        return lambda t: arr
    if arr.shape != (times.size, nu):
        raise InputError(f"simulate: u must be a callable, ({nu},) or ({times.size}, {nu}), got {arr.shape}")
    return lambda t: np.array([np.interp(t, times, arr[:, j]) for j in range(nu)])


def simulate(model, x0, times, u=None, method: str = "RK45", substeps: int = 1, rtol: float = 1e-8,
             atol: float = 1e-10, max_step: float = np.inf, metadata: dict | None = None,
             jacobian=None, outputs_per_step: int = 1) -> TimeResponse:
    """Integrate a model from ``x0`` and record it at ``times``.

    Parameters
    ----------
    model : DynamicModel
    x0 : array_like (n_x,)
        Initial state (SI).
    times : array_like (n_t,)
        Increasing output times [s]; the integration starts at ``times[0]``.
    u : None, array_like or callable
        Inputs: None (zero), constant (n_u,), samples (n_t, n_u) at ``times``
        (linear interpolation) or ``u(t) -> (n_u,)``.
    method : str
        'rk4': classical Runge-Kutta with ``substeps`` fixed steps per output
        interval; 'exponential': the exponential Euler method with the frozen
        ``jacobian`` (:func:`exponential_euler_step`), ``substeps`` fixed steps
        per output interval, one ``derivatives`` call per step, the input
        sampled at the middle of each step (a step input that switches on the
        grid is then taken at its exact time, a smooth one to second order);
        'expm': exact discretisation of a :class:`LinearModel` on a
        uniform grid with inputs held over each interval (zero-order hold);
        otherwise a :func:`scipy.integrate.solve_ivp` method ('RK45', ...)
        with ``rtol``, ``atol``, ``max_step``.
    metadata : dict, optional
        Stored in the response.
    jacobian : array_like (n_x, n_x), optional
        The frozen d(x_dot)/dx of method 'exponential' (e.g. the ``A`` of
        :func:`linearize` about the operating point); required by it.
    outputs_per_step : int
        Method 'exponential' on uniform ``times`` with ``substeps=1``: one step
        spans this many output intervals, the states between from the same
        step's continuous form x_n + s phi_1(s A) f_n, 0 < s <= h (no further
        ``derivatives`` calls).

    Returns
    -------
    TimeResponse

    Raises
    ------
    InputError
        For a bad argument, or when the state becomes non-finite (diverged).
    ConvergenceError
        When the adaptive integrator fails.
    """
    times = np.asarray(times, float)
    if times.ndim != 1 or times.size < 1 or np.any(np.diff(times) <= 0):
        raise InputError("simulate: times must be a strictly increasing 1-D array")
    if method not in METHODS:
        raise InputError(f"simulate: method must be one of {', '.join(METHODS)}")
    nx, nu = len(model.state_names), len(model.input_names)
    x0 = np.asarray(x0, float)
    if x0.shape != (nx,):
        raise InputError(f"simulate: x0 must have {nx} entries, got {x0.shape}")
    u_of = _input_function(u, times, nu)

    if method == "expm":
        X = _expm_march(model, x0, times, u_of)
    elif method == "exponential" and outputs_per_step != 1:
        X = _exponential_dense(model, x0, times, u_of, jacobian, outputs_per_step, substeps)
    elif method in ("rk4", "exponential"):
        if substeps < 1:
            raise InputError("simulate: substeps must be >= 1")
        if method == "rk4":
            f = lambda t, x: np.asarray(model.derivatives(t, x, u_of(t)), float)
            step = rk4_step
        else:
            jac = None if jacobian is None else np.asarray(jacobian, float)
            if jac is None or jac.shape != (nx, nx) or not np.all(np.isfinite(jac)):
                raise InputError(f"simulate: method 'exponential' needs a finite ({nx}, {nx}) jacobian")
            phis: dict = {}

            def step(_, t, x, h):
                phi = phis.get(h)
                if phi is None:
                    phi = phis[h] = exponential_euler_matrix(jac, h)
                mid = u_of(t + 0.5 * h)                   # the input at the middle of the step (docstring)
                return exponential_euler_step(lambda tt, xx: np.asarray(model.derivatives(tt, xx, mid), float),
                                              t, x, h, phi)
            f = None
        X = np.empty((times.size, nx))
        X[0] = x = x0
        dt = np.diff(times)
        uniform = dt.size > 0 and np.allclose(dt, dt[0], rtol=1e-12, atol=0.0)
        for i in range(times.size - 1):
            # a uniform grid: one step h and t_k = t_0 + k h (no drift of the step with the grid's round-off)
            h = (dt[0] if uniform else dt[i]) / substeps
            with np.errstate(over="ignore", invalid="ignore"):     # divergence is reported below
                for j in range(substeps):
                    t_k = times[0] + (i * substeps + j) * h if uniform else times[i] + j * h
                    x = step(f, t_k, x, h)
            if not np.all(np.isfinite(x)):
                raise InputError(f"simulate: the response diverged (non-finite state at t = {times[i + 1]:.4g} s); "
                                 "reduce the step or the disturbance")
            X[i + 1] = x
    else:
        from scipy.integrate import solve_ivp

        sol = solve_ivp(lambda t, x: np.asarray(model.derivatives(t, x, u_of(t)), float), (times[0], times[-1]), x0,
                        method=method, t_eval=times, rtol=rtol, atol=atol, max_step=max_step)
        if not sol.success:
            raise ConvergenceError(f"simulate ({method})", {"message": sol.message}, {"t_s": float(sol.t[-1])},
                                   int(sol.nfev))
        X = sol.y.T
    U = np.array([u_of(t) for t in times]).reshape(times.size, nu)
    Y = np.array([np.asarray(model.outputs(t, x, uu), float) for t, x, uu in zip(times, X, U)])
    Y = Y.reshape(times.size, len(model.output_names))
    return TimeResponse(times, X, U, Y, tuple(model.state_names), tuple(model.input_names),
                        tuple(model.output_names), units_of(model, "state"), units_of(model, "input"),
                        units_of(model, "output"), dict(metadata or {}))


def _exponential_dense(model, x0, times, u_of, jacobian, per_step, substeps) -> np.ndarray:
    """The 'exponential' march with steps of ``per_step`` output intervals and its continuous form between."""
    nx = x0.size
    jac = None if jacobian is None else np.asarray(jacobian, float)
    if jac is None or jac.shape != (nx, nx) or not np.all(np.isfinite(jac)):
        raise InputError(f"simulate: method 'exponential' needs a finite ({nx}, {nx}) jacobian")
    dt = np.diff(times)
    if int(per_step) != per_step or per_step < 1 or substeps != 1 or dt.size == 0 \
            or not np.allclose(dt, dt[0], rtol=1e-12, atol=0.0):
        raise InputError("simulate: outputs_per_step needs an integer >= 1, substeps=1 and uniform times")
    per_step, d = int(per_step), float(dt[0])
    phis = [exponential_euler_matrix(jac, (j + 1) * d) for j in range(per_step)]
    X = np.empty((times.size, nx))
    X[0] = x = np.asarray(x0, float)
    for n, i0 in enumerate(range(0, times.size - 1, per_step)):
        t_n = times[0] + i0 * d
        with np.errstate(over="ignore", invalid="ignore"):
            f = np.asarray(model.derivatives(t_n, x, u_of(t_n + 0.5 * per_step * d)), float)
            for j in range(min(per_step, times.size - 1 - i0)):
                X[i0 + j + 1] = x + phis[j] @ f
        x = X[min(i0 + per_step, times.size - 1)]
        if not np.all(np.isfinite(x)):
            raise InputError(f"simulate: the response diverged (non-finite state at t = {t_n:.4g} s); "
                             "reduce the step or the disturbance")
    return X


def _expm_march(model, x0, times, u_of):
    from scipy.linalg import expm

    if not isinstance(model, LinearModel):
        raise InputError("simulate: method 'expm' needs a LinearModel")
    dt = np.diff(times)
    if times.size > 1 and not np.allclose(dt, dt[0]):
        raise InputError("simulate: method 'expm' needs uniform times")
    X = np.empty((times.size, x0.size))
    X[0] = x0
    if times.size == 1:
        return X
    nx, nu = model.A.shape[0], model.B.shape[1]
    step = expm(model.A * dt[0])
    drive = None
    if nu and np.any(model.B):
        big = np.zeros((nx + nu, nx + nu))
        big[:nx, :nx], big[:nx, nx:] = model.A, model.B
        drive = expm(big * dt[0])[:nx, nx:]           # zero-order hold (Franklin, Powell & Workman, sec. 4.3)
    for k in range(1, times.size):
        X[k] = step @ X[k - 1]
        if drive is not None:
            X[k] += drive @ u_of(times[k - 1])
    return X


def linearize(model, x0, u0, t: float = 0.0, step: float = 1e-6) -> LinearModel:
    """Jacobians of a model at (t, x0, u0) by central differences.

    ``A = d f/d x``, ``B = d f/d u``, ``C = d g/d x``, ``D = d g/d u`` with the
    perturbation ``h_i = step max(1, |z_i|)`` of each entry (error O(h^2)).

    Returns
    -------
    LinearModel
        Deviation model about the operating point (``x0``, ``u0`` stored), with the model's names and units.
    """
    x0, u0 = np.asarray(x0, float), np.asarray(u0, float)
    nx, nu = len(model.state_names), len(model.input_names)
    if x0.shape != (nx,) or u0.shape != (nu,):
        raise InputError(f"linearize: x0 must have {nx} and u0 {nu} entries")
    f = lambda x, u: np.asarray(model.derivatives(t, x, u), float)
    g = lambda x, u: np.asarray(model.outputs(t, x, u), float)

    def jac(fun, z0, other, first):
        cols = []
        for i in range(z0.size):
            h = step * max(1.0, abs(z0[i]))
            e = np.zeros(z0.size)
            e[i] = h
            plus = fun(z0 + e, other) if first else fun(other, z0 + e)
            minus = fun(z0 - e, other) if first else fun(other, z0 - e)
            cols.append((plus - minus) / (2 * h))
        return np.stack(cols, 1) if cols else np.zeros((fun(x0, u0).size, 0))

    A, B = jac(f, x0, u0, True), jac(f, u0, x0, False)
    C, D = jac(g, x0, u0, True), jac(g, u0, x0, False)
    return LinearModel(A, B, C.reshape(-1, nx), D.reshape(-1, nu), tuple(model.state_names),
                       tuple(model.input_names), tuple(model.output_names), units_of(model, "state"),
                       units_of(model, "input"), units_of(model, "output"), x0=x0, u0=u0)


@dataclass(frozen=True)
class TrimPoint:
    """An equilibrium: state x, input u, the remaining x_dot and the Newton iterations."""

    x: np.ndarray
    u: np.ndarray
    x_dot: np.ndarray
    iterations: int


def trim(model, x0, u0, free_states=None, free_inputs=(), equations=None, t: float = 0.0, tol: float = 1e-10,
         max_iter: int = 50, max_step=None) -> TrimPoint:
    """Solve ``x_dot(t, x, u)[equations] = 0`` for the free states and inputs.

    Newton iteration with a batched difference Jacobian and line search
    (:func:`tiltrotor.numerics.newton_batched`); the fixed entries keep their
    values in ``x0``, ``u0``.

    Parameters
    ----------
    model : DynamicModel
    x0, u0 : array_like
        Initial guess and fixed values.
    free_states, free_inputs : sequence of str or int
        Unknowns (default: every state, no input).
    equations : sequence of str or int, optional
        States whose derivative must vanish (default: all).
    tol : float
        On max |x_dot| of the equations.
    max_step : float or array_like, optional
        Largest Newton change of each unknown (default unlimited).

    Raises
    ------
    InputError
        When the number of unknowns differs from the number of equations.
    ConvergenceError
        With the residuals and the last iterate by name.
    """
    x0, u0 = np.array(x0, float), np.array(u0, float)
    sx = _indices(model.state_names, free_states, "state")
    su = _indices(model.input_names, free_inputs, "input") if free_inputs is not None else np.zeros(0, int)
    eq = _indices(model.state_names, equations, "state")
    n = sx.size + su.size
    if n != eq.size or n == 0:
        raise InputError(f"trim: {n} unknowns for {eq.size} equations")

    def split(z):
        x, u = x0.copy(), u0.copy()
        x[sx], u[su] = z[:sx.size], z[sx.size:]
        return x, u

    def residual(batch):
        return np.stack([np.asarray(model.derivatives(t, *split(z)), float)[eq] for z in batch])

    caps = np.full(n, np.inf) if max_step is None else np.broadcast_to(np.asarray(max_step, float), (n,))
    z, res, it, ok = newton_batched(residual, np.r_[x0[sx], u0[su]], caps, tol, max_iter)
    x, u = split(z)
    if not ok:
        names = [model.state_names[i] for i in sx] + [model.input_names[i] for i in su]
        raise ConvergenceError("dynamics.trim", {f"d({model.state_names[i]})/dt": float(r) for i, r in zip(eq, res)},
                               dict(zip(names, z.tolist())), it)
    return TrimPoint(x, u, np.asarray(model.derivatives(t, x, u), float), it)
