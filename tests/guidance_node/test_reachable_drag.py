"""The reachable drag (thesis Fig. 90) against the truth plant: the onboard curve, integrated from a state on the
longitudinal equations of a spherical Earth, is compared with the drag the plant (3-DoF in ECI, J2, WGS84, its own
integrator) flies at the same constant bank from the same state. And the cap it puts on the spline's upper
limitation: no higher than the curve over the curve's speeds, never below the lower limitation, unchanged
elsewhere."""
import math
from pathlib import Path

import numpy as np
import pytest

from guidance_node.drag_model import DragModel
from guidance_node.reachable_drag import reachable_drag
from guidance_node.spline_geometry import Limitations
from reentry_common.scenario import load_scenario
from reentry_common.vehicle import load_vehicle
from reentry_sim_node.dynamics import EntryDynamics
from reentry_sim_node.entry_plant import EntryPlant

REPO = Path(__file__).resolve().parents[2]
IXV = load_scenario(REPO / "scenarios" / "ixv_nominal.yaml")
VEHICLE = load_vehicle()


def _plant_at_drag(bank_rad: float, drag_mps2: float) -> tuple[EntryPlant, object]:
    """The IXV plant flown at ``bank_rad`` from the entry interface until its drag reaches ``drag_mps2``."""
    plant = EntryPlant(EntryDynamics(VEHICLE), IXV)
    point = plant.flight_point()
    while point.drag_mps2 < drag_mps2:
        point = plant.step(bank_rad)
    return plant, point


@pytest.mark.parametrize("start_bank_deg", [30.0, 70.0])
def test_the_curve_follows_the_plant_flown_at_the_largest_bank(start_bank_deg):
    """From the hand-over drag (1.4 m/s^2) reached at a gentle and at a steep pre-entry bank, the plant flown at 90 deg
    of bank and the onboard curve (8 s steps, interpolated in speed) agree within 3 % of the drag at every second of
    the flight up to 30 m/s^2 of drag (1.4 % and 0.9 % at most; the same with 2 s steps: the error is the model's)."""
    plant, p = _plant_at_drag(math.radians(start_bank_deg), 1.4)
    v, d = reachable_drag(DragModel(VEHICLE), p.altitude_m, p.speed_mps, p.flight_path_angle_rad, p.latitude_rad,
                          p.heading_rad, math.radians(90.0), lambda s: math.inf, 4000.0)
    flown = [p]
    while flown[-1].drag_mps2 < 30.0:
        flown.append(plant.step(math.radians(90.0)))
    fv = np.array([q.speed_mps for q in flown])
    fd = np.array([q.drag_mps2 for q in flown])
    assert len(flown) > 60 and v[-1] < fv[-1]
    # as the cap uses it: the curve interpolated in speed, at every second of the plant's flight
    err = np.abs(np.interp(fv, v[::-1], d[::-1]) - fd) / fd
    assert float(np.max(err)) < 0.03, float(np.max(err))


def test_the_curve_ends_on_the_upper_limitation():
    """With an upper limitation in the way the curve stops where it reaches it, and its last point lies on it."""
    _, p = _plant_at_drag(math.radians(70.0), 1.4)
    v, d = reachable_drag(DragModel(VEHICLE), p.altitude_m, p.speed_mps, p.flight_path_angle_rad, p.latitude_rad,
                          p.heading_rad, math.radians(90.0), lambda s: 6.0, 4000.0)
    assert d[-1] == 6.0 and np.all(d[:-1] < 6.0) and np.all(np.diff(v) < 0.0)


def test_the_cap_lowers_the_upper_limitation_only_over_the_curve():
    """Over the curve's speeds the upper limitation is min(upper, curve), never below the lower; elsewhere as it
    was."""
    grid = np.arange(4000.0, 8001.0, 10.0)
    lim = Limitations(grid, np.full(grid.size, 2.0), np.full(grid.size, 10.0))
    curve_v = np.array([7500.0, 7000.0, 6500.0])
    curve_d = np.array([1.0, 5.0, 10.0])
    capped = lim.capped_above(curve_v, curve_d)
    assert capped.upper_at(7250.0) == pytest.approx(3.0)  # the curve, linear between its points
    assert capped.upper_at(7500.0) == pytest.approx(2.0)  # the curve (1.0) is below the lower limitation
    assert capped.upper_at(7600.0) == pytest.approx(10.0) and capped.upper_at(6000.0) == pytest.approx(10.0)
    assert np.array_equal(capped.lower_mps2, lim.lower_mps2)


def test_the_spline_law_caps_its_upper_limitation_at_the_hand_over_and_the_correction_respects_it():
    """The spline profile at a shallow hand-over (-0.5 deg, 79.8 km, 7425 m/s): its upper limitation is capped by
    the reachable drag from that state, so the correction for a near target (2300 km to go) stops short of it
    (the profile the vehicle cannot fly is not asked for), while the same law without the cap reaches it
    (tests/guidance_node/test_spline_profile.py, the hand-over translation)."""
    from guidance_node.drag_model import specific_energy_jpkg
    from guidance_node.entry_guidance import GuidanceTarget, build_guidance_model
    from guidance_node.navigation_state import NavigationState
    from guidance_node.parameters import GuidanceParameters
    from guidance_node.spline_profile import initial_spline_profile
    from reentry_common.topics import GuidancePhase as Phase

    target = GuidanceTarget(math.radians(3.2721), math.radians(-123.1265), 26_000.0, 1.5)
    model = build_guidance_model(VEHICLE, math.radians(-4.48), math.radians(173.48), target)
    nav = NavigationState(270.0, 0.0, 0.0, 79_800.0, 7425.0, math.radians(-0.5), 0.0, 1.48, 480.0)
    energy = specific_energy_jpkg(nav.speed_mps, nav.altitude_m)
    predicted = {}
    for bank_deg in (90.0, 0.0):
        law = initial_spline_profile(GuidanceParameters(profile="spline", spline_mode="far_from_dynamic_pressure",
                                                        spline_reachable_bank_deg=bank_deg), model, target, 7434.85)
        uncapped = law.limits
        law.prepare(Phase.PRE_ENTRY, Phase.HEAT_FLUX_PEAK, nav, energy)
        if bank_deg:
            v, d = law.reachable_speeds_mps, law.reachable_drags_mps2
            assert v[0] == nav.speed_mps and d[0] == pytest.approx(DragModel(VEHICLE).drag_mps2(7425.0, 79_800.0))
            on = (law.limits.velocity_mps <= v[0]) & (law.limits.velocity_mps >= v[-1])
            cap = np.interp(law.limits.velocity_mps[on], v[::-1], d[::-1])
            assert np.all(law.limits.upper_mps2[on] <= np.maximum(cap, law.limits.lower_mps2[on]) + 1e-12)
            assert np.max(uncapped.upper_mps2[on] - law.limits.upper_mps2[on]) > 4.0  # it binds, by m/s^2
        else:
            assert np.array_equal(law.limits.upper_mps2, uncapped.upper_mps2)
        while law._translate_stage(nav.speed_mps, 2_300_000.0):  # the handover translation's steps
            pass
        predicted[bank_deg] = law.predict_range(nav.speed_mps, energy)
    assert predicted[0.0] == pytest.approx(2_300_000.0, abs=50.0)
    assert predicted[90.0] > 2_300_000.0 + 100_000.0
