"""planning.reach / guidance_band: the guidance band covers the physical footprint, and is what the guidance
flies to: a target near each accepted edge is flown to the spec, one beyond the far edge is not reached."""
import math

import pytest

from reentry_sil.planning.guidance_band import aimed_at
from reentry_sil.planning.pre_entry import plan_pre_entry_bank, with_plan
from reentry_sil.planning.reach import reach
from reentry_sil.reports.report import closed_loop_terminal
from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop


@pytest.fixture(scope="module")
def ixv(repo):
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml")
    return setup, reach(setup)


def _fly(setup: FlightSetup) -> dict:
    """Planned and flown as `run` flies it: the plan's bank and aim offset."""
    plan = plan_pre_entry_bank(setup)
    setup = with_plan(setup, plan)
    return closed_loop_terminal(setup, fly_closed_loop(setup, pre_entry_bank_rad=plan.bank_rad))


def test_the_guidance_band_covers_the_physical_footprint(ixv):
    """The near edge is the steep boundary's (within 50 km); the far edge reaches the shallow boundary's to
    within a tenth of the band: the shallow profile keeps 0.02 g above the ceiling, the guidance's heat-rate
    bound none (thesis Fig. 48), so the guidance may fly a little farther. Issue 13 asks a ratio >= 0.9."""
    _, r = ixv
    fp, band = r.footprint, r.band
    width = fp.max_range_km - fp.min_range_km
    assert fp.min_range_km - 50.0 <= band.min_range_km < band.max_range_km <= fp.max_range_km + 0.1 * width
    assert band.near_stop_reason == band.far_stop_reason == "mach_trigger"
    d = r.as_dict()
    assert band.min_range_km + band.margin_km <= d["accepted_min_range_km"] < d["accepted_max_range_km"] \
        <= band.max_range_km - band.margin_km
    assert d["guidance_band_width_ratio"] >= 0.9 and d["accepted_band_width_ratio"] >= 0.9


def test_targets_at_the_accepted_edges_are_flown_to_spec_and_beyond_the_far_edge_are_not(ixv):
    setup, r = ixv
    lo, hi = r.band.accepted_km
    for km in (lo + 0.02 * (hi - lo), hi - 0.02 * (hi - lo)):  # inside the edges the band computation flew
        assert _fly(aimed_at(setup, km))["meets_spec"], km
    beyond = _fly(aimed_at(setup, r.band.max_range_km + 150.0))
    assert beyond["errors"]["range_km"] < -50.0 and not beyond["meets_spec"]
    assert math.isfinite(r.band.max_range_km)
