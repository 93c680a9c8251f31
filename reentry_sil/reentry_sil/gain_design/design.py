"""``reentry-sil design-gains``: maps, design points, LQT, the schedule file and its plots (docs/gain_design.md).

Steps (thesis 2.3): (1) fly the reference flight of the scenario (pre-entry planned as ``run`` plans
it) and take design points where the dynamic pressure first reaches each design value; (2) the
sensitivity maps (``sensitivity``) on the near-ceiling and upper scenarios; (3) at each design
point the linearised drag dynamics (``linear_model``) and the LQT output-feedback PD gains
(``output_feedback``, Moerder-Calise from the lower map's minimum); (4) the schedule
(``schedule``) written as ``control_node.yaml`` and the normalised variant; plots and
``design.json``.
"""
from __future__ import annotations

import json
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from reentry_common.earth import STANDARD_GRAVITY_MPS2

from .linear_model import design_point, linearise, make_models, plane_rates
from .output_feedback import lqr_cost, moerder_calise, output_feedback_cost, pid_tracking_problem
from .schedule import monotone_fit, normalised_reference_drag, thesis_form_schedule, write_control_file
from .sensitivity import LOWER_METRIC, UPPER_METRIC, axis, fly_map

__all__ = ["DesignOptions", "design_gains"]


@dataclass(frozen=True)
class DesignOptions:
    """The design's parameters (thesis values unless noted; docs/gain_design.md)."""

    design_dynamic_pressures_pa: tuple = (1500.0, 2000.0, 2500.0, 3000.0, 3500.0, 4000.0, 4500.0, 5000.0)  # L1192
    step_g: float = 0.1  # LQT step reference r [g] (L1206)
    epsilon: float = 1e-3  # decay of the constant state f [1/s] (eq. 46; value lost in the thesis)
    error_weight: float = 1.0  # Q on the drag error in g
    command_weight: float = 4.0 / math.pi**2  # R = 1/du_max^2, du_max = 90 deg = pi/2 (eq. 58)
    include_speed: bool = False  # keep dV in the LQT model (its slow real mode makes J infinite)
    lower_kp: tuple = (10.0, 500.0, 10.0)  # map grids (start, stop, step); thesis L1263-L1265
    lower_kd: tuple = (100.0, 5000.0, 100.0)
    upper_kp: tuple = (10.0, 120.0, 10.0)  # L1353-L1354
    upper_kd: tuple = (100.0, 2400.0, 100.0)
    map_gain_multiplier: float = 1.0  # gain_multiplier of the map flights (1: the grid's gains as flown, as the thesis)
    jobs: int = 2
    lower_scenario: str | None = None  # default: the design scenario
    upper_scenario: str | None = None
    maps: bool = True  # False: take the map minima from Tables 15 and 17
    overrides: dict = field(default_factory=dict)


def _reference_flight(scenario: Path, vehicle: Path | None, overrides: dict):
    from reentry_sil.planning.pre_entry import plan_pre_entry_bank, with_plan
    from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop

    setup = FlightSetup.from_files(scenario, vehicle, overrides)
    plan = plan_pre_entry_bank(setup)
    setup = with_plan(setup, plan)
    return setup, fly_closed_loop(setup, pre_entry_bank_rad=plan.bank_rad)


def _design_points(result, targets) -> list:
    pts = []
    tracked = [(p, g) for p, g in zip(result.points, result.guidance) if not math.isfinite(g.hold_bank_rad)]
    for q in targets:
        hit = next((p for p, _ in tracked if p.dynamic_pressure_pa >= q), None)
        if hit is not None:
            pts.append(design_point(hit))
    return pts


def _lqt(model, n_rps: float, opts: DesignOptions, k0) -> dict:
    sl = slice(0, 3) if opts.include_speed else slice(1, 3)
    pr = pid_tracking_problem(model.a[sl, sl], model.b[sl], model.c[sl], n_rps=n_rps, step_g=opts.step_g,
                              epsilon=opts.epsilon, error_weight=opts.error_weight,
                              command_weight=opts.command_weight)
    k0 = np.atleast_2d(k0)
    while not math.isfinite(output_feedback_cost(pr.a, pr.b, pr.c, pr.q, pr.r, pr.x0, k0)[0]) and k0.max() > 1e-6:
        k0 = 0.5 * k0
    res = moerder_calise(pr.a, pr.b, pr.c, pr.q, pr.r, pr.x0, k0)
    bound = lqr_cost(pr.a, pr.b, pr.q, pr.r, pr.x0)[0]
    return {"kp": float(res.k[0, 0]), "kd": float(res.k[0, 1]), "cost": res.cost, "lqr_bound": bound,
            "iterations": res.iterations, "converged": res.converged, "problem": pr}


