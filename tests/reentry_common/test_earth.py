"""Earth model: gravity, frames and great circles against published and closed-form values."""
import math

import pymap3d
import pytest

from reentry_common.earth import (
    WGS84,
    earth_relative_state,
    ecef_from_geodetic,
    eci_state_from_earth_relative,
    geodetic_from_ecef,
    gravity_eci,
    great_circle_range_m,
    initial_bearing_rad,
)

IXV_EIP = (math.radians(-4.48), math.radians(173.48))
IXV_TARGET = (math.radians(3.2721), math.radians(-123.1265))


def test_j2_gravity_at_the_equator_matches_wgs84_normal_gravity():
    """|g| - w^2 a at the equator equals WGS84 normal gravity 9.7803253359 m/s^2 (NIMA TR8350.2).

    The J2-only field omits J4 and higher terms, worth about 5e-6 g here.
    """
    gx, gy, gz = gravity_eci(WGS84, WGS84.equatorial_radius_m, 0.0, 0.0)
    effective = math.hypot(gx, gy) - WGS84.rotation_rate_rps**2 * WGS84.equatorial_radius_m
    assert gz == 0.0
    assert effective == pytest.approx(9.7803253359, rel=2e-5)


def test_j2_gravity_at_the_pole_matches_wgs84_normal_gravity():
    """At the pole (no centrifugal term) |g| equals WGS84 normal gravity 9.8321849378 m/s^2."""
    gx, gy, gz = gravity_eci(WGS84, 0.0, 0.0, WGS84.polar_radius_m)
    assert (gx, gy) == (0.0, 0.0)
    assert -gz == pytest.approx(9.8321849378, rel=2e-5)


def test_gravity_is_point_mass_without_j2():
    """With J2 = 0 the field is exactly mu / r^2 towards the centre."""
    from dataclasses import replace

    earth = replace(WGS84, j2=0.0)
    r = 7.0e6
    g = gravity_eci(earth, r / math.sqrt(3), r / math.sqrt(3), r / math.sqrt(3))
    assert math.sqrt(sum(c * c for c in g)) == pytest.approx(earth.mu_m3ps2 / r**2, rel=1e-14)



@pytest.mark.parametrize("altitude_m,expected", [(0.0, 9.79829), (60e3, 9.61651), (120e3, 9.43974)])
def test_spherical_gravity_is_the_point_mass_field_at_the_equatorial_radius_plus_altitude(altitude_m, expected):
    """GM / (a + h)^2 with WGS84's GM and a, by hand: 9.79829 m/s^2 at sea level (WGS84's normal gravity at the
    equator, 9.78033, is this less the centrifugal 0.03392 and plus 1.5 J2 of it, 0.01591), 9.61651 at 60 km, 9.43974
    at 120 km; the same field as ``gravity_eci`` with J2 = 0 at that radius."""
    from dataclasses import replace

    r, g = WGS84.spherical_gravity(altitude_m)
    assert r == WGS84.equatorial_radius_m + altitude_m
    assert g == pytest.approx(expected, abs=1e-5)
    field = gravity_eci(replace(WGS84, j2=0.0), r, 0.0, 0.0)
    assert g == pytest.approx(-field[0], rel=1e-14)


@pytest.mark.parametrize(
    "lat_deg,lon_deg,h_m",
    [(0.0, 0.0, 0.0), (-4.48, 173.48, 120e3), (45.0, -120.0, 26e3), (89.9, 10.0, 80e3), (-60.0, 300.0, -100.0)],
)
def test_geodetic_conversions_match_pymap3d(lat_deg, lon_deg, h_m):
    """ECEF<->geodetic agree with pymap3d (an independent implementation) to 1e-9 rad and 1 mm."""
    x, y, z = ecef_from_geodetic(WGS84, math.radians(lat_deg), math.radians(lon_deg), h_m)
    xr, yr, zr = pymap3d.geodetic2ecef(lat_deg, lon_deg, h_m)
    assert (x, y, z) == pytest.approx((xr, yr, zr), abs=1e-3)
    lat, lon, h = geodetic_from_ecef(WGS84, xr, yr, zr)
    lat_r, lon_r, h_r = pymap3d.ecef2geodetic(xr, yr, zr)
    assert math.degrees(lat) == pytest.approx(lat_r, abs=1e-9)
    assert math.degrees(lon) % 360.0 == pytest.approx(lon_r % 360.0, abs=1e-9)
    assert h == pytest.approx(h_r, abs=1e-3)


def test_ixv_desired_range_on_the_equatorial_sphere():
    """The IXV EIP-to-target great circle is the thesis' 7103.1 km (7095.7 km on a 6371 km sphere)."""
    assert great_circle_range_m(*IXV_EIP, *IXV_TARGET) / 1e3 == pytest.approx(7103.1, abs=1.0)
    assert great_circle_range_m(*IXV_EIP, *IXV_TARGET, radius_m=6371e3) / 1e3 == pytest.approx(7095.7, abs=0.1)


def test_ixv_initial_bearing():
    """The initial bearing to the target is about 84.1 deg (2.6 deg less than the 86.69 deg heading)."""
    assert math.degrees(initial_bearing_rad(*IXV_EIP, *IXV_TARGET)) == pytest.approx(84.1, abs=0.1)


@pytest.mark.parametrize("heading_deg,inertial_mps", [(90.0, 7906.42), (270.0, 6963.39)])
def test_earth_rotation_adds_472_mps_east(heading_deg, inertial_mps):
    """Thesis Table 27: 7434.85 m/s Earth-relative at the IXV EIP is 7906.42 m/s inertial due east and
    6963.39 m/s due west (+/-472.4 m/s of Earth rotation; 1 m/s tolerance for the thesis' rounding)."""
    r, v = eci_state_from_earth_relative(
        WGS84, 0.0, *IXV_EIP, 120e3, 7434.85, math.radians(-1.2), math.radians(heading_deg)
    )
    speed = math.sqrt(sum(c * c for c in v))
    assert speed == pytest.approx(inertial_mps, abs=1.0)
    # Closed form for the east component: w * distance from the axis.
    rotation = WGS84.rotation_rate_rps * math.hypot(r[0], r[1])
    assert rotation == pytest.approx(472.4, abs=0.1)


def test_earth_relative_state_inverts_the_initial_condition():
    """earth_relative_state(eci_state_from_earth_relative(x)) == x, at a time other than 0."""
    t = 1234.5
    args = (math.radians(-4.48), math.radians(173.48), 120e3, 7434.85, math.radians(-1.2), math.radians(86.69))
    r, v = eci_state_from_earth_relative(WGS84, t, *args)
    rel = earth_relative_state(WGS84, t, r, v)
    assert rel.latitude_rad == pytest.approx(args[0], abs=1e-12)
    assert rel.longitude_rad == pytest.approx(args[1], abs=1e-12)
    assert rel.altitude_m == pytest.approx(args[2], abs=1e-6)
    assert rel.speed_mps == pytest.approx(args[3], rel=1e-12)
    assert rel.flight_path_angle_rad == pytest.approx(args[4], abs=1e-12)
    assert rel.heading_rad == pytest.approx(args[5], abs=1e-12)
