"""Filling and reading the contract's standard messages, on either runtime.

The functions take message instances (real rclpy classes or the rosbags-based
ones of ``rclpy_compat``) and set or read plain attributes, so the nodes'
message handling is one code path on both.
"""
from __future__ import annotations

from typing import Sequence

__all__ = [
    "NS_PER_S",
    "stamp_ns",
    "set_stamp",
    "set_time",
    "time_ns",
    "fill_vector3_stamped",
    "read_vector3_stamped",
    "fill_odometry",
    "read_odometry",
    "fill_imu",
    "read_imu",
]

NS_PER_S = 1_000_000_000


def set_time(time_msg, t_ns: int) -> None:
    """builtin_interfaces/Time from integer nanoseconds."""
    time_msg.sec, time_msg.nanosec = divmod(int(t_ns), NS_PER_S)


def time_ns(time_msg) -> int:
    return int(time_msg.sec) * NS_PER_S + int(time_msg.nanosec)


def set_stamp(msg, t_ns: int, frame_id: str = "") -> None:
    set_time(msg.header.stamp, t_ns)
    msg.header.frame_id = frame_id


def stamp_ns(msg) -> int:
    return time_ns(msg.header.stamp)


def fill_vector3_stamped(msg, t_ns: int, x: float, y: float, z: float, frame_id: str = ""):
    set_stamp(msg, t_ns, frame_id)
    msg.vector.x, msg.vector.y, msg.vector.z = float(x), float(y), float(z)
    return msg


def read_vector3_stamped(msg) -> tuple[int, float, float, float]:
    return stamp_ns(msg), msg.vector.x, msg.vector.y, msg.vector.z


def _set_xyz(target, values: Sequence[float]) -> None:
    target.x, target.y, target.z = (float(v) for v in values)


def fill_odometry(msg, t_ns: int, position: Sequence[float], orientation_xyzw: Sequence[float],
                  velocity_body: Sequence[float]):
    """nav_msgs/Odometry: pose in ``earth`` (ECEF), twist in ``base_link`` (REP 105, the Odometry convention)."""
    set_stamp(msg, t_ns, "earth")
    msg.child_frame_id = "base_link"
    _set_xyz(msg.pose.pose.position, position)
    q = msg.pose.pose.orientation
    q.x, q.y, q.z, q.w = (float(v) for v in orientation_xyzw)
    _set_xyz(msg.twist.twist.linear, velocity_body)
    _set_xyz(msg.twist.twist.angular, (0.0, 0.0, 0.0))
    return msg


def read_odometry(msg):
    """(stamp_ns, position, orientation_xyzw, velocity_body)."""
    p, q, v = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist.linear
    return stamp_ns(msg), (p.x, p.y, p.z), (q.x, q.y, q.z, q.w), (v.x, v.y, v.z)


def fill_imu(msg, t_ns: int, orientation_xyzw: Sequence[float], specific_force_body: Sequence[float]):
    """sensor_msgs/Imu in ``base_link``; angular velocity unknown (3-DoF): covariance[0] = -1 per the message spec."""
    set_stamp(msg, t_ns, "base_link")
    q = msg.orientation
    q.x, q.y, q.z, q.w = (float(v) for v in orientation_xyzw)
    _set_xyz(msg.linear_acceleration, specific_force_body)
    _set_xyz(msg.angular_velocity, (0.0, 0.0, 0.0))
    msg.angular_velocity_covariance[0] = -1.0
    return msg


def read_imu(msg):
    """(stamp_ns, orientation_xyzw, specific_force_body)."""
    q, a = msg.orientation, msg.linear_acceleration
    return stamp_ns(msg), (q.x, q.y, q.z, q.w), (a.x, a.y, a.z)
