"""One case flown in the direct loop and turned into one row of the campaign table.

The worker's state is a :class:`CampaignContext` (the nominal run's parameters, with the pre-flight
plan in them) and a cache of the scenario, vehicles and guidance model per scenario, so a case
costs one flight. A case that raises is a row with its error; it never stops the campaign.
"""

from __future__ import annotations

import math
import time
import traceback
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from reentry_common.config import ConfigError
from reentry_common.earth import WGS84, initial_bearing_rad
from reentry_common.node_parameters import parameter_specs
from reentry_common.scenario import Scenario, scenario_from_mapping
from reentry_sil.reports.report import closed_loop_terminal
from reentry_sil.runs.direct_loop import FlightSetup, LoopState, fly_closed_loop, fly_pre_entry
from reentry_sil.runs.run_parameters import NODE_PARAMETER_CLASSES, node_parameter_set

from .cases import Case

__all__ = ["CampaignContext", "fly_case", "merge_overrides", "place_in_band", "along_and_cross_track_km",
           "TRAJECTORY_FIELDS"]

TRAJECTORY_FIELDS = ("time_s", "speed_mps", "altitude_m", "drag_mps2", "bank_deg")


@dataclass(frozen=True)
class CampaignContext:
    """What every case of a campaign shares (sent once to each worker)."""

    params: dict[str, dict[str, Any]]  # the nominal run's parameters, plan included
    plan_per_case: bool = False  # sweeps: each entry point is planned on the ground, as `run` does
    sample_cases: frozenset[int] = field(default_factory=frozenset)  # ids whose trajectory is kept
    stop_after: str = ""  # a WINDOW_STOPS key: the flight ends when that metric's window is over
    share_pre_entry: bool = False  # the cases differ only in closed-loop control parameters: pre-entry flown once


def merge_overrides(params: dict[str, dict[str, Any]], overrides: dict[str, dict[str, Any]]) -> dict:
    """``params`` with ``overrides`` applied; a float given for an integer parameter becomes an int."""
    out = {node: dict(values) for node, values in params.items()}
    for node, values in overrides.items():
        specs = parameter_specs(NODE_PARAMETER_CLASSES[node])
        for name, v in values.items():
            if name in specs and specs[name].kind is int and isinstance(v, float) and v.is_integer():
                v = int(v)
            out[node][name] = v
    return out


_SETUPS: dict[str, FlightSetup] = {}  # per worker process: the models of a scenario, built once


def _setup(params: dict, scenario: Scenario | None) -> FlightSetup:
    nodes = node_parameter_set(params)
    key = repr(scenario) if scenario is not None else nodes.plant.scenario_file
    key += "|" + nodes.plant.vehicle_file + "|" + nodes.guidance.vehicle_file
    base = _SETUPS.get(key)
    if base is None:
        base = FlightSetup.from_parameters(nodes, scenario)
        if len(_SETUPS) > 8:
            _SETUPS.clear()
        _SETUPS[key] = base
    return base.with_parameters(
        plant=nodes.plant, navigation=nodes.navigation, guidance=nodes.guidance, control=nodes.control
    )


_PRE_ENTRY: dict[str, LoopState] = {}  # per worker process: pre-entry flown once per setup (share_pre_entry)


def _pre_entry_start(setup: FlightSetup, params: dict, scenario: Scenario | None) -> LoopState:
    """A copy of the pre-entry flight of ``setup``, flown once per worker for all the parameters but the
    closed-loop control ones (``CLOSED_LOOP_PARAMETERS``: the held bank is the same whatever they are)."""
    from control_node.control_step import CLOSED_LOOP_PARAMETERS

    shared = {node: ({k: v for k, v in values.items() if k not in CLOSED_LOOP_PARAMETERS}
                     if node == "control_node" else values) for node, values in params.items()}
    key = repr(sorted(shared.items())) + "|" + repr(scenario)
    state = _PRE_ENTRY.get(key)
    if state is None:
        state = fly_pre_entry(setup)
        if len(_PRE_ENTRY) > 4:
            _PRE_ENTRY.clear()
        _PRE_ENTRY[key] = state
    return state.copy_for(setup)


def along_and_cross_track_km(scenario: Scenario, latitude_rad: float, longitude_rad: float) -> tuple[float, float]:
    """Terminal position error at the target: (down-range, cross-range) in km, along and right of the final
    course of the great circle from the entry point (local tangent plane at the target)."""
    t, e = scenario.target, scenario.eip
    course = initial_bearing_rad(t.latitude_rad, t.longitude_rad, e.latitude_rad, e.longitude_rad) + math.pi
    r = WGS84.equatorial_radius_m / 1000.0
    dlon = (longitude_rad - t.longitude_rad + math.pi) % (2.0 * math.pi) - math.pi
    north, east = r * (latitude_rad - t.latitude_rad), r * math.cos(t.latitude_rad) * dlon
    return (north * math.cos(course) + east * math.sin(course), -north * math.sin(course) + east * math.cos(course))


