"""A mission run end to end: pre-flight planning, the flight in one of three modes, the report.

Modes:

* ``in-process`` (default): the four ROS nodes and the recorder in this process, on one
  deterministic executor; the bag is the record and the report is made from it.
* ``processes``: one process per node over a loopback zenoh router (``launcher``).
* ``direct``: the same laws in a plain Python loop, no middleware and no bag: the fast
  path for tuning; it flies the very same numbers (same navigation path, same calls).

Pre-flight (all modes): the footprint check (a target outside the steep/shallow band is
refused before flight) and the pre-entry bank sweep, whose choice is handed to guidance as
its ``pre_entry_bank_deg`` parameter (unless the user set that parameter).
"""

from __future__ import annotations

import math
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from reentry_common.config import ConfigError
from reentry_common.scenario import Scenario, load_scenario
from reentry_common.topics import GUIDANCE, GuidancePhase
from reentry_common.vehicle import Vehicle
from reentry_sil.reports.report import build_report
from reentry_sil.runs.direct_loop import FlightSetup
from reentry_sil.runs.run_parameters import node_parameter_set, run_parameters, write_parameters_file
from reentry_sim_node.entry_plant import PlantSettings
from reentry_sim_node.plant_builder import plant_settings

__all__ = ["MissionSetup", "prepare_mission", "fly_mission", "MODES", "FlightFailed"]

MODES = ("in-process", "processes", "direct")


class FlightFailed(RuntimeError):
    """The flight did not complete (a node failed or did not answer); the message says which."""


@dataclass
class MissionSetup:
    flight: FlightSetup  # the run's node parameters and the models they name
    scenario_path: Path
    vehicle_path: Path | None
    params: dict[str, dict[str, Any]]  # {node: {param: value}}: the run's parameter file
    footprint: Any = None  # the physical band (planning.footprint.Footprint)
    reach: Any = None  # both bands (planning.reach.Reach)
    plan: Any = None

    @property
    def scenario(self) -> Scenario:
        return self.flight.scenario

    @property
    def vehicle(self) -> Vehicle:
        """The vehicle the plant flies."""
        return self.flight.plant_vehicle

    @property
    def settings(self) -> PlantSettings:
        return plant_settings(self.flight.nodes.plant)


def prepare_mission(
    scenario_path: Path,
    vehicle_path: Path | None,
    overrides: dict,
    *,
    check_footprint: bool = True,
    plan_pre_entry: bool = True,
    reach=None,
) -> MissionSetup:
    """Load and validate everything, check the target is reachable, plan the pre-entry bank.

    The footprint and the plan are made on the ground's view of the run (the guidance's vehicle,
    perfect navigation): a plant flying another vehicle flies the nominal plan. ``reach`` (a
    ``planning.reach.Reach``): the entry point's bands already computed, used instead of computing them
    again (a band-placed sweep case, whose target was put inside them: ``campaigns.flight.place_in_band``).
    """
    from reentry_sil.planning.entry_checks import check_entry_state
    from reentry_sil.planning.pre_entry import plan_pre_entry_bank
    from reentry_sil.planning.reach import check_reach

    scenario = load_scenario(scenario_path)
    vehicle_path = vehicle_path or scenario.vehicle_path
    params = run_parameters(scenario_path, vehicle_path, overrides)
    setup = MissionSetup(
        FlightSetup.from_parameters(node_parameter_set(params)), Path(scenario_path), vehicle_path, params
    )
    if check_footprint and reach is not None:
        setup.reach = reach
        setup.footprint = reach.footprint
    elif check_footprint:
        try:
            setup.reach = check_reach(setup.flight)
        except ConfigError as exc:
            raise ConfigError(f"{scenario.source}: {exc}") from None
        setup.footprint = setup.reach.footprint
    elif plan_pre_entry:
        check_entry_state(scenario, setup.flight.nodes.guidance.pre_entry_end_dynamic_pressure_pa)
    if plan_pre_entry and "pre_entry_bank_deg" not in overrides.get(GUIDANCE, {}):
        plan = plan_pre_entry_bank(setup.flight)
        setup.plan = plan
        fixed = {GUIDANCE: {k: v for k, v in plan.parameters().items() if k not in overrides.get(GUIDANCE, {})}}
        setup.params = run_parameters(scenario_path, vehicle_path, overrides, fixed=fixed)
        setup.flight = setup.flight.with_parameters(guidance=node_parameter_set(setup.params).guidance)
    return setup


