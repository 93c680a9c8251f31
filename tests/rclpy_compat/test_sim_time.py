"""Sim time: use_sim_time makes now() follow /clock (0 before the first), and timers on the
ROS clock follow rcl_timer's rules (fire on clock advance; after a jump of several periods
fire once, and once more if the jump lands exactly on a period boundary)."""
import time

from rclpy_compat.clock import ClockType
from rclpy_compat.executors import SingleThreadedExecutor
from rclpy_compat.interfaces.rosgraph_msgs.msg import Clock
from rclpy_compat.node import Node
from rclpy_compat.qos import qos_profile_sensor_data
from rclpy_compat.time import Time


def setup(context):
    node = Node('gnc', context=context)
    plant = Node('plant', context=context)
    clock_pub = plant.create_publisher(Clock, '/clock', qos_profile_sensor_data)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    executor.add_node(plant)

    def tick(seconds):
        clock_pub.publish(Clock(clock=Time(nanoseconds=round(seconds * 1e9)).to_msg()))
        for _ in range(10):
            executor.spin_once(timeout_sec=0)

    return node, tick


def test_now_is_zero_until_the_first_clock_then_follows_it(make_context):
    """With use_sim_time:=true now() is 0 (ROS_TIME) before /clock, then the clock's value."""
    context = make_context(['--ros-args', '-p', 'use_sim_time:=true'])
    node, tick = setup(context)
    now = node.get_clock().now()
    assert now.nanoseconds == 0 and now.clock_type == ClockType.ROS_TIME
    tick(12.25)
    assert node.get_clock().now().nanoseconds == 12_250_000_000
    assert node.get_clock().now().to_msg().sec == 12
    tick(13.0)
    assert node.get_clock().now() == Time(seconds=13, clock_type=ClockType.ROS_TIME)


def test_without_sim_time_now_is_system_time(context):
    """use_sim_time false (the default): now() is wall-clock system time."""
    node = Node('n', context=context)
    assert node.get_parameter('use_sim_time').value is False
    assert abs(node.get_clock().now().nanoseconds - time.time_ns()) < 1e9


def test_timer_fires_on_clock_advance_only(make_context):
    """A 1 s timer on sim time fires at each 1 s clock step, never while the clock stands."""
    context = make_context(['--ros-args', '-p', 'use_sim_time:=true'])
    node, tick = setup(context)
    fired = []
    node.create_timer(1.0, lambda: fired.append(node.get_clock().now().nanoseconds / 1e9))
    tick(0.5)
    assert fired == []
    for t in (1.0, 2.0, 3.0):
        tick(t)
    assert fired == [1.0, 2.0, 3.0]
    time.sleep(0.05)
    tick(3.0)
    assert fired == [1.0, 2.0, 3.0]


def test_timer_after_a_jump_of_several_periods(make_context):
    """Jumping from 1 s to 5.5 s fires a 1 s timer once and schedules it at 6 s; jumping to
    exactly 9.0 s fires twice (catch-up, then the 9 s boundary), as rcl_timer_call does."""
    context = make_context(['--ros-args', '-p', 'use_sim_time:=true'])
    node, tick = setup(context)
    fired = []
    timer = node.create_timer(1.0, lambda: fired.append(node.get_clock().now().nanoseconds))
    tick(1.0)
    assert len(fired) == 1
    tick(5.5)
    assert len(fired) == 2
    assert timer.time_until_next_call() == 500_000_000
    tick(9.0)
    assert len(fired) == 4
    tick(9.5)
    assert len(fired) == 4


def test_backward_jump_restarts_the_period(make_context):
    """A clock that jumps back before the last call restarts the timer: next call one
    period after the new time."""
    context = make_context(['--ros-args', '-p', 'use_sim_time:=true'])
    node, tick = setup(context)
    fired = []
    timer = node.create_timer(1.0, lambda: fired.append(1))
    tick(10.5)
    assert len(fired) == 1
    tick(2.0)
    assert timer.time_until_next_call() == 1_000_000_000
    tick(3.0)
    assert len(fired) == 2
