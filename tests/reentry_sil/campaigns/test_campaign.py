"""The campaign engine end to end on the IXV case: the same seed gives the same table bit for bit with one or two
local workers and on a Dask LocalCluster; a campaign interrupted half-way and resumed equals an uninterrupted one;
a crashing case is recorded and the campaign completes; a case flown again through the nodes equals its row."""
import json
import math
import subprocess
from pathlib import Path

import pytest

from reentry_sil.campaigns.campaign import CampaignInputs, CampaignInterrupted, run_campaign
from reentry_sil.campaigns.results import read_rows

DISPERSIONS = """dispersions:
  position_noise_m: {parameter: navigation_node.position_noise_m, distribution: uniform, low: 0.0, high: 50.0}
  accelerometer_bias_mps2:
    {parameter: navigation_node.specific_force_bias_mps2, distribution: normal, three_sigma: 0.01, elements: 3}
  drag_reference_gain: {parameter: control_node.gain_multiplier, distribution: normal, mean: 0.04, three_sigma: 0.01}
"""


@pytest.fixture(scope="module")
def inputs(repo, tmp_path_factory):
    d = tmp_path_factory.mktemp("disp") / "dispersions.yaml"
    d.write_text(DISPERSIONS)
    return CampaignInputs(kind="montecarlo", scenario=str(repo / "scenarios" / "ixv_nominal.yaml"), runs=4, seed=11,
                          dispersions=str(d))


@pytest.fixture(scope="module")
def one_worker(inputs, tmp_path_factory):
    out = tmp_path_factory.mktemp("mc") / "one"
    summary = run_campaign(inputs, out, jobs=1)
    return out, summary


def test_the_campaign_writes_its_table_summary_and_inputs(one_worker):
    out, summary = one_worker
    for name in ("runs.parquet", "runs.csv", "summary.json", "campaign.yaml", "rows.jsonl"):
        assert (out / name).is_file(), name
    assert summary["runs"] == summary["completed"] == 4 and summary["flown"] == 4
    assert summary["in_spec"] + len(summary["failed_cases"]) == 4
    st = summary["statistics_of_absolute_values"]["miss_distance_km"]
    assert set(st) == {"mean", "std", "p50", "p95", "p99", "max"} and st["p50"] <= st["max"]
    rows = read_rows(out)
    assert sorted(rows) == [0, 1, 2, 3] and all(r["status"] == "flown" for r in rows.values())
    assert {"accelerometer_bias_mps2_0", "position_noise_m", "range_error_km", "peak_load_factor_g"} <= set(rows[0])


def test_two_local_workers_give_the_same_table_bit_for_bit(inputs, one_worker, tmp_path):
    out = tmp_path / "two"
    run_campaign(inputs, out, jobs=2)
    assert (out / "runs.csv").read_bytes() == (one_worker[0] / "runs.csv").read_bytes()


def test_a_dask_local_cluster_gives_the_same_table(inputs, one_worker, tmp_path):
    from distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        run_campaign(inputs, tmp_path / "dask", scheduler=cluster.scheduler_address)
    assert (tmp_path / "dask" / "runs.csv").read_bytes() == (one_worker[0] / "runs.csv").read_bytes()


def test_an_interrupted_campaign_resumed_equals_an_uninterrupted_one(inputs, one_worker, tmp_path):
    """Ctrl-C after two cases leaves their table; --resume flies only the other two (none twice)."""
    out = tmp_path / "resumed"

    def stop_after_two(done, total, in_spec):
        if done == 2:
            raise KeyboardInterrupt

    with pytest.raises(CampaignInterrupted, match="2 of 4 cases flown"):
        run_campaign(inputs, out, jobs=1, progress=stop_after_two)
    assert len((out / "runs.csv").read_text().splitlines()) == 3  # header + 2 rows: readable
    flown = []
    run_campaign(inputs, out, jobs=1, resume=True, progress=lambda d, t, s: flown.append(d))
    assert flown == [3, 4]
    assert len((out / "rows.jsonl").read_text().splitlines()) == 4
    assert (out / "runs.csv").read_bytes() == (one_worker[0] / "runs.csv").read_bytes()


def test_ctrl_c_just_after_a_row_is_appended_keeps_that_row_in_the_table(inputs, tmp_path, monkeypatch):
    """Ctrl-C lands anywhere, also between a row's append to rows.jsonl and its bookkeeping (seen in CI on a
    subprocess): the table written on the way out holds every row the file holds."""
    import reentry_sil.campaigns.campaign as campaign

    real = campaign.append_row
    calls = []

    def append_then_interrupt(out_dir, row):
        real(out_dir, row)
        calls.append(row["case_id"])
        if len(calls) == 2:
            raise KeyboardInterrupt

    monkeypatch.setattr(campaign, "append_row", append_then_interrupt)
    out = tmp_path / "late"
    with pytest.raises(CampaignInterrupted, match="2 of 4 cases flown"):
        run_campaign(inputs, out, jobs=1)
    assert sorted(read_rows(out)) == [0, 1]
    assert len((out / "runs.csv").read_text().splitlines()) == 3  # header + the 2 rows of the file


