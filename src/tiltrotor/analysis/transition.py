"""Hover-to-cruise transition (and back) of a tiltrotor flown by a gain-scheduled controller.

The nonlinear 6-DOF model (:class:`~tiltrotor.flight.dynamic_model.FlightDynamicsModel`, quasi-static
rotors) is flown through the conversion by three pieces, all scheduled over the nacelle (mast) angle
beta_M:

* **Schedule.** Trims along a path of (nacelle angle, speed) points through the conversion corridor
  (:data:`DEFAULT_SCHEDULE`, a continuation: each trim starts from its neighbour), each linearised
  (:func:`tiltrotor.dynamics.linearize`) and given an LQR gain (:func:`tiltrotor.control.design_lqr`,
  Bryson's rule, :data:`LQR_MAXIMA`) on the states ``u v w p q r phi theta psi z``: the attitude
  loops and the outer speed (u) and altitude (z) loops in one gain. Between the points the trim
  states, the trim controls and the gain are interpolated linearly in beta_M (gain scheduling;
  Stevens & Lewis, *Aircraft Control and Simulation*, 2nd ed., sec. 4.7).
* **Nacelle.** The nacelle angle is a state of the closed loop (the flight model takes it as an input,
  held, without nacelle dynamics): a servo ``beta_dot = sat_r(k (beta_c - beta))`` with the model's
  rate limit r (``[airframe.controls] nacelle_rate_limit_deg_s``) and bandwidth k
  (:func:`nacelle_rate`). The command is a speed ramp V_c(t) (acceleration ``acceleration``) mapped
  through the schedule, ``beta_c(t) = beta_sched(V_c(t))``.
* **Control law.** ``u = sat(u_s(beta) - K(beta) (x - x_s(beta)))`` with ``x_s`` the interpolated trim
  (body speeds u, w and pitch attitude; zero rates, roll and heading; the altitude of the start), the
  saturation at the model's pilot-control limits (:func:`saturate`). The speed reference is the
  schedule's speed at the *current* nacelle angle, so the controller holds the aircraft on the trim of
  the nacelle angle it has.

The rotor speed follows the model file's schedule: a rotor with ``rotor_speed_airplane`` turns at
Omega(beta_M), linear from ``rotor_speed`` at 0 deg to ``rotor_speed_airplane`` at 90 deg, continuously
inside the flight model's loads (:meth:`~tiltrotor.flight.rotors.MountedRotor.rotor_speed_at`, the formula
of :func:`tiltrotor.models.build.rotor_speed_schedule`), so the schedule's trims are those of
``tiltrotor trim`` at their speed and mast angle, and its linear models' mast-angle column carries
d(Omega)/d(beta_M). The motor is taken to hold the scheduled speed exactly (no drive-train or governor
dynamics, no d(Omega)/dt term). The inertia moves with the nacelles (:func:`nacelle_inertia`, parallel-axis theorem on the nacelle point
masses of the model file): the designs use the inertia of their point, the simulation that of the
current nacelle angle, without the d(I)/dt omega term of the moving masses (slow tilt: the UAV's
inertia changes by under 5 % over the conversion). The c.g. of the loads is the flight model's
(``cg_travel``, linear in the mast angle; the exact nacelle c.g. moves on a circle, within 0.21 of the
travel at 45 deg).

Integration: at a fixed step, the departure checks between steps, by classical Runge-Kutta
(:func:`tiltrotor.dynamics.solve.rk4_step`, four derivative calls per step, the default) or by the
exponential Euler method (:func:`tiltrotor.dynamics.solve.exponential_euler_step`, one call per step;
Hochbruck & Ostermann, *Exponential integrators*, Acta Numerica 19, 2010, eq. 2.29). The closed loop's
Jacobian is not constant over the conversion, so the exponential method uses the closed-loop Jacobians
at the schedule's trims (:class:`_ExponentialStepper`, built from the linear models the schedule
already has, no further rotor solves) with the saturated controls taken out of the feedback, and
interpolates their step matrices h phi_1(h J) linearly in the nacelle angle (cached per point,
saturation pattern and step); the nacelle servo, a function of the nacelle angle and time only, is
integrated apart by Runge-Kutta substeps. ``method='exponential2'`` adds the second-order term of the
exponential Adams-Bashforth method, h phi_2(h J) (N_n - N_n-1) with N = f - J x (Hochbruck & Ostermann
2010, sec. 2.5; Cox & Matthews, J. Comput. Phys. 176, 2002, ETD2): still one call per step, second order
in what J leaves out, its history restarted where the nacelle passes a schedule point (a kink of the
scheduled trim and gains). During the flight the rotor solve evaluates each Newton trial point with its
Jacobian columns in one batch (``FlightDynamicsModel(rotor_newton='speculative')``, the same iterates).
No printing, no files; SI units, radians.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tiltrotor.errors import ConvergenceError, InputError
from tiltrotor.flight import rigid_body as rb
from tiltrotor.physics.atmosphere import G0

#: (nacelle angle [deg], speed [m/s]) of the default schedule: the tiltrotor-UAV's path through its
#: corridor at pitch attitudes of 0-12 deg (docs/uav-flight.md, section 5).
DEFAULT_SCHEDULE = ((0.0, 0.0), (5.0, 3.0), (10.0, 6.0), (15.0, 8.5), (20.0, 10.5), (30.0, 12.5),
                    (45.0, 14.0), (60.0, 15.5), (75.0, 17.0), (90.0, 18.0))
#: Fed-back states: attitude, rates, body speeds and altitude (x, y not: the path is not held).
DESIGN_STATES = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "z")
PILOT = ("collective", "longitudinal", "lateral", "pedal")
#: Bryson maxima of the scheduled LQR (SI): 1 m/s speed, 0.5 m/s heave, 1 m altitude, 20 deg/s pitch and
#: yaw rate, 60 deg/s roll rate, 5 deg attitude, 10 deg heading, 3 deg collective, 1 deg lateral, 5 deg
#: longitudinal and pedal. Roll rate and lateral control are chosen so that the fastest closed-loop
#: root stays under 30 1/s along the schedule (hover's differential collective is a strong roll control:
#: 20 deg/s and 5 deg put a roll root at -169 1/s), which sets the Runge-Kutta step.
LQR_MAXIMA = {"u": 1.0, "v": 1.0, "w": 0.5, "z": 1.0, "p": np.radians(60.0), "q": np.radians(20.0),
              "r": np.radians(20.0), "phi": np.radians(5.0), "theta": np.radians(5.0), "psi": np.radians(10.0),
              "collective": np.radians(3.0), "longitudinal": np.radians(5.0), "lateral": np.radians(1.0),
              "pedal": np.radians(5.0)}
#: Departure: the run stops (ConvergenceError) past these deviations from the scheduled trim.
DEPARTURE = {"attitude_rad": np.radians(45.0), "altitude_m": 30.0, "speed_m_s": 15.0}


def saturate(u, low, high) -> np.ndarray:
    """Input saturation: each entry of u clipped to [low, high] (same units)."""
    return np.minimum(np.maximum(np.asarray(u, float), low), high)


def nacelle_rate(command: float, angle: float, rate_limit: float, bandwidth: float) -> float:
    """Rate of the nacelle servo ``sat_r(k (beta_c - beta))`` [rad/s].

    A first-order servo of bandwidth k [1/s] whose rate is limited to +-r [rad/s]: a step of the
    command is a ramp at r until the error is r/k, then an exponential of time constant 1/k.
    """
    return min(max(float(bandwidth * (command - angle)), -rate_limit), rate_limit)     # np.clip of a scalar


def _point_inertia(r) -> np.ndarray:
    """|r|^2 1 - r r^T: the inertia tensor of a unit point mass at r about the origin [m^2]."""
    r = np.asarray(r, float)
    return np.dot(r, r) * np.eye(3) - np.outer(r, r)


def nacelle_inertia(aircraft, mast_angle: float) -> np.ndarray:
    """The 3 x 3 inertia about the c.g. at a mast angle [kg m^2], body axes.

    ``[airframe.inertia]`` holds in helicopter mode (mast angle 0); each nacelle of mass m_n with its
    c.g. d along the mast from the pivot p, r_n = p + d (sin(beta + tau), 0, -cos(beta + tau)) (up at 0,
    forward at 90 deg, tau the shaft tilt), moves, and with it the c.g. c = c_0 + sum m_n (r_n - r_n0) / M.
    By the parallel-axis theorem (Meriam & Kraige, *Dynamics*, sec. 7.9), with J(r) = |r|^2 1 - r r^T,

        I(beta) = I(0) + sum m_n [J(r_n(beta)) - J(r_n(0))] - M [J(c(beta)) - J(c(0))].

    Without nacelle masses in the model file, the constant ``[airframe.inertia]``.
    """
    from tiltrotor.analysis.flight_dynamics import aircraft_inertia
    from tiltrotor.flight.rigid_body import inertia_tensor

    af = aircraft.airframe
    tensor = inertia_tensor(aircraft_inertia(aircraft))
    nac = getattr(af, "nacelles", ())
    if not nac:
        return tensor
    big_m, c0 = float(af.gross_mass), np.asarray(af.cg, float)
    shift = np.zeros(3)
    for m, pivot, d, tau in nac:
        at = lambda b: np.asarray(pivot, float) + d * np.array([np.sin(b + tau), 0.0, -np.cos(b + tau)])
        r0, r1 = at(0.0), at(float(mast_angle))
        tensor = tensor + m * (_point_inertia(r1) - _point_inertia(r0))
        shift += m * (r1 - r0) / big_m
    return tensor - big_m * (_point_inertia(c0 + shift) - _point_inertia(c0))


@dataclass(frozen=True)
class TransitionSchedule:
    """Trims, linear models and gains along the nacelle-angle schedule.

    Attributes
    ----------
    nacelle : ndarray (n,)
        Nacelle angles of the points [rad], ascending.
    speed : ndarray (n,)
        Their speeds [m/s], ascending.
    trims : tuple of TrimResult
    x_trim, u_trim : ndarray (n, 12), (n, 5)
        Equilibrium states and inputs (pilot controls, mast angle) of the flight model.
    gain : ndarray (n, 4, 12)
        LQR gains over the pilot controls and the 12 rigid-body states.
    poles : tuple of ndarray
        Closed-loop eigenvalues of each design model [1/s].
    model : FlightDynamicsModel
        The flight model (one vehicle for the whole transition; its loads are used, the rigid body is
        integrated with :meth:`inertia_at`).
    linear : tuple of LinearModel
        The linear model of each point (with the inertia of its nacelle angle).
    aircraft : Aircraft
    """

    nacelle: np.ndarray
    speed: np.ndarray
    trims: tuple
    x_trim: np.ndarray = field(repr=False)
    u_trim: np.ndarray = field(repr=False)
    gain: np.ndarray = field(repr=False)
    poles: tuple = field(repr=False)
    model: object = field(repr=False)
    linear: tuple = field(default=(), repr=False)
    aircraft: object = field(default=None, repr=False)

    def inertia_at(self, beta: float) -> np.ndarray:
        """The inertia about the c.g. at the nacelle angle beta [kg m^2] (:func:`nacelle_inertia`)."""
        return nacelle_inertia(self.aircraft, beta)

    def at(self, beta: float):
        """(K, x_s, u_s) interpolated linearly in the nacelle angle beta [rad] (clamped to the ends)."""
        b = self.nacelle
        beta = min(max(float(beta), b[0]), b[-1])
        k = int(np.clip(np.searchsorted(b, beta) - 1, 0, b.size - 2))
        f = (beta - b[k]) / (b[k + 1] - b[k])
        lerp = lambda a: (1.0 - f) * a[k] + f * a[k + 1]
        return lerp(self.gain), lerp(self.x_trim), lerp(self.u_trim)

    def nacelle_for_speed(self, speed: float) -> float:
        """The schedule's nacelle angle at a speed [m/s] (linear, clamped) [rad]."""
        return float(np.interp(speed, self.speed, self.nacelle))

    def to_dict(self) -> dict:
        return {"points": [{"mast_angle_deg": float(np.degrees(b)), "speed_m_s": float(v), "power_W": float(t.power_W),
                            "pitch_attitude_deg": float(np.degrees(t.pitch_attitude)),
                            "controls_deg": {k: float(np.degrees(c)) for k, c in t.controls.items()},
                            "fastest_pole_1_s": float(np.max(np.abs(p))),
                            "slowest_pole_real_1_s": float(np.max(p.real))}
                           for b, v, t, p in zip(self.nacelle, self.speed, self.trims, self.poles)]}


