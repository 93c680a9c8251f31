"""Pre-flight planning: the pre-entry bank sweep (thesis 3.1 and 3.5, L1485-L1488, L1824-L1829).

For each bank of the grid (default 11 values from 10 to 70 deg) a fast simulation flies the
pre-entry phase with that bank held (the real guidance and controller in the loop, so the
lateral sign logic is the flight one) up to the end of pre-entry (q = 478.8 Pa). There the
guidance predicts the range of its initial reference profile from the current state; the bank
kept is the one with the least ``|R_togo - R_pred|``, the range error the in-flight correction
would have to remove. Banks within ``pre_entry_sweep_tie_km`` of that least error are ties: the
smallest bank of the ties, whose lift is the most vertical and so whose pull-out is the gentlest
(the least peak heat flux), is flown whole on the ground and kept if that flight meets the spec;
else the least-error bank is kept. A steep entry scores every bank within a few km, an error the
correction removes in its first steps, and the least-error bank, often the steepest (70 deg), took
such entries over the heat-flux limit. The flight check is needed because the score does not
always predict the flight: the spline profile's translation scores many banks near zero, and some
of them end hundreds of km off. Each candidate costs the ~300 steps of pre-entry, the tie check
one whole flight.

A bank too small for the entry lets the vehicle climb back in pre-entry (a skip, "returns in
ceiling", thesis L2288-L2303): such candidates are refused, whatever their range error,
because guidance takes over from an uncontrollable, lofting state.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop, fly_pre_entry

__all__ = ["SweepCandidate", "PreEntryPlan", "plan_pre_entry_bank"]


@dataclass(frozen=True)
class SweepCandidate:
    bank_rad: float
    range_error_m: float  # the profile's score: R_togo - R_pred at the end of pre-entry (nan: never ended)
    handover_speed_mps: float
    handover_time_s: float
    climbed: bool  # the flight-path angle turned positive during pre-entry (a skip)


@dataclass(frozen=True)
class PreEntryPlan:
    bank_rad: float
    candidates: tuple[SweepCandidate, ...]

    @property
    def chosen(self) -> SweepCandidate:
        return next(c for c in self.candidates if c.bank_rad == self.bank_rad)


def plan_pre_entry_bank(setup: FlightSetup) -> PreEntryPlan:
    """Sweep the pre-entry bank; keep the least predicted range error at the end of pre-entry (ties: the least bank).

    Flown on the ground's view of the run (:meth:`FlightSetup.on_the_ground`)."""
    setup = setup.on_the_ground()
    candidates = []
    for bank in setup.nodes.guidance.pre_entry_sweep_rad():
        state = fly_pre_entry(setup, bank)
        climbed = any(p.flight_path_angle_rad > 0.0 for p in state.points)
        if state.handover is None:
            candidates.append(SweepCandidate(bank, math.nan, math.nan, math.nan, climbed))
            continue
        end = state.points[-1]
        score = state.handover.range_error_m
        if state.guidance.law.planned_by_whole_flight and not climbed:
            state.guidance.range_correction = False
            score = _whole_flight_range_error_m(setup, fly_closed_loop(setup, start=state))
        candidates.append(SweepCandidate(bank, score, end.speed_mps, end.time_s, climbed))
    valid = [c for c in candidates if math.isfinite(c.range_error_m) and not c.climbed]
    if not valid:
        raise RuntimeError("no pre-entry bank of the sweep reaches the end of pre-entry without climbing")
    best = min(valid, key=lambda c: abs(c.range_error_m))
    tie_m = setup.nodes.guidance.pre_entry_sweep_tie_km * 1000.0
    gentlest = min((c for c in valid if abs(c.range_error_m) <= abs(best.range_error_m) + tie_m),
                   key=lambda c: c.bank_rad)
    if gentlest is not best and _flown_to_spec(setup, gentlest.bank_rad):
        best = gentlest
    return PreEntryPlan(best.bank_rad, tuple(candidates))


def _whole_flight_range_error_m(setup: FlightSetup, result) -> float:
    """Desired less flown range of a whole flight (the sign of R_togo - R_pred: positive, short)."""
    from reentry_sil.reports.report import closed_loop_terminal

    return -1000.0 * closed_loop_terminal(setup, result)["errors"]["range_km"]


def _flown_to_spec(setup: FlightSetup, bank_rad: float) -> bool:
    """Whether the whole flight with this pre-entry bank meets the spec (errors, limits, the triggered Mach)."""
    from reentry_sil.reports.report import closed_loop_terminal

    return bool(closed_loop_terminal(setup, fly_closed_loop(setup, pre_entry_bank_rad=bank_rad))["meets_spec"])
