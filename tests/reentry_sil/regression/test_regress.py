"""``regress``: the golden bag against the current flight software, and what a divergence report says.

The golden bag (``tests/data/golden_ixv_nominal``) is read only; tampered copies are written to
temporary folders.
"""
from __future__ import annotations

import math
import re
import subprocess
from pathlib import Path

import pytest

from reentry_sil.bag import BagWriter, bag_info, read_messages, scan_mcap
from reentry_sil.bag.reader import find_mcap
from reentry_sil.bag.schema import qos_from_yaml, typestore
from reentry_sil.regression.golden import GOLDEN_DIR, GOLDEN_SCENARIO, GOLDEN_TOLERANCE, golden_topics
from reentry_sil.regression.regress import REGRESSED_NODES, node_outputs, regress_bag

OUTPUTS = [t for n in REGRESSED_NODES for t in node_outputs(n)]


@pytest.fixture(scope="module")
def golden(repo) -> Path:
    return repo / GOLDEN_DIR


@pytest.fixture(scope="module")
def steps(golden) -> int:
    """Steps of the golden flight: its /clock count (checked against floor(T) + 2 below)."""
    return sum(1 for _ in read_messages(golden, ["/clock"], raw=True))


def test_golden_bag_regresses_against_the_current_code(golden, steps):
    """THE regression gate of the flight software: navigation, guidance and control, re-run on the
    golden bag's recorded inputs with its recorded parameters, publish the recorded outputs: 8 topics x
    every step, bit for bit on the machine that recorded the bag, within ``GOLDEN_TOLERANCE`` (1e-12
    relative: the last bit of numpy's SIMD paths) on another. Any change of their behaviour fails here; if the change
    is meant, refresh the bag with ``scripts/refresh_golden_bag.py`` in the same commit and say why
    (docs/logging.md, "The golden bag")."""
    result = regress_bag(golden, tolerance=GOLDEN_TOLERANCE)
    assert result.first is None, result.first.describe()
    assert result.ok and result.differing == 0
    assert result.steps == steps
    assert result.per_topic == {t: [steps, 0] for t in OUTPUTS}
    assert result.compared == 8 * steps


def test_golden_bag_holds_the_flight_software_traffic_and_how_it_was_made(golden):
    """The golden bag is complete, small (< 1 MB), holds ``/clock`` and every input and output of
    the three regressed nodes (11 topics, floor(T) + 2 messages each, T the stop time), and carries
    the scenario and parameter files as attachments with the scenario path relative to the
    repository (no machine's folder in it)."""
    info = bag_info(golden)
    assert info["complete"] and info["size_bytes"] < 1_000_000
    assert [t["name"] for t in info["topics"]] == golden_topics()
    assert len(golden_topics()) == 11 and "/sim/navsat" not in golden_topics()
    assert {t["count"] for t in info["topics"]} == {math.floor(info["duration_s"]) + 2}
    assert info["run_info"]["scenario"] == GOLDEN_SCENARIO
    path, _ = find_mcap(golden)
    atts = {a["name"]: a["data"] for a in scan_mcap(path, with_messages=False).attachments}
    assert set(atts) == {"scenario.yaml", "parameters.yaml"}
    assert f"scenario_file: {GOLDEN_SCENARIO}".encode() in atts["parameters.yaml"]
    assert b"/work/" not in atts["parameters.yaml"] and b"/tmp/" not in atts["parameters.yaml"]


def test_regress_fails_naming_the_first_divergence_when_the_bank_rate_limit_changes(reentry_sil_exe, golden, steps):
    """``regress --set control_node.bank_rate_limit_deg_s=10`` (recorded: 12 deg/s) exits 1 with one
    line naming the first divergence: /control/bank_command, its time, field vector.x, the recorded
    and the new value, and the count of differing messages (control's only: navigation and
    guidance are fed the recording, so they still match). Checked against the bag: the recorded
    value is the bag's; it is the first step where the recorded command moved by more than 10 deg
    in one step, and the new command moved by exactly the new limit from the same previous one."""
    res = subprocess.run([reentry_sil_exe, "regress", str(golden), "--set", "control_node.bank_rate_limit_deg_s=10.0",
                          "--tolerance", repr(GOLDEN_TOLERANCE)], capture_output=True, text=True, timeout=120)
    assert res.returncode == 1, res.stdout + res.stderr
    lines = res.stdout.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in res.stderr
    m = re.fullmatch(r"regress: FAIL: first divergence: /control/bank_command at t = ([0-9.]+) s, field vector\.x: "
                     rf"recorded (\S+), new (\S+); (\d+) of {8 * steps} output messages differ "
                     rf"\(/control/bank_command (\d+)/{steps}; compared within relative tolerance 1e-12\)", lines[0])
    assert m, lines[0]
    t_s, recorded, new, count, control_count = float(m[1]), float(m[2]), float(m[3]), int(m[4]), int(m[5])
    assert count == control_count > 0
    cmds = [(msg.log_time_ns, msg.msg.vector.x) for msg in read_messages(golden, ["/control/bank_command"])]
    k = next(i for i, (ns, _) in enumerate(cmds) if ns == round(t_s * 1e9))
    assert cmds[k][1] == recorded
    limit = math.radians(10.0)
    steps = [abs(cmds[i][1] - cmds[i - 1][1]) for i in range(1, len(cmds))]
    assert k == 1 + next(i for i, d in enumerate(steps) if d > limit + 1e-12)
    assert abs(new - cmds[k - 1][1]) == pytest.approx(limit, rel=1e-12)


