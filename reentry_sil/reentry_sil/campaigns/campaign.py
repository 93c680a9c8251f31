"""A campaign end to end: inputs, the nominal plan, the cases, the flights, the results.

The plan is made once on the nominal scenario, as on the ground (``prepare_mission``: entry checks,
footprint, pre-entry bank sweep); Monte Carlo and parameter-grid cases fly that plan without
knowing their dispersion. A sweep plans each entry point as ``reentry-sil run`` would, and a
target outside that entry point's footprint is a refused case.

``D/campaign.yaml`` holds every input (the scenario, vehicle and dispersion files' contents, the
options, the plan) and the package versions: enough to run the campaign again, and what
``--resume`` and ``reentry-sil run --campaign D --case I`` read.
"""

from __future__ import annotations

import math
import platform
import sys
import time
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any, Callable

import yaml

from reentry_common.config import ConfigError

from .cases import Case, monte_carlo_cases, parameter_grid_cases
from .dispersions import default_dispersions_path, load_dispersions
from .executors import run_cases
from .flight import TRAJECTORY_FIELDS, WINDOW_STOPS, CampaignContext
from .results import append_row, read_rows, summarise, write_json, write_table

__all__ = [
    "CampaignInputs",
    "prepare_campaign",
    "run_campaign",
    "CampaignInterrupted",
    "load_campaign_inputs",
    "CAMPAIGN_FILE",
]

CAMPAIGN_FILE = "campaign.yaml"
_SAMPLE_TRAJECTORIES = 100  # the first N cases keep their trajectory (percentile bands)
_VERSIONED = ("numpy", "scipy", "pyarrow", "dask", "distributed", "eclipse-zenoh", "rosbags", "mcap")


class CampaignInterrupted(RuntimeError):
    """Ctrl-C or SIGTERM: the finished cases are in the table; the message says how to complete it; ``interrupt``
    is the KeyboardInterrupt that stopped the campaign."""

    def __init__(self, message: str, interrupt: BaseException | None = None):
        super().__init__(message)
        self.interrupt = interrupt


@dataclass(frozen=True)
class CampaignInputs:
    kind: str  # montecarlo | sweep | params
    scenario: str  # path
    vehicle: str | None = None
    overrides: dict = field(default_factory=dict)  # the user's --set / --params-file
    runs: int = 0
    seed: int = 0
    dispersions: str | None = None  # path (montecarlo)
    grid: list = field(default_factory=list)  # params: [[node, param, [values]]]
    sweep: dict = field(default_factory=dict)  # sweep: the entry points' spec (reentry_sil.campaigns.sweep)
    stop_after: str = ""  # params: end each flight when this metric window is over (flight.WINDOW_STOPS)

    def as_dict(self) -> dict:
        return {
            "kind": self.kind,
            "scenario": self.scenario,
            "vehicle": self.vehicle,
            "overrides": self.overrides,
            "runs": self.runs,
            "seed": self.seed,
            "dispersions": self.dispersions,
            "grid": [[n, p, list(v)] for n, p, v in self.grid],
            "sweep": self.sweep,
            "stop_after": self.stop_after,
        }


def _versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for name in _VERSIONED:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            pass
    from reentry_sil.runs.mission import _git_revision

    out["reentry_sil_git_revision"] = _git_revision()
    return out


def prepare_campaign(inputs: CampaignInputs) -> tuple[CampaignContext, list[Case], dict]:
    """The shared context (nominal parameters and plan), the cases, and the campaign record."""
    from reentry_sil.runs.mission import prepare_mission
    from reentry_sil.runs.run_parameters import run_parameters

    vehicle = Path(inputs.vehicle) if inputs.vehicle else None
    record: dict[str, Any] = {"inputs": inputs.as_dict(), "files": {}}
    scenario_path = Path(inputs.scenario)
    record["files"]["scenario"] = scenario_path.read_text() if scenario_path.is_file() else None
    if inputs.kind == "sweep":
        from .sweep import sweep_cases

        params = run_parameters(scenario_path, vehicle, inputs.overrides)
        cases = sweep_cases(scenario_path, inputs.sweep, inputs.runs, inputs.seed)
        context = CampaignContext(params, plan_per_case=True, sample_cases=frozenset())
        return context, cases, record
    setup = prepare_mission(scenario_path, vehicle, inputs.overrides)
    record["plan"] = {
        "pre_entry_bank_deg": setup.params["guidance_node"]["pre_entry_bank_deg"],
        "range_aim_offset_km": setup.params["guidance_node"]["range_aim_offset_km"],
        "bands_km": setup.reach.as_dict(),
    }
    lim = setup.vehicle.limits
    record["limits"] = {
        "peak_heat_flux_wpm2": lim.heat_flux_wpm2,
        "peak_dynamic_pressure_pa": lim.dynamic_pressure_pa,
        "peak_load_factor_g": lim.load_factor_g,
    }
    if inputs.kind == "montecarlo":
        path = Path(inputs.dispersions) if inputs.dispersions else default_dispersions_path()
        dispersions = load_dispersions(path, setup.params)
        record["files"]["dispersions"] = dispersions.raw
        cases = monte_carlo_cases(dispersions, inputs.runs, inputs.seed)
    else:
        for node, param, _ in inputs.grid:
            if node not in setup.params or param not in setup.params[node]:
                raise ConfigError(f"--grid: unknown parameter '{node}.{param}'")
        cases = parameter_grid_cases([tuple(g) for g in inputs.grid])
    sample = frozenset(c.case_id for c in cases[:_SAMPLE_TRAJECTORIES])
    if inputs.stop_after and inputs.stop_after not in WINDOW_STOPS:
        raise ConfigError(f"stop_after must be one of {sorted(WINDOW_STOPS)}, got '{inputs.stop_after}'")
    from control_node.control_step import CLOSED_LOOP_PARAMETERS

    share = inputs.kind == "params" and all(n == "control_node" and p in CLOSED_LOOP_PARAMETERS
                                            for n, p, _ in inputs.grid)
    context = CampaignContext(setup.params, sample_cases=sample, stop_after=inputs.stop_after,
                              share_pre_entry=share)
    return context, cases, record


