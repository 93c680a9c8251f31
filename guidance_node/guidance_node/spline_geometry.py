"""The spline profile's geometry (thesis 4.1): the 14 node speeds, the node drags of the five modes,
and the lower and upper limitations the corrected profile must stay within.

Nodes are numbered 1-14 from the terminal point up (index 0-13 in the arrays)::

    1-4    Transition T       energy-linear D = Df + c (E - Ef); V1 terminal, V4 the speed of Mach 3
                              on the equidistant profile (constant-coefficient aero, L2026-L2033), V2, V3
                              equidistant
    4-10   Straight-Line S1-S6  V10 = (V4 + V11)/2, [V4, V10] in six equal parts (L2036-L2045)
    10-11  Connection C1-C3     the cubic through nodes 9-12 (the end nodes of S6 and H1, L2929-L2931)
    11-14  Heat-Flux-Peak H1-H3 V14 the entry speed, V11 where the heat-flux limit stops being the upper
                              limit (L2013-L2018), V12, V13 equidistant

Node drags per mode (L2057-L2147, design note 3.2): equidistant ``(upper + ceiling)/2`` (eq. 84,
the upper limit min(heat flux, q, n)); far_from_ceiling ("steep"), far_from_heat_flux and the
shallow far_from_dynamic_pressure / far_from_load_factor as in :func:`mode_node_drags`. Every
node is then kept within the limitations (:func:`limitations`).
"""

from __future__ import annotations

import bisect

import numpy as np

from reentry_common.earth import STANDARD_GRAVITY_MPS2 as G0

from .drag_model import DragModel, GuidanceCorridor
from .spline_parameters import SHALLOW_MODES

__all__ = ["NODE_COUNT", "heat_flux_end_candidates", "heat_flux_end_speed", "mach_speed_on_curve", "node_speeds",
           "equidistant_drags", "mode_node_drags", "Limitations", "limitations", "limitation_margin_cap_mps2",
           "limitation_margins_g", "largest_limitation_margin_mps2"]

NODE_COUNT = 14


def heat_flux_end_candidates(corridor: GuidanceCorridor) -> list[float]:
    """The corridor's speeds (ascending) where the heat-flux limit is not the upper limit: V11's candidates."""
    return corridor.velocity_mps[corridor.heat_flux_drag_mps2 >= corridor.pressure_load_drag_mps2].tolist()


def heat_flux_end_speed(corridor: GuidanceCorridor, entry_speed_mps: float,
                        candidates: list[float] | None = None) -> float:
    """V11: the highest speed below the entry speed where the heat-flux limit is no longer the upper limit
    (``candidates``: :func:`heat_flux_end_candidates` of the corridor, if made before)."""
    c = heat_flux_end_candidates(corridor) if candidates is None else candidates
    i = bisect.bisect_left(c, entry_speed_mps)  # c[:i] lie below the entry speed
    return float(c[i - 1]) if i else 0.75 * entry_speed_mps


def mach_speed_on_curve(drag_model: DragModel, mach: float, drag_at, guess_mps: float, iterations: int = 30) -> float:
    """The speed of Mach ``mach`` at the altitude where the vehicle has ``drag_at(V)`` (fixed point,
    design note 4 #22)."""
    atm = drag_model.atmosphere
    v = guess_mps
    for _ in range(iterations):
        h = drag_model.altitude_for_drag(v, drag_at(v))
        v_new = mach * atm.density_and_speed_of_sound(h)[1]
        if abs(v_new - v) < 1e-3:
            return float(v_new)
        v = v_new
    return float(v)


def node_speeds(terminal_speed_mps: float, v4: float, v11: float, entry_speed_mps: float) -> np.ndarray:
    """The 14 node speeds (ascending) from V1, V4, V11 and V14 (module docstring)."""
    v10 = 0.5 * (v4 + v11)
    out = []
    for lo, hi, n, first in ((terminal_speed_mps, v4, 4, 0), (v4, v10, 7, 1), (v11, entry_speed_mps, 4, 0)):
        step = (hi - lo) / (n - 1)  # np.linspace's arithmetic, on Python floats (~10 us less per call)
        out += [lo + i * step for i in range(first, n - 1)] + [hi]
    return np.array(out)


