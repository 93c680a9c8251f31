"""Parameters of the truth plant node (``reentry_sim_node``)."""
from __future__ import annotations

from dataclasses import dataclass, replace

from reentry_common.node_parameters import NodeParameters, describe, parameter_defaults
from reentry_common.run_facts import (
    gnc_step_parameter,
    recorder_node_parameter,
    scenario_file_parameter,
    vehicle_file_parameter,
)

__all__ = ["SimNodeParameters", "TRUTH_DISPERSION_PARAMETERS"]

_NOMINAL = "no dispersion (the nominal truth)"


@dataclass(frozen=True)
class SimNodeParameters(NodeParameters):
    """The plant: what it flies (scenario, vehicle), how it integrates, the lockstep policy, and the
    truth's dispersions (entry state, aerodynamics, mass, density, bank actuator), each off by default."""

    scenario_file: str = scenario_file_parameter()
    vehicle_file: str = vehicle_file_parameter("the vehicle the plant flies (the truth)")
    gnc_step_s: float = gnc_step_parameter()
    rk4_substeps: int = describe(1, "RK4 integration steps per GNC step [-]", minimum=1)
    real_time_factor: float = describe(
        0.0, "pacing [sim s per wall s]: 0 as fast as possible, 1 wall-clock, N N times faster; may be set "
        "while flying", minimum=0.0, read_only=False)
    command_timeout_s: float = describe(
        10.0, "wall-clock wait [s] for the bank command of a step before on_missing_command applies",
        minimum=0.0, exclusive_minimum=True)
    on_missing_command: str = describe(
        "abort", "when a bank command does not come: abort (stop with an error, exit 1) or hold (log, fly the "
        "last one)", choices=("abort", "hold"))
    start_timeout_s: float = describe(
        30.0, "wall-clock wait [s] at start for the flight software to subscribe before giving up",
        minimum=0.0, exclusive_minimum=True)
    republish_interval_s: float = describe(
        1.0, "wall-clock wait [s] for a bank command before the step's state is sent again (a lost message); "
        "0: never", minimum=0.0)
    altitude_floor_m: float = describe(5000.0, "stop below this geodetic altitude [m]")
    max_time_s: float = describe(6000.0, "stop at this flight time [s]", minimum=0.0, exclusive_minimum=True)
    radiative_heating: bool = describe(
        False, "add the Tauber-Sutton radiative heat flux (relevant above 9 km/s) [bool]")
    corridor_warn_margin: float = describe(
        0.1, "corridor WARN when less than this fraction of a limit is left [-]", minimum=0.0, maximum=1.0,
        exclusive_maximum=True, read_only=False)
    recorder_node: str = recorder_node_parameter()
    progress_interval_s: float = describe(
        100.0, "log altitude, speed and Mach every this many seconds of sim time [s] (0: never)", minimum=0.0,
        read_only=False)


    # -- truth dispersions (docs/models.md, "Truth dispersions"); the flight software keeps its nominal models
    entry_flight_path_angle_offset_deg: float = describe(
        0.0, "added to the scenario's entry flight-path angle, for the plant only (the guidance flies the "
        "nominal scenario) [deg]", minimum=-90.0, maximum=90.0, source=_NOMINAL)
    entry_speed_offset_mps: float = describe(
        0.0, "added to the scenario's Earth-relative entry speed, for the plant only [m/s]", minimum=-20000.0,
        maximum=20000.0, source=_NOMINAL)
    entry_heading_offset_deg: float = describe(
        0.0, "added to the scenario's entry heading (given, or the bearing to the target from the nominal entry "
        "point), for the plant only [deg]", minimum=-360.0, maximum=360.0, source=_NOMINAL)
    entry_latitude_offset_deg: float = describe(
        0.0, "added to the scenario's entry geodetic latitude, for the plant only [deg]", minimum=-90.0,
        maximum=90.0, source=_NOMINAL)
    entry_longitude_offset_deg: float = describe(
        0.0, "added to the scenario's entry longitude, for the plant only [deg]", minimum=-360.0, maximum=360.0,
        source=_NOMINAL)
    lift_coefficient_scale: float = describe(
        1.0, "factor on the plant vehicle's CL at every Mach and angle of attack [-]", minimum=0.0,
        exclusive_minimum=True, source=_NOMINAL)
    drag_coefficient_scale: float = describe(
        1.0, "factor on the plant vehicle's CD at every Mach and angle of attack [-]", minimum=0.0,
        exclusive_minimum=True, source=_NOMINAL)
    mass_scale: float = describe(
        1.0, "factor on the plant vehicle's mass [-]", minimum=0.0, exclusive_minimum=True, source=_NOMINAL)
    density_perturbation_altitudes_m: list = describe(
        [0.0], "knot geometric altitudes of the truth's density factor, strictly increasing [m]", source=_NOMINAL)
    density_perturbation_factors: list = describe(
        [1.0], "truth density / US76 density at each knot altitude (> 0), linear in altitude between knots, held "
        "beyond the end knots; the speed of sound stays US76's [-]", source=_NOMINAL)
    bank_actuator_time_constant_s: float = describe(
        0.0, "first-order lag of the flown bank behind the command, discretised per GNC step (bank held over "
        "the step); 0: ideal [s]", minimum=0.0, source="off (ideal actuator)")
    bank_actuator_rate_limit_deg_s: float = describe(
        0.0, "largest change of the flown bank per GNC step, divided by the step; 0: none [deg/s]", minimum=0.0,
        source="off (no limit)")

    def check_rules(self) -> None:
        z, f = self.density_perturbation_altitudes_m, self.density_perturbation_factors
        if not z or len(z) != len(f):
            raise ValueError(f"density_perturbation_factors must have one value per altitude of "
                             f"density_perturbation_altitudes_m ({len(z)}), got {len(f)}")
        if any(b <= a for a, b in zip(z, z[1:])):
            raise ValueError(f"density_perturbation_altitudes_m must increase strictly, got {z}")
        if not all(v > 0.0 for v in f):
            raise ValueError(f"density_perturbation_factors must all be > 0, got {f}")

    def without_truth_dispersions(self) -> "SimNodeParameters":
        """These parameters with every truth dispersion at its default (the ground's view of the plant)."""
        defaults = parameter_defaults(SimNodeParameters)
        return replace(self, **{name: defaults[name] for name in TRUTH_DISPERSION_PARAMETERS})


# The parameters that move the truth away from the nominal models (a Monte Carlo case sets them).
TRUTH_DISPERSION_PARAMETERS = (
    "entry_flight_path_angle_offset_deg", "entry_speed_offset_mps", "entry_heading_offset_deg",
    "entry_latitude_offset_deg", "entry_longitude_offset_deg", "lift_coefficient_scale", "drag_coefficient_scale",
    "mass_scale", "density_perturbation_altitudes_m", "density_perturbation_factors",
    "bank_actuator_time_constant_s", "bank_actuator_rate_limit_deg_s",
)
