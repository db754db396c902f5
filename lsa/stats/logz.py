"""Eq. 4's normaliser log Z(s, θ), compiled: the one copy the engine (``lsa.sim.engine``) and the fit
(``lsa.stats.fit``) read. It sits in ``stats`` because the fit may not import ``sim`` (the layers).

The specification is ``lsa.core.model.UserModel.log_normaliser``. Two sums of it live here, for two needs:

* ``log_z_kernel``, the engine's: one state and goal per call, Eq. 5 over the action set stored one axis per
  row, an exponential written as arithmetic (``exp_kernel``) and four fixed-order sums, so that the compiler
  vectorises it and every vector width gives the same bits; beyond ``d_exact`` it reads a table.
* ``log_z_moments``, the fit's: the same log-sum-exp over progress computed once, with its first two
  derivatives in β_r, every exp and log the C library's and every sum in loop order (``lsa.stats.fit`` says
  why: the fit's figures are byte-identical across CPUs).

The tables. log Z is a sum over the 289 user actions per goal, most of a step's cost. The 2D action grid is
symmetric under rotation by its direction step, so beyond two full-speed steps from a goal log Z depends on
the distance alone, up to terms below 1e-15 (the angular Fourier terms of an analytic function at order 72).
``LogZTable`` tabulates it over 1/d and interpolates (Catmull-Rom); closer than that it is computed exactly.
Each table measures its own error against the exact sum when built and refuses to serve above
``TABLE_TOLERANCE``. ``LogZTable3D`` does the same over distance and direction in 3D, to a looser bound.
``make_normaliser(model, "exact")`` skips the tables altogether.
"""

from __future__ import annotations

import functools
import math
from collections import namedtuple

import numba as nb
import numpy as np

from lsa.core.model import UserModel

TABLE_SIZE = 4096  # points over 1/d; at the 2D preset the measured error is 5.5e-14 nats
TABLE_TOLERANCE = 1e-9  # nats: largest log Z error a table may have (|Δ Eq. 7| <= 2x, |Δ log b| <= 2x per step)
TABLE_CHECKS = 2000  # random (d, angle) points each table is checked at when built
FAR = 1e12  # length standing for d = ∞ (w = 1/d = 0) in the table
TINY = float(np.finfo(float).tiny)

TABLE_TOLERANCE_3D = 1e-6  # nats, for LogZTable3D: what a table of a few MB reaches (see its doc)
DIRECTION_STEPS = 96  # polar steps over [0, π] of LogZTable3D (twice as many in azimuth)
DIRECTION_W_POINTS = 32  # points over w = 1/d of LogZTable3D's direction table
MOMENT_CHUNKS = 64  # log_z_moments' runs of frames (a fixed count: the bits never depend on the threads)
NO_DIRECTIONS = np.zeros((4, 4, 4))  # the direction table of a normaliser that has none (angle_step 0)
# A normaliser: its table over w = 1/d (empty = exact everywhere), the table's step in w, and the
# distance below which log Z is summed exactly; in 3D, what the direction adds (LogZTable3D: its
# table over w, polar angle and azimuth, its step in w and in angle; angle_step 0 when there is none).
Normaliser = namedtuple("Normaliser", "beta_r table w_step d_exact directions a_step angle_step")


@nb.njit(cache=True)
def log_z_work(axes):
    """Scratch for ``log_z_kernel`` over the action set ``axes``. Mirrors numpy.empty."""
    return np.empty((3, axes.shape[1]))


def action_axes(actions: np.ndarray) -> np.ndarray:
    """An action set (n, D) as ``log_z_kernel`` reads it: one contiguous row per axis, (D, n)."""
    return np.ascontiguousarray(np.asarray(actions, dtype=float).T)


@nb.njit(cache=True)
def catmull_rom_kernel(table, x):
    """Catmull-Rom through table[i-1..i+2] at fractional index x. Mirrors lsa.stats.logz.LogZTable (its interpolation)."""
    i = min(max(int(x), 1), table.shape[0] - 3)
    return _catmull_rom(table[i - 1], table[i], table[i + 1], table[i + 2], x - i)


@nb.njit(cache=True)
def _catmull_rom(p0, p1, p2, p3, t):
    """One Catmull-Rom segment at t in [0, 1]. Mirrors scipy.interpolate.CubicHermiteSpline (Catmull-Rom tangents)."""
    return p1 + 0.5 * t * (p2 - p0 + t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)))


