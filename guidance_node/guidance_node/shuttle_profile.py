"""The Shuttle-style profile (thesis ch. 3) as a :class:`~guidance_node.profile_law.ProfileLaw`.

==============  ======================================  =========================================
phase           entered when                            corrected each step
==============  ======================================  =========================================
heat_rate       q >= 478.8 Pa                           D0 (bounded), then C1 (|dC1| <= 0.4); V2;
                                                        at its first step, repeated without the C1
                                                        step limit until R_pred = R_togo
constant_drag   V <= V2 + 300 m/s                       D0 (|dD0| per step bounded)
transition      V <= V3 = 2000 m/s                      c (|dc| per step bounded, c_min..c_max(V))
==============  ======================================  =========================================

Range error ``dR = k (R_togo - R_pred)``: R_togo is the great-circle range from the navigated
position to the target (thesis eq. 76), R_pred the closed-form range of the reference from the
current state to the terminal point (thesis Table 20). A constant term k_i of a segment is
corrected with ``dk = dR / (dR/dk)`` (thesis eq. 80-82); every ``dR/dk`` is negative, so a
target too far lowers the drag. Bounds keep the corrected segment inside the corridor (thesis
Fig. 48-50, evaluated on the corridor grid over the rest of the segment). At the first closed-loop step
the heat-rate correction is repeated without its per-step C1 limit until the predicted range is the range
to go (issue 13's "first profile from the range to go"): the initial mid-corridor profile is 800-1600 km
off at the end of pre-entry whatever the bank, and the flight no longer starts by absorbing that over
its first 4-6 steps. The pre-entry sweep's score, the initial profile's error there, is unchanged.
From the handover the flown reference is ``min(curve, D_ho + k (V_ho - V))``, the sensed drag at the handover
rising by ``k = heat_rate_handover_drag_rise_per_mps`` per m/s of speed lost (the footprint's steep-profile rise
limit): a steep entry (-2 deg at the handover, high-latitude north- and southward flights) drags up fast by
itself, and a curve 2-3 m/s^2 above the sensed drag held the bank down until the drag passed it, too late: the
pull-out peaked over the heat-flux limit at every pre-entry bank (issue 13, the band's near edge). The correction
and the range prediction keep the curve; the ramp meets it within ~100 m/s of the handover.
The profile's curves:
:mod:`guidance_node.reference_profile`; its ranges: :mod:`guidance_node.range_prediction`; its
bounds: :mod:`guidance_node.profile_bounds`.
"""

from __future__ import annotations

import math

from reentry_common.topics import GuidancePhase as Phase

from .guidance_model import GuidanceModel, GuidanceTarget
from .navigation_state import NavigationState
from .parameters import GuidanceParameters
from .profile_bounds import clamp, constant_drag_bounds, heat_rate_c1_bounds, transition_slope_bounds
from .profile_law import ProfileLaw
from .range_prediction import (
    constant_drag_range_derivative,
    quadratic_range_derivative_c1,
    transition_range_derivative,
)
from .reference_profile import ReferenceProfile, build_reference_profile, heat_rate_junction_speed

__all__ = ["ShuttleProfileLaw"]

_HANDOVER_ITERATIONS = 8  # repetitions of the heat-rate correction at the first closed-loop step
_HANDOVER_TOLERANCE_M = 50.0  # ... until the predicted range is this close to the range to go


