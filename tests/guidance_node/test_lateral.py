"""Lateral guidance: heading error, velocity-dependent deadband and the reversal logic."""

import math
from dataclasses import replace

import pytest

from guidance_node.lateral import (
    LateralGuidance,
    authority_scale,
    crossrange_at_target_m,
    crossrange_deadband_m,
    heading_deadband_rad,
    heading_error_rad,
)
from guidance_node.parameters import GuidanceParameters

P = GuidanceParameters(
    lateral_deadband_high_speed_deg=10.0,
    lateral_deadband_high_speed_mps=4000.0,
    lateral_deadband_low_speed_deg=4.0,
    lateral_deadband_low_speed_mps=1000.0,
    lateral_reversal_min_speed_mps=600.0,
)


def test_heading_error_of_the_ixv_entry():
    """IXV EIP heading 86.69 deg against the 84.13 deg initial bearing (notes): +2.56 deg, heading right of target."""
    err = heading_error_rad(
        math.radians(-4.48), math.radians(173.48), math.radians(86.69), math.radians(3.2721), math.radians(-123.1265)
    )
    assert math.degrees(err) == pytest.approx(86.69 - 84.13, abs=0.02)


def test_heading_error_wraps():
    """Heading 359 deg toward a target due north (bearing 0) is -1 deg, not +359."""
    err = heading_error_rad(0.0, 0.0, math.radians(359.0), math.radians(10.0), 0.0)
    assert math.degrees(err) == pytest.approx(-1.0, abs=1e-9)


@pytest.mark.parametrize(
    "speed,expected_deg", [(7000.0, 10.0), (4000.0, 10.0), (2500.0, 7.0), (1000.0, 4.0), (500.0, 4.0)]
)
def test_deadband_is_linear_between_its_points_and_held_outside(speed, expected_deg):
    assert math.degrees(heading_deadband_rad(speed, P)) == pytest.approx(expected_deg)


def test_reversal_sequence():
    """First sign reduces the error; a reversal happens only outside the deadband while turning away."""
    lat = LateralGuidance(P)
    d = math.radians
    assert lat.update(7000.0, d(2.6)) == (-1.0, False)  # heading right of target: bank left
    assert lat.update(7000.0, d(-9.9)) == (-1.0, False)  # inside the 10 deg deadband
    assert lat.update(7000.0, d(-10.1)) == (1.0, True)  # outside, banking left makes it worse: reverse
    assert lat.update(7000.0, d(-10.5)) == (1.0, False)  # now turning back: no second reversal
    assert lat.update(2500.0, d(7.2)) == (-1.0, True)  # 7 deg deadband at 2500 m/s
    assert lat.update(500.0, d(-30.0)) == (-1.0, False)  # reversals inhibited below 600 m/s
    assert lat.reversals == 2


def test_crossrange_at_target_is_the_distance_of_the_target_from_the_great_circle_flown():
    """Independent check: points every 2 km along the great circle leaving the vehicle with the target's bearing
    plus the heading error; the smallest distance to the target equals |R asin(sin(d/R) sin(dpsi))|."""
    from guidance_node.lateral import crossrange_at_target_m
    from reentry_common.earth import destination_point, great_circle_range_m, initial_bearing_rad

    lat, lon, tlat, tlon = math.radians(10.0), math.radians(-170.0), math.radians(24.6), math.radians(-110.0)
    d = great_circle_range_m(lat, lon, tlat, tlon)
    for err_deg in (0.5, 3.0, -7.0):
        heading = initial_bearing_rad(lat, lon, tlat, tlon) + math.radians(err_deg)
        pts = [destination_point(lat, lon, heading, s) for s in range(0, int(d + 2e6), 2000)]
        closest = min(great_circle_range_m(p[0], p[1], tlat, tlon) for p in pts)
        xr = crossrange_at_target_m(d, math.radians(err_deg))
        assert abs(xr) == pytest.approx(closest, abs=50.0) and math.copysign(1.0, xr) == math.copysign(1.0, err_deg)


def test_a_small_heading_error_far_from_the_target_reverses_on_the_crossrange_deadband():
    """3 deg of heading error (inside the 10 deg heading deadband) at 4000 km to go leaves ~210 km of
    cross-range, beyond the 150 km deadband at high speed: the sign that turns further away is reversed; the
    same error 1000 km from the target (~52 km) is not."""
    lat = LateralGuidance(P)
    lat.update(7000.0, math.radians(-1.0), 4.0e6)  # first call: sign +1 (turn right toward the target)
    assert lat.update(7000.0, math.radians(3.0), 1.0e6) == (1.0, False)
    assert lat.update(7000.0, math.radians(3.0), 4.0e6) == (-1.0, True)
    assert LateralGuidance(P).update(7000.0, 0.0)[1] is False