@nb.njit(cache=True)
def _direction_slice(plane, j, k, ty, tz):
    """Catmull-Rom over the polar angle of Catmull-Rom over the azimuth, in one w-slice.
    Mirrors lsa.stats.logz.LogZTable3D (its direction lookup)."""
    rows = plane[j - 1], plane[j], plane[j + 1], plane[j + 2]
    return _catmull_rom(_catmull_rom(rows[0][k - 1], rows[0][k], rows[0][k + 1], rows[0][k + 2], tz),
                        _catmull_rom(rows[1][k - 1], rows[1][k], rows[1][k + 1], rows[1][k + 2], tz),
                        _catmull_rom(rows[2][k - 1], rows[2][k], rows[2][k + 1], rows[2][k + 2], tz),
                        _catmull_rom(rows[3][k - 1], rows[3][k], rows[3][k + 1], rows[3][k + 2], tz), ty)


@nb.njit(cache=True)
def direction_kernel(directions, a_step, angle_step, w, ux, uy, uz):
    """Tricubic Catmull-Rom in ``LogZTable3D``'s direction table at w = 1/d and the unit vector u:
    polar angle and azimuth of u, each table axis padded by two steps (so no index wraps).
    Mirrors lsa.stats.logz.LogZTable3D (its direction lookup)."""
    x = w / a_step
    i = min(max(int(x), 1), directions.shape[0] - 3)
    y = math.acos(min(max(uz, -1.0), 1.0)) / angle_step + 2.0
    azimuth = math.atan2(uy, ux)
    z = (azimuth + 2.0 * math.pi if azimuth < 0.0 else azimuth) / angle_step + 2.0
    j, k = int(y), int(z)
    ty, tz = y - j, z - k
    return _catmull_rom(_direction_slice(directions[i - 1], j, k, ty, tz), _direction_slice(directions[i], j, k, ty, tz),
                        _direction_slice(directions[i + 1], j, k, ty, tz),
                        _direction_slice(directions[i + 2], j, k, ty, tz), x - i)


# exp by range reduction, y = k ln 2 + r with |r| <= ln 2 / 2 (ln 2 split in two so k ln 2 is exact), and
# Taylor to r^13 (remainder below 2e-16 of the result): arithmetic only, so the compiler vectorises it.
LN2_HI, LN2_LO = 6.93147180369123816490e-01, 1.90821492927058770002e-10
LOG2E = 1.44269504088896338700e+00
EXP_FLOOR = -708.0  # below it 2^k is no longer a normal double; such terms are under e^-708 of the largest
_C = tuple(1.0 / math.factorial(i) for i in range(14))


@nb.njit(cache=True)
def exp_kernel(y, shift, mantissa, bits):
    """exp(y − shift) for y <= shift as mantissa·2^k: ``mantissa`` gets exp(r) and ``bits`` the float64 bits
    of 2^k, so ``mantissa * bits.view(np.float64)`` is the exponential within 2.3e-16 relative
    (``tests/sim/test_kernels.py``) down to EXP_FLOOR (less is taken as EXP_FLOOR). Mirrors ``numpy.exp``;
    vectorised over y."""
    for j in range(y.shape[0]):
        v = max(y[j] - shift, EXP_FLOOR)
        k = math.floor(v * LOG2E + 0.5)
        r = (v - k * LN2_HI) - k * LN2_LO
        p = _C[13]
        for i in range(12, -1, -1):  # Horner; the compiler unrolls it
            p = p * r + _C[i]
        mantissa[j] = p
        bits[j] = (np.int64(k) + 1023) << 52


