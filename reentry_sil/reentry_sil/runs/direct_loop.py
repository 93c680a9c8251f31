"""The direct loop: plant -> navigation -> guidance -> control -> plant in plain Python, no middleware.

It builds the plant, the navigation, the guidance and the controller from the same node parameter
dataclasses as the nodes, with the same functions (``build_plant``, ``NavigationErrors``,
``build_guidance``, ``ControlStep``), and makes each 1 s GNC step with the nodes' calls:

1. the plant's truth in the contract's frames (ECEF position, body attitude and velocity, body
   specific force) at the step's stamp;
2. navigation: :meth:`NavigationErrors.apply` (a pass-through unless errors are set);
3. guidance: :func:`guidance_step` (navigation solution, dynamic pressure from the onboard US76,
   :meth:`EntryGuidance.update`);
4. control: :meth:`ControlStep.step` -> rate-limited bank;
5. the plant flies the step with that bank held.

So a node run and a direct run fly the same numbers (tests check it bit for bit). The ground
tools (footprint, pre-entry sweep) fly it too, on :meth:`FlightSetup.on_the_ground`: the plant on
the guidance's vehicle model without truth dispersions, perfect navigation, as a plan made before
flight knows it.
"""
from __future__ import annotations

import copy
import math
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from control_node.control_step import ControlStep
from control_node.drag_controller import BankCommand
from guidance_node.entry_guidance import EntryGuidance, GuidanceModel, GuidanceOutput
from guidance_node.guidance_step import build_guidance, guidance_model_for, guidance_step, guidance_vehicle
from navigation_node.navigation_errors import NavigationErrors
from navigation_node.parameters import NavigationParameters
from reentry_common.atmosphere import US76Atmosphere, us76
from reentry_common.gc_policy import collector_paused
from reentry_common.scenario import Scenario, load_scenario
from reentry_common.vehicle import Vehicle
from reentry_sim_node.dynamics import FlightPoint
from reentry_sim_node.entry_plant import EntryPlant
from reentry_sim_node.plant_builder import build_plant, plant_vehicle

from .run_parameters import NodeParameterSet, node_parameter_set, run_parameters

__all__ = ["FlightSetup", "ClosedLoopResult", "LoopState", "navigate", "start_loop", "fly_pre_entry", "fly_closed_loop"]


@dataclass(frozen=True)
class FlightSetup:
    """What one or many flights of a run share: the node parameters and the models they name, loaded once."""

    nodes: NodeParameterSet
    scenario: Scenario
    plant_vehicle: Vehicle
    guidance_vehicle: Vehicle
    model: GuidanceModel  # the guidance's drag model and corridor
    atmosphere: US76Atmosphere = field(default_factory=us76)  # the onboard (flight software's) atmosphere

    @classmethod
    def from_parameters(cls, nodes: NodeParameterSet, scenario: Scenario | None = None) -> "FlightSetup":
        """The models the parameters name; ``scenario`` (a sweep's entry point) instead of their scenario file."""
        scenario = scenario if scenario is not None else load_scenario(nodes.plant.scenario_file)
        g_vehicle = guidance_vehicle(nodes.guidance, scenario)
        return cls(nodes, scenario, plant_vehicle(nodes.plant, scenario), g_vehicle,
                   guidance_model_for(scenario, g_vehicle))

    @classmethod
    def from_files(cls, scenario_path: Path, vehicle_path: Path | None = None,
                   overrides: dict[str, dict[str, Any]] | None = None) -> "FlightSetup":
        """A run's setup as ``reentry-sil run`` makes it (defaults, the files, ``--set`` overrides)."""
        return cls.from_parameters(node_parameter_set(run_parameters(scenario_path, vehicle_path, overrides or {})))

    def on_the_ground(self) -> "FlightSetup":
        """The same run as planned before flight: the plant flies the guidance's vehicle model without
        the truth dispersions of its parameters (entry offsets, aerodynamic and mass scales, density,
        bank actuator), and navigation is perfect (the ground knows no dispersion)."""
        nodes = replace(self.nodes, plant=self.nodes.plant.without_truth_dispersions(),
                        navigation=NavigationParameters())
        return replace(self, nodes=nodes, plant_vehicle=self.guidance_vehicle)

    def with_parameters(self, **changes) -> "FlightSetup":
        """The setup with some nodes' parameters replaced (``guidance=..., control=...``); the files
        they name must be the same."""
        return replace(self, nodes=replace(self.nodes, **changes))


@dataclass
class ClosedLoopResult:
    points: list[FlightPoint]  # t = 0 and after every step
    guidance: list[GuidanceOutput]  # one per step, the step's command
    commands: list[BankCommand]
    stop_reason: str
    pre_entry_bank_rad: float
    wall_time_s: float
    handover: GuidanceOutput | None = None  # first output after pre-entry
    guidance_object: EntryGuidance | None = field(default=None, repr=False)


def navigate(plant: EntryPlant, errors: NavigationErrors) -> tuple[Any, Any, Any, Any]:
    """Navigation's outputs for the plant's current state: its truth in the contract's frames, through
    the navigation law (as ``/nav/odometry`` and ``/nav/imu`` carry them)."""
    out = plant.truth()
    return errors.apply(out.position_ecef_m, out.orientation_xyzw, out.velocity_body_mps,
                        out.specific_force_body_mps2)


