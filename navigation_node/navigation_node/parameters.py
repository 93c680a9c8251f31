"""Parameters of the navigation node: the errors it adds to the truth (all zero: a pass-through), and the run's
recorder (its start gate)."""
from __future__ import annotations

from dataclasses import dataclass

from reentry_common.node_parameters import NodeParameters, describe
from reentry_common.run_facts import recorder_node_parameter

__all__ = ["NavigationParameters"]


@dataclass(frozen=True)
class NavigationParameters(NodeParameters):
    position_noise_m: float = describe(0.0, "1-sigma white noise on each ECEF position component [m]", minimum=0.0)
    velocity_noise_mps: float = describe(
        0.0, "1-sigma white noise on each body velocity component [m/s]", minimum=0.0)
    specific_force_noise_mps2: float = describe(
        0.0, "1-sigma white noise on each specific-force component [m/s^2]", minimum=0.0)
    specific_force_bias_mps2: list = describe(
        [0.0, 0.0, 0.0], "constant accelerometer bias in base_link [m/s^2]", length=3)
    noise_seed: int = describe(0, "seed of the noise generator [-] (a run is reproducible)", minimum=0)
    latency_steps: int = describe(
        0, "the outputs of step k are the measurement (errors added) of step k - latency_steps, stamped k; the "
        "first steps repeat the first measurement [GNC steps]", minimum=0, maximum=10,
        source="no latency (issue 11: a one-step latency is a dispersion)")
    recorder_node: str = recorder_node_parameter()

    @property
    def sensor_errors(self) -> bool:
        """Noise or bias is added."""
        return not (self.position_noise_m == self.velocity_noise_mps == self.specific_force_noise_mps2 == 0.0
                    and not any(self.specific_force_bias_mps2))

    @property
    def pass_through(self) -> bool:
        """The outputs are the inputs: no noise, no bias, no latency."""
        return not self.sensor_errors and self.latency_steps == 0