def control_limits(aircraft) -> dict:
    """The model's pilot-control limits and nacelle rate limit (``[airframe.controls]``, SI).

    Returns ``{"low": (4,), "high": (4,), "nacelle_rate": r [rad/s]}`` over :data:`PILOT`.

    Raises
    ------
    InputError
        When the model gives no limits (the transition needs them).
    """
    af = getattr(aircraft, "airframe", None)
    lim = None if af is None else getattr(af, "control_limits", None)
    name = getattr(aircraft, "name", aircraft)
    if not lim or lim.get("nacelle_rate") is None or any(lim.get(p) is None for p in PILOT):
        raise InputError(f"model {name}: the transition needs [airframe.controls] nacelle_rate_limit_deg_s and the "
                         "pilot-control limits collective_limits_deg, longitudinal_limit_deg, lateral_limit_deg, "
                         "pedal_limit_deg: give them in the model file (docs/model-file.md)")
    return {"low": np.array([lim[p][0] for p in PILOT]), "high": np.array([lim[p][1] for p in PILOT]),
            "nacelle_rate": float(lim["nacelle_rate"])}


def transition_schedule(aircraft, points=DEFAULT_SCHEDULE, maxima=None) -> TransitionSchedule:
    """Trim, linearise and design the LQR at each (nacelle angle [deg], speed [m/s]) point.

    The trims, linear models and flight model are those of the aircraft's vehicle
    (:func:`tiltrotor.analysis.trim.vehicle_of`), whose rotors fly the model file's rotor-speed schedule
    when it has one (module docstring).

    Raises
    ------
    InputError
        A model without pilot controls, inertia or masts; a schedule not ascending in both.
    ConvergenceError
        A trim on the schedule that fails (its point named in the message).
    """
    from tiltrotor.analysis.flight_dynamics import aircraft_inertia
    from tiltrotor.analysis.trim import trim_aircraft, vehicle_of
    from tiltrotor.control import design_lqr
    from tiltrotor.dynamics import linearize
    from tiltrotor.flight.dynamic_model import FlightDynamicsModel

    pts = np.asarray(points, float)
    if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2 or np.any(np.diff(pts, axis=0) <= 0):
        raise InputError("transition schedule: give at least two (nacelle angle deg, speed m/s) points, both "
                         "strictly ascending")
    aircraft_inertia(aircraft)                       # an InputError without [airframe.inertia]
    vehicle = vehicle_of(aircraft)
    if vehicle.controls != "pilot" or not vehicle.masts:
        raise InputError(f"model {vehicle.name}: the transition needs tilting masts and the pilot controls "
                         "([airframe.controls] inputs = 'pilot')")
    trims, xs, us, gains, poles, lins, model, guess = [], [], [], [], [], [], None, None
    for b_deg, v in pts:
        try:
            tr = trim_aircraft(vehicle, float(v), float(np.radians(b_deg)), initial=guess, tol=1e-11)
        except ConvergenceError as err:
            raise ConvergenceError(f"transition schedule: trim at mast angle {b_deg:g} deg, {v:g} m/s",
                                   err.residuals, err.last_iterate, err.iterations) from None
        guess = tr.unknowns
        m, x0, u0 = FlightDynamicsModel.from_trim(vehicle, tr, nacelle_inertia(aircraft, float(np.radians(b_deg))))
        lin = linearize(m, x0, u0)
        d = design_lqr(lin, bryson=dict(maxima or LQR_MAXIMA), states=DESIGN_STATES, inputs=PILOT)
        rows = [list(lin.input_names).index(p) for p in PILOT]
        trims.append(tr); xs.append(x0); us.append(u0); gains.append(d.gain[rows][:, :12])
        poles.append(np.asarray(d.design_eigenvalues))
        lins.append(lin)
        model = model or m
    return TransitionSchedule(np.radians(pts[:, 0]), pts[:, 1].copy(), tuple(trims), np.array(xs), np.array(us),
                              np.array(gains), tuple(poles), model, tuple(lins), aircraft)


