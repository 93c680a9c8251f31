"""reentry_recorder: records every topic of the contract into a rosbag2 MCAP bag.

A node like any other, so the same code records in one process and across
processes, on rclpy_compat or real rclpy. It subscribes ``raw`` (CDR bytes,
nothing deserialised) to every contract topic, ``/clock`` included, and writes
each message with its own stamp as log time: the sim time of its step (every
contract message starts with a ``builtin_interfaces/Time``: the header stamp,
or the clock itself), so a bag does not depend on delivery order or wall time.
"""
from __future__ import annotations

import struct
import time
from pathlib import Path

from reentry_common.config import ConfigError
from reentry_common.node_parameters import declare_node_parameters
from reentry_common.ros import Node, message_type, qos
from reentry_common.topics import TOPICS
from reentry_sil.bag import BagWriter, QosProfile
from reentry_sil.recorder.parameters import RecorderParameters

__all__ = ["RECORDER", "STOP_CAP_S", "RecorderNode", "PublishTap", "cdr_stamp_ns", "main"]

RECORDER = "reentry_recorder"
_TIME = struct.Struct("<iI")
# The recorder queues what it has not written yet instead of dropping it (its reader side); the writers offer
# KEEP_ALL (topics.publisher_qos), so that over zenoh they wait for a recorder that fell behind instead of dropping
# its samples (tests/reentry_sil/runs/test_node_layer.py, two runs at once on a busy machine).
_RECORD_QOS = qos.QoSProfile(history=qos.HistoryPolicy.KEEP_ALL, depth=1000)
STOP_CAP_S = 30.0  # the longest a stop waits for a backlog (the launcher allows 5 s more)


def _offered_qos(t) -> QosProfile:
    """The bag's record of what the contract's publisher of ``t`` offers (``topics.publisher_qos``)."""
    return QosProfile(history="keep_all", depth=t.depth)


def cdr_stamp_ns(cdr: bytes) -> int:
    """The leading builtin_interfaces/Time of a little-endian CDR message, in ns."""
    if cdr[1] != 1:
        raise ValueError("expected little-endian CDR (encapsulation 00 01)")
    sec, nanosec = _TIME.unpack_from(cdr, 4)
    return sec * 1_000_000_000 + nanosec


class PublishTap:
    """In-process recording on rclpy_compat: written at ``publish()`` through the context's publish
    hook (rclpy_compat's own addition), so the recorder costs no executor work; the bag's content
    is what :class:`RecorderNode` writes (same topics, log time = stamp), in publication order."""

    def __init__(self, bag_dir: Path, run_info: dict | None = None, attachments: dict | None = None):
        self.writer = BagWriter(Path(bag_dir), run_info=run_info or {}, attachments=attachments or {})
        self._topics = {t.name for t in TOPICS}
        for t in TOPICS:
            self.writer.add_topic(t.name, t.type, _offered_qos(t))

    def __call__(self, topic_name, typename, cdr, qos, source_timestamp_ns):
        if topic_name in self._topics:
            self.writer.write(topic_name, cdr_stamp_ns(cdr), cdr)

    def close(self):
        self.writer.close()


