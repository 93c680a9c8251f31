"""Message classes as modules, the way rclpy code imports them.

``from rclpy_compat.interfaces.std_msgs.msg import Float64`` mirrors
``from std_msgs.msg import Float64``. The modules are made by :mod:`rclpy_compat.msg`.
"""
from rclpy_compat import msg as _msg  # noqa: F401  (builds the modules)
