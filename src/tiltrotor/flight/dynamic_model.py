"""The vehicle as a :class:`~tiltrotor.dynamics.DynamicModel`: rigid body plus rotors (quasi-static or dynamic).

States: the 12 rigid-body states of :mod:`tiltrotor.flight.rigid_body`
(``u v w p q r phi theta psi x y z``, body axes x forward, y right, z down,
NED earth axes, 3-2-1 Euler angles). Inputs: the vehicle's rotor controls
(:attr:`~tiltrotor.flight.vehicle.Vehicle.control_names`) [rad] and the mast
(nacelle) angle ``mast_angle`` [rad] (held, no nacelle dynamics).

Force and moment: :meth:`~tiltrotor.flight.vehicle.Vehicle.loads`, the same
sum the trim solves (rotors by blade elements with flap harmonics, airframe
components, weight). The air velocity at the c.g. is -(u, v, w) plus an
optional steady wind; the body rates (p, q, r) reach the rotors through
:func:`~tiltrotor.flight.rotors.mast_loads` (gyroscopic and aerodynamic flap
moments of the hub rotation, hub velocity omega x r: the rotor pitch and
roll damping) and each airframe component through its local velocity
v - omega x (r_c - r_cg) (tail damping).

Rotor speed: a rotor on the model file's rotor-speed schedule (``rotor_speed_airplane``)
turns at Omega of the mast-angle input (:meth:`FlightDynamicsModel.rotor_speeds`, the
vehicle's continuous schedule), held exactly by the motor: no rotor-speed state, no
d(Omega)/dt (the mast angle is an input without dynamics). Every Omega of the model follows
it: the blade-element loads and flap equation (:func:`~tiltrotor.flight.rotors.rotor_batch`),
the time rates of the flap states (d/dt = Omega d/d psi), the inflow lags (time scale
M / Omega) and the stabiliser bar.

Quasi-static rotors: each rotor's flap harmonics and mean induced inflow
are solved at every call (Newton on the same flap and momentum equations as
the trim), i.e. the rotor is assumed to reach its periodic response
instantly (Padfield, *Helicopter Flight Dynamics*, 2nd ed., ch. 3,
'quasi-steady' flapping; valid for body motions much slower than the
regressing flap mode and the inflow time constant). The hub's heave
acceleration is left out (no Z_w_dot); the hub angular-acceleration terms of
the flap equation are an option (``hub_accelerations=True``): the body's
angular acceleration depends on the rotor moments and these on it, solved by
fixed-point iteration (``acceleration_iterations`` passes from omega_dot = 0,
contracting by about the ratio of the blades' flap inertia to the body's).

Dynamic inflow (option ``inflow="dynamic"``): each rotor's mean induced
inflow lambda_0 becomes a state (``<rotor>.lambda_0``, after the 12
rigid-body states) with the uniform Pitt-Peters lag (Peters & HaQuang, *J.
AHS* 33(4), 1988; Padfield ch. 3)

    (M / Omega) d(lambda_0)/dt = C_T - 2 V_T lambda_0,   M = 8 / (3 pi),
    V_T = sqrt(mu^2 + lambda^2),

written through the trim's own inflow equation r = C_T / (2 V_T) - lambda_0
as d(lambda_0)/dt = (Omega / M) 2 V_T r; the lower rotor of a coaxial pair
relaxes to its case-4 momentum balance (:func:`~tiltrotor.flight.rotors.lower_inflow_residual`)
with the same time constant (an assumption: the seed gives no coaxial
inflow dynamics).

Dynamic Pitt-Peters inflow, three states per rotor (option
``inflow="dynamic-pitt-peters"``): each rotor's mean lambda_0 and first
harmonics lambda_1c, lambda_1s (own azimuth, psi = 0 downstream; the inflow
at the blades is mu_z + lambda_0 + x (lambda_1c cos psi + lambda_1s sin psi),
the same path the static distributions take,
:func:`~tiltrotor.flight.rotors.inflow_harmonics_static`) are states
(``<rotor>.lambda_0`` of every rotor, then ``<rotor>.lambda_1c``,
``<rotor>.lambda_1s``), obeying :class:`~tiltrotor.rotor.inflow.DynamicPittPeters`
(Pitt & Peters 1981; Peters & HaQuang 1988; Johnson, *Rotorcraft
Aeromechanics*, ch. 11)

    (M / Omega) d(lambda)/dt + V L(chi)^-1 lambda = (C_T, C_1s, C_1c)

forced by each rotor's thrust and the first moments C_1c, C_1s of its
aerodynamic thrust loading (``first_moments`` of
:func:`~tiltrotor.flight.rotors.rotor_batch`), with the L matrix's skew
couplings +-(K/2) tan(chi/2) and K the vehicle's static Pitt-Peters
constant (``options.pitt_peters_constant``, default 15 pi/32, so the steady
C_T-driven gradient is the static k_x = K tan(chi/2)). The harmonic
equations are written in wind axes (psi measured from the direction
psi_w = atan2(mu_y, mu_x) the free stream leaves the disc towards) and
rotated back to the rotor's azimuth, so sideslip is handled. The lower
rotor of a coaxial pair keeps the mean-inflow lag towards its case-4
balance (as 'dynamic') and the harmonic rows of its own loading (an
assumption). The static trim is not an equilibrium of this model when the
rotor's first moments are non-zero (hingeless rotors, c.g. offsets), so
:meth:`FlightDynamicsModel.equilibrium_state` refines it: Newton on
u_dot..r_dot and the rotor-state derivatives for the controls, pitch and
roll attitude and the rotor states at the trim's flight path
(:meth:`FlightDynamicsModel.settle`).

Dynamic flapping (option ``flap="dynamic"``): each rotor's flap harmonics
become multiblade coordinates ``<rotor>.beta_0``, ``beta_1c``, ``beta_1s``
(rad) with their time rates ``..._dot`` (rad/s) as states, after the
rigid-body states and before any inflow states. The same blade-element flap
equation, projected on the harmonics over one revolution with the
coefficients frozen (the constant-coefficient approximation, exact in hover
for three or more blades; Johnson, *Rotorcraft Aeromechanics*, sec. 16.3),
gives their accelerations (:func:`~tiltrotor.flight.rotors.rotor_batch`
with ``flap_rates``), and the hub loads include the blades' flap inertia.

Stabiliser bar and tail-rotor coning (options ``stabiliser_bar``,
``tail_rotor_flap``): with ``tail_rotor_flap='coning'`` only the tail rotor's
coning and its rate are states, its cyclic harmonics are solved with the
inflow at each call (zero acceleration of those harmonics, the steady
periodic response to the coning state). A main rotor with a
:class:`~tiltrotor.rotor.stabiliser_bar.StabiliserBar` adds, after all other
states, ``<rotor>.bar_1c``, ``bar_1s`` [rad] and their rates [rad/s]; their
accelerations are the bar's projected paddle flap equation in the air and
body rates at the hub (paddle induced velocity: the rotor's lambda_0 Omega R),
and the inputs ``cyclic_cos``, ``cyclic_sin`` become swashplate angles: the
blades get K_s times them plus K_b times the bar flapping
(:meth:`~tiltrotor.rotor.stabiliser_bar.StabiliserBar.blade_cyclic`). The
trim (blade cyclic) maps onto this model's equilibrium exactly
(:meth:`~tiltrotor.rotor.stabiliser_bar.StabiliserBar.swashplate_for`). With
both options and ``flap='dynamic'`` a single-rotor helicopter has the
helicopter-downwash seed's 24 states (docs/flight-dynamics.md).
"""

