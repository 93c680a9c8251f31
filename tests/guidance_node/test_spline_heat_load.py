"""The spline profile's heat-load check (thesis L3188-L3198) against independent numbers.

The heat-flux coefficient against the DKR closed form of a constant-coefficient vehicle; the predicted
heat load of a constant-drag profile against its closed form; the transition's against adaptive
quadrature; in a closed-loop IXV flight, the guidance's flown and predicted heat load against the
plant's integrated heat load (its seventh state, RK4); with a binding limit, the flight's heat load
within it, the profile translated up and still within its limitations.
"""
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad

from guidance_node.entry_guidance import GuidanceTarget, build_guidance_model
from guidance_node.parameters import GuidanceParameters
from guidance_node.spline_heat_load import heat_flux_coefficient, transition_heat_load
from guidance_node.spline_profile import initial_spline_profile
from guidance_node.spline_range import SplineBasis
from reentry_common.earth import STANDARD_GRAVITY_MPS2 as G0
from reentry_common.flight_quantities import (
    DKR_REFERENCE_DENSITY_KGPM3,
    DKR_REFERENCE_HEAT_FLUX_WPM2,
    DKR_REFERENCE_SPEED_MPS,
    DKR_SPEED_EXPONENT,
)
from reentry_common.vehicle import AngleOfAttackSchedule, ConstantAero, CorridorLimits, Vehicle, default_vehicle_path

TARGET = GuidanceTarget(math.radians(3.2721), math.radians(-123.1265), 26_000.0, 1.5)
EIP = (math.radians(-4.48), math.radians(173.48))
V_EIP = 7434.85
CD, RN = 0.714, 0.7


@pytest.fixture(scope="module")
def constant_model():
    """A constant-coefficient vehicle (CL 0.5, CD 0.714) with IXV's mass, area, nose and a heat-load limit."""
    v = Vehicle("constant", 1840.0, 7.26, RN, ConstantAero(0.5, CD), AngleOfAttackSchedule([0.0, 1.0], [0.0, 0.0]),
                CorridorLimits(1.0e6, 15_000.0, 4.0, heat_load_jpm2=4.0e8))
    return build_guidance_model(v, *EIP, TARGET)


def dkr_coefficient(speed):
    """``q / sqrt(D)`` in closed form: q = K/sqrt(Rn) sqrt(rho/rho0) (V/Vc)^3.15 with rho = D / (k V^2 CD)."""
    k = 0.5 * 7.26 / 1840.0
    return (DKR_REFERENCE_HEAT_FLUX_WPM2 / math.sqrt(RN) * (speed / DKR_REFERENCE_SPEED_MPS) ** DKR_SPEED_EXPONENT
            / math.sqrt(DKR_REFERENCE_DENSITY_KGPM3 * k * speed * speed * CD))


def test_heat_flux_coefficient_is_the_dkr_closed_form(constant_model):
    """With constant CD, ``q = C(V) sqrt(D)`` holds exactly: C from the drag on the constant-heat-flux curve
    equals the DKR closed form at every speed (also where the curve's altitude is clamped at 0 m)."""
    speeds = np.array([400.0, 1500.0, 3000.0, 5000.0, 7000.0, 7800.0])
    np.testing.assert_allclose(heat_flux_coefficient(constant_model.drag_model, speeds),
                               [dkr_coefficient(v) for v in speeds], rtol=1e-12)


def test_predicted_heat_load_of_a_constant_drag_profile_is_its_closed_form(constant_model):
    """Every spline node at D0: the profile is D0 from V4 to V, and its heat load is ``int C(v)/sqrt(D0) dv``
    (``dt = -dV/D``); with C = a V^2.15 (constant CD) that is ``a (V^3.15 - V4^3.15) / (3.15 sqrt(D0))``.
    The prediction less its transition part equals it (C linear between the 10 m/s grid points: 1e-5)."""
    law = initial_spline_profile(GuidanceParameters(profile="spline"), constant_model, TARGET, V_EIP)
    d0 = 12.0
    law.d[3:] = d0
    law.c = law._slope_through_node4()
    a = dkr_coefficient(1000.0) / 1000.0 ** (DKR_SPEED_EXPONENT - 1.0)
    v4 = law.speeds[3]
    for speed in (7300.0, 6000.0, 4000.0, 2500.0):
        total, _ = law._heat_load_to_go(law.d, speed, 0.5 * speed * speed)
        spline_part = total - law._transition_heat_load_below_node4(d0)
        closed = a * (speed ** DKR_SPEED_EXPONENT - v4 ** DKR_SPEED_EXPONENT) / (DKR_SPEED_EXPONENT * math.sqrt(d0))
        assert spline_part == pytest.approx(closed, rel=1e-5), speed


