"""Latency of publish -> subscription callback, in-process and across processes.

    python -m rclpy_compat.bench [--count N]

In-process: one SingleThreadedExecutor, nav_msgs/Odometry, time from publish() to the
callback. Across processes: a router and an echo process on loopback (zenoh), std_msgs/String
ping -> pong; the one-way figure is half the round trip.
"""
import argparse
import os
import statistics
import subprocess
import sys
import time


def _stats(samples_s):
    us = sorted(s * 1e6 for s in samples_s)
    return (f'median {statistics.median(us):7.1f} us   p90 {us[int(0.9 * len(us))]:7.1f} us'
            f'   n={len(us)}')


def in_process(count):
    from rclpy_compat.context import Context
    from rclpy_compat.executors import SingleThreadedExecutor
    from rclpy_compat.interfaces.nav_msgs.msg import Odometry
    from rclpy_compat.node import Node
    os.environ.pop('RMW_IMPLEMENTATION', None)
    context = Context()
    context.init(['bench'], domain_id=230)
    a, b = Node('a', context=context), Node('b', context=context)
    got = []
    b.create_subscription(Odometry, 'odom', lambda m: got.append(time.perf_counter()), 10)
    pub = a.create_publisher(Odometry, 'odom', 10)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(a)
    executor.add_node(b)
    lat = []
    msg = Odometry()
    for _ in range(count):
        t0 = time.perf_counter()
        pub.publish(msg)
        executor.spin_once(timeout_sec=1.0)
        lat.append(got[-1] - t0)
    context.shutdown()
    return lat


def across_processes(count):
    from rclpy_compat.context import Context
    from rclpy_compat.executors import SingleThreadedExecutor
    from rclpy_compat.interfaces.std_msgs.msg import String
    from rclpy_compat.node import Node
    from rclpy_compat.router import node_environment, start_router
    with start_router() as router:
        env = node_environment(router.port, 231)
        proc = subprocess.Popen(
            [sys.executable, '-m', 'rclpy_compat.echo', '--count', str(count + 20)],
            env=env, stdout=subprocess.PIPE, text=True)
        try:
            proc.stdout.readline()
            saved = dict(os.environ)
            os.environ.update(env)
            context = Context()
            context.init(['bench'])
            os.environ.clear()
            os.environ.update(saved)
            node = Node('client', context=context)
            got = []
            node.create_subscription(String, 'pong', lambda m: got.append(time.perf_counter()), 10)
            pub = node.create_publisher(String, 'ping', 10)
            executor = SingleThreadedExecutor(context=context)
            executor.add_node(node)
            while not node.count_subscribers('ping'):
                executor.spin_once(timeout_sec=0.05)
            time.sleep(0.5)
            lat = []
            for i in range(count + 20):
                n = len(got)
                t0 = time.perf_counter()
                pub.publish(String(data=str(i)))
                while len(got) == n:
                    executor.spin_once(timeout_sec=2.0)
                if i >= 20:  # warm-up
                    lat.append(got[-1] - t0)
            context.shutdown()
        finally:
            proc.wait(20)
    return lat


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--count', type=int, default=1000)
    args = parser.parse_args(argv)
    print('in-process, Odometry, publish -> callback:   ', _stats(in_process(args.count)))
    rtt = across_processes(args.count)
    print('two processes, String, round trip:           ', _stats(rtt))
    print('two processes, String, one way (rtt / 2):    ', _stats([r / 2 for r in rtt]))


if __name__ == '__main__':
    main()
