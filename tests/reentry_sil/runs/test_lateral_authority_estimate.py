"""The guidance's sensed lateral authority (``EntryGuidance.lateral_authority``) against the plant's truth.

The guidance sees the lift's horizontal part only through the accelerometer (``lift_side_mps2``); the plant flies
the bank it was commanded, so ``|L sin(bank)| / L`` at each guidance step is ``|sin(bank)|`` of the plant's point
there. Filtered from the first closed-loop step on (where the sensed drag exceeds 0.5 m/s^2) by the first-order
recurrence ``a += (|sin bank| - a) dt / tau``, the truth gives the guidance's number at the end of the flight.
"""
from __future__ import annotations

import math

import pytest

from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop


def test_the_sensed_lateral_authority_is_the_filtered_sine_of_the_flown_bank(repo):
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml",
                                   overrides={"guidance_node": {"profile": "spline"}})
    r = fly_closed_loop(setup, pre_entry_bank_rad=math.radians(16.0))
    tau = setup.nodes.guidance.lateral_authority_filter_time_s
    a, last = math.nan, None
    for point, out in zip(r.points, r.guidance):
        if math.isfinite(out.hold_bank_rad) or not point.drag_mps2 > 0.5:
            continue
        truth = abs(math.sin(point.bank_rad))
        a = truth if last is None else a + (truth - a) * min(1.0, (point.time_s - last) / tau)
        last = point.time_s
    assert r.guidance_object.lateral_authority == pytest.approx(a, abs=1e-9)
    assert 0.05 < a < 1.0
