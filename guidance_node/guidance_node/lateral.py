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
the sensed L/D (:func:`crossrange_deadband_m`). Below the high-speed point both deadbands can narrow with the
sensed lateral authority ``|L sin(bank)| / L`` (:func:`authority_scale`): a vehicle holding its drag with the
lift near the vertical turns slowly, so the heading error it can take back after its last reversal is small.
Reversals are inhibited below a minimum speed and after ``lateral_reversals_max`` of them.
"""
from __future__ import annotations

import math

from reentry_common.earth import initial_bearing_rad

from .parameters import GuidanceParameters

__all__ = ["heading_error_rad", "heading_deadband_rad", "crossrange_at_target_m", "crossrange_deadband_m",
           "authority_scale", "LateralGuidance"]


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


_AUTHORITY_SCALE_MIN = 0.4  # the deadbands narrow with the lateral authority to at most this fraction


def authority_scale(speed_mps: float, params: GuidanceParameters, lateral_authority: float) -> float:
    """The deadbands' factor for the sensed lateral authority ``a = |L sin(bank)| / L``: ``a / a_ref`` within
    [0.4, 1] below ``lateral_deadband_high_speed_mps`` (``a_ref``: ``lateral_authority_reference``; 0: off), 1 above.

    After a reversal at heading error ``dpsi`` the vehicle turns back at ``L sin(bank) / V``; the bearing to the
    target turns meanwhile at ``V sin(dpsi) / d`` (range to go ``d``), faster as d shrinks, so a vehicle banking
    little can only take back a small error late in the flight."""
    ref = params.lateral_authority_reference
    if ref <= 0.0 or speed_mps >= params.lateral_deadband_high_speed_mps or not math.isfinite(lateral_authority):
        return 1.0
    return min(1.0, max(_AUTHORITY_SCALE_MIN, lateral_authority / ref))


class LateralGuidance:
    """Bank-sign logic with reversals; ``sign`` is +1 (bank right) or -1 (bank left)."""

    def __init__(self, params: GuidanceParameters):
        self.params = params
        self.sign: float | None = None
        self.reversals = 0

    def heading_deadband_rad(self, speed_mps: float, lateral_authority: float = math.nan) -> float:
        """The heading deadband in force: ``Y(V)`` narrowed by the sensed lateral authority."""
        return authority_scale(speed_mps, self.params, lateral_authority) * heading_deadband_rad(speed_mps, self.params)

    def _outside(self, speed_mps: float, heading_error: float, range_to_go_m: float | None,
                 lift_to_drag_ratio: float, lateral_authority: float) -> bool:
        if abs(heading_error) > self.heading_deadband_rad(speed_mps, lateral_authority):
            return True
        x = authority_scale(speed_mps, self.params, lateral_authority) * crossrange_deadband_m(
            speed_mps, self.params, lift_to_drag_ratio)
        return range_to_go_m is not None and x > 0.0 and abs(crossrange_at_target_m(range_to_go_m, heading_error)) > x

    def update(self, speed_mps: float, heading_error: float, range_to_go_m: float | None = None,
               lift_to_drag_ratio: float = 1.0, lateral_authority: float = math.nan) -> tuple[float, bool]:
        """Return (sign, reversed this step). The first call picks the sign that reduces the error. With a
        cross-range deadband (and ``range_to_go_m``) a reversal is also due when the cross-range the heading
        error would leave at the target is beyond it (the deadband narrowed by the sensed L/D ratio,
        :func:`crossrange_deadband_m`). Both deadbands narrow with the sensed lateral authority
        (:func:`authority_scale`; NaN: not sensed, no narrowing)."""
        if self.sign is None:
            self.sign = -1.0 if heading_error > 0.0 else 1.0
            return self.sign, False
        if (self.reversals < self.params.lateral_reversals_max
                and speed_mps >= self.params.lateral_reversal_min_speed_mps and self.sign * heading_error > 0.0
                and self._outside(speed_mps, heading_error, range_to_go_m, lift_to_drag_ratio, lateral_authority)):
            self.sign = -self.sign
            self.reversals += 1
            return self.sign, True
        return self.sign, False