def step_responses(models, model, kp: float, kd: float, n_rps: float, step_g: float, t_end: float = 300.0):
    """(t, linear dz, nonlinear dz) [g] of the PD loop to a step of the drag reference, from the design point.

    Nonlinear: the simplified equations (``plane_rates``) with ``u = u0 + du`` (clipped to [0, 1]),
    minus the same equations flown with ``u = u0``: the drift of the frozen point cancels."""
    p = model.point
    x_ref = np.array([p.speed_mps, p.flight_path_angle_rad, p.radius_m])
    z0 = model.drag_mps2 / STANDARD_GRAVITY_MPS2
    t = np.linspace(0.0, t_end, 301)

    def drag_g(x):
        return models.aero(x[0], x[2])[0] / STANDARD_GRAVITY_MPS2

    def closed(_t, s):
        x, xf, xr = s[:3], s[3], s[4:]
        e = (drag_g(x) - drag_g(xr)) - step_g
        du = kp * e + kd * n_rps * (e - xf)
        u = min(1.0, max(0.0, p.cos_bank + du))
        return np.concatenate([plane_rates(models, x, u), [n_rps * (e - xf)], plane_rates(models, xr, p.cos_bank)])

    sol = solve_ivp(closed, (0.0, t_end), np.concatenate([x_ref, [-step_g], x_ref]), t_eval=t, rtol=1e-8,
                    atol=[1e-6, 1e-9, 1e-3, 1e-9, 1e-6, 1e-9, 1e-3], max_step=1.0)
    nonlinear = np.array([drag_g(sol.y[:3, i]) - drag_g(sol.y[4:, i]) for i in range(sol.y.shape[1])])
    a, b, c = model.a, model.b, model.c
    aa = np.zeros((4, 4))
    aa[:3, :3] = a + np.outer(b, (kp + kd * n_rps) * c)
    aa[:3, 3] = -b * kd * n_rps
    aa[3, :3] = n_rps * c
    aa[3, 3] = -n_rps
    forcing = np.concatenate([-b * (kp + kd * n_rps) * step_g, [-n_rps * step_g]])
    lin = solve_ivp(lambda _t, s: aa @ s + forcing, (0.0, t_end), np.array([0, 0, 0, -step_g]), t_eval=t,
                    rtol=1e-9, atol=1e-12)
    del z0
    return sol.t, np.array([c @ lin.y[:3, i] for i in range(lin.y.shape[1])]), nonlinear


