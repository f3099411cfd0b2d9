"""Eigen-analysis of linear aeroelastic systems over a parameter sweep.

Generic and vectorised: every function takes stacked first-order state matrices
``A`` of shape ``(n_p, m, m)`` (one per airspeed or per feedback gain), or a
sequence of :class:`tiltrotor.dynamics.LinearModel` (their A and typed coordinates), for the
system ``x_dot = A x`` with the state ``x = (q, q_dot, [aerodynamic states])``,
``q`` the ``n`` generalised coordinates. The eigenvalues ``lambda = sigma + i omega``
give, for each mode, the frequency ``omega = |Im lambda|`` [rad/s], the real part
``sigma`` [1/s] and the damping ratio ``zeta = -sigma / |lambda|`` [-]
(Meirovitch, *Elements of Vibration Analysis*, sec. 4.4).

Modes are followed across the sweep by eigenvector correlation: between two
consecutive points the cost of pairing root i with root j is
``(1 - MAC_ij) + |lambda_i - lambda_j| / (|lambda_i| + |lambda_j| + s)``, with the
modal assurance criterion ``MAC_ij = |phi_i^H phi_j|^2 / (|phi_i|^2 |phi_j|^2)``
of the displacement parts (Allemang & Brown, 1982) and ``s`` a scale of the
eigenvalues; the pairing of least total cost is the linear assignment
(Hungarian algorithm, :func:`scipy.optimize.linear_sum_assignment`). The
eigenvalue term separates the members of a conjugate pair, whose lightly damped
eigenvectors are nearly parallel. Of each conjugate pair one branch (the one
with ``Im lambda >= 0``) is reported; real roots are all reported.

Labels come from the dominant coordinate of the eigenvector (largest
``|phi_i|``, optionally weighted); the coordinates are typed
(:class:`tiltrotor.dynamics.Coordinate`: kind, multiblade harmonic, cos/sin
partner, group label), and plain names are typed once by
:func:`tiltrotor.dynamics.coordinates_from_names`. For a cyclic blade
coordinate (the multiblade components ``q_c cos psi + q_s sin psi``) the
whirl direction follows from the phase of the sine relative to the cosine
component: for ``omega > 0``, ``Im(phi_s conj(phi_c)) < 0`` means the sine part
lags by a quarter period, the pattern ``cos(psi - omega t)`` travels with the
rotor (azimuth psi increasing in the direction of rotation): forward
(progressive) whirl; otherwise backward (regressive) whirl (Johnson,
*Rotorcraft Aeromechanics*, 2013, sec. 16.3, multiblade coordinates).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

from tiltrotor.dynamics import Coordinate, LinearModel, coordinates_from_names, simulate
from tiltrotor.errors import InputError

#: a root is real when |Im lambda| <= REAL_TOL * (1 + |lambda|)
REAL_TOL = 1e-7
#: a root is unstable when Re lambda > UNSTABLE_TOL * (1 + |lambda|) (round-off of undamped roots)
UNSTABLE_TOL = 1e-9


# ----------------------------------------------------------------------------- eigen-solve


def _assignment(cost):
    """scipy.optimize.linear_sum_assignment, imported on first use (scipy.optimize is slow to import)."""
    from scipy.optimize import linear_sum_assignment

    return linear_sum_assignment(cost)


def eigen_stack(A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues and right eigenvectors of stacked square matrices.

    Parameters
    ----------
    A : ndarray, shape (n_p, m, m) or (m, m)
        State matrices [1/s].

    Returns
    -------
    eigenvalues : ndarray, complex, shape (n_p, m)
    eigenvectors : ndarray, complex, shape (n_p, m, m)
        Column ``k`` of ``eigenvectors[p]`` belongs to ``eigenvalues[p, k]``.
    """
    A = _state_matrices(A)
    if A.ndim == 2:
        A = A[None]
    if A.ndim != 3 or A.shape[1] != A.shape[2]:
        raise InputError(f"state matrices must have shape (n, m, m), got {A.shape}")
    if not np.all(np.isfinite(A)):
        raise InputError("state matrix has non-finite entries")
    w, v = np.linalg.eig(A)
    return w.astype(complex, copy=False), v.astype(complex, copy=False)   # eig's own arrays: no copy


