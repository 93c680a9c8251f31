"""The spline reference profile of thesis ch. 4 as a :class:`~guidance_node.profile_law.ProfileLaw`.

Geometry and modes: :mod:`guidance_node.spline_geometry`; curve, range and derivatives:
:mod:`guidance_node.spline_range`. Phases after pre-entry, entered as the speed falls and latched:

===============  ===================  ============================================================
phase            speeds               corrected each step (thesis 4.5, Figs. 77-88), in this order
===============  ===================  ============================================================
heat_flux_peak   V > V11              the straight-line nodes 4-10 rigidly, then H1, H2, H3 (those
                                      not flown yet, the current one last)
connection       V10 < V <= V11       S1-S3 (nodes 4-7 rigidly, nodes 8-9 following linearly to
                                      node 10), then the connection (its end nodes 10-11)
straight_line    V4 < V <= V10        S1, S2, ... up to the current segment (each its two nodes)
transition       V <= V4              c, as the Shuttle-style transition (thesis: "equal", L3068)
===============  ===================  ============================================================

A correction parameter k moves the nodes along a direction u; its change is
``dk = dR_j / (dR/dk)`` (Table 29) with the exact ``dR/dk = (dR/dd) @ u`` (spline_range), where
``dR_j = K_j * gain * sat(R_togo - R_pred)``: the phase's constant gain, the saturation of the
range error, and the variable gain ``K_j`` of eq. 98 (the fraction of the remaining predicted
range flown on the parameter's segments); ``|dk|`` is saturated per step and bounded so that the
part of the profile still to be flown stays within the limitations (eqs. 96-97, on the corridor
grid, not only at the segment ends), with nodes 11-14 kept in order (node k >= node k + 1: the drag does
not fall as the speed falls before the connection). The range is recomputed after every parameter (thesis: "with
the updated error"). After the handover (node 14 moved to the vehicle's point) the straight-line nodes are
translated rigidly to zero the range error (thesis 4.5 stage 1, here by Newton on the predicted range instead of by
simulation); where a limitation stops them, nodes move toward it until the profile's range is the range to
go (toward the lower one nodes 4-10 first, then 11-13, then 4-13; toward the upper one 11-13, then 4-13), one
Newton search per step (:meth:`SplineProfileLaw._translate_stage`). A rigid group stopped by a limitation
passes the rest of its step to its free nodes (:meth:`SplineProfileLaw._toward_limitation`). Before the
transition its slope c joins node 4 to the terminal point (the transition
follows node 4: no drag step at V4); at V4 it starts from the vehicle's energy, as in ch. 3.

The profile stays a spline per phase through its nodes after every correction (continuous at
V10 and V11, where the phases share nodes): the thesis' "contoured profile" of averaged nodes
(L3169-L3178) is what this representation always flies.
"""

from __future__ import annotations

import bisect
import math
import weakref
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from reentry_common.earth import STANDARD_GRAVITY_MPS2 as G0
from reentry_common.topics import GuidancePhase as Phase

from .drag_model import DragModel
from .guidance_model import GuidanceModel, GuidanceTarget
from .navigation_state import NavigationState
from .parameters import GuidanceParameters
from .profile_bounds import clamp, transition_slope_bounds
from .profile_law import ProfileLaw
from .range_prediction import transition_range_derivative, transition_range_m
from .reachable_drag import reachable_drag
from .reference_profile import TerminalPoint, terminal_point
from .spline_geometry import (
    NODE_COUNT,
    Limitations,
    equidistant_drags,
    heat_flux_end_candidates,
    heat_flux_end_speed,
    largest_limitation_margin_mps2,
    limitation_margin_cap_mps2,
    limitation_margins_g,
    limitations,
    mach_speed_on_curve,
    mode_node_drags,
    node_speeds,
)
from .spline_heat_load import heat_flux_coefficient, navigated_heat_flux_wpm2, spline_heat_load, transition_heat_load
from .spline_range import RangeQuadrature, SplineBasis, straight_line_spline, transition_range_and_derivative

__all__ = ["SplineProfile", "SplineProfileLaw", "direction", "initial_spline_profile"]

_NODE4_FLOOR = 1.001  # node 4 stays above the terminal drag by this factor (c > 0, L2866-L2868)
_SPEED_KEYS = tuple(f"node_{i + 1:02d}_speed_mps" for i in range(NODE_COUNT))
_DRAG_KEYS = tuple(f"node_{i + 1:02d}_drag_mps2" for i in range(NODE_COUNT) if i not in (1, 2))  # 2-3: energy law
_MIN, _MAX = np.minimum.reduce, np.maximum.reduce
_FMIN, _FMAX = np.fmin.reduce, np.fmax.reduce  # NaN-skipping
_SUM = np.add.reduce  # ndarray.sum without its Python-level wrapper
_TRANSLATION_TOLERANCE_M = 50.0  # the handover translation stops this close to the range to go
_HEAT_LOAD_ITERATIONS = 6  # Newton steps of the heat-load translation (converges in 2-3)
_HEAT_LOAD_TOLERANCE = 1e-4  # of the limit
_HEAT_LOAD_KEYS = ("heat_load_limit_jpm2", "heat_load_flown_jpm2", "heat_load_predicted_jpm2",
                   "heat_load_translation_mps2")



@dataclass(frozen=True)
class SplineProfile:
    """One state of the spline profile: node speeds and drags (nodes 1-14), transition slope, terminal point."""

    speeds_mps: tuple[float, ...]
    drags_mps2: tuple[float, ...]  # nodes 2-3 are NaN: they lie on the transition line (energy law)
    transition_slope: float
    terminal: TerminalPoint
    mode: str


def direction(nodes: dict[int, float]) -> np.ndarray:
    """A correction direction over the 14 nodes from {node number (1-14): weight}."""
    u = np.zeros(NODE_COUNT)
    for n, w in nodes.items():
        u[n - 1] = w
    return u


_STRAIGHT_LINE_NODES = direction({n: 1.0 for n in range(4, 11)})  # the rigid shift of nodes 4-10
_STRAIGHT_LINE_NODES.setflags(write=False)
# The phase after each corrected one and its first interval (0-9 from V4): its directions are prepared ahead.
_NEXT_PHASE = {Phase.HEAT_FLUX_PEAK: (Phase.CONNECTION, 6), Phase.CONNECTION: (Phase.STRAIGHT_LINE, 5)}
# The handover translation's state between steps (:meth:`SplineProfileLaw._translate_stage`): the step that moves node
# 14 waits, then the search for less range (if asked), the straight line's rigid shift, and the searches onto a
# limitation (their node ranges, a tuple) that are left; None once done.
_TRANSLATION_AFTER_HANDOVER = "after_handover"
_TRANSLATION_START = "start"
_TRANSLATION_STRAIGHT_LINE = "straight_line"


