"""The spline profile's curve and its range, vectorised, with the derivatives of the range with
respect to every node drag (thesis 4.1, 4.4-4.5, eqs. 83 and 89-95).

Each phase is a not-a-knot cubic spline of drag in speed (thesis eq. 83,
``scipy.interpolate.CubicSpline``): the straight-line phase through nodes 4-10, the connection
through nodes 9-12 (used on [V10, V11]), the heat-flux peak through nodes 11-14. A spline is
linear in its node values, so the profile is ``D(V) = B(V) @ d`` with ``B`` the basis
(the splines of the unit vectors, :class:`SplineBasis`) and ``d`` the 14 node drags.

Range below the current speed V (thesis eq. 89, ``dR/dV = -V/D``)::

    R(V) = R_T(E4) + int_{V4}^{V} v / D(v) dv        R_T = (E4 - Ef) ln(D4/Df) / (D4 - Df)  (eq. 90)

the integral by Gauss-Legendre quadrature on every interval between nodes (fixed points, so its
basis rows are computed once), the partial interval of the current speed on its own points. The
derivative with respect to the node drags follows in the same pass (the thesis' eqs. 91-93
approximate it as a product of three factors; here it is exact)::

    dR/dd_j = -int v B_j(v) / D(v)^2 dv  +  dR_T/dD4 [j = 4]

A correction parameter moving the nodes along a direction ``u`` (a rigid shift of the nodes of a
segment: the known term of eqs. 96-97) has ``dR/dk = (dR/dd) @ u``.
"""

from __future__ import annotations

import bisect
import math
from typing import NamedTuple

import numpy as np
from scipy.linalg.lapack import dgtsv as _gtsv

from .spline_geometry import NODE_COUNT

__all__ = ["PartialInterval", "SplineBasis", "RangeAlong", "RangeQuadrature", "straight_line_spline",
           "transition_range_and_derivative"]

_GL_POINTS = 8
_GL_X, _GL_W = np.polynomial.legendre.leggauss(_GL_POINTS)
_SUM = np.add.reduce  # ndarray.sum without its Python-level wrapper (the same reduction)


def _gauss_points(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(points, half-widths) of the Gauss-Legendre rule on each interval [lo_i, hi_i]: points ``(intervals, n)``, the
    half-widths a column (the weights are ``half * _GL_W``)."""
    half = (0.5 * (hi - lo))[:, None]
    return (0.5 * (lo + hi))[:, None] + half * _GL_X[None, :], half


def unit_not_a_knot_coefficients(x: list[float]) -> np.ndarray:
    """The piecewise-cubic coefficients ``(4, n - 1, n)`` of the not-a-knot cubic splines (thesis eq. 83) of the n
    unit vectors on the knots ``x`` (ascending, n >= 4): scipy's ``CubicSpline(x, np.eye(n), bc_type="not-a-knot").c``
    with scipy's own arithmetic (the slopes at the knots from its tridiagonal system, solved by the same LAPACK
    ``gtsv``, then the Hermite form of ``CubicHermiteSpline``), bit for bit (tests compare it with scipy). The
    elementwise steps run on Python floats, the same IEEE operations in the same order: on a 4 x 4 system a
    numpy call costs more than its arithmetic, and scipy's input checks and array-API dispatch ~0.13 ms more."""
    n = len(x)
    dx = [b - a for a, b in zip(x[:-1], x[1:])]
    zero = [0.0] * n
    slope = []  # (y[i + 1] - y[i]) / dx[i] of the unit vectors: (0 - 1) / h at column i, (1 - 0) / h at i + 1
    for i, h in enumerate(dx):
        row = zero.copy()
        row[i], row[i + 1] = -1.0 / h, 1.0 / h
        slope.append(row)
    d0, d1 = x[2] - x[0], x[-1] - x[-3]
    f, g = (dx[0] + 2 * d0) * dx[1], dx[0] * dx[0]
    b = [[(f * p + g * q) / d0 for p, q in zip(slope[0], slope[1])]]
    for k in range(n - 2):
        hk1, hk = dx[k + 1], dx[k]
        b.append([3 * (hk1 * p + hk * q) for p, q in zip(slope[k], slope[k + 1])])
    f, g = dx[-1] * dx[-1], (2 * d1 + dx[-1]) * dx[-2]
    b.append([(f * p + g * q) / d1 for p, q in zip(slope[-2], slope[-1])])
    diagonal = [dx[1]] + [2 * (a + c) for a, c in zip(dx[:-1], dx[1:])] + [dx[-2]]
    _, _, _, s, info = _gtsv(np.array(dx[1:] + [d1]), np.array(diagonal), np.array([d0] + dx[:-1]), np.array(b),
                             True, True, True, True)
    if info != 0:
        raise np.linalg.LinAlgError(f"not-a-knot spline system is singular (gtsv info {info})")
    s = s.tolist()
    c0, c1, c3 = [], [], []
    for i, h in enumerate(dx):
        si, sl = s[i], slope[i]
        t = [(a + c - 2 * m) / h for a, c, m in zip(si, s[i + 1], sl)]
        c0.append([tj / h for tj in t])
        c1.append([(m - a) / h - tj for a, m, tj in zip(si, sl, t)])
        unit = zero.copy()
        unit[i] = 1.0
        c3.append(unit)
    return np.array((c0, c1, s[:-1], c3))