@nb.njit(cache=True)
def log_z_kernel(s, g, before, axes, speeds, norm_, dt, lambda_e, work):
    """Eq. 4's log Z(s, θ) for one goal at ‖θ − s‖ = ``before``, in D = 2 or 3 dimensions.
    Mirrors lsa.core.model.UserModel.log_normaliser (Eq. 4).
    Read from ``norm_``'s table at and beyond
    its ``d_exact`` (2D, ``LogZTable``), else the log-sum-exp over the action set, whose
    coordinates ``axes`` (D, n) are stored one axis per row so that the passes below vectorise.
    ``work``: scratch of shape (3, n) (``log_z_work``), the caller's, so that threads allocate nothing."""
    beta_r, table, w_step, d_exact, directions, a_step, angle_step = norm_
    if before >= d_exact:
        value = catmull_rom_kernel(table, 1.0 / before / w_step)
        if angle_step > 0.0:  # 3D (LogZTable3D): what the direction of θ − s adds
            value += direction_kernel(directions, a_step, angle_step, 1.0 / before, (g[0] - s[0]) / before,
                                      (g[1] - s[1]) / before, (g[2] - s[2]) / before)
        return value
    n = speeds.shape[0]
    x = work[0]
    rx, ry = g[0] - s[0], g[1] - s[1]
    ax, ay = axes[0], axes[1]
    if s.shape[0] == 3:
        rz, az = g[2] - s[2], axes[2]
        for j in range(n):  # Eq. 5 (progress_kernel, with a·(θ − s) summed in the same order)
            speed = speeds[j]
            gain = 2.0 * dt * (ax[j] * rx + ay[j] * ry + az[j] * rz) - (dt * speed) ** 2
            after = math.sqrt(max(before * before - gain, 0.0))
            x[j] = beta_r * (gain / max(before + after, TINY) - lambda_e * speed)
    else:
        for j in range(n):
            speed = speeds[j]
            gain = 2.0 * dt * (ax[j] * rx + ay[j] * ry) - (dt * speed) ** 2
            after = math.sqrt(max(before * before - gain, 0.0))
            x[j] = beta_r * (gain / max(before + after, TINY) - lambda_e * speed)
    m = x[0]
    for j in range(1, n):
        if x[j] > m:
            m = x[j]
    mantissa, scale = work[1], work[2]  # not x again: an output aliasing the input stops vectorising
    exp_kernel(x, m, mantissa, scale.view(np.int64))
    # four running sums in a fixed order: the same bits on any vector width
    a0 = a1 = a2 = a3 = 0.0
    j = 0
    while j + 4 <= n:
        a0 += mantissa[j] * scale[j]
        a1 += mantissa[j + 1] * scale[j + 1]
        a2 += mantissa[j + 2] * scale[j + 2]
        a3 += mantissa[j + 3] * scale[j + 3]
        j += 4
    for i in range(j, n):
        a0 += mantissa[i] * scale[i]
    return m + math.log((a0 + a1) + (a2 + a3))


