"""``reentry-sil``: the command line of the re-entry GNC software-in-the-loop.

* ``run --scenario S --out D [--mode in-process|processes|direct]``: plan the pre-entry bank, fly
  closed loop through the four nodes, write ``D/parameters.yaml``, ``D/bag/``, ``D/report.json``
  and ``D/plots/``, and print the thesis-style terminal table. The target must lie inside the
  entry point's footprint (computed first); otherwise the run is refused before flight.
* ``run ... --open-loop-bank-deg B``: fly the plant alone with a constant bank.
* ``footprint --scenario S --out D``: fly the steep and shallow boundary profiles, write
  ``D/footprint.json`` with ``min_range_km`` and ``max_range_km``.
* Bag tools (docs/logging.md): ``info BAG``, ``export BAG --csv DIR``, ``replay BAG [--rate R]
  [--topics T ...]``, ``regress BAG [--set NODE.PARAM=VALUE ...] [--tolerance T]``, ``recover BAG``,
  ``plot BAG [--out DIR]``.

User mistakes (bad files, bad values, an unreachable target) end with one line on stderr and exit
status 2, never a traceback.
"""
from __future__ import annotations

import argparse
import math
import signal
import sys
import time
from pathlib import Path

from reentry_common.config import ConfigError

EXIT_USAGE = 2
PROG = "reentry-sil"


class Terminated(KeyboardInterrupt):
    """SIGTERM (``kill``, ``timeout``, a CI job's time limit, ``docker stop``): stopped as Ctrl-C stops a command
    (the launcher's nodes stopped, a campaign's table written), then exit 143."""


def _terminate(signum, frame):
    raise Terminated


def interrupted_exit_code(interrupt: BaseException | None) -> int:
    """128 + the signal: 143 after SIGTERM, 130 after Ctrl-C."""
    return 128 + (signal.SIGTERM if isinstance(interrupt, Terminated) else signal.SIGINT)


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, no usage dump
        raise ConfigError(f"{message} (see '{self.prog} --help')")


def _finite(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got '{text}'") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got '{text}'")
    return value


def _common(p, scenario_required: bool = True):
    p.add_argument("--scenario", required=scenario_required, type=Path,
                   help="scenario YAML (entry interface and target)")
    p.add_argument("--vehicle", type=Path, help="vehicle YAML (default: the scenario's, else the IXV-like vehicle)")
    p.add_argument("--out", required=True, type=Path, help="output folder (created if missing)")
    p.add_argument("--params-file", type=Path, metavar="YAML", action="append",
                   help="node parameters in the ROS layout (node: {ros__parameters: ...}); repeatable")
    p.add_argument("--set", action="append", metavar="NODE.PARAM=VALUE",
                   help="override one node parameter, e.g. control_node.bank_rate_limit_deg_s=10.0; repeatable")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=PROG,
                     description="Re-entry GNC software-in-the-loop simulator (IXV, Shuttle-style guidance).")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    run = sub.add_parser("run", help="fly a scenario (closed loop, or open loop with a constant bank) and "
                                     "write report.json")
    _common(run, scenario_required=False)
    run.add_argument("--mode", choices=["in-process", "processes", "direct"], default="in-process",
                     help="in-process: the four nodes in this process (default); processes: one process per node "
                          "over a loopback zenoh router; direct: the laws in a plain loop, no middleware, no bag")
    run.add_argument(
        "--open-loop-bank-deg", type=_finite, metavar="B",
        help="fly the plant alone with this constant bank angle [deg], no guidance",
    )
    run.add_argument("--campaign", type=Path, metavar="D", help="a campaign folder: fly its case --case again")
    run.add_argument("--case", type=int, metavar="I", help="the campaign case to fly again (with --campaign)")
    run.add_argument("--foxglove", action="store_true",
                     help="serve the run's topics to Foxglove over WebSocket on 127.0.0.1 (in-process mode; "
                          "watch it with --set reentry_sim_node.real_time_factor=1.0)")
    run.add_argument("--foxglove-port", type=int, default=8765, metavar="P", help="its port (default 8765)")
    fp = sub.add_parser("footprint", help="fly the steep and shallow boundary profiles and write footprint.json")
    _common(fp)
    from reentry_sil.cli.campaign_commands import add_campaign_commands

    add_campaign_commands(sub, _common)
    from reentry_sil.cli.gain_commands import GAIN_COMMANDS, add_gain_commands

    add_gain_commands(sub, _common)
    COMMANDS.update(GAIN_COMMANDS)
    _bag_commands(sub)
    return parser


