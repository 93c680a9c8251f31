"""Subscription (rclpy/subscription.py) with the rmw queue: KEEP_LAST(depth) keeps only the
newest ``depth`` samples (the oldest is dropped, as rmw_zenoh's add_new_message does);
KEEP_ALL keeps everything."""
import collections

from rclpy_compat import msg as _msg
from rclpy_compat.qos import HistoryPolicy


class Subscription:

    def __init__(self, msg_type, topic, callback, callback_group, qos_profile, raw, *, node):
        self.msg_type = msg_type
        self._topic = topic
        self.callback = callback
        self.callback_group = callback_group
        self.qos_profile = qos_profile
        self.raw = raw
        self._node = node
        keep_all = qos_profile.history == HistoryPolicy.KEEP_ALL
        self._queue = collections.deque(maxlen=None if keep_all else (qos_profile.depth or 42))
        self._handle = None

    @property
    def topic_name(self):
        return self._topic

    @property
    def handle(self):
        return self._handle

    def _deliver(self, data, info):
        # Called by the transport: in publish() for the bus, on a zenoh thread for zenoh.
        self._queue.append((data, info))
        self._node._wake_executor()

    def _has_data(self):
        return bool(self._queue)

    def _take(self):
        """(message or bytes, info), or None if the queue is empty."""
        try:
            data, info = self._queue.popleft()
        except IndexError:
            return None
        if self.raw:
            return data, info
        return _msg.deserialize(data, self.msg_type), info

    def destroy(self):
        if self._handle is not None:
            try:
                self._handle.destroy()
            finally:
                self._handle = None
        self._queue.clear()