class _Cubic:
    """The not-a-knot splines of the unit vectors of nodes ``first`` to ``first + len(x) - 1`` (0-based) as
    their piecewise-cubic coefficients, evaluated by Horner in numpy (a scipy ``CubicSpline`` call costs ~20
    us per evaluation, the guidance makes a few per step). The other nodes' columns are zero; only the
    phase's own block of columns is computed (the same numbers: the spline system is solved column by
    column, and a zero column evaluates to +0.0)."""

    def __init__(self, x: np.ndarray, first: int):
        self.x = np.array(x, dtype=float)
        self.breaks = self.x.tolist()
        n = self.x.size
        self.cols = slice(first, first + n)
        self.c = unit_not_a_knot_coefficients(self.breaks)  # (4, n-1, n), C-contiguous
        self.last = n - 2
        self._inner = self.x[1:-1]
        self._gauss_rows: np.ndarray | None = None

    def gauss_rows(self) -> np.ndarray:
        """The rows ``(n - 1, points, 14)`` at the Gauss-Legendre points of every interval between the breaks (the
        points of :class:`RangeQuadrature`, the same arithmetic), made once: the straight line's serve every
        flight of a guidance model (:func:`straight_line_spline` is made before flight)."""
        if self._gauss_rows is None:
            points, _ = _gauss_points(self.x[:-1], self.x[1:])
            self._gauss_rows = np.stack([self.ascending(p) for p in points])
        return self._gauss_rows

    def _piece(self, v: float) -> int:
        """The polynomial piece of speed v (the end ones extrapolate, as scipy's): ``searchsorted`` of
        :meth:`__call__` on one speed."""
        return min(max(bisect.bisect_right(self.breaks, v) - 1, 0), self.last)

    def at(self, v: float) -> np.ndarray:
        """The row at one speed (the end intervals extrapolate, as scipy's)."""
        i = self._piece(v)
        c = self.c[:, i]
        dx = v - self.breaks[i]
        out = np.zeros(NODE_COUNT)
        out[self.cols] = ((c[0] * dx + c[1]) * dx + c[2]) * dx + c[3]
        return out

    def __call__(self, v: np.ndarray) -> np.ndarray:
        i = np.searchsorted(self._inner, v, side="right")  # the interval, the end ones extended (0 to n - 2)
        return self._rows(np.take(self.c, i, axis=1), (v - self.x[i])[:, None])  # take: 4x faster than c[:, i]

    def ascending(self, v: np.ndarray) -> np.ndarray:
        """:meth:`__call__` of ascending speeds. When the first and last lie on one piece (a quadrature
        interval's points) that piece's coefficients are broadcast instead of gathered per speed: the same
        numbers in a third of the time."""
        i = self._piece(float(v[0]))
        if i != self._piece(float(v[-1])):
            return self(v)
        return self._rows(self.c[:, i], (v - self.breaks[i])[:, None])

    def _rows(self, c: np.ndarray, dx: np.ndarray) -> np.ndarray:
        """Horner on the coefficients ``c`` (per speed, or one piece's broadcast) at the offsets ``dx`` (a column)."""
        out = np.zeros((dx.shape[0], NODE_COUNT))
        out[:, self.cols] = ((c[0] * dx + c[1]) * dx + c[2]) * dx + c[3]
        return out


def straight_line_spline(speeds_4_to_10: np.ndarray) -> _Cubic:
    """The straight-line phase's splines of the unit vectors of nodes 4-10 (their speeds), for
    :class:`SplineBasis`: they depend on those seven speeds only, which the entry state does not move."""
    return _Cubic(speeds_4_to_10, 3)


