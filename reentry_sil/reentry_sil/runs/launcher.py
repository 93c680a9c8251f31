"""Separate-process mode: one process per node, over a zenoh router on loopback.

The launcher starts the router (its own port), then the recorder and the four nodes at once, each
``python -m <module> --ros-args --params-file FILE``
with rmw_zenoh's environment (``RMW_IMPLEMENTATION``, ``ROS_DOMAIN_ID``,
``ZENOH_CONFIG_OVERRIDE``). A fresh router port and domain id per run keep two runs on one
machine apart. The plant flies once the chain and the recorder subscribe. The run ends when
the plant exits; the recorder then drains and closes the
bag. A node that exits early, Ctrl-C, or a timeout stops every child (SIGTERM, then SIGKILL)
and the result names the node that failed; each child also dies with the launcher
(``PR_SET_PDEATHSIG``), so no process is left behind.
"""

from __future__ import annotations

import ctypes
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import yaml

from reentry_common.topics import CONTROL, GUIDANCE, NAVIGATION, PLANT
from reentry_sil.recorder.recorder_node import RECORDER, STOP_CAP_S
from reentry_sil.runs.in_process import NodeRunResult

__all__ = ["NODE_MODULES", "run_processes", "unique_domain_id"]

NODE_MODULES = {
    NAVIGATION: "navigation_node.navigation_node",
    GUIDANCE: "guidance_node.guidance_node",
    CONTROL: "control_node.control_node",
    PLANT: "reentry_sim_node.sim_node",
}
_PR_SET_PDEATHSIG = 1
RECORDER_NICENESS = 10
STOP_TIMEOUT_S = STOP_CAP_S + 5.0  # after the plant's exit: the recorder drains its backlog, then closes the bag


def _die_with_parent(niceness: int = 0):
    """In the child: get SIGKILL when the launcher dies (Linux), so no orphan survives it."""
    if niceness:
        os.nice(niceness)
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
    except OSError:
        pass
    os.setpgrp()  # Ctrl-C in the terminal reaches the launcher only; it stops the children in order


def unique_domain_id() -> int:
    """A domain id for this run (0-232, as ROS allows), from the process id."""
    return 1 + os.getpid() % 232


@dataclass
class _Child:
    name: str
    popen: subprocess.Popen
    log_path: Path

    def last_error_line(self) -> str:
        try:
            lines = [ln for ln in self.log_path.read_text(errors="replace").splitlines() if ln.strip()]
        except OSError:
            return ""
        errors = [ln for ln in lines if "error" in ln.lower()]
        return (errors or lines or [""])[-1].strip()