class TransitionLoop:
    """The closed loop of the transition as a DynamicModel (module docstring).

    States: the flight model's 12 rigid-body states, then ``nacelle`` [rad]. Inputs: pilot-control
    deviations added to the regulator's before the saturation, ``collective longitudinal lateral
    pedal`` [rad] (zero in a transition; the nacelle command is a function of time). Outputs: the
    states, airspeed [m/s], the applied pilot controls [rad], the nacelle command [rad].
    """

    def __init__(self, schedule: TransitionSchedule, limits: dict, command, altitude: float = 0.0,
                 bandwidth: float = 2.0):
        self.schedule, self.model = schedule, schedule.model
        self.low, self.high, self.rate = limits["low"], limits["high"], limits["nacelle_rate"]
        self.command, self.z_ref, self.bandwidth = command, float(altitude), float(bandwidth)
        self.state_names = tuple(self.model.state_names[:12]) + ("nacelle",)
        self.state_units = tuple(self.model.state_units[:12]) + ("rad",)
        self.input_names = PILOT
        self.input_units = ("rad",) * len(PILOT)
        self.output_names = self.state_names + ("airspeed",) + tuple(f"{p}_applied" for p in PILOT) + ("nacelle_command",)
        self.output_units = self.state_units + ("m/s",) + ("rad",) * 5

    def reference(self, beta: float):
        """(x_ref (12,), u_s (4,), K (4, 12)) at the nacelle angle beta."""
        K, xs, us = self.schedule.at(beta)
        xr = np.zeros(12)
        xr[[0, 2, 7]] = xs[[0, 2, 7]]
        xr[11] = self.z_ref
        return xr, us[:4], K

    def controls(self, x, u=None) -> np.ndarray:
        """The saturated pilot controls [rad] at the loop state x (with the input deviations u [rad])."""
        xr, us, K = self.reference(x[12])
        err = x[:12] - xr
        err[8] = (err[8] + np.pi) % (2.0 * np.pi) - np.pi
        extra = 0.0 if u is None or np.size(u) == 0 else np.asarray(u, float)
        return saturate(us - K @ err + extra, self.low, self.high)

    def derivatives(self, t, x, u=None) -> np.ndarray:
        x = np.asarray(x, float)
        beta = float(x[12])
        uc = self.controls(x, u)
        # the flight model's loads (quasi-static rotors), the rigid body with the inertia of this nacelle angle
        ld = self.model.loads(t, x[:12], np.concatenate([uc, [beta]]))
        self.last_power = float(np.ravel(ld["power"])[0])          # the power at x (the recorded history reuses it)
        xd = rb.rigid_body_derivatives(x[:12], ld["force"][0], ld["moment"][0], self.model.mass,
                                       self.schedule.inertia_at(beta), G0)
        return np.concatenate([xd, [nacelle_rate(self.command(t), beta, self.rate, self.bandwidth)]])

    def outputs(self, t, x, u=None) -> np.ndarray:
        x = np.asarray(x, float)
        return np.concatenate([x, [float(np.linalg.norm(x[0:3]))], self.controls(x, u), [self.command(t)]])