def _nonnegative(text: str) -> float:
    value = _finite(text)
    if value < 0.0:
        raise argparse.ArgumentTypeError(f"expected a number >= 0, got '{text}'")
    return value


def _bag_commands(sub) -> None:
    """info, export, replay, regress, recover: thin wrappers of reentry_sil.bag / .replay / .regress."""
    bag_help = "bag directory (metadata.yaml + .mcap) or its .mcap file"
    info = sub.add_parser("info", help="summarise a bag: topics, types, counts, rates, duration, run info")
    info.add_argument("bag", type=Path, metavar="BAG", help=bag_help)
    info.add_argument("--json", action="store_true", help="print bag_info as JSON instead of text")
    exp = sub.add_parser("export", help="write one CSV per topic with flattened fields")
    exp.add_argument("bag", type=Path, metavar="BAG", help=bag_help)
    exp.add_argument("--csv", required=True, type=Path, metavar="DIR", help="output folder (created)")
    exp.add_argument("--topics", nargs="+", metavar="TOPIC", help="only these topics")
    rep = sub.add_parser("replay", help="republish a bag with /clock in time order (like ros2 bag play --clock)")
    rep.add_argument("bag", type=Path, metavar="BAG", help=bag_help)
    rep.add_argument("--rate", type=_nonnegative, default=1.0, metavar="R",
                     help="1: recorded pace in wall time (default); R: R times faster; 0: as fast as possible")
    rep.add_argument("--topics", nargs="+", metavar="TOPIC", help="only these topics (/clock is always published)")
    rep.add_argument("--wait-for-subscribers", action="store_true",
                     help="hold the first message until every replayed topic has a subscriber")
    rep.add_argument("--wait-timeout", type=_nonnegative, default=30.0, metavar="S",
                     help="give up waiting for subscribers after S seconds (default 30)")
    rep.add_argument("--stand-in", metavar="NODE",
                     help="take this node's name and subscribe to its contract inputs, so the nodes downstream "
                          "start (e.g. reentry_sim_node, to drive navigation, guidance and control from a log)")
    reg = sub.add_parser("regress", help="re-run navigation, guidance and control on a bag's recorded inputs "
                                         "and compare every output message with the recording")
    reg.add_argument("bag", type=Path, metavar="BAG", help=bag_help)
    reg.add_argument("--set", action="append", metavar="NODE.PARAM=VALUE",
                     help="override a recorded parameter, e.g. control_node.bank_rate_limit_deg_s=10.0; repeatable")
    reg.add_argument("--params-file", type=Path, metavar="YAML", action="append",
                     help="ROS-layout parameters applied over the recorded ones (for bags without a "
                          "parameters.yaml attachment); repeatable")
    reg.add_argument("--tolerance", type=_nonnegative, default=0.0, metavar="T",
                     help="relative tolerance on floats (default 0: exact)")
    rec = sub.add_parser("recover", help="rewrite a bag left by a killed run with a summary, for every reader")
    rec.add_argument("bag", type=Path, metavar="BAG", help="bag directory")
    plot = sub.add_parser("plot", help="draw the run's plots (PNG) from a bag")
    plot.add_argument("bag", type=Path, metavar="BAG", help="bag directory")
    plot.add_argument("--out", type=Path, help="folder for the PNG files (default: BAG/../plots)")


