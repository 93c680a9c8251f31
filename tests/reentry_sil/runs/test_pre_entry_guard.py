"""The pre-entry climb guard (guidance_node.entry_guidance.pre_entry_over): a plant with a 3 % denser upper
atmosphere than the guidance's US76 pulls the IXV out above the altitude where the onboard q reaches 478.8 Pa.
Without the guard the constant bank is held through the climb: pre-entry lasts ~880 s (a skip) and the flight
ends hundreds of km long; with it the drag loop takes over at the pull-out and the flight meets the spec. Both fly
the IXV plan's 16 deg (without the guard the plan's corner flights skip too, and it would keep a steeper bank)."""
from reentry_sil.reports.report import build_report
from reentry_sil.runs.direct_loop import fly_closed_loop
from reentry_sil.runs.mission import prepare_mission
from reentry_sim_node.plant_builder import plant_settings

DENSER = {"reentry_sim_node": {"density_perturbation_altitudes_m": [0.0], "density_perturbation_factors": [1.03]}}


def _fly(repo, guidance: dict):
    overrides = {**DENSER, "guidance_node": {"pre_entry_bank_deg": 16.0, **guidance}}  # the IXV plan's bank
    setup = prepare_mission(repo / "scenarios" / "ixv_nominal.yaml", None, overrides, check_footprint=False)
    r = fly_closed_loop(setup.flight)
    handover = next(p.time_s for p, g in zip(r.points, r.guidance) if g.hold_bank_rad != g.hold_bank_rad)
    n = setup.flight.nodes
    report = build_report(setup.scenario, setup.vehicle, plant_settings(n.plant), r.points, r.stop_reason, {}, 0.0,
                          n.control.bank_rate_limit_deg_s)
    return handover, report["terminal"]


def test_the_climb_guard_hands_over_at_the_pull_out_and_the_flight_meets_the_spec(repo):
    handover, terminal = _fly(repo, {})
    assert handover < 450.0
    assert terminal["meets_spec"], terminal["errors"]


def test_without_the_guard_the_same_flight_skips(repo):
    handover, terminal = _fly(repo, {"pre_entry_climb_exit_drag_mps2": 1.0e6})
    assert handover > 800.0
    assert terminal["errors"]["range_km"] > 300.0 and not terminal["meets_spec"]
