"""Graph introspection: which nodes publish and subscribe a topic (rclpy's *_info_by_topic)."""
from rclpy_compat.interfaces.std_msgs.msg import Float64
from rclpy_compat.node import Node


def test_endpoint_info_names_the_nodes(context):
    """get_subscriptions_info_by_topic / get_publishers_info_by_topic report node, namespace and type."""
    talker = Node('talker', context=context, namespace='ns')
    listener = Node('listener', context=context)
    talker.create_publisher(Float64, '/chatter', 10)
    listener.create_subscription(Float64, '/chatter', lambda m: None, 10)
    subs = talker.get_subscriptions_info_by_topic('/chatter')
    pubs = listener.get_publishers_info_by_topic('/chatter')
    assert [(i.node_name, i.node_namespace, i.topic_type) for i in subs] == [('listener', '/', 'std_msgs/msg/Float64')]
    assert [(i.node_name, i.node_namespace) for i in pubs] == [('talker', '/ns')]
    assert talker.get_subscriptions_info_by_topic('/other') == []
