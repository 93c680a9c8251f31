"""Frames of the topic contract: ECI <-> ECEF vectors and the vehicle's body attitude.

REP 103/105 frames used on the wire:

* ``earth``: ECEF (REP 105), the frame of positions and orientations.
* ``base_link``: the vehicle body, REP 103 axes: x forward (nose), y left, z up.

For a 3-DoF point mass the attitude follows from the air-relative velocity,
the angle of attack and the bank (no sideslip): at zero bank the body z axis
is the lift direction at zero angle of attack (the part of the geodetic up
perpendicular to the velocity); a bank rotates it about the velocity,
positive to the right of the flight direction; the angle of attack pitches
the nose up from the velocity towards it.
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

from .earth import EarthModel

__all__ = [
    "eci_to_ecef",
    "ecef_to_eci",
    "body_axes",
    "body_quaternion_xyzw",
    "body_rotation",
]

Vector = Sequence[float]


def _rotate_z(angle: float, v: Vector) -> tuple[float, float, float]:
    c, s = math.cos(angle), math.sin(angle)
    return c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]


def eci_to_ecef(earth: EarthModel, t: float, v: Vector) -> tuple[float, float, float]:
    """Components of an ECI vector in ECEF axes at time t (rotation by -w t about z)."""
    return _rotate_z(-earth.rotation_rate_rps * t, v)


def ecef_to_eci(earth: EarthModel, t: float, v: Vector) -> tuple[float, float, float]:
    """Components of an ECEF vector in ECI axes at time t (rotation by +w t about z)."""
    return _rotate_z(earth.rotation_rate_rps * t, v)


def body_axes(velocity_dir: Vector, up_dir: Vector, alpha_rad: float, bank_rad: float) -> np.ndarray:
    """Body axes (x forward, y left, z up) as the columns of a 3x3 matrix, in the frame of the inputs.

    ``velocity_dir``: air-relative velocity; ``up_dir``: local up (geodetic normal); neither need be unit.
    """
    v = np.asarray(velocity_dir, dtype=float)
    v = v / np.linalg.norm(v)
    up = np.asarray(up_dir, dtype=float)
    l0 = up - np.dot(up, v) * v
    l0 = l0 / np.linalg.norm(l0)
    right = np.cross(v, l0)
    lift = math.cos(bank_rad) * l0 + math.sin(bank_rad) * right
    ca, sa = math.cos(alpha_rad), math.sin(alpha_rad)
    x_b = ca * v + sa * lift
    z_b = -sa * v + ca * lift
    y_b = np.cross(z_b, x_b)
    return np.column_stack([x_b, y_b, z_b])


def body_rotation(velocity_dir: Vector, up_dir: Vector, alpha_rad: float, bank_rad: float) -> Rotation:
    """The rotation taking body components to the inputs' frame (``R @ v_body = v_frame``)."""
    return Rotation.from_matrix(body_axes(velocity_dir, up_dir, alpha_rad, bank_rad))


def body_quaternion_xyzw(velocity_dir: Vector, up_dir: Vector, alpha_rad: float, bank_rad: float):
    """Orientation of ``base_link`` in the inputs' frame as (x, y, z, w), the geometry_msgs order."""
    return tuple(float(c) for c in body_rotation(velocity_dir, up_dir, alpha_rad, bank_rad).as_quat())
