"""Messages: rosbags ROS2_JAZZY classes used like rosidl-generated ones, CDR as rosbags."""
import numpy as np
import pytest
from rosbags.typesys import Stores, get_typestore

from rclpy_compat import msg
from rclpy_compat.interfaces.diagnostic_msgs.msg import DiagnosticStatus
from rclpy_compat.interfaces.nav_msgs.msg import Odometry
from rclpy_compat.interfaces.std_msgs.msg import Float64


def test_default_construction_fills_nested_defaults():
    """Odometry() builds header, pose and twist with zero values and numpy covariances."""
    odom = Odometry()
    assert odom.header.stamp.sec == 0 and odom.header.frame_id == ''
    assert odom.pose.pose.orientation.w == 0.0
    assert isinstance(odom.pose.covariance, np.ndarray)
    assert odom.pose.covariance.shape == (36,) and odom.pose.covariance.dtype == np.float64
    assert Float64().data == 0.0
    assert DiagnosticStatus().values == [] and DiagnosticStatus.WARN == 1


def test_keyword_construction_and_unknown_field():
    """Keywords set fields; an unknown keyword fails like rosidl's constructor assertion."""
    assert Float64(data=2.5).data == 2.5
    with pytest.raises(AssertionError, match='Invalid arguments passed to constructor: dat'):
        Float64(dat=1.0)


def test_defaults_are_not_shared_between_instances():
    """Mutable defaults (arrays, nested messages) are fresh for every instance."""
    a, b = Odometry(), Odometry()
    a.pose.covariance[0] = 1.0
    a.header.frame_id = 'x'
    assert b.pose.covariance[0] == 0.0 and b.header.frame_id == ''


def test_get_message_and_module_access_give_the_same_class():
    """get_message('pkg/msg/Type') and the module path name one class; unknown types fail."""
    assert msg.get_message('nav_msgs/msg/Odometry') is Odometry
    assert msg.get_message('std_msgs/Float64') is Float64
    with pytest.raises(ValueError, match='unknown message type'):
        msg.get_message('reentry_msgs/msg/Nope')


def test_cdr_bytes_equal_rosbags_serialize_cdr():
    """Our serialization is byte-for-byte rosbags' serialize_cdr of its own class instance,
    with the little-endian encapsulation header 00 01 00 00."""
    store = get_typestore(Stores.ROS2_JAZZY)
    R = store.types
    ours = Odometry()
    ours.header.stamp.sec = 7
    ours.header.frame_id = 'earth'
    ours.child_frame_id = 'body'
    ours.pose.pose.position.x = 1.5
    ours.pose.covariance[:] = np.arange(36.0)
    theirs = R['nav_msgs/msg/Odometry'](
        header=R['std_msgs/msg/Header'](
            stamp=R['builtin_interfaces/msg/Time'](sec=7, nanosec=0), frame_id='earth'),
        child_frame_id='body',
        pose=R['geometry_msgs/msg/PoseWithCovariance'](
            pose=R['geometry_msgs/msg/Pose'](
                position=R['geometry_msgs/msg/Point'](x=1.5, y=0.0, z=0.0),
                orientation=R['geometry_msgs/msg/Quaternion'](x=0.0, y=0.0, z=0.0, w=0.0)),
            covariance=np.arange(36.0)),
        twist=R['geometry_msgs/msg/TwistWithCovariance'](
            twist=R['geometry_msgs/msg/Twist'](
                linear=R['geometry_msgs/msg/Vector3'](x=0.0, y=0.0, z=0.0),
                angular=R['geometry_msgs/msg/Vector3'](x=0.0, y=0.0, z=0.0)),
            covariance=np.zeros(36)))
    data = msg.serialize(ours)
    assert data == bytes(store.serialize_cdr(theirs, 'nav_msgs/msg/Odometry'))
    assert data[:4] == b'\x00\x01\x00\x00'
    back = msg.deserialize(data, Odometry)
    assert type(back) is Odometry and back == ours
    assert back != Odometry()
