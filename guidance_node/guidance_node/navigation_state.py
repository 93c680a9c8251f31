"""What the guidance sees of the vehicle each step: navigation data only, never plant internals."""
from __future__ import annotations

from typing import NamedTuple

__all__ = ["NavigationState"]


class NavigationState(NamedTuple):
    """Navigated state at one step (SI units, radians).

    Position and Earth-relative velocity come from the navigation solution (an ECI position and
    velocity turned into geodetic and Earth-relative terms); ``drag_mps2`` is the sensed drag
    acceleration (the accelerometer component along the air-relative velocity);
    ``dynamic_pressure_pa`` is ``rho(h) V^2 / 2`` with the navigated altitude in the US76 model
    (or from air data).
    """

    time_s: float
    latitude_rad: float
    longitude_rad: float
    altitude_m: float
    speed_mps: float  # Earth-relative
    flight_path_angle_rad: float
    heading_rad: float  # clockwise from north
    drag_mps2: float
    dynamic_pressure_pa: float
