"""Parameters of the drag controller, their defaults, and the ROS-layout parameter file loader.

The file ``control_node/config/control_node.yaml`` holds one value per parameter under
``control_node: {ros__parameters: {...}}`` (the layout ``ros2 run --ros-args --params-file`` reads).
Angles appear only in names ending ``_deg`` / ``_deg_s``; the dataclass holds them in those
units, as written, and :meth:`ControlParameters.bank_rate_limit_rps` etc. convert to radians.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

from reentry_common.config import ConfigError, ros_parameter_sections
from reentry_common.node_parameters import describe

__all__ = ["ControlParameters", "load_control_parameters", "default_control_parameters_path", "NODE_NAME"]

NODE_NAME = "control_node"


@dataclass(frozen=True)
class ControlParameters:
    """Drag-loop controller settings (thesis ch. 2; defaults and sources in docs/guidance_control.md).

    Attributes
    ----------
    gain_schedule : ``"table18"`` (Kp, Kd linear in dynamic pressure, thesis Table 18) or
        ``"constant"`` (kp, ki, kd, derivative_filter_n_rps, thesis Table 14).
    kp, ki, kd : constant gains on the drag error in g [-, 1/s, s] (Table 14: 50, 2.4, 1300).
        In ``table18`` mode ``ki`` is still used (Table 18 has none).
    derivative_filter_n_rps : derivative filter bandwidth N [rad/s] (Table 14: 0.7692 = 20 Kp/Kd).
    derivative_on_measurement : filtered derivative of the measured drag instead of the error
        (no derivative kick on reference steps; the thesis differentiates the error).
    gain_multiplier : common factor on Kp, Ki, Kd (thesis conclusions: gains often halved).
    cos_bank_min, cos_bank_max : saturation of the PID output u = cos(bank) (thesis: [-1, 1];
        with |bank| <= 90 deg the effective range is [0, 1], design note 1.3 item 5).
    bank_min_deg, bank_max_deg : limits of the bank magnitude (thesis L332-L333: 0-90 deg).
    bank_rate_limit_deg_s : rate limit of the signed bank (thesis L681-L682: 12 deg/s).
    """

    gain_schedule: str = describe(
        "table18", "table18: Kp, Kd linear in dynamic pressure (thesis Table 18); constant: kp, ki, kd (Table 14)")
    kp: float = describe(50.0, "proportional gain on the drag error in g [-] (constant schedule)")
    ki: float = describe(2.4, "integral gain on the drag error in g [1/s] (both schedules)")
    kd: float = describe(1300.0, "derivative gain on the drag error in g [s] (constant schedule)")
    derivative_filter_n_rps: float = describe(0.7692, "bandwidth N of the derivative filter [rad/s]")
    derivative_on_measurement: bool = describe(
        False, "true: filtered derivative of the measured drag (no kick on reference steps); false: of the error")
    gain_multiplier: float = describe(0.04, "common factor on Kp, Ki and Kd [-], in (0, 100]")
    cos_bank_min: float = describe(0.0, "lower saturation of the PID output u = cos(bank) [-], in [-1, 1]")
    cos_bank_max: float = describe(1.0, "upper saturation of the PID output u = cos(bank) [-], in [-1, 1]")
    bank_min_deg: float = describe(0.0, "smallest bank magnitude commanded [deg]")
    bank_max_deg: float = describe(90.0, "largest bank magnitude commanded [deg], at most 180")
    bank_rate_limit_deg_s: float = describe(12.0, "rate limit of the signed bank command [deg/s], in (0, 360]")

    def __post_init__(self):
        if not isinstance(self.derivative_on_measurement, bool):
            raise ValueError(f"derivative_on_measurement must be a bool, got {self.derivative_on_measurement!r}")
        if self.gain_schedule not in ("table18", "constant"):
            raise ValueError(f"gain_schedule must be 'table18' or 'constant', got '{self.gain_schedule}'")
        for name in ("kp", "ki", "kd"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0.0):
                raise ValueError(f"{name} must be a finite number >= 0, got {v}")
        for name in ("derivative_filter_n_rps", "gain_multiplier", "bank_rate_limit_deg_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0.0):
                raise ValueError(f"{name} must be a finite number > 0, got {v}")
        if not (-1.0 <= self.cos_bank_min < self.cos_bank_max <= 1.0):
            raise ValueError(
                f"need -1 <= cos_bank_min < cos_bank_max <= 1, got {self.cos_bank_min} and {self.cos_bank_max}")
        if not (0.0 <= self.bank_min_deg < self.bank_max_deg <= 180.0):
            raise ValueError(
                f"need 0 <= bank_min_deg < bank_max_deg <= 180, got {self.bank_min_deg} and {self.bank_max_deg}")

    @property
    def bank_rate_limit_rps(self) -> float:
        return math.radians(self.bank_rate_limit_deg_s)

    @property
    def bank_min_rad(self) -> float:
        return math.radians(self.bank_min_deg)

    @property
    def bank_max_rad(self) -> float:
        return math.radians(self.bank_max_deg)


_BOUNDS = {
    "kp": dict(minimum=0.0), "ki": dict(minimum=0.0), "kd": dict(minimum=0.0),
    "derivative_filter_n_rps": dict(exclusive_minimum=0.0),
    "gain_multiplier": dict(exclusive_minimum=0.0, maximum=100.0),
    "cos_bank_min": dict(minimum=-1.0, maximum=1.0), "cos_bank_max": dict(minimum=-1.0, maximum=1.0),
    "bank_min_deg": dict(minimum=0.0, maximum=180.0), "bank_max_deg": dict(minimum=0.0, maximum=180.0),
    "bank_rate_limit_deg_s": dict(exclusive_minimum=0.0, maximum=360.0),
}


def default_control_parameters_path() -> Path:
    """``control_node/config/control_node.yaml`` of this source tree."""
    return Path(__file__).resolve().parents[1] / "config" / "control_node.yaml"


def load_control_parameters(path: str | Path | None = None) -> ControlParameters:
    """Read and validate a ROS-layout parameter file; every key is required, unknown keys refused."""
    p = Path(path) if path is not None else default_control_parameters_path()
    sec = ros_parameter_sections(p, "control parameter", nodes=[NODE_NAME])[NODE_NAME]
    names = [f.name for f in fields(ControlParameters)]
    sec.check_keys(required=names)
    values = {"gain_schedule": sec.string("gain_schedule", choices=["table18", "constant"])}
    flag = sec.data["derivative_on_measurement"]
    if not isinstance(flag, bool):
        raise sec.error(f"must be true or false, got {flag!r}", key="derivative_on_measurement")
    values["derivative_on_measurement"] = flag
    for name in names:
        if name not in values:
            values[name] = sec.number(name, **_BOUNDS[name])
    try:
        return ControlParameters(**values)
    except ValueError as exc:
        raise ConfigError(f"{p}: {NODE_NAME}.ros__parameters: {exc}") from None
