"""Callback groups (rclpy/callback_groups.py); they matter only to MultiThreadedExecutor."""
import threading


class CallbackGroup:

    def __init__(self):
        self._lock = threading.Lock()

    def can_execute(self, entity):
        return True

    def beginning_execution(self, entity):
        return True

    def ending_execution(self, entity):
        pass


class ReentrantCallbackGroup(CallbackGroup):
    """Callbacks may run in parallel with each other."""


class MutuallyExclusiveCallbackGroup(CallbackGroup):
    """At most one callback of the group runs at a time."""

    def __init__(self):
        super().__init__()
        self._active = None

    def can_execute(self, entity):
        with self._lock:
            return self._active is None

    def beginning_execution(self, entity):
        with self._lock:
            if self._active is None:
                self._active = entity
                return True
            return False

    def ending_execution(self, entity):
        with self._lock:
            self._active = None
