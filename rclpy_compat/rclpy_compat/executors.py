"""Executors (rclpy/executors.py).

One wait collects the ready entities; they are handed out one per ``spin_once`` in rclpy's
order: nodes in the order they were added, and in each node its timers, then its
subscriptions, each in creation order; a subscription yields one message per wait. Only when
that batch is used up does the executor wait again. The order depends on nothing but the
entities' state, so a single-threaded run is deterministic.
"""
import threading
import time
from concurrent.futures import ThreadPoolExecutor

from rclpy_compat.clock_type import ClockType
from rclpy_compat.utilities import get_default_context


class ExternalShutdownException(Exception):
    """Context has been shut down."""


class ShutdownException(Exception):
    """Signal that executor was shut down."""


class TimeoutException(Exception):
    """Signal that a timeout occurred."""


class Executor:

    def __init__(self, *, context=None):
        self._context = get_default_context() if context is None else context
        self._nodes = []
        self._nodes_lock = threading.RLock()
        self._cv = threading.Condition()
        self._work = False
        self._batch = []
        self._is_shutdown = False
        self._context.on_shutdown(self.wake)

    @property
    def context(self):
        return self._context

    def add_node(self, node):
        with self._nodes_lock:
            if node in self._nodes:
                return False
            self._nodes.append(node)
            node.executor = self
        self.wake()
        return True

    def remove_node(self, node):
        with self._nodes_lock:
            if node not in self._nodes:
                return
            self._nodes.remove(node)
            node.executor = None
        self.wake()

    def get_nodes(self):
        with self._nodes_lock:
            return list(self._nodes)

    def wake(self):
        with self._cv:
            self._work = True
            self._cv.notify_all()

    def shutdown(self, timeout_sec=None):
        self._is_shutdown = True
        with self._nodes_lock:
            for node in list(self._nodes):
                self.remove_node(node)
        self.wake()
        return True

    def spin(self):
        while self._context.ok() and not self._is_shutdown:
            self.spin_once()

    def spin_until_future_complete(self, future, timeout_sec=None):
        future._set_executor(self)
        if timeout_sec is None or timeout_sec < 0:
            while self._context.ok() and not future.done() and not self._is_shutdown:
                self.spin_once_until_future_complete(future)
            return
        end = time.monotonic() + timeout_sec
        while self._context.ok() and not future.done() and not self._is_shutdown:
            left = end - time.monotonic()
            if left <= 0:
                return
            self.spin_once_until_future_complete(future, left)

    def spin_once_until_future_complete(self, future, timeout_sec=None):
        future._set_executor(self)
        self.spin_once(timeout_sec)

    def spin_once(self, timeout_sec=None):
        raise NotImplementedError()

    # Waiting ------------------------------------------------------------------------------

    def _collect(self):
        batch = []
        with self._nodes_lock:
            nodes = list(self._nodes)
        for node in nodes:
            for tmr in list(node.timers):
                if tmr.is_ready() and tmr.callback_group.can_execute(tmr):
                    batch.append((self._take_timer, tmr, node))
            for sub in list(node.subscriptions):
                if sub._has_data() and sub.callback_group.can_execute(sub):
                    batch.append((self._take_subscription, sub, node))
        return batch

    def _timeout_to_next_timer(self):
        """Seconds until the next timer that runs on wall time, or None."""
        best = None
        with self._nodes_lock:
            nodes = list(self._nodes)
        for node in nodes:
            for tmr in node.timers:
                clock = tmr.clock
                if clock.clock_type == ClockType.ROS_TIME and clock.ros_time_is_active:
                    continue  # sim time: woken by the clock update
                left = tmr.time_until_next_call()
                if left is not None and (best is None or left < best):
                    best = left
        return None if best is None else max(best, 0) / 1e9

    def wait_for_ready_callbacks(self, timeout_sec=None):
        """(handler, entity, node) of the next ready entity; raises TimeoutException,
        ShutdownException or ExternalShutdownException."""
        end = None if timeout_sec is None or timeout_sec < 0 else time.monotonic() + timeout_sec
        while not self._batch:
            if self._is_shutdown:
                raise ShutdownException()
            if not self._context.ok():
                raise ExternalShutdownException()
            with self._cv:
                self._work = False
            self._batch = self._collect()
            if self._batch:
                break
            wait = self._timeout_to_next_timer()
            if end is not None:
                left = end - time.monotonic()
                if left <= 0:
                    raise TimeoutException()
                wait = left if wait is None else min(wait, left)
            with self._cv:
                if not self._work:
                    self._cv.wait(wait)
        # The ready work of one wait is taken in turn, as rclpy's kept generator yields it, also across
        # rclpy.spin_once(node) calls, which remove and add the node each time. The entries of a node removed for
        # good are skipped (its work, still ready, is collected again if it comes back).
        handler, entity, node = self._batch.pop(0)
        with self._nodes_lock:
            present = node in self._nodes
        return (handler, entity, node) if present else self.wait_for_ready_callbacks(timeout_sec)

    def _take_timer(self, tmr):
        if tmr._call():
            return tmr.callback, ()
        return None

    def _take_subscription(self, sub):
        taken = sub._take()
        if taken is None:
            return None
        return sub.callback, (taken[0],)

    def _run(self, handler, entity):
        work = handler(entity)
        if work is not None:
            callback, args = work
            callback(*args)


class SingleThreadedExecutor(Executor):
    """Runs every callback in the thread that spins."""

    def spin_once(self, timeout_sec=None):
        try:
            handler, entity, node = self.wait_for_ready_callbacks(timeout_sec)
        except (ShutdownException, TimeoutException):
            return
        self._run(handler, entity)


class MultiThreadedExecutor(Executor):
    """Runs callbacks in a thread pool; a MutuallyExclusiveCallbackGroup (every node's
    default) runs one of its callbacks at a time."""

    def __init__(self, num_threads=None, *, context=None):
        super().__init__(context=context)
        self._pool = ThreadPoolExecutor(max_workers=num_threads or 2)

    def spin_once(self, timeout_sec=None):
        try:
            handler, entity, node = self.wait_for_ready_callbacks(timeout_sec)
        except (ShutdownException, TimeoutException):
            return
        group = entity.callback_group
        if not group.beginning_execution(entity):
            return

        def run():
            try:
                self._run(handler, entity)
            finally:
                group.ending_execution(entity)
                self.wake()

        self._pool.submit(run)

    def shutdown(self, timeout_sec=None):
        super().shutdown(timeout_sec)
        self._pool.shutdown(wait=True)
        return True