def test_a_torn_last_row_is_ignored_and_flown_again(inputs, one_worker, tmp_path):
    """A kill in the middle of an append leaves a partial line: reading skips it, so --resume flies that case."""
    out = tmp_path / "torn"
    with pytest.raises(CampaignInterrupted):
        run_campaign(inputs, out, jobs=1, progress=lambda d, t, s: (_ for _ in ()).throw(KeyboardInterrupt)
                     if d == 3 else None)
    with open(out / "rows.jsonl", "a") as f:
        f.write('{"case_id": 3, "sta')
    assert sorted(read_rows(out)) == [0, 1, 2]
    run_campaign(inputs, out, jobs=1, resume=True)
    assert (out / "runs.csv").read_bytes() == (one_worker[0] / "runs.csv").read_bytes()


def test_a_crashing_case_is_recorded_and_the_campaign_completes(inputs, tmp_path, monkeypatch):
    import reentry_sil.campaigns.flight as flight

    real = flight.fly_closed_loop

    def crash_on_case_1(setup, *args, **kwargs):
        if setup.nodes.navigation.noise_seed == flight_seed[1]:
            raise ZeroDivisionError("injected")
        return real(setup, *args, **kwargs)

    from reentry_sil.campaigns.campaign import prepare_campaign

    flight_seed = [c.seed for c in prepare_campaign(inputs)[1]]
    monkeypatch.setattr(flight, "fly_closed_loop", crash_on_case_1)
    summary = run_campaign(inputs, tmp_path / "crash", jobs=1)
    rows = read_rows(tmp_path / "crash")
    assert rows[1]["status"] == "failed" and rows[1]["error"].startswith("ZeroDivisionError: injected (")
    assert summary["completed"] == 4 and summary["crashed"] == 1 and 1 in summary["failed_cases"]
    assert all(rows[i]["status"] == "flown" for i in (0, 2, 3))


def test_a_case_flown_again_through_the_nodes_equals_its_row(one_worker, reentry_sil_exe, tmp_path):
    """reentry-sil run --campaign D --case 2: in-process nodes, the case's dispersions, its bag; the terminal
    state equals the row to 1e-9 (relative)."""
    out, _ = one_worker
    res = subprocess.run([str(reentry_sil_exe), "run", "--campaign", str(out), "--case", "2", "--out",
                          str(tmp_path / "case2")], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert "terminal state equals the campaign row" in res.stdout
    report = json.loads((tmp_path / "case2" / "report.json").read_text())
    row = read_rows(out)[2]
    for key in ("time_s", "altitude_m", "latitude_deg", "longitude_deg", "velocity_mps"):
        assert report["terminal"][key] == pytest.approx(row[f"terminal_{key}"], rel=1e-9), key
    assert (tmp_path / "case2" / "bag" / "metadata.yaml").is_file()


@pytest.mark.parametrize("args,fragment", [
    (["montecarlo", "--runs", "0"], "--runs: expected a number >= 1, got 0"),
    (["montecarlo", "--runs", "2", "--dispersions", "/nonexistent.yaml"], "dispersion file not found"),
    (["sweep-params", "--grid", "control_node.kp=1:0:1"], "STEP > 0 and STOP >= START"),
    (["sweep-params", "--grid", "control_node.kpp=1,2"], "unknown parameter 'control_node.kpp'"),
])
def test_bad_campaign_input_is_one_line(repo, reentry_sil_exe, tmp_path, args, fragment):
    res = subprocess.run([str(reentry_sil_exe), *args, "--scenario", str(repo / "scenarios" / "ixv_nominal.yaml"),
                          "--out", str(tmp_path / "c")], capture_output=True, text=True, timeout=120)
    assert res.returncode == 2, res.stderr
    lines = res.stderr.strip().splitlines()
    assert fragment in lines[-1] and "Traceback" not in res.stderr, res.stderr


def test_a_sweep_draws_the_eligible_entry_map(repo, tmp_path):
    """Three entry points west of the IXV target at 5000-7000 km: planned and flown, the map as PNG and GeoJSON."""
    from reentry_sil.campaigns.plots import draw_campaign_plots

    spec = {"grid": {"range_km": [5000.0, 7000.0], "bearing_deg": [262.0], "heading_offset_deg": [None]}}
    inputs = CampaignInputs(kind="sweep", scenario=str(repo / "scenarios" / "ixv_nominal.yaml"), runs=2, sweep=spec)
    summary = run_campaign(inputs, tmp_path / "sw", jobs=2)
    assert summary["completed"] == 2
    files = draw_campaign_plots(tmp_path / "sw")
    assert {f.name for f in files} == {"eligible_entry_map.png", "eligible_entry_map.geojson"}
    geo = json.loads((tmp_path / "sw" / "plots" / "eligible_entry_map.geojson").read_text())
    points = [f for f in geo["features"] if f["geometry"]["type"] == "Point"]
    assert len(points) == 2 and all(-180.0 <= p["geometry"]["coordinates"][0] <= 180.0 for p in points)
    assert all(math.isfinite(p["properties"]["range_km"]) for p in points)
    assert Path(files[0]).stat().st_size > 10_000
