"""QoS depth of the subscription queue, int QoS, transient local, isolation of message
copies, and the deterministic order of ready callbacks in SingleThreadedExecutor."""
from rclpy_compat.executors import SingleThreadedExecutor
from rclpy_compat.interfaces.nav_msgs.msg import Odometry
from rclpy_compat.interfaces.std_msgs.msg import Int32
from rclpy_compat.node import Node
from rclpy_compat.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy, _qos_or_depth


def drain(executor, n=100):
    for _ in range(n):
        executor.spin_once(timeout_sec=0)


def test_int_qos_is_keep_last_reliable_volatile():
    """An int means KEEP_LAST(depth), RELIABLE, VOLATILE (rclpy's QoSProfile(depth=n))."""
    qos = _qos_or_depth(7)
    assert (qos.history, qos.depth, qos.reliability, qos.durability) == (
        HistoryPolicy.KEEP_LAST, 7, ReliabilityPolicy.RELIABLE, DurabilityPolicy.VOLATILE)


def test_keep_last_2_keeps_only_the_newest_two(context):
    """A KEEP_LAST(2) subscription that falls behind gets only the last 2 of 5 messages;
    KEEP_ALL gets all 5."""
    node = Node('n', context=context)
    last2, every = [], []
    node.create_subscription(Int32, 'data', lambda m: last2.append(m.data), 2)
    node.create_subscription(Int32, 'data', lambda m: every.append(m.data),
                             QoSProfile(history=HistoryPolicy.KEEP_ALL))
    pub = node.create_publisher(Int32, 'data', 10)
    for i in range(5):
        pub.publish(Int32(data=i))
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    drain(executor)
    assert last2 == [3, 4]
    assert every == [0, 1, 2, 3, 4]


def test_transient_local_late_subscriber_gets_the_cache(context):
    """A TRANSIENT_LOCAL subscription created after publishing gets the publisher's last
    `depth` messages; a VOLATILE one gets none."""
    node = Node('n', context=context)
    tl = QoSProfile(depth=2, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    pub = node.create_publisher(Int32, 'latched', tl)
    for i in range(3):
        pub.publish(Int32(data=i))
    late, volatile = [], []
    node.create_subscription(Int32, 'latched', lambda m: late.append(m.data), tl)
    node.create_subscription(Int32, 'latched', lambda m: volatile.append(m.data), 10)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    drain(executor)
    assert late == [1, 2] and volatile == []


def test_a_subscriber_cannot_change_what_others_receive(context):
    """Every subscription deserializes its own copy: mutating it in a callback changes
    neither the publisher's message nor the next subscriber's."""
    node = Node('n', context=context)
    seen = []

    def vandal(msg):
        msg.pose.covariance[:] = -1.0
        msg.child_frame_id = 'changed'

    node.create_subscription(Odometry, 'odom', vandal, 10)
    node.create_subscription(Odometry, 'odom',
                             lambda m: seen.append((m.child_frame_id, m.pose.covariance[0])), 10)
    pub = node.create_publisher(Odometry, 'odom', 10)
    sent = Odometry(child_frame_id='body')
    pub.publish(sent)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    drain(executor)
    assert seen == [('body', 0.0)]
    assert sent.child_frame_id == 'body' and sent.pose.covariance[0] == 0.0


def test_ready_callbacks_run_in_rclpy_order(context):
    """Per wait: nodes in add order; in a node its timers then its subscriptions in creation
    order, one message per subscription; the next wait takes the rest. Two runs agree."""
    def run():
        log = []
        a = Node('a', context=context)
        b = Node('b', context=context)
        pub = b.create_publisher(Int32, 'x', 10)
        b.create_subscription(Int32, 'x', lambda m: log.append(f'b.sub1:{m.data}'), 10)
        a.create_subscription(Int32, 'x', lambda m: log.append(f'a.sub:{m.data}'), 10)
        b.create_subscription(Int32, 'x', lambda m: log.append(f'b.sub2:{m.data}'), 10)
        t = b.create_timer(0.0, lambda: (log.append('b.timer'), t.cancel()))
        pub.publish(Int32(data=1))
        pub.publish(Int32(data=2))
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(a)
        executor.add_node(b)
        drain(executor)
        a.destroy_node()
        b.destroy_node()
        return log

    first = run()
    assert first == ['a.sub:1', 'b.timer', 'b.sub1:1', 'b.sub2:1',
                     'a.sub:2', 'b.sub1:2', 'b.sub2:2']
    assert run() == first


def test_publish_hook_sees_every_message(context):
    """Context.add_publish_hook gets topic, type, CDR bytes and QoS of each publish."""
    from rclpy_compat import msg
    seen = []
    context.add_publish_hook(lambda *args: seen.append(args))
    node = Node('n', context=context)
    pub = node.create_publisher(Int32, 'x', 3)
    pub.publish(Int32(data=5))
    topic, typename, data, qos, stamp = seen[-1]
    assert (topic, typename, qos.depth) == ('/x', 'std_msgs/msg/Int32', 3)
    assert data == msg.serialize(Int32(data=5)) and stamp > 0


def test_spin_once_with_the_node_added_each_call_takes_ready_subscriptions_in_turn(context):
    """rclpy.spin_once(node) adds and removes the node per call; rclpy's executor keeps its generator of one wait's
    ready work across the calls, so three subscriptions with messages queued are served in turn, not the first
    three times (the recorder on a busy machine: the later topics waited until the stop)."""
    from rclpy_compat import spin_once

    node = Node('n', context=context)
    got = []
    keep_all = QoSProfile(history=HistoryPolicy.KEEP_ALL)
    for name in ('a', 'b', 'c'):
        node.create_subscription(Int32, name, lambda m, n=name: got.append(n), keep_all)
    pubs = [node.create_publisher(Int32, name, 10) for name in ('a', 'b', 'c')]
    for _ in range(3):
        for pub in pubs:
            pub.publish(Int32(data=0))
    executor = SingleThreadedExecutor(context=context)
    for _ in range(6):
        spin_once(node, executor=executor, timeout_sec=0)
    assert got == ['a', 'b', 'c', 'a', 'b', 'c']


def test_a_node_removed_for_good_runs_no_more_callbacks(context):
    """Work collected for a node that has since left the executor is skipped."""
    node, other = Node('n', context=context), Node('m', context=context)
    got = []
    node.create_subscription(Int32, 'x', lambda m: got.append('n'), 10)
    other.create_subscription(Int32, 'y', lambda m: got.append('m'), 10)
    pub_x, pub_y = node.create_publisher(Int32, 'x', 10), other.create_publisher(Int32, 'y', 10)
    for _ in range(2):
        pub_x.publish(Int32(data=0))
        pub_y.publish(Int32(data=0))
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    executor.add_node(other)
    executor.spin_once(timeout_sec=0)  # one wait collects both; the first entry runs
    executor.remove_node(node)
    drain(executor, 5)
    assert got == ['n', 'm', 'm']