def design_gains(scenario: Path, vehicle: Path | None, out_dir: Path, opts: DesignOptions, progress=print) -> dict:
    """The whole design into ``out_dir``; returns what ``design.json`` holds."""
    t0 = time.perf_counter()
    out_dir.mkdir(parents=True, exist_ok=True)
    setup, ref = _reference_flight(scenario, vehicle, opts.overrides)
    cp = setup.nodes.control
    mult = cp.gain_multiplier
    timings = {}
    maps = {}
    if opts.maps:
        for name, scen, kp_ax, kd_ax, metric in (
            ("lower", opts.lower_scenario, opts.lower_kp, opts.lower_kd, LOWER_METRIC),
            ("upper", opts.upper_scenario, opts.upper_kp, opts.upper_kd, UPPER_METRIC),
        ):
            folder = out_dir / f"map_{name}"
            if folder.exists():
                import shutil

                shutil.rmtree(folder)
            progress(f"design-gains: {name} map on {scen or scenario}")
            maps[name] = fly_map(Path(scen) if scen else scenario, vehicle, opts.overrides, axis(*kp_ax),
                                 axis(*kd_ax), metric, folder, opts.jobs, gain_multiplier=opts.map_gain_multiplier)
            timings[f"map_{name}_s"] = maps[name].wall_time_s
        lower, upper = maps["lower"].minimum()[:2], maps["upper"].minimum()[:2]
    else:
        lower, upper = (120.0, 2400.0), (110.0, 1100.0)
    models = make_models(setup.plant_vehicle, setup.atmosphere)
    points = _design_points(ref, opts.design_dynamic_pressures_pa)
    # The LQT starts from the lower-map minimum as flown there (thesis: "these PID gains are the initial PID
    # gains"; Tables 15 and 17 with --no-maps are in the same units); only the LQT gains' shape over q
    # enters the schedule.
    map_mult = opts.map_gain_multiplier
    k0 = np.array([[map_mult * lower[0], map_mult * lower[1]]])
    rows = []
    for p in points:
        lm = linearise(models, p)
        res = _lqt(lm, cp.derivative_filter_n_rps, opts, k0)
        t, lin, nonlin = step_responses(models, lm, res["kp"], res["kd"], cp.derivative_filter_n_rps, opts.step_g)
        rows.append({"dynamic_pressure_pa": p.dynamic_pressure_pa, "time_s": p.time_s, "speed_mps": p.speed_mps,
                     "altitude_m": p.radius_m - models.earth_radius, "cos_bank": p.cos_bank,
                     "drag_mps2": lm.drag_mps2, "lqt_kp": res["kp"], "lqt_kd": res["kd"], "lqt_cost": res["cost"],
                     "lqr_bound": res["lqr_bound"], "iterations": res["iterations"], "converged": res["converged"],
                     "step_t": t.tolist(), "step_linear_g": lin.tolist(), "step_nonlinear_g": nonlin.tolist()})
    q, kp_pts, kd_pts = thesis_form_schedule(lower, upper, [r["dynamic_pressure_pa"] for r in rows],
                                             [r["lqt_kp"] for r in rows], [r["lqt_kd"] for r in rows])
    write_control_file(out_dir / "control_node_points.yaml", q, kp_pts, kd_pts)
    kp, kd = monotone_fit(q, kp_pts), monotone_fit(q, kd_pts)  # smooth, falling with q (as Table 18)
    write_control_file(out_dir / "control_node.yaml", q, kp, kd)
    n = len(rows)
    # D_n: the D^-2 law through the middle of control_node.yaml's gains at the design points' drags
    d_n = (normalised_reference_drag(lower[0], lower[1], [r["drag_mps2"] for r in rows], kp[1:n + 1], kd[1:n + 1])
           if rows else 20.0)
    write_control_file(out_dir / "control_node_normalised.yaml", [0.0, 5900.0], [lower[0]] * 2, [lower[1]] * 2,
                       mode="table_drag_normalised", reference_drag_mps2=d_n)
    out = {"scenario": str(scenario), "options": {k: v for k, v in asdict(opts).items() if k != "overrides"},
           "gain_multiplier": mult, "map_gain_multiplier": map_mult,
           "lower_minimum": list(lower), "upper_minimum": list(upper),
           "schedule": {"dynamic_pressure_pa": q, "kp": kp, "kd": kd},
           "schedule_points": {"dynamic_pressure_pa": q, "kp": kp_pts, "kd": kd_pts},
           "normalised_reference_drag_mps2": d_n,
           "design_points": rows, "timings": timings}
    from .response import optimise_pid, vertical_dynamics

    resp = optimise_pid(vertical_dynamics(models), 50e3, 60e3)  # thesis 2.2: 50 -> 60 km at 6500 m/s
    out["response_optimisation"] = {k: v for k, v in resp.items() if k != "response"}
    for name, m in maps.items():
        np.savez(out_dir / f"map_{name}.npz", kp=m.kp, kd=m.kd, metric=m.metric, in_spec=m.in_spec)
        out[f"map_{name}"] = {"metric": m.metric_name, "minimum": m.minimum(), "in_spec": int(m.in_spec.sum()),
                              "cases": int(m.metric.size)}
    from .plots import design_plots

    design_plots(out_dir, out, maps)
    out["timings"]["total_s"] = time.perf_counter() - t0
    (out_dir / "design.json").write_text(json.dumps(out, indent=1, default=float))
    return out