@dataclass(frozen=True)
class TransitionResult:
    """A flown transition.

    Attributes
    ----------
    to : {'cruise', 'hover'}
    time : ndarray [s]
    states : ndarray (n_t, 13)
        Rigid-body states and nacelle angle (SI).
    controls : ndarray (n_t, 4)
        Applied (saturated) pilot controls [rad].
    nacelle_command, power, speed, altitude : ndarray (n_t,)
        [rad], [W], airspeed [m/s], altitude -z [m].
    reference_speed, reference_pitch : ndarray (n_t,)
        The scheduled trim at the current nacelle angle [m/s], [rad].
    saturated : ndarray (n_t, 4) of bool
    schedule : TransitionSchedule
    converged : bool
        The end trim reached: speed within 0.5 m/s, nacelle within 0.5 deg, altitude within 1 m of the
        start, rates under 1 deg/s at the end.
    end_errors : dict
    step_s : float
    """

    to: str
    time: np.ndarray = field(repr=False)
    states: np.ndarray = field(repr=False)
    controls: np.ndarray = field(repr=False)
    nacelle_command: np.ndarray = field(repr=False)
    power: np.ndarray = field(repr=False)
    speed: np.ndarray = field(repr=False)
    altitude: np.ndarray = field(repr=False)
    reference_speed: np.ndarray = field(repr=False)
    reference_pitch: np.ndarray = field(repr=False)
    saturated: np.ndarray = field(repr=False)
    schedule: TransitionSchedule = field(repr=False)
    converged: bool = False
    end_errors: dict = field(default_factory=dict)
    step_s: float = 0.05
    limits: dict = field(default_factory=dict, repr=False)
    method: str = "rk4"

    def summary(self) -> dict:
        dt = np.diff(self.time)
        sat = np.any(self.saturated, axis=1)[1:]
        return {"to": self.to, "duration_s": float(self.time[-1]), "final_speed_m_s": float(self.speed[-1]),
                "final_mast_angle_deg": float(np.degrees(self.states[-1, 12])),
                "max_altitude_deviation_m": float(np.max(np.abs(self.altitude - self.altitude[0]))),
                "max_pitch_deg": float(np.degrees(np.max(np.abs(self.states[:, 7])))),
                "max_roll_deg": float(np.degrees(np.max(np.abs(self.states[:, 6])))),
                "max_power_W": float(np.max(self.power)),
                "saturation_time_s": float(np.sum(dt[sat])),
                "saturation_time_by_control_s": {p: float(np.sum(dt[self.saturated[1:, j]])) for j, p in enumerate(PILOT)},
                "converged": bool(self.converged), "end_errors": dict(self.end_errors), "step_s": self.step_s,
                "integrator": self.method}

    def to_dict(self) -> dict:
        deg = lambda a: np.degrees(a).tolist()
        return {**self.summary(), "schedule": self.schedule.to_dict(),
                "nacelle_rate_limit_deg_s": float(np.degrees(self.limits.get("nacelle_rate", np.nan))),
                "time_history": {"time_s": self.time.tolist(), "speed_m_s": self.speed.tolist(),
                                 "altitude_m": self.altitude.tolist(), "pitch_deg": deg(self.states[:, 7]),
                                 "mast_angle_deg": deg(self.states[:, 12]),
                                 "mast_angle_command_deg": deg(self.nacelle_command),
                                 "power_W": self.power.tolist(),
                                 **{f"{p}_deg": deg(self.controls[:, j]) for j, p in enumerate(PILOT)}}}


