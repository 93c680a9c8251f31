"""EntryGuidance per-step law: phases, correction direction, bounds, and flight-software import hygiene."""
import math
import subprocess
import sys

import numpy as np
import pytest

from guidance_node.entry_guidance import EntryGuidance, GuidanceTarget, Phase, build_guidance_model
from guidance_node.navigation_state import NavigationState
from guidance_node.parameters import GuidanceParameters
from guidance_node.profile_bounds import heat_rate_c1_bounds
from reentry_common.earth import destination_point, great_circle_range_m, initial_bearing_rad
from reentry_common.vehicle import load_vehicle

TARGET = GuidanceTarget(math.radians(3.2721), math.radians(-123.1265), 26_000.0, 1.5)
EIP = (math.radians(-4.48), math.radians(173.48))


@pytest.fixture(scope="module")
def model():
    return build_guidance_model(load_vehicle(), *EIP, TARGET)


def nav(speed, altitude, q, lat=EIP[0], lon=EIP[1], heading=86.69, drag=2.0, gamma_deg=-1.0):
    """A navigation state, descending (a level or climbing state with drag would end pre-entry: the climb guard)."""
    return NavigationState(0.0, lat, lon, altitude, speed, math.radians(gamma_deg), math.radians(heading), drag, q)


def test_pre_entry_holds_the_planned_bank_until_478_pa(model):
    g = EntryGuidance(GuidanceParameters(), model, TARGET, pre_entry_bank_rad=math.radians(34.0))
    out = g.update(nav(7434.85, 120e3, 1.0))
    assert out.phase == Phase.PRE_ENTRY and out.hold_bank_rad == pytest.approx(math.radians(34.0))
    assert out.bank_sign == -1.0  # heading 2.6 deg right of the target: bank left
    assert g.update(nav(7400.0, 81e3, 478.7)).phase == Phase.PRE_ENTRY
    out = g.update(nav(7399.0, 80.9e3, 478.8))
    assert out.phase == Phase.HEAT_RATE and math.isnan(out.hold_bank_rad)


def test_pre_entry_ends_at_a_pull_out_with_drag_below_478_pa(model):
    """The climb guard: level or climbing with at least 0.5 m/s^2 of drag ends pre-entry below 478.8 Pa; a climb
    with less drag (the entry interface's thin air) does not."""
    g = EntryGuidance(GuidanceParameters(), model, TARGET, pre_entry_bank_rad=math.radians(34.0))
    assert g.update(nav(7434.85, 120e3, 1.0, drag=0.01, gamma_deg=0.5)).phase == Phase.PRE_ENTRY
    assert g.update(nav(7420.0, 82e3, 400.0, drag=1.1, gamma_deg=-0.1)).phase == Phase.PRE_ENTRY
    assert g.update(nav(7410.0, 82e3, 420.0, drag=1.2, gamma_deg=0.05)).phase == Phase.HEAT_RATE


def test_range_too_long_lowers_the_reference_and_the_bounds_hold(model):
    """R_togo > R_pred: C1 decreases (dR/dC1 < 0, thesis eq. 81), at most 0.4 per step after the first closed-loop
    step (which solves for the range to go), never below its bound."""
    p = GuidanceParameters()
    g = EntryGuidance(p, model, TARGET)
    g.update(nav(7434.85, 120e3, 1.0))
    first = g.update(nav(7300.0, 78e3, 600.0))
    assert first.range_error_m > 0.0  # the IXV target is beyond the initial profile's range from this state
    c1 = [first.profile.c1]
    for _ in range(30):
        out = g.update(nav(7300.0, 78e3, 600.0))
        c1.append(out.profile.c1)
    steps = [b - a for a, b in zip(c1, c1[1:])]
    assert all(s <= 1e-12 for s in steps) and all(abs(s) <= p.heat_rate_c1_step_max_mps2 + 1e-12 for s in steps)
    pr = out.profile
    c1_min, _ = heat_rate_c1_bounds(model.corridor, pr.c1, pr.c2, pr.c3, pr.heat_rate_junction_speed_mps, 7300.0,
                                    p.upper_limit_margin_mps2, p.heat_rate_ceiling_margin_mps2)
    assert out.profile.c1 >= c1_min - 1e-9
    assert out.profile.heat_rate_drag_mps2(7300.0) < g.initial_profile.heat_rate_drag_mps2(7300.0)