def _git_revision() -> str:
    try:
        out = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            timeout=5,
            cwd=Path(__file__).resolve().parent,
        )
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def _guidance_extra(setup: MissionSetup, trajectory) -> dict:
    """Guidance facts of the flight, from the recorded signals."""
    starts: dict[str, float] = {}
    for stamp, phase, _ in sorted(trajectory.guidance_status):
        starts.setdefault(GuidancePhase(phase).value, stamp / 1e9)
    status = [s for s in trajectory.guidance_status if s[1] != GuidancePhase.PRE_ENTRY.value]
    reversals = trajectory.signals.get("reversals", {})
    extra = {
        "pre_entry_bank_deg": setup.params[GUIDANCE]["pre_entry_bank_deg"],
        "range_aim_offset_km": setup.params[GUIDANCE]["range_aim_offset_km"],
        "reversals": int(reversals[max(reversals)]) if reversals else 0,
        "phase_start_times_s": starts,
        "initial_profile": status[0][2] if status else None,
        "final_profile": status[-1][2] if status else None,
    }
    if setup.plan is not None:
        extra["pre_entry_sweep"] = [
            {
                "bank_deg": math.degrees(c.bank_rad),
                "range_error_km": c.range_error_m / 1000.0 if math.isfinite(c.range_error_m) else None,
                "climbed": c.climbed,
                "flown_miss_km": c.flown_miss_m / 1000.0 if math.isfinite(c.flown_miss_m) else None,
                "corner_miss_km": c.corner_miss_m / 1000.0 if math.isfinite(c.corner_miss_m) else None,
            }
            for c in setup.plan.candidates
        ]
        extra["aim_tries"] = [{"offset_km": a.offset_km, "range_error_km": a.range_error_m / 1000.0,
                               "meets_spec": a.meets_spec} for a in setup.plan.aim_tries]
    return extra


def fly_mission(
    setup: MissionSetup, out_dir: Path, mode: str = "in-process", command: str = "", echo_plant_log: bool = False,
    live=None,
) -> dict:
    """Fly a prepared mission; write the parameter file and the bag into ``out_dir``; return the report."""
    if mode not in MODES:
        raise ConfigError(f"--mode must be one of {', '.join(MODES)}, got '{mode}'")
    out_dir.mkdir(parents=True, exist_ok=True)
    params_file = write_parameters_file(setup.params, out_dir / "parameters.yaml")
    cp = setup.flight.nodes.control
    extra: dict[str, Any] = {}
    if setup.reach is not None:
        extra["footprint"] = setup.reach.as_dict()
    if mode == "direct":
        from reentry_sil.runs.direct_loop import fly_closed_loop

        result = fly_closed_loop(setup.flight)
        points, stop_reason, wall = result.points, result.stop_reason, result.wall_time_s
        extra["guidance"] = {
            "pre_entry_bank_deg": setup.flight.nodes.guidance.pre_entry_bank_deg,
            "reversals": result.guidance_object.lateral.reversals,
        }
    else:
        from reentry_sil.reports.trajectory import load_trajectory

        bag_dir = out_dir / "bag"
        if bag_dir.exists():
            raise ConfigError(f"{bag_dir} exists already: choose a new --out folder (a bag is never overwritten)")
        run_info = {
            "command": command or " ".join(sys.argv),
            "mode": mode,
            "git_revision": _git_revision(),
            "scenario": str(setup.scenario_path.resolve()),
            "parameters_file": str(params_file),
        }
        attachments = {"scenario.yaml": setup.scenario_path, "parameters.yaml": params_file}
        if setup.vehicle_path:
            attachments["vehicle.yaml"] = Path(setup.vehicle_path)
        if mode == "in-process":
            from reentry_sil.runs.in_process import run_in_process

            result = run_in_process(params_file, bag_dir, run_info=run_info, attachments=attachments, live=live)
        else:
            from reentry_sil.runs.launcher import run_processes

            result = run_processes(
                params_file,
                bag_dir,
                run_info=run_info,
                attachments=attachments,
                logs_dir=out_dir / "logs",
                echo_plant_log=echo_plant_log,
            )
        if result.exit_code != 0:
            raise FlightFailed(f"{result.failure or 'the flight failed'}; what was recorded is in {bag_dir}")
        trajectory = load_trajectory(bag_dir)
        points, wall = trajectory.points, result.wall_time_s
        stop_reason = trajectory.stop_reason
        extra["guidance"] = _guidance_extra(setup, trajectory)
        extra["bag"] = {
            "path": str(bag_dir),
            "messages": sum(trajectory.counts.values()),
            "clock_messages": trajectory.counts.get("/clock", 0),
        }
    return build_report(
        setup.scenario,
        setup.vehicle,
        setup.settings,
        points,
        stop_reason,
        mode={"guidance": "closed_loop", "mode": mode, "gain_schedule": cp.gain_schedule},
        wall_time_s=wall,
        bank_rate_limit_deg_s=cp.bank_rate_limit_deg_s,
        extra=extra,
    )


def open_loop_report(setup: MissionSetup, bank_deg: float) -> dict:
    """The plant alone with a constant bank (no guidance, no nodes)."""
    from reentry_sim_node.open_loop import fly_constant_bank
    from reentry_sim_node.plant_builder import build_plant

    if not -180.0 <= bank_deg <= 180.0:
        raise ConfigError(f"--open-loop-bank-deg must be within [-180, 180], got {bank_deg:g}")
    cp = setup.flight.nodes.control
    t0 = time.perf_counter()
    plant = build_plant(setup.flight.nodes.plant, setup.scenario, setup.vehicle)
    points = fly_constant_bank(plant, math.radians(bank_deg))
    return build_report(
        setup.scenario,
        setup.vehicle,
        setup.settings,
        points,
        plant.stop_reason,
        mode={"guidance": "open_loop", "open_loop_bank_deg": bank_deg},
        wall_time_s=time.perf_counter() - t0,
        bank_rate_limit_deg_s=cp.bank_rate_limit_deg_s,
    )
