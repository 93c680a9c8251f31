"""Default context and argument helpers (rclpy/utilities.py)."""
import threading

from rclpy_compat.arguments import remove_ros_args  # noqa: F401
from rclpy_compat.context import Context

_default_context = None
_lock = threading.Lock()


def get_default_context(*, shutting_down=False):
    """The global context; ``shutting_down`` hands it over and forgets it (as rclpy does),
    so a later ``init()`` starts a fresh one."""
    global _default_context
    with _lock:
        if _default_context is None:
            _default_context = Context()
        context = _default_context
        if shutting_down:
            _default_context = None
        return context


def ok(*, context=None):
    return (get_default_context() if context is None else context).ok()


def get_available_rmw_implementations():
    return {'rmw_zenoh_cpp'}
