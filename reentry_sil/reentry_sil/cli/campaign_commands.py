"""``montecarlo``, ``sweep``, ``sweep-params`` and ``run --campaign D --case I``: thin wrappers of
:mod:`reentry_sil.campaigns`."""

from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

from reentry_common.config import ConfigError

__all__ = ["add_campaign_commands", "CAMPAIGN_COMMANDS", "run_campaign_case"]


def _int_at_least(minimum: int, what: str):
    """An argparse type: a whole number >= ``minimum``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got '{text}'") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"expected {what} >= {minimum}, got {value}")
        return value

    return parse


_positive_int = _int_at_least(1, "a number")
_seed = _int_at_least(0, "a seed")


def _engine_options(p, common) -> None:
    common(p)
    p.add_argument(
        "--jobs",
        type=_positive_int,
        default=os.cpu_count() or 1,
        metavar="J",
        help="local worker processes (default: every core)",
    )
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="fly on a Dask distributed cluster (e.g. tcp://host:8786) instead of local workers",
    )
    p.add_argument("--resume", action="store_true", help="complete an interrupted campaign in --out")


def add_campaign_commands(sub, common) -> None:
    mc = sub.add_parser("montecarlo", help="dispersed Monte Carlo of a scenario: the table, the summary, the plots")
    _engine_options(mc, common)
    mc.add_argument("--runs", type=_positive_int, required=True, metavar="N", help="number of cases")
    mc.add_argument("--seed", type=_seed, default=0, metavar="K", help="campaign seed (default 0)")
    mc.add_argument("--dispersions", type=Path, metavar="YAML", help="dispersion file (default: the shipped one)")
    sw = sub.add_parser("sweep", help="entry points around the scenario's target: the table and the eligible-entry map")
    _engine_options(sw, common)
    group = sw.add_mutually_exclusive_group(required=True)
    group.add_argument("--grid", type=Path, metavar="G.yaml", help="grid of range, bearing, heading offset, ...")
    group.add_argument("--random", type=_positive_int, metavar="N", help="N random entry points")
    sw.add_argument("--seed", type=_seed, default=0, metavar="K", help="seed of --random (default 0)")
    sw.add_argument("--bounds", type=Path, metavar="B.yaml",
                    help="with --random: the ranges drawn from, directions, a moving target (docs/campaigns.md)")
    sp = sub.add_parser("sweep-params", help="a grid of node parameter values: the table and a heatmap")
    _engine_options(sp, common)
    sp.add_argument(
        "--grid",
        action="append",
        required=True,
        metavar="NODE.PARAM=START:STOP:STEP",
        help="one axis of the grid (both ends included; or NODE.PARAM=V1,V2,...); repeatable",
    )
    sp.add_argument(
        "--metric",
        default="range_error_km",
        metavar="COLUMN",
        help="the table column drawn in the heatmap (default range_error_km)",
    )


def _progress_printer(total_hint: int):
    """A tqdm bar on a terminal (runs/s, ETA, in spec so far), else one line per 10 %."""
    state = {"bar": None, "next": 0.1}

    def progress(done: int, total: int, in_spec: int) -> None:
        if sys.stderr.isatty():
            from tqdm import tqdm

            if state["bar"] is None:
                state["bar"] = tqdm(total=total, initial=done - 1, unit="run", file=sys.stderr, smoothing=0.1)
            state["bar"].update(1)
            state["bar"].set_postfix_str(f"in spec {in_spec}/{done}")
            if done == total:
                state["bar"].close()
        elif done / total >= state["next"] - 1e-12 or done == total:
            print(
                f"  {done} of {total} cases ({100.0 * done / total:.0f} %), in spec {in_spec}",
                file=sys.stderr,
                flush=True,
            )
            while state["next"] <= done / total + 1e-12:
                state["next"] += 0.1

    return progress


def _run(args, inputs) -> int:
    from reentry_sil.campaigns.campaign import CampaignInterrupted, run_campaign
    from reentry_sil.campaigns.plots import draw_campaign_plots
    from reentry_sil.campaigns.results import format_summary
    from reentry_sil.cli.main import _output_folder, interrupted_exit_code

    _output_folder(args.out)  # one line if --out cannot be made or written, before any planning

    where = f"Dask {args.scheduler}" if args.scheduler else f"{args.jobs} local workers"
    print(f"{inputs.kind}: planning on the nominal scenario, then flying ({where}) ...", file=sys.stderr)
    try:
        summary = run_campaign(
            inputs,
            args.out,
            jobs=args.jobs,
            scheduler=args.scheduler,
            resume=args.resume,
            progress=_progress_printer(inputs.runs),
        )
    except CampaignInterrupted as exc:
        print(f"reentry-sil: {exc}", file=sys.stderr)
        return interrupted_exit_code(exc.interrupt)
    print(format_summary(summary))
    files = draw_campaign_plots(args.out, metric=getattr(args, "metric", None))
    print(
        f"table: {args.out / 'runs.parquet'} (and runs.csv); summary: {args.out / 'summary.json'}; "
        f"plots: {len(files)} PNG files in {args.out / 'plots'}"
    )
    return 0


def _inputs(args, kind: str, **extra):
    from reentry_sil.campaigns.campaign import CampaignInputs
    from reentry_sil.cli.main import _overrides

    return CampaignInputs(
        kind=kind,
        scenario=str(args.scenario.resolve()),
        vehicle=str(args.vehicle.resolve()) if args.vehicle else None,
        overrides=_overrides(args),
        **extra,
    )


def _cmd_montecarlo(args) -> int:
    disp = str(args.dispersions.resolve()) if args.dispersions else None
    return _run(args, _inputs(args, "montecarlo", runs=args.runs, seed=args.seed, dispersions=disp))


def _cmd_sweep(args) -> int:
    from reentry_sil.campaigns.sweep import load_sweep_grid

    if args.grid:
        spec = load_sweep_grid(args.grid)
        from reentry_sil.campaigns.sweep import sweep_cases

        runs = len(sweep_cases(args.scenario, spec, 0, 0))
        return _run(args, _inputs(args, "sweep", runs=runs, sweep=spec))
    from reentry_sil.campaigns.sweep import load_sweep_bounds

    spec = load_sweep_bounds(args.bounds) if args.bounds else {"random": True}
    return _run(args, _inputs(args, "sweep", runs=args.random, seed=args.seed, sweep=spec))


def _cmd_sweep_params(args) -> int:
    from reentry_sil.campaigns.cases import parse_grid_option

    grid = [parse_grid_option(g) for g in args.grid]
    runs = math.prod(len(v) for _, _, v in grid)
    return _run(args, _inputs(args, "params", runs=runs, grid=grid))


def run_campaign_case(args) -> int:
    """``reentry-sil run --campaign D --case I --out O [--mode]``: the case again, through the nodes."""
    import yaml

    from reentry_sil.campaigns.campaign import case_row, nominal_case_parameters, relative_difference
    from reentry_sil.reports.report import format_terminal_table, write_report
    from reentry_sil.runs.mission import FlightFailed, fly_mission, prepare_mission

    inputs, case, params = nominal_case_parameters(args.campaign, args.case)
    args.out.mkdir(parents=True, exist_ok=True)
    scenario = Path(inputs.scenario)
    overrides = {node: dict(values) for node, values in params.items()}
    for node in ("reentry_sim_node", "guidance_node"):
        for name in ("scenario_file", "vehicle_file"):
            overrides[node].pop(name, None)
    bands = None
    if case.scenario is not None:  # a sweep's entry point, planned again as the campaign planned it
        mapping = case.scenario
        if "band_fraction" in case.values:  # the target the campaign placed in the entry's band
            from reentry_common.scenario import scenario_from_mapping
            from reentry_sil.campaigns.flight import place_in_band
            from reentry_sil.runs.direct_loop import FlightSetup
            from reentry_sil.runs.run_parameters import node_parameter_set

            drawn = scenario_from_mapping(mapping, f"case {args.case}")
            mapping, bands = place_in_band(FlightSetup.from_parameters(node_parameter_set(params), drawn), mapping,
                                           case.values["band_fraction"])  # the bands, computed once
        scenario = args.out / "scenario.yaml"
        scenario.write_text(yaml.safe_dump(mapping, sort_keys=False))
        for planned in ("pre_entry_bank_deg", "range_aim_offset_km"):
            overrides["guidance_node"].pop(planned, None)
    vehicle = Path(inputs.vehicle) if inputs.vehicle else None
    setup = prepare_mission(
        scenario,
        vehicle,
        overrides,
        check_footprint=case.scenario is not None,
        plan_pre_entry=case.scenario is not None,
        reach=bands,
    )
    try:
        report = fly_mission(setup, args.out, args.mode, echo_plant_log=True)
    except FlightFailed as exc:
        print(f"reentry-sil: error: {exc}", file=sys.stderr)
        return 1
    write_report(report, args.out)
    print(format_terminal_table(report))
    row = case_row(args.campaign, args.case)
    if row is not None and row.get("status") == "flown":
        t = report["terminal"]
        diffs = {
            k: relative_difference(t[k], row[f"terminal_{k}"])
            for k in ("time_s", "altitude_m", "latitude_deg", "longitude_deg", "velocity_mps")
        }
        worst = max(diffs, key=diffs.get)
        print(
            f"case {args.case} of {args.campaign}: terminal state "
            f"{'equals' if diffs[worst] <= 1e-9 else 'DIFFERS from'}"
            f" the campaign row (largest relative difference {diffs[worst]:.2e}, {worst})"
        )
    return 0


CAMPAIGN_COMMANDS = {"montecarlo": _cmd_montecarlo, "sweep": _cmd_sweep, "sweep-params": _cmd_sweep_params}


def check_campaign_run(args) -> None:
    if args.campaign is not None and args.case is None:
        raise ConfigError("--campaign needs --case I (the case to fly again)")
    if args.case is not None and args.campaign is None:
        raise ConfigError("--case needs --campaign D")
