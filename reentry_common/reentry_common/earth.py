"""Earth model: WGS84 ellipsoid, J2 gravity, ECI/ECEF/geodetic/NED frames, great circles.

Conventions (SI units, angles in radians):

* ECI is aligned with ECEF at ``t = 0`` and ECEF rotates about the common z axis
  at ``rotation_rate_rps``; a point's inertial longitude is ``lon + w t``.
* Geodetic coordinates are on the WGS84 ellipsoid; NED is the local
  north-east-down frame at the geodetic point.
* Ranges and bearings between ground points use a sphere of the WGS84
  equatorial radius with the geodetic latitudes, the thesis convention
  (7103.1 km for the IXV case).

The scalar functions here take and return plain floats: they sit in the
integrator's hot path, where numpy's per-call overhead on 3-vectors costs more
than the arithmetic.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

__all__ = [
    "EarthModel",
    "WGS84",
    "STANDARD_GRAVITY_MPS2",
    "gravity_eci",
    "geodetic_from_ecef",
    "ecef_from_geodetic",
    "ned_basis",
    "EarthRelativeState",
    "earth_relative_state",
    "eci_state_from_earth_relative",
    "great_circle_range_m",
    "initial_bearing_rad",
    "destination_point",
]

STANDARD_GRAVITY_MPS2 = 9.80665
"""Standard gravity g0 [m/s^2], the unit of load factor and of drag in g."""


@dataclass(frozen=True)
class EarthModel:
    """Rotating ellipsoidal Earth with a J2 gravity field.

    Attributes
    ----------
    mu_m3ps2 : gravitational parameter GM [m^3/s^2].
    equatorial_radius_m : semi-major axis a [m]; also the J2 reference radius.
    flattening : f = (a - b) / a.
    j2 : second zonal harmonic (unnormalised), 0 for a point-mass field.
    rotation_rate_rps : sidereal rotation rate [rad/s], 0 for a non-rotating Earth.
    """

    mu_m3ps2: float = 3.986004418e14
    equatorial_radius_m: float = 6378137.0
    flattening: float = 1.0 / 298.257223563
    j2: float = 1.08262668e-3
    rotation_rate_rps: float = 7.292115e-5

    @property
    def polar_radius_m(self) -> float:
        return self.equatorial_radius_m * (1.0 - self.flattening)

    @property
    def eccentricity_squared(self) -> float:
        f = self.flattening
        return f * (2.0 - f)

    def spherical_gravity(self, altitude_m: float) -> tuple[float, float]:
        """(``r = a + h``, the point-mass gravity ``mu / r^2`` there): the spherical Earth of the guidance's
        and the corridor's models (the plant flies J2, :func:`gravity_eci`)."""
        r = self.equatorial_radius_m + altitude_m
        return r, self.mu_m3ps2 / (r * r)


WGS84 = EarthModel()
"""WGS84 (NIMA TR8350.2): GM, a, 1/f, J2 = -sqrt(5) * C20 and the rotation rate."""


def gravity_eci(earth: EarthModel, x: float, y: float, z: float) -> tuple[float, float, float]:
    """Gravitational acceleration of a point mass + J2 field [m/s^2].

    The J2 field is symmetric about the rotation axis, so the same expression
    holds in ECI and ECEF (Vallado, *Fundamentals of Astrodynamics*, eq. 8-27)::

        g_xy = -mu r_xy / r^3 [1 + 3/2 J2 (a/r)^2 (1 - 5 z^2/r^2)]
        g_z  = -mu z    / r^3 [1 + 3/2 J2 (a/r)^2 (3 - 5 z^2/r^2)]
    """
    r2 = x * x + y * y + z * z
    r = math.sqrt(r2)
    mu_r3 = earth.mu_m3ps2 / (r2 * r)
    k = 1.5 * earth.j2 * earth.equatorial_radius_m ** 2 / r2
    s = 5.0 * z * z / r2
    f_xy = mu_r3 * (1.0 + k * (1.0 - s))
    f_z = mu_r3 * (1.0 + k * (3.0 - s))
    return -f_xy * x, -f_xy * y, -f_z * z


