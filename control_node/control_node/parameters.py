"""Parameters of the drag controller (the law's, and the node's).

``control_node/config/control_node.yaml`` and docs/parameters.md are generated from these
declarations (scripts/gen_parameter_files.py). Angles appear only in names ending ``_deg`` / ``_deg_s``;
the dataclass holds them in those
units, as written, and :meth:`ControlParameters.bank_rate_limit_rps` etc. convert to radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from reentry_common.node_parameters import NodeParameters, describe
from reentry_common.run_facts import gnc_step_parameter, recorder_node_parameter

__all__ = ["ControlParameters", "ControlNodeParameters"]


@dataclass(frozen=True)
class ControlParameters(NodeParameters):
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
        "table18",
        "table18: Kp, Kd linear in dynamic pressure (thesis Table 18); constant: kp, ki, kd (Table 14); "
        "table: Kp, Kd linear in q from schedule_*; table_drag_normalised: table times "
        "(schedule_reference_drag_mps2 / D_ref)^2",
        choices=("table18", "constant", "table", "table_drag_normalised"),
        source='thesis 2.3, Table 18',
    )
    kp: float = describe(
        50.0, "proportional gain on the drag error in g [-] (constant schedule)", minimum=0.0, source='thesis Table 14'
    )
    ki: float = describe(
        2.4, "integral gain on the drag error in g [1/s] (both schedules)", minimum=0.0, source='thesis Table 14'
    )
    kd: float = describe(
        1300.0, "derivative gain on the drag error in g [s] (constant schedule)", minimum=0.0, source='thesis Table 14'
    )
    schedule_dynamic_pressure_pa: list = describe(
        [0.0, 1505.233, 2008.078, 2502.386, 3013.382, 3513.389, 4011.477, 4503.342, 5012.983, 5500.0, 5900.0],
        "dynamic pressures of the gain table [Pa] (table schedules; increasing, ends held)",
        minimum=0.0,
        source="thesis Table 18 (written by reentry-sil design-gains, docs/gain_design.md)",
    )
    schedule_kp: list = describe(
        [120.0, 119.9895, 119.943, 119.871, 119.1325, 117.1894, 115.4586, 114.7672, 110.0, 110.0, 110.0],
        "Kp at schedule_dynamic_pressure_pa [-] (table schedules)",
        minimum=0.0,
        source="thesis Table 18 (written by reentry-sil design-gains)",
    )
    schedule_kd: list = describe(
        [2400.0, 2399.114, 2395.575, 2391.16, 2356.232, 2313.516, 2006.827, 1691.535, 1100.0, 1100.0, 1100.0],
        "Kd at schedule_dynamic_pressure_pa [s] (table schedules)",
        minimum=0.0,
        source="thesis Table 18 (written by reentry-sil design-gains)",
    )
    schedule_reference_drag_mps2: float = describe(
        20.0,
        "table_drag_normalised: the drag D_n at which the table applies; gains scale as (D_n / D_ref)^2 [m/s^2]",
        minimum=0.0,
        exclusive_minimum=True,
        source="plant gain ~ D^2 (docs/gain_design.md)",
    )
    schedule_drag_floor_mps2: float = describe(
        2.0,
        "table_drag_normalised: D_ref below this is taken as this (bounds the gain scale) [m/s^2]",
        minimum=0.0,
        exclusive_minimum=True,
        source="design choice (docs/gain_design.md)",
    )
    derivative_filter_n_rps: float = describe(
        0.7692,
        "bandwidth N of the derivative filter [rad/s]",
        minimum=0.0,
        exclusive_minimum=True,
        source='thesis Table 14 (= 20 Kp/Kd)',
    )
    derivative_on_measurement: bool = describe(
        False,
        "true: filtered derivative of the measured drag (no kick on reference steps); false: of the error",
        source='thesis form (off)',
    )
    gain_multiplier: float = describe(
        0.04,
        "common factor on Kp, Ki and Kd [-]",
        minimum=0.0,
        exclusive_minimum=True,
        maximum=100.0,
        source='tuned (was 0.35, which limit-cycled 0-90 deg at high q); thesis: halve the gains',
    )
    cos_bank_min: float = describe(
        0.0,
        "lower saturation of the PID output u = cos(bank) [-]",
        minimum=-1.0,
        maximum=1.0,
        source='thesis L322-L333',
    )
    cos_bank_max: float = describe(
        1.0,
        "upper saturation of the PID output u = cos(bank) [-]",
        minimum=-1.0,
        maximum=1.0,
        source='thesis L322-L333',
    )
    bank_min_deg: float = describe(
        0.0, "smallest bank magnitude commanded [deg]", minimum=0.0, maximum=180.0, source='thesis L332-L333'
    )
    bank_max_deg: float = describe(
        90.0, "largest bank magnitude commanded [deg]", minimum=0.0, maximum=180.0, source='thesis L332-L333'
    )
    bank_rate_limit_deg_s: float = describe(
        12.0,
        "rate limit of the signed bank command [deg/s]",
        minimum=0.0,
        exclusive_minimum=True,
        maximum=360.0,
        source='thesis L681-L682',
    )

    def check_rules(self):
        q, kp, kd = self.schedule_dynamic_pressure_pa, self.schedule_kp, self.schedule_kd
        if not (len(q) >= 2 and len(q) == len(kp) == len(kd)):
            raise ValueError(
                "schedule_dynamic_pressure_pa, schedule_kp and schedule_kd need the same length (at least 2), "
                f"got {len(q)}, {len(kp)} and {len(kd)}"
            )
        if any(b <= a for a, b in zip(q, q[1:])):
            raise ValueError(f"schedule_dynamic_pressure_pa must increase, got {list(q)}")
        if not self.cos_bank_min < self.cos_bank_max:
            raise ValueError(
                f"cos_bank_min must be below cos_bank_max, got {self.cos_bank_min} and {self.cos_bank_max}"
            )
        if not self.bank_min_deg < self.bank_max_deg:
            raise ValueError(
                f"bank_min_deg must be below bank_max_deg, got {self.bank_min_deg} and {self.bank_max_deg}"
            )

    @property
    def bank_rate_limit_rps(self) -> float:
        return math.radians(self.bank_rate_limit_deg_s)

    @property
    def bank_min_rad(self) -> float:
        return math.radians(self.bank_min_deg)

    @property
    def bank_max_rad(self) -> float:
        return math.radians(self.bank_max_deg)


@dataclass(frozen=True)
class ControlNodeParameters(ControlParameters):
    """The control node's parameters: the law's, the run's GNC step (its time step) and the run's recorder."""

    gnc_step_s: float = gnc_step_parameter()
    recorder_node: str = recorder_node_parameter()