def _stop(children: list[_Child], timeout_s: float = 5.0):
    for c in children:
        if c.popen.poll() is None:
            c.popen.send_signal(signal.SIGTERM)
    deadline = time.monotonic() + timeout_s
    for c in children:
        try:
            c.popen.wait(timeout=max(0.0, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            c.popen.kill()
            c.popen.wait()


def _spawn(name: str, argv: list[str], env: dict, logs_dir: Path, niceness: int = 0) -> _Child:
    log_path = logs_dir / f"{name}.log"
    log = open(log_path, "w")
    # cwd: the logs folder, never the repository root, whose package folders (rclpy_compat/, ...) would
    # shadow the installed packages on ``python -m``'s sys.path[0].
    popen = subprocess.Popen(
        argv,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=log,
        stderr=subprocess.STDOUT,
        cwd=logs_dir,
        preexec_fn=lambda: _die_with_parent(niceness),
    )
    log.close()
    return _Child(name, popen, log_path)


def run_processes(
    parameters_file: Path,
    bag_dir: Path | None,
    *,
    run_info: dict | None = None,
    attachments: dict | None = None,
    logs_dir: Path,
    domain_id: int | None = None,
    router_port: int | None = None,
    timeout_s: float = 600.0,
    echo_plant_log: bool = False,
) -> NodeRunResult:
    """Fly a run with one process per node; record into ``bag_dir`` when given."""
    from rclpy_compat.router import node_environment, start_router

    logs_dir = Path(logs_dir).resolve()
    logs_dir.mkdir(parents=True, exist_ok=True)
    parameters_file = Path(parameters_file).resolve()
    bag_dir = Path(bag_dir).resolve() if bag_dir is not None else None
    domain_id = unique_domain_id() if domain_id is None else domain_id
    t0 = time.perf_counter()
    children: list[_Child] = []
    with start_router(router_port) as router:
        env = node_environment(router.port, domain_id)
        env["PYTHONUNBUFFERED"] = "1"
        ros_args = ["--ros-args", "--params-file", str(parameters_file)]
        try:
            recorded = bag_dir is not None
            if recorded:
                info_file = logs_dir / "run_info.yaml"
                info_file.write_text(yaml.safe_dump(run_info or {}, sort_keys=True))
                files = [str(Path(p).resolve()) for p in (attachments or {}).values()]
                rec_args = ros_args + ["-p", f"bag_dir:={bag_dir}", "-p", f"run_info_file:={info_file}"]
                if files:
                    rec_args += ["-p", "attachment_files:=[" + ",".join(f"'{f}'" for f in files) + "]"]
                children.append(
                    _spawn(
                        RECORDER,
                        [sys.executable, "-m", "reentry_sil.recorder.recorder_node", *rec_args],
                        env,
                        logs_dir,
                        niceness=RECORDER_NICENESS,
                    )
                )
            for name, module in NODE_MODULES.items():
                # With a recorder, every node opens its inputs (the plant: flies) only once its writers have matched
                # it, the plant also once it subscribes to every topic: the bag holds every step from step 0.
                node_args = ros_args + (["-p", f"{name}:recorder_node:={RECORDER}"] if recorded else [])
                children.append(_spawn(name, [sys.executable, "-m", module, *node_args], env, logs_dir))
            plant = children[-1]
            echoed = 0
            deadline = time.monotonic() + timeout_s
            while True:
                rc = plant.popen.poll()
                if echo_plant_log:
                    echoed = _echo_new_lines(plant.log_path, echoed)
                if rc is not None:
                    break
                for c in children[:-1]:
                    if c.popen.poll() is not None:
                        return _failed(
                            children,
                            t0,
                            f"{c.name} exited with status {c.popen.returncode}: "
                            f"{c.last_error_line()} (log: {c.log_path})",
                        )
                if time.monotonic() > deadline:
                    return _failed(children, t0, f"the run did not finish within {timeout_s:g} s (logs: {logs_dir})")
                time.sleep(0.02)
            _stop(children, timeout_s=STOP_TIMEOUT_S)  # the recorder drains what is still arriving, closes the bag
            failure = None if rc == 0 else f"{PLANT} exited with status {rc}: {plant.last_error_line()}"
            return NodeRunResult(rc, failure, time.perf_counter() - t0, _latency_from_log(plant.log_path))
        except KeyboardInterrupt:
            _stop(children)
            raise
        finally:
            _stop(children)


def _failed(children, t0, message) -> NodeRunResult:
    _stop(children)
    return NodeRunResult(1, message, time.perf_counter() - t0)


def _latency_from_log(path: Path) -> tuple[float, float]:
    """(p50, p90) of the step -> command latency the plant logs when the flight ends."""
    import re

    try:
        found = re.findall(r"latency p50 ([0-9.]+) ms, p90 ([0-9.]+) ms", path.read_text(errors="replace"))
    except OSError:
        found = []
    if not found:
        return float("nan"), float("nan")
    return float(found[-1][0]) / 1e3, float(found[-1][1]) / 1e3


def _echo_new_lines(path: Path, done: int) -> int:
    """Print to stderr the lines of a log beyond the first ``done``; return the new count."""
    try:
        lines = path.read_text(errors="replace").splitlines()
    except OSError:
        return done
    for line in lines[done:]:
        print(line, file=sys.stderr, flush=True)
    return len(lines)
