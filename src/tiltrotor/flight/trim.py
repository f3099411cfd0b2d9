"""Free-flight steady trim: the six equilibrium equations by Newton's method.

Unknowns (coaxial tiltrotor, seed Rawal & Abhishek 2015 §"Trim"): upper and
lower collective, lateral and longitudinal cyclic common to both rotors,
pitch and roll attitude; the rotors' flap harmonics and mean inflows are
solved simultaneously (one Newton iteration on all of them, the Jacobian by
forward differences evaluated as one batch, a backtracking line search and
capped steps). Forces are scaled by the weight, moments by weight x rotor
radius; convergence means every scaled residual below ``tol``.

:func:`trim_vehicle` trims one point; :func:`trim_lines` trims continuation
lines of points (the conversion corridor) with the same iteration for all
their current points at once, in shared batches (:func:`tiltrotor.numerics.newton_many`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tiltrotor.errors import ConvergenceError, InputError
from tiltrotor.flight.vehicle import Vehicle
from tiltrotor.numerics import newton_batched, newton_many

DEG = np.pi / 180.0
EQUATIONS = ("force_x", "force_y", "force_z", "moment_x", "moment_y", "moment_z")


@dataclass(frozen=True)
class TrimResult:
    """A trimmed flight state; SI units, angles in rad.

    Attributes
    ----------
    converged : bool
    speed_m_s, mast_angle, climb_angle : float
    controls : dict
        Control name -> [rad] (the coaxial pair: collective_upper,
        collective_lower, cyclic_cos, cyclic_sin; collectives at the rotation axis).
    pitch_attitude, roll_attitude : float
        theta, phi [rad].
    power_W : float
        Total shaft power [W].
    residuals : dict
        Equation -> scaled residual: force_* over the weight, moment_* over
        weight x rotor radius, then each rotor's flap and inflow equations.
    iterations : int
    unknowns : ndarray
        Full unknown vector (pass as ``initial`` for continuation).
    rotors : dict
        Rotor name -> thrust_N, torque_Nm, power_W, inflow_ratio, induced_inflow_ratio,
        advance_ratio, axial_ratio, thrust_coefficient, flapping_deg.
    components : dict
        Component name -> body-axes force [N] and moment about the c.g. [N m].
    angle_of_attack, sideslip : float
        Of the aircraft body [rad].
    """

    converged: bool
    speed_m_s: float
    mast_angle: float
    climb_angle: float
    controls: dict
    pitch_attitude: float
    roll_attitude: float
    power_W: float
    residuals: dict
    iterations: int
    unknowns: np.ndarray = field(repr=False)
    rotors: dict = field(default_factory=dict, repr=False)
    components: dict = field(default_factory=dict, repr=False)
    angle_of_attack: float = 0.0
    sideslip: float = 0.0
    unknown_names: tuple = field(default=(), repr=False)

    def to_dict(self) -> dict:
        """JSON-ready dictionary with units in the key names (the keys of issue 5)."""
        return {
            "converged": bool(self.converged),
            "speed_m_s": float(self.speed_m_s),
            "mast_angle_deg": float(self.mast_angle / DEG),
            "climb_angle_deg": float(self.climb_angle / DEG),
            "controls": {f"{k}_deg": float(v / DEG) for k, v in self.controls.items()},
            "pitch_attitude_deg": float(self.pitch_attitude / DEG),
            "roll_attitude_deg": float(self.roll_attitude / DEG),
            "angle_of_attack_deg": float(self.angle_of_attack / DEG),
            "power_W": float(self.power_W),
            "residuals": {k: float(v) for k, v in self.residuals.items()},
            "iterations": int(self.iterations),
            "rotors": self.rotors,
            "components": {k: {"force_N": [float(a) for a in f], "moment_Nm": [float(a) for a in m]}
                           for k, (f, m) in self.components.items()},
        }


def initial_guess(vehicle: Vehicle, speed: float, mast_angle: float, climb_angle: float = 0.0) -> np.ndarray:
    """A starting point from momentum theory and the wing lift.

    Collective from theta_0.75 = 6 C_T/(sigma a) + 1.5 lambda (helicopter) or the
    0.75 R inflow angle plus 4 deg (airplane mode); the wing, if any, carries
    the weight in proportion to sin(beta_M).
    """
    nc = len(vehicle.control_names)
    rotors = [mr for m in vehicle.masts if not m.is_tail_rotor for mr in m.rotors]
    r0 = rotors[0].rotor
    rho, vt = vehicle.density, rotors[0].speed_at(mast_angle) * r0.radius     # scheduled Omega R (or the rotor's)
    s = np.sin(mast_angle)
    w = vehicle.weight
    thrust_each = max(w * (1.0 - s) + 0.05 * w * s, 0.02 * w) / len(rotors)
    ct = thrust_each / (rho * r0.disk_area * vt * vt)
    mu_z = speed * s / vt
    mu = speed * np.cos(mast_angle) / vt
    lam_i = ct / (2.0 * max(np.hypot(mu, mu_z + np.sqrt(ct / 2)), 1e-3))
    lam = mu_z + lam_i
    sigma = r0.thrust_weighted_solidity
    a = float(getattr(r0.airfoil, "lift_slope", 5.73))
    th75 = np.arctan2(lam, 0.75) + 6.0 * ct / (sigma * a) * (1 - s) + 4 * DEG * s
    coll = th75 - float(r0.twist(0.75))
    pitch = 0.0
    wing = [c for c in vehicle.components if c.name.startswith("wing")]
    if wing and speed > 1.0 and s > 0.5:
        q = 0.5 * rho * speed * speed
        area = sum(c.area for c in wing)
        c = wing[0]
        pitch = w / (q * area * c.lift_slope) + c.zero_lift_angle - c.incidence - climb_angle
    elif speed > 1.0:
        pitch = -np.arctan2(0.5 * rho * speed * speed * 1.0, w)
    tail_states = []
    h = vehicle.options.harmonics
    if vehicle.configuration == "coaxial":
        controls = [coll, coll, 0.0, 0.0]
    elif vehicle.configuration == "tail-rotor":
        # tail thrust = main torque / tail arm, the torque from momentum theory plus profile power
        cq = 1.15 * ct * lam + sigma * 0.01 / 8.0
        torque = cq * rho * r0.disk_area * vt * vt * r0.radius
        tail = vehicle.masts[-1]
        rt = tail.rotors[0].rotor
        arm = max(abs(float(tail.hub_position(0, mast_angle)[0] - vehicle.cg_at(mast_angle)[0])), 0.1 * r0.radius)
        ct_t = torque / arm / (rho * rt.disk_area * rt.tip_speed**2)
        mu_t = speed / rt.tip_speed
        lam_t = ct_t / (2.0 * max(np.hypot(mu_t, np.sqrt(ct_t / 2)), 1e-3))
        sig_t = rt.thrust_weighted_solidity
        a_t = float(getattr(rt.airfoil, "lift_slope", 5.73))
        coll_t = np.arctan2(lam_t, 0.75) + 6.0 * ct_t / (sig_t * a_t) - float(rt.twist(0.75))
        controls = [coll, 0.0, 0.0, coll_t]
        tail_states = [0.0] * (1 + 2 * h) + [lam_t]
    else:
        controls = [coll, 0.0, 0.0, 0.0]
    if vehicle.controls == "pilot":
        # the pilot controls whose mixing comes closest to these rotor controls (least squares)
        nr = len(vehicle.rotor_control_names)
        m = vehicle.mixing_matrix(mast_angle)[:nr]
        controls = list(np.linalg.lstsq(m, np.asarray(controls[:nr], float), rcond=None)[0])
    z = list(controls[:nc]) + [pitch, 0.0]
    for _ in rotors:
        z += [0.03 * (1 - s)] + [0.0] * (2 * h) + [lam_i]
    return np.array(z + tail_states, float)


def _caps(vehicle: Vehicle) -> np.ndarray:
    names = vehicle.unknown_names
    return np.array([0.2 if n.endswith("lambda_0") else 6 * DEG for n in names])


def newton(fun, z0: np.ndarray, caps: np.ndarray, tol: float, max_iter: int):
    """Newton on ``fun(Z (B, n)) -> (B, n)``: :func:`tiltrotor.numerics.newton_batched`.

    (A Broyden-updated chord iteration from the neighbour's Jacobian was tried:
    7 cheap iterations per point instead of 3 Newton ones, and slower overall.)
    """
    return newton_batched(fun, z0, caps, tol, max_iter)


def trim_vehicle(vehicle: Vehicle, speed: float, mast_angle: float, climb_angle: float = 0.0, *, initial=None,
                 tol: float = 1e-9, max_iter: int = 40) -> TrimResult:
    """Steady free-flight trim of a vehicle at airspeed, mast angle and flight-path angle.

    (:func:`tiltrotor.analysis.trim.trim_aircraft` builds the vehicle of an Aircraft and calls this.)

    Parameters
    ----------
    vehicle : Vehicle
        Masts with their rotors, components, mass and c.g. (leave components out with
        :meth:`Vehicle.without`).
    speed : float
        True airspeed [m/s], >= 0.
    mast_angle : float
        beta_M [rad]: 0 helicopter mode, pi/2 airplane mode.
    climb_angle : float
        Flight-path angle gamma [rad], positive climbing.
    initial : ndarray, optional
        ``unknowns`` of a neighbouring trim (continuation); ignored if its size does not fit.
    tol : float
        Bound on every scaled residual (forces/W, moments/(W R), rotor equations).
    max_iter : int

    Returns
    -------
    TrimResult

    Raises
    ------
    ConvergenceError
        With the residuals and the last iterate when Newton fails.
    InputError
        Bad arguments.
    """
    _check_condition(speed, mast_angle)
    vehicle.unknown_names                               # raises InputError for a vehicle that cannot trim
    z0 = initial_guess(vehicle, speed, mast_angle, climb_angle)
    if initial is not None and np.size(initial) == z0.size:
        z0 = np.asarray(initial, float).copy()

    def fun(zb):
        return vehicle.evaluate(zb, speed, mast_angle, climb_angle)["residual"]

    z, res, iterations, ok = newton(fun, z0, _caps(vehicle), tol, max_iter)
    res_names = _residual_names(vehicle)
    if not ok:
        raise _not_converged(vehicle, z, res, iterations)
    return _result(vehicle, z, res, res_names, iterations, speed, mast_angle, climb_angle)


def _check_condition(speed: float, mast_angle: float) -> None:
    if not np.isfinite(speed) or speed < 0.0:
        raise InputError(f"trim speed must be >= 0 m/s, got {speed}")
    if not -0.01 <= mast_angle <= 0.5 * np.pi + 0.2:
        raise InputError(f"mast angle {mast_angle / DEG:.3g} deg outside [0, 90 deg]")


def _residual_names(vehicle: Vehicle) -> list[str]:
    names = vehicle.unknown_names
    return list(EQUATIONS) + [f"{n.rsplit('.', 1)[0]}.{'inflow' if n.endswith('lambda_0') else 'flap_' + n.rsplit('_', 1)[1]}"
                              for n in names[len(vehicle.control_names) + 2:]]


def _not_converged(vehicle: Vehicle, z, res, iterations) -> ConvergenceError:
    return ConvergenceError("vehicle trim", residuals=dict(zip(_residual_names(vehicle), map(float, res))),
                            last_iterate=dict(zip(vehicle.unknown_names, map(float, z))), iterations=iterations)


BATCH_ROWS = 96
"""Rows of one :meth:`Vehicle.evaluate` call in :func:`trim_lines`: past about a hundred rows the
cost per row grows (the 24 x 20 grid arrays of a batch outgrow the processor's caches), below a few
dozen the fixed cost of a call shows (benchmarks/bench_sweep.py)."""


def trim_lines(lines, climb_angle: float = 0.0, *, tol: float = 1e-9, max_iter: int = 40) -> list[list]:
    """Continuation lines of trims advanced together: one batched Newton over all their current points.

    The same trims as :func:`trim_vehicle` along each line (a point starts from
    the unknowns of its line's last trimmed point, the first from
    :func:`initial_guess`), to round-off: every point follows the iteration of
    :func:`tiltrotor.numerics.newton_batched`, but the points of all lines are
    advanced together by :func:`tiltrotor.numerics.newton_many`, so that each
    round evaluates every active point's trial unknowns and their
    forward-difference Jacobian columns in one :meth:`Vehicle.evaluate` batch
    per vehicle (speed and mast angle given per row). A point leaves the batch
    when it converges or fails, and its line's next point joins; the
    evaluation of its last iterate gives its result (no re-evaluation). The
    batch is about (1 + n) x (number of lines) rows, which spreads the fixed
    cost of a call (the airframe components, the frames) over all of them.

    Parameters
    ----------
    lines : sequence of sequence of (Vehicle, float, float)
        Per line, its points (vehicle, speed [m/s], mast angle beta_M [rad]) in
        continuation order. Rows of one vehicle object share a batch (a rotor-speed
        schedule gives one vehicle per mast angle; pilot controls batch one mast angle).
    climb_angle : float
        Flight-path angle gamma [rad], common to all points.
    tol, max_iter
        As in :func:`trim_vehicle`.

    Returns
    -------
    list of list
        Per line, per point: a :class:`TrimResult`, or the exception
        (:class:`~tiltrotor.errors.ConvergenceError`, :class:`~tiltrotor.errors.InputError`)
        that :func:`trim_vehicle` raises there. A round whose batch evaluation raises
        trims its points one by one with :func:`trim_vehicle` instead.
    """
    lines = [list(line) for line in lines]
    out: list[list] = [[None] * len(line) for line in lines]
    nxt = [0] * len(lines)
    guess: list = [None] * len(lines)
    vehicles = {id(v): v for line in lines for v, _, _ in line}
    if not vehicles:
        return out
    try:
        layouts = {tuple(v.unknown_names) for v in vehicles.values()}
    except InputError as exc:                         # a vehicle that cannot trim: every point fails so
        return [[exc] * len(line) for line in lines]
    if len(layouts) > 1:
        raise InputError("trim_lines: the vehicles of one call must share their trim unknowns "
                         f"(got {len(layouts)} layouts); trim them in separate calls")
    caps = _caps(next(iter(vehicles.values())))
    starts: dict = {}
    pending = range(len(lines))

    def done(key, value):
        k, j = key
        out[k][j] = value
        if isinstance(value, TrimResult):
            guess[k] = value.unknowns
        nxt[k] = j + 1

    def start():
        new = []
        for k in pending:
            while nxt[k] < len(lines[k]) and (k, nxt[k]) not in starts:
                j = nxt[k]
                vehicle, speed, mast_angle = lines[k][j]
                try:
                    _check_condition(speed, mast_angle)
                    z0 = initial_guess(vehicle, speed, mast_angle, climb_angle)
                except Exception as exc:  # noqa: BLE001  (recorded for this point; the line goes on)
                    done((k, j), exc)
                    continue
                if guess[k] is not None and np.size(guess[k]) == z0.size:
                    z0 = np.asarray(guess[k], float).copy()
                starts[(k, j)] = z0
                new.append(((k, j), z0))
                break
        return new

    def evaluate(keys, zb):
        res = np.empty_like(zb)
        where = [None] * len(keys)
        groups: dict = {}
        for i, (k, j) in enumerate(keys):
            vehicle, _, mast_angle = lines[k][j]
            group = (id(vehicle), float(mast_angle) if vehicle.controls == "pilot" else None)
            groups.setdefault(group, []).append(i)
        for (vid, one_angle), rows in groups.items():
            vehicle = vehicles[vid]
            idx = np.array(rows)
            speeds = np.array([lines[keys[i][0]][keys[i][1]][1] for i in rows], float)
            angles = one_angle if one_angle is not None else \
                np.array([lines[keys[i][0]][keys[i][1]][2] for i in rows], float)
            for c in range(0, len(rows), BATCH_ROWS):     # chunks: the per-row cost grows past ~100 rows
                part = slice(c, c + BATCH_ROWS)
                ev = vehicle.evaluate(zb[idx[part]], speeds[part],
                                      angles if one_angle is not None else angles[part], climb_angle)
                res[idx[part]] = ev["residual"]
                for local, i in enumerate(rows[part]):
                    where[i] = (ev, local)
        return res, where

    def finish(key, z, res, iterations, ok, payload, row):
        k, j = key
        vehicle, speed, mast_angle = lines[k][j]
        z0 = starts.pop(key)
        if isinstance(payload, Exception):      # the batch failed: this point alone, as trim_vehicle does it
            try:
                value = trim_vehicle(vehicle, speed, mast_angle, climb_angle, initial=z0, tol=tol, max_iter=max_iter)
            except Exception as exc:  # noqa: BLE001  (recorded; the line goes on)
                value = exc
        elif not ok:
            value = _not_converged(vehicle, z, res, iterations)
        else:
            ev, local = payload[row]
            value = _result(vehicle, z, res, _residual_names(vehicle), iterations, speed, mast_angle, climb_angle,
                            ev=ev, row=local)
        done(key, value)

    newton_many(evaluate, start, finish, caps, tol, max_iter)
    return out


def _result(vehicle, z, res, res_names, iterations, speed, mast_angle, climb_angle, ev=None, row=0) -> TrimResult:
    """The TrimResult at the converged ``z``, from ``ev`` (an evaluation holding ``z`` in ``row``) or a new one."""
    if ev is None:
        ev, row = vehicle.evaluate(z[None], speed, mast_angle, climb_angle), 0
    nc = len(vehicle.control_names)
    rotors = {}
    for mr, rb in zip([mr for m in vehicle.masts for mr in m.rotors], ev["rotors"]):
        h = vehicle.options.harmonics
        i = vehicle.unknown_names.index(f"{mr.rotor.name}.beta_0")
        rotors[mr.rotor.name] = {
            "thrust_N": float(rb["thrust"][row]), "torque_Nm": float(rb["torque"][row]), "power_W": float(rb["power"][row]),
            "inflow_ratio": float(rb["lam"][row]), "induced_inflow_ratio": float(rb["lam0"][row]),
            "advance_ratio": float(rb["mu"][row]), "axial_ratio": float(rb["mu_z"][row]),
            "thrust_coefficient": float(rb["ct"][row]), "rotor_speed_rad_s": float(rb["rotor_speed"][row]),
            "flapping_deg": (z[i:i + 1 + 2 * h] / DEG).tolist(),
        }
    vb = ev["v_body"][row]
    alpha = float(np.arctan2(-vb[2], -vb[0]))
    beta = float(np.arcsin(np.clip(-vb[1] / max(np.linalg.norm(vb), 1e-12), -1, 1))) if speed > 0 else 0.0
    return TrimResult(
        converged=True, speed_m_s=float(speed), mast_angle=float(mast_angle), climb_angle=float(climb_angle),
        controls=dict(zip(vehicle.control_names, map(float, z[:nc]))), pitch_attitude=float(z[nc]),
        roll_attitude=float(z[nc + 1]), power_W=float(ev["power"][row]),
        residuals=dict(zip(res_names, map(float, res))), iterations=int(iterations), unknowns=z.copy(),
        rotors=rotors, components=ev["components"] if row == 0 else
        {k: (f[row], m[row]) for k, (f, m) in ev["component_rows"].items()}, angle_of_attack=alpha if speed > 0 else 0.0, sideslip=beta,
        unknown_names=tuple(vehicle.unknown_names),
    )
