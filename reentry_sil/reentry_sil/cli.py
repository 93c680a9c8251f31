"""``reentry-sil``: the command line of the re-entry GNC software-in-the-loop.

User mistakes (bad files, bad values) end with one line on stderr and exit
status 2, never a traceback.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

from reentry_common.config import ConfigError
from reentry_common.scenario import load_scenario
from reentry_common.vehicle import load_vehicle

EXIT_USAGE = 2
PROG = "reentry-sil"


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


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=PROG, description="Re-entry GNC software-in-the-loop simulator (IXV, Shuttle-style guidance).")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    run = sub.add_parser("run", help="fly a scenario and write report.json")
    run.add_argument("--scenario", required=True, type=Path, help="scenario YAML (entry interface and target)")
    run.add_argument("--vehicle", type=Path, help="vehicle YAML (default: the scenario's, else the IXV-like vehicle)")
    run.add_argument("--out", required=True, type=Path, help="output folder (created if missing)")
    run.add_argument(
        "--open-loop-bank-deg", type=_finite, metavar="B",
        help="fly the plant alone with this constant bank angle [deg], no guidance",
    )
    run.add_argument("--rk4-substeps", type=int, default=1, metavar="N", help="RK4 steps per 1 s GNC step (default 1)")
    return parser


def _cmd_run(args) -> int:
    from reentry_sim_node.dynamics import EntryDynamics
    from reentry_sim_node.entry_plant import EntryPlant, PlantSettings
    from reentry_sim_node.open_loop import fly_constant_bank

    from .report import build_report, format_terminal_table, write_report

    scenario = load_scenario(args.scenario)
    vehicle = load_vehicle(args.vehicle or scenario.vehicle_path)
    if args.open_loop_bank_deg is None:
        raise ConfigError("closed-loop guidance is not available yet: pass --open-loop-bank-deg B to fly the plant alone")
    if not -180.0 <= args.open_loop_bank_deg <= 180.0:
        raise ConfigError(f"--open-loop-bank-deg must be within [-180, 180], got {args.open_loop_bank_deg:g}")
    if args.rk4_substeps < 1:
        raise ConfigError(f"--rk4-substeps must be >= 1, got {args.rk4_substeps}")
    settings = PlantSettings(rk4_substeps=args.rk4_substeps)
    t0 = time.perf_counter()
    plant = EntryPlant(EntryDynamics(vehicle), scenario, settings)
    points = fly_constant_bank(plant, math.radians(args.open_loop_bank_deg))
    wall = time.perf_counter() - t0
    report = build_report(
        scenario, vehicle, settings, points, plant.stop_reason,
        mode={"guidance": "open_loop", "open_loop_bank_deg": args.open_loop_bank_deg}, wall_time_s=wall,
    )
    path = write_report(report, args.out)
    print(format_terminal_table(report))
    print(f"report: {path}")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        if args.command is None:
            parser.print_help()
            return EXIT_USAGE
        return {"run": _cmd_run}[args.command](args)
    except ConfigError as exc:
        print(f"{PROG}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
