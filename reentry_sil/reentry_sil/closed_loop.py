"""In-process closed loop, no middleware: plant -> navigation pass-through -> guidance -> control -> plant.

Each 1 s GNC step:

1. navigation: the plant's ECI position and velocity turned into geodetic, Earth-relative terms
   (``reentry_common.earth.earth_relative_state``), the sensed drag acceleration, and the
   dynamic pressure from the navigated altitude in US76 (a pass-through: perfect navigation);
2. guidance: :meth:`guidance_node.EntryGuidance.update` -> drag reference, bank sign (or the
   pre-entry bank to hold);
3. control: :meth:`control_node.DragController.update` (or ``hold``) -> rate-limited bank;
4. the plant flies the step with that bank held.

The vehicle starts the entry interface at the pre-entry bank with the sign lateral guidance
picks (attitude set before the interface), so no rate-limited roll-in happens at t = 0.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

from control_node.drag_controller import BankCommand, DragController
from control_node.parameters import ControlParameters
from guidance_node.entry_guidance import EntryGuidance, GuidanceModel, GuidanceOutput, GuidanceTarget, Phase, \
    build_guidance_model
from guidance_node.navigation_state import NavigationState
from guidance_node.parameters import GuidanceParameters
from reentry_common.earth import earth_relative_state
from reentry_common.scenario import Scenario
from reentry_common.vehicle import Vehicle
from reentry_sim_node.dynamics import EntryDynamics, FlightPoint
from reentry_sim_node.entry_plant import EntryPlant, PlantSettings

__all__ = ["ClosedLoopResult", "navigation_pass_through", "guidance_target", "guidance_model_for", "fly_closed_loop"]


def navigation_pass_through(plant: EntryPlant, point: FlightPoint) -> NavigationState:
    """Perfect navigation: the navigated state from the plant's ECI state and the sensed drag."""
    dyn = plant.dynamics
    s = plant.state
    rel = earth_relative_state(dyn.earth, plant.time_s, s[0:3], s[3:6])
    rho, _ = dyn.atmosphere.density_and_speed_of_sound(rel.altitude_m)
    return NavigationState(
        time_s=plant.time_s,
        latitude_rad=rel.latitude_rad,
        longitude_rad=rel.longitude_rad,
        altitude_m=rel.altitude_m,
        speed_mps=rel.speed_mps,
        flight_path_angle_rad=rel.flight_path_angle_rad,
        heading_rad=rel.heading_rad,
        drag_mps2=point.drag_mps2,  # the accelerometer's drag component
        dynamic_pressure_pa=0.5 * rho * rel.speed_mps * rel.speed_mps,
    )


def guidance_target(scenario: Scenario) -> GuidanceTarget:
    t = scenario.target
    return GuidanceTarget(t.latitude_rad, t.longitude_rad, t.altitude_m, t.mach)


def guidance_model_for(scenario: Scenario, vehicle: Vehicle) -> GuidanceModel:
    """Pre-flight guidance data for this entry point and target."""
    return build_guidance_model(vehicle, scenario.eip.latitude_rad, scenario.eip.longitude_rad,
                                guidance_target(scenario))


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


def fly_closed_loop(
    scenario: Scenario,
    vehicle: Vehicle,
    guidance_params: GuidanceParameters = GuidanceParameters(),
    control_params: ControlParameters = ControlParameters(),
    plant_settings: PlantSettings = PlantSettings(),
    pre_entry_bank_rad: float | None = None,
    model: GuidanceModel | None = None,
    stop_at_handover: bool = False,
) -> ClosedLoopResult:
    """Fly the scenario closed loop to a stop condition (or only through pre-entry)."""
    t0 = time.perf_counter()
    model = model if model is not None else guidance_model_for(scenario, vehicle)
    plant = EntryPlant(EntryDynamics(vehicle), scenario, plant_settings)
    guidance = EntryGuidance(guidance_params, model, guidance_target(scenario), pre_entry_bank_rad)
    dt = plant_settings.gnc_step_s
    point = plant.flight_point()
    points = [point]
    outputs: list[GuidanceOutput] = []
    commands: list[BankCommand] = []
    controller: DragController | None = None
    handover = None
    while not plant.stopped:
        nav = navigation_pass_through(plant, point)
        out = guidance.update(nav)
        if controller is None:
            controller = DragController(control_params, math.copysign(guidance.pre_entry_bank_rad, out.bank_sign))
        if out.hold_bank_rad is not None:
            cmd = controller.hold(out.hold_bank_rad, out.bank_sign, dt)
        else:
            if handover is None:
                handover = out
                if stop_at_handover:
                    break
            cmd = controller.update(out.drag_reference_mps2, nav.drag_mps2, nav.dynamic_pressure_pa,
                                    out.bank_sign, dt)
        outputs.append(out)
        commands.append(cmd)
        point = plant.step(cmd.bank_rad)
        points.append(point)
    return ClosedLoopResult(points, outputs, commands, plant.stop_reason, guidance.pre_entry_bank_rad,
                            time.perf_counter() - t0, handover, guidance)