def _state_matrices(A) -> np.ndarray:
    """An array of state matrices, or the stacked A of a LinearModel or a sequence of them."""
    if isinstance(A, LinearModel):
        return A.A
    if isinstance(A, (list, tuple)) and A and all(isinstance(m, LinearModel) for m in A):
        return np.stack([m.A for m in A])
    return np.asarray(A, dtype=float)


def _coordinates(names) -> tuple:
    """Typed coordinates from Coordinates, LinearModels or plain names (empty for None)."""
    if names is None:
        return ()
    if isinstance(names, LinearModel):
        return names.coordinates
    names = list(names)
    if names and all(isinstance(c, Coordinate) for c in names):
        return tuple(names)
    return coordinates_from_names(names)


def modal_properties(eigenvalues: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frequency [rad/s], damping ratio [-] and real part [1/s] of eigenvalues.

    ``omega = |Im lambda|``, ``zeta = -Re lambda / |lambda|`` (``zeta = 0`` for a zero root).
    """
    lam = np.asarray(eigenvalues, dtype=complex)
    mag = np.abs(lam)
    zeta = np.divide(-lam.real, mag, out=np.zeros_like(mag), where=mag > 0)
    return np.abs(lam.imag), zeta, lam.real


# ----------------------------------------------------------------------------- tracking


def _normalise(vectors: np.ndarray) -> np.ndarray:
    norm = np.linalg.norm(vectors, axis=-2, keepdims=True)
    return vectors / np.where(norm > 0, norm, 1.0)


def correlation_costs(eigenvalues: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """Pairing costs between consecutive sweep points, ``(n_p - 1, m, m)``.

    ``cost[p, i, j]`` pairs root ``i`` of point ``p`` with root ``j`` of point
    ``p + 1`` (see the module docstring). ``vectors`` holds the parts of the
    eigenvectors to correlate (usually the displacements), shape ``(n_p, d, m)``.
    """
    u = _normalise(vectors)
    mac = np.abs(np.einsum("pdi,pdj->pij", u[:-1].conj(), u[1:])) ** 2
    lam = eigenvalues
    scale = np.median(np.abs(lam)) + 1e-12
    dist = np.abs(lam[:-1, :, None] - lam[1:, None, :])
    denom = np.abs(lam[:-1, :, None]) + np.abs(lam[1:, None, :]) + 0.05 * scale
    return (1.0 - mac) + dist / denom


def track_order(eigenvalues: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """Column order at each point that follows each root along the sweep.

    Returns ``order`` of shape ``(n_p, m)``: branch ``b`` at point ``p`` is root
    ``order[p, b]`` of that point. The first point is sorted by frequency.
    """
    n_p, m = eigenvalues.shape
    order = np.empty((n_p, m), dtype=int)
    lam0 = eigenvalues[0]
    order[0] = np.lexsort((-lam0.imag, np.abs(lam0.imag)))
    if n_p == 1:
        return order
    cost = correlation_costs(eigenvalues, vectors)
    for p in range(n_p - 1):
        rows, cols = _assignment(cost[p])
        nxt = np.empty(m, dtype=int)
        nxt[rows] = cols
        order[p + 1] = nxt[order[p]]
    return order


def _upper_branches(lam: np.ndarray) -> np.ndarray:
    """Branches to report: one of each conjugate pair (Im >= 0) and every real root branch."""
    tol = REAL_TOL * (1.0 + np.abs(lam))
    real = np.abs(lam.imag) <= tol
    upper = lam.imag > tol
    lower = lam.imag < -tol
    n_up, n_low = upper.sum(axis=0), lower.sum(axis=0)
    first_up = lam[0].imag >= 0
    return real.all(axis=0) | (n_up > n_low) | ((n_up == n_low) & first_up)


# ----------------------------------------------------------------------------- labels


def whirl_direction(phi_cos: complex, phi_sin: complex, omega: float) -> str:
    """'forward' or 'backward' whirl of a cyclic mode from its cos/sin components.

    With ``q_c = Re(phi_c e^{i omega t})`` and ``q_s = Re(phi_s e^{i omega t})``,
    the blade deflection ``q_c cos psi + q_s sin psi`` travels with the rotation
    when ``Im(phi_s conj(phi_c)) * omega < 0`` (module docstring).
    """
    return "forward" if (np.imag(phi_sin * np.conj(phi_cos)) * omega) < 0 else "backward"


def label_mode(vector: np.ndarray, eigenvalue: complex, names, weights: np.ndarray | None = None) -> str:
    """A readable label for one mode from its dominant coordinate.

    Parameters
    ----------
    vector : ndarray, complex, shape (m,)
        State eigenvector; its first ``len(names)`` entries are the displacements.
    eigenvalue : complex
        Its eigenvalue [1/s].
    names : sequence of Coordinate or of str, or None
        The coordinates (plain names, e.g. "wing beam 1", are typed by
        :func:`tiltrotor.dynamics.coordinates_from_names`). None gives "mode".
    weights : ndarray, optional
        Positive weights multiplying ``|phi_i|`` when choosing the dominant coordinate.
    """
    coords = _coordinates(names)
    if not coords:
        return "mode"
    n = len(coords)
    phi = np.asarray(vector)[:n]
    amp = np.abs(phi) * (1.0 if weights is None else np.asarray(weights))
    if not np.any(amp > 0):
        # an aerodynamic lag state with no displacement
        return "aerodynamic lag"
    k = int(np.argmax(amp))
    c = coords[k]
    full = np.abs(np.asarray(vector))
    is_real = abs(eigenvalue.imag) <= REAL_TOL * (1 + abs(eigenvalue))
    if is_real and full.size > 2 * n and np.argmax(full) >= 2 * n:
        return "aerodynamic lag"
    if is_real:
        return f"{c.name} (real root)"
    if c.cyclic:
        cos_i, sin_i = (k, c.partner) if c.harmonic == "cos" else (c.partner, k)
        return f"{c.group} {whirl_direction(phi[cos_i], phi[sin_i], eigenvalue.imag)} whirl"
    return c.name


def _groups(coords: Sequence[Coordinate]) -> list[tuple[str, list[int]]]:
    """Coordinate groups for labelling: a cos/sin pair is one group (two slots), others alone."""
    out: list[tuple[str, list[int]]] = []
    seen = set()
    for k, c in enumerate(coords):
        if k in seen:
            continue
        if c.cyclic:
            out.append((c.group, sorted([k, c.partner])))
            seen.update([k, c.partner])
        else:
            out.append((c.name, [k]))
            seen.add(k)
    return out


def assign_labels(vectors: np.ndarray, eigenvalues: np.ndarray, names, weights: np.ndarray | None = None) -> list[str]:
    """Labels of all modes at one point, each coordinate naming at most one mode (a cyclic pair two).

    The oscillatory modes are matched to coordinate groups by the assignment that
    maximises the total participation ``max_i |w_i phi_i|`` (each mode normalised
    to 1) — so two modes dominated by the same coordinate do not both take its
    name; real roots and modes left over are labelled by their dominant coordinate.

    Parameters
    ----------
    vectors : ndarray, (m, n_modes)
    eigenvalues : ndarray, (n_modes,)
    names, weights : see :func:`label_mode`
    """
    n_modes = eigenvalues.size
    coords = _coordinates(names)
    if not coords:
        return unique_labels(["mode"] * n_modes)
    n = len(coords)
    labels = [label_mode(vectors[:, b], eigenvalues[b], coords, weights) for b in range(n_modes)]
    amp = np.abs(vectors[:n, :]) * (1.0 if weights is None else np.asarray(weights)[:, None])
    amp = amp / np.where(amp.max(axis=0, keepdims=True) > 0, amp.max(axis=0, keepdims=True), 1.0)
    osc = [b for b in range(n_modes) if labels[b] != "aerodynamic lag"
           and abs(eigenvalues[b].imag) > REAL_TOL * (1 + abs(eigenvalues[b]))]
    groups = _groups(coords)
    slots = [g for g in groups for _ in range(2 if len(g[1]) == 2 else 1)]
    if osc and slots:
        score = np.array([[amp[g[1], b].max() for g in slots] for b in osc])
        rows, cols = _assignment(-score)
        for r, c in zip(rows, cols):
            b = osc[r]
            base, idx = slots[c]
            if score[r, c] <= 0:
                continue
            if len(idx) == 2:
                ci, si = (idx[0], idx[1]) if coords[idx[0]].harmonic == "cos" else (idx[1], idx[0])
                direction = whirl_direction(vectors[ci, b], vectors[si, b], eigenvalues[b].imag)
                labels[b] = f"{base} {direction} whirl"
            else:
                labels[b] = base
    return unique_labels(labels)


def unique_labels(labels: list[str]) -> list[str]:
    """Labels made unique: a label used k > 1 times becomes "label #1" .. "label #k"."""
    seen: dict[str, int] = {}
    out = []
    for lab in labels:
        if labels.count(lab) > 1:
            seen[lab] = seen.get(lab, 0) + 1
            out.append(f"{lab} #{seen[lab]}")
        else:
            out.append(lab)
    return out


def participation(vector: np.ndarray, n: int) -> np.ndarray:
    """Displacement participation ``|phi_i| / max |phi|`` of one eigenvector (seed Fig. 17)."""
    amp = np.abs(np.asarray(vector)[:n])
    top = amp.max() if amp.size else 0.0
    return amp / top if top > 0 else amp


def normalise_mode(vector: np.ndarray, n: int) -> np.ndarray:
    """Scale an eigenvector so that its largest displacement entry is 1 (real)."""
    v = np.asarray(vector, dtype=complex)
    k = int(np.argmax(np.abs(v[:n])))
    return v / v[k] if abs(v[k]) > 0 else v


# ----------------------------------------------------------------------------- results


@dataclass(frozen=True)
class ModeSweep:
    """Tracked eigen-solutions over a sweep of one parameter.

    Attributes
    ----------
    parameter : ndarray, shape (n_p,)
        Swept values (airspeed [m/s] or a feedback gain).
    parameter_name : str
        Name with unit, e.g. "speed_m_s".
    eigenvalues : ndarray, complex, shape (n_p, n_modes)
        Column ``b`` is one tracked branch [1/s].
    eigenvectors : ndarray, complex, shape (n_p, m, n_modes)
        State eigenvectors, normalised to a largest displacement entry of 1.
    labels : list of str
        One label per branch (from the point where the branch is most clearly a
        mode of the coordinates, the first point).
    coordinate_names : list of str
        Names of the generalised coordinates ``q``.
    all_eigenvalues : ndarray or None
        Every tracked root (both members of each pair).
    coordinates : tuple of Coordinate
        The typed coordinates (labels, partners).
    """

    parameter: np.ndarray
    parameter_name: str
    eigenvalues: np.ndarray
    eigenvectors: np.ndarray
    labels: list
    coordinate_names: list = field(default_factory=list)
    all_eigenvalues: np.ndarray | None = None
    coordinates: tuple = ()

    def __post_init__(self):
        if not self.coordinates and self.coordinate_names:
            object.__setattr__(self, "coordinates", _coordinates(self.coordinate_names))

    @property
    def frequency_rad_s(self) -> np.ndarray:
        return np.abs(self.eigenvalues.imag)

    @property
    def damping_ratio(self) -> np.ndarray:
        return modal_properties(self.eigenvalues)[1]

    @property
    def real(self) -> np.ndarray:
        return self.eigenvalues.real

    def participation(self, index: int) -> np.ndarray:
        """Participation ``(n, n_modes)`` of each coordinate at sweep point ``index``."""
        n = len(self.coordinate_names)
        amp = np.abs(self.eigenvectors[index, :n, :])
        top = amp.max(axis=0, keepdims=True)
        return amp / np.where(top > 0, top, 1.0)

    def points(self) -> list[dict]:
        freq, zeta, real = modal_properties(self.eigenvalues)
        out = []
        for p, value in enumerate(self.parameter):
            modes = [{"label": self.labels[b], "frequency_rad_s": float(freq[p, b]),
                      "damping_ratio": float(zeta[p, b]), "real": float(real[p, b]),
                      "imag": float(self.eigenvalues[p, b].imag)}
                     for b in range(self.eigenvalues.shape[1])]
            out.append({self.parameter_name: float(value), "modes": modes})
        return out

    def to_dict(self) -> dict:
        return {"parameter": self.parameter_name, "coordinate_names": list(self.coordinate_names),
                "labels": list(self.labels), "sweep": self.points()}


def eigen_sweep(A, parameter: np.ndarray, coordinate_names=None,
                parameter_name: str = "speed_m_s", n_dof: int | None = None, track: bool = True,
                all_roots: bool = False, weights: np.ndarray | None = None) -> ModeSweep:
    """Eigen-analysis of stacked state matrices with mode tracking and labels.

    Parameters
    ----------
    A : ndarray, shape (n_p, m, m), or sequence of LinearModel
        State matrices [1/s], one per value of ``parameter``.
    parameter : array_like, shape (n_p,)
        The swept quantity (airspeed [m/s], gain, ...).
    coordinate_names : sequence of Coordinate or str, optional
        The ``n`` generalised coordinates (the first ``n`` states); default the
        typed coordinates of the LinearModels.
    parameter_name : str
        Key of the parameter in :meth:`ModeSweep.points`.
    n_dof : int, optional
        Number of displacement states used for correlation; default
        ``len(coordinate_names)`` or ``m``.
    track : bool
        Follow roots by eigenvector correlation (else sort by frequency at each point).
    all_roots : bool
        Keep both members of every conjugate pair.
    weights : ndarray (n,), optional
        Scales of the coordinates for labelling (e.g. ``sqrt(diag M)``, so that
        the dominant coordinate is the one with the largest kinetic energy).

    Returns
    -------
    ModeSweep
    """
    parameter = np.atleast_1d(np.asarray(parameter, dtype=float))
    lam, vec = eigen_stack(A)
    if lam.shape[0] != parameter.size:
        raise InputError(f"{lam.shape[0]} state matrices for {parameter.size} parameter values")
    if coordinate_names is None and isinstance(A, (list, tuple)) and A and isinstance(A[0], LinearModel):
        coordinate_names = A[0].coordinates
    coords = _coordinates(coordinate_names)
    names = [c.name for c in coords]
    n = n_dof or (len(names) if names else lam.shape[1])
    if track:
        order = track_order(lam, vec[:, :n, :])
    else:
        order = np.lexsort((-lam.imag, np.abs(lam.imag)), axis=-1)
    lam = np.take_along_axis(lam, order, axis=1)
    vec = np.take_along_axis(vec, order[:, None, :], axis=2)
    tracked = lam
    keep = np.ones(lam.shape[1], bool) if all_roots else _upper_branches(lam)
    lam, vec = lam[:, keep], vec[:, :, keep]
    # conjugate a branch wherever it dips below the real axis (a reported branch is Im >= 0)
    flip = lam.imag < 0
    lam = np.where(flip, lam.conj(), lam)
    vec = np.where(flip[:, None, :], vec.conj(), vec)
    vec = _normalise_all(vec, n)
    labels = assign_labels(vec[0], lam[0], coords, weights)
    return ModeSweep(parameter, parameter_name, lam, vec, labels, names, tracked, coords)


def _normalise_all(vec: np.ndarray, n: int) -> np.ndarray:
    k = np.argmax(np.abs(vec[:, :n, :]), axis=1)  # (n_p, n_modes)
    pivot = np.take_along_axis(vec, k[:, None, :], axis=1)
    return vec / np.where(np.abs(pivot) > 0, pivot, 1.0)


# ----------------------------------------------------------------------------- flutter


@dataclass(frozen=True)
class Crossing:
    """One zero crossing of a root's real part, linearly interpolated."""

    parameter: float
    frequency_rad_s: float
    mode: str
    branch: int


def zero_crossings(sweep: ModeSweep, kind: str = "oscillatory", lam: np.ndarray | None = None) -> list[Crossing]:
    """Every crossing of ``Re lambda`` from < 0 to >= 0 along each branch.

    ``kind='oscillatory'`` (flutter) keeps crossings where the root is complex
    on both sides; ``'real'`` (divergence) where it is real on both sides. The
    crossing parameter and frequency are interpolated linearly in ``Re lambda``.
    ``lam`` (default the reported branches) may be the full tracked set.
    """
    labelled = lam is None
    lam = sweep.eigenvalues if lam is None else lam
    x = sweep.parameter
    tol = REAL_TOL * (1.0 + np.abs(lam))
    is_real = np.abs(lam.imag) <= tol
    re = lam.real
    grow = UNSTABLE_TOL * (1.0 + np.abs(lam))
    neg = re[:-1] <= grow[:-1]
    pos = re[1:] > grow[1:]
    both_real = is_real[:-1] & is_real[1:]
    both_cplx = ~is_real[:-1] & ~is_real[1:]
    mask = neg & pos & (both_cplx if kind == "oscillatory" else both_real)
    out = []
    for p, b in zip(*np.nonzero(mask)):
        t = -re[p, b] / (re[p + 1, b] - re[p, b])
        xc = x[p] + t * (x[p + 1] - x[p])
        wc = abs(lam[p, b].imag) + t * (abs(lam[p + 1, b].imag) - abs(lam[p, b].imag))
        out.append(Crossing(float(xc), float(wc), sweep.labels[b] if labelled else "real root", int(b)))
    return sorted(out, key=lambda c: c.parameter)


@dataclass(frozen=True)
class FlutterResult:
    """Flutter and divergence boundaries of a sweep over airspeed.

    Attributes
    ----------
    model : str
    sweep : ModeSweep
    flutter_speed_m_s : float or None
        Lowest airspeed where an oscillatory mode's damping crosses zero
        (None when stable over the sweep); equal to the first speed when a mode
        is already unstable there (``unstable_at_start``).
    flutter_frequency_rad_s, critical_mode : float or None, str or None
    divergence_speed_m_s : float or None
        Lowest airspeed where a real root crosses zero.
    unstable_at_start : list of str
        Modes already unstable at the first speed.
    failed : list of dict
        Sweep points that could not be analysed (speed and reason).
    """

    model: str
    sweep: ModeSweep
    flutter_speed_m_s: float | None
    flutter_frequency_rad_s: float | None
    critical_mode: str | None
    divergence_speed_m_s: float | None
    unstable_at_start: list = field(default_factory=list)
    failed: list = field(default_factory=list)
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"model": self.model, "flutter_speed_m_s": self.flutter_speed_m_s,
                "flutter_frequency_rad_s": self.flutter_frequency_rad_s,
                "critical_mode": self.critical_mode, "divergence_speed_m_s": self.divergence_speed_m_s,
                "unstable_at_start": list(self.unstable_at_start), "failed": list(self.failed),
                "coordinate_names": list(self.sweep.coordinate_names), **self.extra,
                "sweep": self.sweep.points()}


