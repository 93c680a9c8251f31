"""The scripts in scripts/ (issue 6): each has --help and is executable; the IXV SIL started piece by piece
with them (router, recorder, the four nodes each via scripts/run_node) flies in lockstep to the terminal
specification and records every contract topic at 1 Hz; a control node that never answers and a plant left
alone end with one clear error line; run_sil and replay forward to reentry-sil.

Each test starts its own router on a free port with its own domain id, and stops every process it started
(SIGTERM, then SIGKILL); an environment tag inherited by every child finds any survivor.
"""

import os
import select
import signal
import subprocess
import sys
import time

import pytest

from rclpy_compat.router import free_port
from reentry_common.topics import CONTROL, GUIDANCE, NAVIGATION, PLANT, TOPICS

SCRIPTS = ("start_router", "run_node", "record", "run_sil", "replay")


class Processes:
    """Processes started by one test (all with one tag); ``close()`` stops every one still running."""

    def __init__(self, repo, tmp_path, tag):
        self.repo, self.tmp = repo, tmp_path
        self.tag = tag
        self.port = free_port()
        self.domain = 1 + (os.getpid() + hash(str(tmp_path))) % 232
        self.started: list[subprocess.Popen] = []

    def script(self, name, *args, stdout=None, stderr=None):
        env = self.tag.env()
        for k in ("RMW_IMPLEMENTATION", "ROS_DOMAIN_ID", "ZENOH_CONFIG_OVERRIDE", "ZENOH_SESSION_CONFIG_URI"):
            env.pop(k, None)
        p = subprocess.Popen(
            [str(self.repo / "scripts" / name), *map(str, args)],
            env=env,
            cwd=self.tmp,
            stdin=subprocess.DEVNULL,
            stdout=stdout or subprocess.DEVNULL,
            stderr=stderr or subprocess.DEVNULL,
            text=True,
        )
        self.started.append(p)
        return p

    def zenoh(self):
        return ["--router-port", self.port, "--domain-id", self.domain]

    def router(self):
        p = self.script("start_router", "--port", self.port, stdout=subprocess.PIPE)
        _wait_for_line(p, "rclpy_compat router ready", 15.0)
        return p

    def node(self, name, params_file, *rules, stderr=None):
        args = [name, "--params-file", params_file, *self.zenoh()]
        for rule in rules:
            args += ["-p", rule]
        return self.script("run_node", *args, stderr=stderr)

    def recorder(self, bag):
        p = self.script("record", "--bag", bag, *self.zenoh(), stdout=subprocess.PIPE)
        _wait_for_line(p, "recording to", 20.0)
        return p

    def close(self):
        for p in self.started:
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + 5.0
        for p in self.started:
            try:
                p.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
            for stream in (p.stdout, p.stderr):
                if stream:
                    stream.close()


def _wait_for_line(p, text, timeout_s):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        ready, _, _ = select.select([p.stdout], [], [], 0.1)
        if ready:
            line = p.stdout.readline()
            if text in line:
                return line
            if not line and p.poll() is not None:
                break
    raise AssertionError(f"no '{text}' from {p.args} within {timeout_s} s (exit {p.poll()})")


@pytest.fixture
def procs(repo, tmp_path, process_tag):
    made = Processes(repo, tmp_path, process_tag())
    yield made
    made.close()
    assert made.tag.survivors(timeout_s=5.0) == {}, "processes left behind"


@pytest.fixture(scope="module")
def ixv(repo):
    from reentry_sil.runs.mission import prepare_mission

    return prepare_mission(repo / "scenarios" / "ixv_nominal.yaml", None, {})


def _params(ixv, tmp_path, recorder_node="", **plant):
    """The run's parameter file: ``plant`` overrides on the plant, ``recorder_node`` on every node (their gates)."""
    from reentry_sil.runs.run_parameters import write_parameters_file

    params = {node: {**values, "recorder_node": recorder_node} for node, values in ixv.params.items()}
    params[PLANT].update(plant)
    return write_parameters_file(params, tmp_path / "parameters.yaml")


