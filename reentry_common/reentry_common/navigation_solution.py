"""What navigation tells the flight software at a step: the navigation solution.

Built from the navigation topics only (ECEF position, body attitude, Earth-relative
velocity in the body frame, specific force in the body frame), never from plant
internals. The drag and lift accelerations are the components of the measured
specific force along and across the air-relative velocity (the atmosphere is at
rest in ECEF), as an entry guidance computes them from its accelerometers; the
lift's horizontal part (right of the velocity) is ``L sin(bank)``, the lateral
acceleration the bank gives.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

from .earth import WGS84, EarthModel, geodetic_latitude_altitude, ned_basis
from .frames import cross, rotate

__all__ = ["NavigationSolution", "navigation_solution_from_body"]


@dataclass(frozen=True)
class NavigationSolution:
    time_s: float
    position_ecef_m: tuple[float, float, float]
    velocity_ecef_mps: tuple[float, float, float]  # Earth-relative, ECEF axes
    latitude_rad: float
    longitude_rad: float
    altitude_m: float
    speed_mps: float  # Earth-relative
    flight_path_angle_rad: float
    heading_rad: float
    drag_mps2: float  # measured: -(specific force . v_hat)
    lift_mps2: float  # measured: |specific force - drag part|
    lift_side_mps2: float = math.nan  # measured: the lift's horizontal part, right of the velocity (L sin bank)

    @property
    def radius_m(self) -> float:
        return math.sqrt(sum(c * c for c in self.position_ecef_m))


def navigation_solution_from_body(
    time_s: float,
    position_ecef_m: Sequence[float],
    orientation_xyzw: Sequence[float],
    velocity_body_mps: Sequence[float],
    specific_force_body_mps2: Sequence[float],
    earth: EarthModel = WGS84,
) -> NavigationSolution:
    """Navigation solution from the contract's Odometry and Imu contents."""
    v = rotate(orientation_xyzw, velocity_body_mps)  # base_link -> earth
    f = rotate(orientation_xyzw, specific_force_body_mps2)
    x, y, z = (float(c) for c in position_ecef_m)
    lat, h = geodetic_latitude_altitude(earth, math.hypot(x, y), z)
    lon = math.atan2(y, x)
    north, east, down = ned_basis(lat, lon)
    dot = lambda a, b: a[0] * b[0] + a[1] * b[1] + a[2] * b[2]  # noqa: E731
    speed = math.sqrt(dot(v, v))
    v_hat = (v[0] / speed, v[1] / speed, v[2] / speed)
    gamma = math.asin(max(-1.0, min(1.0, -dot(v_hat, down))))
    heading = math.atan2(dot(v, east), dot(v, north)) % (2.0 * math.pi)
    drag = -dot(f, v_hat)
    across = (f[0] + drag * v_hat[0], f[1] + drag * v_hat[1], f[2] + drag * v_hat[2])
    lift = math.sqrt(dot(across, across))
    right = cross(down, v_hat)  # horizontal, right of the velocity
    norm = math.sqrt(dot(right, right))
    side = dot(across, right) / norm if norm > 0.0 else math.nan
    return NavigationSolution(
        time_s=time_s,
        position_ecef_m=(x, y, z),
        velocity_ecef_mps=v,
        latitude_rad=lat,
        longitude_rad=lon,
        altitude_m=h,
        speed_mps=speed,
        flight_path_angle_rad=gamma,
        heading_rad=heading,
        drag_mps2=drag,
        lift_mps2=lift,
        lift_side_mps2=side,
    )