class ShuttleProfileLaw(ProfileLaw):
    """Heat-rate quadratic, constant drag and energy-linear transition, corrected per phase."""

    first_phase = Phase.HEAT_RATE

    def __init__(self, params: GuidanceParameters, model: GuidanceModel, target: GuidanceTarget):
        self.params = params
        self.model = model
        self.target = target
        self.profile: ReferenceProfile | None = None
        self.initial_profile: ReferenceProfile | None = None
        self._e3_cache: tuple[float, float] | None = None
        self._solved_at_handover = False
        self._handover: tuple[float, float] | None = None  # (speed, sensed drag) at the first closed-loop step

    # --- the interface ---------------------------------------------------------------------
    def build(self, nav: NavigationState) -> None:
        p, model = self.params, self.model
        self.profile = build_reference_profile(
            p, model.drag_model, model.corridor, nav.speed_mps, self.target.mach, self.target.altitude_m
        )
        self.initial_profile = self.profile

    def next_phase(self, phase: Phase, nav: NavigationState) -> Phase:
        p, profile = self.params, self.profile
        v2 = profile.heat_rate_junction_speed_mps
        if phase == Phase.HEAT_RATE and nav.speed_mps <= v2 + p.heat_rate_switch_margin_mps:
            phase = Phase.CONSTANT_DRAG
        if phase == Phase.CONSTANT_DRAG and nav.speed_mps <= profile.constant_drag_end_speed_mps:
            phase = Phase.TRANSITION
        return phase

    def prepare(self, previous: Phase, phase: Phase, nav: NavigationState, energy: float) -> None:
        p, profile, speed = self.params, self.profile, nav.speed_mps
        if phase == Phase.TRANSITION and previous != Phase.TRANSITION:
            # Start the transition where the vehicle is: the line through (E, D0) and the end (eq. 75).
            t = profile.terminal
            slope = (profile.constant_drag_mps2 - t.drag_mps2) / max(energy - t.energy_jpkg, 1.0)
            profile = profile.replace(
                transition_slope=clamp(slope, p.transition_slope_min, self._slope_max(profile, speed)))
        elif phase != Phase.TRANSITION:
            profile = self._with_transition_through_d0(profile)
        if previous == Phase.PRE_ENTRY and phase != Phase.PRE_ENTRY:
            self._handover = (speed, nav.drag_mps2)
        self.profile = profile

    def predict_range(self, speed: float, energy: float) -> float:
        return self._predicted_range(self.profile, speed, energy)

    def correct(self, phase: Phase, speed: float, energy: float, range_to_go: float) -> None:
        if phase == Phase.HEAT_RATE and not self._solved_at_handover:
            self._solved_at_handover = True
            self.profile = self._solve_heat_rate(self.profile, speed, energy, range_to_go)
        elif phase == Phase.HEAT_RATE:
            self.profile = self._correct_heat_rate(self.profile, speed, energy, range_to_go)
        elif phase == Phase.CONSTANT_DRAG:
            self.profile = self._correct_constant_drag(self.profile, speed, energy, range_to_go)
        elif phase == Phase.TRANSITION:
            self.profile = self._correct_transition(self.profile, speed, energy, range_to_go)

    def evaluate(self, phase: Phase, speed: float, energy: float) -> float:
        profile = self.profile
        if phase == Phase.TRANSITION:
            return profile.transition_drag_mps2(energy)
        # Heat-rate and constant-drag phases fly the same curve: Q(V) above the junction V2, D0
        # below it, continuous at V2 (Q(V2) = D0). The constant-drag phase starts at V2 + 300 m/s
        # (the corrected term changes from C1 to D0 there), not the reference.
        drag = profile.heat_rate_drag_mps2(speed) if speed > profile.heat_rate_junction_speed_mps \
            else profile.constant_drag_mps2
        rise = self.params.heat_rate_handover_drag_rise_per_mps
        if rise > 0.0 and self._handover is not None:
            # A steep handover: the drag climbs fast by itself; a reference far above it holds the bank down
            # until the drag passes it, too late to pull out under the heat-flux limit.
            v_ho, d_ho = self._handover
            drag = min(drag, d_ho + rise * max(0.0, v_ho - speed))
        return drag

    def set_terminal_drag(self, drag_mps2: float) -> None:
        self.profile = self.profile.replace(terminal=self.profile.terminal.with_drag(drag_mps2))

    def status_values(self) -> tuple[tuple[str, float], ...]:
        p = self.profile
        return (
            ("c1_mps2", p.c1), ("c2", p.c2), ("c3", p.c3), ("constant_drag_mps2", p.constant_drag_mps2),
            ("heat_rate_junction_speed_mps", p.heat_rate_junction_speed_mps),
            ("constant_drag_end_speed_mps", p.constant_drag_end_speed_mps),
            ("transition_slope", p.transition_slope), ("terminal_drag_mps2", p.terminal.drag_mps2),
            ("terminal_speed_mps", p.terminal.speed_mps), ("terminal_altitude_m", p.terminal.altitude_m))

    # --- profile helpers -------------------------------------------------------------------
    def _e3(self, profile: ReferenceProfile) -> float:
        d0 = profile.constant_drag_mps2
        if self._e3_cache is None or self._e3_cache[0] != d0:
            self._e3_cache = (d0, profile.constant_drag_end_energy(self.model.drag_model))
        return self._e3_cache[1]

    def _with_transition_through_d0(self, profile: ReferenceProfile) -> ReferenceProfile:
        """Before the transition, its slope joins (E3, D0) to the terminal point (thesis eq. 75)."""
        t = profile.terminal
        slope = (profile.constant_drag_mps2 - t.drag_mps2) / (self._e3(profile) - t.energy_jpkg)
        p = self.params
        return profile.replace(transition_slope=clamp(slope, p.transition_slope_min, p.transition_slope_max))

    def _predicted_range(self, profile: ReferenceProfile, speed: float, energy: float) -> float:
        return profile.predicted_range_m(speed, energy, self._e3(profile))

    def _c1_bounds(self, profile: ReferenceProfile, speed: float) -> tuple[float, float]:
        p = self.params
        return heat_rate_c1_bounds(
            self.model.corridor,
            profile.c1,
            profile.c2,
            profile.c3,
            profile.heat_rate_junction_speed_mps,
            speed,
            p.upper_limit_margin_mps2,
            p.heat_rate_ceiling_margin_mps2,
        )

    def _d0_bounds(self, profile: ReferenceProfile, v_high: float) -> tuple[float, float]:
        p = self.params
        return constant_drag_bounds(
            self.model.corridor,
            profile.constant_drag_end_speed_mps,
            v_high,
            profile.terminal.drag_mps2,
            p.upper_limit_margin_mps2,
            p.constant_drag_ceiling_margin_mps2,
        )

    def _slope_max(self, profile: ReferenceProfile, speed: float) -> float:
        p = self.params
        return transition_slope_bounds(
            self.model.corridor,
            profile.terminal,
            speed,
            p.upper_limit_margin_mps2,
            p.transition_slope_min,
            p.transition_slope_max,
        )[1]
    def _solve_heat_rate(self, profile: ReferenceProfile, speed: float, energy: float, range_to_go: float):
        """The first closed-loop step: the heat-rate correction without its C1 step limit, repeated until the
        predicted range is within ``_HANDOVER_TOLERANCE_M`` of the range to go or C1 and D0 rest on their bounds
        (Newton on the exact dR/dC1, then dR/dD0; 2-4 repetitions)."""
        for _ in range(_HANDOVER_ITERATIONS):
            if abs(range_to_go - self._predicted_range(profile, speed, energy)) < _HANDOVER_TOLERANCE_M:
                break
            corrected = self._correct_heat_rate(profile, speed, energy, range_to_go, c1_step_max=math.inf)
            if corrected == profile:
                break
            profile = corrected
        return profile

    def _correct_heat_rate(self, profile: ReferenceProfile, speed: float, energy: float, range_to_go: float,
                           c1_step_max: float | None = None):
        """Heat-rate phase: C1 corrects the range; D0 is a reserve used only while C1 is on a bound.

        The thesis (Fig. 51) corrects D0 first and C1 with the rest, which parks D0 on a corridor
        bound whenever the error is large at the end of pre-entry and leaves the constant-drag
        phase without authority. Here, each step:

        1. D0 moves back toward its initial mid-corridor value by at most
           ``constant_drag_recentre_step_mps2`` (inside its bounds);
        2. C1 corrects the whole range error, ``|dC1| <= heat_rate_c1_step_max_mps2``, inside its
           corridor bounds (thesis Fig. 48);
        3. if C1 sits on a bound and error is left, D0 corrects it (thesis eq. 81, bounded, Fig. 49).

        V2 (where the quadratic meets D0) is recomputed after each change (design note 2.7).
        """
        p = self.params
        c1_step_max = p.heat_rate_c1_step_max_mps2 if c1_step_max is None else c1_step_max
        v3 = profile.constant_drag_end_speed_mps

        def junction(prof: ReferenceProfile) -> ReferenceProfile:
            v2 = heat_rate_junction_speed(
                prof.c1,
                prof.c2,
                prof.c3,
                prof.constant_drag_mps2,
                v3,
                max(speed, v3),
                fallback=prof.heat_rate_junction_speed_mps,
            )
            return prof.replace(heat_rate_junction_speed_mps=v2)

        d0_min, d0_max = self._d0_bounds(profile, max(profile.heat_rate_junction_speed_mps, v3))
        d0 = profile.constant_drag_mps2
        nominal = clamp(self.initial_profile.constant_drag_mps2, d0_min, d0_max)
        step = p.constant_drag_recentre_step_mps2
        d0 = clamp(d0 + clamp(nominal - d0, -step, step), d0_min, d0_max)
        profile = junction(self._with_transition_through_d0(profile.replace(constant_drag_mps2=d0)))

        dr = p.range_error_gain * (range_to_go - self._predicted_range(profile, speed, energy))
        sens = quadratic_range_derivative_c1(
            profile.c1, profile.c2, profile.c3, profile.heat_rate_junction_speed_mps, speed
        )
        c1_min, c1_max = self._c1_bounds(profile, speed)
        c1_max = max(c1_min, c1_max)
        c1 = profile.c1
        if sens < 0.0:
            c1_step = clamp(dr / sens, -c1_step_max, c1_step_max)
            c1 = clamp(c1 + c1_step, c1_min, c1_max)
        on_bound = (c1 <= c1_min and dr > 0.0) or (c1 >= c1_max and dr < 0.0)
        profile = junction(profile.replace(c1=c1))
        if on_bound:
            dr = p.range_error_gain * (range_to_go - self._predicted_range(profile, speed, energy))
            sens = constant_drag_range_derivative(v3, min(speed, profile.heat_rate_junction_speed_mps), d0)
            if sens < 0.0:
                d0 = clamp(d0 + dr / sens, d0_min, d0_max)
            profile = junction(self._with_transition_through_d0(profile.replace(constant_drag_mps2=d0)))
        return profile

    def _correct_constant_drag(self, profile: ReferenceProfile, speed: float, energy: float, range_to_go: float):
        """Thesis Fig. 53: D0 from the range error, per-step limited, inside its bounds."""
        p = self.params
        v3 = profile.constant_drag_end_speed_mps
        d0 = profile.constant_drag_mps2
        dr = p.range_error_gain * (range_to_go - self._predicted_range(profile, speed, energy))
        sens = constant_drag_range_derivative(v3, min(speed, profile.heat_rate_junction_speed_mps), d0)
        if sens < 0.0:
            step = clamp(dr / sens, -p.constant_drag_step_max_mps2, p.constant_drag_step_max_mps2)
            d0_min, d0_max = self._d0_bounds(profile, speed)
            d0 = clamp(d0 + step, d0_min, d0_max)
        profile = self._with_transition_through_d0(profile.replace(constant_drag_mps2=d0))
        # V2 follows D0 (the root on the falling branch is unique, so no upper search bound is needed).
        v2 = heat_rate_junction_speed(
            profile.c1, profile.c2, profile.c3, d0, v3, math.inf, fallback=profile.heat_rate_junction_speed_mps
        )
        return profile.replace(heat_rate_junction_speed_mps=v2)

    def _correct_transition(self, profile: ReferenceProfile, speed: float, energy: float, range_to_go: float):
        """Thesis Fig. 54: c from the range error, per-step limited, c_min <= c <= c_max(V)."""
        p = self.params
        t = profile.terminal
        c = profile.transition_slope
        dr = p.range_error_gain * (range_to_go - profile.transition_range_m(energy))
        sens = transition_range_derivative(energy, t.energy_jpkg, t.drag_mps2, c)
        if sens < 0.0:
            step = clamp(dr / sens, -p.transition_slope_step_max, p.transition_slope_step_max)
            c = clamp(c + step, p.transition_slope_min, self._slope_max(profile, speed))
        return profile.replace(transition_slope=c)