def _feedback_columns(loop: TransitionLoop, k: int, slope_us, slope_xr):
    """(B_p (12, 4), the control law's d u / d x (4, 13)) at schedule point k."""
    sch = loop.schedule
    lin = sch.linear[k]
    names = list(lin.input_names)
    bp = lin.B[:, [names.index(p) for p in PILOT]]
    K = sch.gain[k]
    dudx = np.zeros((4, 13))
    dudx[:, :12] = -K
    dudx[:, 12] = slope_us + K @ slope_xr
    return bp, dudx


def _slopes(values: np.ndarray, b: np.ndarray) -> np.ndarray:
    """d(values)/d(beta) at each schedule point: the mean of the neighbouring differences (one-sided at the ends)."""
    d = np.diff(values, axis=0) / np.diff(b)[:, None]
    out = np.empty_like(values)
    out[0], out[-1] = d[0], d[-1]
    out[1:-1] = 0.5 * (d[:-1] + d[1:])
    return out


class _ExponentialStepper:
    """Exponential Euler steps of the transition loop with the schedule's interpolated closed-loop Jacobians.

    At schedule point k the Jacobian with the saturation pattern s (True: the control sits on a limit, out of
    the feedback) is

        J = [[A + B_p diag(~s) du/dx_12,  B_beta + B_p diag(~s) du/dbeta], [0, 0]],

    from the schedule's linear model (A, B over the pilot controls p and the mast angle beta, with the inertia
    of the point) and the control law u = u_s(beta) - K(beta) (x - x_r(beta)): du/dx_12 = -K,
    du/dbeta = du_s/dbeta + K dx_r/dbeta (the schedule's slopes, :func:`_slopes`; the dK/dbeta (x - x_r)
    term vanishes on the trim). The step matrix h phi_1(h J)
    (:func:`tiltrotor.dynamics.solve.exponential_euler_matrix`) is cached per (k, s); a step interpolates
    the matrices of the two points around the current nacelle angle linearly. The nacelle servo depends on
    the nacelle angle and the time only: its increment over the step is integrated apart
    (:meth:`nacelle_increment`) and enters the step as a ramp (the zero row of J), so the rigid body sees
    the exact nacelle angle at each step's end. The derivatives are evaluated at the step's start state.
    """

    def __init__(self, loop: TransitionLoop, h: float, order: int = 1):
        from tiltrotor.dynamics.solve import exponential_euler_matrix, exponential_phi_matrices

        if order not in (1, 2):
            raise InputError(f"transition: the exponential method's order must be 1 or 2, got {order!r}")
        self.loop, self.h, self.order, self._phi = loop, float(h), int(order), {}
        self._expm = exponential_euler_matrix if order == 1 else exponential_phi_matrices
        self._history: list = []
        self._previous = None                          # (x_n-1, f_n-1) of the second-order method
        sch = loop.schedule
        b = sch.nacelle
        xr = np.zeros((b.size, 12))
        xr[:, [0, 2, 7]] = sch.x_trim[:, [0, 2, 7]]
        s_us, s_xr = _slopes(sch.u_trim[:, :4], b), _slopes(xr, b)
        self._open, self._fb = [], []
        for k, lin in enumerate(sch.linear):
            names = list(lin.input_names)
            a = np.zeros((13, 13))
            a[:12, :12] = lin.A[:12, :12]
            a[:12, 12] = lin.B[:12, names.index("mast_angle")]
            if k in (0, b.size - 1):
                a[:12, 12] = self._mast_column(k, 1.0 if k == 0 else -1.0)
            bp, dudx = _feedback_columns(loop, k, s_us[k], s_xr[k])
            self._open.append(a)
            self._fb.append((bp[:12], dudx))

    def _mast_column(self, k: int, side: float, h: float = 1e-6) -> np.ndarray:
        """d(x_dot)/d(beta) of the rigid body at end point k by a one-sided difference into the schedule [1/s].

        The linearisation's central difference straddles the end of the schedule, where the flight model
        need not be smooth (at 90 deg it is not: the two sides' slopes differ by half); the transition
        approaches the end from inside.
        """
        sch = self.loop.schedule
        x, u = sch.x_trim[k], np.asarray(sch.u_trim[k], float)
        inertia = sch.inertia_at(sch.nacelle[k])
        # the rotor solve from this trim's rotor states (fly_transition sets its own start afterwards)
        sch.model.rotor_guess = np.asarray(sch.trims[k].unknowns, float)[4 + 2:].copy()
        sch.model._warm_guess = None

        def xdot(du):
            uu = u.copy()
            uu[-1] += du
            ld = sch.model.loads(0.0, x[:12], uu)
            return rb.rigid_body_derivatives(x[:12], ld["force"][0], ld["moment"][0], sch.model.mass, inertia, G0)

        return side * (xdot(side * h) - xdot(0.0)) / h

    def _derivatives(self, t: float, x: np.ndarray) -> np.ndarray:
        """The loop's derivatives, the rotor solve started from the quadratic extrapolation of the last three.

        The flight model's Newton solve of the quasi-static rotor states starts from its last solution
        (warm start); on the uniform step grid the extrapolation z_n ~ 3 z_{n-1} - 3 z_{n-2} + z_{n-3} is
        closer to the root, so fewer iterations reach the same residual bound (``rotor_tol``).
        """
        model, hist = self.loop.model, self._history
        if model.warm_start is True and len(hist) == 3:
            model._warm_guess = (model.rotor_guess.tobytes(), 3.0 * hist[2] - 3.0 * hist[1] + hist[0])
        f = self.loop.derivatives(t, x)
        warm = getattr(model, "_warm_guess", None)
        if warm is not None:
            hist.append(np.array(warm[1], float))
            del hist[:-3]
        return f

    def jacobian(self, k: int, saturated) -> np.ndarray:
        """The closed-loop Jacobian (13, 13) at schedule point k with the saturation pattern (class docstring)."""
        bp, dudx = self._fb[k]
        live = ~np.asarray(saturated, bool)
        j = self._open[k].copy()
        j[:12] += bp[:, live] @ dudx[live]
        return j

    def matrix(self, k: int, saturated):
        """h phi_1(h J) of :meth:`jacobian` (order 2: the pair h phi_1, h phi_2), cached per (point, saturation pattern)."""
        key = (k, tuple(bool(v) for v in saturated))
        phi = self._phi.get(key)
        if phi is None:
            phi = self._phi[key] = self._expm(self.jacobian(k, saturated), self.h)
        return phi

    def nacelle_increment(self, t: float, beta: float) -> float:
        """beta(t + h) - beta(t) of the servo alone [rad], by Runge-Kutta substeps of at most 0.025 s.

        The servo rate depends on the nacelle angle and the time only (:func:`nacelle_rate`), so it is
        integrated apart from the rigid body, with no rotor solve; the rate limit's switch inside a step
        is then resolved to the substep.
        """
        loop = self.loop
        n = max(1, int(np.ceil(self.h / 0.025 - 1e-9)))
        dt = self.h / n
        f = lambda tt, y: nacelle_rate(loop.command(tt), y, loop.rate, loop.bandwidth)  # noqa: E731
        y = float(beta)
        for j in range(n):
            # the classical Runge-Kutta step of dynamics.solve.rk4_step, in scalars (the same operations)
            t0 = t + j * dt
            k1 = f(t0, y)
            k2 = f(t0 + 0.5 * dt, y + 0.5 * dt * k1)
            k3 = f(t0 + 0.5 * dt, y + 0.5 * dt * k2)
            k4 = f(t0 + dt, y + dt * k3)
            y = y + (dt / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)
        return float(y - beta)

    def _straddles(self, b0: float, b1: float) -> bool:
        """An inner schedule point between the nacelle angles b0 and b1 [rad] (the step history crosses a kink).

        The scheduled trim, control and gain are linear between the points, so the closed loop's derivatives
        have a kink in the nacelle angle at each: a two-step formula across it would extrapolate the slope of
        the other side (measured on the UAV: a 0.12 deg pitch spike at 0.2 s steps where the pitch reference
        turns at 75 deg). The step after a crossing is an exponential Euler step, the history restarting.
        """
        b = self.loop.schedule.nacelle[1:-1]
        lo, hi = min(b0, b1), max(b0, b1)
        return bool(np.any((b > lo) & (b <= hi)))

    def step(self, t: float, x: np.ndarray) -> np.ndarray:
        loop, h = self.loop, self.h
        f = self._derivatives(t + 0.5 * h, x)
        # the nacelle: its exact increment over the step, as a ramp (its row of the Jacobian zero)
        f[12] = self.nacelle_increment(t, x[12]) / h
        xr, us, K = loop.reference(x[12])
        err = x[:12] - xr
        err[8] = (err[8] + np.pi) % (2.0 * np.pi) - np.pi
        raw = us - K @ err
        sat = (raw <= loop.low) | (raw >= loop.high)
        b = loop.schedule.nacelle
        beta = min(max(float(x[12]), b[0]), b[-1])
        k = int(np.clip(np.searchsorted(b, beta) - 1, 0, b.size - 2))
        w = (beta - b[k]) / (b[k + 1] - b[k])
        if self.order == 1:
            phi = (1.0 - w) * self.matrix(k, sat) + w * self.matrix(k + 1, sat)
            return x + phi @ f
        (p1a, p2a), (p1b, p2b) = self.matrix(k, sat), self.matrix(k + 1, sat)
        y = x + ((1.0 - w) * p1a + w * p1b) @ f
        if self._previous is not None and not self._straddles(self._previous[0][12], x[12]):
            # the second-order term h phi_2 (N_n - N_n-1), N = f - J x the part the Jacobian leaves (rows of the
            # rigid body; the nacelle's increment is exact already): exponential Adams-Bashforth 2
            x0, f0 = self._previous
            jac = (1.0 - w) * self.jacobian(k, sat) + w * self.jacobian(k + 1, sat)
            dn = f - f0 - jac @ (x - x0)
            dn[12] = 0.0
            y = y + ((1.0 - w) * p2a + w * p2b) @ dn
        self._previous = (x.copy(), f.copy())
        return y