def flutter_boundaries(sweep: ModeSweep, model: str = "", failed: list | None = None,
                       extra: dict | None = None) -> FlutterResult:
    """Flutter and divergence speeds of an airspeed sweep (see :class:`FlutterResult`)."""
    lam = sweep.eigenvalues
    tol = REAL_TOL * (1.0 + np.abs(lam[0]))
    grow = UNSTABLE_TOL * (1.0 + np.abs(lam[0]))
    start = [sweep.labels[b] for b in range(lam.shape[1]) if lam[0, b].real > grow[b] and abs(lam[0, b].imag) > tol[b]]
    flutter = zero_crossings(sweep, "oscillatory")
    divergence = zero_crossings(sweep, "real", sweep.all_eigenvalues)
    fs = fw = mode = None
    if start:
        b = int(np.argmax(np.where(np.abs(lam[0].imag) > tol, lam[0].real, -np.inf)))
        fs, fw, mode = float(sweep.parameter[0]), float(abs(lam[0, b].imag)), sweep.labels[b]
    elif flutter:
        fs, fw, mode = flutter[0].parameter, flutter[0].frequency_rad_s, flutter[0].mode
    ds = divergence[0].parameter if divergence else None
    extra = dict(extra or {})
    if fs is not None and mode is not None:
        # the branch label comes from the first speed; say also what dominates at the flutter speed
        p = int(np.argmin(np.abs(sweep.parameter - fs)))
        b = sweep.labels.index(mode)
        at = assign_labels(sweep.eigenvectors[p], sweep.eigenvalues[p], sweep.coordinates)
        extra["critical_mode_at_flutter"] = at[b] if sweep.coordinate_names else mode
    return FlutterResult(model, sweep, fs, fw, mode, ds, start, failed or [], extra)


