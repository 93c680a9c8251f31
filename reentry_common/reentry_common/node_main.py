"""The ``main()`` of every node: init, spin until done or stopped, one clear line on a user error."""
from __future__ import annotations

import signal
import sys

from .config import ConfigError
from .gc_policy import freeze_startup_objects
from .node_parameters import parameter_type_errors
from .ros import executors, rclpy

__all__ = ["run_node"]


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def run_node(node_class, args=None) -> int:
    """Run one node in its own process: its exit status is the node's ``exit_code`` (0 if it has none).

    A node with a ``done`` attribute (the plant) is spun until done; the others until shutdown,
    Ctrl-C or SIGTERM. Once constructed, the node's startup objects are frozen out of garbage collection
    (:func:`~reentry_common.gc_policy.freeze_startup_objects`). A :class:`ConfigError` (bad parameter,
    missing file) prints one line and returns 2.
    """
    signal.signal(signal.SIGTERM, _interrupt)
    rclpy.init(args=args)
    node = None
    name = getattr(node_class, "NODE_NAME", node_class.__name__)
    try:
        try:
            node = node_class()
        except parameter_type_errors() as exc:  # e.g. -p scenario_file:=12 on a parameter the node declares itself
            raise ConfigError(f"invalid parameter: {exc}") from None
        freeze_startup_objects()  # a collection in a step then traverses only what the run made (gc_policy)
        while rclpy.ok() and not getattr(node, "done", False):
            rclpy.spin_once(node, timeout_sec=0.1)
        return getattr(node, "exit_code", 0)
    except ConfigError as exc:
        message = str(exc).removeprefix(f"{name}: ")
        print(f"{name}: error: {message}", file=sys.stderr)
        return 2
    except (KeyboardInterrupt, executors.ExternalShutdownException):
        return getattr(node, "exit_code", 0) if node is not None else 130
    finally:
        if node is not None:
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
