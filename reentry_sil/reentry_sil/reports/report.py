"""The run report ``report.json``: terminal state and guidance errors, peaks against limits, provenance.

Terminal errors (docs/guidance_control.md, "Terminal errors"):

* ``range_km``: great-circle range flown (entry point to terminal point) minus the desired range
  (entry point to target), both on the sphere of the WGS84 equatorial radius (thesis eq. 76);
* ``miss_distance_km``: great-circle distance from the terminal point to the target;
* ``velocity_pct``: terminal Earth-relative speed against the nominal ``M_target a_US76(h_target)``
  (448.58 m/s for Mach 1.5 at 26 km), in percent;
* ``altitude_pct``: terminal altitude against the target altitude (26 km), in percent.

``meets_spec`` holds when the flight ended at the Mach trigger with |range| < 10 km, miss < 10 km,
|velocity| < 0.2 %, |altitude| < 3 % (thesis L3240-L3242; the miss distance is this project's),
no corridor limit exceeded and the bank rate never above its limit.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Sequence

from reentry_common.atmosphere import us76
from reentry_common.earth import great_circle_range_m
from reentry_common.scenario import Scenario
from reentry_common.vehicle import CorridorLimits, Vehicle
from reentry_sim_node.dynamics import FlightPoint
from reentry_sim_node.entry_plant import PlantSettings, StopReason
from reentry_sim_node.plant_builder import plant_settings

__all__ = [
    "SPEC",
    "corridor_peaks",
    "limits_exceeded",
    "describe_limits_exceeded",
    "build_report",
    "closed_loop_terminal",
    "write_report",
    "format_terminal_table",
    "terminal_errors",
    "nominal_terminal_speed_mps",
]

REPORT_VERSION = 2
SPEC = {"range_km": 10.0, "miss_distance_km": 10.0, "velocity_pct": 0.2, "altitude_pct": 3.0}
_RATE_TOLERANCE = 1e-9  # deg/s: the rate limiter's own rounding


def nominal_terminal_speed_mps(scenario: Scenario) -> float:
    """The nominal terminal speed: target Mach times the US76 speed of sound at the target altitude."""
    t = scenario.target
    return t.mach * us76()(t.altitude_m).speed_of_sound_mps


def terminal_errors(scenario: Scenario, fp: FlightPoint) -> dict:
    eip, t = scenario.eip, scenario.target
    flown = great_circle_range_m(eip.latitude_rad, eip.longitude_rad, fp.latitude_rad, fp.longitude_rad)
    miss = great_circle_range_m(fp.latitude_rad, fp.longitude_rad, t.latitude_rad, t.longitude_rad)
    v_nom = nominal_terminal_speed_mps(scenario)
    return {
        "range_km": (flown - scenario.range_to_target_m) / 1000.0,
        "miss_distance_km": miss / 1000.0,
        "velocity_pct": 100.0 * (fp.speed_mps - v_nom) / v_nom,
        "altitude_pct": 100.0 * (fp.altitude_m - t.altitude_m) / t.altitude_m,
    }


def _max_bank_rate_deg_s(points: Sequence[FlightPoint], gnc_step_s: float) -> float:
    """Largest change of the bank flown between consecutive GNC steps, per GNC step [deg/s]: the
    command's, unless the plant's bank actuator is on (then the actuator's response, never faster).

    The bank is held over each step (zero-order hold), so this is the rate the limiter bounds. The
    first point (t = 0, before any command) is left out; the last step, cut short at the Mach
    trigger, counts with the full GNC step, because its command was issued for the whole step.
    """
    steps = [abs(b.bank_rad - a.bank_rad) for a, b in zip(points[1:], points[2:])]
    return math.degrees(max(steps, default=0.0)) / gnc_step_s


_LIMIT_NAMES = {"heat_flux_wpm2": ("heat-flux", 1e-3, "kW/m^2"), "dynamic_pressure_pa": ("dynamic-pressure", 1.0, "Pa"),
                "load_factor_g": ("load-factor", 1.0, "g")}  # the corridor limits a phrase names


def corridor_peaks(points: Sequence[FlightPoint]) -> dict[str, float]:
    """A flight's largest heat flux, dynamic pressure and load factor."""
    return {
        "heat_flux_wpm2": max(p.heat_flux_wpm2 for p in points),
        "dynamic_pressure_pa": max(p.dynamic_pressure_pa for p in points),
        "load_factor_g": max(p.load_factor_g for p in points),
    }


def _corridor_limits(lim: CorridorLimits) -> dict[str, float | None]:
    """The vehicle's corridor limits under the peaks' keys (None: no limit)."""
    return {k: (v if math.isfinite(v) else None) for k, v in
            (("heat_flux_wpm2", lim.heat_flux_wpm2), ("dynamic_pressure_pa", lim.dynamic_pressure_pa),
             ("load_factor_g", lim.load_factor_g))}


def limits_exceeded(peaks: dict[str, float], limits: dict[str, float | None]) -> list[str]:
    """The keys of the ``peaks`` above their limits (None: no limit); the bank rate with its tolerance."""
    return [k for k in peaks if limits.get(k) is not None
            and peaks[k] > limits[k] + (_RATE_TOLERANCE if k == "bank_rate_deg_s" else 0.0)]


def describe_limits_exceeded(peaks: dict[str, float], limits: CorridorLimits) -> list[str]:
    """The corridor limits a flight's ``peaks`` exceed, in one phrase each (none when within them): refusals and
    band edges."""
    lims = _corridor_limits(limits)
    out = []
    for key in limits_exceeded({k: v for k, v in peaks.items() if k in lims}, lims):
        name, scale, unit = _LIMIT_NAMES[key]
        out.append(f"the {name} limit ({peaks[key] * scale:.4g} {unit} against {lims[key] * scale:.4g})")
    return out


def build_report(
    scenario: Scenario,
    vehicle: Vehicle,
    settings: PlantSettings,
    points: Sequence[FlightPoint],
    stop_reason: str,
    mode: dict,
    wall_time_s: float,
    bank_rate_limit_deg_s: float,
    extra: dict | None = None,
) -> dict:
    """Assemble the report; every value but ``wall_time_s`` is deterministic."""
    last = points[-1]
    eip, t = scenario.eip, scenario.target
    peaks = {**corridor_peaks(points), "bank_rate_deg_s": _max_bank_rate_deg_s(points, settings.gnc_step_s)}
    limits = {**_corridor_limits(vehicle.limits), "bank_rate_deg_s": bank_rate_limit_deg_s}
    exceeded = limits_exceeded(peaks, limits)
    errors = terminal_errors(scenario, last)
    meets = stop_reason == StopReason.MACH_TRIGGER and not exceeded and all(abs(errors[k]) < SPEC[k] for k in SPEC)
    terminal = {
        "time_s": last.time_s,
        "altitude_m": last.altitude_m,
        "latitude_deg": math.degrees(last.latitude_rad),
        "longitude_deg": math.degrees(last.longitude_rad),
        "velocity_mps": last.speed_mps,
        "mach": last.mach,
        "flight_path_angle_deg": math.degrees(last.flight_path_angle_rad),
        "heading_deg": math.degrees(last.heading_rad),
        "range_flown_km": great_circle_range_m(
            eip.latitude_rad, eip.longitude_rad, last.latitude_rad, last.longitude_rad
        )
        / 1000.0,
        "target": {
            "latitude_deg": math.degrees(t.latitude_rad),
            "longitude_deg": math.degrees(t.longitude_rad),
            "altitude_m": t.altitude_m,
            "mach": t.mach,
            "velocity_mps": nominal_terminal_speed_mps(scenario),
            "range_km": scenario.range_to_target_m / 1000.0,
        },
        "errors": errors,
        "peaks": peaks,
        "limits": limits,
        "limits_exceeded": exceeded,
        "heat_load_jpm2": last.heat_load_jpm2,
        "meets_spec": meets,
        "spec": SPEC,
        "wall_time_s": wall_time_s,
    }
    report = {
        "report_version": REPORT_VERSION,
        "scenario": {
            "name": scenario.name,
            "file": scenario.source,
            "range_to_target_km": scenario.range_to_target_m / 1000.0,
        },
        "vehicle": {"name": vehicle.name, "file": vehicle.source},
        "mode": mode,
        "settings": {
            "gnc_step_s": settings.gnc_step_s,
            "rk4_substeps": settings.rk4_substeps,
            "altitude_floor_m": settings.altitude_floor_m,
            "max_time_s": settings.max_time_s,
        },
        "stop_reason": stop_reason,
        "stop_description": StopReason.DESCRIPTIONS.get(stop_reason, stop_reason),
        "terminal": terminal,
        "peaks": peaks,
        "heat_load_jpm2": last.heat_load_jpm2,
        "wall_time_s": wall_time_s,
    }
    if extra:
        report.update(extra)
    return report


def closed_loop_terminal(setup, result) -> dict:
    """The report's ``terminal`` section of a direct-loop flight: ``setup`` a ``runs.direct_loop.FlightSetup``,
    ``result`` its ``ClosedLoopResult`` (the truth vehicle, the plant's settings, the controller's rate limit)."""
    n = setup.nodes
    return build_report(setup.scenario, setup.plant_vehicle, plant_settings(n.plant), result.points,
                        result.stop_reason, {}, 0.0, n.control.bank_rate_limit_deg_s)["terminal"]


def write_report(report: dict, out_dir: Path, name: str = "report.json") -> Path:
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / name
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(report, indent=2) + "\n")
    tmp.replace(path)
    return path