class _NodeFourEnergy:
    """E4(D4) = V4^2/2 + g0 h(V4, D4) and its slope, from a table of the drag over altitude at V4."""

    def __init__(self, drag_model, v4: float):
        hs = np.arange(0.0, 150_000.0, 100.0)
        logd = np.log(np.maximum([drag_model.drag_mps2(v4, h) for h in hs], 1e-300))
        self._x, self._h = logd[::-1].tolist(), hs[::-1].tolist()  # ascending log-drag
        self._e0 = 0.5 * v4 * v4
        self._last: tuple[float, tuple[float, float]] | None = None

    def _altitude(self, x: float) -> float:
        """``np.interp(x, log-drag, altitude)`` with numpy's arithmetic on Python floats (the same numbers; a
        numpy call costs more than the interpolation)."""
        xs, hs = self._x, self._h
        j = bisect.bisect_right(xs, x) - 1
        if j < 0:
            return hs[0]
        if j >= len(xs) - 1 or xs[j] == x:  # at or beyond the last point, or on a point
            return hs[j]
        return (hs[j + 1] - hs[j]) / (xs[j + 1] - xs[j]) * (x - xs[j]) + hs[j]

    def __call__(self, d4: float) -> tuple[float, float]:
        if self._last is not None and self._last[0] == d4:
            return self._last[1]
        x = math.log(d4)
        h = self._altitude(x)
        eps = 1e-3
        dh = (self._altitude(x + eps) - self._altitude(x - eps)) / (2 * eps)
        out = (self._e0 + G0 * h, G0 * dh / d4)
        self._last = (d4, out)
        return out


class _SeenSamples(NamedTuple):
    """The limit samples a fixed correction direction ``u`` moves (``B u`` not zero), ascending in speed."""

    index: list[int]  # their indices among the limit samples
    rows: np.ndarray  # their basis rows
    rate: np.ndarray  # B u
    lower: np.ndarray  # the limitations there
    upper: np.ndarray


def _seen_below(seen: dict[bytes, _SeenSamples], first_changed: int) -> dict[bytes, _SeenSamples]:
    """The kept samples of the directions whose samples all lie below the limit sample ``first_changed``, from which
    on the rows change (the handover's heat-flux-peak rows above V11): their rows and limitations stay the same."""
    return {key: s for key, s in seen.items() if s.index and s.index[-1] < first_changed}


_PRE_FLIGHT: "weakref.WeakKeyDictionary[DragModel, dict]" = weakref.WeakKeyDictionary()


@dataclass(frozen=True)
class _PreFlight:
    """What the profile needs that no flight state changes (:func:`_pre_flight`)."""

    terminal: TerminalPoint
    v4: float  # Mach spline_transition_start_mach on the equidistant profile
    e4: _NodeFourEnergy
    v11_candidates: list[float]  # heat_flux_end_candidates of the corridor
    straight: object  # straight_line_spline of nodes 4-10 for the usual V11 (entry faster than every candidate)


def _pre_flight(params: GuidanceParameters, model: GuidanceModel, target: GuidanceTarget) -> _PreFlight:
    """The terminal point, V4, the node-4 energy table, V11's candidates and the straight-line splines of the
    usual V11 (the entry speed above every candidate, as any orbital entry is). Computed once per guidance
    model, target and Mach of V4 (the flights of a run and of its pre-flight sweep share them), before the first
    guidance step instead of during it (~5 ms for the first three, ~0.15 ms for the splines)."""
    c = model.corridor
    cache = _PRE_FLIGHT.setdefault(model.drag_model, {})
    key = (id(c), target.mach, target.altitude_m, params.spline_transition_start_mach)
    hit = cache.get(key)
    if hit is None or hit[0] is not c:
        term = terminal_point(model.drag_model, c, target.mach, target.altitude_m,
                              float(np.max(c.pressure_load_drag_mps2)))
        v4 = mach_speed_on_curve(model.drag_model, params.spline_transition_start_mach,
                                 lambda v: float(equidistant_drags(c, np.array([v]))[0]), 1000.0)
        candidates = heat_flux_end_candidates(c)
        straight = None  # no candidate: V11 follows the entry speed (heat_flux_end_speed), made in the build
        if candidates:
            v11 = heat_flux_end_speed(c, math.inf, candidates)
            straight = straight_line_spline(node_speeds(term.speed_mps, v4, v11, v11 + 3.0)[3:10])
        hit = cache[key] = (c, _PreFlight(term, v4, _NodeFourEnergy(model.drag_model, v4), candidates, straight))
    return hit[1]


def _heat_flux_coefficients(model: GuidanceModel) -> np.ndarray:
    """``C(V)`` of the heat load (spline_heat_load) on the corridor's speed grid, once per guidance model."""
    c = model.corridor
    cache = _PRE_FLIGHT.setdefault(model.drag_model, {})
    hit = cache.get(("heat", id(c)))
    if hit is None or hit[0] is not c:
        hit = cache[("heat", id(c))] = (c, heat_flux_coefficient(model.drag_model, c.velocity_mps))
    return hit[1]


def _uncapped_limitations(params: GuidanceParameters, model: GuidanceModel,
                          pre: _PreFlight) -> tuple[float, Limitations] | None:
    """The limitations of the usual V11 when no margin is capped (a corridor wider than the margins over the limit
    distance, as the IXV's), once per guidance model, mode and margins, before the first guidance step: the
    build takes them when its cap changes nothing (``largest_limitation_margin_mps2``): (V11, limitations), None
    without a usual V11."""
    if pre.straight is None:
        return None
    c = model.corridor
    cache = _PRE_FLIGHT.setdefault(model.drag_model, {})
    key = ("limitations", id(c), params.spline_mode, pre.terminal.speed_mps, pre.v4,
           limitation_margins_g(params.spline_mode, params))  # all they depend on, the cap being infinite
    hit = cache.get(key)
    if hit is None or hit[0] is not c:
        v11 = heat_flux_end_speed(c, math.inf, pre.v11_candidates)
        v = node_speeds(pre.terminal.speed_mps, pre.v4, v11, v11 + 3.0)  # only V11 counts with the cap given
        hit = cache[key] = (c, (v11, limitations(params.spline_mode, c, v, params, cap=math.inf)))
    return hit[1]