def test_the_first_closed_loop_step_solves_the_profile_for_the_range_to_go(model):
    """Issue 13's first profile from the range to go: the initial mid-corridor profile is hundreds of km off at the
    end of pre-entry; the first heat-rate step repeats the correction without its C1 step limit, so the same state
    one step later sees less than 50 m of range error (the great-circle range to go against the profile's closed
    form), with C1 still inside its corridor bounds; before this change the 0.4 m/s^2 step limit left >100 km."""
    p = GuidanceParameters()
    g = EntryGuidance(p, model, TARGET)
    g.update(nav(7434.85, 120e3, 1.0))
    bearing = initial_bearing_rad(*EIP, TARGET.latitude_rad, TARGET.longitude_rad)
    lat, lon = destination_point(*EIP, bearing, 2_000_000.0)  # pre-entry flies ~2000 km at nearly entry speed
    heading = math.degrees(initial_bearing_rad(lat, lon, TARGET.latitude_rad, TARGET.longitude_rad))
    state = nav(7300.0, 78e3, 600.0, lat=lat, lon=lon, heading=heading)
    first = g.update(state)
    assert first.range_error_m > 1_000_000.0
    second = g.update(state)
    assert abs(second.range_error_m) < 50.0
    pr = second.profile
    c1_min, c1_max = heat_rate_c1_bounds(model.corridor, pr.c1, pr.c2, pr.c3, pr.heat_rate_junction_speed_mps,
                                         7300.0, p.upper_limit_margin_mps2, p.heat_rate_ceiling_margin_mps2)
    assert c1_min - 1e-9 <= pr.c1 <= c1_max + 1e-9
    assert abs(first.profile.c1 - g.initial_profile.c1) > p.heat_rate_c1_step_max_mps2


def test_phase_sequence_by_speed(model):
    g = EntryGuidance(GuidanceParameters(), model, TARGET)
    g.update(nav(7434.85, 120e3, 1.0))
    g.update(nav(7300.0, 78e3, 600.0))
    out = g.update(nav(g.profile.heat_rate_junction_speed_mps + 310.0, 55e3, 8000.0, drag=15.0))
    assert out.phase == Phase.HEAT_RATE
    # The switch uses the junction V2 of the profile in force at the step (latest correction).
    speed = out.profile.heat_rate_junction_speed_mps + 290.0
    out = g.update(nav(speed, 55e3, 8000.0, drag=15.0))
    assert out.phase == Phase.CONSTANT_DRAG
    # Above V2 the constant-drag phase still flies the quadratic (continuous reference); the
    # corrected D0 moved V2 with it: Q(V2) = D0 (root of C3 v^2 + C2 v + C1 - D0 by numpy).
    pr = out.profile
    assert speed > pr.heat_rate_junction_speed_mps
    assert out.drag_reference_mps2 == pytest.approx(pr.c1 + pr.c2 * speed / 1e3 + pr.c3 * (speed / 1e3) ** 2)
    roots = [1e3 * r.real for r in np.roots([pr.c3, pr.c2, pr.c1 - pr.constant_drag_mps2]) if abs(r.imag) < 1e-12]
    assert min(abs(r - pr.heat_rate_junction_speed_mps) for r in roots) < 1e-6
    # Below V2 the reference is D0.
    out = g.update(nav(pr.heat_rate_junction_speed_mps - 50.0, 55e3, 8000.0, drag=15.0))
    assert out.phase == Phase.CONSTANT_DRAG and out.drag_reference_mps2 == out.profile.constant_drag_mps2
    out = g.update(nav(1990.0, 40e3, 8000.0, drag=20.0))
    assert out.phase == Phase.TRANSITION
    t = out.profile.terminal
    e = 0.5 * 1990.0**2 + 9.80665 * 40e3
    assert out.drag_reference_mps2 == pytest.approx(t.drag_mps2 + out.profile.transition_slope * (e - t.energy_jpkg))
    # Latched: a higher speed does not bring a phase back.
    assert g.update(nav(2500.0, 40e3, 8000.0)).phase == Phase.TRANSITION


def test_no_reference_step_at_the_heat_rate_to_constant_drag_switch(model):
    """The reference is continuous across the HR -> CD switch at V2 + 300 m/s: between the last
    heat-rate step and the first constant-drag step it changes by the quadratic's own change over
    the speed step (Q(V_k) - Q(V_k-1)), not by the jump to D0 (3.6 m/s^2 on the IXV) of the thesis' switch."""
    g = EntryGuidance(GuidanceParameters(), model, TARGET)
    g.update(nav(7434.85, 120e3, 1.0))
    g.update(nav(7300.0, 78e3, 600.0))
    v = g.profile.heat_rate_junction_speed_mps + 305.0
    last_hr = g.update(nav(v, 55e3, 8000.0, drag=15.0))
    v_next = last_hr.profile.heat_rate_junction_speed_mps + 290.0  # the switch uses the profile in force
    first_cd = g.update(nav(v_next, 55e3, 8000.0, drag=15.0))
    assert (last_hr.phase, first_cd.phase) == (Phase.HEAT_RATE, Phase.CONSTANT_DRAG)
    pr = first_cd.profile
    assert pr.c1 == last_hr.profile.c1 and v_next > pr.heat_rate_junction_speed_mps  # CD corrects D0, not C1

    def quad(x):
        return pr.c1 + pr.c2 * x / 1e3 + pr.c3 * (x / 1e3) ** 2
    assert last_hr.drag_reference_mps2 == pytest.approx(quad(v), abs=1e-12)
    assert first_cd.drag_reference_mps2 - last_hr.drag_reference_mps2 == pytest.approx(quad(v_next) - quad(v), abs=1e-9)
    assert first_cd.profile.constant_drag_mps2 - first_cd.drag_reference_mps2 > 1.0  # D0 itself is far above


