"""Corridor boundaries: at each boundary point the limit it stands for is met exactly."""
import math

import numpy as np
import pytest

from reentry_common.atmosphere import us76
from reentry_common.corridor import compute_corridor
from reentry_common.earth import STANDARD_GRAVITY_MPS2, WGS84
from reentry_common.flight_quantities import convective_heat_flux_wpm2
from reentry_common.vehicle import load_vehicle

VELOCITIES = np.array([448.58, 800.0, 2000.0, 3500.0, 5000.0, 6500.0, 7400.0])


@pytest.fixture(scope="module")
def ixv():
    v = load_vehicle()
    return v, compute_corridor(v, VELOCITIES)


def _state(vehicle, v, h):
    atm = us76()(h)
    _, cl, cd = vehicle.aero_coefficients(v / atm.speed_of_sound_mps)
    q = 0.5 * atm.density_kgpm3 * v * v
    k = q * vehicle.reference_area_m2 / vehicle.mass_kg
    return atm, q, k * cl, k * cd


def test_heat_flux_boundary_meets_the_heat_flux_limit(ixv):
    """Flying at the heat-flux boundary altitude gives the DKR heat flux of the limit (0.1 %)."""
    vehicle, c = ixv
    for v, h, d in zip(VELOCITIES, c.heat_flux_altitude_m, c.heat_flux_drag_mps2):
        if h <= 0.0:
            continue  # the limit lies below sea level at low speed
        atm, q, lift, drag = _state(vehicle, v, h)
        assert convective_heat_flux_wpm2(atm.density_kgpm3, v, vehicle.nose_radius_m) == pytest.approx(
            vehicle.limits.heat_flux_wpm2, rel=1e-3)
        assert drag == pytest.approx(d, rel=1e-3)


def test_dynamic_pressure_boundary(ixv):
    vehicle, c = ixv
    for v, h, d in zip(VELOCITIES, c.dynamic_pressure_altitude_m, c.dynamic_pressure_drag_mps2):
        atm, q, lift, drag = _state(vehicle, v, h)
        assert q == pytest.approx(vehicle.limits.dynamic_pressure_pa, rel=1e-3)
        assert drag == pytest.approx(d, rel=1e-3)


def test_load_factor_boundary(ixv):
    vehicle, c = ixv
    for v, h, d in zip(VELOCITIES, c.load_factor_altitude_m, c.load_factor_drag_mps2):
        atm, q, lift, drag = _state(vehicle, v, h)
        assert math.hypot(lift, drag) / STANDARD_GRAVITY_MPS2 == pytest.approx(vehicle.limits.load_factor_g, rel=1e-3)
        assert drag == pytest.approx(d, rel=1e-3)


def test_ceiling_boundary_is_equilibrium_glide(ixv):
    """At the ceiling altitude, lift with zero bank balances gravity less the centrifugal term."""
    vehicle, c = ixv
    for v, h, d in zip(VELOCITIES, c.ceiling_altitude_m, c.ceiling_drag_mps2):
        atm, q, lift, drag = _state(vehicle, v, h)
        r = WGS84.equatorial_radius_m + h
        g = WGS84.mu_m3ps2 / r**2
        assert lift == pytest.approx(g - v * v / r, rel=2e-3)
        assert drag == pytest.approx(d, rel=2e-3)


def test_upper_limit_is_the_tightest_path_limit(ixv):
    _, c = ixv
    expected = np.minimum(np.minimum(c.heat_flux_drag_mps2, c.dynamic_pressure_drag_mps2), c.load_factor_drag_mps2)
    np.testing.assert_allclose(c.upper_drag_mps2, expected)
    assert np.all(c.ceiling_drag_mps2 < c.upper_drag_mps2)


def test_terminal_point_lies_inside_the_corridor(ixv):
    """The IXV terminal point (26 km, Mach 1.5 = 448.58 m/s) lies between the ceiling and the upper limit."""
    vehicle, c = ixv
    _, q, lift, drag = _state(vehicle, 448.58, 26e3)
    assert c.ceiling_drag_at(448.58) < drag < c.upper_drag_at(448.58)


def test_no_ceiling_above_circular_speed():
    c = compute_corridor(load_vehicle(), [8200.0])
    assert math.isnan(c.ceiling_drag_mps2[0])
