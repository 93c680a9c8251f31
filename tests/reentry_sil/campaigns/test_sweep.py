"""campaigns.sweep / flight.place_in_band: random entry points with targets placed across each entry's own band.

Validates, against the great-circle formulas and the bands computed separately by ``planning.reach``:
the fraction 0 and 1 put the target at the accepted band's near and far edges (range from the entry point),
the entry point and the initial bearing to the target stay as drawn, and drawing ``band_fraction`` leaves
every other draw of a seed unchanged. And an entry point whose least loaded flight already exceeds a corridor
limit is refused with that limit named, by the physics, not by the guidance.
"""
import math

import pytest

from reentry_common.config import ConfigError
from reentry_common.earth import great_circle_range_m, initial_bearing_rad
from reentry_common.scenario import scenario_from_mapping
from reentry_sil.campaigns.flight import place_in_band
from reentry_sil.campaigns.sweep import sweep_cases
from reentry_sil.planning.reach import reach
from reentry_sil.runs.direct_loop import FlightSetup

_SPEC = {"random": True, "target_latitude_deg": [-45.0, 45.0], "eastward_fraction": 0.7,
         "bounds": {"range_km": [6000.0, 7000.0]}}


def test_band_fraction_is_drawn_last_and_leaves_the_other_draws_alone(repo):
    scenario = repo / "scenarios" / "ixv_nominal.yaml"
    plain = sweep_cases(scenario, _SPEC, 5, 11)
    banded = sweep_cases(scenario, {**_SPEC, "band_fraction": [0.0, 1.0]}, 5, 11)
    for a, b in zip(plain, banded):
        assert {k: v for k, v in b.values.items() if k != "band_fraction"} == a.values
        assert 0.0 <= b.values["band_fraction"] <= 1.0
        assert b.scenario == a.scenario


def test_fractions_zero_and_one_put_the_target_on_the_accepted_edges(repo):
    case = sweep_cases(repo / "scenarios" / "ixv_nominal.yaml", {**_SPEC, "band_fraction": [0.0, 1.0]}, 1, 3)[0]
    drawn = scenario_from_mapping(case.scenario, "case")
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml")
    setup = FlightSetup.from_parameters(setup.nodes, drawn)
    lo, hi = reach(setup).band.accepted_km
    e, t = drawn.eip, drawn.target
    bearing = initial_bearing_rad(e.latitude_rad, e.longitude_rad, t.latitude_rad, t.longitude_rad)
    for fraction, expected_km in ((0.0, lo), (1.0, hi)):
        mapping, _ = place_in_band(setup, case.scenario, fraction)
        placed = scenario_from_mapping(mapping, "placed")
        assert placed.eip == drawn.eip
        pt = placed.target
        assert great_circle_range_m(e.latitude_rad, e.longitude_rad, pt.latitude_rad, pt.longitude_rad) / 1e3 \
            == pytest.approx(expected_km, abs=0.01)
        assert initial_bearing_rad(e.latitude_rad, e.longitude_rad, pt.latitude_rad, pt.longitude_rad) \
            == pytest.approx(bearing, abs=1e-9)


def test_an_entry_whose_least_loaded_flight_exceeds_the_heat_flux_limit_is_refused(repo):
    """Westward at -1.22 deg from 2950 km: the shallow boundary flight peaks near 1380 kW/m^2 (limit 1000)."""
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml")
    mapping = {"name": "westward_steep",
               "eip": {"altitude_m": 120000.0, "latitude_deg": -18.6929, "longitude_deg": -71.0185,
                       "velocity_mps": 7431.5, "flight_path_angle_deg": -1.2194},
               "target": {"latitude_deg": -22.0413, "longitude_deg": -99.1215, "altitude_m": 26000.0, "mach": 1.5}}
    steep = FlightSetup.from_parameters(setup.nodes, scenario_from_mapping(mapping, "westward"))
    with pytest.raises(ConfigError, match="even the shallow boundary flight.*heat-flux limit") as err:
        reach(steep)
    peak = float(str(err.value).split("heat-flux limit (")[1].split(" kW")[0])
    assert 1000.0 < peak < 2000.0 and math.isfinite(peak)


def test_the_accepted_near_edge_of_a_steep_polar_entry_is_flown_inside_the_corridor(repo):
    """A north-east flight from 64 deg S at -1.08 deg, whose least-error pre-entry bank (70 deg) took its short
    flights over the heat-flux limit: a target just inside the accepted near edge is flown inside every limit
    and to the spec (the plant's own peaks and report, not the band's bookkeeping)."""
    from reentry_sil.planning.guidance_band import aimed_at
    from reentry_sil.planning.pre_entry import plan_pre_entry_bank
    from reentry_sil.reports.report import closed_loop_terminal
    from reentry_sil.runs.direct_loop import fly_closed_loop

    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml")
    mapping = {"name": "south_polar",
               "eip": {"altitude_m": 120000.0, "latitude_deg": -64.3888, "longitude_deg": 28.1896,
                       "velocity_mps": 7406.48, "flight_path_angle_deg": -1.08426},
               "target": {"latitude_deg": -41.3985, "longitude_deg": 73.4485, "altitude_m": 26000.0, "mach": 1.5}}
    entry = FlightSetup.from_parameters(setup.nodes, scenario_from_mapping(mapping, "south_polar"))
    lo, hi = reach(entry).band.accepted_km
    aimed = aimed_at(entry, lo + 0.01 * (hi - lo))
    flight = fly_closed_loop(aimed, pre_entry_bank_rad=plan_pre_entry_bank(aimed).bank_rad)
    terminal = closed_loop_terminal(aimed, flight)
    assert max(p.heat_flux_wpm2 for p in flight.points) <= aimed.plant_vehicle.limits.heat_flux_wpm2
    assert terminal["meets_spec"], terminal["errors"]