METHODS = ("rk4", "exponential", "exponential2")


def fly_transition(aircraft, to: str = "cruise", *, schedule: TransitionSchedule | None = None,
                   acceleration: float = 0.75, settle: float = 8.0, step: float = 0.05, record: float = 0.1,
                   bandwidth: float = 2.0, duration: float | None = None, method: str = "rk4",
                   rotor_tol: float | None = None, rotor_newton: str = "speculative") -> TransitionResult:
    """Fly the transition from the hover trim to the cruise trim of the schedule (or back).

    Parameters
    ----------
    aircraft : Aircraft
        With pilot controls, inertia and ``[airframe.controls]`` limits (:func:`control_limits`).
    to : {'cruise', 'hover'}
    schedule : TransitionSchedule, optional
        Default :func:`transition_schedule` of the aircraft on :data:`DEFAULT_SCHEDULE`.
    acceleration : float
        Of the commanded speed ramp [m/s^2] (deceleration with ``to='hover'``).
    settle : float
        Flight after the ramp ends [s].
    step : float
        Integration step [s] (the convergence in the step is a test; the exponential method is run at
        0.1-0.4 s, tests/flight/test_transition_exponential.py).
    record : float
        Output interval [s] (a multiple of ``step``).
    bandwidth : float
        Of the nacelle servo [1/s].
    duration : float, optional
        Total flight time [s] (default ramp + settle).
    method : {'rk4', 'exponential', 'exponential2'}
        Classical Runge-Kutta (4 derivative calls per step), the exponential Euler method with the
        schedule's closed-loop Jacobians (1 call per step; module docstring, :class:`_ExponentialStepper`)
        or its second-order multistep form (exponential Adams-Bashforth 2, 1 call per step, run at 0.2-0.5 s).
    rotor_tol : float, optional
        Bound on the quasi-static rotor equations during the flight (default the flight model's, 1e-13).
    rotor_newton : {'speculative', 'sequential'}
        The flight model's rotor Newton during the flight (:data:`~tiltrotor.flight.dynamic_model.ROTOR_NEWTON`):
        by default each trial point is evaluated with its Jacobian columns in one batch (the same iterates
        as 'sequential', the model's default, in fewer calls). The model's own settings are restored after.

    Raises
    ------
    InputError
        Bad options or a model without what the transition needs.
    ConvergenceError
        A failed trim on the schedule, or a departure (attitude, altitude or speed off the scheduled
        trim by more than :data:`DEPARTURE`, or the rotor solve failing) with the time and the state.
    """
    if to not in ("cruise", "hover"):
        raise InputError(f"transition: the direction must be 'cruise' or 'hover', got {to!r}")
    if method not in METHODS:
        raise InputError(f"transition: the integrator must be one of {', '.join(METHODS)}, got {method!r}")
    for name, val in (("acceleration", acceleration), ("settle", settle), ("step", step), ("record", record),
                      ("bandwidth", bandwidth)):
        if not (np.isfinite(val) and val > 0) and not (name == "settle" and val == 0):
            raise InputError(f"transition: {name} must be > 0, got {val}")
    limits = control_limits(aircraft)
    sch = transition_schedule(aircraft) if schedule is None else schedule
    v_end, v_start = (sch.speed[-1], sch.speed[0]) if to == "cruise" else (sch.speed[0], sch.speed[-1])
    ramp = abs(v_end - v_start) / acceleration
    sign = 1.0 if to == "cruise" else -1.0
    v_cmd = lambda t: v_start + sign * acceleration * min(max(t, 0.0), ramp)
    command = lambda t: sch.nacelle_for_speed(v_cmd(t))
    loop = TransitionLoop(sch, limits, command, bandwidth=bandwidth)
    # the stepper's set-up evaluates the loads at both end trims: before the rotor solve's start is set
    expo = (_ExponentialStepper(loop, step, order=2 if method == "exponential2" else 1)
            if method.startswith("exponential") else None)
    i0 = 0 if to == "cruise" else -1
    x = np.concatenate([sch.x_trim[i0], [sch.nacelle[i0]]])
    sch.model.rotor_guess = np.asarray(sch.trims[i0].unknowns, float)[4 + 2:].copy()
    sch.model._warm_guess = None
    total = ramp + settle if duration is None else float(duration)
    if not (np.isfinite(total) and total > 0):
        raise InputError(f"transition: duration must be > 0 s, got {total}")
    if rotor_tol is not None and not (np.isfinite(rotor_tol) and 0 < rotor_tol < 1e-3):
        raise InputError(f"transition: rotor_tol must be in (0, 1e-3), got {rotor_tol}")
    from tiltrotor.flight.dynamic_model import ROTOR_NEWTON

    if rotor_newton not in ROTOR_NEWTON:
        raise InputError(f"transition: rotor_newton must be one of {', '.join(ROTOR_NEWTON)}, got {rotor_newton!r}")
    every = max(1, int(round(record / step)))
    n = int(np.ceil(total / step))
    model = sch.model
    saved = (model.rotor_newton, model.rotor_tol)
    model.rotor_newton = rotor_newton
    if rotor_tol is not None:
        model.rotor_tol = float(rotor_tol)
    try:
        time, X, U, power = _fly(loop, expo, x, n, step, every, to)
    finally:
        model.rotor_newton, model.rotor_tol = saved
    refs = [sch.at(b)[1] for b in X[:, 12]]
    sat = (U <= limits["low"] + 1e-12) | (U >= limits["high"] - 1e-12)
    speed = np.linalg.norm(X[:, 0:3], axis=1)
    end = {"speed_m_s": float(speed[-1] - v_end),
           "mast_angle_deg": float(np.degrees(X[-1, 12] - sch.nacelle[-1 if to == "cruise" else 0])),
           "altitude_m": float(-(X[-1, 11] - X[0, 11])),
           "max_rate_deg_s": float(np.degrees(np.max(np.abs(X[-1, 3:6]))))}
    ok = (abs(end["speed_m_s"]) < 0.5 and abs(end["mast_angle_deg"]) < 0.5 and abs(end["altitude_m"]) < 1.0
          and end["max_rate_deg_s"] < 1.0)
    return TransitionResult(to, time, X, U, np.array([command(tt) for tt in time]), power, speed, -X[:, 11],
                            np.array([np.linalg.norm(r[0:3]) for r in refs]), np.array([r[7] for r in refs]),
                            sat, sch, bool(ok), end, float(step), limits, method)


