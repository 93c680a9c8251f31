"""The footprint's steep (minimum-range) flight: a flight the vehicle makes within its corridor limits (the vehicle
data's heat flux, dynamic pressure and load factor), at the thesis' 70 deg pre-entry bank where it can."""
import pytest

from reentry_sil.planning import footprint
from reentry_sil.reports.report import describe_limits_exceeded
from reentry_sil.runs.direct_loop import FlightSetup


def _inside(flight, limits) -> bool:
    return not describe_limits_exceeded(flight.peaks, limits)


def test_the_ixv_steep_flight_keeps_the_thesis_bank(repo):
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml")
    fp = footprint.compute_footprint(setup)
    assert fp.steep.pre_entry_bank_deg == pytest.approx(70.0)
    assert _inside(fp.steep, setup.guidance_vehicle.limits)


def test_a_steep_entry_over_a_limit_at_70_deg_takes_a_smaller_bank_inside_the_corridor(steep_entry_scenario):
    """The high-latitude southward entry: at 70 deg every margin of the steep profile (2 to 12 m/s^2 below the
    upper limit) pulls out over the heat-flux limit (all flown here; the widest 1.02 MW/m^2); the footprint's
    steep flight then comes from a smaller bank, inside every limit, and is shorter than the 70 deg one: the
    lower bank pulls out gentler and follows a higher profile (until the nineteenth session the near edge was that
    70 deg flight over the limit, 4276 km against 3621 km at 30 deg)."""
    setup = FlightSetup.from_files(steep_entry_scenario).on_the_ground()
    limits = setup.guidance_vehicle.limits
    settings = footprint.footprint_settings_for(setup.nodes.guidance)
    at_70, inside = footprint._steep_flight(setup, settings, footprint._boundary_terminal(setup), 70.0)
    assert not inside and at_70.peaks["heat_flux_wpm2"] > limits.heat_flux_wpm2
    fp = footprint.compute_footprint(setup)
    assert fp.steep.pre_entry_bank_deg < 70.0 and fp.steep.stop_reason == "mach_trigger"
    assert _inside(fp.steep, limits), fp.steep.peaks
    assert fp.steep.peaks["heat_flux_wpm2"] <= limits.heat_flux_wpm2
    assert fp.min_range_km < at_70.range_km - 300.0