def place_in_band(setup: FlightSetup, mapping: dict, band_fraction: float) -> tuple[dict, Any]:
    """A sweep case's target moved along the great circle from its entry point to ``band_fraction`` (0: near,
    1: far) of the entry's accepted guidance band: (the scenario mapping with that target, the entry's bands).

    The entry point, and so its bands and the initial bearing to the target, stay as drawn; only the range
    changes, so a random sweep spreads its ranges across each entry's own band (issue 13). Raises
    TargetOutOfReach when the accepted band is empty."""
    from reentry_sil.planning.guidance_band import aimed_at
    from reentry_sil.planning.reach import TargetOutOfReach, reach

    r = reach(setup)
    lo, hi = r.band.accepted_km
    if r.band.accepted_empty:
        raise TargetOutOfReach(f"target out of reach: the guidance band {r.band.min_range_km:.1f} to "
                               f"{r.band.max_range_km:.1f} km accepts {r.accepted_text()}", r)
    t = aimed_at(setup, lo + band_fraction * (hi - lo)).scenario.target
    target = {**mapping["target"], "latitude_deg": math.degrees(t.latitude_rad),
              "longitude_deg": math.degrees(t.longitude_rad)}
    return {**mapping, "target": target}, r


def _plan(setup: FlightSetup, params: dict, bands=None) -> tuple[dict, dict]:
    """A sweep case planned on the ground as ``run`` plans it: entry checks, both bands (a refusal outside the
    accepted guidance band; ``bands`` if :func:`place_in_band` put the target inside them), the pre-entry sweep."""
    from reentry_sil.planning.pre_entry import plan_pre_entry_bank
    from reentry_sil.planning.reach import check_reach

    r = bands if bands is not None else check_reach(setup)
    return merge_overrides(params, {"guidance_node": plan_pre_entry_bank(setup).parameters()}), r.as_dict()


def _target_columns(setup: FlightSetup) -> dict[str, float]:
    """Where the flown target lies from the entry point (a band-placed target is not the drawn one)."""
    s = setup.scenario
    e, t = s.eip, s.target
    back = initial_bearing_rad(t.latitude_rad, t.longitude_rad, e.latitude_rad, e.longitude_rad)
    return {"range_km": s.range_to_target_m / 1000.0, "bearing_deg": math.degrees(back) % 360.0,
            "target_latitude_deg": math.degrees(t.latitude_rad), "target_longitude_deg": math.degrees(t.longitude_rad)}


def _row(case: Case, setup: FlightSetup, result, plan_info: dict) -> dict[str, Any]:
    nodes = setup.nodes
    t = closed_loop_terminal(setup, result)
    last = result.points[-1]
    down, cross = along_and_cross_track_km(setup.scenario, last.latitude_rad, last.longitude_rad)
    tracking = [
        (p.drag_mps2 - g.drag_reference_mps2)
        for p, g in zip(result.points, result.guidance)
        if not math.isfinite(g.hold_bank_rad)
    ]
    dt = nodes.control.gnc_step_s
    pre_entry_s = next(
        (result.points[i].time_s for i, g in enumerate(result.guidance) if not math.isfinite(g.hold_bank_rad)), math.nan
    )
    return {
        "status": "flown",
        "error": "",
        "stop_reason": result.stop_reason,
        "meets_spec": bool(t["meets_spec"]),
        "terminal_time_s": t["time_s"],
        "terminal_altitude_m": t["altitude_m"],
        "terminal_latitude_deg": t["latitude_deg"],
        "terminal_longitude_deg": t["longitude_deg"],
        "terminal_velocity_mps": t["velocity_mps"],
        "terminal_mach": t["mach"],
        "range_error_km": t["errors"]["range_km"],
        "miss_distance_km": t["errors"]["miss_distance_km"],
        "downrange_error_km": down,
        "crossrange_error_km": cross,
        "velocity_error_pct": t["errors"]["velocity_pct"],
        "altitude_error_pct": t["errors"]["altitude_pct"],
        "peak_heat_flux_wpm2": t["peaks"]["heat_flux_wpm2"],
        "peak_dynamic_pressure_pa": t["peaks"]["dynamic_pressure_pa"],
        "peak_load_factor_g": t["peaks"]["load_factor_g"],
        "peak_bank_rate_deg_s": t["peaks"]["bank_rate_deg_s"],
        "heat_load_jpm2": t["heat_load_jpm2"],
        "limits_exceeded": ",".join(t["limits_exceeded"]),
        "pre_entry_bank_deg": nodes.guidance.pre_entry_bank_deg,
        "range_aim_offset_km": nodes.guidance.range_aim_offset_km,
        "pre_entry_end_s": pre_entry_s,
        "reversals": int(result.guidance_object.lateral.reversals),
        "drag_error_integral_mps": float(sum(abs(e) for e in tracking) * dt),
        "drag_error_rms_mps2": float(math.sqrt(sum(e * e for e in tracking) / len(tracking))) if tracking else math.nan,
        **windowed_drag_errors(result, dt),
        **plan_info,
    }


