"""The truth dispersions across the run: at their defaults the plant flies the golden bag's recorded truth bit
for bit; set, the direct loop and the in-process nodes fly them identically, and the ground's plan ignores them."""
from __future__ import annotations

import math

import pytest

from reentry_sil.bag import read_messages
from reentry_sil.bag.run_inputs import read_run_inputs
from reentry_sil.regression.golden import GOLDEN_DIR, GOLDEN_TOLERANCE
from reentry_sil.runs import direct_loop
from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop
from reentry_sil.runs.mission import fly_mission, prepare_mission
from reentry_sil.runs.run_parameters import node_parameter_set

DISPERSED = {
    "reentry_sim_node": {
        "entry_flight_path_angle_offset_deg": -0.04, "entry_speed_offset_mps": 6.0, "entry_heading_offset_deg": 0.1,
        "entry_latitude_offset_deg": 0.02, "entry_longitude_offset_deg": -0.03,
        "lift_coefficient_scale": 0.97, "drag_coefficient_scale": 1.03, "mass_scale": 1.02,
        "density_perturbation_altitudes_m": [0.0, 30000.0, 60000.0, 90000.0],
        "density_perturbation_factors": [1.0, 1.06, 0.92, 1.15],
        "bank_actuator_time_constant_s": 0.6, "bank_actuator_rate_limit_deg_s": 15.0,
    },
    "navigation_node": {"latency_steps": 1},
}


def _stamp(msg) -> int:
    return msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec


def test_default_truth_flies_the_golden_bags_recorded_truth(repo, monkeypatch):
    """All defaults: a direct-loop flight with the golden bag's parameters (recorded before the dispersions
    existed, so they take their defaults) produces the bag's /sim/odometry and /sim/imu, every field of every
    step (bit for bit on the machine that made the bag, within GOLDEN_TOLERANCE of each vector's norm on
    another): the plant's numbers are those of the code that made the bag."""
    monkeypatch.chdir(repo)  # the bag's parameter file names the scenario relative to the repository
    inputs = read_run_inputs(repo / GOLDEN_DIR)
    params = {n: {k: v for k, v in p.items() if k != "use_sim_time"} for n, p in inputs.parameters.items()}
    setup = FlightSetup.from_parameters(node_parameter_set(params))
    flown, plants = [], []
    navigate = direct_loop.navigate

    def truth_of(plant):
        t = plant.truth()
        return (plant.stamp_ns, tuple(t.position_ecef_m), tuple(t.orientation_xyzw), tuple(t.velocity_body_mps),
                tuple(t.specific_force_body_mps2))

    def recording_navigate(plant, errors):
        flown.append(truth_of(plant))
        plants[:] = [plant]
        return navigate(plant, errors)

    monkeypatch.setattr(direct_loop, "navigate", recording_navigate)
    fly_closed_loop(setup)
    flown.append(truth_of(plants[0]))  # the stop state: the plant publishes it, the loop does not navigate it
    odom = {_stamp(m.msg): m.msg for m in read_messages(repo / GOLDEN_DIR, ["/sim/odometry"])}
    imu = {_stamp(m.msg): m.msg for m in read_messages(repo / GOLDEN_DIR, ["/sim/imu"])}
    assert len(flown) == len(odom) == len(imu) > 1000
    for stamp, position, orientation, velocity, force in flown:
        o, i = odom[stamp], imu[stamp]
        p, q, v, f = o.pose.pose.position, o.pose.pose.orientation, o.twist.twist.linear, i.linear_acceleration
        for recorded, new in (((p.x, p.y, p.z), position), ((q.x, q.y, q.z, q.w), orientation),
                              ((v.x, v.y, v.z), velocity), ((f.x, f.y, f.z), force)):
            assert _same_vector(recorded, new), (stamp, recorded, new)


def _same_vector(a, b) -> bool:
    """Equal, or within GOLDEN_TOLERANCE of the vector's norm: bit for bit on the machine that recorded the bag,
    the last bits of numpy's SIMD paths on another CPU (measured between two machines: 5e-15 of the norm)."""
    norm = max(abs(x) for x in a)
    return a == b or max(abs(x - y) for x, y in zip(a, b)) <= GOLDEN_TOLERANCE * norm


def test_the_ground_plans_on_the_nominal_truth(repo):
    """on_the_ground() drops the plant's truth dispersions and navigation's latency: the footprint and the
    pre-entry sweep fly the nominal run, as a plan made before flight must."""
    setup = FlightSetup.from_files(repo / "scenarios" / "ixv_nominal.yaml", overrides=DISPERSED)
    nominal = FlightSetup.from_files(setup.scenario.source)
    assert setup.nodes.plant != nominal.nodes.plant
    assert setup.on_the_ground().nodes == nominal.on_the_ground().nodes


def test_modes_agree_with_truth_dispersions(repo, tmp_path):
    """Entry offsets, CL/CD/mass scales, a density profile, a lagged and rate-limited bank actuator and a
    one-step navigation latency, all set: the direct loop and the in-process nodes end in the same state bit
    for bit (latitude and longitude to 4e-16 relative: the bag's NavSatFix carries degrees), the pre-entry
    plan is the nominal one, and the flight differs from the nominal one."""
    setup = prepare_mission(repo / "scenarios" / "ixv_nominal.yaml", None, DISPERSED, check_footprint=False)
    nominal_setup = prepare_mission(repo / "scenarios" / "ixv_nominal.yaml", None, {}, check_footprint=False)
    assert setup.plan.bank_rad == nominal_setup.plan.bank_rad
    direct = fly_mission(setup, tmp_path / "direct", "direct")["terminal"]
    nodes = fly_mission(setup, tmp_path / "nodes", "in-process")["terminal"]
    for key in ("altitude_m", "velocity_mps", "mach", "flight_path_angle_deg", "heading_deg", "heat_load_jpm2"):
        assert nodes[key] == direct[key], key
    for key in ("latitude_deg", "longitude_deg"):
        assert nodes[key] == pytest.approx(direct[key], rel=4e-16), key
    assert nodes["time_s"] == pytest.approx(direct["time_s"], abs=1e-9)
    assert nodes["peaks"] == direct["peaks"]
    nominal = fly_mission(nominal_setup, tmp_path / "nominal", "direct")["terminal"]
    assert not math.isclose(nominal["latitude_deg"], direct["latitude_deg"], rel_tol=1e-9)
    assert abs(nominal["time_s"] - direct["time_s"]) > 1.0
