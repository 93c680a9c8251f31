"""Truth outputs round trip: the navigation solution rebuilt from the contract's frames equals the plant's."""
import math

import pytest

from reentry_common.earth import WGS84, eci_state_from_earth_relative
from reentry_common.navigation_solution import navigation_solution_from_body
from reentry_common.vehicle import load_vehicle
from reentry_sim_node.dynamics import EntryDynamics
from reentry_sim_node.truth_outputs import truth_outputs


@pytest.mark.parametrize("t,bank_deg", [(0.0, 0.0), (400.0, 55.0), (1200.0, -70.0)])
def test_navigation_state_from_truth_topics_matches_the_flight_point(t, bank_deg):
    """ECEF position + quaternion + body velocity + body specific force give back (by an independent
    path through scipy rotations) the plant's geodetic position, speed, angles, drag and lift."""
    dyn = EntryDynamics(load_vehicle())
    r, v = eci_state_from_earth_relative(WGS84, t, math.radians(-3.0), math.radians(170.0), 62e3, 6200.0,
                                         math.radians(-1.5), math.radians(80.0))
    bank = math.radians(bank_deg)
    out = truth_outputs(dyn, t, [*r, *v, 0.0], bank)
    nav = navigation_solution_from_body(t, out.position_ecef_m, out.orientation_xyzw, out.velocity_body_mps,
                                     out.specific_force_body_mps2)
    fp = out.flight
    assert nav.latitude_rad == pytest.approx(fp.latitude_rad, abs=1e-12)
    assert nav.longitude_rad == pytest.approx(fp.longitude_rad, abs=1e-12)
    assert nav.altitude_m == pytest.approx(fp.altitude_m, abs=1e-6)
    assert nav.speed_mps == pytest.approx(fp.speed_mps, rel=1e-12)
    assert nav.flight_path_angle_rad == pytest.approx(fp.flight_path_angle_rad, abs=1e-10)
    assert nav.heading_rad == pytest.approx(fp.heading_rad, abs=1e-10)
    assert nav.drag_mps2 == pytest.approx(fp.drag_mps2, rel=1e-9)
    assert nav.lift_mps2 == pytest.approx(fp.lift_mps2, rel=1e-9)


@pytest.mark.parametrize("bank_deg,heading_deg,latitude_deg", [(0.0, 80.0, -3.0), (35.0, 80.0, -3.0),
                                                               (-70.0, 200.0, 40.0), (120.0, 330.0, -25.0)])
def test_sensed_side_lift_is_lift_times_sine_of_bank(bank_deg, heading_deg, latitude_deg):
    """The lift's horizontal part from the truth topics is ``L sin(bank)`` of the plant (positive bank:
    lift to the right of the velocity, the bank that turns the vehicle right), for any heading and latitude."""
    dyn = EntryDynamics(load_vehicle())
    r, v = eci_state_from_earth_relative(WGS84, 300.0, math.radians(latitude_deg), math.radians(20.0), 60e3,
                                         5500.0, math.radians(-2.0), math.radians(heading_deg))
    out = truth_outputs(dyn, 300.0, [*r, *v, 0.0], math.radians(bank_deg))
    nav = navigation_solution_from_body(300.0, out.position_ecef_m, out.orientation_xyzw, out.velocity_body_mps,
                                        out.specific_force_body_mps2)
    assert nav.lift_side_mps2 == pytest.approx(out.flight.lift_mps2 * math.sin(math.radians(bank_deg)), abs=1e-9)


def test_body_velocity_lies_in_the_symmetry_plane_below_the_nose():
    """No sideslip: v_body = V (cos a, 0, -sin a) in REP 103 body axes."""
    dyn = EntryDynamics(load_vehicle())
    r, v = eci_state_from_earth_relative(WGS84, 0.0, 0.0, 0.0, 70e3, 7000.0, 0.0, 1.0)
    out = truth_outputs(dyn, 0.0, [*r, *v, 0.0], math.radians(30.0))
    a = out.flight.alpha_rad
    assert out.velocity_body_mps == pytest.approx((7000.0 * math.cos(a), 0.0, -7000.0 * math.sin(a)), abs=1e-6)