@pytest.mark.parametrize("name", SCRIPTS)
def test_every_script_is_executable_with_help(repo, name):
    """scripts/<name> is executable and `--help` prints a usage with a description (exit 0)."""
    path = repo / "scripts" / name
    assert path.is_file() and os.access(path, os.X_OK)
    res = subprocess.run([str(path), "--help"], capture_output=True, text=True, timeout=60, cwd=repo / "docs")
    assert res.returncode == 0, res.stderr
    assert res.stdout.startswith("usage: ") and len(res.stdout.splitlines()) > 5
    if name == "replay":  # it forwards to reentry-sil replay, whose options follow
        assert "usage: reentry-sil replay" in res.stdout


@pytest.mark.slow
def test_ixv_sil_from_the_scripts(repo, tmp_path, procs, ixv):
    """Router + recorder + the four nodes each via scripts/run_node, in lockstep: the plant exits 0, the bag holds
    every contract topic once per step at 1 Hz, and the terminal state meets the specification."""
    from reentry_sil.bag import bag_info
    from reentry_sil.reports.report import build_report
    from reentry_sil.reports.trajectory import load_trajectory
    from reentry_sil.runs.run_parameters import dataclass_for

    params = _params(ixv, tmp_path, recorder_node="reentry_recorder")  # step 0 waits for the recorder
    procs.router()
    recorder = procs.recorder(tmp_path / "bag")
    for name in (NAVIGATION, GUIDANCE, CONTROL):
        procs.node(name, params)
    t0 = time.monotonic()
    plant = procs.node(PLANT, params, stderr=subprocess.PIPE)
    _, err = plant.communicate(timeout=180)
    wall = time.monotonic() - t0
    assert plant.returncode == 0, err
    assert "flight ended at t = " in err and "reached the triggered Mach" in err
    for p in procs.started[2:-1]:  # the flight software is still up, waiting for the next step
        assert p.poll() is None
    recorder.send_signal(signal.SIGINT)
    assert recorder.wait(timeout=15) == 0

    info = bag_info(tmp_path / "bag")
    assert info["complete"]
    traj = load_trajectory(tmp_path / "bag")
    steps = len(traj.stamps_ns)
    assert steps > 1000
    assert all(b - a == 1_000_000_000 for a, b in zip(traj.stamps_ns[:-2], traj.stamps_ns[1:-1]))
    assert 0 < traj.stamps_ns[-1] - traj.stamps_ns[-2] <= 1_000_000_000  # the last step ends at the stop time
    topics = {t["name"]: t for t in info["topics"]}
    for t in TOPICS:
        assert topics[t.name]["count"] == steps, t.name
        assert topics[t.name]["rate_hz"] == pytest.approx(1.0, rel=1e-3), t.name
    cp = dataclass_for(CONTROL, ixv.params[CONTROL])
    report = build_report(
        ixv.scenario,
        ixv.vehicle,
        ixv.settings,
        traj.points,
        traj.stop_reason,
        mode={"guidance": "closed_loop", "mode": "scripts"},
        wall_time_s=wall,
        bank_rate_limit_deg_s=cp.bank_rate_limit_deg_s,
    )
    assert report["terminal"]["meets_spec"] is True, report["terminal"]["errors"]


