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
10 deg, tightened for the IXV's lower L/D). A cross-range deadband, linear in speed too, can narrow with
the sensed L/D (:func:`crossrange_deadband_m`). Reversals are inhibited below a minimum speed and after
``lateral_reversals_max`` of them.
"""
from __future__ import annotations

import math

from reentry_common.earth import initial_bearing_rad

from .parameters import GuidanceParameters

__all__ = ["heading_error_rad", "heading_deadband_rad", "crossrange_at_target_m", "crossrange_deadband_m",
           "LateralGuidance"]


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


def crossrange_at_target_m(range_to_go_m: float, heading_error: float, radius_m: float = 6_378_137.0) -> float:
    """The cross-range from the target of the great circle flown with this heading error, at the target's
    along-track distance: ``R asin(sin(d / R) sin(dpsi))`` (spherical right triangle); signed like ``dpsi``."""
    return radius_m * math.asin(math.sin(range_to_go_m / radius_m) * math.sin(heading_error))


_LIFT_SCALE_MIN = 0.3  # the cross-range deadband narrows with the sensed L/D to at most this fraction


def crossrange_deadband_m(speed_mps: float, params: GuidanceParameters, lift_to_drag_ratio: float = 1.0) -> float:
    """Cross-range deadband ``X(V)``: linear between the low- and high-speed points, held outside; 0: off.

    With ``lateral_crossrange_deadband_lift_gain`` k > 0 and a sensed-over-modelled lift-to-drag ratio r < 1 it
    is scaled by ``1 - k (1 - r)``, within [0.3, 1]: a vehicle with less L/D than the guidance knows holds its
    drag with its lift nearer the vertical, so it can remove less cross-range after its last reversal."""
    v_lo, v_hi = params.lateral_deadband_low_speed_mps, params.lateral_deadband_high_speed_mps
    x_lo, x_hi = params.lateral_crossrange_deadband_low_speed_km, params.lateral_crossrange_deadband_high_speed_km
    f = min(1.0, max(0.0, (speed_mps - v_lo) / (v_hi - v_lo)))
    scale = min(1.0, max(_LIFT_SCALE_MIN, 1.0 - params.lateral_crossrange_deadband_lift_gain
                         * (1.0 - lift_to_drag_ratio)))
    return 1000.0 * (x_lo + f * (x_hi - x_lo)) * scale


class LateralGuidance:
    """Bank-sign logic with reversals; ``sign`` is +1 (bank right) or -1 (bank left)."""

    def __init__(self, params: GuidanceParameters):
        self.params = params
        self.sign: float | None = None
        self.reversals = 0

    def _outside(self, speed_mps: float, heading_error: float, range_to_go_m: float | None,
                 lift_to_drag_ratio: float) -> bool:
        if abs(heading_error) > heading_deadband_rad(speed_mps, self.params):
            return True
        x = crossrange_deadband_m(speed_mps, self.params, lift_to_drag_ratio)
        return range_to_go_m is not None and x > 0.0 and abs(crossrange_at_target_m(range_to_go_m, heading_error)) > x

    def update(self, speed_mps: float, heading_error: float, range_to_go_m: float | None = None,
               lift_to_drag_ratio: float = 1.0) -> tuple[float, bool]:
        """Return (sign, reversed this step). The first call picks the sign that reduces the error. With a
        cross-range deadband (and ``range_to_go_m``) a reversal is also due when the cross-range the heading
        error would leave at the target is beyond it (the deadband narrowed by the sensed L/D ratio,
        :func:`crossrange_deadband_m`)."""
        if self.sign is None:
            self.sign = -1.0 if heading_error > 0.0 else 1.0
            return self.sign, False
        if (self.reversals < self.params.lateral_reversals_max
                and speed_mps >= self.params.lateral_reversal_min_speed_mps and self.sign * heading_error > 0.0
                and self._outside(speed_mps, heading_error, range_to_go_m, lift_to_drag_ratio)):
            self.sign = -self.sign
            self.reversals += 1
            return self.sign, True
        return self.sign, False
