"""``python -m rclpy_compat.echo``: a node for the transport tests and the benchmark.

Run as its own process, it republishes every std_msgs/String it gets on ``ping`` to ``pong``
with ``--prefix`` prepended, and exits after ``--count`` messages or ``--timeout`` seconds.
It prints ``ready`` once subscribed.
"""
import argparse
import sys
import time

import rclpy_compat as rclpy
from rclpy_compat.executors import SingleThreadedExecutor
from rclpy_compat.interfaces.std_msgs.msg import String
from rclpy_compat.node import Node


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--prefix', default='')
    parser.add_argument('--count', type=int, default=1)
    parser.add_argument('--timeout', type=float, default=20.0)
    args, ros_args = parser.parse_known_args()
    rclpy.init(args=[sys.argv[0]] + ros_args)
    node = Node('echo')
    pub = node.create_publisher(String, 'pong', 10)
    done = []

    def on_ping(msg):
        pub.publish(String(data=args.prefix + msg.data))
        done.append(msg.data)

    node.create_subscription(String, 'ping', on_ping, 10)
    print('ready', flush=True)
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    end = time.monotonic() + args.timeout
    while len(done) < args.count and time.monotonic() < end:
        executor.spin_once(timeout_sec=0.1)
    time.sleep(0.2)  # let the last reply leave
    node.destroy_node()
    rclpy.shutdown()
    return 0 if len(done) >= args.count else 3


if __name__ == '__main__':
    sys.exit(main())