def stability_sweep(state_matrix: Callable[[np.ndarray], np.ndarray], speeds: np.ndarray,
                    coordinate_names=None, model: str = "",
                    n_dof: int | None = None, weights: np.ndarray | None = None) -> FlutterResult:
    """Airspeed sweep of ``state_matrix(speeds)``: tracked modes and boundaries.

    ``state_matrix`` returns the (n_V, m, m) state matrices or a list of n_V
    :class:`~tiltrotor.dynamics.LinearModel` (whose typed coordinates are used
    when ``coordinate_names`` is None). Speeds whose matrix has non-finite
    entries are recorded in ``failed`` and dropped; the others are analysed.
    """
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    if speeds.size == 0:
        raise InputError("no airspeeds to analyse")
    systems = state_matrix(speeds)
    if coordinate_names is None and isinstance(systems, (list, tuple)) and systems \
            and isinstance(systems[0], LinearModel):
        coordinate_names = systems[0].coordinates
    A = _state_matrices(systems)
    ok = np.all(np.isfinite(A), axis=(1, 2))
    failed = [{"speed_m_s": float(v), "reason": "non-finite state matrix"} for v in speeds[~ok]]
    if not ok.any():
        raise InputError("the state matrix is not finite at any airspeed of the sweep")
    sweep = eigen_sweep(A[ok], speeds[ok], coordinate_names, "speed_m_s", n_dof, weights=weights)
    return flutter_boundaries(sweep, model, failed)