class SplineBasis:
    """``B(V)``: the drag of every node's unit vector at the speeds V (rows) on the three phase splines."""

    def __init__(self, speeds: np.ndarray, previous: "SplineBasis | None" = None, straight: "_Cubic | None" = None):
        """``previous``: the basis before a change of node 14 only; ``straight``: a
        :func:`straight_line_spline` made before (on the speeds of nodes 4-10 or not: checked)."""
        self.speeds = np.asarray(speeds, dtype=float)
        v = self.speeds
        if previous is not None and previous.speeds[:12].tolist() == v[:12].tolist():
            self.straight, self.connection = previous.straight, previous.connection  # unchanged below V12
        else:
            same = straight is not None and straight.breaks == v[3:10].tolist()
            self.straight = straight if same else straight_line_spline(v[3:10])
            self.connection = _Cubic(v[8:12], 8)
        self.heat_flux_peak = _Cubic(v[10:14], 10)
        self._v3, self._v9, self._v10 = float(v[3]), float(v[9]), float(v[10])

    def same_below_node_11(self, other: "SplineBasis | None") -> bool:
        """Whether ``other`` has the same straight-line and connection splines (its rows up to V11 are these)."""
        return other is not None and other.straight is self.straight and other.connection is self.connection

    def _spline_at(self, v: float) -> "_Cubic | None":
        """The phase spline that :meth:`rows` uses at speed v (the same comparisons), None below V4."""
        if v > self._v10:
            return self.heat_flux_peak
        if v > self._v9:
            return self.connection
        if v >= self._v3:
            return self.straight
        return None

    def rows(self, v: np.ndarray) -> np.ndarray:
        """The basis rows ``(len(v), 14)``; below V4 zero (the transition is an energy law)."""
        v = np.atleast_1d(np.asarray(v, dtype=float))
        out = np.zeros((v.size, NODE_COUNT))
        s = self.speeds
        for mask, spline in ((v >= s[3]) & (v <= s[9]), self.straight), \
                            ((v > s[9]) & (v <= s[10]), self.connection), (v > s[10], self.heat_flux_peak):
            if np.any(mask):
                out[mask] = spline(v[mask])
        return out

    def rows_ascending(self, v: np.ndarray) -> np.ndarray:
        """:meth:`rows` of ascending speeds, the same numbers without the phase masks: when the first and last
        speed lie on one phase spline (the points of one interval), that spline alone; else each phase's
        contiguous run of speeds (found by ``searchsorted`` with :meth:`rows`' comparisons) on its spline."""
        first = self._spline_at(v[0]) if v.size else None
        if v.size and first is self._spline_at(v[-1]):
            return np.zeros((v.size, NODE_COUNT)) if first is None else first.ascending(v)
        s = self.speeds
        i4 = int(np.searchsorted(v, s[3], side="left"))  # v >= V4 from here
        i10, i11 = np.searchsorted(v, s[9:11], side="right").tolist()  # v > V10, v > V11 from these
        out = np.zeros((v.size, NODE_COUNT))
        runs = ((i4, i10, self.straight), (i10, i11, self.connection), (i11, v.size, self.heat_flux_peak))
        for lo, hi, spline in runs:
            if hi > lo:
                out[lo:hi] = spline.ascending(v[lo:hi])
        return out

    def row(self, v: float) -> np.ndarray:
        """The basis row at one speed."""
        if v > self._v10:
            return self.heat_flux_peak.at(v)
        if v > self._v9:
            return self.connection.at(v)
        return self.straight.at(v)


def transition_range_and_derivative(d4: float, e4: float, de4_dd4: float, df: float, ef: float) -> tuple[float, float]:
    """``R_T = (E4 - Ef) ln(D4/Df)/(D4 - Df)`` (eq. 90 with c through node 4) and ``dR_T/dD4``,
    E4 = E(V4, D4) moving with D4 by ``de4_dd4``; series in ``u = (D4 - Df)/Df`` near zero."""
    de = e4 - ef
    u = (d4 - df) / df
    if abs(u) < 1e-4:
        f, fp = 1.0 - 0.5 * u + u * u / 3.0, -0.5 + 2.0 * u / 3.0 - 0.75 * u * u
    else:
        f = math.log1p(u) / u
        fp = (u / (1.0 + u) - math.log1p(u)) / (u * u)
    return de * f / df, de4_dd4 * f / df + de * fp / (df * df)


