"""The run report ``report.json``: terminal state, peaks, heat load, provenance."""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Sequence

from reentry_common.earth import great_circle_range_m
from reentry_common.scenario import Scenario
from reentry_common.vehicle import Vehicle
from reentry_sim_node.dynamics import FlightPoint
from reentry_sim_node.entry_plant import PlantSettings, StopReason

__all__ = ["build_report", "write_report", "format_terminal_table"]

REPORT_VERSION = 1


def _terminal_block(scenario: Scenario, fp: FlightPoint) -> dict:
    eip = scenario.eip
    return {
        "time_s": fp.time_s,
        "altitude_m": fp.altitude_m,
        "latitude_deg": math.degrees(fp.latitude_rad),
        "longitude_deg": math.degrees(fp.longitude_rad),
        "velocity_mps": fp.speed_mps,
        "mach": fp.mach,
        "flight_path_angle_deg": math.degrees(fp.flight_path_angle_rad),
        "heading_deg": math.degrees(fp.heading_rad),
        "range_flown_km": great_circle_range_m(eip.latitude_rad, eip.longitude_rad, fp.latitude_rad, fp.longitude_rad)
        / 1000.0,
    }


def build_report(
    scenario: Scenario,
    vehicle: Vehicle,
    settings: PlantSettings,
    points: Sequence[FlightPoint],
    stop_reason: str,
    mode: dict,
    wall_time_s: float,
) -> dict:
    """Assemble the report; every value but ``wall_time_s`` is deterministic."""
    last = points[-1]
    return {
        "report_version": REPORT_VERSION,
        "scenario": {"name": scenario.name, "file": scenario.source,
                     "range_to_target_km": scenario.range_to_target_m / 1000.0},
        "vehicle": {"name": vehicle.name, "file": vehicle.source},
        "mode": mode,
        "settings": {"gnc_step_s": settings.gnc_step_s, "rk4_substeps": settings.rk4_substeps,
                     "altitude_floor_m": settings.altitude_floor_m, "max_time_s": settings.max_time_s},
        "stop_reason": stop_reason,
        "stop_description": StopReason.DESCRIPTIONS.get(stop_reason, stop_reason),
        "terminal": _terminal_block(scenario, last),
        "peaks": {
            "heat_flux_wpm2": max(p.heat_flux_wpm2 for p in points),
            "dynamic_pressure_pa": max(p.dynamic_pressure_pa for p in points),
            "load_factor_g": max(p.load_factor_g for p in points),
        },
        "heat_load_jpm2": last.heat_load_jpm2,
        "wall_time_s": wall_time_s,
    }


def write_report(report: dict, out_dir: Path) -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / "report.json"
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(report, indent=2) + "\n")
    tmp.replace(path)
    return path


def format_terminal_table(report: dict) -> str:
    t = report["terminal"]
    rows = [
        ("time", f"{t['time_s']:.2f} s"),
        ("altitude", f"{t['altitude_m'] / 1000.0:.3f} km"),
        ("latitude", f"{t['latitude_deg']:.4f} deg"),
        ("longitude", f"{t['longitude_deg']:.4f} deg"),
        ("velocity (Earth-relative)", f"{t['velocity_mps']:.2f} m/s"),
        ("Mach", f"{t['mach']:.4f}"),
        ("flight-path angle", f"{t['flight_path_angle_deg']:.3f} deg"),
        ("range flown", f"{t['range_flown_km']:.1f} km"),
    ]
    p = report["peaks"]
    rows += [
        ("peak heat flux", f"{p['heat_flux_wpm2'] / 1000.0:.1f} kW/m^2"),
        ("peak dynamic pressure", f"{p['dynamic_pressure_pa']:.0f} Pa"),
        ("peak load factor", f"{p['load_factor_g']:.2f} g"),
        ("heat load", f"{report['heat_load_jpm2'] / 1e6:.1f} MJ/m^2"),
    ]
    width = max(len(r[0]) for r in rows)
    head = f"terminal state: {report['stop_description']}"
    return "\n".join([head] + [f"  {name:<{width}}  {value}" for name, value in rows])
