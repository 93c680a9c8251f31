"""planning.pre_entry: the aim offset of the pre-flight plan (issue 13). The search's logic against a stand-in flight
with a known linear answer, and real ground flights: a near-edge target the guidance flies long without an offset
is flown to the spec with it, and the nominal IXV flight needs none."""
import math
from dataclasses import replace
from types import SimpleNamespace

import pytest
import yaml

import reentry_sil.planning.pre_entry as pre_entry
from reentry_sil.planning.guidance_band import aimed_at
from reentry_sil.reports.report import closed_loop_terminal
from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop


def _stand_in(monkeypatch, range_error_km):
    """Flights replaced by their range error as a function of the aim offset: ``range_error_km(offset_km)``."""
    flown = []

    def fly(setup, pre_entry_bank_rad=None, start=None):
        flown.append(setup.nodes.guidance.range_aim_offset_km)
        return SimpleNamespace(offset_km=setup.nodes.guidance.range_aim_offset_km, stop_reason="mach_trigger")

    def terminal(setup, result):
        e = range_error_km(result.offset_km)
        return {"errors": {"range_km": e, "miss_distance_km": abs(e)}, "meets_spec": abs(e) < 10.0}

    monkeypatch.setattr(pre_entry, "fly_closed_loop", fly)
    monkeypatch.setattr(pre_entry, "closed_loop_terminal", terminal)
    return flown


def test_the_aim_search_is_a_secant_on_the_range_flown(repo, monkeypatch):
    """Range error 30 - 0.7 x offset km (a flight that gains 0.7 km of range for each km of aim, as near-edge
    flights do, 0.6-1): the first try aims short by the error (30 km: 9 km long left), the second by the secant's
    30 + 9 / 0.7 = 42.86 km, where the error is 0 and the search stops."""
    flown = _stand_in(monkeypatch, lambda x: 30.0 - 0.7 * x)
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml")
    chosen = pre_entry.SweepCandidate(0.5, 0.0, 7000.0, 300.0, False, 30_000.0, 30_000.0, False)
    tries = pre_entry._aim_search(setup, 0.5, chosen)
    assert flown == pytest.approx([30.0, 30.0 + 9.0 / 0.7])
    assert [t.offset_km for t in tries] == pytest.approx([30.0, 42.857142857])
    assert abs(tries[-1].range_error_m) < 1e-6 and tries[-1].meets_spec


def test_the_aim_search_stops_at_its_iterations_and_at_the_offset_bound(repo, monkeypatch):
    """A flight that does not answer its aim (a target beyond the band's edge: always 40 km long) is tried
    ``plan_aim_iterations`` times, the secant's slope held at its least (0.3), and no offset beyond the
    parameter's bound (200 km) is flown; a flight within the tolerance is not flown again."""
    flown = _stand_in(monkeypatch, lambda x: 40.0)
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml")
    chosen = pre_entry.SweepCandidate(0.5, 0.0, 7000.0, 300.0, False, 40_000.0, 40_000.0, False)
    tries = pre_entry._aim_search(setup, 0.5, chosen)
    assert flown == pytest.approx([40.0, 40.0 + 40.0 / 0.3, 200.0])
    assert not any(t.meets_spec for t in tries)
    near = replace(chosen, flown_range_error_m=4_000.0)
    assert pre_entry._aim_search(setup, 0.5, near) == ()
    lone = setup.with_parameters(guidance=replace(setup.nodes.guidance, plan_aim_iterations=0))
    assert pre_entry._aim_search(lone, 0.5, chosen) == ()