LOWER_WINDOW_DYNAMIC_PRESSURE_PA = 3700.0  # thesis L1265-L1266: near-ceiling map, error up to q = 3700 Pa
UPPER_WINDOW_SPEED_MPS = (957.0, 5850.0)  # thesis L1350-L1352: upper-trajectory map, V from 5850 to 957 m/s


def _low_q_window_over(p, g) -> bool:
    return not math.isfinite(g.hold_bank_rad) and p.dynamic_pressure_pa >= LOWER_WINDOW_DYNAMIC_PRESSURE_PA


def _speed_window_over(p, g) -> bool:
    return not math.isfinite(g.hold_bank_rad) and p.speed_mps < UPPER_WINDOW_SPEED_MPS[0]


# Early stops for the gain-design maps: the windowed integral below is the same with the stop as without
# (the stop comes at the first point outside the window, which the integral no longer counts); the
# flight's terminal columns are then those of the stopped flight (stop_reason window_end, not in spec).
WINDOW_STOPS = {"low_q_window": _low_q_window_over, "speed_window": _speed_window_over}


def windowed_drag_errors(result, dt: float) -> dict[str, float]:
    """Integrated |D - D_ref| [m/s] over the thesis' sensitivity windows (thesis 2.3, Figs. 38 and 42):
    ``drag_error_integral_low_q_mps`` from the start of tracking until q first reaches 3700 Pa, and
    ``drag_error_integral_speed_window_mps`` while 957 <= V <= 5850 m/s (tracking steps only)."""
    low = window = 0.0
    below = True
    v_lo, v_hi = UPPER_WINDOW_SPEED_MPS
    for p, g in zip(result.points, result.guidance):
        if math.isfinite(g.hold_bank_rad):
            continue
        err = abs(p.drag_mps2 - g.drag_reference_mps2) * dt
        below = below and p.dynamic_pressure_pa < LOWER_WINDOW_DYNAMIC_PRESSURE_PA
        low += err if below else 0.0
        window += err if v_lo <= p.speed_mps <= v_hi else 0.0
    return {"drag_error_integral_low_q_mps": low, "drag_error_integral_speed_window_mps": window}


def _trajectory(result) -> dict[str, list[float]]:
    pts = result.points[::5] + ([result.points[-1]] if (len(result.points) - 1) % 5 else [])
    return {
        "time_s": [p.time_s for p in pts],
        "speed_mps": [p.speed_mps for p in pts],
        "altitude_m": [p.altitude_m for p in pts],
        "drag_mps2": [p.drag_mps2 for p in pts],
        "bank_deg": [math.degrees(p.bank_rad) for p in pts],
    }


def fly_case(context: CampaignContext, case: Case) -> tuple[dict[str, Any], dict | None]:
    """(the case's table row, its sampled trajectory or None); never raises for a case's own failure."""
    t0 = time.perf_counter()
    row: dict[str, Any] = {"case_id": case.case_id, "seed": case.seed, **_flat(case.values)}
    trajectory = None
    try:
        params = merge_overrides(context.params, case.overrides)
        scenario = scenario_from_mapping(case.scenario, f"case {case.case_id}") if case.scenario else None
        setup = _setup(params, scenario)
        plan_info: dict = {}
        if context.plan_per_case:
            try:
                bands = None
                if "band_fraction" in case.values:
                    mapping, bands = place_in_band(setup, case.scenario, case.values["band_fraction"])
                    scenario = scenario_from_mapping(mapping, f"case {case.case_id}")
                    setup = _setup(params, scenario)
                params, plan_info = _plan(setup, params, bands)
            except ConfigError as exc:
                bands = exc.reach.as_dict() if hasattr(exc, "reach") else {}
                row.update(status="refused", error=str(exc), meets_spec=False, **bands)
                return row, None
            setup = _setup(params, scenario)
            if "band_fraction" in case.values:
                row.update(drawn_range_km=row.get("range_km"), **_target_columns(setup))
        start = _pre_entry_start(setup, params, scenario) if context.share_pre_entry else None
        result = fly_closed_loop(setup, stop_when=WINDOW_STOPS.get(context.stop_after), start=start)
        row.update(_row(case, setup, result, plan_info))
        if case.case_id in context.sample_cases:
            trajectory = _trajectory(result)
    except Exception as exc:  # noqa: BLE001 - a crashing case is recorded and the campaign goes on
        last = traceback.extract_tb(exc.__traceback__)[-1]
        row.update(
            status="failed",
            meets_spec=False,
            error=f"{type(exc).__name__}: {exc} ({last.filename.rsplit('/', 1)[-1]}:{last.lineno})",
        )
    row["_wall_time_s"] = time.perf_counter() - t0
    return row, trajectory


def _flat(values: dict[str, Any]) -> dict[str, Any]:
    out = {}
    for k, v in values.items():
        if isinstance(v, (list, tuple, np.ndarray)):
            out.update({f"{k}_{i}": float(x) for i, x in enumerate(v)})
        else:
            out[k] = v
    return out
