"""The phi matrices of the exponential integrators and the speculative Newton of the rotor solve.

Closed forms: h phi_1(h a) = (e^(h a) - 1) / a and h phi_2(h a) = (e^(h a) - 1 - h a) / (h a^2) for a
diagonal matrix (each entry a scalar problem), and for a singular matrix the limits h and h / 2. The
second-order exponential multistep step (exponential Adams-Bashforth 2, Hochbruck & Ostermann, Acta
Numerica 19, 2010, sec. 2.5) on a linear problem with a Jacobian that is deliberately off converges at
second order (error ratio 4 per halving), exponential Euler at first order (ratio 2). Cross-check:
:func:`~tiltrotor.numerics.newton_speculative` follows the iterates of
:func:`~tiltrotor.numerics.newton_batched` in fewer calls.
"""

from __future__ import annotations

import numpy as np
import pytest

from tiltrotor.dynamics.solve import exponential_euler_matrix, exponential_phi_matrices
from tiltrotor.numerics import newton_batched, newton_speculative


def test_phi_matrices_equal_the_scalar_closed_forms():
    a = np.array([-3.0, -0.5, 0.7])
    h = 0.3
    p1, p2 = exponential_phi_matrices(np.diag(a), h)
    np.testing.assert_allclose(np.diag(p1), np.expm1(h * a) / a, rtol=1e-13)
    np.testing.assert_allclose(np.diag(p2), (np.expm1(h * a) - h * a) / (h * a**2), rtol=1e-11)
    np.testing.assert_allclose(p1, exponential_euler_matrix(np.diag(a), h), rtol=1e-14, atol=1e-16)


def test_phi_matrices_of_a_singular_matrix_are_the_limits():
    """phi_1(0) = 1, phi_2(0) = 1/2: a free integrator (position, heading) needs no inverse."""
    p1, p2 = exponential_phi_matrices(np.zeros((2, 2)), 0.4)
    np.testing.assert_allclose(p1, 0.4 * np.eye(2), atol=1e-15)
    np.testing.assert_allclose(p2, 0.2 * np.eye(2), atol=1e-15)


def _integrate(order: int, h: float, t_end: float = 2.0) -> float:
    """y' = A y + sin(y_0) e_1 from (1, 0) with the frozen Jacobian A + 0.3 I (not the true one)."""
    a = np.array([[-2.0, 1.0], [-1.0, -0.5]])
    f = lambda y: a @ y + np.array([np.sin(y[0]), 0.0])  # noqa: E731
    jac = a + 0.3 * np.eye(2)
    p1, p2 = exponential_phi_matrices(jac, h)
    y, prev = np.array([1.0, 0.0]), None
    for _ in range(int(round(t_end / h))):
        fy = f(y)
        step = y + p1 @ fy
        if order == 2 and prev is not None:
            step = step + p2 @ (fy - prev[1] - jac @ (y - prev[0]))
        prev, y = (y, fy), step
    return y


@pytest.mark.parametrize("order, ratio", [(1, 2.0), (2, 4.0)])
def test_exponential_methods_converge_at_their_order(order, ratio):
    from scipy.integrate import solve_ivp

    a = np.array([[-2.0, 1.0], [-1.0, -0.5]])
    ref = solve_ivp(lambda t, y: a @ y + np.array([np.sin(y[0]), 0.0]), (0.0, 2.0), [1.0, 0.0],
                    rtol=1e-12, atol=1e-14).y[:, -1]
    e = [np.max(np.abs(_integrate(order, h) - ref)) for h in (0.1, 0.05, 0.025)]
    assert e[0] / e[1] == pytest.approx(ratio, rel=0.15)
    assert e[1] / e[2] == pytest.approx(ratio, rel=0.1)


def _problem():
    calls = {"n": 0, "rows": 0}

    def fun(z):
        calls["n"] += 1
        calls["rows"] += z.shape[0]
        return np.stack([z[:, 0] ** 3 + z[:, 1] - 1.0, np.sin(z[:, 1]) + z[:, 0] * z[:, 1] - 0.3], 1)

    return fun, calls


def test_speculative_newton_takes_the_iterates_of_the_sequential_one_in_fewer_calls():
    fun, calls = _problem()
    z_a, r_a, it_a, ok_a = newton_batched(fun, np.array([0.5, 0.5]), np.ones(2), 1e-13, 40)
    n_seq = calls["n"]
    fun, calls = _problem()
    z_b, r_b, it_b, ok_b = newton_speculative(fun, np.array([0.5, 0.5]), np.ones(2), 1e-13, 40)
    assert ok_a and ok_b and it_a == it_b
    np.testing.assert_allclose(z_b, z_a, rtol=1e-14)
    assert calls["n"] < n_seq                              # 8 calls against 12 (measured)


def test_speculative_newton_reports_a_failing_function_as_not_converged():
    def fun(z):
        raise FloatingPointError("bad")

    z, r, it, ok = newton_speculative(fun, np.array([0.5, 0.5]), np.ones(2), 1e-13, 40)
    assert not ok and np.all(np.isnan(r)) and np.array_equal(z, [0.5, 0.5])