def equidistant_drags(corridor: GuidanceCorridor, speeds: np.ndarray) -> np.ndarray:
    """Eq. 84: the middle of the corridor, ``(upper + ceiling)/2`` at each speed."""
    up = np.interp(speeds, corridor.velocity_mps, corridor.upper_drag_mps2)
    ceil = np.interp(speeds, corridor.velocity_mps, corridor.ceiling_drag_mps2)
    return 0.5 * (up + ceil)


def _descending_from(start: float, first_step: float, step: float, count: int) -> np.ndarray:
    """``count`` values: ``start - first_step``, then ``step`` lower each."""
    return start - first_step - step * np.arange(count)


def mode_node_drags(mode: str, corridor: GuidanceCorridor, speeds: np.ndarray, terminal_drag_mps2: float,
                    params) -> np.ndarray:
    """Node drags of a mode (thesis 4.1; indices 3..9 are nodes 4..10, 10..13 nodes 11..14).

    Nodes 2-3 are placed later on the transition line through nodes 1 and 4. Margins in g (params).
    """
    eq = equidistant_drags(corridor, speeds)
    up = np.interp(speeds, corridor.velocity_mps, corridor.upper_drag_mps2)
    ceil = np.interp(speeds, corridor.velocity_mps, corridor.ceiling_drag_mps2)
    d = eq.copy()
    d[0] = terminal_drag_mps2
    if mode in ("far_from_ceiling", "far_from_heat_flux"):
        # Node 4 half-way between the upper limit and the equidistant node; S nodes a quasi-flat line (L2085-L2095).
        d[3] = 0.5 * (up[3] + eq[3])
        d[4:10] = _descending_from(d[3], params.spline_node_first_step_far_from_ceiling_g * G0,
                                   params.spline_node_step_far_from_ceiling_g * G0, 6)
        if mode == "far_from_ceiling":  # HFP: the equidistant shape raised by half the gap at node 9 (L2098-L2103)
            d[10:] = eq[10:] + 0.5 * (up[8] - eq[8])
        else:  # HFP nodes equidistant from the ceiling (L2143-L2147; the distance at V11, design note 3.2)
            d[10:] = ceil[10:] + (eq[10] - ceil[10])
    elif mode in SHALLOW_MODES:
        # Shallow (L2108-L2138): node 4 just above the terminal drag, S nodes stepping down, floored at the ceiling;
        # node 6 from twice the equidistant increment, node 9 half-way to the ceiling, nodes 7-8 in proportion.
        d[3] = terminal_drag_mps2 + params.spline_node4_rise_shallow_g * G0
        d[4:10] = np.maximum(_descending_from(d[3], params.spline_node_step_shallow_g * G0,
                                              params.spline_node_step_shallow_g * G0, 6), ceil[4:10])
        d[5] = max(d[4] + 2.0 * (eq[5] - eq[4]), 0.5 * (ceil[5] + eq[5]))
        d[8] = 0.5 * (ceil[8] + eq[8])
        span_eq = eq[8] - eq[5]
        for k in (6, 7):  # nodes 7, 8 in proportion to the equidistant increments
            frac = (eq[k] - eq[k - 1]) / span_eq if span_eq != 0.0 else 1.0 / 3.0
            d[k] = d[k - 1] + frac * (d[8] - d[5])
        # Node 10 (unspecified in the thesis) half-way to the ceiling as node 9, not on the ceiling: a dip there
        # between nodes 9 and 11 made the connection a valley near the ceiling that the vehicle overshot.
        d[9] = max(d[9], 0.5 * (ceil[9] + eq[9]))
    elif mode != "equidistant":
        raise ValueError(f"unknown spline mode {mode!r}")
    return d


