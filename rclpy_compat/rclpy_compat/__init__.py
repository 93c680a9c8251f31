"""A small rclpy-compatible runtime for machines without ROS 2.

Same names and semantics as rclpy (Jazzy) for the subset a GNC node needs; messages are the
rosbags ROS2_JAZZY typestore classes, carried as CDR over an in-process bus or over Eclipse
Zenoh in rmw_zenoh's wire format (``RMW_IMPLEMENTATION=rmw_zenoh_cpp``). See
docs/ros_runtime.md.
"""
import threading

from rclpy_compat.utilities import get_default_context, ok  # noqa: F401

__all__ = ['init', 'ok', 'shutdown', 'try_shutdown', 'spin', 'spin_once',
           'spin_until_future_complete', 'create_node', 'get_global_executor',
           'get_default_context']

_executor = None
_executor_lock = threading.Lock()


def init(*, args=None, context=None, domain_id=None, signal_handler_options=None):
    """Initialize a context (the default one unless given) from ``args`` (``sys.argv``)."""
    context = get_default_context() if context is None else context
    context.init(args, domain_id=domain_id)


def get_global_executor():
    global _executor
    with _executor_lock:
        if _executor is None or _executor.context is not get_default_context():
            from rclpy_compat.executors import SingleThreadedExecutor
            _executor = SingleThreadedExecutor()
        return _executor


def shutdown(*, context=None, uninstall_handlers=None):
    global _executor
    if context is None:
        context = get_default_context(shutting_down=True)
        with _executor_lock:
            _executor = None
    context.shutdown()


def try_shutdown(*, context=None, uninstall_handlers=None):
    global _executor
    if context is None:
        context = get_default_context(shutting_down=True)
        with _executor_lock:
            _executor = None
    context.try_shutdown()


def create_node(node_name, *, context=None, cli_args=None, namespace=None,
                use_global_arguments=True, enable_rosout=True, start_parameter_services=True,
                parameter_overrides=None, allow_undeclared_parameters=False,
                automatically_declare_parameters_from_overrides=False,
                enable_logger_service=False):
    from rclpy_compat.node import Node
    return Node(
        node_name, context=context, cli_args=cli_args, namespace=namespace,
        use_global_arguments=use_global_arguments, enable_rosout=enable_rosout,
        start_parameter_services=start_parameter_services,
        parameter_overrides=parameter_overrides,
        allow_undeclared_parameters=allow_undeclared_parameters,
        automatically_declare_parameters_from_overrides=(
            automatically_declare_parameters_from_overrides),
        enable_logger_service=enable_logger_service)


def spin_once(node, *, executor=None, timeout_sec=None):
    executor = get_global_executor() if executor is None else executor
    try:
        executor.add_node(node)
        executor.spin_once(timeout_sec=timeout_sec)
    finally:
        executor.remove_node(node)


def spin(node, executor=None):
    executor = get_global_executor() if executor is None else executor
    try:
        executor.add_node(node)
        while executor.context.ok():
            executor.spin_once()
    finally:
        executor.remove_node(node)


def spin_until_future_complete(node, future, executor=None, timeout_sec=None):
    executor = get_global_executor() if executor is None else executor
    try:
        executor.add_node(node)
        executor.spin_until_future_complete(future, timeout_sec)
    finally:
        executor.remove_node(node)