class RecorderNode(Node):
    NODE_NAME = RECORDER

    def __init__(self, *, run_info: dict | None = None, attachments: dict | None = None, **kwargs):
        super().__init__(RECORDER, **kwargs)
        self.params = declare_node_parameters(self, RecorderParameters)
        bag_dir, info_file = self.params.bag_dir, self.params.run_info_file
        if info_file:
            import yaml

            try:
                run_info = {**(yaml.safe_load(Path(info_file).read_text()) or {}), **(run_info or {})}
            except (OSError, yaml.YAMLError) as exc:
                raise ConfigError(f"{RECORDER}: cannot read run_info_file {info_file}: {exc}") from None
        if not bag_dir:
            raise ConfigError(f"{RECORDER}: invalid parameter: bag_dir is required")
        files = {}
        for name in self.params.attachment_files:
            if name:
                path = Path(name)
                if not path.is_file():
                    raise ConfigError(f"{RECORDER}: attachment file not found: {path}")
                files[path.name] = path
        files.update(attachments or {})
        self.writer = BagWriter(Path(bag_dir), run_info=run_info or {}, attachments=files,
                                compression=self.params.compression)
        self.last_message_at = time.monotonic()
        self._empty_polls = 0
        self._last_stamp_ns = dict.fromkeys((t.name for t in TOPICS), -1)
        for t in TOPICS:
            self.writer.add_topic(t.name, t.type, _offered_qos(t))
            self.create_subscription(message_type(t.type), t.name,
                                     lambda data, name=t.name: self._record(name, data), _RECORD_QOS, raw=True)

        self.stop_requested_at: float | None = None

    @property
    def complete(self) -> bool:
        """Every topic has a message of the same newest step received (after the plant's last step, once the
        backlog is in: each node answers every step). While a backlog is drained this is also true at every
        step boundary, so it ends the recording only with a quiet period (:attr:`done`)."""
        stamps = set(self._last_stamp_ns.values())
        return len(stamps) == 1 and -1 not in stamps

    def note_empty_poll(self):
        """The executor found nothing to take (the recorder's queues are empty at this moment)."""
        self._empty_polls += 1

    def _quiet(self, seconds: float, polls: int) -> bool:
        """No message for ``seconds`` and ``polls`` polls in a row found nothing: a recorder starved of the CPU
        (it runs niced) sees a long gap since its last message although its queues hold a backlog, so the time
        alone is not quiet."""
        return time.monotonic() - self.last_message_at > seconds and self._empty_polls >= polls

    @property
    def done(self) -> bool:
        """After a stop request: once :attr:`complete` and quiet for 0.5 s (20 empty polls), else once quiet for
        2 s (a node gone mid-step; 50 empty polls), at most 30 s after the request: the bag is closed before the
        launcher's 35 s for the stop run out. Until the seventh session a complete step ended it at once: on a
        machine loaded five times over the recorder drained a backlog of 420 steps and stopped at the first
        step boundary (the bag ended at 793 s of a 1210 s flight)."""
        if self.stop_requested_at is None:
            return False
        if time.monotonic() - self.stop_requested_at > STOP_CAP_S:
            return True
        return self._quiet(0.5, 20) if self.complete else self._quiet(2.0, 50)

    def request_stop(self):
        if self.stop_requested_at is None:
            self.stop_requested_at = time.monotonic()

    def _record(self, topic_name: str, data: bytes):
        stamp_ns = cdr_stamp_ns(data)
        self.writer.write(topic_name, stamp_ns, bytes(data))
        self._last_stamp_ns[topic_name] = max(stamp_ns, self._last_stamp_ns[topic_name])
        self.last_message_at = time.monotonic()
        self._empty_polls = 0

    def close(self):
        self.writer.close()

    def destroy_node(self):
        self.close()
        return super().destroy_node()


def main(args=None) -> int:
    """Record until SIGINT/SIGTERM, then drain what is still arriving and close the bag."""
    import signal

    from reentry_common.ros import executors, rclpy

    rclpy.init(args=args)
    node = None
    try:
        node = RecorderNode()
        stop = lambda signum, frame: node.request_stop()  # noqa: E731
        signal.signal(signal.SIGINT, stop)
        signal.signal(signal.SIGTERM, stop)
        print(f"{RECORDER}: recording to {node.params.bag_dir}", flush=True)
        # Its own executor, the node added once: each wait's ready subscriptions are taken in turn. rclpy.spin_once
        # adds and removes the node per call, so each call started again from the first topic with data, and on a
        # busy machine the last topics' queues waited until the stop (measured: /guidance/status 14 of 1212).
        executor = executors.SingleThreadedExecutor()
        executor.add_node(node)
        while rclpy.ok() and not node.done:
            # Latency does not matter here: let messages queue up (KEEP_ALL) and drain them in
            # bursts, so the recorder is not woken once per message on a busy machine.
            before = node.writer.message_count
            executor.spin_once(timeout_sec=0.0)
            if node.writer.message_count == before:
                node.note_empty_poll()
                time.sleep(0.01)
        return 0
    except ConfigError as exc:
        import sys

        print(f"{RECORDER}: error: {str(exc).removeprefix(RECORDER + ': ')}", file=sys.stderr)
        return 2
    finally:
        if node is not None:
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()


if __name__ == "__main__":
    import sys

    sys.exit(main())