def format_terminal_table(report: dict) -> str:
    """The thesis-style terminal table (thesis Table 23: nominal, actual, guidance error) and the peaks."""
    t = report["terminal"]
    tg, e = t["target"], t["errors"]
    rows = [
        ("Velocity", f"{tg['velocity_mps']:.4f} m/s", f"{t['velocity_mps']:.4f} m/s", f"{e['velocity_pct']:+.4f} %"),
        (
            "Altitude",
            f"{tg['altitude_m'] / 1000.0:.3f} km",
            f"{t['altitude_m'] / 1000.0:.3f} km",
            f"{e['altitude_pct']:+.4f} %",
        ),
        (
            "Latitude",
            f"{tg['latitude_deg']:.4f} deg",
            f"{t['latitude_deg']:.4f} deg",
            f"{t['latitude_deg'] - tg['latitude_deg']:+.4f} deg",
        ),
        (
            "Longitude",
            f"{tg['longitude_deg']:.4f} deg",
            f"{t['longitude_deg']:.4f} deg",
            f"{(t['longitude_deg'] - tg['longitude_deg'] + 180.0) % 360.0 - 180.0:+.4f} deg",
        ),
        ("Range", f"{tg['range_km']:.1f} km", f"{t['range_flown_km']:.1f} km", f"{e['range_km']:+.3f} km"),
        ("Miss distance", "0 km", f"{e['miss_distance_km']:.3f} km", f"{e['miss_distance_km']:.3f} km"),
    ]
    head = ("Conditions", "Nominal", "Actual", "Guidance error")
    widths = [max(len(r[i]) for r in rows + [head]) for i in range(4)]
    line = lambda r: ("  " + "  ".join(f"{c:<{w}}" for c, w in zip(r, widths))).rstrip()  # noqa: E731
    out = [
        f"terminal state: {report['stop_description']} at t = {t['time_s']:.2f} s (Mach {t['mach']:.4f})",
        line(head),
    ] + [line(r) for r in rows]
    p, lim = t["peaks"], t["limits"]

    def vs(key, scale, unit, fmt):
        limit = lim[key]
        return f"{p[key] * scale:{fmt}} {unit}" + (f" (limit {limit * scale:{fmt}})" if limit is not None else "")

    out += [
        f"  peak heat flux {vs('heat_flux_wpm2', 1e-3, 'kW/m^2', '.1f')}, "
        f"dynamic pressure {vs('dynamic_pressure_pa', 1.0, 'Pa', '.0f')}, "
        f"load factor {vs('load_factor_g', 1.0, 'g', '.2f')}, bank rate {vs('bank_rate_deg_s', 1.0, 'deg/s', '.2f')}",
        f"  heat load {t['heat_load_jpm2'] / 1e6:.1f} MJ/m^2; "
        f"specification {'met' if t['meets_spec'] else 'NOT met'}"
        + (f" (limits exceeded: {', '.join(t['limits_exceeded'])})" if t["limits_exceeded"] else ""),
    ]
    return "\n".join(out)
