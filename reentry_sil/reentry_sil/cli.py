"""``reentry-sil``: the command line of the re-entry GNC software-in-the-loop.

* ``run --scenario S --out D``: plan the pre-entry bank, fly closed loop (guidance + control),
  write ``D/report.json`` and print the thesis-style terminal table. The target must lie inside
  the entry point's footprint (computed first); otherwise the run is refused before flight.
* ``run ... --open-loop-bank-deg B``: fly the plant alone with a constant bank.
* ``footprint --scenario S --out D``: fly the steep and shallow boundary profiles, write
  ``D/footprint.json`` with ``min_range_km`` and ``max_range_km``.

User mistakes (bad files, bad values, an unreachable target) end with one line on stderr and exit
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


def _common(p):
    p.add_argument("--scenario", required=True, type=Path, help="scenario YAML (entry interface and target)")
    p.add_argument("--vehicle", type=Path, help="vehicle YAML (default: the scenario's, else the IXV-like vehicle)")
    p.add_argument("--out", required=True, type=Path, help="output folder (created if missing)")
    p.add_argument("--guidance-params", type=Path, metavar="YAML",
                   help="guidance parameter file, ROS layout (default: guidance_node/config/guidance_node.yaml)")
    p.add_argument("--control-params", type=Path, metavar="YAML",
                   help="control parameter file, ROS layout (default: control_node/config/control_node.yaml)")
    p.add_argument("--rk4-substeps", type=int, default=1, metavar="N", help="RK4 steps per 1 s GNC step (default 1)")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=PROG, description="Re-entry GNC software-in-the-loop simulator (IXV, Shuttle-style guidance).")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    run = sub.add_parser("run", help="fly a scenario (closed loop, or open loop with a constant bank) and write report.json")
    _common(run)
    run.add_argument(
        "--open-loop-bank-deg", type=_finite, metavar="B",
        help="fly the plant alone with this constant bank angle [deg], no guidance",
    )
    fp = sub.add_parser("footprint", help="fly the steep and shallow boundary profiles and write footprint.json")
    _common(fp)
    return parser


def _load(args):
    from control_node.parameters import load_control_parameters
    from guidance_node.parameters import load_guidance_parameters
    from reentry_sim_node.entry_plant import PlantSettings

    scenario = load_scenario(args.scenario)
    vehicle = load_vehicle(args.vehicle or scenario.vehicle_path)
    if args.rk4_substeps < 1:
        raise ConfigError(f"--rk4-substeps must be >= 1, got {args.rk4_substeps}")
    return (scenario, vehicle, load_guidance_parameters(args.guidance_params),
            load_control_parameters(args.control_params), PlantSettings(rk4_substeps=args.rk4_substeps))


def _footprint_dict(fp) -> dict:
    def flight(b):
        t = b.terminal
        return {"range_km": b.range_km, "pre_entry_bank_deg": b.pre_entry_bank_deg, "stop_reason": b.stop_reason,
                "terminal": {"time_s": t.time_s, "altitude_m": t.altitude_m, "velocity_mps": t.speed_mps,
                             "latitude_deg": math.degrees(t.latitude_rad), "longitude_deg": math.degrees(t.longitude_rad)},
                "peaks": b.peaks}
    return {"min_range_km": fp.min_range_km, "max_range_km": fp.max_range_km,
            "steep": flight(fp.steep), "shallow": flight(fp.shallow)}


def _cmd_footprint(args) -> int:
    from .footprint import compute_footprint
    from .report import write_report

    scenario, vehicle, gp, cp, settings = _load(args)
    t0 = time.perf_counter()
    fp = compute_footprint(scenario, vehicle, gp, cp, settings)
    data = {"scenario": {"name": scenario.name, "file": scenario.source,
                         "range_to_target_km": scenario.range_to_target_m / 1000.0},
            "vehicle": {"name": vehicle.name, "file": vehicle.source}, **_footprint_dict(fp),
            "target_inside": fp.min_range_km <= scenario.range_to_target_m / 1000.0 <= fp.max_range_km,
            "wall_time_s": time.perf_counter() - t0}
    path = write_report(data, args.out, "footprint.json")
    print(f"footprint of {scenario.name}: {fp.min_range_km:.1f} km (steep, pre-entry bank "
          f"{fp.steep.pre_entry_bank_deg:.0f} deg) to {fp.max_range_km:.1f} km (shallow, pre-entry bank "
          f"{fp.shallow.pre_entry_bank_deg:.0f} deg); target at {scenario.range_to_target_m / 1000.0:.1f} km")
    print(f"footprint: {path}")
    return 0


def _cmd_run(args) -> int:
    from .report import build_report, format_terminal_table, write_report

    scenario, vehicle, gp, cp, settings = _load(args)
    if args.open_loop_bank_deg is not None:
        from reentry_sim_node.dynamics import EntryDynamics
        from reentry_sim_node.entry_plant import EntryPlant
        from reentry_sim_node.open_loop import fly_constant_bank

        if not -180.0 <= args.open_loop_bank_deg <= 180.0:
            raise ConfigError(f"--open-loop-bank-deg must be within [-180, 180], got {args.open_loop_bank_deg:g}")
        t0 = time.perf_counter()
        plant = EntryPlant(EntryDynamics(vehicle), scenario, settings)
        points = fly_constant_bank(plant, math.radians(args.open_loop_bank_deg))
        wall = time.perf_counter() - t0
        report = build_report(scenario, vehicle, settings, points, plant.stop_reason,
                              mode={"guidance": "open_loop", "open_loop_bank_deg": args.open_loop_bank_deg},
                              wall_time_s=wall, bank_rate_limit_deg_s=cp.bank_rate_limit_deg_s)
    else:
        from .closed_loop import fly_closed_loop, guidance_model_for
        from .footprint import compute_footprint
        from .planning import plan_pre_entry_bank

        t0 = time.perf_counter()
        model = guidance_model_for(scenario, vehicle)
        fp = compute_footprint(scenario, vehicle, gp, cp, settings, model=model)
        desired_km = scenario.range_to_target_m / 1000.0
        if not fp.min_range_km <= desired_km <= fp.max_range_km:
            raise ConfigError(
                f"{scenario.source}: target out of reach: the desired range is {desired_km:.1f} km but the footprint "
                f"of this entry point is {fp.min_range_km:.1f} to {fp.max_range_km:.1f} km (steep and shallow flights)")
        t1 = time.perf_counter()
        plan = plan_pre_entry_bank(scenario, vehicle, gp, cp, settings, model=model)
        t2 = time.perf_counter()
        result = fly_closed_loop(scenario, vehicle, gp, cp, settings, pre_entry_bank_rad=plan.bank_rad, model=model)
        wall = result.wall_time_s
        g0 = result.guidance_object
        extra = {
            "guidance": {
                "pre_entry_bank_deg": math.degrees(plan.bank_rad),
                "pre_entry_sweep": [{"bank_deg": math.degrees(c.bank_rad), "range_error_km": c.range_error_m / 1000.0
                                     if math.isfinite(c.range_error_m) else None, "climbed": c.climbed}
                                    for c in plan.candidates],
                "reversals": g0.lateral.reversals,
                "initial_profile": _profile_dict(g0.initial_profile),
                "final_profile": _profile_dict(g0.profile),
                "phase_start_times_s": _phase_starts(result),
            },
            "footprint": {"min_range_km": fp.min_range_km, "max_range_km": fp.max_range_km},
            "planning_wall_time_s": {"footprint": t1 - t0, "pre_entry_sweep": t2 - t1},
        }
        report = build_report(scenario, vehicle, settings, result.points, result.stop_reason,
                              mode={"guidance": "closed_loop", "gain_schedule": cp.gain_schedule},
                              wall_time_s=wall, bank_rate_limit_deg_s=cp.bank_rate_limit_deg_s, extra=extra)
    path = write_report(report, args.out)
    print(format_terminal_table(report))
    print(f"report: {path}")
    return 0


def _profile_dict(p) -> dict:
    return {"c1_mps2": p.c1, "c2": p.c2, "c3": p.c3, "constant_drag_mps2": p.constant_drag_mps2,
            "heat_rate_end_speed_mps": p.heat_rate_end_speed_mps,
            "constant_drag_end_speed_mps": p.constant_drag_end_speed_mps, "transition_slope": p.transition_slope,
            "terminal_drag_mps2": p.terminal.drag_mps2, "terminal_speed_mps": p.terminal.speed_mps,
            "terminal_altitude_m": p.terminal.altitude_m}


def _phase_starts(result) -> dict:
    starts = {}
    for out, point in zip(result.guidance, result.points):
        starts.setdefault(out.phase, point.time_s)
    return starts


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        if args.command is None:
            parser.print_help()
            return EXIT_USAGE
        return {"run": _cmd_run, "footprint": _cmd_footprint}[args.command](args)
    except ConfigError as exc:
        print(f"{PROG}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