def geodetic_latitude_altitude(earth: EarthModel, p: float, z: float) -> tuple[float, float]:
    """Geodetic latitude [rad] and ellipsoidal height [m] from the distance to
    the rotation axis ``p`` and the height above the equator plane ``z``.

    Heikkinen's closed form (Heikkinen 1982; Zhu, IEEE TAES 30(3), 1994):
    exact, without iteration, valid away from the Earth's centre.
    """
    a = earth.equatorial_radius_m
    b = earth.polar_radius_m
    e2 = earth.eccentricity_squared
    ep2 = (a * a - b * b) / (b * b)
    z2 = z * z
    p2 = p * p
    big_f = 54.0 * b * b * z2
    g = p2 + (1.0 - e2) * z2 - e2 * (a * a - b * b)
    c = e2 * e2 * big_f * p2 / (g * g * g)
    s = (1.0 + c + math.sqrt(c * c + 2.0 * c)) ** (1.0 / 3.0)
    k = s + 1.0 + 1.0 / s
    big_p = big_f / (3.0 * k * k * g * g)
    q = math.sqrt(1.0 + 2.0 * e2 * e2 * big_p)
    r0 = -big_p * e2 * p / (1.0 + q) + math.sqrt(
        max(0.5 * a * a * (1.0 + 1.0 / q) - big_p * (1.0 - e2) * z2 / (q * (1.0 + q)) - 0.5 * big_p * p2, 0.0)
    )
    t = p - e2 * r0
    u = math.sqrt(t * t + z2)
    v = math.sqrt(t * t + (1.0 - e2) * z2)
    z0 = b * b * z / (a * v)
    height = u * (1.0 - b * b / (a * v))
    latitude = math.atan2(z + ep2 * z0, p)
    return latitude, height


def geodetic_from_ecef(earth: EarthModel, x: float, y: float, z: float) -> tuple[float, float, float]:
    """(latitude [rad], longitude [rad], height [m]) of an ECEF point."""
    lat, h = geodetic_latitude_altitude(earth, math.hypot(x, y), z)
    return lat, math.atan2(y, x), h


def ecef_from_geodetic(earth: EarthModel, lat: float, lon: float, h: float) -> tuple[float, float, float]:
    """ECEF position [m] of a geodetic point (Vallado eq. 3-7)."""
    a = earth.equatorial_radius_m
    e2 = earth.eccentricity_squared
    slat = math.sin(lat)
    n = a / math.sqrt(1.0 - e2 * slat * slat)
    clat = math.cos(lat)
    return (
        (n + h) * clat * math.cos(lon),
        (n + h) * clat * math.sin(lon),
        (n * (1.0 - e2) + h) * slat,
    )


def ned_basis(lat: float, lon: float) -> tuple[tuple[float, float, float], ...]:
    """North, east and down unit vectors at a geodetic point, in ECEF.

    With the inertial longitude ``lon + w t`` in place of ``lon`` the same
    vectors are expressed in ECI.
    """
    sl, cl = math.sin(lat), math.cos(lat)
    so, co = math.sin(lon), math.cos(lon)
    north = (-sl * co, -sl * so, cl)
    east = (-so, co, 0.0)
    down = (-cl * co, -cl * so, -sl)
    return north, east, down


class EarthRelativeState(NamedTuple):
    """Navigation quantities of an ECI state, relative to the rotating Earth."""

    latitude_rad: float
    longitude_rad: float
    altitude_m: float
    speed_mps: float
    flight_path_angle_rad: float
    heading_rad: float
    """Azimuth of the Earth-relative velocity, clockwise from north, in [0, 2 pi)."""


