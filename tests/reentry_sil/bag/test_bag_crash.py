"""Crash safety: a writer killed with SIGKILL leaves a bag readable up to its last closed chunk."""
from __future__ import annotations

import os
import select
import signal
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest
from mcap.exceptions import McapError
from mcap.reader import NonSeekingReader, make_reader
from rosbags.highlevel import AnyReader

from reentry_sil.bag import bag_info, read_messages, recover, scan_mcap
from reentry_sil.bag.samples import realistic_mix

# The child writes the mix with 5 s chunks: each closed chunk holds 5 steps x 15 messages.
CHILD = r"""
import sys, time
from pathlib import Path
from reentry_sil.bag import BagWriter, BEST_EFFORT_QOS
from reentry_sil.bag.samples import MIX_TOPICS, realistic_mix
out, steps, mode = Path(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
w = BagWriter(out, run_info={"scenario": "crash"}, chunk_span_ns=5_000_000_000,
              attachments={"scenario.yaml": "name: crash\n"})
for topic, msgtype in MIX_TOPICS.items():
    w.add_topic(topic, msgtype, BEST_EFFORT_QOS if topic == "/clock" else None)
said = False
for topic, _, lt, data, _ in realistic_mix(steps):
    w.write(topic, lt, data)
    if mode == "loop" and not said and w.durable_message_count:
        print("GO", flush=True)
        said = True
print(w.durable_message_count, w.message_count, flush=True)
time.sleep(120)  # killed here in 'pause' mode
"""


