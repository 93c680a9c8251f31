"""Entry guidance: pre-entry, then a reference drag profile with range correction; lateral sign.

One call of :meth:`EntryGuidance.update` per guidance step (1 Hz) with the navigation state
returns the drag reference and the bank sign for the controller, or, in pre-entry, the bank
to hold. What every profile shares lives here: the pre-entry phase (constant bank sigma0 until
q >= 478.8 Pa, thesis 3.1), the range to go (great circle to the target, thesis eq. 76; the
longitudinal guidance aims ``range_aim_offset_km`` short of it, an offset the pre-flight plan
measures by flying the closed loop on the ground: :mod:`reentry_sil.planning.pre_entry`) and the
lateral logic (:mod:`guidance_node.lateral`). The profile itself (its phases after pre-entry, its
range prediction and correction) is one implementation of
:class:`~guidance_node.profile_law.ProfileLaw`, picked by the parameter ``profile``:

* ``shuttle``: :class:`~guidance_node.shuttle_profile.ShuttleProfileLaw` (thesis ch. 3);
* ``spline``: :class:`~guidance_node.spline_profile.SplineProfileLaw` (thesis ch. 4), in the
  mode ``spline_mode``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from reentry_common.earth import STANDARD_GRAVITY_MPS2, WGS84, great_circle_range_m
from reentry_common.topics import GuidancePhase

from .corridor_guard import drag_rate_mps3, drag_reference_cap_mps2, scale_height_m, speed_rate_mps2
from .drag_model import specific_energy_jpkg
from .guidance_model import GuidanceModel, GuidanceTarget, build_guidance_model
from .lateral import LateralGuidance, heading_error_rad
from .navigation_state import NavigationState
from .parameters import GuidanceParameters
from .profile_law import ProfileLaw

__all__ = ["Phase", "GuidanceTarget", "GuidanceModel", "build_guidance_model", "GuidanceOutput", "EntryGuidance",
           "make_profile_law"]


Phase = GuidancePhase  # the phases of the topic contract
_RATIO_MIN_DRAG_MPS2 = 0.5  # the drag ratio is measured only above this sensed and modelled drag
_RATIO_MAX = 1.3  # and kept within [1/1.3, 1.3]


class GuidanceOutput(NamedTuple):
    """Guidance command and telemetry of one step (SI, radians)."""

    phase: GuidancePhase
    drag_reference_mps2: float
    bank_sign: float
    hold_bank_rad: float  # pre-entry: the bank magnitude to hold; else NaN (close the drag loop)
    range_to_go_m: float
    predicted_range_m: float
    range_error_m: float  # R_togo - aim offset - R_pred before this step's correction
    heading_error_rad: float
    heading_deadband_rad: float
    reversal: bool
    profile: object  # the profile law's current profile (immutable snapshot)
    profile_status: tuple[tuple[str, float], ...] = ()  # its /guidance/status values


def pre_entry_over(nav: NavigationState, params: GuidanceParameters) -> bool:
    """Whether pre-entry ends at this step: at the pre-entry dynamic pressure (thesis 3.1, L1483), or as soon
    as the vehicle climbs (flight-path angle >= ``pre_entry_climb_exit_flight_path_angle_deg``, 0 deg with the
    Shuttle-style profile, -0.3 deg with the spline one: about to pull out) with a sensed drag of at least
    ``pre_entry_climb_exit_drag_mps2``. Without the second rule a vehicle with more lift, or flying a denser
    atmosphere, than the onboard models pulls out above the altitude where the onboard q reaches its threshold,
    holds the constant bank through the climb and skips (landing hundreds of km long); handing over at the
    pull-out lets the drag loop bank it down onto the profile."""
    if nav.dynamic_pressure_pa >= params.pre_entry_end_dynamic_pressure_pa:
        return True
    return (nav.flight_path_angle_rad >= math.radians(params.pre_entry_climb_exit_flight_path_angle_deg)
            and nav.drag_mps2 >= params.pre_entry_climb_exit_drag_mps2)


def _first_order(filtered: float, last_time_s: float | None, value: float, time_s: float, tau_s: float) -> float:
    """``value`` through a first-order filter of time constant ``tau_s`` stepped from ``last_time_s`` (None: the
    first measurement starts the filter at it)."""
    if last_time_s is None:
        return value
    return filtered + (value - filtered) * min(1.0, max(0.0, time_s - last_time_s) / tau_s)


def _low_pass(filtered: float, last_time_s: float | None, ratio: float, time_s: float, tau_s: float) -> float:
    """A sensed-over-modelled ratio, kept within [1/1.3, 1.3], through :func:`_first_order`."""
    return _first_order(filtered, last_time_s, min(_RATIO_MAX, max(1.0 / _RATIO_MAX, ratio)), time_s, tau_s)


def make_profile_law(params: GuidanceParameters, model: GuidanceModel, target: GuidanceTarget) -> ProfileLaw:
    """The profile named by ``params.profile``."""
    if params.profile == "spline":
        from .spline_profile import SplineProfileLaw

        return SplineProfileLaw(params, model, target)
    from .shuttle_profile import ShuttleProfileLaw

    return ShuttleProfileLaw(params, model, target)


class EntryGuidance:
    """Entry guidance: shared pre-entry and lateral logic around one :class:`ProfileLaw`.

    Parameters
    ----------
    params : guidance parameters.
    model : drag model and corridor (:func:`build_guidance_model`).
    target : target point and terminal condition.
    pre_entry_bank_rad : bank magnitude held in pre-entry (the pre-flight sweep's choice);
        ``None`` takes ``params.pre_entry_bank_deg``.
    """

    def __init__(
        self,
        params: GuidanceParameters,
        model: GuidanceModel,
        target: GuidanceTarget,
        pre_entry_bank_rad: float | None = None,
    ):
        self.params = params
        self.model = model
        self.target = target
        self.pre_entry_bank_rad = params.pre_entry_bank_rad if pre_entry_bank_rad is None else pre_entry_bank_rad
        self.phase = Phase.PRE_ENTRY
        self.law = make_profile_law(params, model, target)
        self.shared_params = self.law.shared_parameters(params)  # pre-entry's end, lateral logic
        self.lateral = LateralGuidance(self.shared_params)
        self._aim_offset_m = 1000.0 * params.range_aim_offset_km  # the plan's: aim short (+) or beyond (-)
        self.drag_ratio = 1.0  # sensed over modelled drag, low-pass filtered after pre-entry
        self._ratio_time_s: float | None = None  # the time of its last update
        self._terminal_drag: float | None = None  # the nominal terminal drag, kept at the first step after pre-entry
        self.lift_to_drag_ratio = 1.0  # sensed over modelled L/D, low-pass filtered after pre-entry
        self._lift_ratio_time_s: float | None = None
        self.lateral_authority = math.nan  # sensed |L sin(bank)| / L, low-pass filtered after pre-entry
        self._authority_time_s: float | None = None

    def _adapt_terminal_drag(self, nav: NavigationState) -> None:
        """The terminal drag scaled by the filtered ratio of the sensed drag to the onboard model's at the
        navigated speed and altitude, every step after pre-entry (so the profile's range prediction and the
        transition's slope always aim at the adapted end). The ratio is the density and ballistic-coefficient
        error of the models, ``(rho CD / m)_true / (rho CD / m)_model``; the nominal terminal drag meets the target
        altitude only if it is 1, else the vehicle meets that drag ``Hs ln(ratio)`` higher (scale height Hs).
        Aiming at ``ratio * Df`` ends the transition at the target altitude. ``terminal_drag_adaptation_time_s``
        0 leaves the terminal drag nominal."""
        tau = self.params.terminal_drag_adaptation_time_s
        if tau <= 0.0:
            return
        modelled = self.model.drag_model.drag_mps2(nav.speed_mps, nav.altitude_m)
        if modelled > _RATIO_MIN_DRAG_MPS2 and nav.drag_mps2 > _RATIO_MIN_DRAG_MPS2:
            self.drag_ratio = _low_pass(self.drag_ratio, self._ratio_time_s, nav.drag_mps2 / modelled, nav.time_s,
                                        tau)
            self._ratio_time_s = nav.time_s
        if self._terminal_drag is None:
            self._terminal_drag = self.law.profile.terminal.drag_mps2
        self.law.set_terminal_drag(self.drag_ratio * self._terminal_drag)

    def _estimate_lift_to_drag(self, nav: NavigationState) -> None:
        """The sensed lift-to-drag ratio (accelerometer) over the onboard aerodynamic model's ``CL/CD`` at the
        navigated Mach, low-pass filtered with ``lift_to_drag_filter_time_s`` every step after pre-entry where the
        sensed drag exceeds 0.5 m/s^2, within [1/1.3, 1.3]: the error of the model's L/D, which the plant's
        lift and drag coefficient errors make and which no drag measurement shows."""
        if not (nav.drag_mps2 > _RATIO_MIN_DRAG_MPS2 and math.isfinite(nav.lift_mps2)):
            return
        _, cl, cd = self.model.drag_model.coefficients(nav.speed_mps, nav.altitude_m)
        self.lift_to_drag_ratio = _low_pass(self.lift_to_drag_ratio, self._lift_ratio_time_s,
                                            (nav.lift_mps2 / nav.drag_mps2) / (cl / cd), nav.time_s,
                                            self.params.lift_to_drag_filter_time_s)
        self._lift_ratio_time_s = nav.time_s

    def _estimate_lateral_authority(self, nav: NavigationState) -> None:
        """The sensed lateral authority ``|L sin(bank)| / L`` (the lift's horizontal part over the lift, from the
        accelerometer), low-pass filtered with ``lateral_authority_filter_time_s`` every step after pre-entry where
        the sensed drag exceeds 0.5 m/s^2; NaN until then (the deadbands stay as they are)."""
        lift, side = nav.lift_mps2, nav.lift_side_mps2
        if not (nav.drag_mps2 > _RATIO_MIN_DRAG_MPS2 and lift > 0.0 and math.isfinite(side)):
            return
        self.lateral_authority = _first_order(self.lateral_authority, self._authority_time_s,
                                              min(1.0, abs(side) / lift), nav.time_s,
                                              self.shared_params.lateral_authority_filter_time_s)
        self._authority_time_s = nav.time_s

    def _guarded(self, drag_ref: float, nav: NavigationState) -> float:
        """The drag reference capped by the corridor guard (:mod:`guidance_node.corridor_guard`), if on."""
        p = self.shared_params
        horizon = p.corridor_guard_horizon_s
        if horizon <= 0.0:
            return drag_ref
        _, gravity = WGS84.spherical_gravity(nav.altitude_m)
        rate = drag_rate_mps3(nav.drag_mps2, nav.speed_mps, nav.flight_path_angle_rad,
                              scale_height_m(self.model.drag_model.atmosphere, nav.altitude_m), gravity)
        speed_ahead = nav.speed_mps + speed_rate_mps2(nav.drag_mps2, nav.flight_path_angle_rad, gravity) * horizon
        cap = drag_reference_cap_mps2(self.model.corridor.upper_at(speed_ahead),
                                      p.corridor_guard_margin_g * STANDARD_GRAVITY_MPS2, rate, horizon)
        return min(drag_ref, cap)

    @property
    def profile(self):
        """The current (corrected) profile of the law."""
        return self.law.profile

    @property
    def initial_profile(self):
        """The profile built at the first step."""
        return self.law.initial_profile

    def update(self, nav: NavigationState) -> GuidanceOutput:
        """One guidance step with the navigation state; returns the command for the controller."""
        law = self.law
        if law.profile is None:
            law.build(nav)
        speed = nav.speed_mps
        energy = specific_energy_jpkg(speed, nav.altitude_m)
        range_to_go = great_circle_range_m(
            nav.latitude_rad, nav.longitude_rad, self.target.latitude_rad, self.target.longitude_rad
        )
        previous = self.phase
        phase = previous
        if phase == Phase.PRE_ENTRY and pre_entry_over(nav, self.shared_params):
            phase = law.first_phase
        if phase != Phase.PRE_ENTRY:
            phase = law.next_phase(phase, nav)
        self.phase = phase
        law.prepare(previous, phase, nav, energy)
        if phase != Phase.PRE_ENTRY:
            self._adapt_terminal_drag(nav)
            self._estimate_lift_to_drag(nav)
            self._estimate_lateral_authority(nav)
        aimed = range_to_go - self._aim_offset_m  # the range the longitudinal guidance aims to fly
        predicted = law.predict_range(speed, energy)
        range_error = aimed - predicted
        if phase != Phase.PRE_ENTRY:
            law.correct(phase, speed, energy, aimed)
        drag_ref = law.evaluate(phase, speed, energy)
        if phase != Phase.PRE_ENTRY:
            drag_ref = self._guarded(drag_ref, nav)

        heading_error = heading_error_rad(
            nav.latitude_rad, nav.longitude_rad, nav.heading_rad, self.target.latitude_rad, self.target.longitude_rad
        )
        sign, reversed_now = self.lateral.update(speed, heading_error, range_to_go, self.lift_to_drag_ratio,
                                                 self.lateral_authority)
        hold = self.pre_entry_bank_rad if phase == Phase.PRE_ENTRY else math.nan
        return GuidanceOutput(
            phase,
            drag_ref,
            sign,
            hold,
            range_to_go,
            predicted,
            range_error,
            heading_error,
            self.lateral.heading_deadband_rad(speed, self.lateral_authority),
            reversed_now,
            law.profile,
            law.status_values(),
        )
