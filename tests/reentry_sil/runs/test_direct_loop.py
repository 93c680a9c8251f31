"""Closed-loop acceptance (issue 3): every scenario meets the thesis specification with ONE parameter set.

The parameter set is the shipped one (the two ROS parameter files), loaded once for all cases. Each
case plans the pre-entry bank (sweep), flies closed loop and is judged by the report's own rules
(reentry_sil.reports.report: range error, miss distance, velocity and altitude errors, corridor limits,
bank rate), against the thesis' numbers (range < 10 km, velocity < 0.2 %, altitude < 3 %) and this
project's miss distance < 10 km.
"""
import math

import pytest

from reentry_common.vehicle import load_vehicle
from reentry_sil.planning.footprint import compute_footprint
from reentry_sil.planning.pre_entry import plan_pre_entry_bank
from reentry_sil.reports.report import build_report
from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop
from reentry_sim_node.entry_plant import PlantSettings

SCENARIOS = ["ixv_nominal", "ixv_short_range", "ixv_medium_range", "ixv_long_range", "atlantic_southeast",
             "tasman_heading_omitted"]


def _setup(repo, name, overrides=None) -> FlightSetup:
    """The shipped parameter set (the nodes' config files are generated from the same dataclasses)."""
    return FlightSetup.from_files(repo / "scenarios" / f"{name}.yaml", overrides=overrides)


@pytest.fixture(scope="module")
def vehicle():
    return load_vehicle()


def _fly(repo, name, vehicle):
    setup = _setup(repo, name)
    sc = setup.scenario
    plan = plan_pre_entry_bank(setup)
    result = fly_closed_loop(setup, pre_entry_bank_rad=plan.bank_rad)
    report = build_report(sc, vehicle, PlantSettings(), result.points, result.stop_reason, {}, 0.0,
                          setup.nodes.control.bank_rate_limit_deg_s)
    return sc, result, report


@pytest.mark.parametrize("name", SCENARIOS)
def test_scenario_meets_the_specification(repo, vehicle, name):
    """Thesis spec + miss distance, no corridor limit exceeded, bank rate within 12 deg/s, at the Mach trigger."""
    sc, result, report = _fly(repo, name, vehicle)
    setup = _setup(repo, name)
    t = report["terminal"]
    e = t["errors"]
    assert result.stop_reason == "mach_trigger"
    assert t["mach"] == pytest.approx(1.5, abs=1e-9)
    assert abs(e["range_km"]) < 10.0, e
    assert e["miss_distance_km"] < 10.0, e
    assert abs(e["velocity_pct"]) < 0.2, e
    assert abs(e["altitude_pct"]) < 3.0, e
    assert t["limits_exceeded"] == [], t["peaks"]
    assert t["peaks"]["bank_rate_deg_s"] <= setup.nodes.control.bank_rate_limit_deg_s + 1e-9
    assert all(abs(p.bank_rad) <= math.radians(90.0) + 1e-12 for p in result.points)
    assert t["meets_spec"]
    phases = [g.phase for g in result.guidance]
    assert phases[0] == "pre_entry" and phases[-1] == "transition"
    assert sorted(set(phases), key=phases.index) == ["pre_entry", "heat_rate", "constant_drag", "transition"]


@pytest.mark.parametrize("name", SCENARIOS)
def test_control_quality(repo, vehicle, name):
    """Tracking quality of the shipped set (scripts/gnc_quality.py): no reference step above 1 m/s^2 between
    consecutive closed-loop steps (the HR -> CD switch used to jump by 3.3-4.9 m/s^2), and in the constant-drag
    and transition phases together at most half the steps with the bank command saturated at 0 or 90 deg
    (with gain_multiplier 0.35 about 90 % were: a 0-90 deg limit cycle)."""
    _, result, _ = _fly(repo, name, vehicle)
    setup = _setup(repo, name)
    closed = [(g, c) for g, c in zip(result.guidance, result.commands) if g.phase != "pre_entry"]
    steps = [abs(b[0].drag_reference_mps2 - a[0].drag_reference_mps2) for a, b in zip(closed, closed[1:])]
    assert max(steps) < 1.0
    late = [c for g, c in closed if g.phase in ("constant_drag", "transition")]
    tol = math.radians(0.01)
    saturated = [c for c in late if abs(c.bank_unlimited_rad) <= tol
                 or abs(c.bank_unlimited_rad) >= setup.nodes.control.bank_max_rad - tol]
    assert len(saturated) <= 0.5 * len(late), (len(saturated), len(late))


