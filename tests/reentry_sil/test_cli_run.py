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


def test_closed_loop_without_guidance_is_refused_clearly(reentry_sil_exe, repo, tmp_path):
    res = _run(reentry_sil_exe, "run", "--scenario", repo / "scenarios/ixv_nominal.yaml", "--out", tmp_path)
    assert res.returncode == 2
    assert "--open-loop-bank-deg" in res.stderr and "Traceback" not in res.stderr