def test_the_band_search_moves_the_near_aim_out_and_the_accepted_edges_in(repo, monkeypatch):
    """The search logic alone (flights replaced by a stand-in with known answers): a near flight over a limit
    moves the aim out by a tenth of the physical band; an accepted edge not flown to the spec moves inward by
    4 % of the band, each until a flight passes; an edge that passes after a miss is halved toward the miss twice
    (here 7814 km misses, 7678 passes, then 7746 and 7780 pass: the edge is the stand-in's 7800 km to 1 %)."""
    import reentry_sil.planning.guidance_band as gb

    aims = []

    def fake(setup, km, as_target=True):
        aims.append(km)
        over = ["heat"] if km < 4200.0 else []
        return gb._Flown(min(km, 8000.0), "mach_trigger", over, 4350.0 <= km <= 7800.0)

    monkeypatch.setattr(gb, "_fly", fake)
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml")
    band = gb.guidance_band(setup, 4000.0, 9000.0)
    width = 7950.0 - 4550.0
    assert aims == pytest.approx([gb._FAR_KM, 4000.0, 4500.0, 4550.0, 7950.0, 7950.0 - 0.04 * width,
                                  7950.0 - 0.08 * width, 7950.0 - 0.06 * width, 7950.0 - 0.05 * width])
    assert band.min_range_km == 4500.0 and band.max_range_km == 8000.0
    assert band.accepted_min_km == 4550.0  # 4500 + 50 km margin: flown to the spec at once, nothing to halve
    assert band.accepted_max_km == pytest.approx(7950.0 - 0.05 * width)  # 7780 km: the outermost pass


def test_no_edge_flown_to_the_spec_leaves_the_accepted_band_empty_and_refuses_in_one_line(repo, monkeypatch):
    """The search logic alone (stand-in flights): when no accepted-edge try meets the spec the near edge stops at
    the far one (never past it), the accepted band is empty, and `run`'s check and a sweep's placement refuse
    every target in one line naming both bands; the earlier rule kept the last failed try as the edge."""
    import reentry_sil.planning.guidance_band as gb
    from reentry_sil.planning import reach as reach_module
    from reentry_sil.planning.reach import TargetOutOfReach, check_reach

    aims = []

    def fake(setup, km, as_target=True):
        aims.append(km)
        return gb._Flown(min(km, 8000.0), "mach_trigger", [], False)

    monkeypatch.setattr(gb, "_fly", fake)
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml")
    band = gb.guidance_band(setup, 4000.0, 9000.0)
    near_tries = aims[2:]
    assert len(near_tries) == gb._EDGE_TRIES and max(near_tries) <= 7950.0
    assert band.accepted_empty and math.isnan(band.accepted_min_km)
    fp = type("Footprint", (), {"min_range_km": 4000.0, "max_range_km": 9000.0})()
    r = reach_module.Reach(fp, band)
    assert r.as_dict()["accepted_band_width_ratio"] == 0.0 and r.as_dict()["accepted_min_range_km"] is None
    monkeypatch.setattr(reach_module, "reach", lambda s: r)
    with pytest.raises(TargetOutOfReach) as exc:
        check_reach(setup)
    message = str(exc.value)
    assert "\n" not in message and "no target near the band's edges was flown to the spec" in message
    with pytest.raises(TargetOutOfReach):
        place_in_band(setup, {"target": {}}, 0.5)


def test_envelope_report_names_geometries_and_refuses_a_missing_table_in_one_line(repo, tmp_path):
    """scripts/envelope_report.py: an entry point 270 deg from the target flies east (course 90 deg), 0 deg south,
    90 deg west, 180 deg north; a folder without a table is one error line, exit 2."""
    import subprocess
    import sys

    sys.path.insert(0, str(repo / "scripts"))
    try:
        from envelope_report import geometry
    finally:
        sys.path.pop(0)
    assert [geometry(b) for b in (270.0, 0.0, 90.0, 180.0, 225.0, 314.0)] == \
        ["eastward", "southward", "westward", "northward", "eastward", "eastward"]
    res = subprocess.run([sys.executable, str(repo / "scripts" / "envelope_report.py"), str(tmp_path)],
                         capture_output=True, text=True)
    assert res.returncode == 2 and len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr
