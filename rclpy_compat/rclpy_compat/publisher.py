"""Publisher (rclpy/publisher.py): serializes once to CDR and hands the bytes to the transport."""
import time

from rclpy_compat import msg as _msg


class Publisher:

    def __init__(self, handle, msg_type, topic, qos_profile, callback_group=None, *, node):
        self._handle = handle
        self.msg_type = msg_type
        self._topic = topic
        self.qos_profile = qos_profile
        self.callback_group = callback_group
        self._node = node
        self._typename = msg_type.__msgtype__

    @property
    def topic_name(self):
        return self._topic

    @property
    def topic(self):
        return self._topic

    @property
    def handle(self):
        return self._handle

    def publish(self, msg):
        """Send a message, or its serialized CDR bytes."""
        if isinstance(msg, (bytes, bytearray, memoryview)):
            data = bytes(msg)
        elif getattr(msg, '__msgtype__', None) == self._typename:  # ours or rosbags' own
            data = _msg.serialize(msg)
        else:
            raise TypeError('Expected {}, got {}'.format(self.msg_type, type(msg)))
        context = self._node.context
        if self._handle is None or not context.ok():
            raise RuntimeError('publisher is invalid: it or its context was destroyed')
        stamp = time.time_ns()
        for hook in context._publish_hooks:
            hook(self._topic, self._typename, data, self.qos_profile, stamp)
        self._handle.publish(data, {'source_timestamp': stamp})

    def get_subscription_count(self):
        return self._node.count_subscribers(self._topic)

    def destroy(self):
        if self._handle is not None:
            try:
                self._handle.destroy()
            finally:
                self._handle = None
