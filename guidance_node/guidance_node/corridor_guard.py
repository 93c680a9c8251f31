"""The corridor guard: a drag reference capped so that a dive onto the upper limit is pulled out in time.

A drag tracker reaches a reference near the corridor's upper limit (heat flux, dynamic pressure, load factor)
with the sink rate it needed to climb the profile; where the profile flattens (the end of the heat-flux peak)
the drag goes on rising while the lift turns the descent, and overshoots. The guard looks ``horizon_s`` ahead
along the present motion and caps the reference by what that motion would add::

    D_ref <= D_up(V + dV/dt tau) - margin - max(dD/dt, 0) tau

with the drag rate of an exponential atmosphere at constant drag coefficient (Vinh, *Hypersonic and Planetary
Entry Flight Mechanics*, ch. 2: ``D = rho V^2 S CD / 2m``, ``d ln rho / dh = -1/Hs``)::

    dD/dt = D (-hdot / Hs + 2 Vdot / V),   hdot = V sin(gamma),   Vdot = -D - g sin(gamma).

The cap leaves a reference that follows a rising limit untouched (the limit ahead rises with the drag) and acts
only on a drag rising faster than the limit it approaches.
"""
from __future__ import annotations

import math

from reentry_common.atmosphere import US76Atmosphere

__all__ = ["scale_height_m", "speed_rate_mps2", "drag_rate_mps3", "drag_reference_cap_mps2"]

_SCALE_HEIGHT_STEP_M = 1000.0


def scale_height_m(atmosphere: US76Atmosphere, altitude_m: float) -> float:
    """Local density scale height ``Hs = -dh / d ln(rho)`` [m], central difference over 1 km."""
    half = 0.5 * _SCALE_HEIGHT_STEP_M
    rho_low, _ = atmosphere.density_and_speed_of_sound(altitude_m - half)
    rho_high, _ = atmosphere.density_and_speed_of_sound(altitude_m + half)
    return _SCALE_HEIGHT_STEP_M / math.log(rho_low / rho_high)


def speed_rate_mps2(drag_mps2: float, flight_path_angle_rad: float, gravity_mps2: float) -> float:
    """``dV/dt = -D - g sin(gamma)`` [m/s^2] (module docstring)."""
    return -drag_mps2 - gravity_mps2 * math.sin(flight_path_angle_rad)


def drag_rate_mps3(drag_mps2: float, speed_mps: float, flight_path_angle_rad: float, scale_height: float,
                   gravity_mps2: float) -> float:
    """``dD/dt`` [m/s^3] of the present motion (module docstring)."""
    speed_rate = speed_rate_mps2(drag_mps2, flight_path_angle_rad, gravity_mps2)
    return drag_mps2 * (-speed_mps * math.sin(flight_path_angle_rad) / scale_height + 2.0 * speed_rate / speed_mps)


def drag_reference_cap_mps2(upper_drag_ahead_mps2: float, margin_mps2: float, drag_rate: float,
                            horizon_s: float) -> float:
    """The largest drag reference the guard lets through: the upper limit at the speed ``horizon_s`` ahead, less
    the margin and less the drag the present motion adds in that time (never less for a falling drag; never below
    zero)."""
    return max(0.0, upper_drag_ahead_mps2 - margin_mps2 - max(drag_rate, 0.0) * horizon_s)
