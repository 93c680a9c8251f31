"""The guidance's model of the vehicle's drag and of its corridor (flight-software data).

Built only from the vehicle file and the standard atmosphere (``reentry_common``), never from
the truth plant. It gives:

* the drag acceleration ``D(V, h) = rho(h) V^2 S CD(M) / (2 m)`` on the angle-of-attack schedule
  (thesis eq. 71) and its inverse, the altitude at which a speed and a drag meet;
* the corridor boundaries in the drag-velocity plane (thesis 1.2 / design note 2.1): the upper
  limit ``min(heat flux, dynamic pressure, load factor)`` from ``reentry_common.corridor`` and the
  equilibrium-glide ceiling **on the rotating Earth** (below).

Ceiling on the rotating Earth (a deviation from thesis eq. 1, see docs/guidance_control.md):
with gamma = 0 and full lift up, the vertical balance in the Earth-fixed frame (Vinh,
*Hypersonic and Planetary Entry Flight Mechanics*, eq. 2-57 with gamma = 0) is::

    L/m = g - V^2/r - 2 w V cos(phi) sin(psi) - w^2 r cos(phi)^2

so ``D_ceiling = (g - V^2/r - 2 w V cos(phi) sin(psi) - w^2 r cos(phi)^2) / (L/D)``. The
Coriolis and centripetal terms lower the ceiling for eastward flight (about 1.1 m/s^2 of "free"
lift at 7 km/s near the equator, i.e. half of the thesis ceiling drag at 7 km/s) and raise it
westward. Guidance evaluates them with a fixed eastward factor ``k_east = cos(phi) sin(psi)``
chosen before flight along the planned great circle (the smallest value on it, the conservative
choice): :func:`eastward_factor_along_great_circle`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from reentry_common.atmosphere import US76Atmosphere, us76
from reentry_common.corridor import compute_corridor
from reentry_common.earth import STANDARD_GRAVITY_MPS2, WGS84, EarthModel, initial_bearing_rad
from reentry_common.flight_quantities import (
    equilibrium_glide_ceiling_drag_mps2,
    rotating_earth_effective_gravity_mps2,
)
from reentry_common.root_finding import bracketed_root
from reentry_common.vehicle import Vehicle

__all__ = ["DragModel", "GuidanceCorridor", "eastward_factor_along_great_circle", "specific_energy_jpkg"]

_ALTITUDE_SEARCH_M = (0.0, 150_000.0)


def specific_energy_jpkg(speed_mps: float, altitude_m: float) -> float:
    """``E = V^2/2 + g0 h`` [J/kg] (design note conventions; notes: dR/dE = -1/D)."""
    return 0.5 * speed_mps * speed_mps + STANDARD_GRAVITY_MPS2 * altitude_m


class DragModel:
    """Drag of the vehicle on its angle-of-attack schedule in the US76 atmosphere."""

    def __init__(self, vehicle: Vehicle, atmosphere: US76Atmosphere | None = None):
        self.vehicle = vehicle
        self.atmosphere = atmosphere if atmosphere is not None else us76()
        self._k = 0.5 * vehicle.reference_area_m2 / vehicle.mass_kg
        self._log_drag_at_ends: dict[float, tuple[float, float]] = {}  # altitude_for_drag's bracket, per speed

    def coefficients(self, speed_mps: float, altitude_m: float) -> tuple[float, float, float]:
        """(Mach, CL, CD) at this speed and altitude."""
        _, a = self.atmosphere.density_and_speed_of_sound(altitude_m)
        mach = speed_mps / a
        _, cl, cd = self.vehicle.aero_coefficients(mach)
        return mach, cl, cd

    def drag_mps2(self, speed_mps: float, altitude_m: float) -> float:
        """``D = rho V^2 S CD / (2 m)`` (thesis eq. 71)."""
        rho, a = self.atmosphere.density_and_speed_of_sound(altitude_m)
        _, _, cd = self.vehicle.aero_coefficients(speed_mps / a)
        return self._k * rho * speed_mps * speed_mps * cd

    def drag_and_lift_to_drag(self, speed_mps: float, altitude_m: float) -> tuple[float, float]:
        """(D, CL/CD) at this speed and altitude, from one atmosphere and one aerodynamic lookup."""
        rho, a = self.atmosphere.density_and_speed_of_sound(altitude_m)
        _, cl, cd = self.vehicle.aero_coefficients(speed_mps / a)
        return self._k * rho * speed_mps * speed_mps * cd, cl / cd

    def altitude_for_drag(self, speed_mps: float, drag_mps2: float) -> float:
        """The altitude [m] at which the vehicle at this speed has this drag (D decreases with h).

        Brent on ``log D(V, h) - log D`` over [0, 150 km] (0.01 m). The log-drag at the bracket ends is kept
        per speed (the guidance asks again and again at V3 as it corrects D0); the root is the same."""
        lo, hi = _ALTITUDE_SEARCH_M
        ends = self._log_drag_at_ends.get(speed_mps)
        if ends is None:
            ends = (math.log(self.drag_mps2(speed_mps, lo)), math.log(self.drag_mps2(speed_mps, hi)))
            if len(self._log_drag_at_ends) >= 64:
                self._log_drag_at_ends.clear()
            self._log_drag_at_ends[speed_mps] = ends
        log_target = math.log(drag_mps2)
        f_lo, f_hi = ends[0] - log_target, ends[1] - log_target
        if f_lo <= 0.0:
            return lo
        if f_hi >= 0.0:
            return hi
        f = lambda h: math.log(self.drag_mps2(speed_mps, h)) - log_target  # noqa: E731
        return bracketed_root(f, lo, hi, xtol=0.01, fa=f_lo, fb=f_hi)

    def drag_at_heat_flux(self, speed_mps: float, heat_flux_wpm2: float) -> float:
        """Drag on the constant-heat-flux curve (thesis 3.2, eq. 69-71).

        The DKR flux ``q = K / sqrt(Rn) sqrt(rho/rho0) (V/Vc)^3.15`` (reentry_common
        flight_quantities) is solved for the density, hence the altitude, Mach, CD and drag.
        """
        from reentry_common.flight_quantities import DKR_REFERENCE_DENSITY_KGPM3 as RHO0
        from reentry_common.flight_quantities import DKR_REFERENCE_HEAT_FLUX_WPM2 as K
        from reentry_common.flight_quantities import DKR_REFERENCE_SPEED_MPS as VC
        from reentry_common.flight_quantities import DKR_SPEED_EXPONENT as EXP

        rn = self.vehicle.nose_radius_m
        rho = RHO0 * (heat_flux_wpm2 * math.sqrt(rn) / K) ** 2 * (VC / speed_mps) ** (2.0 * EXP)
        h = float(self.atmosphere.altitude_of_density(rho))
        _, a = self.atmosphere.density_and_speed_of_sound(h)
        _, _, cd = self.vehicle.aero_coefficients(speed_mps / a)
        return self._k * rho * speed_mps * speed_mps * cd


def eastward_factor_along_great_circle(lat1: float, lon1: float, lat2: float, lon2: float, samples: int = 33) -> float:
    """Smallest ``cos(phi) sin(psi)`` along the great circle from point 1 to point 2.

    ``psi`` is the local great-circle heading, ``phi`` the latitude; the factor sets the
    Coriolis relief of the rotating-Earth ceiling (module docstring).
    """
    p1 = np.array([math.cos(lat1) * math.cos(lon1), math.cos(lat1) * math.sin(lon1), math.sin(lat1)])
    p2 = np.array([math.cos(lat2) * math.cos(lon2), math.cos(lat2) * math.sin(lon2), math.sin(lat2)])
    omega = math.acos(max(-1.0, min(1.0, float(p1 @ p2))))
    if omega < 1e-9:
        return math.cos(lat1) * math.sin(initial_bearing_rad(lat1, lon1, lat2, lon2))
    best = math.inf
    prev_lat, prev_lon = lat1, lon1
    for i in range(samples):
        t = i / (samples - 1)
        p = (math.sin((1 - t) * omega) * p1 + math.sin(t * omega) * p2) / math.sin(omega)
        lat = math.asin(max(-1.0, min(1.0, p[2])))
        lon = math.atan2(p[1], p[0])
        if i < samples - 1:
            psi = initial_bearing_rad(lat, lon, lat2, lon2)
        else:  # arrival heading: bearing from the previous sample continued
            psi = (initial_bearing_rad(lat2, lon2, prev_lat, prev_lon) + math.pi) % (2 * math.pi)
        best = min(best, math.cos(lat) * math.sin(psi))
        prev_lat, prev_lon = lat, lon
    return best


@dataclass(frozen=True)
class GuidanceCorridor:
    """Corridor boundaries on an ascending velocity grid, as the guidance uses them [m/s, m/s^2, m]."""

    velocity_mps: np.ndarray
    upper_drag_mps2: np.ndarray  # min(heat flux, dynamic pressure, load factor)
    upper_altitude_m: np.ndarray  # altitude of the tightest limit (the lowest allowed altitude)
    heat_flux_drag_mps2: np.ndarray
    pressure_load_drag_mps2: np.ndarray  # min(dynamic pressure, load factor): the upper limit of the CD phase
    ceiling_drag_mps2: np.ndarray  # rotating-Earth equilibrium-glide ceiling
    eastward_factor: float

    def upper_at(self, v: float) -> float:
        return float(np.interp(v, self.velocity_mps, self.upper_drag_mps2))

    def upper_altitude_at(self, v: float) -> float:
        return float(np.interp(v, self.velocity_mps, self.upper_altitude_m))

    def ceiling_at(self, v: float) -> float:
        return float(np.interp(v, self.velocity_mps, self.ceiling_drag_mps2))

    def window(self, v_low: float, v_high: float) -> slice:
        """Grid indices with ``v_low <= V <= v_high``."""
        lo = int(np.searchsorted(self.velocity_mps, v_low, side="left"))
        hi = int(np.searchsorted(self.velocity_mps, v_high, side="right"))
        return slice(lo, hi)


def rotating_earth_ceiling_drag_mps2(
    drag_model: DragModel, speed_mps: float, eastward_factor: float, latitude_rad: float = 0.0,
    earth: EarthModel = WGS84, iterations: int = 8,
) -> float:
    """Equilibrium-glide ceiling drag on the rotating Earth (module docstring), fixed point on h."""
    atm = drag_model.atmosphere
    w = earth.rotation_rate_rps
    h = 60_000.0
    drag = math.nan
    k = drag_model._k
    for _ in range(iterations):
        r, g = earth.spherical_gravity(h)
        g_eff = rotating_earth_effective_gravity_mps2(g, speed_mps, r, eastward_factor, latitude_rad, w)
        _, cl, cd = drag_model.coefficients(speed_mps, h)
        drag = equilibrium_glide_ceiling_drag_mps2(g_eff, speed_mps, r, cl / cd)
        if drag <= 0.0:
            return 0.0  # faster than "circular" for this heading: no ceiling
        rho = drag / (k * speed_mps * speed_mps * cd)
        h = float(atm.altitude_of_density(rho))
    return drag


def build_guidance_corridor(
    drag_model: DragModel, eastward_factor: float, latitude_rad: float = 0.0,
    v_min: float = 300.0, v_max: float = 8000.0, step: float = 10.0,
) -> GuidanceCorridor:
    """Evaluate the corridor on a uniform velocity grid (10 m/s by default, design note 4 #15).

    ``latitude_rad`` sets the centripetal term of the ceiling (the largest |latitude| of the track
    is the conservative choice); ``eastward_factor`` the Coriolis term.
    """
    vs = np.arange(v_min, v_max + 0.5 * step, step)
    c = compute_corridor(drag_model.vehicle, vs, drag_model.atmosphere)
    hf = np.where(np.isnan(c.heat_flux_drag_mps2), np.inf, c.heat_flux_drag_mps2)
    qd = np.where(np.isnan(c.dynamic_pressure_drag_mps2), np.inf, c.dynamic_pressure_drag_mps2)
    nd = np.where(np.isnan(c.load_factor_drag_mps2), np.inf, c.load_factor_drag_mps2)
    stacked_d = np.vstack([hf, qd, nd])
    stacked_h = np.vstack([c.heat_flux_altitude_m, c.dynamic_pressure_altitude_m, c.load_factor_altitude_m])
    which = np.argmin(stacked_d, axis=0)
    upper = stacked_d[which, np.arange(len(vs))]
    upper_h = stacked_h[which, np.arange(len(vs))]
    upper_h = np.where(np.isfinite(upper), upper_h, 0.0)
    ceiling = np.array([rotating_earth_ceiling_drag_mps2(drag_model, v, eastward_factor, latitude_rad) for v in vs])
    return GuidanceCorridor(vs, upper, upper_h, hf, np.minimum(qd, nd), ceiling, eastward_factor)
