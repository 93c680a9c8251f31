"""The Shuttle-style profile's steep handover (guidance_node.heat_rate_handover_drag_rise_per_mps): a high-latitude
southward entry (tests/reentry_sil/conftest.py: the seed-131 sweep case 150) steepens to -2 deg of flight-path angle in
pre-entry whatever its bank. Aimed 4300 km away, near its band's near edge, the profile's curve at the handover
is ~2 m/s^2 above the sensed drag; the drag loop holds the bank down until the drag passes it, and the pull-out
peaks over the vehicle's heat-flux limit (1 MW/m^2, vehicle data) at every pre-entry bank. With the reference
rising from the sensed drag at 0.03 m/s^2 per m/s, the drag loop rolls wings-level at the handover and the same
flight stays under the limit and meets the spec."""
from reentry_sil.reports.report import closed_loop_terminal
from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop


def _terminal(scenario, rise: float) -> dict:
    guidance = {"pre_entry_bank_deg": 10.0, "heat_rate_handover_drag_rise_per_mps": rise}
    setup = FlightSetup.from_files(scenario, None, {"guidance_node": guidance})
    return closed_loop_terminal(setup, fly_closed_loop(setup))


def test_the_rising_reference_pulls_a_steep_handover_out_under_the_heat_flux_limit(steep_entry_scenario):
    terminal = _terminal(steep_entry_scenario, 0.03)
    assert terminal["peaks"]["heat_flux_wpm2"] < 1.0e6
    assert terminal["meets_spec"], terminal["errors"]


def test_with_the_profile_curve_from_the_handover_the_same_flight_exceeds_it(steep_entry_scenario):
    terminal = _terminal(steep_entry_scenario, 0.0)
    assert terminal["peaks"]["heat_flux_wpm2"] > 1.01e6
    assert terminal["limits_exceeded"] == ["heat_flux_wpm2"]
