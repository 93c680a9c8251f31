"""The re-entry corridor in the drag-velocity and altitude-velocity planes (thesis 1.2).

For each Earth-relative velocity the corridor holds, for every path limit of
the vehicle, the altitude and the drag acceleration at which that limit is
met exactly on the vehicle's angle-of-attack schedule:

* heat flux: ``q_max = q_DKR(rho, V)`` gives the density, hence the altitude;
* dynamic pressure: ``rho = 2 q_max / V^2``;
* load factor: ``n_max g0 = q S sqrt(CL^2 + CD^2) / m``;
* equilibrium-glide ceiling: ``D = g (1 - V^2/(g r)) / (L/D)`` (the lower bound).

The drag follows as ``D = q S CD / m``. Because CD and CL depend on the Mach
number, which depends on the altitude, the load-factor and ceiling
boundaries are found by fixed-point iteration on the altitude. Gravity and
radius are those of a sphere of the equatorial radius (``g = mu / r^2``),
as in the thesis' ceiling formula. The corridor is flight-software data: it
uses only the vehicle model and the standard atmosphere, no plant state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .atmosphere import US76Atmosphere, us76
from .earth import STANDARD_GRAVITY_MPS2, WGS84, EarthModel
from .flight_quantities import (
    DKR_REFERENCE_DENSITY_KGPM3,
    DKR_REFERENCE_HEAT_FLUX_WPM2,
    DKR_REFERENCE_SPEED_MPS,
    DKR_SPEED_EXPONENT,
    equilibrium_glide_ceiling_drag_mps2,
)
from .vehicle import Vehicle

__all__ = ["Corridor", "compute_corridor"]

_FIXED_POINT_ITERATIONS = 8


@dataclass(frozen=True)
class Corridor:
    """Corridor boundaries on an ascending velocity grid (arrays of one length; NaN = no boundary).

    Drag in m/s^2, altitude in m, velocity in m/s (Earth-relative).
    """

    velocity_mps: np.ndarray
    heat_flux_drag_mps2: np.ndarray
    heat_flux_altitude_m: np.ndarray
    dynamic_pressure_drag_mps2: np.ndarray
    dynamic_pressure_altitude_m: np.ndarray
    load_factor_drag_mps2: np.ndarray
    load_factor_altitude_m: np.ndarray
    ceiling_drag_mps2: np.ndarray
    ceiling_altitude_m: np.ndarray

    @property
    def upper_drag_mps2(self) -> np.ndarray:
        """The tightest path limit at each velocity: min(heat flux, dynamic pressure, load factor)."""
        stacked = np.vstack([self.heat_flux_drag_mps2, self.dynamic_pressure_drag_mps2, self.load_factor_drag_mps2])
        stacked = np.where(np.isnan(stacked), np.inf, stacked)
        return stacked.min(axis=0)

    def upper_drag_at(self, velocity_mps: float) -> float:
        return float(np.interp(velocity_mps, self.velocity_mps, self.upper_drag_mps2))

    def ceiling_drag_at(self, velocity_mps: float) -> float:
        return float(np.interp(velocity_mps, self.velocity_mps, self.ceiling_drag_mps2))


def _drag_at_density(vehicle: Vehicle, atmosphere: US76Atmosphere, rho: float, v: float) -> tuple[float, float]:
    """(drag [m/s^2], altitude [m]) at this density and velocity on the schedule."""
    h = float(atmosphere.altitude_of_density(rho))
    mach = v / atmosphere(h).speed_of_sound_mps
    _, _, cd = vehicle.aero_coefficients(mach)
    return 0.5 * rho * v * v * vehicle.reference_area_m2 * cd / vehicle.mass_kg, h


def compute_corridor(
    vehicle: Vehicle,
    velocity_mps,
    atmosphere: US76Atmosphere | None = None,
    earth: EarthModel = WGS84,
) -> Corridor:
    """Evaluate every boundary of the vehicle's corridor at the given velocities (sorted ascending)."""
    atm = atmosphere if atmosphere is not None else us76()
    lim = vehicle.limits
    s_over_m = vehicle.reference_area_m2 / vehicle.mass_kg
    vs = np.unique(np.asarray(velocity_mps, dtype=float))  # ascending, as interpolation needs
    out = {k: np.full(vs.shape, np.nan) for k in ("hq", "hh", "qq", "qh", "nq", "nh", "cq", "ch")}
    for i, v in enumerate(vs):
        if math.isfinite(lim.heat_flux_wpm2):
            # Invert the DKR heat flux for the density.
            k = (
                DKR_REFERENCE_HEAT_FLUX_WPM2
                / math.sqrt(vehicle.nose_radius_m)
                * (v / DKR_REFERENCE_SPEED_MPS) ** DKR_SPEED_EXPONENT
            )
            rho = DKR_REFERENCE_DENSITY_KGPM3 * (lim.heat_flux_wpm2 / k) ** 2
            out["hq"][i], out["hh"][i] = _drag_at_density(vehicle, atm, rho, v)
        if math.isfinite(lim.dynamic_pressure_pa):
            out["qq"][i], out["qh"][i] = _drag_at_density(vehicle, atm, 2.0 * lim.dynamic_pressure_pa / (v * v), v)
        if math.isfinite(lim.load_factor_g):
            h = 40_000.0
            for _ in range(_FIXED_POINT_ITERATIONS):
                _, cl, cd = vehicle.aero_coefficients(v / atm(h).speed_of_sound_mps)
                q = lim.load_factor_g * STANDARD_GRAVITY_MPS2 / (s_over_m * math.hypot(cl, cd))
                rho = 2.0 * q / (v * v)
                h = float(atm.altitude_of_density(rho))
            out["nq"][i], out["nh"][i] = q * s_over_m * cd, h
        h = 60_000.0
        drag = math.nan
        for _ in range(_FIXED_POINT_ITERATIONS):
            r, g = earth.spherical_gravity(h)
            _, cl, cd = vehicle.aero_coefficients(v / atm(h).speed_of_sound_mps)
            drag = equilibrium_glide_ceiling_drag_mps2(g, v, r, cl / cd)
            if drag <= 0.0:  # faster than circular: no ceiling
                drag = math.nan
                break
            rho = 2.0 * drag / (v * v * s_over_m * cd)
            h = float(atm.altitude_of_density(rho))
        if math.isfinite(drag):
            out["cq"][i], out["ch"][i] = drag, h
    return Corridor(
        velocity_mps=vs,
        heat_flux_drag_mps2=out["hq"],
        heat_flux_altitude_m=out["hh"],
        dynamic_pressure_drag_mps2=out["qq"],
        dynamic_pressure_altitude_m=out["qh"],
        load_factor_drag_mps2=out["nq"],
        load_factor_altitude_m=out["nh"],
        ceiling_drag_mps2=out["cq"],
        ceiling_altitude_m=out["ch"],
    )
