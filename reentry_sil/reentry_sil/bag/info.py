"""``bag_info``: what a bag holds (topics, types, counts, rates, times, compression, run info)."""
from __future__ import annotations

from collections import defaultdict
from pathlib import Path
from typing import Any

from .reader import find_mcap, scan_mcap
from .schema import qos_from_yaml

__all__ = ["bag_info", "format_bag_info"]


def bag_info(bag_dir: Path) -> dict[str, Any]:
    """Summarise a bag directory (or ``.mcap`` file).

    Works on bags left by a killed run (read up to the last complete chunk; ``complete`` is
    then False and ``problem`` says where the file was cut).

    Returns
    -------
    dict
        ``path``, ``file``, ``size_bytes``, ``profile``, ``library``, ``complete``,
        ``has_summary``, ``problem``, ``message_count``, ``start_ns``, ``end_ns``, ``duration_s``,
        ``topics`` (list of dicts: ``name``, ``type``, ``count``, ``rate_hz``, ``first_ns``,
        ``last_ns``, ``qos``, ``type_hash``), ``compression`` (``formats``, ``chunks``,
        ``compressed_bytes``, ``uncompressed_bytes``, ``ratio``), ``run_info`` (the
        ``reentry_sil`` record), ``attachments`` (name, media type, size), ``metadata_yaml``
        (its message count and whether it matches the file), ``statistics_match`` (summary
        Statistics equal to the scanned counts, or None without a summary).
    """
    path, meta = find_mcap(bag_dir)
    scan = scan_mcap(path, with_messages=False)
    per_count: dict[int, int] = defaultdict(int)
    first: dict[int, int] = {}
    last: dict[int, int] = {}
    for lt, _, cid, _, _, _ in scan.messages:
        per_count[cid] += 1
        if cid not in first or lt < first[cid]:
            first[cid] = lt
        if cid not in last or lt > last[cid]:
            last[cid] = lt
    topics = []
    for cid in sorted(scan.channels):
        ch = scan.channels[cid]
        n = per_count.get(cid, 0)
        span = (last[cid] - first[cid]) / 1e9 if n > 1 else 0.0
        topics.append({
            "name": ch.topic,
            "type": scan.schemas[ch.schema_id].name if ch.schema_id in scan.schemas else "",
            "count": n,
            "rate_hz": (n - 1) / span if span > 0 else 0.0,
            "first_ns": first.get(cid),
            "last_ns": last.get(cid),
            "qos": [q.to_dict() for q in qos_from_yaml(ch.metadata.get("offered_qos_profiles", ""))],
            "type_hash": ch.metadata.get("topic_type_hash", ""),
        })
    count = len(scan.messages)
    start = min(first.values(), default=0)
    end = max(last.values(), default=0)
    comp = sum(c.compressed_size for c in scan.chunks)
    uncomp = sum(c.uncompressed_size for c in scan.chunks)
    run_info: dict[str, str] = {}
    for name, rec in scan.metadata:
        if name == "reentry_sil":
            run_info = dict(rec)
    stats_match = None
    if scan.statistics is not None:
        st = scan.statistics
        stats_match = (st.message_count == count
                       and {k: v for k, v in st.channel_message_counts.items() if v}
                       == {k: v for k, v in per_count.items() if v})
    yaml_count = None if meta is None else meta.get("message_count")
    return {
        "path": str(Path(bag_dir)),
        "file": path.name,
        "size_bytes": scan.size,
        "profile": scan.profile,
        "library": scan.library,
        "complete": scan.complete,
        "has_summary": scan.summary,
        "problem": scan.problem,
        "message_count": count,
        "start_ns": start,
        "end_ns": end,
        "duration_s": (end - start) / 1e9 if count else 0.0,
        "topics": topics,
        "compression": {
            "formats": sorted({c.compression or "none" for c in scan.chunks}),
            "chunks": len(scan.chunks),
            "compressed_bytes": comp,
            "uncompressed_bytes": uncomp,
            "ratio": uncomp / comp if comp else 0.0,
        },
        "run_info": run_info,
        "attachments": [{"name": a["name"], "media_type": a["media_type"], "size": len(a["data"])}
                        for a in scan.attachments],
        "metadata_yaml": {
            "present": meta is not None,
            "message_count": yaml_count,
            "matches_file": yaml_count == count,
            "ros_distro": None if meta is None else meta.get("ros_distro"),
            "bag_state": None if meta is None else (meta.get("custom_data") or {}).get("reentry_sil.bag_state"),
        },
        "statistics_match": stats_match,
    }


def _t(ns: int) -> str:
    return f"{ns / 1e9:.3f} s"


def format_bag_info(info: dict[str, Any]) -> str:
    """Human-readable text of ``bag_info`` (in the spirit of ``ros2 bag info``)."""
    c = info["compression"]
    state = "complete" if info["complete"] else f"INCOMPLETE ({info['problem'] or 'no summary'})"
    lines = [
        f"Bag:          {info['path']}  ({info['file']}, {info['size_bytes']} bytes, {state})",
        f"Storage:      mcap, profile {info['profile']}, written by {info['library']}",
        f"Duration:     {info['duration_s']:.3f} s",
        f"Start / end:  {_t(info['start_ns'])} / {_t(info['end_ns'])} (log time = sim time)",
        f"Messages:     {info['message_count']}",
        f"Compression:  {', '.join(c['formats']) or 'none'} chunks: {c['chunks']}, "
        f"{c['uncompressed_bytes']} -> {c['compressed_bytes']} bytes (x{c['ratio']:.1f})",
    ]
    y = info["metadata_yaml"]
    if not y["present"]:
        lines.append("metadata.yaml: missing")
    elif not y["matches_file"]:
        lines.append(f"metadata.yaml: says {y['message_count']} messages (state "
                     f"{y['bag_state']}): run `recover` to rewrite it")
    width = max([len(t["name"]) for t in info["topics"]] + [5])
    twidth = max([len(t["type"]) for t in info["topics"]] + [4])
    lines.append("Topics:")
    for t in info["topics"]:
        lines.append(f"  {t['name']:<{width}}  {t['type']:<{twidth}}  {t['count']:>7}  "
                     f"{t['rate_hz']:8.3f} Hz")
    if info["run_info"]:
        lines.append("Run info:")
        for k, v in sorted(info["run_info"].items()):
            v1 = v if len(v) <= 100 else v[:97] + "..."
            lines.append(f"  {k}: {v1}")
    if info["attachments"]:
        lines.append("Attachments:")
        for a in info["attachments"]:
            lines.append(f"  {a['name']} ({a['media_type']}, {a['size']} bytes)")
    return "\n".join(lines)
