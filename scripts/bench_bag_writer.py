#!/usr/bin/env python3
"""Benchmark the bag writer on the realistic message mix (not a test; prints numbers).

Per-message cost of ``BagWriter.write`` (CDR bytes in; serialization is the runtime's cost
and is printed apart), bytes per message on disk, the whole-run cost of recording an
IXV-length run (default 1500 sim seconds of the contract's 15 topics), and the chunks written
(a SIGKILL loses at most the open one: "s/chunk" is the longest sim-time span of a chunk), for
each compression, a few chunk sizes and with/without the 10 s chunk span. The container is the
``mcap`` package's ``Writer``; for reference the script also times that Writer alone on the
same bytes (the rest of ``write`` is the bag layer's bookkeeping) and ``scan_mcap`` (what
``read_messages`` / ``bag_info`` / ``recover`` start with) on the default bag.

Usage: ``.venv/bin/python scripts/bench_bag_writer.py [--steps 1500] [--repeat 5]``
"""
from __future__ import annotations

import argparse
import io
import tempfile
import time
from pathlib import Path

from reentry_sil.bag import BEST_EFFORT_QOS, BagWriter, scan_mcap
from reentry_sil.bag.samples import MIX_TOPICS, realistic_mix, step_messages
from reentry_sil.bag.schema import typestore


def bench_writer(msgs, compression: str, chunk_size: int, span, repeat: int):
    """Best-of-``repeat`` per-message write time (us), whole-run time (ms), bytes/message,
    chunk count and the longest sim-time span of a chunk (s)."""
    per, total = [], []
    for _ in range(repeat):
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "bag"
            t0 = time.perf_counter()
            w = BagWriter(out, run_info={"bench": "1"}, compression=compression,
                          chunk_size=chunk_size, chunk_span_ns=span)
            for topic, msgtype in MIX_TOPICS.items():
                w.add_topic(topic, msgtype, BEST_EFFORT_QOS if topic == "/clock" else None)
            t1 = time.perf_counter()
            for topic, _, lt, data, _ in msgs:
                w.write(topic, lt, data)
            t2 = time.perf_counter()
            w.close()
            t3 = time.perf_counter()
            per.append((t2 - t1) / len(msgs) * 1e6)
            total.append((t3 - t0) * 1e3)
            path = out / w.file_name
            size = path.stat().st_size
            chunks = scan_mcap(path, with_messages=False).chunks
    longest = max((c.end_ns - c.start_ns) / 1e9 + 1 for c in chunks)  # 1 s steps
    return min(per), min(total), size / len(msgs), len(chunks), longest


def bench_mcap_library(msgs, repeat: int) -> float:
    """Per-message time (us) of ``mcap.writer.Writer.add_message`` alone on the same bytes."""
    from mcap.writer import CompressionType, Writer

    best = []
    for _ in range(repeat):
        w = Writer(io.BytesIO(), chunk_size=64 * 1024, compression=CompressionType.ZSTD)
        w.start("ros2", "bench")
        sid = w.register_schema("x", "ros2msg", b"")
        ids = {t: w.register_channel(t, "cdr", sid, {}) for t in MIX_TOPICS}
        t0 = time.perf_counter()
        for topic, _, lt, data, _ in msgs:
            w.add_message(ids[topic], lt, data, lt)
        w.finish()
        best.append((time.perf_counter() - t0) / len(msgs) * 1e6)
    return min(best)


def bench_scan(msgs, repeat: int) -> float:
    """Best time (ms) of ``scan_mcap`` on the default bag of ``msgs``."""
    best = []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "bag"
        with BagWriter(out, run_info={"bench": "1"}) as w:
            for topic, msgtype in MIX_TOPICS.items():
                w.add_topic(topic, msgtype)
            for topic, _, lt, data, _ in msgs:
                w.write(topic, lt, data)
        for _ in range(repeat):
            t0 = time.perf_counter()
            scan_mcap(out / w.file_name)
            best.append((time.perf_counter() - t0) * 1e3)
    return min(best)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=1500, help="sim seconds (one step each)")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    msgs = list(realistic_mix(args.steps))
    n = len(msgs)
    store = typestore()
    sample = step_messages(7)
    t0 = time.perf_counter()
    for _ in range(20):
        for _, msgtype, m in sample:
            store.serialize_cdr(m, msgtype)
    ser = (time.perf_counter() - t0) / (20 * len(sample)) * 1e6
    print(f"messages: {n} ({len(MIX_TOPICS)} topics x {args.steps} steps), "
          f"mean CDR size {sum(len(m[3]) for m in msgs) / n:.0f} bytes")
    print(f"rosbags serialize_cdr (runtime's cost, not the writer's): {ser:.1f} us/message")
    print(f"{'compression':<12}{'chunk':>8}{'span':>8}{'us/msg':>9}{'run ms':>9}{'B/msg':>8}"
          f"{'chunks':>8}{'s/chunk':>9}")
    for comp, chunk, span in [("zstd", 64 * 1024, 10_000_000_000), ("zstd", 64 * 1024, None),
                              ("zstd", 16 * 1024, None), ("zstd", 1024 * 1024, None),
                              ("lz4", 64 * 1024, 10_000_000_000), ("none", 64 * 1024, 10_000_000_000)]:
        us, run_ms, bpm, nchunks, longest = bench_writer(msgs, comp, chunk, span, args.repeat)
        span_s = "-" if span is None else f"{span / 1e9:.0f}s"
        print(f"{comp:<12}{chunk // 1024:>7}K{span_s:>8}{us:>9.2f}{run_ms:>9.1f}{bpm:>8.1f}"
              f"{nchunks:>8}{longest:>9.0f}")
    print(f"mcap.writer.Writer.add_message alone (zstd, 64K), same bytes: "
          f"{bench_mcap_library(msgs, args.repeat):.2f} us/msg")
    print(f"scan_mcap of the default bag: {bench_scan(msgs, args.repeat):.0f} ms")


if __name__ == "__main__":
    main()
