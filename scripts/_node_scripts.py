"""The Python side of the node scripts in ``scripts/`` (start_router, run_node, record, run_sil, replay).

Each bash script picks ``.venv/bin/python`` when present (else ``$PYTHON`` or ``python3``) and
runs ``_node_scripts.py <command> ARGS``. This file is run as a script, so ``sys.path[0]`` is
``scripts/``, never the repository root, whose package folders (``rclpy_compat/``, ...) would
otherwise shadow the installed packages. Every command ends by replacing this process with the
program it starts (``os.execve``): signals and the exit status are the program's own.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

NODES = {  # node name -> (console script, module); package == executable == node name (ros2 run)
    "reentry_sim_node": "reentry_sim_node.sim_node",
    "navigation_node": "navigation_node.navigation_node",
    "guidance_node": "guidance_node.guidance_node",
    "control_node": "control_node.control_node",
}
RECORDER = ("reentry_recorder", "reentry_sil.recorder.recorder_node")
ROUTER = ("rclpy_compat_router", "rclpy_compat.router")
CLI = ("reentry-sil", "reentry_sil.cli")
DEFAULT_ROUTER_PORT = 7447  # rmw_zenoh's default router endpoint


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, as the project's other commands
        print(f"{self.prog}: error: {message} (see '{self.prog} --help')", file=sys.stderr)
        sys.exit(2)


def _parser(prog: str, description: str, epilog: str = "") -> _Parser:
    return _Parser(
        prog=prog, description=description, epilog=epilog, formatter_class=argparse.RawDescriptionHelpFormatter
    )


def _program(script: str, module: str) -> list[str]:
    """argv prefix running an installed console script, or the module without the cwd on sys.path."""
    exe = Path(sys.executable).parent / script
    if exe.is_file() and os.access(exe, os.X_OK):
        return [str(exe)]
    # e.g. a colcon install tree (lib/<pkg>/<exe>) on a ROS 2 machine: run the module instead.
    code = f"import runpy, sys; sys.path.pop(0); runpy.run_module({module!r}, run_name='__main__', alter_sys=True)"
    return [sys.executable, "-c", code]


def _exec(argv: list[str], env: dict | None = None):
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(argv[0], argv, dict(os.environ if env is None else env))


def _add_zenoh(p: argparse.ArgumentParser):
    p.add_argument(
        "--router-port",
        type=int,
        default=DEFAULT_ROUTER_PORT,
        metavar="P",
        help=f"port of the zenoh router on 127.0.0.1 (default {DEFAULT_ROUTER_PORT}; see scripts/start_router)",
    )
    p.add_argument(
        "--domain-id",
        type=int,
        metavar="D",
        default=None,
        help="ROS_DOMAIN_ID, 0-232 (default: $ROS_DOMAIN_ID, else 0)",
    )


def _zenoh_env(args, prog: str) -> dict:
    from rclpy_compat.router import node_environment

    domain = args.domain_id
    if domain is None:
        text = os.environ.get("ROS_DOMAIN_ID", "").strip() or "0"
        try:
            domain = int(text)
        except ValueError:
            print(f"{prog}: error: ROS_DOMAIN_ID must be an integer, got '{text}'", file=sys.stderr)
            sys.exit(2)
    if not 0 <= domain <= 232:
        print(f"{prog}: error: --domain-id must be within 0-232, got {domain}", file=sys.stderr)
        sys.exit(2)
    if not 0 < args.router_port < 65536:
        print(f"{prog}: error: --router-port must be within 1-65535, got {args.router_port}", file=sys.stderr)
        sys.exit(2)
    env = node_environment(args.router_port, domain)
    env["PYTHONUNBUFFERED"] = "1"
    return env


def _existing_file(prog: str, path: str, what: str) -> str:
    p = Path(path)
    if not p.is_file():
        print(f"{prog}: error: {what} not found: {p}", file=sys.stderr)
        sys.exit(2)
    return str(p.resolve())


# -- commands ---------------------------------------------------------------------------------
def start_router(argv: list[str]):
    p = _parser(
        "start_router",
        "Start a zenoh router (the rmw_zenohd of rclpy_compat) for the SIL nodes.\n\n"
        "It listens on 127.0.0.1 only (multicast scouting off), prints 'rclpy_compat router ready: ...'\n"
        "once it listens, and stops on Ctrl-C or SIGTERM. Point nodes at it with scripts/run_node\n"
        "--router-port P. On a ROS 2 machine, 'ros2 run rmw_zenoh_cpp rmw_zenohd' with\n"
        "ZENOH_CONFIG_OVERRIDE='listen/endpoints=[\"tcp/127.0.0.1:P\"]' plays the same part.",
        "example:\n  scripts/start_router --port 7447",
    )
    p.add_argument("--port", type=int, default=DEFAULT_ROUTER_PORT, help=f"TCP port (default {DEFAULT_ROUTER_PORT})")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1: loopback only)")
    args = p.parse_args(argv)
    if not 0 < args.port < 65536:
        p.error(f"--port must be within 1-65535, got {args.port}")
    env = {k: v for k, v in os.environ.items() if k not in ("ZENOH_CONFIG_OVERRIDE", "ZENOH_SESSION_CONFIG_URI")}
    env["PYTHONUNBUFFERED"] = "1"
    _exec([*_program(*ROUTER), "--port", str(args.port), "--host", args.host], env)


def run_node(argv: list[str]):
    p = _parser(
        "run_node",
        "Run one node of the SIL on its own process, over the zenoh router (rmw_zenoh's "
        "environment:\nRMW_IMPLEMENTATION=rmw_zenoh_cpp, ROS_DOMAIN_ID, ZENOH_CONFIG_OVERRIDE). The plant "
        "waits for the\nflight software to subscribe, then the four nodes fly in lockstep; the plant exits "
        "at the end of\nthe flight (0), on a lockstep timeout (1) or on a bad parameter (2).",
        "parameters: defaults of the node's dataclass; then each --params-file (ROS layout, e.g. the\n"
        "parameters.yaml of 'reentry-sil run --mode direct --scenario S --out D', which carries the\n"
        "pre-entry bank the pre-flight sweep chose); then --scenario; then each -p.\n\n"
        "example (four terminals, one router):\n"
        "  scripts/start_router --port 7447\n"
        "  scripts/run_node navigation_node --params-file D/parameters.yaml\n"
        "  scripts/run_node guidance_node --params-file D/parameters.yaml\n"
        "  scripts/run_node control_node --params-file D/parameters.yaml\n"
        "  scripts/run_node reentry_sim_node --params-file D/parameters.yaml",
    )
    p.add_argument("node", choices=list(NODES), metavar="NODE", help="one of: " + ", ".join(NODES))
    p.add_argument(
        "--params-file",
        action="append",
        default=[],
        metavar="F",
        help="ROS-layout parameter file (node: {ros__parameters: ...}); repeatable",
    )
    p.add_argument("--scenario", metavar="S", help="scenario YAML: sets scenario_file (plant and guidance)")
    p.add_argument(
        "-p",
        "--param",
        action="append",
        default=[],
        metavar="NAME:=VALUE",
        help="one parameter, as ros2 run's -p (YAML value); repeatable",
    )
    _add_zenoh(p)
    args = p.parse_args(argv)
    ros_args = []
    for f in args.params_file:
        ros_args += ["--params-file", _existing_file(p.prog, f, "parameter file")]
    if args.scenario:
        if args.node not in ("reentry_sim_node", "guidance_node"):
            p.error(f"--scenario is a parameter of reentry_sim_node and guidance_node, not of {args.node}")
        ros_args += ["-p", f"scenario_file:={_existing_file(p.prog, args.scenario, 'scenario file')}"]
    for rule in args.param:
        if ":=" not in rule:
            p.error(f"-p {rule!r}: expected NAME:=VALUE")
        ros_args += ["-p", rule]
    env = _zenoh_env(args, p.prog)
    argv_node = _program(args.node, NODES[args.node])
    _exec([*argv_node, *(["--ros-args", *ros_args] if ros_args else [])], env)


def record(argv: list[str]):
    p = _parser(
        "record",
        "Record every topic of the contract into a rosbag2 MCAP bag, with the recorder node\n"
        "(reentry_recorder) on its own process. Stop it with Ctrl-C or SIGTERM: it drains what is still\n"
        "arriving and closes the bag (metadata.yaml + .mcap), which 'reentry-sil' tools and ros2 bag read.",
        "Start it before the nodes, and give all four nodes -p recorder_node:=reentry_recorder: each then opens\n"
        "its inputs only once its writers have matched the recorder, and step 0 waits until the recorder hears\n"
        "every topic, so the bag holds every message from t = 0.\n\n"
        "example:\n  scripts/record --bag /tmp/ixv_bag --router-port 7447 --attach scenarios/ixv_nominal.yaml\n"
        "  scripts/run_node navigation_node --params-file D/parameters.yaml -p recorder_node:=reentry_recorder &\n"
        "  (the same for guidance_node and control_node)\n"
        "  scripts/run_node reentry_sim_node --params-file D/parameters.yaml -p recorder_node:=reentry_recorder",
    )
    p.add_argument("--bag", required=True, metavar="DIR", help="bag folder to create (must not exist)")
    p.add_argument("--compression", choices=["zstd", "lz4", "none"], default="zstd", help="chunk compression")
    p.add_argument(
        "--attach",
        action="append",
        default=[],
        metavar="FILE",
        help="a file stored in the bag (scenario, parameters); repeatable",
    )
    p.add_argument(
        "--params-file",
        action="append",
        default=[],
        metavar="F",
        help="ROS-layout parameter file (a reentry_recorder section, if any, applies); repeatable",
    )
    _add_zenoh(p)
    args = p.parse_args(argv)
    bag = Path(args.bag).resolve()
    if bag.exists():
        p.error(f"{bag} exists already: a bag is never overwritten")
    ros_args = []
    for f in args.params_file:
        ros_args += ["--params-file", _existing_file(p.prog, f, "parameter file")]
    ros_args += ["-p", f"bag_dir:={bag}", "-p", f"compression:={args.compression}"]
    files = [_existing_file(p.prog, f, "attachment file") for f in args.attach]
    if files:
        ros_args += ["-p", "attachment_files:=[" + ",".join(f"'{f}'" for f in files) + "]"]
    env = _zenoh_env(args, p.prog)
    _exec([*_program(*RECORDER), "--ros-args", *ros_args], env)


def run_sil(argv: list[str]):
    p = _parser(
        "run_sil",
        "Fly a scenario with the whole SIL in separate processes: the launcher starts its own "
        "zenoh\nrouter (a free port, a domain id of its own) and the recorder, then the four nodes; the "
        "same as\n'reentry-sil run --mode processes'. Writes D/report.json, D/bag, D/parameters.yaml, "
        "D/logs/.",
        "Other options of 'reentry-sil run' (--vehicle, --params-file, --set NODE.PARAM=VALUE) pass through.\n\n"
        "example:\n  scripts/run_sil --scenario scenarios/ixv_nominal.yaml --out /tmp/ixv "
        "--set reentry_sim_node.real_time_factor=10",
    )
    p.add_argument("--scenario", required=True, metavar="S", help="scenario YAML")
    p.add_argument("--out", required=True, metavar="D", help="output folder")
    args, rest = p.parse_known_args(argv)
    if any(a == "--mode" or a.startswith("--mode=") for a in rest):
        p.error("--mode is fixed to 'processes' here; use 'reentry-sil run --mode ...' for the other modes")
    _exec([*_program(*CLI), "run", "--mode", "processes", "--scenario", args.scenario, "--out", args.out, *rest])


def replay(argv: list[str]):
    if argv and argv[0] in ("-h", "--help"):
        print(
            "usage: replay BAG [options of 'reentry-sil replay']\n\n"
            "Replay a recorded bag: forwards every argument to 'reentry-sil replay'. Its options follow.\n",
            flush=True,
        )
        _exec([*_program(*CLI), "replay", "--help"])
    if not argv:
        print("replay: error: a bag folder is required (see 'replay --help')", file=sys.stderr)
        sys.exit(2)
    _exec([*_program(*CLI), "replay", *argv])


COMMANDS = {"start_router": start_router, "run_node": run_node, "record": record, "run_sil": run_sil, "replay": replay}

if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] not in COMMANDS:
        print(f"usage: {Path(sys.argv[0]).name} {{{','.join(COMMANDS)}}} ARGS", file=sys.stderr)
        sys.exit(2)
    COMMANDS[sys.argv[1]](sys.argv[2:])