@nb.njit(cache=True, parallel=True)
def log_z_moments(progress, speeds, beta_r, lambda_e):
    """log Z(s, θ) of Eq. 4 on progress computed once, with its first two derivatives in β_r: E[r] and Var[r]
    of the reward r under π_H. ``progress`` is (N, G, M); returns (3, N, G).
    Mirrors lsa.core.model.UserModel.log_normaliser (Eq. 4).
    The fit's sum: the C library's exp and log, each (frame, goal) summed over the actions in loop order, so
    the bits depend neither on the CPU's vector width nor on the threads (frames go to the threads whole)."""
    n, g_count, m_count = progress.shape
    out = np.empty((3, n, g_count))
    for c in nb.prange(MOMENT_CHUNKS):
        r = np.empty(m_count)  # scratch once per chunk of frames
        for i in range(c * n // MOMENT_CHUNKS, (c + 1) * n // MOMENT_CHUNKS):
            for g in range(g_count):
                top = -math.inf
                for j in range(m_count):
                    r[j] = progress[i, g, j] - lambda_e * speeds[j]
                    top = max(top, beta_r * r[j])
                acc, first, second = 0.0, 0.0, 0.0
                for j in range(m_count):
                    w = math.exp(beta_r * r[j] - top)
                    acc += w
                    first += w * r[j]
                    second += w * r[j] * r[j]
                mean = first / acc
                out[0, i, g], out[1, i, g], out[2, i, g] = top + math.log(acc), mean, second / acc - mean * mean
    return out


class LogZTable:
    """log Z(s, θ) of Eq. 4 tabulated over d = ‖θ − s‖, for a 2D rotation-symmetric action set.

    Parameters
    ----------
    model : UserModel
        A 2D model whose actions come from ``action_grid`` (symmetric under rotation).
    size : int
        Table points over w = 1/d in [0, 1/d_exact], d_exact = 2 Δt max‖a‖.

    Attributes
    ----------
    max_error : float
        Largest |table − exact| in nats over ``TABLE_CHECKS`` random (d, angle) points,
        measured at construction; a ValueError is raised above ``TABLE_TOLERANCE``.

    Examples
    --------
    >>> import lsa
    >>> from lsa.stats.logz import LogZTable
    >>> m = lsa.UserModel(3.0, 0.01, 1 / 30, lsa.action_grid(50.0, 2))
    >>> LogZTable(m).max_error < 1e-9
    True
    """

    def __init__(self, model: UserModel, size: int = TABLE_SIZE):
        if model.dim != 2:
            raise ValueError(f"LogZTable needs a 2D model (the 3D grid is not rotation-symmetric), got {model.dim}-D")
        if int(size) < 8:
            raise ValueError(f"size must be >= 8, got {size!r}")
        self.model = model
        self.d_exact = 2.0 * model.dt * float(np.max(model.action_speeds))
        # Catmull-Rom reads points i-1..i+2, so the table runs two steps past 1/d_exact.
        self.w_step = 1.0 / self.d_exact / (int(size) - 3)
        w = np.arange(int(size)) * self.w_step
        self.values = self._exact(np.where(w > 0, 1.0 / np.maximum(w, TINY), FAR), np.zeros(w.size))
        rng = np.random.default_rng(0)
        d = self.d_exact / rng.uniform(1e-9, 1.0, TABLE_CHECKS)
        angle = rng.uniform(0.0, 2 * np.pi, TABLE_CHECKS)
        self.max_error = float(np.max(np.abs(self(d) - self._exact(d, angle))))
        if not self.max_error <= TABLE_TOLERANCE:
            raise ValueError(f"tabulated log Z is off by {self.max_error:.3g} nats (> {TABLE_TOLERANCE:g}) for "
                             f"beta_r={model.beta_r!r}; use a larger size or normaliser='exact'")

    def __call__(self, d) -> np.ndarray:
        """Interpolated log Z at distances ``d`` >= d_exact."""
        d = np.asarray(d, dtype=float)
        if np.any(d < self.d_exact):
            raise ValueError(f"the table holds d >= {self.d_exact:g} only, got min {d.min():g}")
        return np.array([catmull_rom_kernel(self.values, 1.0 / x / self.w_step) for x in d.ravel()]).reshape(d.shape)

    def _exact(self, d, angle):
        s = -np.column_stack([d * np.cos(angle), d * np.sin(angle)])
        return self.model.log_normaliser_kernel(s, np.zeros((1, 2)))[:, 0]

    def normaliser(self) -> Normaliser:
        return Normaliser(self.model.beta_r, self.values, self.w_step, self.d_exact, NO_DIRECTIONS, 1.0, 0.0)


class LogZTable3D:
    """log Z(s, θ) of Eq. 4 tabulated over distance and direction, for a 3D action set.

    The 3D Fibonacci grid has no rotation symmetry: log Z depends on the direction û of θ − s as
    well as on d = ‖θ − s‖ (by 5e-3 to 1e-2 nats at the CR5 preset, ``lsa.sim.engine.anisotropy``).
    It is tabulated in two parts: log Z along one reference direction (0, 0, 1) over w = 1/d, as
    ``LogZTable`` does, and the difference the direction makes over (w, polar angle, azimuth), a
    coarser grid read by tricubic Catmull-Rom (``direction_kernel``). Closer than
    d_exact = 2 Δt max‖a‖ it is summed exactly. The bound is looser than 2D's: Catmull-Rom's error
    falls as the cube of the angular step, so 1e-9 nats would need a table of gigabytes; the default
    grid (96 polar steps, 32 points over w: 5 MB) measures 4e-7 nats at the CR5 preset, against
    ``TABLE_TOLERANCE_3D`` = 1e-6. That moves Eq. 7 and each belief update's log-likelihoods by at most
    2e-6 nats a step.

    Attributes
    ----------
    max_error : float
        Largest |table − exact| in nats over ``TABLE_CHECKS`` random (d, direction) points against the
        numpy specification, measured at construction; a ValueError is raised above ``TABLE_TOLERANCE_3D``.
    """

    def __init__(self, model: UserModel, size: int = TABLE_SIZE, steps: int = DIRECTION_STEPS,
                 w_points: int = DIRECTION_W_POINTS):
        if model.dim != 3:
            raise ValueError(f"LogZTable3D needs a 3D model, got {model.dim}-D")
        self.model = model
        self.d_exact = 2.0 * model.dt * float(np.max(model.action_speeds))
        self.w_step = 1.0 / self.d_exact / (int(size) - 3)
        self.a_step = 1.0 / self.d_exact / (int(w_points) - 3)
        self.angle_step = math.pi / int(steps)
        axes, speeds, exact = action_axes(model.actions), model.action_speeds, exact_normaliser(model)
        w = np.arange(int(size)) * self.w_step
        along = np.empty((w.size, 1, 1))
        _tabulate(w, np.zeros(1), np.zeros(1), axes, speeds, exact, model.dt, model.lambda_e, along)
        self.values = along[:, 0, 0]
        # angles run two steps past [0, π] and [0, 2π]: the formula continues them, Catmull-Rom reads them
        angles = (np.arange(2 * int(steps) + 5) - 2) * self.angle_step
        w_dir = np.arange(int(w_points)) * self.a_step
        self.directions = np.empty((w_dir.size, int(steps) + 5, angles.size))
        _tabulate(w_dir, angles[: int(steps) + 5], angles, axes, speeds, exact, model.dt, model.lambda_e,
                  self.directions)
        self.directions -= np.array([catmull_rom_kernel(self.values, x / self.w_step) for x in w_dir])[:, None, None]
        rng = np.random.default_rng(0)
        d = self.d_exact / rng.uniform(1e-9, 1.0, TABLE_CHECKS)
        u = rng.standard_normal((TABLE_CHECKS, 3))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        want = model.log_normaliser_kernel(-(d[:, None] * u), np.zeros((1, 3)))[:, 0]
        norm_, work = self.normaliser(), log_z_work(axes)
        got = [log_z_kernel(np.zeros(3), d[m] * u[m], d[m], axes, speeds, norm_, model.dt, model.lambda_e, work)
               for m in range(TABLE_CHECKS)]
        self.max_error = float(np.max(np.abs(np.array(got) - want)))
        if not self.max_error <= TABLE_TOLERANCE_3D:
            raise ValueError(f"tabulated 3D log Z is off by {self.max_error:.3g} nats (> {TABLE_TOLERANCE_3D:g}) "
                             f"for beta_r={model.beta_r!r}; use more steps or normaliser='exact'")

    def normaliser(self) -> Normaliser:
        return Normaliser(self.model.beta_r, self.values, self.w_step, self.d_exact, self.directions, self.a_step,
                          self.angle_step)


@nb.njit(cache=True)
def _tabulate(ws, polar, azimuth, axes, speeds, norm_, dt, lambda_e, out):
    """log Z summed exactly at s = 0 for θ at distance 1/w (w = 0: ``FAR``) in each direction (polar, azimuth).
    Mirrors lsa.core.model.UserModel.log_normaliser_kernel (Eq. 4)."""
    s, g, work = np.zeros(3), np.empty(3), log_z_work(axes)
    for i in range(ws.shape[0]):
        d = 1.0 / ws[i] if ws[i] > 0 else FAR
        for j in range(polar.shape[0]):
            for k in range(azimuth.shape[0]):
                g[0] = d * math.sin(polar[j]) * math.cos(azimuth[k])
                g[1] = d * math.sin(polar[j]) * math.sin(azimuth[k])
                g[2] = d * math.cos(polar[j])
                out[i, j, k] = log_z_kernel(s, g, d, axes, speeds, norm_, dt, lambda_e, work)


def exact_normaliser(model: UserModel) -> Normaliser:
    """Eq. 4's normaliser summed over the action set at every distance."""
    # d >= ∞ never holds: the tables are never read
    return Normaliser(model.beta_r, np.zeros(4), 1.0, math.inf, NO_DIRECTIONS, 1.0, 0.0)


def make_normaliser(model: UserModel, kind: str) -> Normaliser:
    """The normaliser of ``kind`` for ``model``; tables are cached (a what-if redraw reuses them)."""
    if kind not in ("table", "exact"):
        raise ValueError(f"normaliser must be 'table' or 'exact', got {kind!r}")
    return _normaliser(kind, model.beta_r, model.lambda_e, model.dt, model.actions.tobytes(), model.actions.shape)


@functools.lru_cache(maxsize=32)
def _normaliser(kind, beta_r, lambda_e, dt, actions: bytes, shape) -> Normaliser:
    model = UserModel(beta_r, lambda_e, dt, np.frombuffer(actions).reshape(shape))
    if kind == "exact":
        return exact_normaliser(model)
    return (LogZTable(model) if model.dim == 2 else LogZTable3D(model)).normaliser()


