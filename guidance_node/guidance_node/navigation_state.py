"""What the guidance sees of the vehicle each step: navigation data only, never plant internals."""
from __future__ import annotations

import math
from typing import NamedTuple

__all__ = ["NavigationState", "navigation_state_from_solution"]


class NavigationState(NamedTuple):
    """Navigated state at one step (SI units, radians).

    Position and Earth-relative velocity come from the navigation solution (an ECI position and
    velocity turned into geodetic and Earth-relative terms); ``drag_mps2`` is the sensed drag
    acceleration (the accelerometer component along the air-relative velocity), ``lift_mps2`` the sensed
    lift (the accelerometer component across it; NaN where a caller gives none), ``lift_side_mps2`` its
    horizontal part, positive right of the velocity (``L sin(bank)``; NaN where a caller gives none);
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
    lift_mps2: float = math.nan
    lift_side_mps2: float = math.nan


def navigation_state_from_solution(solution, atmosphere) -> NavigationState:
    """The guidance's inputs from the navigation solution (``reentry_common.navigation_solution``).

    The dynamic pressure is estimated from the navigated altitude and speed with the onboard
    US76 model, ``q = rho(h) V^2 / 2``.
    """
    rho, _ = atmosphere.density_and_speed_of_sound(solution.altitude_m)
    return NavigationState(
        time_s=solution.time_s,
        latitude_rad=solution.latitude_rad,
        longitude_rad=solution.longitude_rad,
        altitude_m=solution.altitude_m,
        speed_mps=solution.speed_mps,
        flight_path_angle_rad=solution.flight_path_angle_rad,
        heading_rad=solution.heading_rad,
        drag_mps2=solution.drag_mps2,
        dynamic_pressure_pa=0.5 * rho * solution.speed_mps * solution.speed_mps,
        lift_mps2=solution.lift_mps2,
        lift_side_mps2=solution.lift_side_mps2,
    )