def test_ixv_footprint_covers_the_thesis_band(repo, vehicle):
    """Thesis Tables 24-25 (4631-7634 km): the steep flight reaches <= 4600 km and the shallow >= 7700 km,
    both ending at the Mach trigger; the steep flight, the one at the upper limit, exceeds no corridor limit."""
    setup = _setup(repo, "ixv_nominal")
    sc = setup.scenario
    fp = compute_footprint(setup)
    assert fp.min_range_km <= 4600.0
    assert fp.max_range_km >= 7700.0
    assert fp.steep.stop_reason == fp.shallow.stop_reason == "mach_trigger"
    lim = vehicle.limits
    for flight in (fp.steep, fp.shallow):
        assert flight.peaks["heat_flux_wpm2"] <= lim.heat_flux_wpm2
        assert flight.peaks["dynamic_pressure_pa"] <= lim.dynamic_pressure_pa
        assert flight.peaks["load_factor_g"] <= lim.load_factor_g
    assert fp.min_range_km < sc.range_to_target_m / 1000.0 < fp.max_range_km


def test_pre_entry_sweep_refuses_skipping_banks(repo, vehicle):
    """The 10 deg pre-entry bank makes the IXV climb back (skip) in pre-entry: it is never chosen there."""
    plan = plan_pre_entry_bank(_setup(repo, "ixv_nominal"))
    ten = plan.candidates[0]
    assert math.degrees(ten.bank_rad) == pytest.approx(10.0) and ten.climbed
    assert plan.bank_rad != ten.bank_rad
    assert len(plan.candidates) == 11


def test_closed_loop_is_deterministic(repo, vehicle):
    """Two flights of the same case give identical trajectories (no randomness, no wall-clock dependence)."""
    a = _fly(repo, "ixv_nominal", vehicle)[1]
    b = _fly(repo, "ixv_nominal", vehicle)[1]
    assert [p.bank_rad for p in a.points] == [p.bank_rad for p in b.points]
    assert a.points[-1] == b.points[-1]


def test_spline_pre_entry_sweep_keeps_the_smallest_bank_whose_ground_flight_meets_the_spec(repo):
    """With the spline profile the sweep flies the candidates whole, closed loop, from the smallest bank up and
    keeps the first that meets the spec. Checked on the short-range scenario (a near target: gentle pull-outs
    end long) by flying every bank up to the kept one again from the start, here, with the report's own
    judgement: every smaller valid bank is out of spec, the kept one in spec with the miss the plan recorded."""
    from reentry_sil.reports.report import closed_loop_terminal

    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_short_range.yaml",
                                   overrides={"guidance_node": {"profile": "spline"}})
    plan = plan_pre_entry_bank(setup, robust=False)  # the profile's rule (the band search's), no corner flights
    ground = setup.on_the_ground()
    valid = [c for c in plan.candidates if math.isfinite(c.range_error_m) and not c.climbed]
    for c in valid:
        if c.bank_rad > plan.bank_rad:
            assert math.isnan(c.flown_miss_m)  # never flown: a smaller bank was kept first
            continue
        t = closed_loop_terminal(ground, fly_closed_loop(ground, pre_entry_bank_rad=c.bank_rad))
        assert t["meets_spec"] == (c.bank_rad == plan.bank_rad), math.degrees(c.bank_rad)
        assert c.flown_miss_m == pytest.approx(1000.0 * t["errors"]["miss_distance_km"], abs=1e-6)


def test_the_spline_and_shuttle_sweeps_refuse_the_same_climbing_banks(repo):
    """Whether a constant pre-entry bank lets the vehicle climb before the pre-entry dynamic pressure is the
    entry's, not the profile's: the Shuttle-style guidance holds such a bank until the pull-out (0 deg) and sees
    the climb; the spline guidance hands over at -0.3 deg, before it, and flies the pre-entry again to see it. Both
    sweeps refuse the same banks of the IXV entry (10 deg), and the spline sweep keeps a bank that does not climb."""
    plans = {p: plan_pre_entry_bank(_setup(repo, "ixv_nominal", {"guidance_node": {"profile": p}}))
             for p in ("shuttle", "spline")}
    climbed = {p: [round(math.degrees(c.bank_rad)) for c in plan.candidates if c.climbed] for p, plan in plans.items()}
    assert climbed["spline"] == climbed["shuttle"] and 10 in climbed["spline"]
    assert round(math.degrees(plans["spline"].bank_rad)) not in climbed["spline"]
