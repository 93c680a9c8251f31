"""The topic contract: names, types and field names are consistent and unique."""
from rclpy_compat.msg import TYPESTORE
from reentry_common.topics import NODES, TOPICS


def test_every_type_is_a_standard_jazzy_message():
    """Only common_interfaces / rosgraph_msgs types, all known to the ROS 2 Jazzy typestore."""
    allowed = {"std_msgs", "geometry_msgs", "sensor_msgs", "nav_msgs", "diagnostic_msgs", "rosgraph_msgs"}
    for t in TOPICS:
        assert t.type.split("/")[0] in allowed, t.name
        assert t.type in TYPESTORE.types, t.type


def test_scalar_signal_names_are_unique_and_carry_their_unit():
    """Scalar signals (Vector3Stamped components, NavSatFix, Clock) are named once, with a unit suffix."""
    scalar_types = {"geometry_msgs/msg/Vector3Stamped", "sensor_msgs/msg/NavSatFix", "rosgraph_msgs/msg/Clock"}
    names = [f.name for t in TOPICS if t.type in scalar_types for f in t.fields]
    assert len(names) == len(set(names)), sorted(n for n in names if names.count(n) > 1)
    units = ("_m", "_mps", "_mps2", "_rad", "_pa", "_g", "_wpm2", "_jpm2", "_deg", "_s", "_ecef_m", "_link")
    unitless = {"mach", "bank_sign", "cos_bank", "reversals"}
    for n in names:
        assert n in unitless or n.endswith(units), n


def test_publishers_and_subscribers_are_contract_nodes():
    for t in TOPICS:
        assert t.publisher in NODES
        assert set(t.subscribers) <= set(NODES)
        assert t.name.startswith("/")


def test_every_publisher_offers_reliable_volatile_keep_all():
    """The contract's writers offer RELIABLE + KEEP_ALL: the only history for which rmw_zenoh (and rclpy_compat)
    give a publisher congestion control BLOCK, so a slow recorder is waited for instead of losing samples."""
    from rclpy_compat.wire import adapted_qos
    from reentry_common.ros import qos
    from reentry_common.topics import publisher_qos

    for t in TOPICS:
        p = publisher_qos(t)
        assert (p.history, p.reliability, p.durability) == (
            qos.HistoryPolicy.KEEP_ALL, qos.ReliabilityPolicy.RELIABLE, qos.DurabilityPolicy.VOLATILE), t.name
        assert adapted_qos(p)[0] == qos.HistoryPolicy.KEEP_ALL