class Limitations:
    """Lower and upper limitation of the spline profile on the corridor's speed grid [m/s, m/s^2]."""

    def __init__(self, speeds: np.ndarray, lower: np.ndarray, upper: np.ndarray):
        self.velocity_mps = speeds
        self.lower_mps2 = lower
        self.upper_mps2 = upper

    def lower_at(self, v):
        return np.interp(v, self.velocity_mps, self.lower_mps2)

    def upper_at(self, v):
        return np.interp(v, self.velocity_mps, self.upper_mps2)

    def capped_above(self, speeds_mps: np.ndarray, drags_mps2: np.ndarray) -> "Limitations":
        """These limitations with the upper one no higher than the curve (speeds descending) over the curve's
        speeds (thesis Fig. 90: the reachable drag, :mod:`guidance_node.reachable_drag`), never below the lower."""
        v = self.velocity_mps
        on = (v >= speeds_mps[-1]) & (v <= speeds_mps[0])
        cap = np.interp(v[on], speeds_mps[::-1], drags_mps2[::-1])
        upper = self.upper_mps2.copy()
        upper[on] = np.maximum(np.minimum(upper[on], cap), self.lower_mps2[on])
        return Limitations(v, self.lower_mps2, upper)


def limitation_margin_cap_mps2(corridor: GuidanceCorridor, node_v: np.ndarray, params) -> float:
    """The largest margin of the limitations: ``spline_limit_distance_fraction`` of the corridor width at the
    narrowest node (4-14), the thesis' "limit distance" for strait corridors (:func:`limitations`)."""
    v, nodes = corridor.velocity_mps, node_v[3:]
    up, ceil = np.interp(nodes, v, corridor.upper_drag_mps2), np.interp(nodes, v, corridor.ceiling_drag_mps2)
    return params.spline_limit_distance_fraction * float(np.min(up - ceil))


def limitation_margins_g(mode: str, params) -> tuple[float, float, float | None, bool]:
    """A mode's limitation margins (thesis 4.1) [g]: (lower, upper, the mode's other upper margin or None, whether
    that one holds on the heat-flux-peak speeds (from V11 up) rather than below them)."""
    low = params.spline_lower_margin_far_from_ceiling_g if mode == "far_from_ceiling" else params.spline_lower_margin_g
    up = params.spline_upper_margin_g
    if mode == "far_from_heat_flux":
        return low, up, params.spline_upper_margin_far_from_heat_flux_g, True
    if mode in SHALLOW_MODES:
        return low, up, params.spline_upper_margin_far_from_pressure_load_g, False
    return low, up, None, False


def largest_limitation_margin_mps2(mode: str, params) -> float:
    """The largest margin :func:`limitations` asks for in this mode: a cap at least this large changes nothing."""
    low, up, other, _ = limitation_margins_g(mode, params)
    return max(low, up, up if other is None else other) * G0


def limitations(mode: str, corridor: GuidanceCorridor, node_v: np.ndarray, params,
                cap: float | None = None) -> Limitations:
    """The limitations of thesis 4.1 (L2153-L2207, design note 3.3).

    Lower: the ceiling + 0.1 g (far_from_ceiling) or + 0.02 g (other modes). Upper: the upper limit
    - 0.1 g, - 0.2 g on the heat-flux-peak speeds (far_from_heat_flux), - 0.15 g below them (far
    from q or n): :func:`limitation_margins_g`. Each margin is at most ``cap`` (by default
    :func:`limitation_margin_cap_mps2`). Upper >= lower.
    """
    v = corridor.velocity_mps
    up, ceil = corridor.upper_drag_mps2, corridor.ceiling_drag_mps2
    if cap is None:
        cap = limitation_margin_cap_mps2(corridor, node_v, params)
    low_g, upper_g, other_g, on_heat_flux_peak = limitation_margins_g(mode, params)
    lower = ceil + min(low_g * G0, cap)
    up_g = np.full(v.shape, upper_g)
    if other_g is not None:
        hfp = v >= node_v[10]
        up_g[hfp if on_heat_flux_peak else ~hfp] = other_g
    upper = np.maximum(up - np.minimum(up_g * G0, cap), lower)
    return Limitations(v, lower, upper)