def _fly(loop: TransitionLoop, expo, x, n: int, step: float, every: int, to: str):
    """(time, states, controls, power) of n steps from x, recorded every ``every`` steps and at the end.

    Raises ConvergenceError on a failed rotor solve or a departure (:func:`_departed`).
    """
    from tiltrotor.dynamics.solve import rk4_step

    f = lambda t, y: loop.derivatives(t, y)  # noqa: E731
    rec_t, rec_x, rec_p = [0.0], [x.copy()], [None]
    t = 0.0
    for i in range(n):
        try:
            if expo is None:
                x = rk4_step(f, t, x, step)
            else:
                x = expo.step(t, x)
                if rec_p[-1] is None and len(rec_p) == len(rec_x):
                    rec_p[-1] = loop.last_power         # the step's one call was at the last recorded state
        except ConvergenceError as err:
            raise ConvergenceError(f"transition to {to}: the rotor solve failed at t = {t:.2f} s (departure)",
                                   err.residuals, _state_dict(loop, x), i) from None
        t = (i + 1) * step
        reason = _departed(loop, x)
        if reason:
            raise ConvergenceError(f"transition to {to}: the aircraft departed at t = {t:.2f} s ({reason})",
                                   {"reason": reason}, _state_dict(loop, x), i + 1)
        if (i + 1) % every == 0 or i == n - 1:
            rec_t.append(t); rec_x.append(x.copy()); rec_p.append(None)
    time, X = np.array(rec_t), np.array(rec_x)
    U = np.array([loop.controls(xx) for xx in X])
    model = loop.schedule.model
    power = np.array([float(np.ravel(model.loads(0.0, xx[:12], np.concatenate([uu, [xx[12]]]))["power"])[0])
                      if (expo is None or p is None) else p for xx, uu, p in zip(X, U, rec_p)])
    return time, X, U, power


def _state_dict(loop, x) -> dict:
    return {n: float(v) for n, v in zip(loop.state_names, x)}


def _departed(loop: TransitionLoop, x) -> str:
    """Why the state has left the scheduled trim (empty when it has not)."""
    if not np.all(np.isfinite(x)):
        return "non-finite state"
    xr, _, _ = loop.reference(x[12])
    if abs(x[6]) > DEPARTURE["attitude_rad"] or abs(x[7] - xr[7]) > DEPARTURE["attitude_rad"]:
        return f"attitude phi {np.degrees(x[6]):.1f} deg, theta {np.degrees(x[7]):.1f} deg"
    if abs(x[11] - loop.z_ref) > DEPARTURE["altitude_m"]:
        return f"altitude {-x[11]:.1f} m against {-loop.z_ref:.1f} m"
    if abs(np.linalg.norm(x[0:3]) - np.linalg.norm(xr[0:3])) > DEPARTURE["speed_m_s"]:
        return f"speed {np.linalg.norm(x[0:3]):.1f} m/s against the scheduled {np.linalg.norm(xr[0:3]):.1f} m/s"
    return ""
