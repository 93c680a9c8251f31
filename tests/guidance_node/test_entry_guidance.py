"""EntryGuidance per-step law: phases, correction direction, bounds, and flight-software import hygiene."""
import math
import subprocess
import sys

import pytest

from guidance_node.entry_guidance import EntryGuidance, GuidanceTarget, Phase, build_guidance_model
from guidance_node.navigation_state import NavigationState
from guidance_node.parameters import GuidanceParameters
from reentry_common.earth import great_circle_range_m
from reentry_common.vehicle import load_vehicle

TARGET = GuidanceTarget(math.radians(3.2721), math.radians(-123.1265), 26_000.0, 1.5)
EIP = (math.radians(-4.48), math.radians(173.48))


@pytest.fixture(scope="module")
def model():
    return build_guidance_model(load_vehicle(), *EIP, TARGET)


def nav(speed, altitude, q, lat=EIP[0], lon=EIP[1], heading=86.69, drag=2.0):
    return NavigationState(0.0, lat, lon, altitude, speed, 0.0, math.radians(heading), drag, q)


def test_pre_entry_holds_the_planned_bank_until_478_pa(model):
    g = EntryGuidance(GuidanceParameters(), model, TARGET, pre_entry_bank_rad=math.radians(34.0))
    out = g.update(nav(7434.85, 120e3, 1.0))
    assert out.phase == Phase.PRE_ENTRY and out.hold_bank_rad == pytest.approx(math.radians(34.0))
    assert out.bank_sign == -1.0  # heading 2.6 deg right of the target: bank left
    assert g.update(nav(7400.0, 81e3, 478.7)).phase == Phase.PRE_ENTRY
    out = g.update(nav(7399.0, 80.9e3, 478.8))
    assert out.phase == Phase.HEAT_RATE and out.hold_bank_rad is None


def test_range_too_long_lowers_the_reference_and_the_bounds_hold(model):
    """R_togo > R_pred: C1 decreases (dR/dC1 < 0, thesis eq. 81), at most 0.4 per step, never below its bound."""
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
    c1_min, _ = g._c1_bounds(out.profile, 7300.0)
    assert out.profile.c1 >= c1_min - 1e-9
    assert out.profile.heat_rate_drag_mps2(7300.0) < g.initial_profile.heat_rate_drag_mps2(7300.0)


def test_phase_sequence_by_speed(model):
    g = EntryGuidance(GuidanceParameters(), model, TARGET)
    g.update(nav(7434.85, 120e3, 1.0))
    g.update(nav(7300.0, 78e3, 600.0))
    out = g.update(nav(g.profile.heat_rate_end_speed_mps + 310.0, 55e3, 8000.0, drag=15.0))
    assert out.phase == Phase.HEAT_RATE
    # The switch uses the junction V2 of the profile in force at the step (latest correction).
    out = g.update(nav(out.profile.heat_rate_end_speed_mps + 290.0, 55e3, 8000.0, drag=15.0))
    assert out.phase == Phase.CONSTANT_DRAG and out.drag_reference_mps2 == out.profile.constant_drag_mps2
    out = g.update(nav(1990.0, 40e3, 8000.0, drag=20.0))
    assert out.phase == Phase.TRANSITION
    t = out.profile.terminal
    e = 0.5 * 1990.0**2 + 9.80665 * 40e3
    assert out.drag_reference_mps2 == pytest.approx(t.drag_mps2 + out.profile.transition_slope * (e - t.energy_jpkg))
    # Latched: a higher speed does not bring a phase back.
    assert g.update(nav(2500.0, 40e3, 8000.0)).phase == Phase.TRANSITION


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