def test_transition_heat_load_equals_adaptive_quadrature(constant_model):
    """``Q_T = int C(V(E)) / (sqrt(D(E)) V(E)) dE`` on the energy line, altitude linear in E: the 8-point
    Gauss-Legendre value against ``scipy.integrate.quad`` of the closed-form integrand."""
    grid = constant_model.corridor.velocity_mps
    c_grid = heat_flux_coefficient(constant_model.drag_model, grid)
    ef, hf, df = 0.5 * 450.0 ** 2 + G0 * 26_000.0, 26_000.0, 9.0
    e4, h4 = 0.5 * 1500.0 ** 2 + G0 * 38_000.0, 38_000.0
    slope = 3.0e-6

    def integrand(e):
        h = hf + (e - ef) * (h4 - hf) / (e4 - ef)
        v = math.sqrt(2.0 * (e - G0 * h))
        return dkr_coefficient(v) / (math.sqrt(df + slope * (e - ef)) * v)

    expected = quad(integrand, ef, e4, epsrel=1e-10)[0]
    assert transition_heat_load(ef, hf, e4, h4, df, ef, slope, grid, c_grid) == pytest.approx(expected, rel=1e-4)


def _flight(tmp_path: Path, heat_load_limit_jpm2: float):
    """The IXV case with the spline profile (equidistant), pre-entry bank 16 deg, the onboard vehicle file
    with this heat-load limit (the plant's vehicle unchanged)."""
    from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop
    from tests.conftest import REPO

    text = default_vehicle_path().read_text().replace(
        "table_file: ixv_aero.csv", f"table_file: {default_vehicle_path().with_name('ixv_aero.csv')}")
    vehicle = tmp_path / f"ixv_heat_{heat_load_limit_jpm2:.0f}.yaml"
    vehicle.write_text(text + f"  heat_load_jpm2: {heat_load_limit_jpm2:.1f}\n")
    setup = FlightSetup.from_files(REPO / "scenarios" / "ixv_nominal.yaml", overrides={
        "guidance_node": {"profile": "spline", "vehicle_file": str(vehicle)}})
    return fly_closed_loop(setup, pre_entry_bank_rad=math.radians(16.0))


@pytest.fixture(scope="module")
def free_flight(tmp_path_factory):
    """A limit far above the flight's heat load: the check predicts and never acts."""
    return _flight(tmp_path_factory.mktemp("heat"), 1.0e12)


def test_flown_and_predicted_heat_load_match_the_plants(free_flight):
    """The guidance's flown heat load (navigated DKR heat flux, trapezoidal over 1 s steps) equals the plant's
    integrated heat load at every step within 0.2 %; its prediction (flown + along the profile) equals the
    plant's final heat load within 1 % from the connection phase on (the vehicle then follows the profile;
    early in the heat-flux peak it is still below the profile's drag, and the prediction low by up to 17 %)."""
    final = free_flight.points[-1].heat_load_jpm2
    status = [dict(o.profile_status) for o in free_flight.guidance]
    for st, pt in zip(status[10:], free_flight.points[10:]):
        assert st["heat_load_flown_jpm2"] == pytest.approx(pt.heat_load_jpm2, rel=2e-3)
        assert st["heat_load_translation_mps2"] == 0.0
    phases = [o.phase.value for o in free_flight.guidance]
    for name in ("connection", "straight_line", "transition"):
        assert status[phases.index(name)]["heat_load_predicted_jpm2"] == pytest.approx(final, rel=1e-2), name


def test_a_binding_heat_load_limit_translates_the_profile_up_and_is_kept(free_flight, tmp_path):
    """A limit 3 % below the free flight's heat load: the check translates the nodes up (more drag), the
    plant's heat load ends within the limit (0.1 % for the prediction's error), the profile still to be
    flown stays within its limitations, and the flight, shorter, still ends at the triggered Mach."""
    limit = 0.97 * free_flight.points[-1].heat_load_jpm2
    flight = _flight(tmp_path, limit)
    assert flight.stop_reason == "mach_trigger"
    assert flight.points[-1].heat_load_jpm2 <= 1.001 * limit
    status = [dict(o.profile_status) for o in flight.guidance]
    assert sum(st["heat_load_translation_mps2"] > 0.0 for st in status) > 100
    assert all(st["heat_load_translation_mps2"] >= 0.0 for st in status)
    lim = flight.guidance_object.law.limits
    for out, pt in zip(flight.guidance, flight.points):
        if out.phase.value in ("pre_entry", "transition"):
            continue
        v = np.array(out.profile.speeds_mps)
        d = np.nan_to_num(np.array(out.profile.drags_mps2))
        x = np.linspace(v[3], min(pt.speed_mps, v[13]), 200)
        ref = SplineBasis(v).rows(x) @ d
        assert np.all(ref >= lim.lower_at(x) - 1e-2) and np.all(ref <= lim.upper_at(x) + 1e-2), out.phase


def test_no_heat_load_limit_no_check_and_no_status():
    """Without ``limits.heat_load_jpm2`` (the shipped vehicle) the check is off: no heat-load status values
    (the golden bag's status messages are unchanged)."""
    from reentry_common.vehicle import load_vehicle

    model = build_guidance_model(load_vehicle(), *EIP, TARGET)
    law = initial_spline_profile(GuidanceParameters(profile="spline"), model, TARGET, V_EIP)
    assert not law.heat_load_check
    assert not any(k.startswith("heat_load") for k, _ in law.status_values())
