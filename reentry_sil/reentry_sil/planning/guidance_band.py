"""The guidance band: the ranges the selected guidance itself flies to, from one entry point.

The footprint (:mod:`.footprint`) is the physical band: fixed boundary profiles at the corridor's
limits. The guidance cannot use all of it: its own profile bounds keep margins from the limits, and
its correction needs authority left at the end. The guidance band is measured with the guidance in
the loop: the same guidance (profile, bounds, correction, lateral logic, controller) flown on the
ground's view of the run, each flight with its own pre-entry sweep, as a run would plan it:

1. **Far edge**: aimed at a point along the same great circle so far away that its correction
   drives every term to the long-range bounds.
2. **Near edge**: aimed at the physical band's near edge, which it cannot reach, so its correction
   drives the terms to the short-range bounds. An edge is a flight inside the corridor: if the near
   flight exceeds a corridor limit (a steep pull-out over the heat-flux limit), the aim moves out by
   a tenth of the physical band at a time, up to ``_NEAR_TRIES`` times, to the first flight within
   the limits.
3. **Accepted band, flown to the spec at its edges**: a target is accepted inside the band less
   ``guidance_band_margin_km`` at each end, and each accepted edge is then flown as a target: if
   that flight misses the spec (range, miss distance, terminal state, limits: an edge flight has
   neither the range authority nor, with the bank near wings-level, the lateral authority to
   remove a heading offset), the accepted edge moves inward by ``_EDGE_STEP`` of the band, up to
   ``_EDGE_TRIES`` times and never past the other edge; a try that meets the spec after one that missed is
   then halved toward the missed one ``_EDGE_BISECTIONS`` times, each half kept if flown to the spec (the edge
   to a hundredth of the band instead of 4 %). If no try meets the spec the accepted band
   is empty and every target from the entry point is refused. So `run` never accepts a target at
   an edge it has not flown to the spec. (Until the seventh session the fifth try was kept even when
   it missed: 67 of the 146 flown entries of the 300-entry equidistant sweep of seed 61 took that
   fifth try at the near edge.)

The range flown is the great-circle distance from the entry point to the terminal point.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

from reentry_common.earth import destination_point, initial_bearing_rad
from reentry_sil.reports.report import describe_limits_exceeded
from reentry_sil.runs.direct_loop import FlightSetup

from .pre_entry import fly_and_report, plan_pre_entry_bank, with_plan

__all__ = ["GuidanceBand", "aimed_at", "guidance_band"]

_FAR_KM = 20_000.0  # beyond any entry's reach: the correction keeps asking for range
_NEAR_TRIES = 6  # near-edge aims: the physical near edge, then out by a tenth of the physical band each
_EDGE_TRIES = 12  # accepted-edge checks: the band less its margin, then inward by _EDGE_STEP of the band each
_EDGE_STEP = 0.04
_EDGE_BISECTIONS = 2  # an edge found after a missed try is halved toward it twice: a hundredth of the band


@dataclass(frozen=True)
class GuidanceBand:
    min_range_km: float  # the near edge flown
    max_range_km: float  # the far edge flown
    margin_km: float
    near_stop_reason: str
    far_stop_reason: str
    accepted_min_km: float  # the nearest target flown to the spec (the band's near edge + margin, or inward)
    accepted_max_km: float  # the farthest target flown to the spec (both NaN: none was, the band is empty)

    @property
    def accepted_km(self) -> tuple[float, float]:
        """The targets accepted: the band less the margin at each end, each end flown to the spec."""
        return self.accepted_min_km, self.accepted_max_km

    @property
    def accepted_empty(self) -> bool:
        """No target of this entry point is accepted (no edge try met the spec, or the margins overlap)."""
        return not self.accepted_min_km < self.accepted_max_km

    def accepts(self, range_km: float) -> bool:
        """Whether a target ``range_km`` away is accepted (inside the accepted band, which is not empty)."""
        return not self.accepted_empty and self.accepted_min_km <= range_km <= self.accepted_max_km


def aimed_at(setup: FlightSetup, distance_km: float) -> FlightSetup:
    """The run with the guidance aimed at the point ``distance_km`` along the great circle to the target."""
    e, t = setup.scenario.eip, setup.scenario.target
    bearing = initial_bearing_rad(e.latitude_rad, e.longitude_rad, t.latitude_rad, t.longitude_rad)
    lat, lon = destination_point(e.latitude_rad, e.longitude_rad, bearing, distance_km * 1000.0)
    return replace(setup, scenario=replace(setup.scenario, target=replace(t, latitude_rad=lat, longitude_rad=lon)))


@dataclass(frozen=True)
class _Flown:
    range_km: float
    stop_reason: str
    over: list[str]  # the corridor limits exceeded
    meets_spec: bool  # as a target: the report's spec (errors, limits, the triggered Mach)


def _fly(setup: FlightSetup, distance_km: float, as_target: bool = True) -> _Flown:
    """The guidance aimed ``distance_km`` away, planned and flown on the ground; ``as_target`` False (the band's
    own edges, aimed where it cannot reach): planned without an aim offset."""
    aimed = aimed_at(setup.on_the_ground(), distance_km)
    plan = plan_pre_entry_bank(aimed, aim=as_target, robust=False)
    flight = plan.flight  # the plan's own flight of its bank and offset, when it flew one
    if flight is None:
        flight = fly_and_report(with_plan(aimed, plan), plan.bank_rad)
    terminal = flight.terminal
    over = describe_limits_exceeded(terminal["peaks"], setup.guidance_vehicle.limits)
    return _Flown(terminal["range_flown_km"], flight.stop_reason, over, flight.meets_spec)


def _accepted_edge(setup: FlightSetup, start_km: float, inward_km: float, limit_km: float) -> float:
    """The first of ``start_km``, ``start_km + inward_km``, ... (not past ``limit_km``) flown to the spec, then
    halved ``_EDGE_BISECTIONS`` times toward the try before it (which missed): the outermost of those flown to the
    spec; NaN if no try was."""
    for i in range(_EDGE_TRIES):
        km = start_km + i * inward_km
        if (km - limit_km) * inward_km > 0.0:
            break
        if _fly(setup, km).meets_spec:
            missed = km - inward_km  # the try before, if there was one
            for _ in range(_EDGE_BISECTIONS if i > 0 else 0):
                mid = 0.5 * (missed + km)
                if _fly(setup, mid).meets_spec:
                    km = mid
                else:
                    missed = mid
            return km
    return math.nan


def guidance_band(setup: FlightSetup, physical_min_km: float, physical_max_km: float | None = None) -> GuidanceBand:
    """The selected guidance's band from this entry point (module docstring); the near flight aims at the
    physical band's near edge (``physical_min_km``: nothing flies shorter, and a point farther short would be
    overflown early, reversing the correction), and farther out while it exceeds a corridor limit."""
    far = _fly(setup, _FAR_KM, as_target=False)
    step = 0.1 * ((physical_max_km if physical_max_km is not None else far.range_km) - physical_min_km)
    for i in range(_NEAR_TRIES):
        near = _fly(setup, physical_min_km + i * step, as_target=False)
        if not near.over:
            break
    near_stop = near.stop_reason + (f", over {' and '.join(near.over)}" if near.over else "")
    margin = setup.nodes.guidance.guidance_band_margin_km
    lo, hi = near.range_km + margin, far.range_km - margin
    if lo < hi:
        inward = _EDGE_STEP * (hi - lo)
        lo = _accepted_edge(setup, lo, inward, hi)
        hi = _accepted_edge(setup, hi, -inward, lo) if math.isfinite(lo) else math.nan
    return GuidanceBand(near.range_km, far.range_km, margin, near_stop, far.stop_reason, lo, hi)
