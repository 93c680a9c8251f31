"""The guidance's sensed lift-to-drag ratio (``EntryGuidance.lift_to_drag_ratio``) against the plant's truth.

The plant's lift and drag coefficients are scaled by 0.92 and 1.04 (nothing else dispersed): its L/D is the onboard
model's times 0.92 / 1.04 = 0.8846 at every Mach, since the scales apply to the whole aerodynamic table. The
guidance sees only the accelerometer (lift and drag from the specific force) and its own model's CL/CD, so its
filtered ratio must settle there: exactly with perfect navigation, and within 0.5 % with the Monte Carlo's
navigation noise and bias (specific force 0.002 m/s^2, bias 0.001 m/s^2 per axis, against drags of 1-30 m/s^2).
"""
from __future__ import annotations

import math

import pytest

from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop


def _ratio(repo, navigation: dict) -> float:
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml", overrides={
        "reentry_sim_node": {"lift_coefficient_scale": 0.92, "drag_coefficient_scale": 1.04},
        "guidance_node": {"profile": "spline"}, "navigation_node": navigation})
    return fly_closed_loop(setup, pre_entry_bank_rad=math.radians(16.0)).guidance_object.lift_to_drag_ratio


def test_the_sensed_lift_to_drag_ratio_settles_at_the_plants_aerodynamic_error(repo):
    assert _ratio(repo, {}) == pytest.approx(0.92 / 1.04, rel=1e-9)
    noisy = {"specific_force_noise_mps2": 0.002, "specific_force_bias_mps2": [0.001, -0.001, 0.001], "noise_seed": 3}
    assert _ratio(repo, noisy) == pytest.approx(0.92 / 1.04, rel=5e-3)