def test_range_to_go_is_the_great_circle_to_the_target(model):
    g = EntryGuidance(GuidanceParameters(), model, TARGET)
    out = g.update(nav(7434.85, 120e3, 1.0))
    assert out.range_to_go_m == pytest.approx(great_circle_range_m(*EIP, TARGET.latitude_rad, TARGET.longitude_rad))
    assert out.range_to_go_m / 1000.0 == pytest.approx(7103.6, abs=0.1)  # notes: 7103.1 km thesis, 7103.6 recomputed


def test_flight_software_does_not_import_the_plant_or_ros():
    """guidance_node and control_node load without reentry_sim_node or rclpy (flight software vs truth plant)."""
    code = ("import sys, guidance_node, control_node, guidance_node.entry_guidance, control_node.drag_controller;"
            "bad = [m for m in sys.modules if m.split('.')[0] in ('reentry_sim_node', 'rclpy')];"
            "print(bad); sys.exit(1 if bad else 0)")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr


@pytest.mark.parametrize("profile", ["shuttle", "spline"])
def test_the_aim_offset_moves_the_longitudinal_aim_and_nothing_else(model, profile):
    """``range_aim_offset_km`` (the plan's): the longitudinal guidance solves its profile for the great-circle
    range to go less the offset, so after the handover steps the profile predicts that range (to the step's
    tolerance, the closed form against the great circle), 30 km less than with no offset; the reported range to
    go (the target's), the heading error and the bank sign are those of the flight without the offset."""
    bearing = initial_bearing_rad(*EIP, TARGET.latitude_rad, TARGET.longitude_rad)
    lat, lon = destination_point(*EIP, bearing, 2_000_000.0)
    heading = math.degrees(initial_bearing_rad(lat, lon, TARGET.latitude_rad, TARGET.longitude_rad)) + 1.0
    state = nav(7300.0, 78e3, 600.0, lat=lat, lon=lon, heading=heading)
    outs = []
    for offset_km in (0.0, 30.0):
        g = EntryGuidance(GuidanceParameters(profile=profile, range_aim_offset_km=offset_km), model, TARGET)
        g.update(nav(7434.85, 120e3, 1.0))
        for _ in range(6):  # the handover, and the spline's translation (one Newton search per step)
            out = g.update(state)
        outs.append(out)
    plain, aimed = outs
    to_go = great_circle_range_m(lat, lon, TARGET.latitude_rad, TARGET.longitude_rad)
    assert plain.range_to_go_m == aimed.range_to_go_m == pytest.approx(to_go)
    assert plain.predicted_range_m == pytest.approx(to_go, abs=500.0)
    assert aimed.predicted_range_m == pytest.approx(to_go - 30_000.0, abs=500.0)
    assert (aimed.heading_error_rad, aimed.bank_sign) == (plain.heading_error_rad, plain.bank_sign)


def test_after_the_handover_the_reference_rises_from_the_sensed_drag_at_most_the_set_rate(model):
    """A steep handover (heat_rate_handover_drag_rise_per_mps): the first closed-loop step's reference is the
    sensed drag there, not the profile's curve above it (which held the bank down until the drag passed it), and
    after it the reference rises by the set rate per m/s of speed lost until the curve is lower; the profile (its
    C1, D0, the range it predicts) is the one flown with the rise off."""
    rise = GuidanceParameters().heat_rate_handover_drag_rise_per_mps
    assert rise == pytest.approx(0.03)  # the footprint's steep-profile rise limit
    bearing = initial_bearing_rad(*EIP, TARGET.latitude_rad, TARGET.longitude_rad)
    lat, lon = destination_point(*EIP, bearing, 3_000_000.0)  # a near target: the curve high at the handover
    heading = math.degrees(initial_bearing_rad(lat, lon, TARGET.latitude_rad, TARGET.longitude_rad))
    on, off = (EntryGuidance(GuidanceParameters(heat_rate_handover_drag_rise_per_mps=r), model, TARGET)
               for r in (rise, 0.0))
    steps = [(7300.0, 78e3, 600.0, 0.5), (7290.0, 77e3, 700.0, 1.0), (7270.0, 76e3, 800.0, 1.0),
             (7200.0, 75e3, 900.0, 1.0)]
    for g in (on, off):
        g.update(nav(7434.85, 120e3, 1.0, lat=lat, lon=lon, heading=heading))
    for i, (v, h, q, d) in enumerate(steps):
        out_on, out_off = (g.update(nav(v, h, q, lat=lat, lon=lon, heading=heading, drag=d)) for g in (on, off))
        assert out_on.profile == out_off.profile and out_on.predicted_range_m == out_off.predicted_range_m
        curve = out_off.drag_reference_mps2
        assert out_on.drag_reference_mps2 == pytest.approx(min(curve, 0.5 + rise * (7300.0 - v)), abs=1e-12)
        if i < 3:
            assert out_on.drag_reference_mps2 < curve - 0.2  # the ramp, below the curve
    assert out_on.drag_reference_mps2 == curve  # 100 m/s after the handover: back on the curve
