"""Clocks: system, steady and ROS time with a sim-time override (rclpy/clock.py, rcl/time.c).

``ROSClock`` calls the jump handlers of its timers the way rcl calls a timer's jump callback
(before and after every change of the override, and on activation / deactivation).
"""
import threading
import time as _time
from enum import IntEnum

from rclpy_compat.clock_type import ClockType
from rclpy_compat.time import Time

__all__ = ['Clock', 'ClockChange', 'ClockType', 'ROSClock']


class ClockChange(IntEnum):
    ROS_TIME_NO_CHANGE = 1
    ROS_TIME_ACTIVATED = 2
    ROS_TIME_DEACTIVATED = 3
    SYSTEM_TIME_NO_CHANGE = 4


class Clock:

    def __new__(cls, *, clock_type=ClockType.SYSTEM_TIME):
        if not isinstance(clock_type, ClockType):
            raise TypeError('Clock type must be a ClockType enum')
        if clock_type == ClockType.ROS_TIME and cls is Clock:
            cls = ROSClock
        self = super().__new__(cls)
        self._clock_type = clock_type
        self._lock = threading.Lock()
        self._jump_handlers = []
        self._ros_time_active = False
        self._ros_time = 0
        return self

    @property
    def clock_type(self):
        return self._clock_type

    def __repr__(self):
        return f'Clock(clock_type={self._clock_type.name})'

    def _now_ns(self):
        if self._clock_type == ClockType.STEADY_TIME:
            return _time.monotonic_ns()
        if self._clock_type == ClockType.ROS_TIME and self._ros_time_active:
            return self._ros_time
        return _time.time_ns()

    def now(self):
        return Time(nanoseconds=self._now_ns(), clock_type=self._clock_type)

    def _add_jump_handler(self, handler):
        # handler(before_jump: bool, clock_change: ClockChange, delta_ns: int)
        with self._lock:
            self._jump_handlers.append(handler)

    def _remove_jump_handler(self, handler):
        with self._lock:
            if handler in self._jump_handlers:
                self._jump_handlers.remove(handler)


class ROSClock(Clock):

    def __new__(cls):
        return super().__new__(cls, clock_type=ClockType.ROS_TIME)

    @property
    def ros_time_is_active(self):
        return self._ros_time_active

    def _jump(self, before, change, delta):
        for handler in list(self._jump_handlers):
            handler(before, change, delta)

    def _set_ros_time_is_active(self, enabled):
        if enabled == self._ros_time_active:
            return
        change = ClockChange.ROS_TIME_ACTIVATED if enabled else ClockChange.ROS_TIME_DEACTIVATED
        self._jump(True, change, 0)
        self._ros_time_active = enabled
        self._jump(False, change, 0)

    def set_ros_time_override(self, time):
        if not isinstance(time, Time):
            raise TypeError('Time must be specified as rclpy.time.Time')
        new = time.nanoseconds
        if not self._ros_time_active:
            self._ros_time = new
            return
        delta = new - self._ros_time
        # rcl_timer registers min_forward=1 ns, min_backward=-1 ns: any change is a jump.
        if delta != 0:
            self._jump(True, ClockChange.ROS_TIME_NO_CHANGE, delta)
        self._ros_time = new
        if delta != 0:
            self._jump(False, ClockChange.ROS_TIME_NO_CHANGE, delta)