@dataclass
class LoopState:
    """The direct loop part-way through a flight: its objects and what it has flown so far.

    ``pending`` is the navigation and guidance output of a step whose control has not run yet (a flight
    stopped at its first tracking step, :func:`fly_pre_entry`)."""

    plant: EntryPlant
    errors: NavigationErrors
    guidance: EntryGuidance
    control: ControlStep
    points: list[FlightPoint]
    outputs: list[GuidanceOutput]
    commands: list[BankCommand]
    handover: GuidanceOutput | None = None
    pending: tuple | None = None

    def copy_for(self, setup: "FlightSetup") -> "LoopState":
        """An independent copy to fly ``setup`` on from here: the plant, navigation and guidance copied
        (the models they share with ``setup``, read only, are not), the control with ``setup``'s control
        parameters (:meth:`ControlStep.with_parameters`: only closed-loop parameters may differ, and only
        before the loop is closed). The lists are copied; their items are immutable."""
        shared = (setup.scenario, setup.plant_vehicle, setup.guidance_vehicle, setup.model, setup.atmosphere,
                  self.plant.dynamics, self.plant.scenario, self.guidance.model, self.guidance.params,
                  self.plant.settings, self.errors.params)
        memo = {id(o): o for o in shared}
        plant, errors, guidance = copy.deepcopy((self.plant, self.errors, self.guidance), memo)
        return LoopState(plant, errors, guidance, self.control.with_parameters(setup.nodes.control),
                         list(self.points), list(self.outputs), list(self.commands), self.handover, self.pending)


def start_loop(setup: FlightSetup, pre_entry_bank_rad: float | None = None) -> LoopState:
    """The loop at the entry interface."""
    nodes = setup.nodes
    plant = build_plant(nodes.plant, setup.scenario, setup.plant_vehicle)
    return LoopState(plant, NavigationErrors(nodes.navigation),
                     build_guidance(nodes.guidance, setup.scenario, setup.model, pre_entry_bank_rad),
                     ControlStep(nodes.control, nodes.control.gnc_step_s), [plant.flight_point()], [], [])


def fly_pre_entry(setup: FlightSetup, pre_entry_bank_rad: float | None = None) -> LoopState:
    """The loop flown through pre-entry, stopped at the first tracking step with that step's guidance output
    pending (its control not run): what every flight of ``setup`` shares whatever its closed-loop
    parameters (gain-design maps fly it once and every case from a copy, :meth:`LoopState.copy_for`)."""
    state = start_loop(setup, pre_entry_bank_rad)
    _fly(setup, state, stop_at_handover=True)
    return state


def fly_closed_loop(setup: FlightSetup, pre_entry_bank_rad: float | None = None, stop_when=None,
                    start: LoopState | None = None) -> ClosedLoopResult:
    """Fly the run closed loop to a stop condition (only through pre-entry: :func:`fly_pre_entry`).

    ``pre_entry_bank_rad`` (the pre-flight sweep's candidates) overrides the guidance's
    ``pre_entry_bank_deg``. ``stop_when(point, output)``, if given, ends the flight (stop reason
    ``window_end``) after the first step where it is true (gain-design maps: the metric's window is over).
    ``start`` (consumed: flown on in place) continues a flight from a :class:`LoopState`, e.g. a copy of
    :func:`fly_pre_entry`'s; the result is then that of the whole flight, as if flown from the start.
    """
    t0 = time.perf_counter()
    state = start if start is not None else start_loop(setup, pre_entry_bank_rad)
    reason = _fly(setup, state, stop_when=stop_when)
    return ClosedLoopResult(state.points, state.outputs, state.commands, reason, state.guidance.pre_entry_bank_rad,
                            time.perf_counter() - t0, state.handover, state.guidance)


def _fly(setup: FlightSetup, state: LoopState, stop_at_handover: bool = False, stop_when=None) -> str:
    """Fly ``state`` on in place; returns the stop reason. Python's cyclic garbage collector is paused while it
    flies (:func:`~reentry_common.gc_policy.collector_paused`): a full collection in a step costs 20-26 ms."""
    with collector_paused():
        return _fly_steps(setup, state, stop_at_handover, stop_when)


def _fly_steps(setup: FlightSetup, state: LoopState, stop_at_handover: bool, stop_when) -> str:
    plant, errors, guidance, control = state.plant, state.errors, state.guidance, state.control
    points, outputs, commands = state.points, state.outputs, state.commands
    while not plant.stopped:
        if state.pending is not None:
            (nav, out), state.pending = state.pending, None
        else:
            nav, out = guidance_step(guidance, plant.stamp_ns / 1e9, *navigate(plant, errors), setup.atmosphere)
            if state.handover is None and not math.isfinite(out.hold_bank_rad):
                state.handover = out
                if stop_at_handover:
                    state.pending = (nav, out)
                    return plant.stop_reason
        cmd = control.step(out.drag_reference_mps2, nav.drag_mps2, nav.dynamic_pressure_pa, out.bank_sign,
                           guidance.pre_entry_bank_rad, out.hold_bank_rad)
        outputs.append(out)
        commands.append(cmd)
        points.append(plant.step(cmd.bank_rad))
        if stop_when is not None and not plant.stopped and stop_when(points[-1], out):
            return "window_end"
    return plant.stop_reason
