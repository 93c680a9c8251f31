"""The one interface of a guidance profile: build, evaluate, predict range, correct.

:class:`~guidance_node.entry_guidance.EntryGuidance` owns what every profile shares (the
pre-entry phase and its end at the pre-entry dynamic pressure, the range to go, the lateral
logic) and calls a :class:`ProfileLaw` for the rest, once per step in this order::

    build(nav)                                  first step only: the initial reference profile
    phase = next_phase(phase, nav)              the profile's phases after pre-entry (latched)
    prepare(previous, phase, nav, energy)       bookkeeping of a phase switch, before predicting
    predicted = predict_range(speed, energy)    range along the reference to the terminal point
    correct(phase, speed, energy, range_to_go)  the range correction of the phase (not in pre-entry)
    drag_ref = evaluate(phase, speed, energy)   the drag reference for the controller

Two implementations, picked by ``guidance_node.profile``: ``shuttle``
(:mod:`guidance_node.shuttle_profile`, thesis ch. 3) and ``spline``
(:mod:`guidance_node.spline_profile`, thesis ch. 4).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import replace
from typing import Any

from reentry_common.topics import GuidancePhase

from .navigation_state import NavigationState

__all__ = ["ProfileLaw"]


class ProfileLaw(ABC):
    """A reference drag profile with its range prediction and correction (module docstring)."""

    #: the phase entered when pre-entry ends
    first_phase: GuidancePhase
    #: the current (corrected) profile, None before the first step; immutable snapshots
    profile: Any = None
    #: the profile built at the first step
    initial_profile: Any = None

    @abstractmethod
    def build(self, nav: NavigationState) -> None:
        """Build the initial profile from the first navigation state (the entry speed)."""

    @abstractmethod
    def next_phase(self, phase: GuidancePhase, nav: NavigationState) -> GuidancePhase:
        """The phase after ``phase`` (already past pre-entry, or still in it) for this state."""

    @abstractmethod
    def prepare(self, previous: GuidancePhase, phase: GuidancePhase, nav: NavigationState, energy: float) -> None:
        """Adjust the profile for this step's phase before the prediction (phase switches)."""

    @abstractmethod
    def predict_range(self, speed: float, energy: float) -> float:
        """Range [m] along the current profile from (speed, energy) to the terminal point."""

    @abstractmethod
    def correct(self, phase: GuidancePhase, speed: float, energy: float, range_to_go: float) -> None:
        """The range correction of one step in ``phase``."""

    @abstractmethod
    def evaluate(self, phase: GuidancePhase, speed: float, energy: float) -> float:
        """The drag reference [m/s^2] of the current profile at this state."""

    @abstractmethod
    def set_terminal_drag(self, drag_mps2: float) -> None:
        """Aim the rest of the profile at this terminal drag (same terminal energy): the nominal one scaled by
        the sensed-over-modelled drag ratio (:class:`~guidance_node.entry_guidance.EntryGuidance`)."""

    #: how the pre-entry sweep keeps a bank (reentry_sil.planning.pre_entry): False, by the range error of the
    #: initial profile at the end of pre-entry (thesis 3.1); True, the smallest bank whose whole closed-loop
    #: ground flight meets the spec (thesis 4.5 stage 2 chooses by simulation)
    planned_by_closed_loop_flights: bool = False

    def shared_parameters(self, params: Any) -> Any:
        """The guidance parameters the shared logic (the end of pre-entry, the lateral logic) flies with this
        profile (by default ``params``)."""
        return params

    def ending_pre_entry_at_pull_out(self, params: Any) -> Any:
        """``params`` with this profile's pre-entry ending on the climb rule at the pull-out (0 deg of
        flight-path angle): how the pre-entry sweep sees whether a bank climbs (reentry_sil.planning.pre_entry)."""
        return replace(params, pre_entry_climb_exit_flight_path_angle_deg=0.0)

    @abstractmethod
    def status_values(self) -> tuple[tuple[str, float], ...]:
        """The profile's state for ``/guidance/status`` (key, value), enough to redraw it."""
