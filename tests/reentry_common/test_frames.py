"""Contract frames: ECI/ECEF rotation and the body attitude built from velocity, alpha and bank."""
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from reentry_common.earth import WGS84
from reentry_common.frames import (
    body_axes,
    body_quaternion_xyzw,
    ecef_to_eci,
    eci_to_ecef,
    quaternion_from_axes,
    rotate,
    rotate_inverse,
)

NORTH, UP = np.array([1.0, 0, 0]), np.array([0, 0, 1.0])  # local axes x north, y west, z up


def _matrix(axes):
    return np.column_stack(axes)


def test_a_point_fixed_on_the_earth_turns_eastward_in_eci():
    """ECEF (a, 0, 0) is at (a cos wt, a sin wt, 0) in ECI; the two rotations invert each other."""
    t, a = 3600.0, WGS84.equatorial_radius_m
    wt = WGS84.rotation_rate_rps * t
    assert ecef_to_eci(WGS84, t, (a, 0.0, 0.0)) == pytest.approx((a * math.cos(wt), a * math.sin(wt), 0.0))
    assert eci_to_ecef(WGS84, t, ecef_to_eci(WGS84, t, (1.0, 2.0, 3.0))) == pytest.approx((1.0, 2.0, 3.0))


@pytest.mark.parametrize("alpha_deg,bank_deg", [(0, 0), (45, 0), (45, 60), (30, -120)])
def test_body_axes_are_a_right_handed_orthonormal_basis(alpha_deg, bank_deg):
    m = _matrix(body_axes([1.0, 0.2, -0.1], UP, math.radians(alpha_deg), math.radians(bank_deg)))
    np.testing.assert_allclose(m.T @ m, np.eye(3), atol=1e-12)
    assert np.linalg.det(m) == pytest.approx(1.0)


def test_zero_alpha_and_bank_flies_level_nose_forward_top_up():
    m = _matrix(body_axes(NORTH * 7000.0, UP, 0.0, 0.0))
    np.testing.assert_allclose(m[:, 0], NORTH, atol=1e-15)
    np.testing.assert_allclose(m[:, 2], UP, atol=1e-15)
    np.testing.assert_allclose(m[:, 1], np.cross(UP, NORTH), atol=1e-15)  # left of north is west


def test_positive_bank_tilts_the_top_to_the_right():
    """Flying north, bank +90 deg puts the body's top (lift) towards the east, the right."""
    m = _matrix(body_axes(NORTH, UP, 0.0, math.radians(90.0)))
    np.testing.assert_allclose(m[:, 2], np.cross(NORTH, UP), atol=1e-15)  # -y: east


def test_angle_of_attack_raises_the_nose_above_the_velocity():
    m = _matrix(body_axes(NORTH, UP, math.radians(45.0), 0.0))
    np.testing.assert_allclose(m[:, 0], (NORTH + UP) / math.sqrt(2.0), atol=1e-15)


@pytest.mark.parametrize("vel,alpha_deg,bank_deg", [([0.3, 0.9, -0.2], 40, 25), ([-1, 0.01, 0], 45, 179),
                                                      ([0, 0, -1.0], 10, -90), ([0.2, -1, 0.3], 0, 0)])
def test_quaternion_matches_scipy(vel, alpha_deg, bank_deg):
    """Our Shepperd quaternion equals scipy's Rotation.from_matrix (up to sign) on the same axes."""
    axes = body_axes(vel, [0.1, 0.2, 1.0], math.radians(alpha_deg), math.radians(bank_deg))
    ours = np.array(quaternion_from_axes(*axes))
    ref = Rotation.from_matrix(_matrix(axes)).as_quat()
    assert min(np.abs(ours - ref).max(), np.abs(ours + ref).max()) < 1e-12


def test_rotate_matches_scipy_and_inverts():
    q = body_quaternion_xyzw([0.3, 0.9, -0.2], UP, math.radians(40.0), math.radians(25.0))
    v = (1.5, -2.0, 0.25)
    np.testing.assert_allclose(rotate(q, v), Rotation.from_quat(q).apply(v), atol=1e-12)
    np.testing.assert_allclose(rotate_inverse(q, rotate(q, v)), v, atol=1e-12)