from __future__ import annotations

import numpy as np

from tiltrotor.errors import ConvergenceError, InputError
from tiltrotor.flight import rigid_body as rb
from tiltrotor.flight.frames import gravity_to_body
from tiltrotor.flight.rotors import n_rotor_states
from tiltrotor.flight.vehicle import Vehicle
from tiltrotor.numerics import newton_batched, newton_speculative
from tiltrotor.physics.atmosphere import G0
from tiltrotor.rotor.inflow import MEAN_INFLOW_APPARENT_MASS, DynamicPittPeters

#: Values of the ``inflow`` option: rotor inflow dynamics (the distribution is ``RotorModelOptions.inflow``).
INFLOW_DYNAMICS = ("quasi-static", "dynamic", "dynamic-pitt-peters")

#: Least residual reduction per chord step of the warm start before Newton takes over (:meth:`FlightDynamicsModel._chord_solve`).
CHORD_REDUCTION = 0.1

#: Newton iterations of the quasi-static rotor solve: 'sequential' (:func:`~tiltrotor.numerics.newton_batched`,
#: trial point, then its Jacobian columns) or 'speculative' (:func:`~tiltrotor.numerics.newton_speculative`,
#: both in one batch: the same iterates to round-off, about half the calls).
ROTOR_NEWTON = ("sequential", "speculative")

OUTPUT_EXTRA = ("airspeed", "angle_of_attack", "sideslip")


