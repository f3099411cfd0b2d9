"""Feedback design for whirl flutter: wingtip motion to cyclic pitch (TM 88315 architecture).

The plant is the whirl-flutter :class:`~tiltrotor.dynamics.LinearModel` of
:meth:`tiltrotor.aeroelastic.proprotor_wing.WhirlFlutterModel.linear_models` (open loop: inputs the sine
and cosine cyclic pitch [rad], outputs the wingtip beam u, chord w [m], torsion p [rad], their rates and
accelerations). The TM 88315 law (eqs. 116-117, :func:`~tiltrotor.aeroelastic.proprotor_wing.feedback_matrices`)
is the static output feedback ``u = G y`` with the twelve gains placed in G (2 x 9): row 0 theta_s,
row 1 theta_c; columns 3-5 the rates, 6-8 the accelerations of (u, w, p). Sign convention: a positive
gain adds positive cyclic per positive wingtip rate (u up, w forward, p nose up), as the paper and
:meth:`~tiltrotor.aeroelastic.proprotor_wing.WhirlFlutterModel.closed_loop` (a test checks that this
module's closed loop equals ``state_matrix(speeds, gains)``).

**Gain optimisation** (:func:`optimise_gains`). The damping-boundary speed ``V_zeta`` is the lowest
airspeed where the least-damped mode's damping ratio falls below ``zeta_min`` (``zeta_min = 0``: the
flutter speed). On the fixed airspeed grid ``V_j`` the margin of mode k is
``g_jk = Re lambda_jk + zeta_min |lambda_jk|`` (<= 0 when the mode has at least zeta_min); the modes are
aggregated per speed by the Kreisselmeier-Steinhauser smooth maximum ``G_j = KS_rho(g_jk)`` and
``V_zeta`` is the first upward zero crossing of ``G_j``, interpolated linearly
(:func:`tiltrotor.control.output_feedback.first_crossing`). Its gradient with respect to the gains
follows from the analytic eigenvalue sensitivities ``d lambda = w^H dA v / (w^H v)``
(:func:`tiltrotor.control.output_feedback.eigen_sensitivities`), batched over all airspeeds. The
optimiser is SLSQP (scipy.optimize, Kraft 1988) maximising ``V_zeta`` subject to the gain-norm limit
``|k|_2 <= K_max`` on the scaled gains ``k_i`` (rate gains as given, rad per m/s or rad per rad/s;
acceleration gains times a reference frequency ``omega_ref``, the open-loop flutter frequency, so both
are cyclic pitch per unit wingtip velocity at that frequency). Satisfying ``zeta >= zeta_min`` over the
whole range below ``V_zeta`` is built in: ``V_zeta`` is the end of that range.

**LQR comparison** (:func:`lqr_design`): an LQR state feedback ``u = -K x`` at a design airspeed
(:func:`tiltrotor.control.design_lqr`, the weights: the wing modal energy, ``q^T Omega_w^2 q + q_dot^T q_dot``
on the wing coordinates, and ``r`` per rad^2 of cyclic), a Kalman observer from the wingtip rate and
acceleration sensors (python-control ``lqe``; the LQG compensator as a reference), and the projection of
K onto the static output feedback the paper's architecture allows
(:func:`tiltrotor.control.output_feedback.project_state_feedback`, weighted by the closed-loop state
covariance under unit white modal forces on the wing).

**Margins** (:func:`cyclic_margins`): the loop broken at each cyclic-pitch actuator in turn, the other
closed (loop-at-a-time), from the frequency response.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tiltrotor.aeroelastic.proprotor_wing import GAIN_NAMES
from tiltrotor.control.output_feedback import (damping_margin, eigen_sensitivities, first_crossing, ks_max,
                                               loop_margins, loop_transfer, project_state_feedback)
from tiltrotor.errors import InputError

__all__ = ["GAIN_NAMES", "gain_position", "gain_matrix", "gains_of", "FeedbackProblem", "GainOptimisation",
           "optimise_gains", "LqrComparison", "lqr_design", "cyclic_margins", "stability_boundary"]

_SENSOR = {"u": 0, "w": 1, "p": 2}
_CHANNEL = {"s": 0, "c": 1}
#: the TM 88315 law selected in the paper (Fig. 18a), rad per m/s
PAPER_LAW = {"wcd": -0.03}


def gain_position(name: str) -> tuple[int, int]:
    """(row, column) of a TM 88315 gain in G (2 x 9): rows (theta_s, theta_c), columns the 9 wingtip outputs."""
    if name not in GAIN_NAMES:
        raise InputError(f"unknown feedback gain '{name}'; names: {', '.join(GAIN_NAMES)}")
    offset = 6 if name.endswith("dd") else 3
    return _CHANNEL[name[1]], offset + _SENSOR[name[0]]


def gain_matrix(gains: dict | None) -> np.ndarray:
    """G (2, 9) of a dict of TM 88315 gains (SI: rad per m/s, m/s^2, rad/s, rad/s^2)."""
    G = np.zeros((2, 9))
    for name, value in (gains or {}).items():
        G[gain_position(name)] = float(value)
    return G


def gains_of(G, names=GAIN_NAMES) -> dict:
    """The named gains of G (2, 9)."""
    return {n: float(G[gain_position(n)]) for n in names}


# ----------------------------------------------------------------------------- the optimisation problem


@dataclass(frozen=True, eq=False)
class FeedbackProblem:
    """The open-loop plants over an airspeed grid and the design variables (module docstring).

    Attributes
    ----------
    speeds : ndarray (p,)
        Airspeeds [m/s], increasing.
    A, B, C, D : ndarray
        Open-loop plants (p, m, m), (p, m, 2), (p, 9, m), (p, 9, 2).
    names : tuple of str
        The gains designed.
    min_damping : float
        zeta_min [-].
    rho : float
        KS aggregation parameter [s].
    reference_frequency : float
        omega_ref [rad/s] scaling the acceleration gains.
    min_slope : float
        Extrapolation slope beyond the grid [1/s per m/s].
    base : dict
        Gains held fixed (not designed).
    """

    speeds: np.ndarray
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    names: tuple
    min_damping: float
    rho: float
    reference_frequency: float
    min_slope: float
    base: dict = field(default_factory=dict)

    @classmethod
    def from_model(cls, model, speeds, names=GAIN_NAMES, min_damping: float = 0.0, rho: float = 200.0,
                   base: dict | None = None, reference_frequency: float | None = None):
        """The problem of ``model`` over ``speeds``; ``reference_frequency`` [rad/s] overrides omega_ref (to share
        the scaling of another plant)."""
        speeds = np.atleast_1d(np.asarray(speeds, float))
        if speeds.size < 3 or np.any(np.diff(speeds) <= 0):
            raise InputError("gain optimisation: the airspeed grid needs at least 3 increasing speeds")
        if not 0.0 <= min_damping < 1.0:
            raise InputError(f"gain optimisation: the minimum damping ratio {min_damping} must be in [0, 1)")
        if getattr(model, "blades", None) is None:
            raise InputError("gain optimisation needs a rotor with blades (cyclic pitch is the actuator)")
        lms = model.linear_models(speeds)
        A = np.stack([m.A for m in lms])
        ok = np.all(np.isfinite(A), axis=(1, 2))
        if not ok.all():
            raise InputError(f"gain optimisation: the model cannot be trimmed at {np.count_nonzero(~ok)} airspeed(s) "
                             f"of the grid (first {speeds[~ok][0]:.1f} m/s); narrow the airspeed grid")
        B, C, D = (np.stack([getattr(m, k) for m in lms]) for k in ("B", "C", "D"))
        names = tuple(names)
        for n in names:
            gain_position(n)
        # omega_ref: frequency of the least-damped oscillatory open-loop mode at the grid point nearest its crossing
        lam = np.linalg.eigvals(A)
        g = lam.real + min_damping * np.abs(lam)
        osc = np.abs(lam.imag) > 1e-6
        top = np.where(osc, g, -np.inf).max(axis=1)
        j = int(np.argmin(np.abs(top)))
        k = int(np.argmax(np.where(osc[j], g[j], -np.inf)))
        omega_ref = float(abs(lam[j, k].imag)) if np.isfinite(top[j]) else 10.0
        if reference_frequency is not None:
            omega_ref = float(reference_frequency)
        slope = max(float(np.ptp(top[np.isfinite(top)])) / float(np.ptp(speeds)), 1e-6)
        return cls(speeds, A, B, C, D, names, float(min_damping), float(rho), omega_ref, 0.1 * slope,
                   dict(base or {}))

    @property
    def scale(self) -> np.ndarray:
        """Multiplier from the physical gain to the scaled variable k_i (1 or omega_ref)."""
        return np.array([self.reference_frequency if n.endswith("dd") else 1.0 for n in self.names])

    def gains(self, k) -> dict:
        """Physical gains (dict, SI) of the scaled variables k, with the fixed ``base`` gains."""
        out = dict(self.base)
        out.update({n: float(v) for n, v in zip(self.names, np.asarray(k, float) / self.scale)})
        return out

    def variables(self, gains: dict) -> np.ndarray:
        """Scaled variables of a gains dict (missing names: 0)."""
        return np.array([float((gains or {}).get(n, 0.0)) for n in self.names]) * self.scale

    def sensitivities(self, k):
        """Closed-loop eigenvalues (p, m) and d lambda / d k (p, m, n_k) at the scaled gains k."""
        G = gain_matrix(self.gains(k))
        lam, dG, _ = eigen_sensitivities(self.A, self.B, self.C, self.D, G)
        pos = [gain_position(n) for n in self.names]
        dk = np.stack([dG[:, :, r, c] for r, c in pos], -1) / self.scale
        return lam, dk

    def margins(self, k):
        """Aggregated margins G_j (p,) and gradients (p, n_k), and the eigenvalues."""
        lam, dk = self.sensitivities(k)
        g, dg = damping_margin(lam, dk, self.min_damping)
        # one member of each conjugate pair (they have the same margin)
        keep = lam.imag >= -1e-9 * (1.0 + np.abs(lam))
        G, w = ks_max(g, self.rho, axis=1, mask=keep)
        return G, np.einsum("pm,pmk->pk", w, dg), lam

    def boundary_speed(self, k):
        """(V_zeta [m/s], gradient [m/s per scaled gain], where: 'inside' | 'below' | 'above')."""
        G, dG, _ = self.margins(k)
        return first_crossing(self.speeds, G, dG, self.min_slope)


@dataclass(frozen=True)
class GainOptimisation:
    """Result of :func:`optimise_gains`.

    Attributes
    ----------
    gains : dict
        Optimised gains by name (SI).
    names : tuple
    boundary_speed_m_s, open_loop_boundary_m_s : float
        The smooth objective V_zeta (KS aggregate) with the optimised and with zero designed gains [m/s].
    where : str
        'inside' the grid, 'above' it (stable to the end: V_zeta extrapolated) or 'below'.
    gain_norm, max_gain : float
        |k|_2 of the scaled gains and its limit.
    reference_frequency : float
        omega_ref [rad/s].
    min_damping : float
    iterations, evaluations : int
    success : bool
    message : str
    starts : list of dict
        Each start's gains and objective.
    """

    gains: dict
    names: tuple
    boundary_speed_m_s: float
    open_loop_boundary_m_s: float
    where: str
    gain_norm: float
    max_gain: float
    reference_frequency: float
    min_damping: float
    iterations: int
    evaluations: int
    success: bool
    message: str
    starts: list = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"gains": dict(self.gains), "optimised_names": list(self.names),
                "boundary_speed_m_s": self.boundary_speed_m_s,
                "open_loop_boundary_speed_m_s": self.open_loop_boundary_m_s, "boundary_position": self.where,
                "gain_norm": self.gain_norm, "max_gain": self.max_gain,
                "reference_frequency_rad_s": self.reference_frequency, "min_damping": self.min_damping,
                "iterations": self.iterations, "evaluations": self.evaluations, "success": self.success,
                "message": self.message, "starts": list(self.starts)}


def optimise_gains(problem: FeedbackProblem, max_gain: float = 0.1, starts=None, maxiter: int = 100,
                   tol: float = 1e-6, others=()) -> GainOptimisation:
    """Maximise the damping-boundary speed over the gains (module docstring), SLSQP from several starts.

    Parameters
    ----------
    problem : FeedbackProblem
    max_gain : float
        K_max, the limit of |k|_2 (scaled gains: rad per m/s, rad per rad/s) [-].
    starts : list of dict, optional
        Starting gains (default: zero, the paper's law K_wcd = -0.03 scaled into the limit if wcd is
        designed, and the steepest-ascent direction at zero at half the limit).
    maxiter : int
        SLSQP iterations per start.
    others : sequence of FeedbackProblem
        Off-nominal plants (same gains and scaling) for a robust design: maximise the smallest boundary
        speed over ``problem`` and ``others`` (max-min in epigraph form: maximise t subject to V_i(k) >= t).
    """
    from scipy.optimize import minimize

    if others:
        return _optimise_robust(problem, list(others), max_gain, starts, maxiter, tol)

    if not (np.isfinite(max_gain) and max_gain > 0):
        raise InputError(f"gain optimisation: the gain-norm limit {max_gain} must be positive")
    n = len(problem.names)
    v_ref = float(problem.speeds[-1])

    def point(k):
        try:
            return problem.boundary_speed(k)
        except np.linalg.LinAlgError:
            return -np.inf, np.zeros(n), "singular"

    evaluate = _at_last_point(point)

    def f(k):
        v, _, _ = evaluate(k)
        return -v / v_ref if np.isfinite(v) else 1e3

    def jac(k):
        return -evaluate(k)[1] / v_ref

    cons = [{"type": "ineq", "fun": lambda k: (max_gain**2 - k @ k) / max_gain**2,
             "jac": lambda k: -2.0 * k / max_gain**2}]
    v0, d0, _ = evaluate(np.zeros(n))
    extra = [0.5 * max_gain * d0 / np.linalg.norm(d0)] if np.linalg.norm(d0) > 0 else []
    starts = _starts(problem, max_gain, starts, lambda: extra)
    best, runs, iters = None, [], 0
    for x0 in starts:
        res = minimize(f, x0, jac=jac, method="SLSQP", constraints=cons,
                       bounds=[(-max_gain, max_gain)] * n, options={"maxiter": maxiter, "ftol": tol})
        iters += int(res.nit)
        v, _, where = evaluate(res.x)
        runs.append({"start": problem.gains(x0), "boundary_speed_m_s": float(v), "success": bool(res.success),
                     "iterations": int(res.nit)})
        feasible = res.x @ res.x <= max_gain**2 * (1 + 1e-6)
        if feasible and np.isfinite(v) and (best is None or v > best[1]):
            best = (res.x, v, where, res)
    if best is None:
        raise InputError("gain optimisation: no start gave a feasible, finite result")
    x, v, where, res = best
    return GainOptimisation(problem.gains(x), problem.names, float(v), float(v0), where, float(np.linalg.norm(x)),
                            float(max_gain), problem.reference_frequency, problem.min_damping, iters,
                            evaluate.calls(), bool(res.success), str(res.message), runs)


def _at_last_point(fun):
    """``fun(k)`` remembered at the last gains k (SLSQP asks for the value and its gradient at the same k).

    The returned function has ``.calls()``: how many times ``fun`` ran.
    """
    last = {"key": None, "value": None, "calls": 0}

    def evaluate(k):
        key = tuple(np.round(k, 15))
        if key != last["key"]:
            last["calls"] += 1
            last["key"], last["value"] = key, fun(k)
        return last["value"]

    evaluate.calls = lambda: last["calls"]
    return evaluate


def _starts(problem, max_gain, starts, extra) -> list:
    """The SLSQP starts: the user's (gain dicts or vectors), or zero, the paper's law scaled inside the
    gain-norm limit and ``extra()``."""
    if starts is not None:
        return [problem.variables(s) if isinstance(s, dict) else np.asarray(s, float) for s in starts]
    out = [np.zeros(len(problem.names))]
    paper = problem.variables(PAPER_LAW)
    if np.any(paper):
        out.append(paper * min(1.0, 0.9 * max_gain / np.linalg.norm(paper)))
    return out + list(extra())


def _optimise_robust(problem, others, max_gain, starts, maxiter, tol) -> GainOptimisation:
    from scipy.optimize import minimize

    problems = [problem] + others
    for p in others:
        if p.names != problem.names or not np.allclose(p.scale, problem.scale):
            raise InputError("robust gain optimisation: every plant needs the same gains and scaling")
    n = len(problem.names)
    v_ref = float(problem.speeds[-1])

    def point(k):
        out = []
        for p in problems:
            try:
                out.append(p.boundary_speed(k)[:2])
            except np.linalg.LinAlgError:
                out.append((-1e3 * v_ref, np.zeros(n)))
        return np.array([o[0] for o in out]), np.stack([o[1] for o in out])

    evaluate = _at_last_point(point)

    cons = [{"type": "ineq", "fun": lambda x: (max_gain**2 - x[:n] @ x[:n]) / max_gain**2,
             "jac": lambda x: np.r_[-2.0 * x[:n] / max_gain**2, 0.0]},
            {"type": "ineq", "fun": lambda x: evaluate(x[:n])[0] / v_ref - x[n],
             "jac": lambda x: np.c_[evaluate(x[:n])[1] / v_ref, -np.ones(len(problems))]}]
    v0 = evaluate(np.zeros(n))[0]
    # the nominal optimum as a further start
    starts = _starts(problem, max_gain, starts,
                     lambda: [problem.variables(optimise_gains(problem, max_gain, maxiter=maxiter, tol=tol).gains)])
    best, runs, iters = None, [], 0
    for k0 in starts:
        x0 = np.r_[k0, evaluate(k0)[0].min() / v_ref]
        res = minimize(lambda x: -x[n], x0, jac=lambda x: np.r_[np.zeros(n), -1.0], method="SLSQP",
                       constraints=cons, bounds=[(-max_gain, max_gain)] * n + [(None, None)],
                       options={"maxiter": maxiter, "ftol": tol})
        iters += int(res.nit)
        # SLSQP may stop (iteration limit) outside the gain-norm ball: its last iterate pulled back onto the
        # ball, and the start itself, are the candidates of this run, the one with the higher worst boundary kept
        k_end = res.x[:n] * min(1.0, max_gain / max(float(np.linalg.norm(res.x[:n])), 1e-300))
        cands = [(float(evaluate(kk)[0].min()), kk) for kk in (k_end, np.asarray(k0, float))
                 if kk @ kk <= max_gain**2 * (1 + 1e-6)]
        cands = [c for c in cands if np.isfinite(c[0])]
        v, k = max(cands, key=lambda c: c[0]) if cands else (float("nan"), k_end)
        runs.append({"start": problem.gains(k0), "boundary_speed_m_s": v, "success": bool(res.success),
                     "iterations": int(res.nit)})
        if cands and (best is None or v > best[1]):
            best = (k, v, res)
    if best is None:
        raise InputError("robust gain optimisation: no start gave a feasible, finite result")
    k, v, res = best
    where = problems[int(np.argmin(evaluate(k)[0]))].boundary_speed(k)[2]
    return GainOptimisation(problem.gains(k), problem.names, v, float(v0.min()), where, float(np.linalg.norm(k)),
                            float(max_gain), problem.reference_frequency, problem.min_damping, iters,
                            evaluate.calls(), bool(res.success), str(res.message), runs)


def stability_boundary(model, speeds, gains: dict | None, min_damping: float = 0.0) -> dict:
    """First airspeed where any root's margin ``Re lambda + zeta_min |lambda|`` crosses zero (exact max over roots).

    Returns ``{"speed_m_s", "kind", "frequency_rad_s", "position"}``: kind 'oscillatory' (flutter) or
    'real' (divergence) from the critical root just past the crossing; speed None when every root keeps
    its margin over the grid (position 'above'), the first speed when it is violated there ('below').
    """
    speeds = np.asarray(speeds, float)
    lam = np.linalg.eigvals(model.state_matrix(speeds, gains))
    g = lam.real + min_damping * np.abs(lam)
    top = g.max(axis=1)
    vz, _, where = first_crossing(speeds, top, np.zeros((top.size, 1)), 1e300)
    if where == "above":
        return {"speed_m_s": None, "kind": None, "frequency_rad_s": None, "position": where}
    j = int(np.flatnonzero(top > 0)[0])
    crit = lam[j, int(np.argmax(g[j]))]
    kind = "real" if abs(crit.imag) <= 1e-7 * (1 + abs(crit)) else "oscillatory"
    return {"speed_m_s": float(vz) if where == "inside" else float(speeds[0]), "kind": kind,
            "frequency_rad_s": float(abs(crit.imag)), "position": where}


# ----------------------------------------------------------------------------- LQR comparison


@dataclass(frozen=True)
class LqrComparison:
    """LQR, LQG (observer) and the projected static law at one design airspeed.

    Attributes
    ----------
    speed_m_s : float
    state_gain : ndarray (2, m)
        K of u = -K x [rad per state unit].
    projected_gains : dict
        Static output gains (TM 88315 names) from the projection [SI].
    projection_residual : float
        Relative residual of the projection [-].
    lqr_eigenvalues, lqg_eigenvalues, projected_eigenvalues : ndarray
        Closed loop at the design speed [1/s].
    sensors : tuple of str
        Outputs used by the observer.
    control_weight : float
        r [per rad^2].
    observer_gain : ndarray (m, n_sensors)
        Kalman gain L of the observer.
    design_A, design_B, design_C, design_D : ndarray
        The design-speed plant on the sensors (the compensator's model, :meth:`lqg_state_matrices`).
    """

    speed_m_s: float
    state_gain: np.ndarray
    projected_gains: dict
    projection_residual: float
    lqr_eigenvalues: np.ndarray
    lqg_eigenvalues: np.ndarray
    projected_eigenvalues: np.ndarray
    sensors: tuple
    control_weight: float
    observer_gain: np.ndarray
    design_A: np.ndarray
    design_B: np.ndarray
    design_C: np.ndarray
    design_D: np.ndarray

    def to_dict(self) -> dict:
        eig = lambda ev: [[float(z.real), float(z.imag)] for z in ev if z.imag >= 0]
        top = lambda ev: float(np.max(ev.real))
        return {"design_speed_m_s": self.speed_m_s, "projected_gains": dict(self.projected_gains),
                "projection_residual": self.projection_residual, "sensors": list(self.sensors),
                "control_weight_per_rad2": self.control_weight,
                "lqr_max_real_1_s": top(self.lqr_eigenvalues), "lqg_max_real_1_s": top(self.lqg_eigenvalues),
                "projected_max_real_1_s": top(self.projected_eigenvalues),
                "lqr_eigenvalues": eig(self.lqr_eigenvalues), "lqg_eigenvalues": eig(self.lqg_eigenvalues)}

    def lqg_state_matrices(self, model, speeds) -> np.ndarray:
        """Closed loop of the plant at ``speeds`` with the fixed LQG compensator designed here, (p, 2m, 2m)."""
        lms = model.linear_models(speeds)
        A, B, C, D = (np.stack([getattr(m, k) for m in lms]) for k in ("A", "B", "C", "D"))
        idx = [m_.output_names.index(s) for m_, s in zip([lms[0]] * len(self.sensors), self.sensors)]
        Cs, Ds = C[:, idx], D[:, idx]
        K, L = self.state_gain, self.observer_gain
        Ad, Bd, Cd, Dd = self.design_A, self.design_B, self.design_C, self.design_D
        # controller: xh' = Ad xh + Bd u + L (y - Cd xh - Dd u),  u = -K xh
        Ac = Ad - Bd @ K - L @ (Cd - Dd @ K)
        p, m = A.shape[0], A.shape[1]
        out = np.zeros((p, 2 * m, 2 * m))
        out[:, :m, :m] = A
        out[:, :m, m:] = -B @ K
        out[:, m:, :m] = L @ Cs
        out[:, m:, m:] = Ac - L @ Ds @ K
        return out


def _wing_energy_weight(lm, model) -> np.ndarray:
    n = len(lm.coordinates)
    q = np.zeros(lm.n_states)
    w2 = np.zeros(n)
    freqs = np.asarray(model.support.frequencies, float)
    for i, c in enumerate(lm.coordinates):
        if c.kind.startswith("wing-") and i < freqs.size:
            w2[i] = freqs[i] ** 2
            q[n + i] = 1.0
    q[:n] = w2
    return np.diag(q)


def lqr_design(model, speed: float, names=GAIN_NAMES, control_weight: float = 1.0e4) -> LqrComparison:
    """LQR + Kalman observer from the wingtip rate and acceleration sensors, and the static projection.

    Parameters
    ----------
    model : WhirlFlutterModel
    speed : float
        Design airspeed [m/s].
    names : sequence of str
        The static gains the projection may use (TM 88315 names).
    control_weight : float
        r, weight per rad^2 of each cyclic input against the wing modal energy (J per unit mass-normalised
        amplitude) [-].
    """
    import control as ct
    from scipy.linalg import solve_continuous_lyapunov

    from tiltrotor.control import design_lqr

    lm = model.linear_model(float(speed))
    if not np.all(np.isfinite(lm.A)):
        raise InputError(f"LQR design: the model cannot be trimmed at {speed:.1f} m/s")
    Q = _wing_energy_weight(lm, model)
    design = design_lqr(lm, Q=Q, R=control_weight * np.eye(2))
    K = design.gain
    A, B, C, D = lm.A, lm.B, lm.C, lm.D
    sensors = tuple(lm.output_names[3:9])
    Cs, Ds = C[3:9], D[3:9]
    # Kalman observer: process noise on the wing modal forces (unit intensity), sensor noise 1e-6 of it
    n = len(lm.coordinates)
    E = np.zeros((lm.n_states, n))
    E[n:2 * n] = np.linalg.solve(lm.second_order.M, np.eye(n)) if lm.second_order is not None else np.eye(n)
    wing = [i for i, c in enumerate(lm.coordinates) if c.kind.startswith("wing-")]
    E = E[:, wing]
    # the observer sees y - Ds u: with u known this is the plant's C
    L, _, _ = ct.lqe(A, E, Cs, np.eye(len(wing)), 1e-6 * np.eye(len(sensors)))
    L = np.asarray(L)
    m = A.shape[0]
    Acl_lqr = A - B @ K
    big = np.block([[A, -B @ K], [L @ Cs, A - B @ K - L @ (Cs - Ds @ K) - L @ Ds @ K]])
    X = solve_continuous_lyapunov(Acl_lqr, -E @ E.T) if np.all(np.linalg.eigvals(Acl_lqr).real < 0) else np.eye(m)
    mask = np.zeros((2, 9), bool)
    for nm in names:
        mask[gain_position(nm)] = True
    G, resid = project_state_feedback(K, C, D, X, mask)
    proj = gains_of(G, names)
    Acl_p = model.state_matrix([float(speed)], proj)[0]
    return LqrComparison(float(speed), K, proj, resid, np.linalg.eigvals(Acl_lqr), np.linalg.eigvals(big),
                         np.linalg.eigvals(Acl_p), sensors, float(control_weight), L, A, B, Cs, Ds)


# ----------------------------------------------------------------------------- margins


def cyclic_margins(model, speed: float, gains: dict, frequencies=None) -> dict:
    """Loop-at-a-time gain and phase margins at the sine and cosine cyclic actuators.

    Returns ``{"theta_s": LoopMargins, "theta_c": LoopMargins}`` at airspeed ``speed`` [m/s]; the
    frequency grid defaults to 0.05 .. 3 Omega rad/s (4000 points, logarithmic).
    """
    lm = model.linear_model(float(speed))
    G = gain_matrix(gains)
    if frequencies is None:
        omega = float(getattr(getattr(model, "blades", None), "rotor_speed", 40.0))
        frequencies = np.logspace(np.log10(0.05), np.log10(3 * omega), 4000)
    out = {}
    for c, name in enumerate(lm.input_names):
        out[name] = loop_margins(*loop_transfer(lm.A, lm.B, lm.C, lm.D, G, c), frequencies)
    return out


# ----------------------------------------------------------------------------- time domain


def one_minus_cosine_gust(amplitude: float, duration: float, start: float = 0.0):
    """``w_g(t) = amplitude/2 (1 - cos(2 pi (t - start)/duration))`` on [start, start + duration], else 0 [m/s]."""
    if not (np.isfinite(amplitude) and duration > 0):
        raise InputError("gust: the amplitude must be finite and the duration > 0 s")

    def gust(t):
        s = (t - start) / duration
        return 0.5 * amplitude * (1.0 - np.cos(2 * np.pi * s)) if 0.0 <= s <= 1.0 else 0.0

    return gust


class WingtipFeedbackLoop:
    """An individual-blade simulator with the twelve-gain wingtip feedback closed, as a DynamicModel.

    ``u = u_ext + G_d y_rate + G_dd y_acc`` (TM 88315 eqs. 116-117) with the wingtip accelerations of
    the same instant: the algebraic loop ``u = f(u)`` (the accelerations depend on the cyclic) is solved
    by Newton's method with the Jacobian ``I - G_dd J``, ``J`` = d(tip acceleration)/d(cyclic) by central
    differences of the simulator at the undeformed state (a preconditioner only: the iteration stops
    when the residual is below 1e-12 rad). Rate-only gains need no iteration.

    Parameters
    ----------
    sim : BladeSimulator
        Built without gains (its own rate loop is not used).
    gains : dict
        TM 88315 gains by name (SI).
    """

    def __init__(self, sim, gains: dict):
        G = gain_matrix(gains)
        self.sim, self.gains = sim, dict(gains)
        self.Gd, self.Gdd = G[:, 3:6], G[:, 6:9]
        z0, h = np.zeros(sim.n_coordinates), 1e-6
        J = np.stack([(sim.tip(sim.acceleration(0.0, z0, z0, h * e)[:sim.n_wing])
                       - sim.tip(sim.acceleration(0.0, z0, z0, -h * e)[:sim.n_wing])) / (2 * h) for e in np.eye(2)], 1)
        self._newton = np.linalg.inv(np.eye(2) - self.Gdd @ J)
        self.state_names = tuple(sim.state_names)
        self.input_names = tuple(sim.input_names)
        self.output_names = tuple(sim.output_names) + ("tip_beam_acceleration", "tip_chord_acceleration",
                                                       "tip_torsion_acceleration", "theta_s_applied",
                                                       "theta_c_applied")
        self.state_units = tuple(sim.state_units)
        self.input_units = tuple(sim.input_units)
        self.output_units = tuple(sim.output_units) + ("m/s^2", "m/s^2", "rad/s^2", "rad", "rad")

    def _solve(self, t, x, u_ext):
        sim = self.sim
        n, nw = sim.n_coordinates, sim.n_wing
        z, zd = x[:n], x[n:]
        base = np.asarray(u_ext, float) + self.Gd @ sim.tip(zd[:nw])
        u = base.copy()
        acc = sim.acceleration(t, z, zd, u)
        if np.any(self.Gdd):
            for _ in range(20):
                r = u - (base + self.Gdd @ sim.tip(acc[:nw]))
                if np.max(np.abs(r)) < 1e-12:
                    break
                u = u - self._newton @ r
                acc = sim.acceleration(t, z, zd, u)
        return u, acc

    def derivatives(self, t, x, u):
        n = self.sim.n_coordinates
        _, acc = self._solve(t, x, u)
        return np.concatenate([x[n:], acc])

    def outputs(self, t, x, u):
        sim = self.sim
        n, nw = sim.n_coordinates, sim.n_wing
        cyc, acc = self._solve(t, x, u)
        return np.concatenate([sim.tip(x[:nw]), sim.tip(x[n:n + nw]), sim.tip(acc[:nw]), cyc])


@dataclass(frozen=True)
class GustResponse:
    """Closed-loop gust response of the individual-blade simulator (:func:`gust_response`).

    Attributes
    ----------
    response : TimeResponse
    cyclic_amplitude_deg, cyclic_rate_deg_s : float
        Largest |theta_s|, |theta_c| [deg] and their largest rate [deg/s] (finite differences).
    limits : dict
        {"amplitude_deg", "rate_deg_s"} the actuator limits given (None: not checked).
    within_limits : bool or None
    """

    response: object
    cyclic_amplitude_deg: float
    cyclic_rate_deg_s: float
    limits: dict
    within_limits: bool | None

    def to_dict(self) -> dict:
        r = self.response
        return {"speed_m_s": r.metadata.get("speed_m_s"), "cyclic_amplitude_deg": self.cyclic_amplitude_deg,
                "cyclic_rate_deg_s": self.cyclic_rate_deg_s, "actuator_limits": dict(self.limits),
                "within_limits": self.within_limits, "time_s": r.times.tolist(),
                "tip_chord_m": r.signal("tip_chord").tolist(), "tip_beam_m": r.signal("tip_beam").tolist(),
                "theta_s_deg": np.degrees(r.signal("theta_s_applied")).tolist(),
                "theta_c_deg": np.degrees(r.signal("theta_c_applied")).tolist()}


def gust_response(sim, gains: dict, gust, revolutions: float = 16.0, steps_per_revolution: int = 36,
                  amplitude_limit_deg: float | None = None, rate_limit_deg_s: float | None = None) -> GustResponse:
    """Integrate the closed loop (:class:`WingtipFeedbackLoop`) through a vertical gust from rest.

    Classical RK4 at a fixed step (:func:`tiltrotor.dynamics.simulate`); the cyclic amplitude and rate
    are compared with the actuator limits (no saturation is applied: the check says whether the linear
    design stays inside them).
    """
    from dataclasses import replace

    from tiltrotor.dynamics import simulate

    loop = WingtipFeedbackLoop(replace(sim, gust=gust), gains)
    h = 2 * np.pi / sim.system.rotor.rotor_speed / steps_per_revolution
    times = h * np.arange(int(round(revolutions * steps_per_revolution)) + 1)
    res = simulate(loop, np.zeros(2 * sim.n_coordinates), times, method="rk4",
                   metadata={"speed_m_s": sim.speed, "gains": dict(gains)})
    cyc = np.stack([res.signal("theta_s_applied"), res.signal("theta_c_applied")])
    amp = float(np.degrees(np.max(np.abs(cyc))))
    rate = float(np.degrees(np.max(np.abs(np.diff(cyc, axis=1)) / h))) if times.size > 1 else 0.0
    limits = {"amplitude_deg": amplitude_limit_deg, "rate_deg_s": rate_limit_deg_s}
    ok = None
    if amplitude_limit_deg is not None or rate_limit_deg_s is not None:
        ok = (amplitude_limit_deg is None or amp <= amplitude_limit_deg) and \
             (rate_limit_deg_s is None or rate <= rate_limit_deg_s)
    return GustResponse(res, amp, rate, limits, ok)
