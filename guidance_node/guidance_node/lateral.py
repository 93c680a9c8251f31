"""Lateral guidance: the sign of the bank from the heading error, with bank reversals.

The thesis has no lateral logic beyond "bank angle reversals" (L251-L252, design note 2.10). This
is the Shuttle's (Harpold & Graves 1979; notes): the azimuth error to the target
``dpsi = psi - bearing(target)`` (wrapped to +-pi) is kept inside a deadband ``Y(V)``. When
``|dpsi| > Y(V)`` and the current sign turns the vehicle further away (a positive bank turns
right, so "away" is ``sign * dpsi > 0``), the sign reverses: ``sign = -sign(dpsi)``. The
reversal itself goes through the controller's bank rate limiter, which takes the bank through
wings level.

The deadband is linear in speed between two points and held outside them, wide at high speed
where cross-range capability is large and narrow at the end (the Shuttle's 17.5 deg narrowing to
10 deg, tightened for the IXV's lower L/D). Reversals are inhibited below a minimum speed.
"""
from __future__ import annotations

import math

from reentry_common.earth import initial_bearing_rad

from .parameters import GuidanceParameters

__all__ = ["heading_error_rad", "heading_deadband_rad", "LateralGuidance"]


def heading_error_rad(latitude_rad: float, longitude_rad: float, heading_rad: float,
                      target_latitude_rad: float, target_longitude_rad: float) -> float:
    """``psi - bearing to target`` wrapped to [-pi, pi) (positive: heading right of the target)."""
    bearing = initial_bearing_rad(latitude_rad, longitude_rad, target_latitude_rad, target_longitude_rad)
    return (heading_rad - bearing + math.pi) % (2.0 * math.pi) - math.pi


def heading_deadband_rad(speed_mps: float, params: GuidanceParameters) -> float:
    """Deadband ``Y(V)``: linear between the low- and high-speed points, held outside them."""
    v_lo, v_hi = params.lateral_deadband_low_speed_mps, params.lateral_deadband_high_speed_mps
    y_lo, y_hi = params.lateral_deadband_low_speed_deg, params.lateral_deadband_high_speed_deg
    f = min(1.0, max(0.0, (speed_mps - v_lo) / (v_hi - v_lo)))
    return math.radians(y_lo + f * (y_hi - y_lo))


class LateralGuidance:
    """Bank-sign logic with reversals; ``sign`` is +1 (bank right) or -1 (bank left)."""

    def __init__(self, params: GuidanceParameters):
        self.params = params
        self.sign: float | None = None
        self.reversals = 0

    def update(self, speed_mps: float, heading_error: float) -> tuple[float, bool]:
        """Return (sign, reversed this step). The first call picks the sign that reduces the error."""
        if self.sign is None:
            self.sign = -1.0 if heading_error > 0.0 else 1.0
            return self.sign, False
        deadband = heading_deadband_rad(speed_mps, self.params)
        if (speed_mps >= self.params.lateral_reversal_min_speed_mps and abs(heading_error) > deadband
                and self.sign * heading_error > 0.0):
            self.sign = -self.sign
            self.reversals += 1
            return self.sign, True
        return self.sign, False
