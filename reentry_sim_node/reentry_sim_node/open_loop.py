"""Open-loop flight: the plant flown with a constant bank, no guidance."""
from __future__ import annotations

from .dynamics import FlightPoint
from .entry_plant import EntryPlant

__all__ = ["fly_constant_bank"]


def fly_constant_bank(plant: EntryPlant, bank_rad: float) -> list[FlightPoint]:
    """Fly until a stop condition; return the flight point at t = 0 and after every step."""
    plant.bank_rad = bank_rad
    points = [plant.flight_point()]
    while not plant.stopped:
        points.append(plant.step(bank_rad))
    return points