def test_reversals_stop_at_their_bound_and_the_sign_is_held():
    """With ``lateral_reversals_max`` 2, a heading error that alternates beyond the deadband while turning away
    reverses the sign twice and then never again: the third would-be reversal keeps the sign."""
    from dataclasses import replace

    lat = LateralGuidance(replace(P, lateral_reversals_max=2))
    d = math.radians
    assert lat.update(7000.0, d(2.6)) == (-1.0, False)
    assert lat.update(7000.0, d(-11.0)) == (1.0, True)
    assert lat.update(7000.0, d(11.0)) == (-1.0, True)
    assert lat.update(7000.0, d(-11.0)) == (-1.0, False)  # bound reached: held, though outside and turning away
    assert lat.reversals == 2


@pytest.mark.parametrize("ratio,expected_scale", [(1.2, 1.0), (1.0, 1.0), (0.9, 0.5), (0.8, 0.3), (0.7, 0.3)])
def test_crossrange_deadband_narrows_with_the_sensed_lift_to_drag_ratio(ratio, expected_scale):
    """X(V) at 2500 m/s, half-way between 20 km (1000 m/s) and 100 km (4000 m/s): 60 km, scaled by
    1 - k (1 - r) for k = 5 within [0.3, 1] (0.9 -> 0.5, 0.8 -> 0 floored at 0.3); more L/D than the model's
    leaves it as it is, and k = 0 turns the scaling off."""
    p = replace(P, lateral_crossrange_deadband_high_speed_km=100.0, lateral_crossrange_deadband_low_speed_km=20.0,
                lateral_crossrange_deadband_lift_gain=5.0)
    assert crossrange_deadband_m(2500.0, p, ratio) == pytest.approx(60_000.0 * expected_scale)
    assert crossrange_deadband_m(2500.0, replace(p, lateral_crossrange_deadband_lift_gain=0.0), ratio) == \
        pytest.approx(60_000.0)


def test_a_vehicle_with_less_lift_reverses_at_a_smaller_crossrange():
    """A heading error whose cross-range at the target (R asin(sin(d/R) sin dpsi), 1000 km to go, 4 deg: 69.5 km)
    lies inside the 100 km deadband but outside half of it reverses only with the sensed L/D ratio 0.9."""
    p = replace(P, lateral_deadband_high_speed_deg=10.0, lateral_crossrange_deadband_high_speed_km=100.0,
                lateral_crossrange_deadband_lift_gain=5.0)
    err = math.radians(4.0)
    assert crossrange_at_target_m(1_000_000.0, err) == pytest.approx(69_470.0, rel=1e-3)
    for ratio, reverses in ((1.0, False), (0.9, True)):
        lat = LateralGuidance(p)
        lat.update(5000.0, -err)  # first call: sign +1 (turning right); the error then goes positive
        assert lat.update(5000.0, err, 1_000_000.0, ratio)[1] is reverses


@pytest.mark.parametrize("speed,authority,expected", [
    (3000.0, 0.25, 0.5), (3000.0, 0.45, 0.9), (3000.0, 0.5, 1.0), (3000.0, 0.9, 1.0), (3000.0, 0.1, 0.4),
    (3000.0, math.nan, 1.0), (4000.0, 0.1, 1.0), (6000.0, 0.1, 1.0)])
def test_deadbands_narrow_with_the_sensed_lateral_authority_below_the_high_speed_point(speed, authority, expected):
    """a / a_ref for a_ref = 0.5 within [0.4, 1] below 4000 m/s (0.25 -> 0.5, 0.45 -> 0.9, 0.1 -> 0.2 floored at
    0.4); at and above the high-speed point, with no sensed authority (NaN) or with the reference 0, no change."""
    p = replace(P, lateral_authority_reference=0.5)
    assert authority_scale(speed, p, authority) == pytest.approx(expected)
    assert authority_scale(speed, replace(p, lateral_authority_reference=0.0), authority) == 1.0


def test_a_vehicle_banking_little_reverses_at_a_smaller_heading_error():
    """At 3000 m/s the heading deadband is 8 deg (4 + 6 * 2/3); a 6 deg error, turning away, reverses with the
    sensed lateral authority 0.25 (sin 14.5 deg, half the reference 0.5: a 4 deg deadband), not with 0.6 or none."""
    p = replace(P, lateral_authority_reference=0.5, lateral_crossrange_deadband_high_speed_km=0.0)
    assert math.degrees(heading_deadband_rad(3000.0, p)) == pytest.approx(8.0)
    err = math.radians(6.0)
    for authority, reverses in ((math.nan, False), (0.6, False), (0.25, True)):
        lat = LateralGuidance(p)
        lat.update(3000.0, -err)  # first call: sign +1 (turning right); the error then goes positive
        assert lat.update(3000.0, err, None, 1.0, authority)[1] is reverses
