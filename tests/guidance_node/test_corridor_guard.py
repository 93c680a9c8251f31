"""The corridor guard (guidance_node.corridor_guard): the scale height against the US76 stratopause's closed form,
the drag rate against a finite difference of the guidance's drag model along the motion, and the cap in guidance."""
import math

import pytest

from guidance_node.corridor_guard import drag_rate_mps3, drag_reference_cap_mps2, scale_height_m
from guidance_node.entry_guidance import EntryGuidance, GuidanceTarget, Phase, build_guidance_model
from guidance_node.navigation_state import NavigationState
from guidance_node.parameters import GuidanceParameters
from reentry_common.atmosphere import us76
from reentry_common.earth import WGS84
from reentry_common.vehicle import load_vehicle

TARGET = GuidanceTarget(math.radians(3.2721), math.radians(-123.1265), 26_000.0, 1.5)
EIP = (math.radians(-4.48), math.radians(173.48))


@pytest.fixture(scope="module")
def model():
    return build_guidance_model(load_vehicle(), *EIP, TARGET)


def _gravity(altitude_m):
    r = WGS84.equatorial_radius_m + altitude_m
    return WGS84.mu_m3ps2 / (r * r)


def test_scale_height_in_the_isothermal_stratopause_is_r_t_over_g():
    """US76 (NOAA 1976, table 4) is isothermal at 270.65 K from 47 to 51 km geopotential: there the density falls
    with ``Hs = R T / g`` (hydrostatics of an ideal gas, R = 287.053 J/kg/K), g at the altitude (the standard's
    geometric altitude: 49 km is 48.6 km geopotential)."""
    h = 49_000.0
    g = 9.80665 * (6_356_766.0 / (6_356_766.0 + h)) ** 2
    assert scale_height_m(us76(), h) == pytest.approx(287.053 * 270.65 / g, rel=5e-3)


@pytest.mark.parametrize("speed, altitude, gamma_deg", [(6000.0, 60e3, -2.0), (4500.0, 50e3, -1.0),
                                                         (7000.0, 70e3, 0.5)])
def test_drag_rate_is_the_drag_models_rate_along_the_motion(model, speed, altitude, gamma_deg):
    """dD/dt of the closed form against a central difference (0.5 s) of the guidance's drag model (US76, the
    vehicle's CD(Mach)) along the straight motion ``h + V sin(gamma) t``, ``V + Vdot t``: within 3 % (the closed
    form holds the drag coefficient and the scale height constant)."""
    dm = model.drag_model
    gamma = math.radians(gamma_deg)
    drag = dm.drag_mps2(speed, altitude)
    speed_rate = -drag - _gravity(altitude) * math.sin(gamma)

    def drag_at(t):
        return dm.drag_mps2(speed + speed_rate * t, altitude + speed * math.sin(gamma) * t)

    finite = (drag_at(0.5) - drag_at(-0.5)) / 1.0
    rate = drag_rate_mps3(drag, speed, gamma, scale_height_m(dm.atmosphere, altitude), _gravity(altitude))
    assert rate == pytest.approx(finite, rel=0.03)


def test_the_cap_takes_what_the_motion_adds_and_never_more_than_the_limit_less_the_margin():
    """Hand numbers: limit 32, margin 0.5, a drag rising 0.4 m/s^3 over 10 s caps at 27.5; a falling drag at 31.5;
    a drag rising 4 m/s^3 at zero."""
    assert drag_reference_cap_mps2(32.0, 0.5, 0.4, 10.0) == pytest.approx(27.5)
    assert drag_reference_cap_mps2(32.0, 0.5, -0.4, 10.0) == pytest.approx(31.5)
    assert drag_reference_cap_mps2(32.0, 0.5, 4.0, 10.0) == 0.0


def _nav(speed, altitude, gamma_deg, drag):
    return NavigationState(100.0, *EIP, altitude, speed, math.radians(gamma_deg), math.radians(86.69), drag,
                           0.5 * us76().density_and_speed_of_sound(altitude)[0] * speed * speed)


@pytest.mark.parametrize("profile", ["shuttle", "spline"])
def test_the_guard_caps_a_dive_onto_the_upper_limit_and_leaves_level_flight_alone(model, profile):
    """After pre-entry, with the guard on (10 s, and a margin of 2.2 g so that it reaches the first profile's 6-9
    m/s^2): diving at 2.4 deg at 5500 m/s with 26 m/s^2 of drag (the far_from_dynamic_pressure near-edge flight
    that overshot the load-factor limit), the reference is the upper limit 10 s ahead less the margin and the drag
    the dive adds (hand-computed from the module's formulas); the same state level (its drag falling) is not
    capped. With the guard off the reference is the law's."""
    dive, level = _nav(5500.0, 54e3, -2.4, 26.0), _nav(5500.0, 54e3, 0.0, 26.0)
    refs = {}
    for horizon in (0.0, 10.0):
        for name, state in (("dive", dive), ("level", level)):
            params = GuidanceParameters(profile=profile, corridor_guard_horizon_s=horizon,
                                        spline_corridor_guard_horizon_s=horizon, corridor_guard_margin_g=2.2)
            g = EntryGuidance(params, model, TARGET, pre_entry_bank_rad=math.radians(40.0))
            g.update(_nav(7400.0, 80e3, -1.0, 1.0))  # the handover (pre-entry is over)
            for _ in range(5):  # the spline's handover translation: one Newton search per step, then the law's own
                out = g.update(state)
            assert out.phase != Phase.PRE_ENTRY and getattr(g.law, "_translation", None) is None
            refs[horizon, name] = out.drag_reference_mps2
    g0, gravity = 9.80665, _gravity(54e3)
    sin_gamma = math.sin(math.radians(-2.4))
    rate = 26.0 * (-5500.0 * sin_gamma / scale_height_m(us76(), 54e3) + 2.0 * (-26.0 - gravity * sin_gamma) / 5500.0)
    cap = model.corridor.upper_at(5500.0 - (26.0 + gravity * sin_gamma) * 10.0) - 2.2 * g0 - 10.0 * rate
    assert 0.0 < cap < refs[0.0, "dive"]
    assert refs[10.0, "dive"] == pytest.approx(cap)
    assert refs[10.0, "level"] == refs[0.0, "level"]
