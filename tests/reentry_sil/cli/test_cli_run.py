"""``reentry-sil run`` as a user meets it: the report, determinism, and one-line errors."""
import json
import subprocess

import pytest

TERMINAL_KEYS = {"time_s", "altitude_m", "latitude_deg", "longitude_deg", "velocity_mps", "mach"}


def _run(exe, *args, cwd=None):
    return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, timeout=120, cwd=cwd)


def test_open_loop_run_writes_the_report(reentry_sil_exe, repo, tmp_path):
    """The IXV scenario flown at a constant 50 deg bank reaches Mach 1.5 and reports its terminal state."""
    out = tmp_path / "out"
    res = _run(reentry_sil_exe, "run", "--scenario", repo / "scenarios/ixv_nominal.yaml",
               "--open-loop-bank-deg", 50, "--out", out)
    assert res.returncode == 0, res.stderr
    report = json.loads((out / "report.json").read_text())
    assert TERMINAL_KEYS <= set(report["terminal"])
    assert report["stop_reason"] == "mach_trigger"
    assert report["terminal"]["mach"] == pytest.approx(1.5, abs=1e-9)
    assert report["wall_time_s"] > 0.0
    assert "terminal state" in res.stdout


def test_the_same_run_twice_gives_identical_report_bytes(reentry_sil_exe, repo, tmp_path):
    """Two separate processes write byte-identical reports, but for the line of the measured wall time."""
    reports = []
    for name in ("a", "b"):
        res = _run(reentry_sil_exe, "run", "--scenario", repo / "scenarios/ixv_nominal.yaml",
                   "--open-loop-bank-deg", 35, "--out", tmp_path / name)
        assert res.returncode == 0, res.stderr
        lines = (tmp_path / name / "report.json").read_bytes().splitlines()
        reports.append([line for line in lines if b'"wall_time_s"' not in line])
    assert len(reports[0]) > 20
    assert reports[0] == reports[1]


GOOD = """\
eip: {altitude_m: 120000.0, latitude_deg: -4.48, longitude_deg: 173.48, velocity_mps: 7434.85,
      heading_deg: 86.69, flight_path_angle_deg: -1.2}
target: {latitude_deg: 3.2721, longitude_deg: -123.1265, altitude_m: 26000.0, mach: 1.5}
"""


@pytest.mark.parametrize(
    "scenario_text,extra,fragment",
    [
        (GOOD.replace("7434.85", ".nan"), [], "eip.velocity_mps: must be a finite number"),
        (GOOD.replace("mach: 1.5", "mach: 1.5, machh: 2"), [], "target.machh: unknown key"),
        ("eip: {altitude_m: [\n", [], "malformed YAML"),
        (None, [], "scenario file not found"),
        (GOOD, ["--vehicle", "/nonexistent/vehicle.yaml"], "vehicle file not found"),
        (GOOD, ["--open-loop-bank-deg", "nan"], "expected a finite number"),
        (GOOD, ["--open-loop-bank-deg", "400"], "--open-loop-bank-deg must be within"),
        (GOOD, ["--bogus"], "unrecognized arguments: --bogus"),
    ],
)
def test_user_mistakes_get_one_line_and_exit_2(reentry_sil_exe, tmp_path, scenario_text, extra, fragment):
    scenario = tmp_path / "s.yaml"
    if scenario_text is not None:
        scenario.write_text(scenario_text)
    args = ["run", "--scenario", scenario, "--out", tmp_path / "out"]
    if not any(a == "--open-loop-bank-deg" for a in extra):
        args += ["--open-loop-bank-deg", "40"]
    res = _run(reentry_sil_exe, *args, *extra)
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    assert lines[0].startswith("reentry-sil: error: ")
    assert fragment in lines[0]
    assert "Traceback" not in res.stderr