def _overrides(args) -> dict:
    from reentry_sil.runs.run_parameters import parse_set_options, read_parameters_file

    merged: dict = {}
    for path in args.params_file or []:
        for node, values in read_parameters_file(path).items():
            merged.setdefault(node, {}).update(values)
    for node, values in parse_set_options(args.set).items():
        merged.setdefault(node, {}).update(values)
    return merged


def _load(args, **kwargs):
    from reentry_sil.runs.mission import prepare_mission

    return prepare_mission(args.scenario, args.vehicle, _overrides(args), **kwargs)


def _output_folder(path: Path) -> Path:
    """``--out``, created and writable, or one line saying why not."""
    import tempfile

    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=path, prefix=".write-test-"):
            pass
    except OSError as exc:
        raise ConfigError(f"--out {path}: cannot create or write the output folder ({exc.strerror or exc})") from None
    return path


def _footprint_dict(fp) -> dict:
    def flight(b):
        t = b.terminal
        return {"range_km": b.range_km, "pre_entry_bank_deg": b.pre_entry_bank_deg, "stop_reason": b.stop_reason,
                "terminal": {"time_s": t.time_s, "altitude_m": t.altitude_m, "velocity_mps": t.speed_mps,
                             "latitude_deg": math.degrees(t.latitude_rad),
                             "longitude_deg": math.degrees(t.longitude_rad)},
                "peaks": b.peaks}
    return {"min_range_km": fp.min_range_km, "max_range_km": fp.max_range_km,
            "steep": flight(fp.steep), "shallow": flight(fp.shallow)}


def _cmd_footprint(args) -> int:
    from reentry_sil.planning.reach import reach
    from reentry_sil.reports.report import write_report

    _output_folder(args.out)
    setup = _load(args, check_footprint=False, plan_pre_entry=False)
    scenario, vehicle = setup.scenario, setup.flight.guidance_vehicle
    t0 = time.perf_counter()
    try:
        bands = reach(setup.flight)
    except ConfigError as exc:
        raise ConfigError(f"{scenario.source}: {exc}") from None
    fp, desired = bands.footprint, scenario.range_to_target_m / 1000.0
    inside = bands.band.accepts(desired)
    data = {"scenario": {"name": scenario.name, "file": scenario.source, "range_to_target_km": desired},
            "vehicle": {"name": vehicle.name, "file": vehicle.source}, **_footprint_dict(fp), **bands.as_dict(),
            "target_inside": inside, "wall_time_s": time.perf_counter() - t0}
    path = write_report(data, args.out, "footprint.json")
    print(f"footprint of {scenario.name}: physical {fp.min_range_km:.1f} km (steep, pre-entry bank "
          f"{fp.steep.pre_entry_bank_deg:.0f} deg) to {fp.max_range_km:.1f} km (shallow, pre-entry bank "
          f"{fp.shallow.pre_entry_bank_deg:.0f} deg); the guidance flies {bands.band.min_range_km:.1f} to "
          f"{bands.band.max_range_km:.1f} km and accepts {bands.accepted_text()}; target at {desired:.1f} km "
          f"({'accepted' if inside else 'refused'})")
    print(f"footprint: {path}")
    return 0