def load_campaign_inputs(out_dir: Path) -> CampaignInputs:
    """The inputs stored in ``D/campaign.yaml``."""
    path = Path(out_dir) / CAMPAIGN_FILE
    if not path.is_file():
        raise ConfigError(f"{out_dir}: no {CAMPAIGN_FILE}: not a campaign folder")
    data = yaml.safe_load(path.read_text())["inputs"]
    data["grid"] = [tuple(g) for g in data.get("grid") or []]
    return CampaignInputs(**data)


def _check_folder(out_dir: Path, inputs: CampaignInputs, resume: bool) -> None:
    record = out_dir / CAMPAIGN_FILE
    if resume:
        if not record.is_file():
            raise ConfigError(f"--resume: {out_dir} holds no campaign to resume")
        stored = load_campaign_inputs(out_dir)
        if stored.as_dict() != inputs.as_dict():
            raise ConfigError(
                f"--resume: {out_dir} holds another campaign (its inputs are in {record}); "
                "give the same options, or a new --out"
            )
    elif record.is_file() or (out_dir / "rows.jsonl").is_file():
        raise ConfigError(f"{out_dir} holds a campaign already: --resume to complete it, or choose a new --out")


def _save_trajectory(out_dir: Path, case_id: int, trajectory: dict) -> None:
    import numpy as np

    folder = out_dir / "trajectories"
    folder.mkdir(exist_ok=True)
    tmp = folder / f".case_{case_id:06d}.npz"
    with open(tmp, "wb") as f:
        np.savez(f, **{k: np.asarray(trajectory[k]) for k in TRAJECTORY_FIELDS})
    tmp.replace(folder / f"case_{case_id:06d}.npz")


def run_campaign(
    inputs: CampaignInputs,
    out_dir: Path,
    *,
    jobs: int = 1,
    scheduler: str | None = None,
    resume: bool = False,
    progress: Callable[[int, int, int], None] | None = None,
) -> dict:
    """Fly the campaign into ``out_dir``; returns the summary. Ctrl-C (or SIGTERM, which the CLI turns into a
    KeyboardInterrupt) raises :class:`CampaignInterrupted` after writing the table of the finished cases."""
    t0 = time.perf_counter()
    out_dir.mkdir(parents=True, exist_ok=True)
    _check_folder(out_dir, inputs, resume)
    context, cases, record = prepare_campaign(inputs)
    record["versions"] = _versions()
    record["command"] = " ".join(["reentry-sil", *sys.argv[1:]])
    if not resume:
        (out_dir / CAMPAIGN_FILE).write_text(yaml.safe_dump(record, sort_keys=False))
    done = read_rows(out_dir)
    todo = [c for c in cases if c.case_id not in done]
    in_spec = sum(bool(r.get("meets_spec")) for r in done.values())
    interrupted: BaseException | None = None
    try:
        for row, trajectory in run_cases(context, todo, jobs, scheduler):
            if trajectory is not None:  # first: a row on disk has its trajectory on disk
                _save_trajectory(out_dir, row["case_id"], trajectory)
            append_row(out_dir, row)
            done[row["case_id"]] = row
            in_spec += bool(row.get("meets_spec"))
            if progress:
                progress(len(done), len(cases), in_spec)
    except KeyboardInterrupt as exc:
        interrupted = exc
        done = read_rows(out_dir)  # Ctrl-C may land between a row's append and `done`: the file is the truth
    rows = write_table(out_dir, done.values())
    summary = summarise(rows, len(cases), time.perf_counter() - t0)
    summary["kind"] = inputs.kind
    write_json(out_dir / "summary.json", summary)
    if interrupted is not None:
        raise CampaignInterrupted(
            f"interrupted: {len(rows)} of {len(cases)} cases flown, their table is in "
            f"{out_dir}; run the same command with --resume to fly the rest", interrupted
        )
    return summary


def nominal_case_parameters(out_dir: Path, case_id: int) -> tuple[CampaignInputs, Case, dict]:
    """(inputs, the case, its full node parameters) of a campaign's case, rebuilt from its inputs."""
    from .flight import merge_overrides

    inputs = load_campaign_inputs(out_dir)
    context, cases, _ = prepare_campaign(inputs)
    by_id = {c.case_id: c for c in cases}
    if case_id not in by_id:
        raise ConfigError(f"--case {case_id}: the campaign in {out_dir} has cases 0 to {len(cases) - 1}")
    case = by_id[case_id]
    return inputs, case, merge_overrides(context.params, case.overrides)


def case_row(out_dir: Path, case_id: int) -> dict | None:
    return read_rows(out_dir).get(case_id)


def relative_difference(a: float, b: float) -> float:
    return abs(a - b) / max(abs(a), abs(b), 1e-300) if math.isfinite(a) and math.isfinite(b) else math.inf
