"""Parameters of the entry guidance (the law's, and the node's).

Angles appear only in names ending ``_deg``; the dataclass keeps the values as written and offers
radian properties. ``guidance_node/config/guidance_node.yaml`` and docs/parameters.md are
generated from these declarations (scripts/gen_parameter_files.py); the sources of the defaults
are in docs/guidance_control.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from reentry_common.node_parameters import describe
from reentry_common.run_facts import recorder_node_parameter, scenario_file_parameter, vehicle_file_parameter

from .spline_parameters import SPLINE_MODES, SplineProfileParameters

__all__ = ["GuidanceParameters", "GuidanceNodeParameters"]


@dataclass(frozen=True)
class GuidanceParameters(SplineProfileParameters):
    """Entry guidance settings: the profile, pre-entry, the Shuttle-style profile (thesis ch. 3), lateral
    guidance; the spline profile's (thesis ch. 4) in :class:`SplineProfileParameters` (the base).

    Profile
        profile: ``shuttle`` (thesis ch. 3) or ``spline`` (thesis ch. 4).
        spline_mode: the spline profile's reference (thesis 4.1, five modes).

    Pre-entry (thesis 3.1)
        pre_entry_end_dynamic_pressure_pa: pre-entry ends when q reaches it (478.8 Pa = 10 lb/ft^2).
        pre_entry_climb_exit_drag_mps2: or when the vehicle climbs with at least this sensed drag (no skip).
        pre_entry_bank_deg: bank magnitude held in pre-entry when no pre-flight plan gives one.
        pre_entry_sweep_min_deg, pre_entry_sweep_max_deg, pre_entry_sweep_count: grid of the
            pre-flight sweep (thesis L1824-L1829: 11 equidistant values from 10 to 70 deg).
    Reference profile (thesis 3.2-3.4)
        heat_rate_reference_wpm2: heat flux of the constant-heat-rate quadratic (thesis L1505).
        heat_rate_fit_end_speed_mps: Vc, third point of the quadratic fit, the first HR/CD junction (thesis L1519).
        constant_drag_end_speed_mps: V3, end of constant drag, start of transition (thesis L1546).
        constant_drag_search_step_mps: step of the narrowest-corridor search for D0 (thesis L1547).
        upper_limit_margin_mps2: margin of every bound (C1, D0, c) below the upper limit (thesis
            L1701: "0.1").
        heat_rate_ceiling_margin_mps2: margin of the C1 bound above the ceiling (thesis: 0, Fig. 48).
        constant_drag_ceiling_margin_mps2: margin of the D0 bound above the ceiling (thesis
            L1702: "0.1").
        transition_slope_min, transition_slope_max: bounds of c [1/m] (thesis L1720-L1752).
    Range correction (thesis 3.5)
        range_error_gain: fraction of the range error corrected per step (the thesis: 1).
        heat_rate_switch_margin_mps: the CD phase starts at V2 + this (thesis L1832, 300 m/s).
        heat_rate_handover_drag_rise_per_mps: the reference's rise from the drag at the handover, per m/s.
        heat_rate_c1_step_max_mps2: |dC1| per step (thesis L1849: 0.4).
        constant_drag_recentre_step_mps2: in the heat-rate phase, D0 returns toward its initial
            mid-corridor value by at most this per step (not in the thesis; see the correction law).
        constant_drag_step_max_mps2: |dD0| per step in the CD phase (thesis L1879: 0.0005).
        transition_slope_step_max: |dc| per step in the transition [1/m] (thesis L1889: 2e-8; tuned 1.2e-7).
    Lateral guidance (Shuttle-style; the thesis has none, design note 2.10)
        lateral_deadband_high_speed_deg at lateral_deadband_high_speed_mps and
        lateral_deadband_low_speed_deg at lateral_deadband_low_speed_mps: heading-error deadband,
            linear in speed between the two points and held outside them.
        lateral_reversal_min_speed_mps: no reversal below this speed; lateral_reversals_max: the bound
        on their number.
    """

    profile: str = describe(
        "shuttle", "the reference profile: shuttle (thesis ch. 3) or spline (thesis ch. 4)",
        choices=("shuttle", "spline"), source='thesis ch. 3 and 4')
    spline_mode: str = describe(
        "equidistant", "the spline profile's reference: equidistant from the limits or far from one of them",
        choices=SPLINE_MODES, source='thesis 4.1 (L1989-L2008)')
    pre_entry_end_dynamic_pressure_pa: float = describe(
        478.8,
        "pre-entry ends when the dynamic pressure reaches this [Pa] (478.8 Pa = 10 lb/ft^2)",
        minimum=0.0,
        exclusive_minimum=True,
        source='thesis L1483',
    )
    pre_entry_climb_exit_drag_mps2: float = describe(
        0.5,
        "pre-entry also ends when the vehicle climbs with at least this sensed drag [m/s^2], so a pull-out "
        "above the pre-entry dynamic pressure (more lift or density than the onboard models) cannot skip",
        minimum=0.0,
        source="this project (issue 13): the IXV pulls out at about 1.3 m/s^2 of drag; 0.5 m/s^2 is well above the "
        "drag at the entry interface (0.01 m/s^2); dispersed campaigns: docs/campaigns.md",
    )
    pre_entry_climb_exit_flight_path_angle_deg: float = describe(
        0.0,
        "pre-entry ends on a climb (pre_entry_climb_exit_drag_mps2) from this flight-path angle on [deg]",
        minimum=-5.0,
        maximum=5.0,
        source="this project (issue 13): the pull-out; the spline profile has its own "
        "(spline_pre_entry_climb_exit_flight_path_angle_deg)",
    )
    corridor_guard_horizon_s: float = describe(
        0.0,
        "after pre-entry the drag reference is capped by the upper limit this far ahead along the present motion, "
        "less corridor_guard_margin_g and the drag the motion adds meanwhile (guidance_node.corridor_guard; 0: "
        "off; the spline profile has its own, spline_corridor_guard_horizon_s) [s]",
        minimum=0.0,
        source="this project (issue 13): off with the Shuttle-style profile, whose campaigns were measured without "
        "it",
    )
    corridor_guard_margin_g: float = describe(
        0.05,
        "the corridor guard keeps the drag this far below the upper limit [g]",
        minimum=0.0,
        source="this project (issue 13): within the profiles' own margins below the upper limit (0.1-0.2 g with the "
        "spline profile), so that a profile on its upper limitation is not capped while the drag follows it",
    )
    terminal_drag_adaptation_time_s: float = describe(
        20.0,
        "time constant of the sensed-over-modelled drag ratio that scales the terminal drag the profile aims at "
        "after pre-entry (0: off, the nominal terminal drag) [s]",
        minimum=0.0,
        source="this project (issue 13): a ballistic-coefficient or density error the onboard models do not know "
        "moves the altitude where the terminal drag is met; 4 of the 9 out-of-spec dispersed IXV cases ended 3-4 % "
        "off in altitude with their drag coefficient 8-10 % off",
    )
    lift_to_drag_filter_time_s: float = describe(
        20.0,
        "time constant of the sensed-over-modelled lift-to-drag ratio after pre-entry (the cross-range deadband "
        "narrows with it: lateral_crossrange_deadband_lift_gain) [s]",
        minimum=0.0,
        exclusive_minimum=True,
        source="this project (eighth session), as terminal_drag_adaptation_time_s",
    )
    guidance_band_margin_km: float = describe(
        50.0,
        "a target is accepted inside the guidance band (the ranges this guidance flies to from the entry point) "
        "less this margin at each end [km]",
        minimum=0.0,
        source="this project (issue 13): the correction's room to converge (docs/campaigns.md)",
    )
    range_aim_offset_km: float = describe(
        0.0,
        "the longitudinal guidance aims this much short of the target's range to go (negative: beyond it); set by "
        "the pre-flight plan from its closed-loop ground flight (plan_aim_tolerance_km) [km]",
        minimum=-200.0,
        maximum=200.0,
        source="this project (issue 13): near a band's edge the range prediction does not see the vehicle's lag "
        "behind a steep profile nor the drag its bank reversals cost; the ground flight measures both",
    )
    plan_aim_tolerance_km: float = describe(
        5.0,
        "a pre-flight plan whose closed-loop ground flight ends farther than this from the target's range flies "
        "again with an aim offset (range_aim_offset_km), up to plan_aim_iterations times [km]",
        minimum=0.0,
        exclusive_minimum=True,
        source="this project (issue 13): half the range spec (10 km); nominal flights end within 1-2 km and fly "
        "no offset",
    )
    plan_aim_iterations: int = describe(
        5, "ground flights of the pre-flight plan's aim-offset search (0: no offset) [-]", minimum=0,
        source="this project (issue 13): a secant search, then regula falsi once two flights bracket the target; "
        "the flown range's slope in the aim is 0.4-1 (a near-edge target 57 km long took 4 flights)",
    )
    plan_corner_flight_path_angle_deg: float = describe(
        0.07,
        "the plan's corner flights: entry flight-path angle offset, shallower (long corner) and steeper (short "
        "corner); of the pre-entry banks whose ground flight meets the spec, the one whose worse corner misses least "
        "is kept (all plan_corner_* 0: no corner flights) [deg]",
        minimum=0.0,
        maximum=1.0,
        source="this project (issue 13): about 2 sigma of the Monte Carlo's 0.1 deg (3 sigma); the gentlest bank "
        "flown to the spec left a 5500 km target's dispersed flights 42 of 100 in spec, lofted high",
    )
    plan_corner_speed_mps: float = describe(
        10.0, "the corner flights' entry speed offset, faster (long) and slower (short) [m/s]", minimum=0.0,
        maximum=100.0, source="this project (issue 13): about 2 sigma of the Monte Carlo's 15 m/s (3 sigma)",
    )
    plan_corner_lift_coefficient_scale: float = describe(
        0.07, "the corner flights' plant lift coefficient, 1 + this (long) and 1 - this (short) [-]", minimum=0.0,
        maximum=0.5, source="this project (issue 13): about 2 sigma of the Monte Carlo's 10 % (3 sigma)",
    )
    pre_entry_bank_deg: float = describe(
        40.0,
        "bank magnitude held in pre-entry when no pre-flight plan gives one [deg]",
        minimum=0.0,
        exclusive_minimum=True,
        maximum=90.0,
        source='used only without a plan',
    )
    pre_entry_sweep_min_deg: float = describe(
        10.0,
        "smallest bank of the pre-flight pre-entry sweep [deg]",
        minimum=0.0,
        maximum=90.0,
        source='thesis L1824-L1829',
    )
    pre_entry_sweep_max_deg: float = describe(
        70.0,
        "largest bank of the pre-flight pre-entry sweep [deg]",
        minimum=0.0,
        maximum=90.0,
        source='thesis L1824-L1829',
    )
    pre_entry_sweep_count: int = describe(
        11, "number of equidistant banks of the pre-entry sweep [-]", minimum=2, source='thesis L1824-L1829'
    )
    pre_entry_sweep_tie_km: float = describe(
        50.0,
        "banks of the pre-entry sweep whose range error is within this of the least one are ties; the smallest "
        "bank of the ties is kept (the gentlest pull-out) [km]",
        minimum=0.0,
        source='tuned on envelope sweeps: the thesis keeps the least error (0 km); steep entries scored within '
        '10 km at every bank, and 70 deg took them over the heat-flux limit',
    )
    heat_rate_reference_wpm2: float = describe(
        600_000.0,
        "stagnation heat flux of the constant-heat-rate quadratic [W/m^2]",
        minimum=0.0,
        exclusive_minimum=True,
        source='tuned: thesis 500 kW/m^2 (L1505) put the quadratic within 0.5 m/s^2 of the ceiling at 6.4 km/s; '
        '600 kW/m^2 is near the middle of the corridor',
    )
    heat_rate_fit_end_speed_mps: float = describe(
        5000.0,
        "Vc: third point of the heat-rate quadratic fit, where the profile first meets D0 (the junction V2 "
        "moves with the corrections) [m/s]",
        minimum=0.0,
        exclusive_minimum=True,
        source='thesis L1519',
    )
    constant_drag_end_speed_mps: float = describe(
        2000.0,
        "V3: end of constant drag, start of the transition phase [m/s]",
        minimum=0.0,
        exclusive_minimum=True,
        source='thesis L1546',
    )
    constant_drag_search_step_mps: float = describe(
        100.0,
        "speed step of the narrowest-corridor search for the constant drag D0 [m/s]",
        minimum=0.0,
        exclusive_minimum=True,
        source='thesis L1547',
    )
    upper_limit_margin_mps2: float = describe(
        2.0,
        "margin of every profile bound (C1, D0, c) below the corridor's upper limit [m/s^2]",
        minimum=0.0,
        source='thesis 0.1 (L1701), widened for the tracking overshoot',
    )
    heat_rate_ceiling_margin_mps2: float = describe(
        0.0,
        "margin of the C1 bound above the equilibrium-glide ceiling [m/s^2]",
        minimum=0.0,
        source='thesis 0 (Fig. 48); 1.0 kept the far edge of the guidance band at 0.84 of the physical band '
        '(envelope sweep, docs/guidance_control.md)',
    )
    constant_drag_ceiling_margin_mps2: float = describe(
        3.0,
        "margin of the D0 bound above the equilibrium-glide ceiling [m/s^2]",
        minimum=0.0,
        source='thesis 0.1 (L1702); at 1 m/s^2 the vehicle could not hold D0',
    )
    transition_slope_min: float = describe(
        1.0e-9,
        "lower bound of the transition slope c [1/m]",
        minimum=0.0,
        exclusive_minimum=True,
        source='thesis L1720-L1752',
    )
    transition_slope_max: float = describe(
        2.0e-5,
        "upper bound of the transition slope c [1/m]",
        minimum=0.0,
        exclusive_minimum=True,
        source='thesis L1720-L1752 (its 5e-6 cut the drag at the transition start on short ranges)',
    )
    range_error_gain: float = describe(
        1.0,
        "fraction of the range error corrected per step [-]",
        minimum=0.0,
        exclusive_minimum=True,
        maximum=1.0,
        source='thesis',
    )
    heat_rate_switch_margin_mps: float = describe(
        300.0, "the constant-drag phase starts at V2 + this speed [m/s]", minimum=0.0, source='thesis L1832'
    )
    heat_rate_handover_drag_rise_per_mps: float = describe(
        0.03,
        "Shuttle-style profile: from the handover, the drag reference rises from the sensed drag by at most this "
        "per m/s of speed lost, then follows the profile (0: off) [(m/s^2)/(m/s)]",
        minimum=0.0,
        source="the footprint's steep-profile rise limit (0.03; thesis L2333-L2344); docs/guidance_control.md",
    )
    heat_rate_c1_step_max_mps2: float = describe(
        0.4,
        "largest change of C1 per step in the heat-rate phase [m/s^2]",
        minimum=0.0,
        exclusive_minimum=True,
        source='thesis L1849',
    )
    constant_drag_recentre_step_mps2: float = describe(
        0.05,
        "in the heat-rate phase, D0 returns toward its initial mid-corridor value by at most this per step [m/s^2]",
        minimum=0.0,
        exclusive_minimum=True,
        source='this project',
    )
    constant_drag_step_max_mps2: float = describe(
        0.005,
        "largest change of D0 per step in the constant-drag phase [m/s^2]",
        minimum=0.0,
        exclusive_minimum=True,
        source='thesis 0.0005 (unit lost, L1879), read as 0.0005 g',
    )
    transition_slope_step_max: float = describe(
        1.2e-7,
        "largest change of the transition slope c per step [1/m]",
        minimum=0.0,
        exclusive_minimum=True,
        source="tuned (issue 13): the thesis' 2e-8 (L1889) left 29 of 1000 default-dispersion IXV cases 10-25 km "
        "long (more lift than the guidance knows, too little authority left in the transition); 6e-8: 298 of 300, "
        "1.2e-7: 299 of 300; the six shipped scenarios meet the spec with it",
    )
    lateral_deadband_high_speed_deg: float = describe(
        10.0,
        "heading-error deadband of the bank reversals at the high-speed point [deg]",
        minimum=0.0,
        exclusive_minimum=True,
        source='Shuttle form, tuned',
    )
    lateral_deadband_high_speed_mps: float = describe(
        4000.0,
        "speed of the high-speed deadband point (deadband held above it) [m/s]",
        minimum=0.0,
        exclusive_minimum=True,
        source='Shuttle form, tuned',
    )
    lateral_deadband_low_speed_deg: float = describe(
        4.0,
        "heading-error deadband of the bank reversals at the low-speed point [deg]",
        minimum=0.0,
        exclusive_minimum=True,
        source='tuned',
    )
    lateral_deadband_low_speed_mps: float = describe(
        1000.0,
        "speed of the low-speed deadband point (deadband held below it) [m/s]",
        minimum=0.0,
        exclusive_minimum=True,
        source='tuned',
    )
    lateral_reversal_min_speed_mps: float = describe(
        600.0, "no bank reversal below this speed [m/s]", minimum=0.0, source='design note 2.10'
    )
    lateral_reversals_max: int = describe(
        10, "at most this many bank reversals per flight; after the last one the bank sign is held [-]",
        minimum=1,
        source="this project (issue 13): every reversal costs cross-range authority and, on a vehicle, RCS "
        "propellant; 4.7 per flight on average, at most 7, over the Shuttle-style and spline campaigns, "
        "so the bound guards against a chattering sign without acting on those flights",
    )
    lateral_crossrange_deadband_high_speed_km: float = describe(
        150.0,
        "also reverse when the cross-range the heading error would leave at the target exceeds this at the "
        "high-speed point [km] (0: heading deadband only)",
        minimum=0.0,
        source="this project (issue 13): a heading deadband alone let long-range flights drift 10-110 km off "
        "(one reversal); 150/20 km: 133 of 134 accepted envelope-sweep targets in spec (was 129)",
    )
    lateral_crossrange_deadband_low_speed_km: float = describe(
        20.0,
        "the cross-range deadband at the low-speed point [km], linear in speed between the two points",
        minimum=0.0,
        source="this project (issue 13)",
    )
    lateral_crossrange_deadband_lift_gain: float = describe(
        0.0,
        "the cross-range deadband is scaled by 1 - this * (1 - r), within [0.3, 1], where r < 1 is the sensed "
        "over the modelled lift-to-drag ratio: a vehicle with less L/D than the guidance knows reverses earlier "
        "(0: off) [-]",
        minimum=0.0,
        source="this project (eighth session); the Shuttle-style profile does not use it (0), the spline profile "
        "has its own (spline_lateral_crossrange_deadband_lift_gain)",
    )
    lateral_authority_reference: float = describe(
        0.0,
        "below lateral_deadband_high_speed_mps both deadbands are scaled by a / this, within [0.4, 1], where a is "
        "the sensed lateral authority |L sin(bank)| / L, low-pass filtered with lateral_authority_filter_time_s: "
        "a vehicle that banks little to hold its drag turns slowly after a reversal, so it reverses at a smaller "
        "error (0: off; the spline profile has its own, spline_lateral_authority_reference) [-]",
        minimum=0.0,
        maximum=1.0,
        source="this project (issue 13, seventeenth session): off with the Shuttle-style profile, whose campaigns "
        "were measured without it",
    )
    lateral_authority_filter_time_s: float = describe(
        60.0,
        "time constant of the sensed lateral authority |L sin(bank)| / L after pre-entry [s]",
        minimum=0.0,
        exclusive_minimum=True,
        source="this project (seventeenth session): a sustained low bank, not a reversal's passage through wings "
        "level (about 5 s at the bank rate limit) or a drag loop saturated at 0 deg for tens of seconds; at 20 s "
        "such transients narrowed the deadbands of near-edge flights and cost them 2-4 km of range error",
    )

    def check_rules(self):
        if not self.pre_entry_sweep_min_deg < self.pre_entry_sweep_max_deg:
            raise ValueError(
                "pre_entry_sweep_min_deg must be below pre_entry_sweep_max_deg, got "
                f"{self.pre_entry_sweep_min_deg} and {self.pre_entry_sweep_max_deg}"
            )
        if not self.constant_drag_end_speed_mps < self.heat_rate_fit_end_speed_mps:
            raise ValueError(
                "constant_drag_end_speed_mps must be below heat_rate_fit_end_speed_mps, got "
                f"{self.constant_drag_end_speed_mps} and {self.heat_rate_fit_end_speed_mps}"
            )
        if not self.transition_slope_min < self.transition_slope_max:
            raise ValueError(
                "transition_slope_min must be below transition_slope_max, got "
                f"{self.transition_slope_min} and {self.transition_slope_max}"
            )
        if not self.lateral_deadband_low_speed_mps < self.lateral_deadband_high_speed_mps:
            raise ValueError(
                "lateral_deadband_low_speed_mps must be below lateral_deadband_high_speed_mps, got "
                f"{self.lateral_deadband_low_speed_mps} and {self.lateral_deadband_high_speed_mps}"
            )

    @property
    def pre_entry_bank_rad(self) -> float:
        return math.radians(self.pre_entry_bank_deg)

    def pre_entry_sweep_rad(self) -> list[float]:
        """The sweep grid, equidistant from min to max (both included)."""
        n = self.pre_entry_sweep_count
        lo, hi = self.pre_entry_sweep_min_deg, self.pre_entry_sweep_max_deg
        return [math.radians(lo + (hi - lo) * i / (n - 1)) for i in range(n)]


@dataclass(frozen=True)
class GuidanceNodeParameters(GuidanceParameters):
    """The guidance node's parameters: the law's, the files of its onboard models, and the run's recorder."""

    scenario_file: str = scenario_file_parameter()
    vehicle_file: str = vehicle_file_parameter("the guidance's onboard model")
    recorder_node: str = recorder_node_parameter()