def _cmd_run(args) -> int:
    from reentry_sil.cli.campaign_commands import check_campaign_run, run_campaign_case
    from reentry_sil.reports.report import format_terminal_table, write_report
    from reentry_sil.runs.mission import FlightFailed, fly_mission, open_loop_report

    _output_folder(args.out)
    check_campaign_run(args)
    if args.campaign is not None:
        return run_campaign_case(args)
    if args.scenario is None:
        raise ConfigError("the following arguments are required: --scenario (or --campaign D --case I)")
    if args.open_loop_bank_deg is not None:
        if args.mode != "in-process":
            raise ConfigError("--open-loop-bank-deg flies the plant alone, without nodes: leave out --mode")
        report = open_loop_report(_load(args, check_footprint=False, plan_pre_entry=False), args.open_loop_bank_deg)
    else:
        setup = _load(args)
        if setup.plan is not None:
            g, plan = setup.params['guidance_node'], setup.plan
            offset = g['range_aim_offset_km']
            aim = (f", aimed {abs(offset):.1f} km {'short' if offset >= 0.0 else 'beyond'} ({len(plan.aim_tries)} "
                   f"more ground flights)" if plan.aim_tries else "")
            corner = plan.chosen.corner_miss_m / 1000.0
            corner_text = (f"; its corner flights (about 2 sigma of entry state and lift) miss by up to {corner:.1f} km"
                           + (": dispersed flights may miss this target" if corner >= 10.0 else "")
                           if math.isfinite(corner) else "")
            print(f"pre-entry bank {g['pre_entry_bank_deg']:.1f} deg (sweep of {len(plan.candidates)} banks){aim}"
                  f"{corner_text}; flying {args.mode} ...", file=sys.stderr)
        live = _foxglove_server(args)
        try:  # the plant logs the flight's progress (in processes mode the launcher echoes it)
            report = fly_mission(setup, args.out, args.mode, echo_plant_log=True,
                                 command=" ".join([PROG, *sys.argv[1:]]), live=live)
        except FlightFailed as exc:
            print(f"{PROG}: error: {exc}", file=sys.stderr)
            return 1
        finally:
            if live is not None:
                live.close()
    path = write_report(report, args.out)
    print(format_terminal_table(report))
    print(f"report: {path}")
    bag = args.out / "bag"
    if "bag" in report:
        from reentry_sil.plots import make_plots

        files = make_plots(bag, args.out / "plots")
        print(f"plots: {len(files)} PNG files in {args.out / 'plots'}")
    return 0


def _foxglove_server(args):
    """The Foxglove server of ``run --foxglove``, started before the flight, or None."""
    if not args.foxglove:
        return None
    if args.mode != "in-process":
        raise ConfigError("--foxglove serves an in-process run: leave out --mode")
    from reentry_sil.live.foxglove_server import FoxgloveLive

    try:
        live = FoxgloveLive(port=args.foxglove_port)
    except Exception as exc:  # the SDK raises its own error for a port in use
        raise ConfigError(f"--foxglove: cannot listen on 127.0.0.1:{args.foxglove_port}: {exc}") from None
    print(f"foxglove: ws://127.0.0.1:{live.port} (open it in Foxglove with docs/foxglove/reentry_sil_layout.json)",
          file=sys.stderr)
    return live


def _cmd_plot(args) -> int:
    from reentry_sil.bag import BagError
    from reentry_sil.plots import make_plots

    bag = _existing_bag(args.bag)
    out = args.out or bag.resolve().parent / "plots"
    try:
        files = make_plots(bag, out)
    except BagError as exc:
        raise _bag_error(exc) from None
    for f in files:
        print(f)
    return 0


def _bag_error(exc) -> ConfigError:
    return ConfigError(str(exc))


def _existing_bag(path: Path) -> Path:
    if not path.exists():
        raise ConfigError(f"bag not found: {path}")
    return path


def _cmd_info(args) -> int:
    import json

    from reentry_sil.bag import BagError, bag_info, format_bag_info

    try:
        info = bag_info(_existing_bag(args.bag))
    except BagError as exc:
        raise _bag_error(exc) from None
    print(json.dumps(info, indent=2) if args.json else format_bag_info(info))
    return 0


def _cmd_export(args) -> int:
    from reentry_sil.bag import BagError, export_csv

    try:
        written = export_csv(_existing_bag(args.bag), args.csv, args.topics)
    except BagError as exc:
        raise _bag_error(exc) from None
    if args.topics and not written:
        raise ConfigError(f"--topics: none of {', '.join(args.topics)} has messages in {args.bag}")
    print(f"exported {len(written)} topics to {args.csv}")
    return 0