class FlightDynamicsModel:
    """Nonlinear 6-DOF flight dynamics of a :class:`~tiltrotor.flight.vehicle.Vehicle` (module docstring).

    Parameters
    ----------
    vehicle : Vehicle
        The built vehicle (:func:`tiltrotor.analysis.flight_dynamics.flight_model`
        builds it, with its inertia, from an Aircraft).
    inertia : array_like
        (Ixx, Iyy, Izz[, Ixz]) or 3 x 3 [kg m^2] about the c.g., body axes.
    wind : array_like (3,), optional
        Steady wind velocity in NED [m/s] (default still air).
    rotor_guess : array_like, optional
        Starting values of the rotor states (trim layout after the attitude);
        :meth:`from_trim` sets those of the trim.
    rotor_tol : float
        Bound on the rotor equations of the quasi-static solve [-].
    warm_start : {True, False, 'chord'}
        Start the quasi-static rotor solve from the previous call's solution
        (default) instead of ``rotor_guess``, and return the previous result when
        called again with the same arguments. The root is the same; the answer
        moves only within ``rotor_tol`` of the rotor residuals (the Newton path
        differs), i.e. the derivatives to ~1e-12 of their scale. After a failed
        warm start the solve restarts from ``rotor_guess``. False: every call
        starts from ``rotor_guess`` (results independent of the call history).
        'chord': the warm start predicted from the previous solution with the
        stored sensitivity dz/d(x, u) and refined by chord steps with Broyden's
        update, one evaluation each, Newton taking over when they stall
        (:meth:`_chord_solve`; the same bound ``rotor_tol`` on the residuals,
        so the root to the same tolerance; 1-3 evaluations a call instead of
        about 5; the time simulations' choice, :func:`~tiltrotor.analysis.flight_dynamics.simulate_aircraft`).
    rotor_newton : {'sequential', 'speculative'}
        The Newton iteration of the quasi-static rotor solve (:data:`ROTOR_NEWTON`):
        'speculative' evaluates each trial point with the Jacobian columns about
        it in one batch (the same iterates to round-off, about half the calls;
        the transition's exponential methods use it).
    inflow : {'quasi-static', 'dynamic', 'dynamic-pitt-peters'}
        'dynamic' adds each rotor's lambda_0 as a state (uniform lag),
        'dynamic-pitt-peters' lambda_0, lambda_1c, lambda_1s (module docstring).
    flap : {'quasi-static', 'dynamic'}
        'dynamic' adds each rotor's flap harmonics (multiblade coordinates) and
        their time rates as states (module docstring).
    hub_accelerations : bool
        Include the hub angular acceleration in the flap equation (module docstring).
    acceleration_iterations : int
        Fixed-point passes for it (>= 1).
    controls : {None, 'rotor', 'pilot'}
        Inputs: the vehicle's own (None, default), its rotor controls, or the
        pilot controls mixed by nacelle angle (:mod:`tiltrotor.flight.control_mixing`).
    tail_rotor_flap : {'all', 'coning'}
        With ``flap='dynamic'``: 'coning' keeps only the tail rotor's coning
        ``<tail>.beta_0`` (and its rate) as a state, its cyclic flapping
        quasi-static (module docstring, "Stabiliser bar and tail-rotor coning").
    stabiliser_bar : {'auto', 'dynamic', 'off'}
        The main rotor's Bell-Hiller bar (:mod:`tiltrotor.rotor.stabiliser_bar`):
        'dynamic' adds ``<rotor>.bar_1c``, ``bar_1s`` and their rates, and the
        cyclic inputs become swashplate angles mixed with the bar flapping;
        'off' leaves the bar out (the cyclic inputs pitch the blades); 'auto' is
        'dynamic' when the rotor has a bar.

    Attributes
    ----------
    state_names, input_names, output_names, *_units : tuple of str
    vehicle : Vehicle
    inertia : ndarray (3, 3)
    """

    def __init__(self, vehicle: Vehicle, inertia, *, wind=None, rotor_guess=None, rotor_tol: float = 1e-13,
                 inflow: str = "quasi-static", flap: str = "quasi-static", hub_accelerations: bool = False,
                 acceleration_iterations: int = 3, controls: str | None = None, tail_rotor_flap: str = "all",
                 stabiliser_bar: str = "auto", warm_start: bool | str = True, rotor_newton: str = "sequential"):
        if not isinstance(vehicle, Vehicle):
            raise InputError(f"the flight-dynamics model needs a built Vehicle, not {type(vehicle).__name__} "
                             "(tiltrotor.analysis.flight_dynamics.flight_model builds one from an Aircraft)")
        self.vehicle: Vehicle = vehicle.with_controls(controls)
        self.inertia = rb.inertia_tensor(inertia)
        self._inertia_checked = self.inertia          # validated once: the derivatives skip the check for it
        self.mass = float(self.vehicle.mass)
        self.wind = np.zeros(3) if wind is None else np.asarray(wind, float).reshape(3)
        self.rotor_tol = float(rotor_tol)
        if rotor_newton not in ROTOR_NEWTON:
            raise InputError(f"FlightDynamicsModel: rotor_newton must be one of {', '.join(ROTOR_NEWTON)}, "
                             f"got {rotor_newton!r}")
        self.rotor_newton = rotor_newton
        nr = n_rotor_states(self.vehicle.options) * sum(len(m.rotors) for m in self.vehicle.masts)
        self.n_rotor = nr
        if rotor_guess is None:
            from tiltrotor.flight.trim import initial_guess

            rotor_guess = initial_guess(self.vehicle, 0.0, 0.0)[len(self.vehicle.control_names) + 2:]
        self.rotor_guess = np.asarray(rotor_guess, float).reshape(nr)
        if warm_start not in (True, False, "chord"):
            raise InputError(f"warm_start must be True, False or 'chord', got {warm_start!r}")
        self.warm_start = warm_start if warm_start == "chord" else bool(warm_start)
        self._warm_guess = None            # (rotor_guess bytes, last quasi-static solution): the warm start
        self._last_solve = None            # (arguments, (solution, loads)) of the last solve, reused on a repeat
        self._chord = None                 # stored rotor Jacobian and sensitivity of the chord warm start
        self.state_names = rb.STATE_NAMES
        self.state_units = rb.STATE_UNITS
        self.input_names = tuple(self.vehicle.control_names) + ("mast_angle",)
        self.input_units = ("rad",) * len(self.input_names)
        self.output_names = rb.STATE_NAMES + OUTPUT_EXTRA
        self.output_units = rb.STATE_UNITS + ("m/s", "rad", "rad")
        self.rotor_names = tuple(self.vehicle.rotor_state_names)
        if inflow not in INFLOW_DYNAMICS:
            raise InputError(f"inflow must be one of {', '.join(INFLOW_DYNAMICS)} (the inflow dynamics; the "
                             f"distribution is RotorModelOptions.inflow), got {inflow!r}")
        if flap not in ("quasi-static", "dynamic"):
            raise InputError(f"flap must be 'quasi-static' or 'dynamic', got {flap!r}")
        self.inflow = inflow
        self.flap = flap
        self.hub_accelerations = bool(hub_accelerations)
        self.acceleration_iterations = max(1, int(acceleration_iterations))
        is_lam = np.array([n.endswith("lambda_0") for n in self.rotor_names])
        self._lam = np.flatnonzero(is_lam)                    # lambda_0 entries of the rotor vector
        if tail_rotor_flap not in ("all", "coning"):
            raise InputError(f"tail_rotor_flap must be 'all' or 'coning', got {tail_rotor_flap!r}")
        self.tail_rotor_flap = tail_rotor_flap
        tails = {mr.rotor.name for m in self.vehicle.masts if m.is_tail_rotor for mr in m.rotors}
        if tail_rotor_flap == "coning" and flap != "dynamic":
            raise InputError("tail_rotor_flap='coning' needs flap='dynamic' (with quasi-static flapping no flap "
                             "harmonic is a state)")
        if tail_rotor_flap == "coning" and not tails:
            raise InputError(f"tail_rotor_flap='coning': vehicle {self.vehicle.name} has no tail rotor")
        all_flap = np.flatnonzero(~is_lam)                    # every flap entry (the layout of flap rates)
        self._flap = np.array([k for k in all_flap if tail_rotor_flap == "all" or not (
            self.rotor_names[k].rsplit(".", 1)[0] in tails and not self.rotor_names[k].endswith("beta_0"))], int)
        self._flap_pos = np.searchsorted(all_flap, self._flap)        # their places among all flap entries
        self._n_flap_all = all_flap.size
        qs = np.setdiff1d(all_flap, self._flap)                         # quasi-static flap entries beside states
        self._qs_flap, self._qs_flap_pos = qs, np.searchsorted(all_flap, qs)
        self._rotors = [mr for m in self.vehicle.masts for mr in m.rotors]
        self._lower = np.array([i > 0 for m in self.vehicle.masts for i in range(len(m.rotors))])
        nf, n = self._flap.size, 12
        index = {mr.rotor.name: i for i, mr in enumerate(self._rotors)}
        self._flap_rotor = np.array([index[self.rotor_names[k].rsplit(".", 1)[0]] for k in self._flap], int)
        self._omega_flap = self._flap_omega(0.0)                # the helicopter-mode Omega of each flap state
        self._i_flap = self._i_rate = self._i_lam = self._i_harm = None
        if flap == "dynamic":
            flap_names = tuple(self.rotor_names[k] for k in self._flap)
            self.state_names = self.state_names + flap_names + tuple(f"{nm}_dot" for nm in flap_names)
            self.state_units = self.state_units + ("rad",) * nf + ("rad/s",) * nf
            self._i_flap, self._i_rate = slice(n, n + nf), slice(n + nf, n + 2 * nf)
            n += 2 * nf
        if inflow in ("dynamic", "dynamic-pitt-peters"):
            lam_names = tuple(self.rotor_names[k] for k in self._lam)
            self.state_names = self.state_names + lam_names
            self.state_units = self.state_units + ("",) * len(lam_names)
            self._i_lam = slice(n, n + len(lam_names))
            n += len(lam_names)
        if inflow == "dynamic-pitt-peters":
            harm_names = tuple(f"{mr.rotor.name}.lambda_1{t}" for mr in self._rotors for t in ("c", "s"))
            self.state_names = self.state_names + harm_names
            self.state_units = self.state_units + ("",) * len(harm_names)
            self._i_harm = slice(n, n + len(harm_names))
            k_pp = float(self.vehicle.options.pitt_peters_constant)
            self._pitt_peters = [DynamicPittPeters(mr.rotor.rotor_speed, k_pp) for mr in self._rotors]
            n += len(harm_names)
        self._setup_bar(stabiliser_bar, n)
        if self._bar is not None and inflow == "dynamic-pitt-peters":
            raise InputError("a stabiliser bar with inflow='dynamic-pitt-peters' is not modelled; use the "
                             "quasi-static or mean-only dynamic inflow with the bar")
        self.output_names = self.state_names + OUTPUT_EXTRA
        self.output_units = self.state_units + ("m/s", "rad", "rad")

    # ------------------------------------------------------------------ construction from a trim
    @classmethod
    def from_trim(cls, vehicle, trim, inertia, **kw) -> tuple["FlightDynamicsModel", np.ndarray, np.ndarray]:
        """The model and the equilibrium (x0, u0) of a :class:`~tiltrotor.flight.trim.TrimResult`.

        x0: body velocity of steady straight flight at the trim's speed and
        flight-path angle, heading North (psi = 0), zero rates, the trimmed
        pitch and roll attitude, position 0; u0: the trimmed controls and mast
        angle. The rotor states of the trim seed the quasi-static solve.
        """
        model = cls(vehicle, inertia, **kw)
        nc = len(model.vehicle.control_names)
        model.rotor_guess = np.asarray(trim.unknowns, float)[nc + 2:].copy()
        x0, u0 = model.equilibrium_state(trim)
        return model, x0, u0

    def equilibrium_state(self, trim) -> tuple[np.ndarray, np.ndarray]:
        """(x0, u0) of a trim (see :meth:`from_trim`)."""
        from tiltrotor.flight.frames import relative_wind_gravity

        roll, pitch = trim.roll_attitude, trim.pitch_attitude
        v_air_body = gravity_to_body(roll, pitch) @ relative_wind_gravity(trim.speed_m_s, trim.climb_angle)
        x0 = np.zeros(12)
        x0[0:3] = -v_air_body + gravity_to_body(roll, pitch) @ self.wind
        x0[6], x0[7] = roll, pitch
        u0 = np.array([trim.controls[n] for n in self.vehicle.control_names] + [trim.mast_angle], float)
        rotor = np.asarray(trim.unknowns, float)[len(self.vehicle.control_names) + 2:]
        if self.flap == "dynamic":
            x0 = np.concatenate([x0, rotor[self._flap], np.zeros(self._flap.size)])
        if self.inflow in ("dynamic", "dynamic-pitt-peters"):
            x0 = np.concatenate([x0, rotor[self._lam]])
        if self.inflow == "dynamic-pitt-peters":
            # start from the trim's static distribution, then make it an equilibrium of this model
            v_air, _ = self._kinematics(x0)
            nc = len(self.vehicle.control_names)
            ld = self.vehicle.loads(u0[None, :nc], rotor[None], v_air[None], float(u0[nc]), roll=roll, pitch=pitch,
                                    body_rates=np.zeros((1, 3)), gravity=False)
            x0 = np.concatenate([x0, np.concatenate([o["inflow_harmonics"][0] for o in ld["rotors"]])])
            x0, u0 = self.settle(x0, u0, trim.speed_m_s, trim.climb_angle)
        if self._bar is not None:
            x0, u0 = self._bar_equilibrium(x0, u0, rotor)
        return x0, u0

    def settle(self, x0, u0, speed: float, climb_angle: float = 0.0, tol: float = 1e-11,
               max_iter: int = 20) -> tuple[np.ndarray, np.ndarray]:
        """Steady straight flight of this model: (x, u) with u_dot ... r_dot and every rotor-state derivative zero.

        Newton (:func:`~tiltrotor.numerics.newton_batched`) from (x0, u0) for the
        rotor controls, the roll and pitch attitude and the states after the
        rigid-body ones, the body velocity following the attitude at the
        airspeed ``speed`` [m/s] and flight-path angle ``climb_angle`` [rad]
        (heading North, zero rates, the mast angle held). Residuals in the
        derivatives' own units (m/s^2, rad/s^2, 1/s) below ``tol``.

        Raises
        ------
        ConvergenceError
            With the residuals and the last iterate by name.
        """
        from tiltrotor.flight.frames import relative_wind_gravity

        x0, u0 = np.array(x0, float), np.array(u0, float)
        nc = len(self.vehicle.control_names)
        v_g = relative_wind_gravity(speed, climb_angle)
        eqs = np.r_[0:6, 12:x0.size]

        def point(z):
            x, u = x0.copy(), u0.copy()
            u[:nc] = z[:nc]
            x[6], x[7] = z[nc], z[nc + 1]
            tgb = gravity_to_body(x[6], x[7])
            x[0:3] = -(tgb @ v_g) + tgb @ self.wind
            x[12:] = z[nc + 2:]
            return x, u

        def fun(zb):
            return np.array([np.asarray(self.derivatives(0.0, *point(z)), float)[eqs] for z in zb])

        z0 = np.concatenate([u0[:nc], [x0[6], x0[7]], x0[12:]])
        caps = np.concatenate([np.full(nc + 2, 0.05), np.full(x0.size - 12, 0.02)])
        z, res, it, ok = newton_batched(fun, z0, caps, tol, max_iter)
        if not ok:
            names = [self.state_names[k] + "_dot" for k in eqs]
            unknowns = list(self.vehicle.control_names) + ["roll_attitude", "pitch_attitude"] + \
                list(self.state_names[12:])
            raise ConvergenceError("flight-dynamics equilibrium (settle)", dict(zip(names, map(float, res))),
                                   dict(zip(unknowns, map(float, z))), it)
        return point(z)

    # ------------------------------------------------------------------ the model
    def _kinematics(self, x):
        x = np.asarray(x, float)
        tgb = gravity_to_body(x[6], x[7], x[8])
        v_air = tgb @ self.wind - x[0:3]                      # air velocity relative to the aircraft, body axes
        return v_air, x[3:6]

    def rotor_states(self, t, x, u, body_accelerations=None) -> np.ndarray:
        """The rotor states (flap harmonics, lambda_0 of each rotor) at (x, u).

        Quasi-static: all solved; dynamic inflow: the flap harmonics solved
        with the lambda_0 of the state vector.

        Raises
        ------
        ConvergenceError
            When the rotor equations cannot be solved (residuals by name).
        """
        return self._rotor_solve(t, x, u, body_accelerations)[0]

    def _rotor_solve(self, t, x, u, body_accelerations=None):
        """(:meth:`rotor_states`, the vehicle loads of the Newton solve's last evaluation at them, or None)."""
        x, u = np.asarray(x, float), np.asarray(u, float)
        key = (x.tobytes(), u.tobytes(), None if body_accelerations is None
               else np.asarray(body_accelerations, float).tobytes(), self.rotor_guess.tobytes(),
               np.asarray(self.wind, float).tobytes(), id(self.vehicle), self.rotor_tol)
        if self.warm_start and self._last_solve is not None and self._last_solve[0] == key:
            full, loads = self._last_solve[1]
            return full.copy(), (None if loads is None else dict(loads))
        nc = len(self.vehicle.control_names)
        controls, mast = self._blade_controls(x, u)[None], float(u[nc])
        v_air, rates = self._kinematics(x)
        full = self.rotor_guess.copy()
        warm = self._warm_guess if self.warm_start else None
        if warm is not None and warm[0] == self.rotor_guess.tobytes():
            full = warm[1].copy()
        given = np.zeros(self.n_rotor, bool)
        if self._i_flap is not None:
            full[self._flap] = x[self._i_flap]
            given[self._flap] = True
        if self._i_lam is not None:
            full[self._lam] = x[self._i_lam]
            given[self._lam] = True
        free = np.flatnonzero(~given)
        if free.size == 0:
            return full, None
        flap_rates = self._flap_rates(x, u)
        harmonics = self._inflow_harmonics(x)
        last = {}

        def fun(zb):
            batch = np.repeat(full[None], zb.shape[0], 0)
            batch[:, free] = zb
            out = self.vehicle.loads(np.repeat(controls, zb.shape[0], 0), batch, v_air[None], mast, roll=x[6],
                                     pitch=x[7], body_rates=rates[None], gravity=False,
                                     body_accelerations=body_accelerations, flap_rates=flap_rates,
                                     inflow_harmonics=harmonics, airframe=zb.shape[0] == 1)
            if zb.shape[0] == 1:
                # a one-row call (the airframe included) may be the solution: its loads, to reuse
                last["z"], last["loads"] = zb[0].copy(), out
            return self._free_residual(out, free, flap_rates is not None)

        names = [self.rotor_names[k] for k in free]
        caps = np.array([0.2 if n.endswith("lambda_0") else 0.1 for n in names])
        chord_key = (self.rotor_guess.tobytes(), np.asarray(self.wind, float).tobytes(), id(self.vehicle),
                     free.tobytes(), float(u[nc]))
        use_chord = self.warm_start == "chord" and body_accelerations is None
        z, start, refresh = (self._chord_solve(fun, x, u, chord_key) if use_chord else (None, None, True))
        if z is not None:
            full[free] = z
            # the chord's last evaluation is at the solution (one row): its loads, to reuse
            loads = last["loads"] if "z" in last and np.array_equal(last["z"], z) else None
            self._warm_guess = (self.rotor_guess.tobytes(), full.copy())
            self._last_solve = (key, (full.copy(), None if loads is None else dict(loads)))
            return full, loads
        newton = newton_batched if self.rotor_newton == "sequential" else newton_speculative
        z, res, it, ok = newton(fun, full[free] if start is None else start, caps, self.rotor_tol, 40)
        if not ok and warm is not None:
            # the warm start failed (a jump in the state): the cold start of the stored guess
            last.clear()
            z, res, it, ok = newton(fun, self.rotor_guess[free], caps, self.rotor_tol, 40)
        if not ok and not (np.all(np.isfinite(res)) and np.max(np.abs(res)) < 1e3 * self.rotor_tol):
            raise ConvergenceError("quasi-static rotor states", dict(zip(names, map(float, res))),
                                   dict(zip(names, map(float, z))), it)
        full[free] = z
        # Newton's last evaluation is at the solution (same arguments, one row): the loads there, to reuse
        loads = last["loads"] if "z" in last and np.array_equal(last["z"], z) else None
        if self.warm_start:
            self._warm_guess = (self.rotor_guess.tobytes(), full.copy())
            self._last_solve = (key, (full.copy(), None if loads is None else dict(loads)))
            if use_chord and ok and refresh:
                self._chord_setup(fun, x, u, full, free, chord_key)
            elif use_chord and ok:
                self._chord.update(x=x.copy(), u=u.copy(), z=full[free].copy())
        return full, loads

    def _free_residual(self, out: dict, free: np.ndarray, dynamic_flap: bool) -> np.ndarray:
        """The quasi-static rotor equations (B, n_free) of a :meth:`Vehicle.loads` result.

        Beside flap states, a quasi-static flap harmonic is the one whose
        acceleration vanishes (``flap_accel``); otherwise the rotor residuals.
        """
        res = out["rotor_residual"]
        if self._qs_flap.size and dynamic_flap:
            res = res.copy()
            res[:, self._qs_flap] = out["flap_accel"][:, self._qs_flap_pos]
        return res[:, free]

    # ------------------------------------------------------------------ warm start: chord iteration
    def _chord_setup(self, fun, x, u, full, free, chord_key) -> None:
        """Store the rotor Jacobian and the sensitivity dz/d(x, u) at a solution z(x, u) for :meth:`_chord_solve`.

        R_z by forward differences of ``fun`` (one batch, the step of
        :func:`~tiltrotor.numerics.newton_batched`); R_(x, u) by forward
        differences (relative step 1e-6, one batch of all states and inputs but
        the mast angle, which is held); dz/d(x, u) = -R_z^-1 R_(x, u).
        """
        z = full[free].copy()
        r0 = fun(z[None])[0]
        h = 1e-7 * np.maximum(1.0, np.abs(z))
        jac = (fun(z[None] + np.diag(h)) - r0[None]).T / h[None]
        try:
            jac_inv = np.linalg.inv(jac)
        except np.linalg.LinAlgError:
            self._chord = None
            return
        nx, nu = x.size, u.size - 1                    # the mast angle (last input) is held: no column
        hx = 1e-6 * np.maximum(1.0, np.abs(np.r_[x, u[:nu]]))
        xb, ub = np.repeat(x[None], nx + nu + 1, 0), np.repeat(u[None], nx + nu + 1, 0)
        xb[1:nx + 1, :] += np.diag(hx[:nx])
        ub[nx + 1:, :nu] += np.diag(hx[nx:])
        rows = self._residual_rows(xb, ub, full, free)
        sens = -jac_inv @ ((rows[1:] - rows[0]).T / hx[None])
        self._chord = {"key": chord_key, "x": x.copy(), "u": u.copy(), "z": z, "jac_inv": jac_inv,
                       "sensitivity": sens}

    def _residual_rows(self, xb, ub, full, free) -> np.ndarray:
        """The quasi-static rotor equations (B, n_free) for rows of states and inputs (one mast angle), z = full[free]."""
        nc = len(self.vehicle.control_names)
        b = xb.shape[0]
        controls = np.array([self._blade_controls(xi, ui) for xi, ui in zip(xb, ub)])
        kin = [self._kinematics(xi) for xi in xb]
        v_air, rates = np.array([k[0] for k in kin]), np.array([k[1] for k in kin])
        batch = np.repeat(full[None], b, 0)
        if self._i_flap is not None:
            batch[:, self._flap] = xb[:, self._i_flap]
        if self._i_lam is not None:
            batch[:, self._lam] = xb[:, self._i_lam]
        flap_rates = None if self._i_rate is None else np.concatenate([self._flap_rates(xi, ui) for xi, ui in zip(xb, ub)])
        harmonics = None if self._i_harm is None else xb[:, self._i_harm]
        out = self.vehicle.loads(controls, batch, v_air, float(ub[0, nc]), roll=xb[:, 6], pitch=xb[:, 7],
                                 body_rates=rates, gravity=False, flap_rates=flap_rates,
                                 inflow_harmonics=harmonics, airframe=False)
        return self._free_residual(out, free, flap_rates is not None)

    def _chord_solve(self, fun, x, u, chord_key):
        """(z, None, False) solved by chord steps from the stored sensitivity, or (None, best iterate, refresh).

        Predictor z_p = z_s + dz/d(x, u) ((x, u) - (x_s, u_s)) from the stored
        solution s (:meth:`_chord_setup`), then z <- z - R_z,s^-1 R(z) until
        max |R| < ``rotor_tol``: the root of the same equations as Newton's
        (the same bound on the residual), one evaluation per step. Each step
        must shrink the residual by :data:`CHORD_REDUCTION` at least (the inverse Jacobian is
        refreshed by Broyden's update after each step); otherwise (a large change
        of state) Newton with a fresh Jacobian takes over from the best iterate,
        and its solution refreshes the stored Jacobian and sensitivity (``refresh``),
        unless the chord had already come within 1e3 ``rotor_tol`` (a stall at the
        round-off floor, not a poor Jacobian: Newton finishes, the store is kept).
        """
        c = self._chord
        if c is None or c["key"] != chord_key:
            return None, None, True
        d = np.r_[x - c["x"], u[:-1] - c["u"][:-1]]
        z = c["z"] + c["sensitivity"] @ d
        best, err_best, r_best = None, np.inf, None
        for _ in range(8):
            r = fun(z[None])[0]
            err = float(np.max(np.abs(r))) if np.all(np.isfinite(r)) else np.inf
            if best is not None and np.isfinite(err):
                # Broyden's update of the inverse Jacobian (Dennis & Schnabel, sec. 8.3) with the step just taken
                hinv, s_k, y_k = c["jac_inv"], z - best, r - r_best
                hy = hinv @ y_k
                den = float(s_k @ hy)
                if abs(den) > 1e-300:
                    c["jac_inv"] = hinv + np.outer(s_k - hy, s_k @ hinv) / den
            if err < self.rotor_tol:
                c["x"], c["u"], c["z"] = x.copy(), u.copy(), z.copy()
                return z, None, False
            if not err < CHORD_REDUCTION * err_best:
                return None, best, not min(err, err_best) < 1e3 * self.rotor_tol
            best, err_best, r_best = z, err, r
            z = z - c["jac_inv"] @ r
        return None, best, not err_best < 1e3 * self.rotor_tol

    def _inflow_harmonics(self, x):
        """(1, 2 n_rotors) first-harmonic inflow states (lambda_1c, lambda_1s per rotor), or None."""
        return None if self._i_harm is None else np.asarray(x, float)[self._i_harm][None]

    def rotor_speeds(self, u) -> np.ndarray:
        """Omega [rad/s] of every rotor (the order of the rotor states) at the inputs u: the mast angle's.

        A rotor on the model file's rotor-speed schedule (``rotor_speed_airplane``,
        :meth:`~tiltrotor.flight.vehicle.Vehicle.rotor_speeds`) turns at the speed of the mast-angle input,
        held exactly (no drive-train dynamics, and no d(Omega)/dt term: the mast angle is an input,
        without its own dynamics); any other at its ``rotor_speed``.
        """
        return np.array(self.vehicle.rotor_speeds(float(np.asarray(u, float)[len(self.vehicle.control_names)])))

    def _flap_omega(self, mast_angle: float) -> np.ndarray:
        """Omega [rad/s] of each flap-state entry at a mast angle [rad]."""
        return np.array(self.vehicle.rotor_speeds(float(mast_angle)), float)[self._flap_rotor]

    def _flap_rates(self, x, u):
        """d/d psi of the flap harmonics (1, n_flap) from their time rates in the state, or None.

        d/d psi = (1/Omega) d/dt with Omega of the mast angle in the inputs u.
        """
        if self._i_rate is None:
            return None
        rates = np.zeros((1, self._n_flap_all))
        omega = self._omega_flap if not self.vehicle.rotor_speed_scheduled else \
            self._flap_omega(u[len(self.vehicle.control_names)])
        rates[0, self._flap_pos] = x[self._i_rate] / omega
        return rates

    def loads(self, t, x, u, body_accelerations=None) -> dict:
        """:meth:`Vehicle.loads` at (x, u) with the quasi-static rotor states, gravity excluded."""
        x, u = np.asarray(x, float), np.asarray(u, float)
        if x.shape != (len(self.state_names),) or u.shape != (len(self.input_names),):
            raise InputError(f"FlightDynamicsModel: x must have {len(self.state_names)} and u "
                             f"{len(self.input_names)} entries")
        nc = len(self.vehicle.control_names)
        acc = None if body_accelerations is None else np.asarray(body_accelerations, float).reshape(1, 3)
        z, out = self._rotor_solve(t, x, u, acc)
        v_air, rates = self._kinematics(x)
        if out is None:
            out = self.vehicle.loads(self._blade_controls(x, u)[None], z[None], v_air[None], float(u[nc]), roll=x[6],
                                 pitch=x[7], body_rates=rates[None], gravity=False, body_accelerations=acc,
                                 flap_rates=self._flap_rates(x, u),
                                     inflow_harmonics=self._inflow_harmonics(x))
        out["rotor_states"] = z
        return out

    def derivatives(self, t, x, u) -> np.ndarray:
        """x_dot of the rigid body under the vehicle's force and moment [SI]."""
        x = np.asarray(x, float)
        ld = self.loads(t, x, u)
        checked = self.inertia is self._inertia_checked
        body = rb.rigid_body_derivatives(x[:12], ld["force"][0], ld["moment"][0], self.mass, self.inertia, G0,
                                         checked=checked)
        if self.hub_accelerations:
            for _ in range(self.acceleration_iterations):
                ld = self.loads(t, x, u, body_accelerations=body[3:6])
                body = rb.rigid_body_derivatives(x[:12], ld["force"][0], ld["moment"][0], self.mass, self.inertia,
                                                 G0, checked=checked)
        parts = [body]
        if self._i_rate is not None:
            # multiblade flap coordinates: d(a)/dt = a_dot, d(a_dot)/dt = Omega^2 a''
            omega = self._omega_flap if not self.vehicle.rotor_speed_scheduled else \
                self._flap_omega(u[len(self.vehicle.control_names)])
            parts += [x[self._i_rate], omega**2 * ld["flap_accel"][0][self._flap_pos]]
        bar = self._bar_derivatives(x, u, ld, body)
        if self.inflow == "quasi-static":
            return np.concatenate(parts + bar)
        # Pitt-Peters lag towards each rotor's inflow equation (module docstring); the trim's
        # equation is 10 (lambda_0 - C_T/(2 V_T)) for an upper/single rotor, 10 (f - lambda_0) for a lower one
        eq = ld["rotor_residual"][0][self._lam] / 10.0
        lam_dot = np.empty(eq.size)
        for k, (mr, out) in enumerate(zip(self._rotors, ld["rotors"])):
            v_t = float(np.hypot(out["mu"][0], out["lam"][0]))
            gap = eq[k] if self._lower[k] else -eq[k]
            lam_dot[k] = float(out["rotor_speed"][0]) / MEAN_INFLOW_APPARENT_MASS * 2.0 * v_t * gap
        if self.inflow == "dynamic":
            return np.concatenate(parts + [lam_dot] + bar)
        harm_dot = np.empty(2 * len(self._rotors))
        for k, (pp, out) in enumerate(zip(self._pitt_peters, ld["rotors"])):
            lam0_dot, harm_dot[2 * k:2 * k + 2] = self._pitt_peters_rates(pp, out)
            if not self._lower[k]:
                lam_dot[k] = lam0_dot
        return np.concatenate(parts + [lam_dot, harm_dot] + bar)

    @staticmethod
    def _pitt_peters_rates(pp: DynamicPittPeters, out: dict):
        """(d lambda_0/dt, d(lambda_1c, lambda_1s)/dt) [1/s] of one rotor from its :func:`rotor_batch` output.

        The harmonics and the first moments are turned into wind axes (psi from
        psi_w = atan2(mu_y, mu_x)), the Pitt-Peters equations evaluated there and
        the harmonic rates turned back to the rotor's own azimuth.
        """
        omega = float(out["rotor_speed"][0])
        if omega != pp.rotor_speed:             # a scheduled rotor speed: the time scale M / Omega of its speed
            from dataclasses import replace

            pp = replace(pp, rotor_speed=omega)
        psi_w = float(np.arctan2(out["mu_y"][0], out["mu_x"][0]))
        c, s = np.cos(psi_w), np.sin(psi_w)
        rot = np.array([[c, s], [-s, c]])                        # own (1c, 1s) -> wind (1c, 1s)
        l1c, l1s = rot @ out["inflow_harmonics"][0]
        c1c, c1s = rot @ out["first_moments"][0]
        rates = pp.derivatives(0.0, np.array([out["lam0"][0], l1s, l1c]),
                               np.array([out["ct"][0], c1s, c1c, out["mu"][0], out["mu_z"][0]]))
        return float(rates[0]), rot.T @ np.array([rates[2], rates[1]])

    # ------------------------------------------------------------------ stabiliser bar
    def _setup_bar(self, option: str, n: int) -> None:
        """The main rotor's bar states ``<rotor>.bar_1c``, ``bar_1s`` and rates at index n (module docstring)."""
        if option not in ("auto", "dynamic", "off"):
            raise InputError(f"stabiliser_bar must be 'auto', 'dynamic' or 'off', got {option!r}")
        bars = [(i, mr) for i, mr in enumerate(self._rotors) if mr.rotor.stabiliser_bar is not None]
        self._bar = self._i_bar = None
        if option == "off" or (option == "auto" and not bars):
            self.stabiliser_bar = "off"
            return
        if not bars:
            raise InputError(f"stabiliser_bar='dynamic': no rotor of vehicle {self.vehicle.name} has a "
                             "[rotor.stabiliser_bar] table")
        kind = self.vehicle.configuration
        if kind not in ("tail-rotor", "single") or bars[0][0] != 0 or len(bars) > 1:
            raise InputError(f"vehicle {self.vehicle.name}: a stabiliser bar is modelled on the main rotor of a "
                             f"single-rotor helicopter only (configuration {kind!r}, bar on rotor "
                             f"{bars[0][1].rotor.name!r})")
        if self.vehicle.controls == "pilot":
            raise InputError(f"vehicle {self.vehicle.name}: the stabiliser bar mixes the swashplate cyclic; use the "
                             "rotor controls (controls='rotor') with it")
        self.stabiliser_bar = "dynamic"
        self._bar_index, mr = bars[0]
        self._bar = mr.rotor.stabiliser_bar
        name = mr.rotor.name
        names = (f"{name}.bar_1c", f"{name}.bar_1s")
        self.state_names = self.state_names + names + tuple(f"{nm}_dot" for nm in names)
        self.state_units = self.state_units + ("rad", "rad", "rad/s", "rad/s")
        self._i_bar = slice(n, n + 4)

    def _blade_controls(self, x, u) -> np.ndarray:
        """The rotor controls reaching the blades: u, with the bar's mixing on the main-rotor cyclic."""
        nc = len(self.vehicle.control_names)
        c = np.array(u[:nc], float)
        if self._bar is not None:
            c[1:3] = self._bar.blade_cyclic(u[1:3], x[self._i_bar][:2])
        return c

    def _bar_hub(self, x, u):
        """(wind, hub rate) of the bar's rotor, hub frame: the air at the hub and the body rates resolved there."""
        nc = len(self.vehicle.control_names)
        mast, angle = self.vehicle.masts[0], float(u[nc])
        t = mast.frame(angle)
        v_air, rates = self._kinematics(x)
        arm = mast.hub_position(0, angle) - self.vehicle.cg_at(angle)
        return (v_air - np.cross(rates, arm)) @ t, rates @ t

    def _bar_derivatives(self, x, u, ld, body) -> list:
        """[d(bar)/dt, d(bar rate)/dt] of the paddle flap equation, or [] without a bar."""
        if self._bar is None:
            return []
        mr = self._rotors[self._bar_index]
        r = mr.rotor
        wind, w_hub = self._bar_hub(x, u)
        acc = body[3:6] @ self.vehicle.masts[0].frame(float(u[len(self.vehicle.control_names)])) \
            if self.hub_accelerations else np.zeros(3)
        omega = float(self.rotor_speeds(u)[self._bar_index])
        induced = float(ld["rotors"][self._bar_index]["lam0"][0]) * (omega * r.radius)
        xb = x[self._i_bar]
        acc_bar = self._bar.accelerations(omega, self.vehicle.density, wind, induced, u[1:3], xb[:2], xb[2:],
                                          w_hub[:2], acc[:2], r.direction)
        return [xb[2:], acc_bar]

    def _bar_equilibrium(self, x0, u0, rotor):
        """(x0, u0) with the bar: the trim's blade cyclic split into swashplate cyclic and the steady bar tilt."""
        mr = self._rotors[self._bar_index]
        r = mr.rotor
        wind, _ = self._bar_hub(x0, u0)
        k = self.vehicle.rotor_state_names.index(f"{r.name}.lambda_0")
        omega = float(self.rotor_speeds(u0)[self._bar_index])
        theta, bar = self._bar.swashplate_for(u0[1:3], omega, self.vehicle.density, wind,
                                              float(rotor[k]) * (omega * r.radius), r.direction)
        u0 = u0.copy()
        u0[1:3] = theta
        return np.concatenate([x0, bar, np.zeros(2)]), u0

    def outputs(self, t, x, u) -> np.ndarray:
        """The states, then airspeed [m/s], angle of attack and sideslip of the body [rad]."""
        x = np.asarray(x, float)
        v_air, _ = self._kinematics(x)
        ub, vb, wb = -v_air                                  # aircraft velocity relative to the air
        speed = float(np.sqrt(ub * ub + vb * vb + wb * wb))
        alpha = float(np.arctan2(wb, ub)) if speed > 0 else 0.0
        beta = float(np.arcsin(np.clip(vb / speed, -1.0, 1.0))) if speed > 0 else 0.0
        return np.concatenate([x, [speed, alpha, beta]])
