"""What the flight software knows of the vehicle at a step: the navigation state.

Built from the navigation topics only (ECEF position, body attitude, Earth-relative
velocity in the body frame, specific force in the body frame), never from plant
internals. The drag and lift accelerations are the components of the measured
specific force along and across the air-relative velocity (the atmosphere is at
rest in ECEF), as an entry guidance computes them from its accelerometers.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

from .earth import WGS84, EarthModel, geodetic_latitude_altitude, ned_basis

__all__ = ["NavigationState", "navigation_state_from_body"]


@dataclass(frozen=True)
class NavigationState:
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

    @property
    def radius_m(self) -> float:
        return math.sqrt(sum(c * c for c in self.position_ecef_m))


def navigation_state_from_body(
    time_s: float,
    position_ecef_m: Sequence[float],
    orientation_xyzw: Sequence[float],
    velocity_body_mps: Sequence[float],
    specific_force_body_mps2: Sequence[float],
    earth: EarthModel = WGS84,
) -> NavigationState:
    """Navigation state from the contract's Odometry and Imu contents."""
    rot = Rotation.from_quat(orientation_xyzw)  # base_link -> earth
    v = rot.apply(np.asarray(velocity_body_mps, dtype=float))
    f = rot.apply(np.asarray(specific_force_body_mps2, dtype=float))
    x, y, z = (float(c) for c in position_ecef_m)
    lat, h = geodetic_latitude_altitude(earth, math.hypot(x, y), z)
    lon = math.atan2(y, x)
    north, east, down = (np.asarray(b) for b in ned_basis(lat, lon))
    speed = float(np.linalg.norm(v))
    v_hat = v / speed
    gamma = math.asin(max(-1.0, min(1.0, -float(np.dot(v_hat, down)))))
    heading = math.atan2(float(np.dot(v, east)), float(np.dot(v, north))) % (2.0 * math.pi)
    drag = -float(np.dot(f, v_hat))
    lift = float(np.linalg.norm(f + drag * v_hat))
    return NavigationState(
        time_s=time_s,
        position_ecef_m=(x, y, z),
        velocity_ecef_mps=tuple(float(c) for c in v),
        latitude_rad=lat,
        longitude_rad=lon,
        altitude_m=h,
        speed_mps=speed,
        flight_path_angle_rad=gamma,
        heading_rad=heading,
        drag_mps2=drag,
        lift_mps2=lift,
    )