def test_the_aim_search_stays_inside_the_bracket_once_flights_end_long_and_short(repo, monkeypatch):
    """The range error against the aim offset of a near-edge far_from_heat_flux target (sweep seed 91, case 78, 3937
    km, pre-entry bank 70 deg), piecewise linear through its flown points (0, 57.1), (57.1, 34.1), (103.5, 10.3),
    (113.8, 8.2), (120.1, 2.3), (141.5, -27.9) km: flat near the answer, steep past it. The secant's first two tries
    bracket it (57.1 km long, 141.8 km short); every later try lies inside the bracket and the search ends within
    the tolerance (5 km). A secant on the two latest flights (both long at 103.7 and 113.9) would have jumped back to
    the short side (113.9 + 8.1 / 0.3 = 141 km)."""
    import numpy as np

    xs, es = [0.0, 57.1, 103.5, 113.8, 120.1, 141.5], [57.1, 34.1, 10.3, 8.2, 2.3, -27.9]
    flown = _stand_in(monkeypatch, lambda x: float(np.interp(x, xs, es)))
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml")
    chosen = pre_entry.SweepCandidate(1.2, 0.0, 7000.0, 300.0, False, 59_300.0, 57_100.0, False)
    tries = pre_entry._aim_search(setup, 1.2, chosen)
    assert flown[:2] == pytest.approx([57.1, 57.1 + 34.1 / (23.0 / 57.1)])
    assert all(57.1 < x < flown[1] for x in flown[2:]) and len(flown) <= 5
    assert abs(tries[-1].range_error_m) <= 5_000.0 and tries[-1].meets_spec


def _aim_try(offset_km, range_km, limits=()):
    terminal = {"errors": {"range_km": range_km, "miss_distance_km": abs(range_km)}, "meets_spec": False,
                "limits_exceeded": list(limits)}
    return pre_entry.AimTry(offset_km, 1000.0 * range_km, False, pre_entry.GroundFlight(terminal, "mach_trigger"))


def test_with_no_aim_flown_to_the_spec_the_least_miss_inside_the_corridor_is_kept():
    """No flight of the search met the spec: the plan flies the try that missed least among those within the corridor
    limits (10.3 km long at 103.5 km of aim), not the offset 0 (57.1 km long) nor a closer one over a limit; with none
    inside the limits, the first (offset 0)."""
    tries = (_aim_try(0.0, 57.1), _aim_try(57.1, 34.1), _aim_try(141.5, -27.9), _aim_try(103.5, 10.3),
             _aim_try(120.0, 1.0, ["heat flux"]))
    assert pre_entry._kept_aim(tries).offset_km == 103.5
    over = tuple(_aim_try(a.offset_km, a.range_error_m / 1000.0, ["heat flux"]) for a in tries)
    assert pre_entry._kept_aim(over).offset_km == 0.0


def test_a_near_edge_target_flown_long_is_flown_to_the_spec_with_its_aim_offset(repo):
    """IXV, Shuttle-style profile, a target 4600 km away (104 km inside the physical near edge, 4496 km), planned as
    the band search plans it (no corner flights): the ground flight without an offset ends more than 10 km long (out
    of the spec); the plan's offset, flown, ends within the search's 5 km tolerance, to the spec, and is the flight
    the plan carries, to the bit."""
    setup = aimed_at(FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml"), 4600.0)
    plan = pre_entry.plan_pre_entry_bank(setup, robust=False)
    plain = closed_loop_terminal(setup, fly_closed_loop(setup, pre_entry_bank_rad=plan.bank_rad))
    assert plain["errors"]["range_km"] > 10.0 and not plain["meets_spec"]
    assert plan.aim_tries and 0.0 < plan.aim_offset_km < plain["errors"]["range_km"]
    aimed = pre_entry.with_plan(setup, plan)
    t = closed_loop_terminal(aimed, fly_closed_loop(aimed, pre_entry_bank_rad=plan.bank_rad))
    assert t["meets_spec"] and abs(t["errors"]["range_km"]) <= setup.nodes.guidance.plan_aim_tolerance_km
    assert plan.flight.terminal == t  # the plan carries that flight (the band search does not fly it again)
    assert plan.parameters() == {"pre_entry_bank_deg": math.degrees(plan.bank_rad),
                                 "range_aim_offset_km": plan.aim_offset_km}


@pytest.mark.parametrize("profile", ["shuttle", "spline"])
def test_the_nominal_flight_needs_no_aim_offset(repo, profile):
    """The IXV's own target: the ground flight ends within the 5 km tolerance, so no offset is searched and the
    flight (and a Monte Carlo around it, planned once on it) is the one without the aim offset; its corner flights
    miss within 2 km at every bank, so the robust rule keeps the gentlest, 16 deg, as the cheaper rules do."""
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml", None,
                                   {"guidance_node": {"profile": profile}})
    plan = pre_entry.plan_pre_entry_bank(setup)
    assert plan.aim_offset_km == 0.0 and plan.aim_tries == ()
    assert math.degrees(plan.bank_rad) == pytest.approx(16.0)
    assert plan.bank_rad == pre_entry.plan_pre_entry_bank(setup, robust=False).bank_rad
    fresh = closed_loop_terminal(setup.on_the_ground(), fly_closed_loop(setup.on_the_ground(),
                                                                        pre_entry_bank_rad=plan.bank_rad))
    assert plan.flight.terminal == fresh  # flown on from the sweep's pre-entry: the same flight as from the start


