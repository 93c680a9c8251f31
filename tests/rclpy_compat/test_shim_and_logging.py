"""reentry_common.ros picks the runtime (REENTRY_SIL_RUNTIME); loggers print rclpy's line
format to stderr."""
import os
import re
import subprocess
import sys

from rclpy_compat.node import Node


def run_python(code, tmp_path, **env):
    full = dict(os.environ, **env)
    return subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          timeout=60, env=full, cwd=tmp_path)


def test_compat_runtime_exports_rclpy_names(tmp_path):
    """REENTRY_SIL_RUNTIME=compat gives rclpy_compat under rclpy's names, and message_type()
    the rosbags-based class; without rclpy installed, auto picks the same."""
    code = ('from reentry_common import ros\n'
            'print(ros.USING_REAL_RCLPY, ros.rclpy.__name__, ros.Node.__module__,\n'
            '      ros.qos.qos_profile_sensor_data.depth, ros.executors.__name__,\n'
            "      ros.message_typename(ros.message_type('nav_msgs/msg/Odometry')()),\n"
            "      ros.ParameterDescriptor().read_only, ros.SetParametersResult().successful)\n")
    out = run_python(code, tmp_path, REENTRY_SIL_RUNTIME='compat')
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ['False', 'rclpy_compat', 'rclpy_compat.node', '5',
                                  'rclpy_compat.executors', 'nav_msgs/msg/Odometry',
                                  'False', 'False']
    try:
        import rclpy  # noqa: F401
        have_rclpy = True
    except ImportError:
        have_rclpy = False
    auto = run_python('from reentry_common import ros; print(ros.USING_REAL_RCLPY)', tmp_path,
                      REENTRY_SIL_RUNTIME='auto')
    assert auto.stdout.strip() == str(have_rclpy)


def test_forcing_rclpy_without_it_fails_clearly(tmp_path):
    """REENTRY_SIL_RUNTIME=rclpy without an importable rclpy is an ImportError that says so;
    an unknown value is refused too."""
    try:
        import rclpy  # noqa: F401
        return  # a ROS 2 machine: nothing to check here
    except ImportError:
        pass
    out = run_python('import reentry_common.ros', tmp_path, REENTRY_SIL_RUNTIME='rclpy')
    assert out.returncode != 0
    assert 'REENTRY_SIL_RUNTIME=rclpy but rclpy cannot be imported' in out.stderr
    bad = run_python('import reentry_common.ros', tmp_path, REENTRY_SIL_RUNTIME='dds')
    assert bad.returncode != 0 and "expected 'rclpy', 'compat' or 'auto'" in bad.stderr


def test_logger_line_format(context, capfd):
    """get_logger().info prints '[INFO] [<sec>.<nsec>] [<ns.node>]: msg' on stderr; debug is
    below the default INFO level and not printed."""
    node = Node('guidance_node', namespace='sil', context=context)
    node.get_logger().info('bank 30.0 deg')
    node.get_logger().debug('hidden')
    node.get_logger().warning('careful')
    err = capfd.readouterr().err.splitlines()
    assert re.fullmatch(r'\[INFO\] \[\d+\.\d{9}\] \[sil\.guidance_node\]: bank 30\.0 deg', err[0])
    assert re.fullmatch(r'\[WARN\] \[\d+\.\d{9}\] \[sil\.guidance_node\]: careful', err[1])
    assert len(err) == 2
