"""A deterministic, realistic message mix (the contract's topics, one step per sim second).

Used by the tests and ``scripts/bench_bag_writer.py``: every message type of a run, with
values that change from step to step (so compression is not flattered by repeats).
"""
from __future__ import annotations

import math
from typing import Iterator

import numpy as np

from .schema import typestore

__all__ = ["MIX_TOPICS", "step_messages", "realistic_mix"]

# topic -> type, as in reentry_common.topics (kept here so samples do not move with the draft)
MIX_TOPICS: dict[str, str] = {
    "/clock": "rosgraph_msgs/msg/Clock",
    "/sim/odometry": "nav_msgs/msg/Odometry",
    "/sim/imu": "sensor_msgs/msg/Imu",
    "/sim/navsat": "sensor_msgs/msg/NavSatFix",
    "/sim/flight_path": "geometry_msgs/msg/Vector3Stamped",
    "/sim/aero": "geometry_msgs/msg/Vector3Stamped",
    "/sim/loads": "geometry_msgs/msg/Vector3Stamped",
    "/sim/heating": "geometry_msgs/msg/Vector3Stamped",
    "/sim/corridor": "diagnostic_msgs/msg/DiagnosticArray",
    "/nav/odometry": "nav_msgs/msg/Odometry",
    "/nav/imu": "sensor_msgs/msg/Imu",
    "/guidance/drag": "geometry_msgs/msg/Vector3Stamped",
    "/guidance/lateral": "geometry_msgs/msg/Vector3Stamped",
    "/guidance/range": "geometry_msgs/msg/Vector3Stamped",
    "/control/bank_command": "geometry_msgs/msg/Vector3Stamped",
}


def step_messages(k: int) -> list[tuple[str, str, object]]:
    """The messages of step ``k`` (sim time ``k`` s): ``(topic, msgtype, rosbags message)``."""
    T = typestore().types
    t = T["builtin_interfaces/msg/Time"](sec=k, nanosec=0)

    def hdr(frame: str):
        return T["std_msgs/msg/Header"](stamp=t, frame_id=frame)

    def v3(x: float, y: float, z: float):
        return T["geometry_msgs/msg/Vector3"](x=float(x), y=float(y), z=float(z))

    def v3s(x: float, y: float, z: float):
        return T["geometry_msgs/msg/Vector3Stamped"](header=hdr(""), vector=v3(x, y, z))

    s = math.sin(0.01 * k)
    c = math.cos(0.01 * k)
    q = T["geometry_msgs/msg/Quaternion"](x=0.1 * s, y=0.2 * c, z=0.3 * s * c,
                                          w=math.sqrt(max(0.0, 1 - 0.01 * s * s - 0.04 * c * c
                                                          - 0.09 * (s * c) ** 2)))
    cov = np.zeros(36)
    cov[0] = 1e-3 * (1 + s)

    def odom(bias: float):
        pose = T["geometry_msgs/msg/Pose"](
            position=T["geometry_msgs/msg/Point"](x=6.4e6 * c + bias, y=1.1e6 * s, z=2.0e5 - 90.0 * k),
            orientation=q)
        twist = T["geometry_msgs/msg/Twist"](linear=v3(7500.0 - 3.1 * k, 0.01 * s, -120.0 * c),
                                             angular=v3(0.0, 0.0, 0.0))
        return T["nav_msgs/msg/Odometry"](
            header=hdr("earth"), child_frame_id="base_link",
            pose=T["geometry_msgs/msg/PoseWithCovariance"](pose=pose, covariance=cov.copy()),
            twist=T["geometry_msgs/msg/TwistWithCovariance"](twist=twist, covariance=cov.copy()))

    def imu(scale: float):
        ang = np.zeros(9)
        ang[0] = -1.0
        return T["sensor_msgs/msg/Imu"](
            header=hdr("base_link"), orientation=q, orientation_covariance=np.zeros(9),
            angular_velocity=v3(0, 0, 0), angular_velocity_covariance=ang,
            linear_acceleration=v3(-9.0 * scale * (1 + s), 0.2 * c, 3.0 * scale),
            linear_acceleration_covariance=np.zeros(9))

    levels = [0, 0, 1 if k % 7 == 0 else 0, 0]
    names = ["heat_flux", "dynamic_pressure", "load_factor", "ceiling"]
    KV = T["diagnostic_msgs/msg/KeyValue"]
    status = [T["diagnostic_msgs/msg/DiagnosticStatus"](
        level=levels[i], name=f"corridor/{n}", message=["OK", "WARN"][levels[i]],
        hardware_id="reentry_sim_node",
        values=[KV(key="value", value=repr(100.0 * i + s)), KV(key="limit", value=repr(500.0 * (i + 1))),
                KV(key="margin", value=repr(0.5 - 0.1 * i * c))]) for i, n in enumerate(names)]
    nav = T["sensor_msgs/msg/NavSatStatus"](status=0, service=1)
    fix = T["sensor_msgs/msg/NavSatFix"](
        header=hdr("earth"), status=nav, latitude=10.0 * s, longitude=-20.0 + 0.05 * k,
        altitude=120000.0 - 80.0 * k, position_covariance=np.zeros(9), position_covariance_type=0)
    msgs = [
        ("/clock", T["rosgraph_msgs/msg/Clock"](clock=t)),
        ("/sim/odometry", odom(0.0)),
        ("/sim/imu", imu(1.0)),
        ("/sim/navsat", fix),
        ("/sim/flight_path", v3s(7500.0 - 3.1 * k, -0.02 * c, 1.5 + 0.001 * k)),
        ("/sim/aero", v3s(25.0 - 0.01 * k, 0.7, 0.5 * s)),
        ("/sim/loads", v3s(9.0 * (1 + s), 5000.0 + 10.0 * k, 1.2 + 0.1 * s)),
        ("/sim/heating", v3s(4.0e5 * (1 + c), 1.0e6 * k, 3.0 * (1 + s))),
        ("/sim/corridor", T["diagnostic_msgs/msg/DiagnosticArray"](header=hdr(""), status=status)),
        ("/nav/odometry", odom(1.5)),
        ("/nav/imu", imu(1.01)),
        ("/guidance/drag", v3s(9.5 + s, 9.0 * (1 + s), 5000.0 + 10.0 * k)),
        ("/guidance/lateral", v3s(1.0 if k % 200 < 100 else -1.0, 0.01 * s, 0.05)),
        ("/guidance/range", v3s(2.0e6 - 7000.0 * k, 2.0e6 - 6990.0 * k, float(k // 500))),
        ("/control/bank_command", v3s(0.8 * c, 0.9 * c, math.cos(0.8 * c))),
    ]
    return [(topic, MIX_TOPICS[topic], m) for topic, m in msgs]


def realistic_mix(steps: int, start: int = 0) -> Iterator[tuple[str, str, int, bytes, object]]:
    """``(topic, msgtype, log_time_ns, cdr_bytes, msg)`` for steps ``start .. start+steps-1``."""
    store = typestore()
    for k in range(start, start + steps):
        for topic, msgtype, msg in step_messages(k):
            yield topic, msgtype, k * 1_000_000_000, bytes(store.serialize_cdr(msg, msgtype)), msg
