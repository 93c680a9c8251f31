"""Footprint: the minimum- and maximum-range flights from an entry point (thesis 4.2).

Two reference drag profiles bound what guidance can reach, both flown closed loop with the
flight controller (PID, rate limiter) and the flight lateral logic, with no range correction:

* **steep** (minimum range, thesis Fig. 64-65): the upper limit of the corridor less a margin,
  ``min(heat flux, dynamic pressure, load factor) - upper_margin``, entered with the thesis'
  70 deg pre-entry bank. A steep entry can overshoot the profile in its pull-out and exceed a
  limit; then the margin widens by 2 m/s^2 at a time (at most 5 times) to the first flight inside
  the corridor, so the near edge is a flight the vehicle can make within its limits. Where every margin
  at 70 deg is over a limit (an entry that steepens to -2 deg in pre-entry, high-latitude north- and
  southward flights), the pre-entry bank comes down by 10 deg at a time (to the shallow flight's least
  bank) and the margins are flown again: the first flight inside the corridor is the near edge, usually
  hundreds of km shorter (its gentler pull-out lets it follow a higher profile). None: the first bank's
  flight at the widest margin, over the limit, as before.
  Where the limit rises steeply as speed falls (the heat-flux branch), the
  profile's rise is limited to ``max_drag_rise`` per m/s of speed, which joins the
  heat-flux branch to the load-factor plateau from below: the thesis' "plateau" smoothing of the
  curvature jump (L2333-L2344). It ends on the transition line of the largest admissible slope
  ``c_max`` to the terminal point (thesis L2322-L2325).
* **shallow** (maximum range, thesis Fig. 61-63): the rotating-Earth ceiling plus a margin
  (thesis: "lower limitation", ceiling + 0.02 g), ending on the flattest transition to the
  terminal point. The pre-entry bank is the first of 18, 20, ... 70 deg with which the vehicle
  does not climb back during pre-entry (thesis L2288-L2303).

The ranges are great-circle ranges from the entry point to the terminal point (the Mach
trigger). Both flights also report their peaks against the corridor limits: they size the loads
(thesis L2369-L2371).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from control_node.drag_controller import DragController
from guidance_node.drag_model import specific_energy_jpkg
from guidance_node.entry_guidance import GuidanceModel
from guidance_node.guidance_step import navigation_state
from guidance_node.lateral import LateralGuidance, heading_error_rad
from guidance_node.profile_bounds import steepest_transition_slope
from guidance_node.reference_profile import TerminalPoint, terminal_point
from navigation_node.navigation_errors import NavigationErrors
from reentry_common.earth import great_circle_range_m
from reentry_common.vehicle import CorridorLimits
from reentry_sil.reports.report import corridor_peaks, describe_limits_exceeded
from reentry_sil.runs.direct_loop import FlightSetup, navigate
from reentry_sim_node.dynamics import FlightPoint
from reentry_sim_node.plant_builder import build_plant

__all__ = ["FootprintSettings", "BoundaryFlight", "Footprint", "steep_profile", "shallow_profile", "fly_profile",
           "compute_footprint", "reachable_band_problem", "footprint_settings_for"]


@dataclass(frozen=True)
class FootprintSettings:
    """Settings of the two boundary profiles (defaults: docs/guidance_control.md, Footprint)."""

    upper_margin_mps2: float = 2.0  # steep: below the upper limit (thesis: 0.1 g)
    ceiling_margin_mps2: float = 0.2  # shallow: above the ceiling (thesis: 0.02 g)
    max_drag_rise_per_mps: float = 0.03  # steep: largest rise of the reference per m/s of speed lost
    steep_pre_entry_bank_deg: float = 70.0  # thesis L2326
    shallow_bank_min_deg: float = 18.0  # thesis L2288
    shallow_bank_max_deg: float = 70.0
    shallow_bank_step_deg: float = 2.0


_STEEP_TRIES = 6  # steep boundary flights: the profile's margin, then this many wider ones at most
_STEEP_MARGIN_STEP_MPS2 = 2.0  # the widening of the steep profile's margin per try
_STEEP_BANK_STEP_DEG = 10.0  # the steep pre-entry bank's step down when every margin leaves its flight over a limit


def footprint_settings_for(guidance_params) -> FootprintSettings:
    """The boundary profiles of the guidance's profile: the Shuttle-style defaults, or, for the spline
    profile, its limitations (thesis 4.1-4.2): 0.1 g below the upper limit, 0.02 g (far_from_ceiling:
    0.1 g) above the ceiling, and the steep pre-entry bank 60 deg in the far_from_heat_flux mode (L2326-L2329)."""
    if getattr(guidance_params, "profile", "shuttle") != "spline":
        return FootprintSettings()
    g0 = 9.80665
    p = guidance_params
    low_g = p.spline_lower_margin_far_from_ceiling_g if p.spline_mode == "far_from_ceiling" else p.spline_lower_margin_g
    bank = 60.0 if p.spline_mode == "far_from_heat_flux" else 70.0
    return FootprintSettings(upper_margin_mps2=p.spline_upper_margin_g * g0, ceiling_margin_mps2=low_g * g0,
                             steep_pre_entry_bank_deg=bank)


@dataclass
class BoundaryFlight:
    name: str
    pre_entry_bank_deg: float
    range_km: float
    stop_reason: str
    terminal: FlightPoint
    peaks: dict
    points: list


@dataclass
class Footprint:
    min_range_km: float
    max_range_km: float
    steep: BoundaryFlight
    shallow: BoundaryFlight
    least_loaded: BoundaryFlight | None = None  # the shallow profile with wings level in pre-entry, if flown

    @property
    def gentlest(self) -> BoundaryFlight:
        """The least loaded flight flown from this entry point."""
        return self.least_loaded if self.least_loaded is not None else self.shallow


def steep_profile(model: GuidanceModel, term: TerminalPoint, settings: FootprintSettings, transition_speed_mps: float):
    """D_ref(V, E) of the minimum-range flight (module docstring)."""
    c = model.corridor
    vs = c.velocity_mps
    upper = c.upper_drag_mps2 - settings.upper_margin_mps2
    smoothed = upper.copy()
    for i in range(len(vs) - 2, -1, -1):  # from high to low speed: limit the rise
        smoothed[i] = min(upper[i], smoothed[i + 1] + settings.max_drag_rise_per_mps * (vs[i + 1] - vs[i]))
    slope = steepest_transition_slope(model.corridor, term, transition_speed_mps, settings.upper_margin_mps2)

    def reference(speed: float, energy: float) -> float:
        return min(float(np.interp(speed, vs, smoothed)), term.drag_mps2 + slope * (energy - term.energy_jpkg))

    return reference


def shallow_profile(model: GuidanceModel, term: TerminalPoint, settings: FootprintSettings, transition_speed_mps: float,
                    entry_ramp: tuple[float, float, float] | None = None):
    """D_ref(V, E) of the maximum-range flight (module docstring).

    Above the transition speed V3 the lower limitation; below it the energy line from the lower
    limitation at V3 to the terminal point (the thesis' straight join to the final drag, L2236-L2246).
    ``entry_ramp = (V_PE, D_PE, V')`` replaces the lower limitation on [V', V_PE] by the straight
    line from (V_PE, D_PE) to (V', lower(V')) that keeps the vehicle from climbing back after
    pre-entry (thesis L2256-L2282).
    """
    c = model.corridor
    vs = c.velocity_mps
    lower = c.ceiling_drag_mps2 + settings.ceiling_margin_mps2
    v3 = transition_speed_mps
    d3 = max(float(np.interp(v3, vs, lower)), term.drag_mps2)
    e3 = specific_energy_jpkg(v3, model.drag_model.altitude_for_drag(v3, d3))
    slope = (d3 - term.drag_mps2) / (e3 - term.energy_jpkg)

    ramp = None
    if entry_ramp is not None:
        v_pe, d_pe, v_join = entry_ramp
        ramp = (v_pe, d_pe, v_join, float(np.interp(v_join, vs, lower)))

    def reference(speed: float, energy: float) -> float:
        if ramp is not None and speed > ramp[2]:
            v_pe, d_pe, v_join, d_join = ramp
            return d_join + (d_pe - d_join) * min(1.0, (speed - v_join) / (v_pe - v_join))
        if speed > v3:
            return float(np.interp(speed, vs, lower))
        return term.drag_mps2 + slope * (energy - term.energy_jpkg)

    return reference


def _climb_back(points: list[FlightPoint], q_end: float, reference) -> tuple[float, float, float] | None:
    """(V_PE, D_PE, V') of the thesis' reshaping if the vehicle climbed back after pre-entry, else None.

    V_PE and D_PE: speed and drag at the end of pre-entry; V_out: speed where, after its highest
    point past pre-entry, the vehicle's drag is back on the reference; V' = V_out - (V_PE - V_out)/10.
    """
    i_pe = next((i for i, p in enumerate(points) if p.dynamic_pressure_pa >= q_end), None)
    if i_pe is None:
        return None
    pe = points[i_pe]
    after = points[i_pe:]
    i_top = max(range(len(after)), key=lambda i: after[i].altitude_m)
    if after[i_top].altitude_m <= pe.altitude_m:
        return None
    v_out = next((p.speed_mps for p in after[i_top:]
                  if p.drag_mps2 >= reference(p.speed_mps, specific_energy_jpkg(p.speed_mps, p.altitude_m))),
                 after[-1].speed_mps)
    return pe.speed_mps, pe.drag_mps2, v_out - (pe.speed_mps - v_out) / 10.0


def fly_profile(setup: FlightSetup, reference, pre_entry_bank_rad: float,
                stop_after_pre_entry: bool = False) -> tuple[list[FlightPoint], str]:
    """Fly a fixed drag profile: pre-entry bank hold, then the PID; lateral sign as in flight."""
    nodes = setup.nodes
    plant = build_plant(nodes.plant, setup.scenario, setup.plant_vehicle)
    errors = NavigationErrors(nodes.navigation)
    lateral = LateralGuidance(nodes.guidance)
    target = setup.scenario.target
    dt = nodes.control.gnc_step_s
    points = [plant.flight_point()]
    controller = None
    pre_entry = True
    while not plant.stopped:
        nav = navigation_state(plant.stamp_ns / 1e9, *navigate(plant, errors), setup.atmosphere)
        sign, _ = lateral.update(nav.speed_mps, heading_error_rad(nav.latitude_rad, nav.longitude_rad, nav.heading_rad,
                                                                 target.latitude_rad, target.longitude_rad))
        if controller is None:
            controller = DragController(nodes.control, math.copysign(pre_entry_bank_rad, sign))
        if pre_entry and nav.dynamic_pressure_pa >= nodes.guidance.pre_entry_end_dynamic_pressure_pa:
            pre_entry = False
            if stop_after_pre_entry:
                break
        if pre_entry:
            cmd = controller.hold(pre_entry_bank_rad, sign, dt)
        else:
            ref = reference(nav.speed_mps, specific_energy_jpkg(nav.speed_mps, nav.altitude_m))
            cmd = controller.update(ref, nav.drag_mps2, nav.dynamic_pressure_pa, sign, dt)
        points.append(plant.step(cmd.bank_rad))
    return points, plant.stop_reason


def _flight(name, scenario, points, stop, bank_rad) -> BoundaryFlight:
    e = scenario.eip
    last = points[-1]
    rng = great_circle_range_m(e.latitude_rad, e.longitude_rad, last.latitude_rad, last.longitude_rad)
    return BoundaryFlight(name, math.degrees(bank_rad), rng / 1000.0, stop, last, corridor_peaks(points), points)


def _steep_banks_deg(settings: FootprintSettings) -> list[float]:
    """The steep flight's pre-entry banks: the thesis' first, then down by ``_STEEP_BANK_STEP_DEG`` to the shallow
    flight's least bank."""
    banks = [settings.steep_pre_entry_bank_deg]
    while banks[-1] - _STEEP_BANK_STEP_DEG >= settings.shallow_bank_min_deg - 1e-9:
        banks.append(banks[-1] - _STEEP_BANK_STEP_DEG)
    return banks


def _boundary_terminal(setup: FlightSetup) -> TerminalPoint:
    """The terminal point as the guidance sees it (its thesis check may move the altitude)."""
    model, t = setup.model, setup.scenario.target
    return terminal_point(model.drag_model, model.corridor, t.mach, t.altitude_m,
                          float(np.max(model.corridor.pressure_load_drag_mps2)))


def _steep_flight(setup: FlightSetup, settings: FootprintSettings, term: TerminalPoint,
                  bank_deg: float) -> tuple[BoundaryFlight, bool]:
    """The steep flight at a pre-entry bank of ``bank_deg``: the least margin below the upper limit whose flight stays
    inside the corridor, and True; none does: the widest margin's, and False."""
    bank = math.radians(bank_deg)
    v3 = setup.nodes.guidance.constant_drag_end_speed_mps
    for i in range(_STEEP_TRIES):
        margin = replace(settings, upper_margin_mps2=settings.upper_margin_mps2 + i * _STEEP_MARGIN_STEP_MPS2)
        pts, stop = fly_profile(setup, steep_profile(setup.model, term, margin, v3), bank)
        flight = _flight("steep", setup.scenario, pts, stop, bank)
        if not describe_limits_exceeded(flight.peaks, setup.guidance_vehicle.limits):
            return flight, True
    return flight, False


def compute_footprint(setup: FlightSetup, settings: FootprintSettings | None = None) -> Footprint:
    """Fly the steep and shallow boundary profiles (on the ground's view of the run); return the range band.

    ``settings`` default: those of the guidance's profile (:func:`footprint_settings_for`)."""
    setup = setup.on_the_ground()
    if settings is None:
        settings = footprint_settings_for(setup.nodes.guidance)
    model, scenario = setup.model, setup.scenario
    gp = setup.nodes.guidance
    term = _boundary_terminal(setup)

    v3 = gp.constant_drag_end_speed_mps
    limits = setup.guidance_vehicle.limits
    banks = _steep_banks_deg(settings)
    steep, inside = _steep_flight(setup, settings, term, banks[0])
    if not inside:  # every margin over a limit: the first smaller bank inside the corridor (none: the thesis' bank)
        for bank_deg in banks[1:]:
            flight, inside = _steep_flight(setup, settings, term, bank_deg)
            if inside:
                steep = flight
                break

    shallow_ref = shallow_profile(model, term, settings, v3)
    n = int(round((settings.shallow_bank_max_deg - settings.shallow_bank_min_deg) / settings.shallow_bank_step_deg))
    banks = [math.radians(settings.shallow_bank_min_deg + i * settings.shallow_bank_step_deg) for i in range(n + 1)]
    shallow_bank = banks[0]  # the thesis keeps the first bank also when every one climbs
    for bank in banks:
        pre, _ = fly_profile(setup, shallow_ref, bank, stop_after_pre_entry=True)
        if not any(p.flight_path_angle_rad > 0.0 for p in pre):
            shallow_bank = bank
            break
    pts, stop = fly_profile(setup, shallow_ref, shallow_bank)
    ramp = _climb_back(pts, gp.pre_entry_end_dynamic_pressure_pa, shallow_ref)
    if ramp is not None:
        shallow_ref = shallow_profile(model, term, settings, v3, entry_ramp=ramp)
        pts, stop = fly_profile(setup, shallow_ref, shallow_bank)
    shallow = _flight("shallow", scenario, pts, stop, shallow_bank)
    least_loaded = None
    if describe_limits_exceeded(shallow.peaks, limits):  # the gentlest pull-out: all the lift vertical in pre-entry
        pts, stop = fly_profile(setup, shallow_ref, 0.0)
        least_loaded = _flight("least-loaded", scenario, pts, stop, 0.0)
    return Footprint(steep.range_km, shallow.range_km, steep, shallow, least_loaded)


def reachable_band_problem(fp: Footprint, limits: CorridorLimits | None = None) -> str | None:
    """Why the two boundary flights make no band, or None: a band is never reported with its minimum above its
    maximum. No band: a flight that did not reach the triggered Mach, a steep range beyond the shallow one,
    or (with ``limits``) a shallow flight over a corridor limit even with the wings level in pre-entry: it is
    the least loaded flight of the entry point (all the lift vertical in the pull-out, then the highest
    drag-altitude at every speed, so the least heat flux, dynamic pressure and load factor), so if it
    exceeds a limit, every flight from this entry point does."""
    for flight in (fp.steep, fp.shallow):
        if flight.stop_reason != "mach_trigger":
            return (f"the {flight.name} boundary flight stopped at t = {flight.terminal.time_s:.0f} s "
                    f"({flight.stop_reason}) after {flight.range_km:.1f} km, before the triggered Mach")
    if fp.min_range_km > fp.max_range_km:
        return (f"the steep flight reaches {fp.min_range_km:.1f} km, farther than the shallow flight's "
                f"{fp.max_range_km:.1f} km")
    over = describe_limits_exceeded(fp.gentlest.peaks, limits) if limits is not None else []
    if over:
        return ("no flight from this entry point stays inside the corridor: even the shallow boundary flight, "
                f"the least loaded (with the wings level in pre-entry), exceeds {' and '.join(over)}; "
                "enter shallower or slower")
    return None