def earth_relative_state(earth: EarthModel, t: float, r_eci, v_eci) -> EarthRelativeState:
    """Geodetic position and Earth-relative speed, flight-path angle and heading.

    The Earth-relative velocity is ``v - w x r`` (ECI components); its NED
    components at the geodetic point give the flight-path angle (positive up)
    and the heading (clockwise from north).
    """
    x, y, z = r_eci
    w = earth.rotation_rate_rps
    vx = v_eci[0] + w * y
    vy = v_eci[1] - w * x
    vz = v_eci[2]
    lat, h = geodetic_latitude_altitude(earth, math.hypot(x, y), z)
    lon_inertial = math.atan2(y, x)
    north, east, down = ned_basis(lat, lon_inertial)
    vn = vx * north[0] + vy * north[1] + vz * north[2]
    ve = vx * east[0] + vy * east[1]
    vd = vx * down[0] + vy * down[1] + vz * down[2]
    speed = math.sqrt(vx * vx + vy * vy + vz * vz)
    gamma = math.asin(max(-1.0, min(1.0, -vd / speed))) if speed > 0.0 else 0.0
    heading = math.atan2(ve, vn) % (2.0 * math.pi)
    lon = _wrap_pi(lon_inertial - w * t)
    return EarthRelativeState(lat, lon, h, speed, gamma, heading)


def eci_state_from_earth_relative(
    earth: EarthModel,
    t: float,
    latitude_rad: float,
    longitude_rad: float,
    altitude_m: float,
    speed_mps: float,
    flight_path_angle_rad: float,
    heading_rad: float,
) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """ECI position and inertial velocity of a point given in Earth-relative terms.

    Inverse of :func:`earth_relative_state`: ``v_eci = v_rel + w x r``.
    """
    lon_inertial = longitude_rad + earth.rotation_rate_rps * t
    r = ecef_from_geodetic(earth, latitude_rad, lon_inertial, altitude_m)
    north, east, down = ned_basis(latitude_rad, lon_inertial)
    vh = speed_mps * math.cos(flight_path_angle_rad)
    vn = vh * math.cos(heading_rad)
    ve = vh * math.sin(heading_rad)
    vd = -speed_mps * math.sin(flight_path_angle_rad)
    w = earth.rotation_rate_rps
    v = tuple(vn * north[i] + ve * east[i] + vd * down[i] for i in range(3))
    return r, (v[0] - w * r[1], v[1] + w * r[0], v[2])


def great_circle_range_m(
    lat1: float, lon1: float, lat2: float, lon2: float, radius_m: float = WGS84.equatorial_radius_m
) -> float:
    """Great-circle distance between two points on a sphere (haversine form)."""
    dlat = lat2 - lat1
    dlon = lon2 - lon1
    h = math.sin(0.5 * dlat) ** 2 + math.cos(lat1) * math.cos(lat2) * math.sin(0.5 * dlon) ** 2
    return 2.0 * radius_m * math.asin(min(1.0, math.sqrt(h)))


def initial_bearing_rad(lat1: float, lon1: float, lat2: float, lon2: float) -> float:
    """Initial great-circle bearing from point 1 to point 2, clockwise from north, in [0, 2 pi)."""
    dlon = lon2 - lon1
    y = math.sin(dlon) * math.cos(lat2)
    x = math.cos(lat1) * math.sin(lat2) - math.sin(lat1) * math.cos(lat2) * math.cos(dlon)
    return math.atan2(y, x) % (2.0 * math.pi)


def destination_point(
    lat_rad: float, lon_rad: float, bearing_rad: float, distance_m: float, radius_m: float = WGS84.equatorial_radius_m
) -> tuple[float, float]:
    """The point ``distance_m`` along the great circle leaving (lat, lon) with ``bearing_rad`` (spherical)."""
    d = distance_m / radius_m
    lat2 = math.asin(math.sin(lat_rad) * math.cos(d) + math.cos(lat_rad) * math.sin(d) * math.cos(bearing_rad))
    lon2 = lon_rad + math.atan2(
        math.sin(bearing_rad) * math.sin(d) * math.cos(lat_rad), math.cos(d) - math.sin(lat_rad) * math.sin(lat2)
    )
    return lat2, (lon2 + math.pi) % (2.0 * math.pi) - math.pi


def _wrap_pi(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