class RangeQuadrature:
    """The range integral of the spline phases on fixed Gauss-Legendre points (module docstring)."""

    def __init__(self, basis: SplineBasis, previous: "RangeQuadrature | None" = None):
        """``previous``: the quadrature of the basis before a change of node 14 only (the handover); the
        rows of the intervals below V11, on the same splines and points, are taken from it."""
        self.basis = basis
        s = basis.speeds
        self.points, half = _gauss_points(s[3:13], s[4:14])  # (10, n): the 10 intervals of nodes 4-14
        self.weights = half * _GL_W[None, :]
        # The Gauss points lie inside their intervals, each on one piece of its phase spline: 0-5 on the straight
        # line, 6 the connection, 7-9 the heat-flux peak.
        self.rows = np.empty((10, _GL_POINTS, NODE_COUNT))
        if previous is not None and basis.same_below_node_11(previous.basis):  # nodes 4-12 unchanged: the same points
            self.rows[:7] = previous.rows[:7]  # intervals of nodes 4-11
        else:
            self.rows[:6] = basis.straight.gauss_rows()  # intervals of nodes 4-10: the straight line's, made once
            self.rows[6] = basis.connection.ascending(self.points[6])
        self.rows[7:] = basis.heat_flux_peak(self.points[7:].ravel()).reshape(3, _GL_POINTS, NODE_COUNT)  # one call
        self.vw = self.points * self.weights  # v * w
        self._rows_flat = self.rows.reshape(10 * _GL_POINTS, NODE_COUNT)
        self._vw_flat = self.vw.ravel()
        self._nodes = s[3:14].tolist()
        self._partial: tuple | None = None

    def interval_of(self, speed: float) -> int:
        """Index (0-9) of the interval holding ``speed`` (clamped to the spline's speeds)."""
        return min(max(bisect.bisect_left(self._nodes, speed) - 1, 0), 9)

    def partial(self, speed: float) -> "PartialInterval":
        """The quadrature below ``speed``: the points on [V_k, speed] of its interval k, and the block of every
        point below the speed (the last speed's kept: the guidance asks for it several times a step)."""
        if self._partial is not None and self._partial[0] == speed:
            return self._partial[1]
        k = self.interval_of(speed)
        lo = self._nodes[k]
        hi = min(max(speed, lo), self._nodes[10])
        half = 0.5 * (hi - lo)
        pts = 0.5 * (lo + hi) + half * _GL_X
        vw, rows, n = pts * half * _GL_W, self.basis.rows_ascending(pts), k * _GL_POINTS
        out = PartialInterval(k, vw, rows, np.concatenate((self._vw_flat[:n], vw)),
                              np.concatenate((self._rows_flat[:n], rows)))
        self._partial = (speed, out, (pts, half * _GL_W))
        return out

    def partial_points(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """(points, weights) of :meth:`partial` at this speed."""
        self.partial(speed)
        return self._partial[2]

    def along(self, d: np.ndarray, u: np.ndarray, speed: float, part: "PartialInterval | None" = None) -> "RangeAlong":
        """The range below ``speed`` of the profiles ``d + s u`` as a function of s (:class:`RangeAlong`)."""
        part = self.partial(speed) if part is None else part
        return RangeAlong(part.block_vw, part.block_rows @ d, part.block_rows @ u)

    def ranges(self, d: np.ndarray, speed: float,
               part: "PartialInterval | None" = None) -> tuple[np.ndarray, np.ndarray]:
        """Range of each interval of the 10 below ``speed`` (0 above it; an 11th slot, 0, for the caller's
        transition) and dR/dd of their sum, in one pass over the block of points below the speed.

        ``part``: a :meth:`partial` of this speed, to reuse within a step.
        """
        part = self.partial(speed) if part is None else part
        inv = 1.0 / (part.block_rows @ d)
        f = part.block_vw * inv
        per = np.zeros(11)
        per[:part.k + 1] = _SUM(f.reshape(part.k + 1, _GL_POINTS), axis=1)
        return per, -((f * inv) @ part.block_rows)


class PartialInterval(NamedTuple):
    """:meth:`RangeQuadrature.partial`: interval k holds the speed; ``vw`` and ``rows`` are v*w and the basis rows
    of its points on [V_k, speed]; the blocks are those of every point below the speed (the k intervals under it,
    then these), one matrix for the range, its gradient and :class:`RangeAlong`."""

    k: int
    vw: np.ndarray
    rows: np.ndarray
    block_vw: np.ndarray
    block_rows: np.ndarray


class RangeAlong:
    """The spline phases' range ``R(s) = sum w v / (D + s b)`` (and dR/ds) of the profiles ``d + s u`` on the
    quadrature points of :meth:`RangeQuadrature.ranges` (D = B d, b = B u on them: the profile is linear in the
    node drags), a few vector operations per s instead of the basis products: for a root search along u."""

    __slots__ = ("_vw", "_drag", "_rate")

    def __init__(self, vw: np.ndarray, drag: np.ndarray, rate: np.ndarray):
        self._vw, self._drag, self._rate = vw, drag, rate

    def __call__(self, s: float) -> tuple[float, float]:
        inv = 1.0 / (self._drag + s * self._rate)
        f = self._vw * inv
        return float(_SUM(f)), -float((f * inv) @ self._rate)