def _tampered_copy(src: Path, dst: Path, changes: dict[tuple[str, int], object]) -> None:
    """Copy bag ``src`` to ``dst``, replacing (topic, stamp) messages by ``change(msg)`` or dropping them (None)."""
    store = typestore()
    path, _ = find_mcap(src)
    scan = scan_mcap(path)
    atts = {a["name"]: a["data"] for a in scan.attachments}
    info = next(dict(rec) for name, rec in scan.metadata if name == "reentry_sil")
    with BagWriter(dst, run_info=info, attachments=atts) as w:
        names = {}
        for cid, ch in sorted(scan.channels.items()):
            msgtype = scan.schemas[ch.schema_id].name
            w.add_topic(ch.topic, msgtype, qos_from_yaml(ch.metadata["offered_qos_profiles"]))
            names[cid] = (ch.topic, msgtype)
        for lt, _, cid, _, _, data in scan.messages:
            topic, msgtype = names[cid]
            change = changes.get((topic, lt), False)
            if change is None:
                continue
            if change is not False:
                msg = store.deserialize_cdr(data, msgtype)
                change(msg)
                data = bytes(store.serialize_cdr(msg, msgtype))
            w.write(topic, lt, data)


def test_tolerance_accepts_tiny_float_changes_but_never_a_missing_message(golden, tmp_path):
    """A copy of the golden bag with three recorded outputs altered: /guidance/range at t = 300 s
    (vector.y scaled by 1 + 1e-10), /guidance/status at t = 200 s (a profile coefficient, float
    text, scaled likewise) and /guidance/lateral at t = 500 s removed. Regress at the golden gate's
    tolerance (1e-12) reports 3 differing messages, the first being the status text at 200 s
    (recorded = the altered text, new = the original); with ``tolerance=1e-9`` the two float changes
    pass (text read as floats too) and only the missing recorded message remains (recorded <none>,
    new <published>)."""
    s = 1_000_000_000

    def scale_y(msg):
        msg.vector.y *= 1.0 + 1e-10

    def scale_text(msg):
        kv = msg.status[0].values[0]
        kv.value = repr(float(kv.value) * (1.0 + 1e-10))

    original = next(m.msg.status[0].values[0].value for m in read_messages(golden, ["/guidance/status"])
                    if m.log_time_ns == 200 * s)
    bag = tmp_path / "bag"
    _tampered_copy(golden, bag, {("/guidance/range", 300 * s): scale_y, ("/guidance/status", 200 * s): scale_text,
                                 ("/guidance/lateral", 500 * s): None})
    exact = regress_bag(bag, tolerance=GOLDEN_TOLERANCE)
    assert exact.differing == 3 and not exact.ok
    f = exact.first
    assert (f.topic, f.stamp_ns, f.field) == ("/guidance/status", 200 * s, "status[0].values[0].value")
    assert f.new == original and f.recorded != original
    assert float(f.recorded) == pytest.approx(float(original), rel=1e-9)
    loose = regress_bag(bag, tolerance=1e-9)
    assert loose.differing == 1
    assert (loose.first.topic, loose.first.stamp_ns, loose.first.field) == ("/guidance/lateral", 500 * s, "<message>")
    assert (loose.first.recorded, loose.first.new) == ("<none>", "<published>")


def test_spline_golden_bag_regresses_and_records_its_profile(repo):
    """The spline profile's golden bag (thesis ch. 4, equidistant mode, ``refresh_golden_bag.py --spline``)
    regresses (as the Shuttle-style one, within ``GOLDEN_TOLERANCE``), and the bag records the profile: its
    parameters name ``profile: spline``, and its guidance status carries the spline's phases and node values (the
    same topics, in the same shape)."""
    from reentry_sil.bag.run_inputs import read_run_inputs
    from reentry_sil.regression.golden import GOLDEN_SPLINE_DIR
    from reentry_sil.reports.trajectory import load_trajectory

    bag = repo / GOLDEN_SPLINE_DIR
    result = regress_bag(bag, tolerance=GOLDEN_TOLERANCE)
    assert result.first is None, result.first.describe()
    assert result.ok and result.differing == 0
    params = read_run_inputs(bag).parameters["guidance_node"]
    assert params["profile"] == "spline" and params["spline_mode"] == "equidistant"
    status = load_trajectory(bag).guidance_status
    assert [s[1] for s in status][-1] == "transition"
    assert {"heat_flux_peak", "connection", "straight_line"} <= {s[1] for s in status}
    assert "node_14_drag_mps2" in status[-1][2]
