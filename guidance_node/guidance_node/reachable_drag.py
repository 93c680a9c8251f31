"""The reachable drag: the most drag the vehicle can build as its speed falls, from its state now (thesis 4.5,
"limit curves", L3097-L3127, Figs. 89-90).

A vehicle below a rising reference closes the gap fastest with no vertical lift, at the largest bank the
controller commands (90 deg: ``L cos(bank) = 0``). Its drag then follows one curve D_max(V) until it meets the
upper limitation; a reference above that curve cannot be flown, whatever the bank, and a range prediction that
assumes it is flown is optimistic: the correction keeps raising a profile the vehicle cannot reach and knows
too late (the spline profile's near band edge, docs/guidance_control.md). The thesis saves the curve from a
ground simulation that flies the upper limitation and lets the profile translate only along it; here it is
integrated on board once, at the hand-over, from the navigated state.

Longitudinal point-mass equations over a spherical rotating Earth (Vinh, Busemann & Culp 1980, eqs. 2-57 with
the bank's vertical lift term; the Coriolis and centripetal terms as in the corridor's ceiling,
``rotating_earth_effective_gravity_mps2``, held at the hand-over's latitude and heading)::

    dh/dt = V sin(gamma)
    dV/dt = -D(V, h) - g sin(gamma)
    dgamma/dt = (L cos(bank) - (g_eff - V^2 / r) cos(gamma)) / V,    L = D C_L / C_D

integrated with the classical fourth-order Runge-Kutta method.
"""
from __future__ import annotations

import math
from typing import Callable

import numpy as np

from reentry_common.earth import WGS84
from reentry_common.flight_quantities import rotating_earth_effective_gravity_mps2

from .drag_model import DragModel

__all__ = ["reachable_drag"]


def _rates(drag_model: DragModel, cos_bank: float, eastward: float, latitude: float):
    """The state rates and the drag at (h, V, gamma): one atmosphere and one aerodynamic lookup per call."""
    mu, re, w = WGS84.mu_m3ps2, WGS84.equatorial_radius_m, WGS84.rotation_rate_rps
    drag_and_lift_to_drag = drag_model.drag_and_lift_to_drag

    def f(h: float, v: float, gamma: float) -> tuple[float, float, float, float]:
        r = re + h
        g = mu / (r * r)
        d, lift_to_drag = drag_and_lift_to_drag(v, h)
        g_eff = rotating_earth_effective_gravity_mps2(g, v, r, eastward, latitude, w)
        sg, cg = math.sin(gamma), math.cos(gamma)
        return v * sg, -d - g * sg, (d * lift_to_drag * cos_bank - (g_eff - v * v / r) * cg) / v, d

    return f


def reachable_drag(drag_model: DragModel, altitude_m: float, speed_mps: float, flight_path_angle_rad: float,
                   latitude_rad: float, heading_rad: float, bank_rad: float, upper_at: Callable[[float], float],
                   end_speed_mps: float, step_s: float = 8.0,
                   max_time_s: float = 900.0) -> tuple[np.ndarray, np.ndarray]:
    """(speeds, drags), speeds descending from ``speed_mps``: the drag of the flight at constant ``bank_rad``
    from this state until it reaches ``upper_at(V)`` (the upper limitation: there the curve ends, on it), the
    speed falls to ``end_speed_mps`` or ``max_time_s`` passes (module docstring)."""
    f = _rates(drag_model, math.cos(bank_rad), math.cos(latitude_rad) * math.sin(heading_rad), latitude_rad)
    h, v, gam = altitude_m, speed_mps, flight_path_angle_rad
    dt = step_s
    k1 = f(h, v, gam)
    speeds, drags = [v], [k1[3]]
    t = 0.0
    while t < max_time_s and v > end_speed_mps:
        k2 = f(h + 0.5 * dt * k1[0], v + 0.5 * dt * k1[1], gam + 0.5 * dt * k1[2])
        k3 = f(h + 0.5 * dt * k2[0], v + 0.5 * dt * k2[1], gam + 0.5 * dt * k2[2])
        k4 = f(h + dt * k3[0], v + dt * k3[1], gam + dt * k3[2])
        h += dt / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
        v += dt / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
        gam += dt / 6.0 * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2])
        t += dt
        k1 = f(h, v, gam)  # the next step's first stage, and the drag here
        d = k1[3]
        if not v < speeds[-1]:  # the speed no longer falls (a skip): the curve ends
            break
        up = upper_at(v)
        if d >= up:  # met the upper limitation: the last point on it
            speeds.append(v)
            drags.append(up)
            break
        speeds.append(v)
        drags.append(d)
    return np.asarray(speeds), np.asarray(drags)
