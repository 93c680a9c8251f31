"""Contract frames: ECI/ECEF rotation and the body attitude built from velocity, alpha and bank."""
import math

import numpy as np
import pytest

from reentry_common.earth import WGS84
from reentry_common.frames import body_axes, body_quaternion_xyzw, ecef_to_eci, eci_to_ecef

NORTH, UP = np.array([1.0, 0, 0]), np.array([0, 0, 1.0])  # local axes x north, y west, z up


def test_a_point_fixed_on_the_earth_turns_eastward_in_eci():
    """ECEF (a, 0, 0) is at (a cos wt, a sin wt, 0) in ECI; the two rotations invert each other."""
    t, a = 3600.0, WGS84.equatorial_radius_m
    wt = WGS84.rotation_rate_rps * t
    assert ecef_to_eci(WGS84, t, (a, 0.0, 0.0)) == pytest.approx((a * math.cos(wt), a * math.sin(wt), 0.0))
    assert eci_to_ecef(WGS84, t, ecef_to_eci(WGS84, t, (1.0, 2.0, 3.0))) == pytest.approx((1.0, 2.0, 3.0))


@pytest.mark.parametrize("alpha_deg,bank_deg", [(0, 0), (45, 0), (45, 60), (30, -120)])
def test_body_axes_are_a_right_handed_orthonormal_basis(alpha_deg, bank_deg):
    m = body_axes([1.0, 0.2, -0.1], UP, math.radians(alpha_deg), math.radians(bank_deg))
    np.testing.assert_allclose(m.T @ m, np.eye(3), atol=1e-12)
    assert np.linalg.det(m) == pytest.approx(1.0)


def test_zero_alpha_and_bank_flies_level_nose_forward_top_up():
    m = body_axes(NORTH * 7000.0, UP, 0.0, 0.0)
    np.testing.assert_allclose(m[:, 0], NORTH, atol=1e-15)
    np.testing.assert_allclose(m[:, 2], UP, atol=1e-15)
    np.testing.assert_allclose(m[:, 1], np.cross(UP, NORTH), atol=1e-15)  # left of north is west


def test_positive_bank_tilts_the_top_to_the_right():
    """Flying north, bank +90 deg puts the body's top (lift) towards the east, the right."""
    m = body_axes(NORTH, UP, 0.0, math.radians(90.0))
    right_of_north = np.cross(NORTH, UP)  # -y: east
    np.testing.assert_allclose(m[:, 2], right_of_north, atol=1e-15)


def test_angle_of_attack_raises_the_nose_above_the_velocity():
    m = body_axes(NORTH, UP, math.radians(45.0), 0.0)
    np.testing.assert_allclose(m[:, 0], (NORTH + UP) / math.sqrt(2.0), atol=1e-15)


def test_quaternion_rotates_body_x_onto_the_nose():
    """v' = q v q* computed by hand from the (x, y, z, w) quaternion reproduces the body axes."""
    vel, alpha, bank = [0.3, 0.9, -0.2], math.radians(40.0), math.radians(25.0)
    qx, qy, qz, qw = body_quaternion_xyzw(vel, UP, alpha, bank)
    u, s = np.array([qx, qy, qz]), qw
    m = body_axes(vel, UP, alpha, bank)
    for axis in range(3):
        v = np.eye(3)[axis]
        rotated = 2.0 * np.dot(u, v) * u + (s * s - np.dot(u, u)) * v + 2.0 * s * np.cross(u, v)
        np.testing.assert_allclose(rotated, m[:, axis], atol=1e-12)