# ----------------------------------------------------------------------------- gain sweeps


@dataclass(frozen=True)
class GainSweep:
    """Root locus versus one feedback gain at one airspeed."""

    gain_name: str
    speed_m_s: float
    sweep: ModeSweep

    def stabilising_gains(self) -> np.ndarray:
        """Gain values at which every reported root has ``Re lambda < 0``."""
        return self.sweep.parameter[np.all(self.sweep.real < 0, axis=1)]

    def to_dict(self) -> dict:
        stab = self.stabilising_gains()
        return {"gain": self.gain_name, "speed_m_s": self.speed_m_s,
                "stable_gain_range": [float(stab.min()), float(stab.max())] if stab.size else None,
                "coordinate_names": list(self.sweep.coordinate_names),
                "sweep": [{"gain": p["gain"], "modes": p["modes"]} for p in self.sweep.points()]}


def gain_sweep(state_matrix_of_gain: Callable[[float], np.ndarray], values: np.ndarray, gain_name: str,
               speed_m_s: float, coordinate_names=None,
               n_dof: int | None = None, weights: np.ndarray | None = None) -> GainSweep:
    """Root locus: eigen-analysis of ``state_matrix_of_gain(g)`` for each gain ``g``.

    Parameters
    ----------
    state_matrix_of_gain : callable
        ``g -> A`` (m, m) [1/s], the closed-loop state matrix with gain ``g``
        (or its :class:`~tiltrotor.dynamics.LinearModel`).
    values : array_like
        Gain values (units of the gain, e.g. rad per m/s).
    """
    values = np.atleast_1d(np.asarray(values, dtype=float))
    systems = [state_matrix_of_gain(g) for g in values]
    if coordinate_names is None and systems and isinstance(systems[0], LinearModel):
        coordinate_names = systems[0].coordinates
    A = np.stack([_state_matrices(m) for m in systems])
    return GainSweep(gain_name, float(speed_m_s),
                     eigen_sweep(A, values, coordinate_names, "gain", n_dof, weights=weights))


