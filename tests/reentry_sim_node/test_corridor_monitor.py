"""Corridor monitoring levels and margins for hand-made flight points."""
import math

import pytest

from reentry_common.vehicle import CorridorLimits
from reentry_sim_node.corridor_monitor import ERROR, OK, WARN, corridor_statuses
from reentry_sim_node.dynamics import FlightPoint

LIMITS = CorridorLimits(heat_flux_wpm2=1.0e6, dynamic_pressure_pa=10_000.0, load_factor_g=3.0)


def _fp(**kw):
    base = dict(time_s=0.0, latitude_rad=0.0, longitude_rad=0.0, altitude_m=50e3, speed_mps=5000.0,
                flight_path_angle_rad=0.0, heading_rad=0.0, inertial_speed_mps=5400.0, mach=15.0, alpha_rad=0.7,
                cl=0.5, cd=0.714, density_kgpm3=1e-3, dynamic_pressure_pa=5000.0, drag_mps2=14.0, lift_mps2=9.8,
                load_factor_g=1.7, heat_flux_wpm2=5e5, heat_load_jpm2=1e8, bank_rad=0.0, gravity_mps2=9.65,
                radius_m=6.428e6)
    base.update(kw)
    return FlightPoint(**base)


def test_levels_and_margins():
    """Margins are the fraction of each limit left; WARN under the warn margin, ERROR past the limit."""
    st = {s.name: s for s in corridor_statuses(_fp(heat_flux_wpm2=9.5e5, dynamic_pressure_pa=11_000.0), LIMITS, 0.1)}
    assert st["heat_flux"].level == WARN and st["heat_flux"].margin == pytest.approx(0.05)
    assert st["dynamic_pressure"].level == ERROR and st["dynamic_pressure"].margin == pytest.approx(-0.1)
    assert st["load_factor"].level == OK and st["load_factor"].margin == pytest.approx(1 - 1.7 / 3.0)


def test_ceiling_status_from_its_closed_form():
    """Ceiling drag (g - V^2/r - 2 w V cos(phi) sin(psi) - w^2 r cos^2(phi)) / (L/D) (Vinh eq. 2-57, gamma 0),
    by hand for a northbound and an eastbound point at 30 deg: flying with less drag than that is a WARN."""
    w = 7.292115e-5
    for heading_deg, sin_psi in ((0.0, 0.0), (90.0, 1.0)):
        phi = math.radians(30.0)
        fp = _fp(latitude_rad=phi, heading_rad=math.radians(heading_deg))
        g_eff = 9.65 - 2 * w * 5000.0 * math.cos(phi) * sin_psi - w * w * 6.428e6 * math.cos(phi) ** 2
        ceiling = (g_eff - 5000.0**2 / 6.428e6) / (0.5 / 0.714)
        st = {s.name: s for s in corridor_statuses(fp, LIMITS, 0.1)}["ceiling"]
        assert st.limit == pytest.approx(ceiling, rel=1e-12)
    assert st.limit < (9.65 - 5000.0**2 / 6.428e6) / (0.5 / 0.714) - 0.5  # eastward: under the thesis ceiling
    fp = _fp()
    assert st.level == OK  # 14 m/s^2 > ceiling
    low = {s.name: s for s in corridor_statuses(_fp(drag_mps2=1.0), LIMITS, 0.1)}["ceiling"]
    assert low.level == WARN and low.margin < 0


def test_no_limits_means_ok():
    st = corridor_statuses(_fp(), CorridorLimits(), 0.1)
    assert all(s.level == OK for s in st[:3]) and all(math.isinf(s.margin) for s in st[:3])
