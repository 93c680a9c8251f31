"""Timers with rcl's semantics (rcl/src/rcl/timer.c).

``next_call_time`` starts at now + period and moves by whole periods: after a forward jump of
several periods the timer is ready once and then skips to the first period boundary after
now (if now is exactly on a boundary, that boundary is ready too). On ROS time, activation
keeps the elapsed part of the period ("time credit"), and a backward jump past the last call
restarts the period from now.
"""
import threading

from rclpy_compat.clock import ClockChange, ClockType


class Timer:

    def __init__(self, callback, callback_group, timer_period_ns, clock, *, context,
                 autostart=True, node=None):
        if timer_period_ns < 0:
            raise ValueError('timer period must be non-negative')
        self.callback = callback
        self.callback_group = callback_group
        self._clock = clock
        self._context = context
        self._node = node
        self._lock = threading.Lock()
        self._period = int(timer_period_ns)
        now = clock._now_ns()
        self._last_call = now
        self._next_call = now + self._period
        self._credit = 0
        self._canceled = not autostart
        if clock.clock_type == ClockType.ROS_TIME:
            clock._add_jump_handler(self._on_jump)

    @property
    def clock(self):
        return self._clock

    @property
    def timer_period_ns(self):
        return self._period

    @timer_period_ns.setter
    def timer_period_ns(self, value):
        self._period = int(value)

    def is_ready(self):
        with self._lock:
            return not self._canceled and self._next_call - self._clock._now_ns() <= 0

    def is_canceled(self):
        return self._canceled

    def cancel(self):
        self._canceled = True

    def reset(self):
        with self._lock:
            self._next_call = self._clock._now_ns() + self._period
            self._canceled = False
        if self._node is not None:
            self._node._wake_executor()

    def time_since_last_call(self):
        return self._clock._now_ns() - self._last_call

    def time_until_next_call(self):
        if self._canceled:
            return None
        return self._next_call - self._clock._now_ns()

    def _call(self):
        """rcl_timer_call: advance next_call_time, then the caller runs the callback."""
        with self._lock:
            if self._canceled:
                return False
            now = self._clock._now_ns()
            self._last_call = now
            nxt = self._next_call + self._period
            if nxt < now:
                if self._period == 0:
                    nxt = now
                else:
                    ahead = now - nxt
                    nxt += (1 + (ahead - 1) // self._period) * self._period
            self._next_call = nxt
            return True

    def _on_jump(self, before, change, delta):
        activated = change in (ClockChange.ROS_TIME_ACTIVATED, ClockChange.ROS_TIME_DEACTIVATED)
        now = self._clock._now_ns()
        with self._lock:
            if before:
                if activated and now != 0:
                    self._credit = self._next_call - now
                return
            if activated:
                if now == 0:
                    return
                credit, self._credit = self._credit, 0
                if credit:
                    self._next_call = now - credit + self._period
                    self._last_call = now - credit
            elif self._next_call <= now:
                pass  # ready: wake the executor below
            elif now < self._last_call:
                self._next_call = now + self._period
                self._last_call = now
                return
            else:
                return
        if self._node is not None:
            self._node._wake_executor()

    def destroy(self):
        self._canceled = True
        if self._clock.clock_type == ClockType.ROS_TIME:
            self._clock._remove_jump_handler(self._on_jump)
