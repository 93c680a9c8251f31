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

Plain-float arithmetic: these run once per GNC step in the plant and in navigation,
where scipy's Rotation costs ~100 us a call (the tests check against it).
"""
from __future__ import annotations

import math
from typing import Sequence

from .earth import EarthModel

__all__ = [
    "eci_to_ecef",
    "ecef_to_eci",
    "body_axes",
    "body_quaternion_xyzw",
    "quaternion_from_axes",
    "cross",
    "rotate",
    "rotate_inverse",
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


def _unit(v: Vector) -> tuple[float, float, float]:
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return v[0] / n, v[1] / n, v[2] / n


def cross(a: Vector, b: Vector) -> tuple[float, float, float]:
    """``a x b``."""
    return a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]


def body_axes(velocity_dir: Vector, up_dir: Vector, alpha_rad: float, bank_rad: float):
    """Body axes (x forward, y left, z up) as three unit vectors, in the frame of the inputs.

    ``velocity_dir``: air-relative velocity; ``up_dir``: local up (geodetic normal); neither need be unit.
    """
    v = _unit(velocity_dir)
    up = up_dir
    d = up[0] * v[0] + up[1] * v[1] + up[2] * v[2]
    l0 = _unit((up[0] - d * v[0], up[1] - d * v[1], up[2] - d * v[2]))
    right = cross(v, l0)
    cb, sb = math.cos(bank_rad), math.sin(bank_rad)
    lift = tuple(cb * l0[i] + sb * right[i] for i in range(3))
    ca, sa = math.cos(alpha_rad), math.sin(alpha_rad)
    x_b = tuple(ca * v[i] + sa * lift[i] for i in range(3))
    z_b = tuple(-sa * v[i] + ca * lift[i] for i in range(3))
    return x_b, cross(z_b, x_b), z_b


def quaternion_from_axes(x_b: Vector, y_b: Vector, z_b: Vector) -> tuple[float, float, float, float]:
    """(x, y, z, w) of the rotation whose matrix has columns x_b, y_b, z_b (Shepperd's method, w >= 0)."""
    m00, m10, m20 = x_b
    m01, m11, m21 = y_b
    m02, m12, m22 = z_b
    trace = m00 + m11 + m22
    if trace > 0.0:
        s = 2.0 * math.sqrt(1.0 + trace)
        q = ((m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s)
    elif m00 >= m11 and m00 >= m22:
        s = 2.0 * math.sqrt(1.0 + m00 - m11 - m22)
        q = (0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s)
    elif m11 >= m22:
        s = 2.0 * math.sqrt(1.0 + m11 - m00 - m22)
        q = ((m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + m22 - m00 - m11)
        q = ((m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s)
    if q[3] < 0.0:
        q = (-q[0], -q[1], -q[2], -q[3])
    n = math.sqrt(sum(c * c for c in q))
    return q[0] / n, q[1] / n, q[2] / n, q[3] / n


def rotate(q_xyzw: Sequence[float], v: Vector) -> tuple[float, float, float]:
    """Rotate ``v`` by the unit quaternion: v' = v + 2w (u x v) + 2 u x (u x v)."""
    u = q_xyzw[0:3]
    w = q_xyzw[3]
    t = cross(u, v)
    t = (2.0 * t[0], 2.0 * t[1], 2.0 * t[2])
    c = cross(u, t)
    return v[0] + w * t[0] + c[0], v[1] + w * t[1] + c[1], v[2] + w * t[2] + c[2]


def rotate_inverse(q_xyzw: Sequence[float], v: Vector) -> tuple[float, float, float]:
    """Rotate ``v`` by the inverse (conjugate) of the unit quaternion."""
    return rotate((-q_xyzw[0], -q_xyzw[1], -q_xyzw[2], q_xyzw[3]), v)


def body_quaternion_xyzw(velocity_dir: Vector, up_dir: Vector, alpha_rad: float, bank_rad: float):
    """Orientation of ``base_link`` in the inputs' frame as (x, y, z, w), the geometry_msgs order."""
    return quaternion_from_axes(*body_axes(velocity_dir, up_dir, alpha_rad, bank_rad))
