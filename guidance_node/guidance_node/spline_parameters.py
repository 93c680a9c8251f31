"""Parameters of the spline reference profile (thesis ch. 4), a base of ``GuidanceParameters``.

Grouped here so that the Shuttle-style profile's parameters (``parameters.py``) and these stay
apart; every field starts with ``spline_`` and acts only with ``profile: spline``. Margins of
thesis 4.1 are stated in g there and are kept in g here (names ending ``_g``, g0 = 9.80665 m/s^2).
The error-processing parameters of thesis 4.5 (a constant gain on the range error, a saturation
of the range error, the variable gain of eq. 98, a saturation of the known-term change) were in
its lost Figs. 92-97 and tuned case by case; these are one set for every case, tuned on sweeps of
entry points (docs/guidance_control.md, "Spline profile").
"""

from __future__ import annotations

from dataclasses import dataclass

from reentry_common.node_parameters import NodeParameters, describe

__all__ = ["SHALLOW_MODES", "SPLINE_MODES", "SplineProfileParameters"]

SPLINE_MODES = ("equidistant", "far_from_ceiling", "far_from_dynamic_pressure", "far_from_load_factor",
                "far_from_heat_flux")
SHALLOW_MODES = ("far_from_dynamic_pressure", "far_from_load_factor")  # one profile (thesis L2108): "shallow"


def _gain(default: float, what: str, source: str) -> float:
    return describe(default, what, minimum=0.0, exclusive_minimum=True, maximum=1.0, source=source)


def _positive(default: float, what: str, source: str) -> float:
    return describe(default, what, minimum=0.0, exclusive_minimum=True, source=source)


