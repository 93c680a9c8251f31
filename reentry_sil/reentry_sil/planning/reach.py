"""Whether a target is accepted from an entry point: the one check of ``run``, ``footprint`` and sweeps.

In order: the entry state can fly a re-entry (:mod:`.entry_checks`); the physical footprint
(:mod:`.footprint`, open-loop boundary profiles) is a band; the target lies inside the guidance band
(:mod:`.guidance_band`, the selected guidance flown to its far and near edges) less its margin. A refusal
is one line with both bands.
"""
from __future__ import annotations

from dataclasses import dataclass

from reentry_common.config import ConfigError
from reentry_sil.runs.direct_loop import FlightSetup

from .entry_checks import check_entry_state
from .footprint import Footprint, compute_footprint, reachable_band_problem
from .guidance_band import GuidanceBand, guidance_band

__all__ = ["Reach", "TargetOutOfReach", "reach", "check_reach"]


@dataclass(frozen=True)
class Reach:
    footprint: Footprint  # the physical band
    band: GuidanceBand  # what the guidance flies to

    def as_dict(self) -> dict:
        lo, hi = self.band.accepted_km
        empty = self.band.accepted_empty
        return {"min_range_km": self.footprint.min_range_km, "max_range_km": self.footprint.max_range_km,
                "guidance_min_range_km": self.band.min_range_km, "guidance_max_range_km": self.band.max_range_km,
                "accepted_min_range_km": None if empty else lo, "accepted_max_range_km": None if empty else hi,
                "guidance_band_width_ratio": (self.band.max_range_km - self.band.min_range_km)
                / (self.footprint.max_range_km - self.footprint.min_range_km),
                "accepted_band_width_ratio": 0.0 if empty else (hi - lo)
                / (self.footprint.max_range_km - self.footprint.min_range_km)}

    def accepted_text(self) -> str:
        """The accepted band in words: "4848.0 to 9343.0 km", or why it is empty."""
        b = self.band
        if b.max_range_km - b.min_range_km <= 2.0 * b.margin_km:
            return f"no range (the band is narrower than its {b.margin_km:g} km margin at each end)"
        if b.accepted_empty:
            return "no range (no target near the band's edges was flown to the spec)"
        lo, hi = self.band.accepted_km
        return f"{lo:.1f} to {hi:.1f} km"


class TargetOutOfReach(ConfigError):
    """The target lies outside the accepted guidance band; ``reach`` holds both bands."""

    def __init__(self, message: str, bands: Reach):
        super().__init__(message)
        self.reach = bands


def reach(setup: FlightSetup) -> Reach:
    """Both bands of the run's entry point (raises ConfigError if the entry cannot fly or makes no band)."""
    check_entry_state(setup.scenario, setup.nodes.guidance.pre_entry_end_dynamic_pressure_pa)
    fp = compute_footprint(setup)
    problem = reachable_band_problem(fp, setup.guidance_vehicle.limits)
    if problem:
        raise ConfigError(f"no reachable band from this entry point: {problem}")
    return Reach(fp, guidance_band(setup, fp.min_range_km, fp.max_range_km))


def check_reach(setup: FlightSetup) -> Reach:
    """:func:`reach`, refusing a target outside the accepted guidance band in one line naming both bands."""
    r = reach(setup)
    desired = setup.scenario.range_to_target_m / 1000.0
    if not r.band.accepts(desired):
        raise TargetOutOfReach(
            f"target out of reach: the desired range is {desired:.1f} km but the guidance reaches "
            f"{r.accepted_text()} from this entry point (guidance band {r.band.min_range_km:.1f} to "
            f"{r.band.max_range_km:.1f} km, less {r.band.margin_km:g} km and the edges not flown to the spec; "
            f"physical footprint "
            f"{r.footprint.min_range_km:.1f} to {r.footprint.max_range_km:.1f} km)", r)
    return r