def _cmd_replay(args) -> int:
    from reentry_sil.regression.replay import replay_bag

    rate = "as fast as possible" if args.rate == 0 else f"rate {args.rate:g}"
    print(f"replaying {args.bag} ({rate})", file=sys.stderr, flush=True)
    shown = {"t": -math.inf}

    def progress(_count: int, t_ns: int):  # paced replays only: a fast one is over at once
        if args.rate > 0 and t_ns / 1e9 - shown["t"] >= 100.0:
            shown["t"] = t_ns / 1e9
            print(f"  replaying: t = {shown['t']:6.0f} s", file=sys.stderr, flush=True)

    res = replay_bag(_existing_bag(args.bag), rate=args.rate, topics=args.topics,
                     wait_for_subscribers=args.wait_for_subscribers, wait_timeout_s=args.wait_timeout,
                     stand_in=args.stand_in, progress=progress)
    clock = "from the bag" if res.clock_from_bag else "made from the log times"
    print(f"replay: published {res.published} messages on {len(res.per_topic)} topics "
          f"({res.per_topic.get('/clock', 0)} /clock, {clock}), sim time {res.first_ns / 1e9:.3f} s to "
          f"{res.last_ns / 1e9:.3f} s, in {res.wall_time_s:.2f} s of wall time")
    return 0


def _cmd_regress(args) -> int:
    import os

    bag = _existing_bag(args.bag)
    os.environ.setdefault("REENTRY_SIL_RUNTIME", "compat")  # the in-process bus, before any node import
    from reentry_sil.regression.regress import format_result, regress_bag
    from reentry_sil.runs.run_parameters import parse_set_options

    result = regress_bag(bag, parse_set_options(args.set), tolerance=args.tolerance,
                         params_files=args.params_file)
    print(format_result(result))
    return 0 if result.ok else 1


def _cmd_recover(args) -> int:
    from reentry_sil.bag import BagError, bag_info, recover

    try:
        if bag_info(_existing_bag(args.bag))["complete"]:
            print(f"{args.bag} is complete (summary and footer present): nothing to recover")
            return 0
        res = recover(args.bag)
    except BagError as exc:
        raise _bag_error(exc) from None
    state = "was complete already" if res["was_complete"] else f"dropped {res['dropped_bytes']} bytes of torn tail"
    print(f"recovered {res['path']}: {res['messages']} messages in {res['chunks']} chunks ({state})")
    return 0


def _campaign(name):
    def command(args) -> int:
        from reentry_sil.cli.campaign_commands import CAMPAIGN_COMMANDS

        return CAMPAIGN_COMMANDS[name](args)

    return command


COMMANDS = {"montecarlo": _campaign("montecarlo"), "sweep": _campaign("sweep"),
            "sweep-params": _campaign("sweep-params"),
            "run": _cmd_run, "footprint": _cmd_footprint, "info": _cmd_info, "export": _cmd_export,
            "replay": _cmd_replay, "regress": _cmd_regress, "recover": _cmd_recover, "plot": _cmd_plot}


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        previous = signal.signal(signal.SIGTERM, _terminate)
    except ValueError:  # main() called from a thread other than the main one: its caller handles signals
        previous = None
    try:
        args = parser.parse_args(argv)
        if args.command is None:
            parser.print_help()
            return EXIT_USAGE
        return COMMANDS[args.command](args)
    except ConfigError as exc:
        print(f"{PROG}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt as exc:
        print(f"{PROG}: {'terminated' if isinstance(exc, Terminated) else 'interrupted'}", file=sys.stderr)
        return interrupted_exit_code(exc)
    except BrokenPipeError:  # output piped into `head` and the like: stop quietly (Python's recipe)
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    finally:
        if previous is not None:  # main() called in-process (tests) leaves the caller's handler
            signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":
    sys.exit(main())
