"""Flight quantities of entry: dynamic pressure, drag, load factor, heat flux, ceiling.

Scalar, unit-free kernels (SI in, SI out). Each cites the equation it evaluates.
"""
from __future__ import annotations

import bisect
import math

from .earth import STANDARD_GRAVITY_MPS2

__all__ = [
    "dynamic_pressure_pa",
    "aero_accelerations_mps2",
    "load_factor_g",
    "convective_heat_flux_wpm2",
    "radiative_heat_flux_wpm2",
    "equilibrium_glide_ceiling_drag_mps2",
    "DKR_REFERENCE_HEAT_FLUX_WPM2",
]

# Detra-Kemp-Riddell in the form of the references note:
#   q = 1.1035e8 / sqrt(Rn) * sqrt(rho / rho0) * (V / Vc)^3.15   [W/m^2, Rn in m]
# with rho0 = 1.225 kg/m^3 and Vc = 7924.8 m/s (26000 ft/s, circular speed).
# Equivalent to q = k sqrt(rho/Rn) V^3.15 with k = 5.16e-5 SI (DKR/Sutton-Graves form).
DKR_REFERENCE_HEAT_FLUX_WPM2 = 1.1035e8
DKR_REFERENCE_DENSITY_KGPM3 = 1.225
DKR_REFERENCE_SPEED_MPS = 7924.8
DKR_SPEED_EXPONENT = 3.15


def dynamic_pressure_pa(density_kgpm3: float, speed_mps: float) -> float:
    """q = rho V^2 / 2 (thesis eq. 3), with the air-relative speed."""
    return 0.5 * density_kgpm3 * speed_mps * speed_mps


def aero_accelerations_mps2(
    dynamic_pressure: float, cl: float, cd: float, reference_area_m2: float, mass_kg: float
) -> tuple[float, float]:
    """Lift and drag accelerations L/m = q S CL / m, D/m = q S CD / m [m/s^2]."""
    k = dynamic_pressure * reference_area_m2 / mass_kg
    return k * cl, k * cd


def load_factor_g(lift_mps2: float, drag_mps2: float) -> float:
    """Aerodynamic load factor n = sqrt(L^2 + D^2) / (m g0) (thesis eq. 4), in g."""
    return math.hypot(lift_mps2, drag_mps2) / STANDARD_GRAVITY_MPS2


def convective_heat_flux_wpm2(density_kgpm3: float, speed_mps: float, nose_radius_m: float) -> float:
    """Stagnation-point convective heat flux, Detra-Kemp-Riddell form (thesis eq. 2) [W/m^2].

    ``q = 1.1035e8 / sqrt(Rn) * sqrt(rho / 1.225) * (V / 7924.8)^3.15``
    (Detra, Kemp & Riddell, Jet Propulsion 27, 1957; SI form of the references note).
    """
    return (
        DKR_REFERENCE_HEAT_FLUX_WPM2
        / math.sqrt(nose_radius_m)
        * math.sqrt(density_kgpm3 / DKR_REFERENCE_DENSITY_KGPM3)
        * (speed_mps / DKR_REFERENCE_SPEED_MPS) ** DKR_SPEED_EXPONENT
    )


# Tauber & Sutton, "Stagnation-point radiative heating relations for Earth and Mars
# entries", J. Spacecraft Rockets 28(1), 1991, Table 2 (Earth): f(V) [-] for V [m/s].
_TS_SPEED_MPS = [9000, 9250, 9500, 9750, 10000, 10250, 10500, 10750, 11000,
                 11500, 12000, 12500, 13000, 13500, 14000, 14500, 15000, 15500, 16000]
_TS_F = [1.5, 4.3, 9.7, 19.5, 35.0, 55.0, 81.0, 115.0, 151.0,
         238.0, 359.0, 495.0, 660.0, 850.0, 1065.0, 1313.0, 1550.0, 1780.0, 2040.0]


def radiative_heat_flux_wpm2(density_kgpm3: float, speed_mps: float, nose_radius_m: float) -> float:
    """Stagnation-point radiative heat flux, Tauber-Sutton correlation for Earth [W/m^2].

    ``q_r = C Rn^a rho^b f(V)`` in W/cm^2 with C = 4.736e4, b = 1.22,
    a = min(1.072e6 V^-1.88 rho^-0.325, 1; 0.6 for 1 <= Rn < 2 m; 0.5 for 2 <= Rn <= 3 m).
    Zero below 9 km/s, where the correlation starts and radiation is negligible;
    f(V) is interpolated linearly and held at its last value above 16 km/s.
    """
    if speed_mps < _TS_SPEED_MPS[0] or density_kgpm3 <= 0.0:
        return 0.0
    if speed_mps >= _TS_SPEED_MPS[-1]:
        f = _TS_F[-1]
    else:
        i = bisect.bisect_right(_TS_SPEED_MPS, speed_mps) - 1
        u = (speed_mps - _TS_SPEED_MPS[i]) / (_TS_SPEED_MPS[i + 1] - _TS_SPEED_MPS[i])
        f = _TS_F[i] + u * (_TS_F[i + 1] - _TS_F[i])
    a = min(1.072e6 * speed_mps ** -1.88 * density_kgpm3 ** -0.325, 1.0)
    if 1.0 <= nose_radius_m < 2.0:
        a = min(a, 0.6)
    elif 2.0 <= nose_radius_m <= 3.0:
        a = min(a, 0.5)
    return 4.736e4 * nose_radius_m ** a * density_kgpm3 ** 1.22 * f * 1.0e4


def equilibrium_glide_ceiling_drag_mps2(
    gravity_mps2: float, speed_mps: float, radius_m: float, lift_to_drag: float
) -> float:
    """Drag on the equilibrium-glide ceiling (thesis eq. 1, gamma = 0, bank = 0).

    Lift balances gravity less the centrifugal term: L = g - V^2 / r, so
    ``D_ceiling = g (1 - V^2 / (g r)) / (L/D)`` [m/s^2] (references note).
    Below this drag the vehicle cannot hold its flight-path angle even with
    full lift up, so no lift is left for control.
    """
    return gravity_mps2 * (1.0 - speed_mps * speed_mps / (gravity_mps2 * radius_m)) / lift_to_drag


def rotating_earth_effective_gravity_mps2(
    gravity_mps2: float, speed_mps: float, radius_m: float, eastward_factor: float, latitude_rad: float,
    rotation_rate_rps: float,
) -> float:
    """Gravity less the Coriolis and centripetal terms of horizontal flight over a rotating Earth.

    Vinh, Busemann & Culp, *Hypersonic and Planetary Entry Flight Mechanics* (1980), eq. 2-57 with
    gamma = 0: the radial balance of horizontal flight with Earth-relative speed V is
    ``L cos(bank) = g - V^2/r - 2 w V cos(phi) sin(psi) - w^2 r cos^2(phi)``, so
    ``equilibrium_glide_ceiling_drag_mps2(g_eff, V, r, L/D)`` with this ``g_eff`` is the ceiling on
    the rotating Earth. ``eastward_factor`` is ``cos(phi) sin(psi)`` (psi: heading from north),
    ``phi`` the (geocentric) latitude.
    """
    w = rotation_rate_rps
    return gravity_mps2 - 2.0 * w * speed_mps * eastward_factor - w * w * radius_m * math.cos(latitude_rad) ** 2