def _start(out: Path, steps: int, mode: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-c", CHILD, str(out), str(steps), mode],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _line(proc: subprocess.Popen, timeout: float = 60.0) -> str:
    ready, _, _ = select.select([proc.stdout], [], [], timeout)
    if not ready:
        proc.kill()
        raise AssertionError("child wrote nothing: " + proc.stderr.read())
    line = proc.stdout.readline()
    if not line:
        raise AssertionError("child died: " + proc.stderr.read())
    return line.strip()


def _kill(proc: subprocess.Popen) -> None:
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL


def _leaves(msg):
    from reentry_sil.bag import flatten
    return list(flatten(msg))


def test_sigkill_mid_run_keeps_every_closed_chunk_for_all_readers(tmp_path):
    """A writer process killed with SIGKILL after 43 steps (8 closed 5-step chunks, one open)
    leaves a bag whose first 600 messages -- exactly the closed chunks -- are read back equal to
    what was written by (a) our reader and ``bag_info`` (no summary needed), (b) the ``mcap``
    package's non-seeking stream reader (which then stops at the end of the cut file), and,
    after ``recover`` has rewritten the summary, (c) ``rosbags`` AnyReader (which needs the
    footer and refuses the raw file) and the ``mcap`` seeking reader (Statistics = 600)."""
    out = tmp_path / "bag"
    proc = _start(out, 43, "pause")
    try:
        durable, written = map(int, _line(proc).split())
    finally:
        _kill(proc)
    assert (durable, written) == (40 * 15, 43 * 15)
    expected = list(realistic_mix(40))
    mcap_path = out / "bag_0.mcap"

    # (a) our reader and info, straight on the killed bag
    got = list(read_messages(out))
    assert [(m.topic, m.log_time_ns, _leaves(m.msg)) for m in got] == \
        [(t, lt, _leaves(m)) for t, _, lt, _, m in expected]
    info = bag_info(out)
    assert not info["complete"] and not info["has_summary"]
    assert info["message_count"] == 600 and info["compression"]["chunks"] == 8
    assert info["metadata_yaml"]["bag_state"] == "recording"
    assert info["run_info"] == {"scenario": "crash"}

    # (b) mcap stream reader: every closed chunk, then the end of the cut file
    seen = []
    with mcap_path.open("rb") as f:
        with pytest.raises(McapError):
            for _, channel, message in NonSeekingReader(f, validate_crcs=True).iter_messages(
                    log_time_order=False):
                seen.append((channel.topic, message.log_time, message.data))
    assert seen == [(t, lt, d) for t, _, lt, d, _ in expected]

    # (c) rosbags needs a summary: refused raw, read fully after recover
    with pytest.raises(Exception):
        with AnyReader([out]) as reader:
            list(reader.messages())
    report = recover(out)
    assert report["messages"] == 600 and not report["was_complete"]
    assert (out / "bag_0.mcap.incomplete").exists()
    with AnyReader([out]) as reader:
        got = [(c.topic, ts, _leaves(reader.deserialize(raw, c.msgtype))) for c, ts, raw in reader.messages()]
    assert got == [(t, lt, _leaves(m)) for t, _, lt, _, m in expected]
    with mcap_path.open("rb") as f:
        r = make_reader(f, validate_crcs=True)
        assert r.get_summary().statistics.message_count == 600
        assert sum(1 for _ in r.iter_messages()) == 600
        assert {a.name for a in r.iter_attachments()} == {"scenario.yaml"}
    info = bag_info(out)
    assert info["complete"] and info["statistics_match"] and info["metadata_yaml"]["matches_file"]
    assert info["metadata_yaml"]["bag_state"] == "recovered"


def test_sigkill_during_continuous_writing_leaves_a_readable_prefix(tmp_path):
    """A writer killed at an arbitrary moment of a write loop (possibly inside a chunk write):
    every reader path sees a prefix of the written sequence made of whole chunks -- our reader on
    the raw file, and rosbags after ``recover`` -- and nothing after a torn record."""
    out = tmp_path / "bag"
    proc = _start(out, 100000, "loop")
    try:
        assert _line(proc) == "GO"
        time.sleep(0.3)
    finally:
        _kill(proc)
    got = list(read_messages(out, raw=True))
    n = len(got)
    assert n >= 75 and n % 75 == 0  # whole 5-step chunks only
    ref = [(t, lt, d) for t, _, lt, d, _ in realistic_mix(n // 15)]
    assert [(m.topic, m.log_time_ns, m.msg) for m in got] == ref
    recover(out)
    with AnyReader([out]) as reader:
        assert [(c.topic, ts, bytes(raw)) for c, ts, raw in reader.messages()] == ref


def test_truncation_at_any_offset_reads_whole_chunks_before_the_cut(bag, tmp_path):
    """A file cut at any byte (simulating a kill inside a write) against the chunk offsets of
    the intact file: the scanner returns exactly the messages of the chunks that end before the
    cut, flags the file incomplete, and ``recover`` turns it into a bag ``rosbags`` reads."""
    data = bag.mcap.read_bytes()
    chunks = scan_mcap(bag.mcap).chunks
    ends = []  # (end offset of the chunk record, messages up to it)
    total = 0
    for c in chunks:
        (length,) = struct.unpack_from("<Q", data, c.offset + 1)
        total += c.message_count
        ends.append((c.offset + 9 + length, total))
    cuts = sorted({e + d for e, _ in ends for d in (-1, 0, 1)} | set(range(40, len(data), 997)))
    for i, cut in enumerate(c for c in cuts if c < len(data) - 40):
        f = tmp_path / f"cut{i}.mcap"
        f.write_bytes(data[:cut])
        scan = scan_mcap(f)
        expect = max([n for e, n in ends if e <= cut], default=0)
        assert len(scan.messages) == expect, cut
        assert not scan.complete
    cut_dir = tmp_path / "cutbag"
    cut_dir.mkdir()
    (cut_dir / "bag_0.mcap").write_bytes(data[:ends[2][0] + 5])
    (cut_dir / "metadata.yaml").write_bytes((bag.path / "metadata.yaml").read_bytes())
    assert recover(cut_dir)["messages"] == ends[2][1]
    with AnyReader([cut_dir]) as reader:
        assert sum(1 for _ in reader.messages()) == ends[2][1]


def test_recover_of_a_complete_bag_changes_no_message(bag, tmp_path):
    """``recover`` on an intact bag (into another folder) against the original: the same
    messages, the same run info and attachments, and it reports the input as complete."""
    report = recover(bag.path, tmp_path / "copy")
    assert report["was_complete"] and report["dropped_bytes"] == 0
    a = list(read_messages(bag.path, raw=True))
    b = list(read_messages(tmp_path / "copy", raw=True))
    assert a == b and len(a) == len(bag.messages)
    assert bag_info(tmp_path / "copy")["run_info"] == bag_info(bag.path)["run_info"]


@pytest.mark.parametrize("span", [None, 3_000_000_000])
def test_closed_chunks_are_on_disk_while_the_writer_is_open(tmp_path, span):
    """Against the file as another reader sees it while the writer is still open: after every
    write, the messages our scanner and the ``mcap`` stream reader find on disk are exactly the
    ``durable_message_count`` first ones -- whether mcap's Writer closed the chunk by size
    (``chunk_size``) or the bag writer by log-time span -- so closed chunks reach the kernel at
    once and the count a caller relies on is true."""
    from reentry_sil.bag import BagWriter
    from reentry_sil.bag.samples import MIX_TOPICS

    msgs = list(realistic_mix(12))
    out = tmp_path / "bag"
    w = BagWriter(out, run_info={}, chunk_size=4096, chunk_span_ns=span)
    for topic, msgtype in MIX_TOPICS.items():
        w.add_topic(topic, msgtype)
    seen = set()
    for i, (topic, _, lt, data, _) in enumerate(msgs):
        w.write(topic, lt, data)
        n = w.durable_message_count
        if n in seen:
            continue
        seen.add(n)
        ours = [(m.topic, m.log_time_ns, m.msg) for m in read_messages(out, raw=True)]
        assert ours == sorted([(t, t_ns, d) for t, _, t_ns, d, _ in msgs[:n]], key=lambda m: m[1])
        streamed = []
        with (out / w.file_name).open("rb") as f:
            with pytest.raises(McapError):  # the file ends after the last closed chunk
                for _, c, m in NonSeekingReader(f, validate_crcs=True).iter_messages(
                        log_time_order=False):
                    streamed.append((c.topic, m.log_time, m.data))
        assert streamed == [(t, t_ns, d) for t, _, t_ns, d, _ in msgs[:n]]
    w.close()
    assert len(seen) > 4  # several chunks were closed while writing