def test_closed_loop_run_reports_errors_peaks_limits_and_the_table(reentry_sil_exe, repo, tmp_path):
    """Without --open-loop-bank-deg the run flies closed loop; the terminal block carries the issue's keys."""
    res = _run(reentry_sil_exe, "run", "--scenario", repo / "scenarios/ixv_nominal.yaml", "--out", tmp_path)
    assert res.returncode == 0, res.stderr
    report = json.loads((tmp_path / "report.json").read_text())
    t = report["terminal"]
    assert {"target", "errors", "peaks", "limits", "heat_load_jpm2", "meets_spec", "wall_time_s"} <= set(t)
    assert set(t["errors"]) == {"range_km", "miss_distance_km", "velocity_pct", "altitude_pct"}
    assert set(t["peaks"]) == set(t["limits"]) == {"heat_flux_wpm2", "dynamic_pressure_pa", "load_factor_g",
                                                   "bank_rate_deg_s"}
    assert t["meets_spec"] is True and report["mode"]["guidance"] == "closed_loop"
    assert t["target"]["velocity_mps"] == pytest.approx(448.58, abs=0.01)
    assert report["footprint"]["min_range_km"] < t["target"]["range_km"] < report["footprint"]["max_range_km"]
    for word in ("Nominal", "Actual", "Guidance error", "Velocity", "Altitude", "Range", "Miss distance"):
        assert word in res.stdout
    assert "pre-entry bank 16.0 deg" in res.stderr and "corner flights" in res.stderr  # the plan's line
    assert "may miss" not in res.stderr and "aimed" not in res.stderr  # mid-band: robust, no aim offset
    sweep = report["guidance"]["pre_entry_sweep"]
    kept = next(c for c in sweep if c["bank_deg"] == pytest.approx(16.0))
    assert kept["corner_miss_km"] < 10.0 and report["guidance"]["aim_tries"] == []
    assert report["guidance"]["range_aim_offset_km"] == 0.0


def test_target_outside_the_footprint_is_refused_before_flight(reentry_sil_exe, tmp_path):
    """A target 10000 km away (beyond the 9028 km shallow flight) gets one line with the band and the range, exit 2."""
    far = GOOD.replace("latitude_deg: 3.2721, longitude_deg: -123.1265", "latitude_deg: 4.0, longitude_deg: -97.0")
    scenario = tmp_path / "far.yaml"
    scenario.write_text(far)
    res = _run(reentry_sil_exe, "run", "--scenario", scenario, "--out", tmp_path / "out")
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in res.stderr
    assert "target out of reach" in lines[0] and "the guidance reaches" in lines[0]
    assert "physical footprint" in lines[0]
    assert not (tmp_path / "out" / "report.json").exists()


def test_a_target_inside_the_physical_footprint_but_outside_the_accepted_band_is_refused(reentry_sil_exe, tmp_path):
    """4560 km: inside the open-loop footprint (from ~4500 km) but short of the nearest target the guidance flies
    to the spec (~4610 km, the guidance band's near flight + 50 km): refused before flight, the one line naming
    both bands."""
    near = GOOD.replace("latitude_deg: 3.2721, longitude_deg: -123.1265",
                        "latitude_deg: 0.452518, longitude_deg: -145.815908")
    scenario = tmp_path / "near.yaml"
    scenario.write_text(near)
    res = _run(reentry_sil_exe, "run", "--scenario", scenario, "--out", tmp_path / "out", "--mode", "direct")
    assert res.returncode == 2
    (line,) = res.stderr.strip().splitlines()
    assert "desired range is 4560.0 km" in line and "guidance band" in line and "physical footprint" in line


def test_footprint_command_writes_the_band(reentry_sil_exe, repo, tmp_path):
    res = _run(reentry_sil_exe, "footprint", "--scenario", repo / "scenarios/ixv_nominal.yaml", "--out", tmp_path)
    assert res.returncode == 0, res.stderr
    fp = json.loads((tmp_path / "footprint.json").read_text())
    assert fp["min_range_km"] <= 4600.0 and fp["max_range_km"] >= 7700.0
    assert fp["target_inside"] is True
