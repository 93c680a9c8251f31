"""When the recorder closes its bag after a stop request (SIGTERM from the launcher).

After the plant's last step every node has answered, so every contract topic has a message
stamped with the last step: the recorder then closes after a short quiet period (0.5 s and 20
empty polls). A backlog being drained is complete at every step boundary too, so a complete
step alone never closes it while messages keep coming. A step missing a topic (a run stopped
mid-step, a node gone) closes after 2 s of quiet, so a step still on its way is in the bag."""
import struct
import time

import pytest

from reentry_common.topics import TOPICS
from reentry_sil.recorder.recorder_node import RECORDER, RecorderNode


def _cdr(stamp_s):
    """A little-endian CDR blob whose leading builtin_interfaces/Time is ``stamp_s``."""
    return b"\x00\x01\x00\x00" + struct.pack("<iI", stamp_s, 0) + b"\x00" * 8


@pytest.fixture
def recorder(tmp_path):
    from reentry_common.ros import USING_REAL_RCLPY, rclpy

    if USING_REAL_RCLPY:
        pytest.skip("runs on rclpy_compat")
    rclpy.init(args=["t", "--ros-args", "-p", f"{RECORDER}:bag_dir:={tmp_path / 'bag'}"])
    node = RecorderNode()
    try:
        yield node
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


def _poll_empty(recorder, polls, seconds):
    """``polls`` empty polls spread over ``seconds`` (the recorder's loop when its queues are empty)."""
    for _ in range(polls):
        recorder.note_empty_poll()
        time.sleep(seconds / polls)


def test_a_complete_step_closes_after_a_short_quiet_period_not_at_once(recorder):
    """Stop requested with one topic a step behind: not done; once that topic's last step arrives the step is
    complete, but the bag closes only after 0.5 s and 20 polls without a message."""
    for step in (0, 1):
        for t in TOPICS:
            if not (step == 1 and t.name == "/control/bank_command"):
                recorder._record(t.name, _cdr(step))
    recorder.request_stop()
    assert not recorder.complete and not recorder.done
    recorder._record("/control/bank_command", _cdr(1))
    assert recorder.complete and not recorder.done
    _poll_empty(recorder, 25, 0.55)
    assert recorder.done


def test_a_backlog_drained_step_by_step_is_not_cut_at_a_step_boundary(recorder):
    """The failure it fixes: 420 steps behind on a loaded machine, the recorder took a stop request and closed at
    the first step boundary (the bag ended at 793 s of a 1210 s flight). While a backlog comes in, each step's
    last message makes the bag complete, and it stays open; a long gap since the last message is not quiet
    while the polls in between found messages (a recorder starved of the CPU)."""
    recorder.request_stop()
    for step in range(5):
        for t in TOPICS:
            recorder._record(t.name, _cdr(step))
        assert recorder.complete and not recorder.done
    recorder.last_message_at -= 5.0  # descheduled for 5 s with the queues full: no empty poll in between
    assert not recorder.done
    _poll_empty(recorder, 25, 0.05)
    assert recorder.done


def test_waits_for_a_longer_quiet_period_when_a_step_is_incomplete(recorder):
    """A step missing a topic (a node gone): done only after 2 s and 50 polls without messages."""
    for t in TOPICS[:-1]:
        recorder._record(t.name, _cdr(3))
    recorder.request_stop()
    _poll_empty(recorder, 60, 0.6)
    assert not recorder.done and not recorder.complete
    recorder.last_message_at -= 1.5
    assert recorder.done


def test_not_done_before_a_stop_request(recorder):
    """A complete step alone never ends the recording: the plant may fly on."""
    for t in TOPICS:
        recorder._record(t.name, _cdr(0))
    assert recorder.complete and not recorder.done