# ----------------------------------------------------------------------------- time response


def linear_response(A: np.ndarray, x0: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Free response ``x(t) = expm(A t) x0`` of ``x_dot = A x`` on a uniform time grid.

    Parameters
    ----------
    A : ndarray, (m, m) [1/s]
    x0 : ndarray, (m,)
        Initial state.
    times : ndarray, (n_t,) [s]
        Uniform, starting at 0.

    Returns
    -------
    ndarray, (n_t, m)
        The state at each time; the step matrix ``expm(A dt)`` is applied repeatedly
        (exact for the linear system up to round-off).
    """
    times = np.asarray(times, dtype=float)
    if times.size < 2 or times[0] != 0 or not np.allclose(np.diff(times), times[1] - times[0]):
        raise InputError("times must be a uniform grid starting at 0")
    A = np.asarray(A, float)
    m = A.shape[0]
    free = LinearModel(A, np.zeros((m, 0)), np.zeros((0, m)), np.zeros((0, 0)), tuple(f"x{k}" for k in range(m)),
                       (), ())
    return simulate(free, np.asarray(x0, float), times, method="expm").states


# ----------------------------------------------------------------------------- whirl-flutter model level
#
# These take any object with the interface of
# :class:`tiltrotor.aeroelastic.proprotor_wing.WhirlFlutterModel`:
# ``linear_models(speeds, gains)`` / ``linear_model(speed, gains)`` (LinearModels with typed
# coordinates and the wingtip outputs) and ``second_order(speeds)`` (labelling weights).


def model_flutter_sweep(model, speeds, gains: dict | None = None, name: str = "") -> FlutterResult:
    """Closed-loop stability of a whirl-flutter model over airspeed.

    Parameters
    ----------
    model : WhirlFlutterModel-like
    speeds : array_like, (n_V,)
        Airspeeds V [m/s], > 0.
    gains : dict or None
        Feedback gains by name (rad per m/s, m/s^2, rad/s, rad/s^2).
    name : str
        Model name for the result.
    """
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    n = len(model.coordinates)
    res = stability_sweep(lambda v: model.linear_models(v, gains), speeds, None, name, n_dof=n,
                          weights=_kinetic_weights(model, speeds[:1]))
    extra = {**res.extra, "gains": {k: float(v) for k, v in (gains or {}).items() if v}}
    return FlutterResult(res.model, res.sweep, res.flutter_speed_m_s, res.flutter_frequency_rad_s,
                         res.critical_mode, res.divergence_speed_m_s, res.unstable_at_start, res.failed, extra)


def model_gain_sweep(model, speed: float, gain_name: str, values, gains: dict | None = None) -> GainSweep:
    """Root locus of a whirl-flutter model versus one feedback gain at airspeed ``speed`` [m/s].

    The other gains keep their values in ``gains``; one closed-loop
    :class:`~tiltrotor.dynamics.LinearModel` per gain value.
    """
    base = dict(gains or {})
    return gain_sweep(lambda g: model.linear_model(float(speed), {**base, gain_name: float(g)}), values, gain_name,
                      speed, None, n_dof=len(model.coordinates),
                      weights=_kinetic_weights(model, np.array([float(speed)])))


def _kinetic_weights(model, speed) -> np.ndarray | None:
    """``sqrt(diag M)`` of the model at one speed: labels by kinetic energy, not by raw amplitude."""
    try:
        M = np.asarray(model.second_order(speed)[0])[0]
    except Exception:  # a model without second_order: label by amplitude
        return None
    d = np.abs(np.diag(M))
    return np.sqrt(d) if np.all(np.isfinite(d)) and np.any(d > 0) else None


def model_time_response(model, speed: float, gains: dict | None, initial: dict, duration: float, step: float):
    """Linear response ``x(t) = expm(A t) x0`` of the closed-loop model (TM 88315 Figs. 19-24).

    Parameters
    ----------
    initial : dict
        Initial displacement of named coordinates, e.g. {"wing chord 1": 0.01} (SI
        units of the coordinate); velocities and aerodynamic states start at 0.
    duration, step : float
        [s]; ``step`` > 0, at most 100000 steps.

    Returns
    -------
    tiltrotor.dynamics.TimeResponse
        Outputs: wingtip beam u, chord w [m], torsion p [rad], their rates and
        accelerations; inputs: the external cyclic (zero); metadata ``speed_m_s``,
        ``initial``, ``coordinate_names``.
    """
    if duration <= 0 or step <= 0 or duration / step > 100000:
        raise InputError("time response: the duration and the output step must be > 0 s with at most 100000 steps")
    lm = model.linear_model(float(speed), gains)
    names = [c.name for c in lm.coordinates]
    x0 = np.zeros(lm.n_states)
    for key, value in initial.items():
        if key not in names:
            raise InputError(f"initial disturbance: unknown coordinate '{key}' (coordinates: {', '.join(names)})")
        x0[names.index(key)] = float(value)
    t = np.arange(int(round(duration / step)) + 1) * step
    return simulate(lm, x0, t, method="expm",
                    metadata={"speed_m_s": float(speed), "initial": dict(initial), "coordinate_names": names})