class SplineProfileLaw(ProfileLaw):
    """The custom spline profile (module docstring), in the mode ``params.spline_mode``."""

    first_phase = Phase.HEAT_FLUX_PEAK
    planned_by_closed_loop_flights = True  # the translation zeroes nearly every bank's handover score

    def __init__(self, params: GuidanceParameters, model: GuidanceModel, target: GuidanceTarget):
        self.params = params
        self.model = model
        self.target = target
        self.profile: SplineProfile | None = None
        self.initial_profile: SplineProfile | None = None
        self._translation: str | tuple[tuple[int, int], ...] | None = _TRANSLATION_START  # the first correction's
        self._found_samples = False  # whether this step found a fixed direction's samples (:meth:`_kept_samples`)
        self.limit_v: np.ndarray | None = None  # the limit samples, computed when needed (_fill_limit_rows)
        self.quadrature: RangeQuadrature | None = None  # the range quadrature of the node speeds (_set_speeds)
        self._range_memo: tuple | None = None
        self._pre = _pre_flight(params, model, target)
        self._uncapped = _uncapped_limitations(params, model, self._pre)
        self.e4 = self._pre.e4
        # The heat-load check (thesis L3188-L3198), on when the onboard vehicle has a heat-load limit.
        self.heat_load_limit = model.drag_model.vehicle.limits.heat_load_jpm2
        self.heat_load_check = math.isfinite(self.heat_load_limit)
        self.heat_load_flown = 0.0  # from navigation, trapezoidal over the steps
        self.heat_load_predicted = math.nan  # flown + predicted along the profile, after the step's correction
        self.heat_load_translation = 0.0  # this step's upward translation of the nodes by the check [m/s^2]
        self._heat_last: tuple[float, float] | None = None
        self._heat_partial: tuple[float, np.ndarray] | None = None  # C w on the current interval's points
        if self.heat_load_check:
            self._heat_c = _heat_flux_coefficients(model)

    # --- build -----------------------------------------------------------------------------
    def build(self, nav: NavigationState) -> None:
        p, model = self.params, self.model
        c = model.corridor
        term, v4 = self._pre.terminal, self._pre.v4
        v14 = nav.speed_mps
        v11 = heat_flux_end_speed(c, v14, self._pre.v11_candidates)
        v = node_speeds(term.speed_mps, v4, v11, v14)
        cap = limitation_margin_cap_mps2(c, v, p)
        uncapped = self._uncapped  # (V11, limitations) made before flight: the same numbers when they apply
        if uncapped is not None and v[10] == uncapped[0] and cap >= largest_limitation_margin_mps2(p.spline_mode, p):
            self.limits = uncapped[1]
        else:
            self.limits = limitations(p.spline_mode, c, v, p, cap)
        self.node4_floor = _NODE4_FLOOR * term.drag_mps2
        d = mode_node_drags(p.spline_mode, c, v, term.drag_mps2, p)
        d[3:] = np.clip(d[3:], self.limits.lower_at(v[3:]), self.limits.upper_at(v[3:]))
        d[3] = max(d[3], self.node4_floor)
        d[1:3] = 0.0  # nodes 2-3 lie on the transition line (NaN in the snapshots)
        self.d = d
        self.terminal = term
        self._set_speeds(v, quadrature=False)
        self.c = self._slope_through_node4()
        self.profile = self.initial_profile = self._snapshot()
        self._built_this_step = True  # the build's step is busy: the quadrature and the limit rows wait (pre-entry)

    def _start_at(self, speed: float, drag: float) -> None:
        """End of pre-entry: node 14 becomes the vehicle's point (thesis L2902-L2904: "the first node is
        always the drag at the current velocity"; L2256-L2282, the reshaping from (V_PE, D_PE)), so the
        profile starts where the vehicle is (about 1.4 m/s^2 at q = 478.8 Pa, far below the corridor's
        middle at the entry speed) and the range prediction includes the climb of the drag to it."""
        v = self.speeds.copy()
        v[13] = max(speed, v[12] + 1.0)
        self.d[13] = float(min(max(drag, self.limits.lower_at(v[13])), self.limits.upper_at(v[13])))  # np.clip
        self._set_speeds(v)

    def _cap_at_reachable_drag(self, nav: NavigationState) -> None:
        """The upper limitation no higher than the reachable drag from the hand-over state (thesis Fig. 90,
        :mod:`guidance_node.reachable_drag`), down to where that curve meets it or to V10: a profile above it
        cannot be flown, so the correction may not raise it there, and where the profile already lies above it may
        only lower it (:meth:`_bounds`)."""
        v, d = reachable_drag(self.model.drag_model, nav.altitude_m, nav.speed_mps, nav.flight_path_angle_rad,
                              nav.latitude_rad, nav.heading_rad, math.radians(self.params.spline_reachable_bank_deg),
                              lambda s: float(self.limits.upper_at(s)), float(self.speeds[9]))
        self.reachable_speeds_mps, self.reachable_drags_mps2 = v, d
        self.limits = self.limits.capped_above(v, d)
        if self.limit_v is not None:  # the samples and their rows are kept (only node 14 moved): new values
            self.limit_upper = self.limits.upper_at(self.limit_v)
        self._seen = {}

    def _set_speeds(self, v: np.ndarray, quadrature: bool = True) -> None:
        """New node speeds: the basis and the quadrature (``quadrature`` false, the build's: in the next pre-entry
        step, :meth:`_make_quadrature`; until then no range is predicted); the limit samples (corridor grid and
        nodes, V4 to V14) and their basis rows wait for the first bound that needs them or the next pre-entry step
        (:meth:`_fill_limit_rows`). When only node 14 moved down (the handover), whatever lies below V11 is
        unchanged and kept (the same numbers: the rows there come from the same two splines), and so are the
        limit samples: a bound looks at the samples below the vehicle's speed, which the handover's V14 is,
        so the old V14 and the grid above the new one never count again."""
        previous, seen = getattr(self, "basis", None), getattr(self, "_seen", {})
        self.speeds = v
        self.basis = SplineBasis(v, previous, self._pre.straight)
        kept = self.basis.same_below_node_11(previous) and v[13] <= previous.speeds[13]
        old_quadrature, self.quadrature = self.quadrature, None
        if quadrature:
            self._make_quadrature(old_quadrature if kept else None)
        self._directions: dict = {}
        self._seen: dict[bytes, _SeenSamples] = {}  # per fixed direction (:meth:`_bounds`)
        if kept and self.limit_v is not None:  # the rows above V11 are the new heat-flux-peak spline's: pending
            self._limit_rows_done = min(self._limit_rows_done, self._limit_above_v11)
            self._seen = _seen_below(seen, self._limit_above_v11)  # the straight line's shift keeps its samples
        else:
            self.limit_v = None

    def _make_quadrature(self, previous: RangeQuadrature | None = None) -> None:
        """The range quadrature of the basis (``previous``: :class:`RangeQuadrature`'s) and the heat-load check's
        weights on its points."""
        self.quadrature = q = RangeQuadrature(self.basis, previous)
        if self.heat_load_check:  # C(V) times the weights on the fixed quadrature points
            self._heat_partial = None
            self._heat_cw = (np.interp(q.points, self.model.corridor.velocity_mps, self._heat_c) * q.weights).ravel()

    def _fill_limit_rows(self, u: np.ndarray | None = None) -> None:
        """The limit samples (if the speeds changed) and their basis rows not computed yet (:meth:`_set_speeds`),
        unless ``u`` is given and the pending rows all lie above V11, where they are the heat-flux-peak spline's
        and see only nodes 11-14: for a u that moves none of them those zero rows bound nothing (``rows @ u`` is
        zero either way; the handover's translation of nodes 4-10)."""
        if self.limit_v is None:
            v = self.speeds
            grid = self.model.corridor.velocity_mps
            grid = grid[(grid > v[3]) & (grid < v[13])]
            limit_v = np.concatenate((grid, v[3:]))
            limit_v.sort()  # np.unique, without its Python-level wrapper
            self.limit_v = limit_v = limit_v[np.concatenate(([True], limit_v[1:] != limit_v[:-1]))]
            self._limit_v_list = limit_v.tolist()
            self._limit_above_v10 = bisect.bisect_right(self._limit_v_list, float(v[9]))  # first sample above V10
            self._limit_above_v11 = bisect.bisect_right(self._limit_v_list, float(v[10]))  # first sample above V11
            self.limit_rows, self._limit_rows_done = np.zeros((limit_v.size, NODE_COUNT)), 0
            self.limit_lower = self.limits.lower_at(limit_v)
            self.limit_upper = self.limits.upper_at(limit_v)
        done = self._limit_rows_done
        if done == self.limit_v.size or (u is not None and done >= self._limit_above_v11 and not u[10:].any()):
            return
        self.limit_rows[done:] = self.basis.rows_ascending(self.limit_v[done:])
        self._limit_rows_done = self.limit_v.size
        self._seen = _seen_below(self._seen, done)

    def _prepare_in_pre_entry(self) -> None:
        """Pre-entry's spare time (no correction): one step each, the build's deferred quadrature, its deferred limit
        rows, then the samples the straight line's rigid shift moves (the translation's first direction and the
        heat-flux-peak phase's first parameter), which the handover's node-14 move keeps (:func:`_seen_below`)."""
        if self.quadrature is None:
            self._make_quadrature()
        elif self.limit_v is None or self._limit_rows_done < self.limit_v.size:
            self._fill_limit_rows()
        else:
            self._kept_samples(_STRAIGHT_LINE_NODES)

    def _snapshot(self) -> SplineProfile:
        drags = self.d.tolist()
        drags[1] = drags[2] = math.nan
        return SplineProfile(tuple(self.speeds.tolist()), tuple(drags), self.c, self.terminal, self.params.spline_mode)

    def _slope_through_node4(self) -> float:
        t = self.terminal
        e4, _ = self.e4(self.d[3])
        slope = (self.d[3] - t.drag_mps2) / (e4 - t.energy_jpkg)
        return clamp(slope, self.params.transition_slope_min, self.params.transition_slope_max)

    # --- the interface ---------------------------------------------------------------------
    def next_phase(self, phase: Phase, nav: NavigationState) -> Phase:
        v, s = nav.speed_mps, self.speeds
        if phase == Phase.HEAT_FLUX_PEAK and v <= s[10]:
            phase = Phase.CONNECTION
        if phase == Phase.CONNECTION and v <= s[9]:
            phase = Phase.STRAIGHT_LINE
        if phase == Phase.STRAIGHT_LINE and v <= s[3]:
            phase = Phase.TRANSITION
        return phase

    def prepare(self, previous: Phase, phase: Phase, nav: NavigationState, energy: float) -> None:
        p, t, speed = self.params, self.terminal, nav.speed_mps
        if self.heat_load_check:
            self._integrate_heat_load(nav)
        if previous == Phase.PRE_ENTRY and phase != Phase.PRE_ENTRY:
            self._start_at(speed, nav.drag_mps2)
            self._translation = _TRANSLATION_AFTER_HANDOVER
            if p.spline_reachable_bank_deg > 0.0:
                self._cap_at_reachable_drag(nav)
        elif phase == Phase.PRE_ENTRY and not self._built_this_step:
            self._prepare_in_pre_entry()
        self._built_this_step = False
        if phase == Phase.TRANSITION and previous != Phase.TRANSITION:
            slope = (self.d[3] - t.drag_mps2) / max(energy - t.energy_jpkg, 1.0)
            self.c = clamp(slope, p.transition_slope_min, self._slope_max(speed))
        elif phase != Phase.TRANSITION:
            self.c = self._slope_through_node4()
        if self.heat_load_check and phase == Phase.PRE_ENTRY and self.quadrature is not None:
            self.heat_load_predicted = self.heat_load_flown + self._heat_load_to_go(self.d, speed, energy)[0]
        self.profile = self._snapshot()

    def predict_range(self, speed: float, energy: float) -> float:
        if self.quadrature is None:  # the build's step (:meth:`_set_speeds`)
            return math.nan
        if speed <= self.speeds[3]:
            t = self.terminal
            return transition_range_m(energy, t.energy_jpkg, t.drag_mps2, self.c)
        return self._range(self.d, speed)[0]

    def correct(self, phase: Phase, speed: float, energy: float, range_to_go: float) -> None:
        self._found_samples = False
        if phase == Phase.TRANSITION:
            self._correct_transition(energy, speed, range_to_go)
        elif self._translate_stage(speed, range_to_go):  # the handover translation, one Newton search per step
            self._found_samples = True  # a busy step
        else:
            p = self.params
            gain, err_max, step_max = {
                Phase.HEAT_FLUX_PEAK: (p.spline_heat_flux_peak_gain, p.spline_heat_flux_peak_range_error_max_m,
                                       p.spline_heat_flux_peak_step_max_mps2),
                Phase.CONNECTION: (p.spline_connection_gain, p.spline_connection_range_error_max_m,
                                   p.spline_connection_step_max_mps2),
                Phase.STRAIGHT_LINE: (p.spline_straight_line_gain, p.spline_straight_line_range_error_max_m,
                                      p.spline_straight_line_step_max_mps2),
            }[phase]
            self._correct_groups(self.groups(phase, speed), speed, range_to_go, gain, err_max, step_max)
        if self.heat_load_check:  # translating only after the handover translation (its stages would undo it)
            self._check_heat_load(phase, speed, energy, translate=self._translation is None)
        if phase in _NEXT_PHASE and not self._found_samples:  # a step with time to spare
            self._prepare_next_phase(phase)
        if phase != Phase.TRANSITION:
            self.c = self._slope_through_node4()
        self.profile = self._snapshot()

    def evaluate(self, phase: Phase, speed: float, energy: float) -> float:
        if phase == Phase.TRANSITION:
            t = self.terminal
            return t.drag_mps2 + self.c * (energy - t.energy_jpkg)
        return float(self.basis.row(min(speed, self.speeds[13])) @ self.d)

    def set_terminal_drag(self, drag_mps2: float) -> None:
        self.terminal = self.terminal.with_drag(drag_mps2)

    def shared_parameters(self, params: GuidanceParameters) -> GuidanceParameters:
        """The shared logic with the spline's own end of pre-entry on a climb, cross-range deadband at high speed,
        narrowing of it with the sensed L/D, corridor guard and deadbands narrowed by the lateral authority (their
        parameters' sources)."""
        return replace(params, lateral_crossrange_deadband_high_speed_km=
                       params.spline_lateral_crossrange_deadband_high_speed_km,
                       lateral_crossrange_deadband_lift_gain=params.spline_lateral_crossrange_deadband_lift_gain,
                       pre_entry_climb_exit_flight_path_angle_deg=
                       params.spline_pre_entry_climb_exit_flight_path_angle_deg,
                       corridor_guard_horizon_s=params.spline_corridor_guard_horizon_s,
                       lateral_authority_reference=params.spline_lateral_authority_reference)

    def ending_pre_entry_at_pull_out(self, params: GuidanceParameters) -> GuidanceParameters:
        return replace(super().ending_pre_entry_at_pull_out(params),
                       spline_pre_entry_climb_exit_flight_path_angle_deg=0.0)

    def status_values(self) -> tuple[tuple[str, float], ...]:
        pr = self.profile
        drags = pr.drags_mps2
        t = pr.terminal
        values = (tuple(zip(_SPEED_KEYS, pr.speeds_mps)) + tuple(zip(_DRAG_KEYS, drags[:1] + drags[3:]))
                  + (("transition_slope", pr.transition_slope), ("terminal_drag_mps2", t.drag_mps2),
                     ("terminal_speed_mps", t.speed_mps), ("terminal_altitude_m", t.altitude_m)))
        if self.heat_load_check:
            values += tuple(zip(_HEAT_LOAD_KEYS, (self.heat_load_limit, self.heat_load_flown,
                                                  self.heat_load_predicted, self.heat_load_translation)))
        return values

    # --- range and its derivatives ---------------------------------------------------------
    def _range(self, d: np.ndarray, speed: float, part=None) -> tuple[float, np.ndarray, np.ndarray]:
        """(R_pred, range per interval of nodes 4-14 then the transition's, dR/dd) from ``speed``."""
        key = (speed, d.tobytes())
        if self._range_memo is not None and self._range_memo[0] == key:
            return self._range_memo[1]
        speed = min(speed, self.speeds[13])
        per, grad = self.quadrature.ranges(d, speed, part)  # per: 10 intervals and a slot for the transition
        r_t, dr_t = self._transition_range(d[3])
        grad[3] += dr_t
        r = float(_SUM(per)) + r_t
        per[10] = r_t
        result = (r, per, grad)
        self._range_memo = (key, result)
        return result

    def _transition_range(self, d4: float) -> tuple[float, float]:
        """(R_T, dR_T/dD4) of the transition from node 4 at drag ``d4`` (eq. 90, E4 moving with D4)."""
        t = self.terminal
        e4, de4 = self.e4(d4)
        return transition_range_and_derivative(d4, e4, de4, t.drag_mps2, t.energy_jpkg)

    # --- correction ------------------------------------------------------------------------
    def groups(self, phase: Phase, speed: float) -> list[tuple[np.ndarray, tuple[int, ...]]]:
        """The correction parameters of a phase at this speed: (direction u, its intervals 0-9), in order.

        A segment's known term moves the segment's node away from the flown part (H1: node 11, H2:
        node 12, H3: node 13; S_i: node 4 + i; the connection: nodes 11 then 10): one node per
        parameter, so that a part of the profile resting on a limitation blocks only its neighbours.
        """
        k = self.quadrature.interval_of(min(speed, self.speeds[13]))
        key = (phase, k)
        if key not in self._directions:  # they depend on the node speeds only (reset with them)
            self._directions[key] = self._groups(phase, k)
        return self._directions[key]

    def _groups(self, phase: Phase, k: int) -> list[tuple[np.ndarray, tuple[int, ...]]]:
        """:meth:`groups` in interval k."""
        if phase == Phase.HEAT_FLUX_PEAK:
            out = [(_STRAIGHT_LINE_NODES, tuple(range(6)))]
            for i, seg in enumerate((7, 8, 9)):  # H1, H2, H3 (nodes 11-12, 12-13, 13-14)
                if seg <= k:
                    out.append((direction({11 + i: 1.0}), (seg,)))
            return out
        if phase == Phase.CONNECTION:
            v = self.speeds
            f8, f9 = ((v[7] - v[6]) / (v[9] - v[6]), (v[8] - v[6]) / (v[9] - v[6]))
            s13 = direction({4: 1.0, 5: 1.0, 6: 1.0, 7: 1.0, 8: 1.0 - f8, 9: 1.0 - f9})
            return [(s13, (0, 1, 2)), (direction({11: 1.0}), (6,)), (direction({10: 1.0}), (6,))]
        return [(direction({4 + i: 1.0}), (i,)) for i in range(min(k, 5) + 1)]

    def _bounds(self, u: np.ndarray, speed: float, keep: bool = False) -> tuple[float, float]:
        """Range of the shift along u keeping the profile to be flown (V4 to V) within the limitations
        (eqs. 96-97 on every limit sample, not only the segment ends) and nodes 11-14 in order. A sample
        already outside (the limitations move with the speed grid), or a pair out of order, may only be brought
        back: zero is always allowed.

        A sample whose basis row does not see u (``rows @ u`` zero) bounds nothing, and each row's product
        is its own: the heat-flux-peak rows the handover leaves pending (zero) are such samples for a u that
        moves none of nodes 11-14, so they are filled in only before the first u that does
        (:meth:`_fill_limit_rows`).

        ``keep``: u is one of the phases' fixed directions (:meth:`groups`, the heat-load check's), used again in
        later steps: the samples it moves are kept (:meth:`_samples_seen_by`) instead of found each time."""
        self._fill_limit_rows(u)
        m = bisect.bisect_right(self._limit_v_list, speed)
        if not keep:  # a direction of this step only (the translation's, the move toward a limitation)
            i, m = self._samples_on_splines_of(u, m)
            rows = self.limit_rows[i:m]
            dd = rows @ self.d
            b = rows @ u
            b = np.where(np.abs(b) > 1e-9, b, math.nan)  # a sample u does not move: NaN, which fmin/fmax skip
            lo = np.minimum(self.limit_lower[i:m] - dd, 0.0) / b  # the shift to the lower limitation,
            hi = np.maximum(self.limit_upper[i:m] - dd, 0.0) / b  # the upper one (signed as b)
            # Of the two, the one >= 0 bounds the shift above and the one <= 0 below (as the sign of b picks them).
            d_max = float(_FMIN(np.fmax(lo, hi), initial=math.inf))
            d_min = float(_FMAX(np.fmin(lo, hi), initial=-math.inf))
            return self._ordered_bounds(u, d_min, d_max)
        s = self._kept_samples(u)  # a fixed one: the samples it moves, kept
        n = bisect.bisect_left(s.index, m)  # those below the speed
        dd, b = s.rows[:n] @ self.d, s.rate[:n]
        lo = np.minimum(s.lower[:n] - dd, 0.0) / b
        hi = np.maximum(s.upper[:n] - dd, 0.0) / b
        # Of the two, the one >= 0 bounds the shift above and the one <= 0 below (as the sign of b picks them).
        return self._ordered_bounds(u, float(_MAX(np.minimum(lo, hi), initial=-math.inf)),
                                    float(_MIN(np.maximum(lo, hi), initial=math.inf)))

    def _samples_on_splines_of(self, u: np.ndarray, m: int) -> tuple[int, int]:
        """The run [i, j) of the first m limit samples that lie on a phase spline through a node u moves: the rows
        of the others are zero at u's nodes, so u moves none of them (the splines' node columns, ``cols``: straight
        line nodes 4-10, samples V4-V10; connection nodes 9-12, (V10, V11]; heat-flux peak nodes 11-14, above V11)."""
        moved = np.flatnonzero(u)
        if not moved.size:
            return 0, 0
        first, last = int(moved[0]), int(moved[-1])  # 0-based node indices
        b = self.basis
        above_v10, above_v11 = self._limit_above_v10, self._limit_above_v11
        i = 0 if first < b.straight.cols.stop else above_v10 if first < b.connection.cols.stop else above_v11
        if last >= b.heat_flux_peak.cols.start:
            return i, m
        return i, min(m, above_v11 if last >= b.connection.cols.start else above_v10)

    def _ordered_bounds(self, u: np.ndarray, d_min: float, d_max: float) -> tuple[float, float]:
        """The shift's range (d_min, d_max) along u within the limitations, narrowed to keep nodes 11-14 in order
        and node 4 above its floor (:meth:`_bounds`)."""
        # Nodes 11-14 keep the drag non-decreasing as the speed falls (node k >= node k + 1): a drop would ask the
        # vehicle to climb at near-orbital speed right after diving onto the node above it. A pair already out of
        # order may only be brought back.
        d, w = self.d[10:14].tolist(), u[10:14].tolist()  # three pairs: Python floats, not numpy calls
        for k in range(3):
            gu = w[k] - w[k + 1]
            if gu < -1e-9:
                d_max = min(d_max, max(d[k] - d[k + 1], 0.0) / -gu)
            elif gu > 1e-9:
                d_min = max(d_min, -max(d[k] - d[k + 1], 0.0) / gu)
        if u[3] > 0.0:
            d_min = max(d_min, min(0.0, (self.node4_floor - self.d[3]) / u[3]))
        return d_min, d_max

    def _kept_samples(self, u: np.ndarray) -> "_SeenSamples":
        """:meth:`_samples_seen_by` of the fixed direction u, found once and kept until its samples, their rows or the
        limitations change."""
        key = u.tobytes()  # by value: a deep copy of the law (the plan's candidate flights) finds them too
        s = self._seen.get(key)
        if s is None:
            s = self._seen[key] = self._samples_seen_by(u)
            self._found_samples = True
        return s

    def _prepare_next_phase(self, phase: Phase) -> None:
        """Find the kept samples of one of the next phase's fixed directions not found yet (at its first interval),
        so that the step entering it does not find them all at once (six of them entering the straight line)."""
        key = _NEXT_PHASE[phase]
        if key not in self._directions:
            self._directions[key] = self._groups(*key)
        for u, _ in self._directions[key]:
            if u.tobytes() not in self._seen:
                self._fill_limit_rows(u)
                self._kept_samples(u)
                return

    def _samples_seen_by(self, u: np.ndarray) -> "_SeenSamples":
        """The limit samples whose basis row sees the fixed direction u (:meth:`_bounds`), with what a bound needs
        of them; kept until the samples, their rows or the limitations change (new node speeds, rows filled, the
        upper limitation capped: :meth:`_set_speeds`, :meth:`_fill_limit_rows`, :meth:`_cap_at_reachable_drag`;
        through the first two a direction whose samples all lie below the changed rows keeps them,
        :func:`_seen_below`)."""
        b = self.limit_rows @ u
        i = np.flatnonzero(np.abs(b) > 1e-9)
        return _SeenSamples(i.tolist(), self.limit_rows[i], b[i], self.limit_lower[i], self.limit_upper[i])

    def _correct_groups(self, groups, speed: float, range_to_go: float, gain: float, err_max: float,
                        step_max: float) -> None:
        part = self.quadrature.partial(min(speed, self.speeds[13]))
        for u, intervals in groups:
            r, per, grad = self._range(self.d, speed, part)
            sens = float(grad @ u)
            if not sens < 0.0:
                continue
            per_list = per.tolist()
            share = sum(per_list[i] for i in intervals) / r  # numpy's sum of under 8 terms: in order
            dr = share * gain * clamp(range_to_go - r, -err_max, err_max)
            lo, hi = self._bounds(u, speed, keep=True)
            wanted = clamp(dr / sens, -step_max, step_max)
            step = clamp(wanted, lo, hi)
            if step != 0.0:
                self.d = self.d + step * u
            if step != wanted and np.count_nonzero(u) > 1:
                self._toward_limitation(u, (wanted - step) * sens, speed, part, step_max)

    def _toward_limitation(self, u: np.ndarray, dr: float, speed: float, part, step_max: float) -> None:
        """The rest ``dr`` of a rigid group's range change that a limitation blocked: the group's nodes move
        toward the limitation on that side, each in proportion to its distance to it (a node on it stays), no
        node by more than ``step_max``. All of them, also a node whose move alone acts against the range (with
        not-a-knot splines raising node 9 bends the connection down): the step is sized on their sum. Leaving
        such a node out of one direction only ratchets it: each cycle of a rigid shift up and this move down
        left node 9 higher, a hump the vehicle overshot near the ceiling at low speed."""
        _, _, grad = self._range(self.d, speed, part)
        w = self._limitation_at_nodes(dr > 0.0) - self.d
        w = np.where(u != 0.0, w, 0.0)
        sens, reach = float(grad @ w), float(np.max(np.abs(w)))
        if not abs(sens) > 0.0 or not reach > 0.0:
            return
        lo, hi = self._bounds(w, speed)
        step = clamp(clamp(dr / sens, 0.0, min(1.0, step_max / reach)), lo, hi)
        if step > 0.0:
            self.d = self.d + step * w

    def _translate_stage(self, speed: float, range_to_go: float) -> bool:
        """Stage 1 of thesis 4.5: the straight-line nodes 4-10 shifted rigidly to zero the range error; then,
        if they reach a limitation first, the rest of the error by moving nodes toward the limitation on the
        side that removes it, each node in proportion to its distance to it (so they reach it together; a
        node on it stays): toward the lower limitation (more range) first the straight-line nodes 4-10, so the
        straight line takes the limitation's shape instead of keeping the mode's above it (the equidistant
        one's hump at node 7, which the vehicle overshot near the ceiling at low speed); then the heat-flux-peak
        nodes 11-13; then, if a limitation still stops them (a curve resting on it at node 10, the shallow
        modes), nodes 4-13 together. Toward the upper limitation 11-13, then 4-13.

        Less range (a near target, or a vehicle that flew a long pre-entry): the heat-flux-peak nodes 11-13 move
        toward the upper limitation first, before the straight line's shift. The range is cheapest to remove at
        high speed (dR/dD ~ V/D^2), and a straight line lifted onto its upper limitation (about 3 g) at the hand-over
        leaves no drag in reserve for what the flight loses later: each bank reversal there passes through wings
        level at 25-30 m/s^2 and costs 10-40 km that no correction can take back (ixv_short_range, 100 dispersed
        runs, seed 11: 83 in spec before, 97 after).

        The thesis shifts nodes 4-9 before flight (by simulation, the transition rebuilt to the new
        node 4); here in the first closed-loop steps, by Newton on the predicted range (node 10 moves
        with them, so the connection keeps its shape): one Newton search per step, from that step's speed and range
        to go, after the handover's step (which moves node 14). The command does not wait for it: at the handover
        the reference is node 14, the vehicle's point, whatever the translation does, and the next few seconds fly
        the first spline interval, which only the last searches move (a heat-flux-peak search first only for less
        range). A handover below node 13 (node 14 then lies 1 m/s above it, not at the vehicle) translates at once.
        A far-from-ceiling profile and a far target leave 1000 km or more after stage 1, which the heat-flux-peak
        correction used to chase into a skip.

        Returns whether the step was the translation's; False once it is done (the step is then the phase's
        correction).
        """
        state = self._translation
        if state is None:
            return False
        if state == _TRANSLATION_AFTER_HANDOVER:
            self._translation = _TRANSLATION_START
            if speed < self.speeds[13]:  # a handover below node 13 (V14 = V13 + 1): this step flies what it moves
                while self._translate_stage(speed, range_to_go):
                    pass
            return True
        part = self.quadrature.partial(min(speed, self.speeds[13]))
        if state == _TRANSLATION_START:
            self._translation = _TRANSLATION_STRAIGHT_LINE
            if range_to_go < self._range(self.d, speed, part)[0]:  # less range: nodes 11-13 up first
                self._newton_along(self._onto_limitation(False, 10, 13), speed, range_to_go, part)
                return True
            state = _TRANSLATION_STRAIGHT_LINE
        if state == _TRANSLATION_STRAIGHT_LINE:
            r = self._newton_along(_STRAIGHT_LINE_NODES, speed, range_to_go, part, keep=True)  # a fixed direction
            # Toward the lower limitation the straight line goes onto it first (nodes 4-10, index 3-9), so that it
            # takes the limitation's shape instead of keeping the mode's hump above it at low speed.
            self._translation = ((3, 10), (10, 13), (3, 13)) if range_to_go > r else ((10, 13), (3, 13))
            return True
        r = self._range(self.d, speed, part)[0]
        if not state or abs(range_to_go - r) < _TRANSLATION_TOLERANCE_M:
            self._translation = None
            return False
        (first, end), self._translation = state[0], state[1:]  # node indices [first, end)
        self._newton_along(self._onto_limitation(range_to_go > r, first, end), speed, range_to_go, part)
        return True

    def _onto_limitation(self, more_range: bool, first: int, end: int) -> np.ndarray:
        """The direction that moves nodes [first, end) (0-based) onto the limitation on the side of ``more_range``
        (:meth:`_limitation_at_nodes`) at a shift of 1, the other nodes not at all."""
        u = np.zeros(NODE_COUNT)
        u[first:end] = (self._limitation_at_nodes(more_range) - self.d)[first:end]
        return u

    def _limitation_at_nodes(self, more_range: bool) -> np.ndarray:
        """The limitation at the node speeds on the side that lengthens (``more_range``: the lower) or shortens
        the range."""
        return self.limits.lower_at(self.speeds) if more_range else self.limits.upper_at(self.speeds)

    def _newton_along(self, u: np.ndarray, speed: float, range_to_go: float, part, keep: bool = False) -> float:
        """Move the nodes along u, within the limitations, until the predicted range is the range to go: Newton
        on 1/R(s), nearly linear in the shift s where R (an integral of 1/D) is not (Newton on R overshoots a
        shift that lowers the drag: 5-6 iterations against 2-3). Returns the predicted range of the result."""
        lo, hi = self._bounds(u, speed, keep)
        base, shift = self.d.copy(), 0.0
        along = self.quadrature.along(base, u, min(speed, self.speeds[13]), part)

        def range_and_slope(s: float) -> tuple[float, float]:
            r, sens = along(s)
            r_t, dr_t = self._transition_range(float(base[3] + s * u[3]))
            return r + r_t, sens + dr_t * float(u[3])

        r, sens = range_and_slope(shift)
        for _ in range(self.params.spline_translate_iterations):
            if abs(range_to_go - r) < _TRANSLATION_TOLERANCE_M or not abs(sens) > 0.0:
                break
            new = clamp(shift + (range_to_go - r) / sens * (r / range_to_go), lo, hi)
            if new == shift:  # held at a limitation: the next iterations would evaluate the same profile
                break
            shift = new
            r, sens = range_and_slope(shift)
        self.d = base + shift * u
        return r

    # --- heat load (thesis L3188-L3198; the models in spline_heat_load) -------------------------
    def _integrate_heat_load(self, nav: NavigationState) -> None:
        """The flown heat load: the navigated heat flux integrated over the steps (trapezoidal)."""
        rn = self.model.drag_model.vehicle.nose_radius_m
        q = navigated_heat_flux_wpm2(nav.dynamic_pressure_pa, nav.speed_mps, rn)
        if self._heat_last is not None:
            t0, q0 = self._heat_last
            self.heat_load_flown += 0.5 * (q0 + q) * (nav.time_s - t0)
        self._heat_last = (nav.time_s, q)
        self._altitude = nav.altitude_m

    def _transition_heat_load_below_node4(self, d4: float) -> float:
        """``Q_T`` of the transition from node 4 (drag d4, its energy and altitude from the E4 table) to the
        terminal point, on the slope through node 4 (as :meth:`_slope_through_node4`)."""
        t, p = self.terminal, self.params
        e4, _ = self.e4(d4)
        slope = clamp((d4 - t.drag_mps2) / (e4 - t.energy_jpkg), p.transition_slope_min, p.transition_slope_max)
        v4 = self.speeds[3]
        return transition_heat_load(t.energy_jpkg, t.altitude_m, e4, (e4 - 0.5 * v4 * v4) / G0, t.drag_mps2,
                                    t.energy_jpkg, slope, self.model.corridor.velocity_mps, self._heat_c)

    def _heat_load_to_go(self, d: np.ndarray, speed: float, energy: float) -> tuple[float, float]:
        """(heat load from this state to the terminal point along the profile ``d``, its derivative for the
        nodes 4-14 shifted up together, the spline phases'); in the transition from the vehicle's energy and
        altitude."""
        t = self.terminal
        grid_v = self.model.corridor.velocity_mps
        if speed <= self.speeds[3]:
            return transition_heat_load(t.energy_jpkg, t.altitude_m, energy, self._altitude, t.drag_mps2,
                                        t.energy_jpkg, self.c, grid_v, self._heat_c), 0.0
        speed = min(speed, self.speeds[13])
        q = self.quadrature
        part = q.partial(speed)
        k, rows_p = part.k, part.rows
        n = k * rows_p.shape[0]
        q_s, dq_s = spline_heat_load(self._heat_cw[:n], q._rows_flat[:n] @ d)
        if self._heat_partial is None or self._heat_partial[0] != speed:
            pts, w = q.partial_points(speed)
            self._heat_partial = (speed, np.interp(pts, grid_v, self._heat_c) * w)
        q_p, dq_p = spline_heat_load(self._heat_partial[1], rows_p @ d)
        # The transition's share (~1 %) moves with node 4 too; its derivative is left out (Newton converges).
        return q_s + q_p + self._transition_heat_load_below_node4(d[3]), dq_s + dq_p

    def _check_heat_load(self, phase: Phase, speed: float, energy: float, translate: bool = True) -> None:
        """The heat-load check (thesis L3192-L3198): if the flown plus the predicted heat load exceeds the
        limit less ``spline_heat_load_margin``, every node 4-14 is translated up by the same amount (more
        drag, less heat load), by Newton on the prediction, within the limitations (the part still to be
        flown). In the transition, and with ``translate`` false, it is only predicted (its slope c is the range's
        last control)."""
        target = self.heat_load_limit * (1.0 - self.params.spline_heat_load_margin)
        flown = self.heat_load_flown
        q, dq = self._heat_load_to_go(self.d, speed, energy)
        self.heat_load_translation = 0.0
        if translate and phase != Phase.TRANSITION and flown + q > target and dq < 0.0:
            u = self._heat_load_direction
            row = self.basis.row(min(speed, self.speeds[13]))  # the profile at the vehicle's speed, too
            room = max(float(self.limits.upper_at(speed) - row @ self.d), 0.0) / max(float(row @ u), 1e-9)
            hi = max(min(self._bounds(u, speed, keep=True)[1], room), 0.0)
            base, shift = self.d, 0.0
            for _ in range(_HEAT_LOAD_ITERATIONS):
                shift = clamp(shift + (target - flown - q) / dq, 0.0, hi)
                q, dq = self._heat_load_to_go(base + shift * u, speed, energy)
                if abs(flown + q - target) < _HEAT_LOAD_TOLERANCE * self.heat_load_limit or shift == hi \
                        or not dq < 0.0:
                    break
            self.d = base + shift * u
            self.heat_load_translation = shift
        self.heat_load_predicted = flown + q

    _heat_load_direction = direction({n: 1.0 for n in range(4, 15)})

    def _slope_max(self, speed: float) -> float:
        p = self.params
        margin = float(self.limits.upper_at(speed) - np.interp(speed, self.model.corridor.velocity_mps,
                                                               self.model.corridor.upper_drag_mps2))
        return transition_slope_bounds(self.model.corridor, self.terminal, speed, -margin,
                                       p.transition_slope_min, p.transition_slope_max)[1]

    def _correct_transition(self, energy: float, speed: float, range_to_go: float) -> None:
        """Thesis 4.5, transition: as ch. 3 (Fig. 54): c from the range error, c_min <= c <= c_max(V)."""
        p, t = self.params, self.terminal
        dr = p.spline_transition_gain * (range_to_go - transition_range_m(energy, t.energy_jpkg, t.drag_mps2, self.c))
        sens = transition_range_derivative(energy, t.energy_jpkg, t.drag_mps2, self.c)
        if sens < 0.0:
            step = clamp(dr / sens, -p.spline_transition_slope_step_max, p.spline_transition_slope_step_max)
            self.c = clamp(self.c + step, p.transition_slope_min, self._slope_max(speed))


def initial_spline_profile(params: GuidanceParameters, model: GuidanceModel, target: GuidanceTarget,
                           entry_speed_mps: float) -> SplineProfileLaw:
    """A law with its initial profile built for this entry speed (ground tools, plots)."""
    law = SplineProfileLaw(params, model, target)
    law.build(NavigationState(0.0, 0.0, 0.0, 0.0, entry_speed_mps, 0.0, 0.0, 0.0, 0.0))
    law._make_quadrature()
    return law
