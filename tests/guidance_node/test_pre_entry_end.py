"""The end of pre-entry (``entry_guidance.pre_entry_over``): at the pre-entry dynamic pressure (thesis 3.1,
478.8 Pa), or on a climb with a sensed drag of at least ``pre_entry_climb_exit_drag_mps2``, where a climb starts
at ``pre_entry_climb_exit_flight_path_angle_deg`` (0 deg by default; the spline profile's own -0.3 deg through
``ProfileLaw.shared_parameters``)."""
import math
from dataclasses import replace

import pytest

from guidance_node.entry_guidance import pre_entry_over
from guidance_node.navigation_state import NavigationState
from guidance_node.parameters import GuidanceParameters

P = GuidanceParameters()


def _nav(gamma_deg: float, drag: float, q: float = 300.0) -> NavigationState:
    return NavigationState(300.0, 0.0, 0.0, 80_000.0, 7400.0, math.radians(gamma_deg), 0.0, drag, q)


@pytest.mark.parametrize("gamma_deg,drag,q,angle_deg,over", [
    (-1.0, 0.2, 478.8, 0.0, True),  # the dynamic pressure, whatever the climb
    (-0.2, 1.0, 300.0, 0.0, False),  # still descending
    (0.0, 1.0, 300.0, 0.0, True),  # the pull-out
    (0.0, 0.4, 300.0, 0.0, False),  # too little drag to call it an atmospheric pull-out
    (-0.2, 1.0, 300.0, -0.3, True),  # about to pull out
    (-0.4, 1.0, 300.0, -0.3, False),
])
def test_pre_entry_ends_at_the_dynamic_pressure_or_on_a_climb_with_drag(gamma_deg, drag, q, angle_deg, over):
    p = replace(P, pre_entry_climb_exit_flight_path_angle_deg=angle_deg)
    assert pre_entry_over(_nav(gamma_deg, drag, q), p) is over


def test_the_spline_profile_hands_over_before_the_pull_out(repo):
    """A plant with 6 % more lift and 4 % less drag than the guidance knows pulls out above the altitude where the
    onboard q reaches 478.8 Pa: the Shuttle-style guidance hands over at the pull-out (gamma within a step's
    change of 0), the spline guidance at -0.3 deg, 40-50 s earlier; both through the parameters the profile gives
    the shared logic (``shared_parameters``), which also carry the spline's L/D gain of the cross-range deadband."""
    from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop

    out = {}
    for profile in ("shuttle", "spline"):
        setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml", overrides={
            "guidance_node": {"profile": profile},
            "reentry_sim_node": {"lift_coefficient_scale": 1.06, "drag_coefficient_scale": 0.96}})
        r = fly_closed_loop(setup, pre_entry_bank_rad=math.radians(16.0),
                            stop_when=lambda point, g: g.hold_bank_rad != g.hold_bank_rad)
        out[profile] = (r.points[-2].time_s, math.degrees(r.points[-2].flight_path_angle_rad))
        shared = r.guidance_object.shared_params  # the lateral logic's too: the spline's L/D-narrowed deadband
        assert shared.lateral_crossrange_deadband_lift_gain == (5.0 if profile == "spline" else 0.0)
    assert out["shuttle"][1] == pytest.approx(0.0, abs=0.02)
    assert out["spline"][1] == pytest.approx(-0.3, abs=0.02)
    assert 30.0 < out["shuttle"][0] - out["spline"][0] < 60.0