def test_the_corner_flights_keep_the_bank_that_stays_in_reach_of_a_lofted_vehicle(repo):
    """Spline profile, a 5500 km target from the IXV's entry point: the gentlest bank flown to the spec (16 deg) pulls
    out so high that the long corner (0.07 deg shallower, 10 m/s faster, 7 % more lift: about 2 sigma each) ends
    hundreds of km long; the robust plan keeps the steepest bank, whose corners both end within the 10 km spec
    (measured 1.7 km). Its long corner, flown here again, is independent of the plan's bookkeeping."""
    setup = aimed_at(FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml", None,
                                            {"guidance_node": {"profile": "spline"}}), 5500.0)
    gentle = pre_entry.plan_pre_entry_bank(setup, robust=False)
    robust = pre_entry.plan_pre_entry_bank(setup)
    assert math.degrees(gentle.bank_rad) == pytest.approx(16.0) and math.degrees(robust.bank_rad) > 60.0
    long_corner, short_corner = pre_entry.corner_setups(setup.on_the_ground())
    assert long_corner.nodes.plant.lift_coefficient_scale == pytest.approx(1.07)
    assert short_corner.nodes.plant.entry_flight_path_angle_offset_deg == pytest.approx(-0.07)
    for plan, worse in ((gentle, lambda km: km > 100.0), (robust, lambda km: km < 10.0)):
        t = closed_loop_terminal(long_corner, fly_closed_loop(long_corner, pre_entry_bank_rad=plan.bank_rad))
        assert worse(t["errors"]["miss_distance_km"]), math.degrees(plan.bank_rad)


def test_a_robust_plan_that_misses_falls_back_on_the_band_searchs_rule(tmp_path):
    """A Shuttle-style target 50 km beyond its band's near edge (the seed-131 sweep's case 267, eastward, 4107 km):
    no bank's ground flight meets the spec without an aim, and the corner rule's least miss (58 deg) rests on its
    short-range bounds, so every aim leaves it 16 km long; the band search's rule (the tie rule and its aim offset),
    which accepted the target, flies it to the spec, and the robust plan keeps that."""
    scenario = tmp_path / "near_edge.yaml"
    scenario.write_text(yaml.safe_dump({"name": "near_edge", "eip": {
        "altitude_m": 120000.0, "latitude_deg": -9.469279, "longitude_deg": -83.376226, "velocity_mps": 7415.07,
        "flight_path_angle_deg": -1.22178}, "target": {"latitude_deg": 0.854581, "longitude_deg": -47.801058,
                                                       "altitude_m": 26000.0, "mach": 1.5}}))
    setup = FlightSetup.from_files(scenario)
    cheap = pre_entry.plan_pre_entry_bank(setup, robust=False)
    assert cheap.flight.meets_spec
    corner_rule = pre_entry._planned(setup.on_the_ground(), aim=True, robust=True)
    assert not corner_rule.flight.meets_spec and corner_rule.bank_rad != cheap.bank_rad
    plan = pre_entry.plan_pre_entry_bank(setup)
    assert plan == cheap and plan.flight.meets_spec