def test_control_node_that_never_answers(repo, tmp_path, procs, ixv):
    """A control node that subscribes but never publishes: the plant (on_missing_command=abort,
    command_timeout_s=1) exits 1 with one error line naming control_node and no traceback; what the recorder
    wrote (step 0) is a complete, readable bag."""
    from reentry_sil.bag import bag_info
    from reentry_sil.reports.trajectory import load_trajectory

    silent = tmp_path / "silent_control.py"
    silent.write_text(
        "import signal\n"
        "from reentry_common.ros import rclpy, Node, message_type\n"
        "stop = []\n"
        "signal.signal(signal.SIGTERM, lambda *a: stop.append(1))\n"
        "rclpy.init()\n"
        "node = Node('control_node')\n"
        "for name, t in (('/clock', 'rosgraph_msgs/msg/Clock'),\n"
        "                ('/guidance/drag', 'geometry_msgs/msg/Vector3Stamped'),\n"
        "                ('/guidance/bank', 'geometry_msgs/msg/Vector3Stamped')):\n"
        "    node.create_subscription(message_type(t), name, lambda msg: None, 10)\n"
        "while not stop:\n"
        "    rclpy.spin_once(node, timeout_sec=0.05)\n"
        "rclpy.shutdown()\n"
    )
    params = _params(ixv, tmp_path, recorder_node="reentry_recorder", command_timeout_s=1.0)
    procs.router()
    recorder = procs.recorder(tmp_path / "bag")
    procs.node(NAVIGATION, params)
    procs.node(GUIDANCE, params)
    from rclpy_compat.router import node_environment

    env = procs.tag.env(node_environment(procs.port, procs.domain))
    control = subprocess.Popen(
        [sys.executable, str(silent)],
        env=env,
        cwd=tmp_path,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    procs.started.append(control)
    plant = procs.node(PLANT, params, stderr=subprocess.PIPE)
    _, err = plant.communicate(timeout=60)
    assert plant.returncode == 1, err
    assert "Traceback" not in err
    errors = [ln for ln in err.splitlines() if "error" in ln.lower()]
    assert len(errors) == 1, err
    assert "no bank command for t = 0 s within 1 s: control_node did not answer" in errors[0]
    recorder.send_signal(signal.SIGINT)
    assert recorder.wait(timeout=15) == 0
    assert bag_info(tmp_path / "bag")["complete"]
    traj = load_trajectory(tmp_path / "bag")
    assert traj.stamps_ns == [0]
    assert traj.counts["/nav/odometry"] == traj.counts["/guidance/drag"] == 1
    assert traj.counts.get("/control/bank_command", 0) == 0


def test_plant_alone_reports_the_missing_flight_software(repo, tmp_path, procs, ixv):
    """scripts/run_node reentry_sim_node with nobody else on its router: after start_timeout_s it exits 1 with one
    error line naming the missing subscribers, nothing published."""
    params = _params(ixv, tmp_path, start_timeout_s=1.0)
    procs.router()
    plant = procs.node(PLANT, params, stderr=subprocess.PIPE)
    _, err = plant.communicate(timeout=60)
    assert plant.returncode == 1, err
    assert "Traceback" not in err
    (line,) = [ln for ln in err.splitlines() if "error" in ln.lower()]
    assert "the flight software did not subscribe within 1 s" in line
    assert "/sim/odometry <- navigation_node" in line and "/sim/imu <- navigation_node" in line
    assert "/clock" not in line  # subscribed only with use_sim_time: not part of the start gate


def test_run_node_refuses_bad_arguments_with_one_line(repo, tmp_path, procs):
    """An unknown node, a missing params file, a domain id out of range: exit 2 and one line, nothing started."""
    for args, fragment in (
        (["bogus_node"], "invalid choice: 'bogus_node'"),
        (["control_node", "--params-file", tmp_path / "none.yaml"], "parameter file not found"),
        (["control_node", "--domain-id", "300"], "--domain-id must be within 0-232"),
        (["navigation_node", "--scenario", tmp_path / "s.yaml"], "--scenario is a parameter of"),
    ):
        p = procs.script("run_node", *args, stderr=subprocess.PIPE)
        _, err = p.communicate(timeout=30)
        assert p.returncode == 2, err
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("run_node: error: ") and fragment in lines[0], err


def test_run_sil_routes_to_processes_mode(repo, tmp_path, procs):
    """scripts/run_sil is `reentry-sil run --mode processes`: the pre-flight line says it flies `processes`, and the
    run's own checks apply (an existing bag folder is refused, exit 2, before any node starts); --mode is refused."""
    (tmp_path / "out" / "bag").mkdir(parents=True)
    p = procs.script(
        "run_sil",
        "--scenario",
        repo / "scenarios" / "ixv_nominal.yaml",
        "--out",
        tmp_path / "out",
        stderr=subprocess.PIPE,
    )
    _, err = p.communicate(timeout=120)
    assert p.returncode == 2, err
    assert "flying processes ..." in err
    assert err.strip().splitlines()[-1].startswith("reentry-sil: error: ") and "exists already" in err
    assert "Traceback" not in err
    p = procs.script(
        "run_sil", "--scenario", "s.yaml", "--out", tmp_path / "o2", "--mode", "direct", stderr=subprocess.PIPE
    )
    _, err = p.communicate(timeout=30)
    assert p.returncode == 2 and len(err.strip().splitlines()) == 1 and "--mode is fixed" in err