@dataclass(frozen=True)
class SplineProfileParameters(NodeParameters):
    """Spline profile settings (thesis ch. 4; sources in docs/guidance_control.md).

    Profile (thesis 4.1): spline_transition_start_mach (V4), spline_node_step_far_from_ceiling_g,
        spline_node_first_step_far_from_ceiling_g, spline_node_step_shallow_g, spline_node4_rise_shallow_g.
    Limits (thesis 4.1): spline_lower_margin_g, spline_lower_margin_far_from_ceiling_g,
        spline_upper_margin_g, spline_upper_margin_far_from_heat_flux_g,
        spline_upper_margin_far_from_pressure_load_g, spline_limit_distance_fraction.
    Range correction (thesis 4.5): per phase a gain, a range-error saturation and a known-term
        step saturation; spline_translate_iterations (the pre-correction translation, stage 1).
    """

    spline_transition_start_mach: float = _positive(
        5.0, "V4, start of the transition: the speed of this Mach on the equidistant profile [-]",
        'thesis L2026-L2033 (Mach 3 for constant-coefficient aero); tuned: at Mach 3 the 30 s transition left '
        '+10 to +22 km on 3 of 28 swept entry points and ixv_medium_range, at Mach 5 all within 3.6 km')
    spline_node_first_step_far_from_ceiling_g: float = _positive(
        0.005, "far-from-ceiling modes: node 5 lies this far below node 4 [g]", 'thesis L2092-L2095')
    spline_node_step_far_from_ceiling_g: float = _positive(
        0.001, "far-from-ceiling modes: each straight-line node lies this far below the previous one [g]",
        'thesis L2092-L2095')
    spline_node4_rise_shallow_g: float = _positive(
        0.001, "shallow modes (far from q or n): node 4 lies this far above the terminal drag [g]",
        'thesis L2110-L2112')
    spline_node_step_shallow_g: float = _positive(
        0.01, "shallow modes: each straight-line node lies this far below the previous one (floored) [g]",
        'thesis L2112-L2116')
    spline_lower_margin_g: float = _positive(
        0.02, "lower limitation: this far above the ceiling (every mode but far_from_ceiling) [g]",
        'thesis L2167-L2171')
    spline_lower_margin_far_from_ceiling_g: float = _positive(
        0.1, "lower limitation of the far_from_ceiling mode: this far above the ceiling [g]", 'thesis L2167-L2171')
    spline_upper_margin_g: float = _positive(
        0.2, "upper limitation: this far below the upper limit (non-stringent cases, equidistant mode) [g]",
        "tuned (issues 12, 13): the thesis' 0.1 g (L2179-L2207) let dispersed vehicles cross the heat-flux and "
        "load-factor limits (270 of 300 default-dispersion IXV cases in spec); 0.2 g: 285 of 300, and the five "
        "IXV modes and six scenarios still meet the spec")
    spline_upper_margin_far_from_heat_flux_g: float = _positive(
        0.2, "far_from_heat_flux mode: the upper limitation on the heat-flux-peak speeds lies this far below [g]",
        'thesis L2190-L2194')
    spline_upper_margin_far_from_pressure_load_g: float = _positive(
        0.15, "far_from_dynamic_pressure / far_from_load_factor modes: the upper limitation below the heat-flux "
        "peak lies this far below the upper limit [g]", 'thesis L2195-L2203')
    spline_limit_distance_fraction: float = _gain(
        0.25, "a limitation margin is never more than this fraction of the corridor width at the narrowest node [-]",
        'thesis L2172-L2185 (a quarter of the width)')
    spline_translate_iterations: int = describe(
        8, "Newton iterations of each search of the handover translation (one search per step after the handover) [-]",
        minimum=0, source='thesis 4.5 stage 1 (10 iterations, by simulation there)')
    spline_heat_flux_peak_gain: float = _gain(
        0.5, "heat-flux-peak phase: constant gain on the range error [-]", 'thesis Figs. 92-93 (values lost), tuned')
    spline_heat_flux_peak_range_error_max_m: float = _positive(
        50_000.0, "heat-flux-peak phase: saturation of the range error used per step [m]",
        'thesis Figs. 92-93 (values lost), tuned')
    spline_heat_flux_peak_step_max_mps2: float = _positive(
        0.1, "heat-flux-peak phase: largest change of a known term per step [m/s^2]",
        'thesis Figs. 92-93 (values lost), tuned')
    spline_connection_gain: float = _gain(
        0.5, "connection phase: constant gain on the range error [-]", 'thesis Figs. 94-95 (values lost), tuned')
    spline_connection_range_error_max_m: float = _positive(
        20_000.0, "connection phase: saturation of the range error used per step [m]",
        'thesis Figs. 94-95 (values lost), tuned')
    spline_connection_step_max_mps2: float = _positive(
        0.05, "connection phase: largest change of a known term per step [m/s^2]",
        'thesis Figs. 94-95 (values lost), tuned')
    spline_straight_line_gain: float = _gain(
        0.5, "straight-line phase: constant gain on the range error [-]", 'thesis Fig. 96 (values lost), tuned')
    spline_straight_line_range_error_max_m: float = _positive(
        20_000.0, "straight-line phase: saturation of the range error used per step [m]",
        'thesis Fig. 96 (values lost), tuned')
    spline_straight_line_step_max_mps2: float = _positive(
        0.1, "straight-line phase: largest change of a known term per step [m/s^2]",
        'thesis Fig. 96 (values lost), tuned (issue 13): at 0.02 the shallow modes, whose straight line rests on '
        'the lower limitation, ended 12-17 km off on 4 of 28 swept entries (the correction too slow for the '
        'tracking error); at 0.1 three of them within 5 km')
    spline_heat_load_margin: float = describe(
        0.0, "heat-load check: the predicted heat load is held this fraction below the vehicle's heat-load limit "
        "(limits.heat_load_jpm2; no limit, no check) [-]", minimum=0.0, maximum=0.5,
        source='thesis L3188-L3198 (the check; no margin given)')
    spline_lateral_crossrange_deadband_high_speed_km: float = describe(
        100.0, "with the spline profile, the cross-range deadband at the high-speed point in place of "
        "lateral_crossrange_deadband_high_speed_km [km] (0: heading deadband only)", minimum=0.0,
        source="this project (issue 13): the spline profile flies nearer the ceiling (its lower limitation "
        "0.02 g above it) than the Shuttle-style one, so a vehicle with less L/D than the guidance knows banks "
        "little and keeps little cross-range authority: at 150 km, 29 of the 30 out-of-spec cases of the "
        "1000-run default-dispersion Monte Carlo (seed 2026) ended 10-55 km off sideways after one reversal. "
        "Chosen on a 300-run Monte Carlo of seed 7: 150 km 286 in spec, 100 km 296, 60 km 279 (an early "
        "reversal costs vehicles with more L/D their range: they end long)")
    spline_lateral_crossrange_deadband_lift_gain: float = describe(
        5.0, "with the spline profile, lateral_crossrange_deadband_lift_gain (the cross-range deadband narrowed "
        "for a vehicle with less L/D than the guidance knows) [-]", minimum=0.0,
        source="this project (eighth session): a vehicle with L/D 10-13 % below the guidance's flies the spline "
        "profile with its lift nearly vertical and cannot remove the 100 km the deadband lets it drift before its "
        "one reversal (4 of the 21 out-of-spec far_from_heat_flux Monte Carlo cases ended 15-42 km off sideways); "
        "a narrower deadband for every vehicle costs those with more L/D their range (60 km: see "
        "spline_lateral_crossrange_deadband_high_speed_km). Chosen on those cases re-flown with the deadband "
        "scaled by the truth's L/D ratio: 5 put 3 of the 4 in spec and kept 60 of 60 low-L/D cases in spec")
    spline_pre_entry_climb_exit_flight_path_angle_deg: float = describe(
        -0.3, "with the spline profile, pre_entry_climb_exit_flight_path_angle_deg (pre-entry ends on a climb "
        "from this flight-path angle on) [deg]", minimum=-5.0, maximum=5.0,
        source="this project (eighth session): handing over at the pull-out (0 deg), a vehicle with more lift "
        "than the guidance knows lofts while the drag loop banks up from the gentle pre-entry bank (0.6 deg/s "
        "at that drag), then dives at 90 deg of bank with almost no net vertical force near orbital speed, "
        "150-200 s behind a steep profile, and ends long: 14 of the 21 out-of-spec far_from_heat_flux Monte "
        "Carlo cases (seed 2026), 10-56 km long with L/D 2-13 % above the guidance's. At -0.3 deg, 7 of 10 "
        "of them re-flown are in spec, and 100 of 100 in-spec cases stay so")
    spline_corridor_guard_horizon_s: float = describe(
        10.0, "with the spline profile, corridor_guard_horizon_s (the drag reference capped by the upper limit this "
        "far ahead along the present motion) [s]", minimum=0.0,
        source="this project (sixteenth session): near the near edge of the shallow modes the heat-flux-peak "
        "profile climbs to its upper limitation with the vehicle diving at 2.3 deg, and where the Connection "
        "phase flattens the drag overshoots the profile by 1.8 m/s^2 (0.18 g against the mode's 0.15 g of "
        "margin): 2 of 133 flights of the seed-91 far_from_dynamic_pressure sweep ended 0.7-1 % over the load "
        "factor limit. 10 s: about the time the lift needs to turn a 2 deg dive at that drag")
    spline_lateral_authority_reference: float = describe(
        0.5, "with the spline profile, lateral_authority_reference (the deadbands narrowed below the high-speed "
        "point for a vehicle that banks little) [-]", minimum=0.0, maximum=1.0,
        source="this project (seventeenth session): the largest misses of the seed-91 sweeps (cases 170, 184, 51, "
        "9.3-9.8 km sideways at 91-95 % of their bands) fly the far edge near the ceiling banking 4-20 deg at "
        "3400-3700 m/s, reverse at 8.8-9 deg of heading error and cannot turn back: the heading error grows to "
        "22-24 deg. Their sweeps' flown cases re-flown with their plans (seed 91; 0.5, filter 60 s): shallow 182 of "
        "182, the largest miss 9.78 -> 7.60 km, p99 9.31 -> 4.80 km (170: 9.78 -> 4.34, 184: 9.48 -> 0.53); "
        "far_from_heat_flux 182 of 182 (p99 3.68 both); far_from_ceiling 126 of 126 unchanged; the 1000-run "
        "equidistant Monte Carlo 999 of 1000 both. 0.4 left case 170 at 9.78 km")
    spline_reachable_bank_deg: float = describe(
        0.0, "after the hand-over the upper limitation is capped by the reachable drag: the drag of a flight at this "
        "constant bank from the hand-over state until it meets the upper limitation (90: the control node's "
        "bank_max_deg; 0: no cap, the shipped set: under dispersions the cap cost 4 of 300 equidistant Monte Carlo "
        "runs, docs/guidance_control.md \"Reachable drag\") [deg]", minimum=0.0, maximum=180.0,
        source="thesis 4.5 \"limit curves\" (L3097-L3127, Figs. 89-90), integrated on board at the hand-over "
        "instead of by a ground simulation (guidance_node.reachable_drag)")
    spline_transition_gain: float = _gain(
        1.0, "transition phase: constant gain on the range error [-]", 'thesis Fig. 97 (values lost), tuned')
    spline_transition_slope_step_max: float = _positive(
        2.0e-8, "transition phase: largest change of the slope c per step [1/m]", 'thesis L1889 (as ch. 3)')
