"""``export_csv``: one CSV per topic, fields flattened, with the contract's signal names."""
from __future__ import annotations

import csv
import dataclasses
import re
from pathlib import Path
from typing import Any, Iterator

import numpy as np

from .reader import read_messages

__all__ = ["flatten", "export_csv", "csv_name", "contract_aliases"]

TIME_COLUMNS = ("time_s", "log_time_ns")


def flatten(msg: Any, prefix: str = "") -> Iterator[tuple[str, Any]]:
    """Leaf fields of a ``rosbags`` message as ``(path, value)``.

    Paths use dots for nested messages and ``[i]`` for array elements
    (``header.stamp.sec``, ``pose.covariance[35]``, ``status[0].values[1].key``).
    """
    if dataclasses.is_dataclass(msg):
        for f in dataclasses.fields(msg):
            yield from flatten(getattr(msg, f.name), f"{prefix}.{f.name}" if prefix else f.name)
    elif isinstance(msg, np.ndarray):
        for i, v in enumerate(msg.tolist()):
            yield f"{prefix}[{i}]", v
    elif isinstance(msg, (list, tuple)):
        for i, v in enumerate(msg):
            yield from flatten(v, f"{prefix}[{i}]")
    elif isinstance(msg, np.generic):
        yield prefix, msg.item()
    else:
        yield prefix, msg


def contract_aliases(topic: str) -> dict[str, list[tuple[str, str]]]:
    """Column aliases from the topic contract: source column -> [(alias, source column)].

    A contract field whose path is a scalar gives one alias (``vector.x`` ->
    ``drag_reference_mps2``); a path naming a message gives one alias per leaf
    (``pose.pose.position.x`` -> ``position_ecef_m.x``). Empty if the contract is unavailable.
    """
    try:
        from reentry_common.topics import topic as contract_topic
        entry = contract_topic(topic)
    except Exception:  # contract missing or topic not in it: plain columns only
        return {}
    out: dict[str, list[tuple[str, str]]] = {}
    for f in getattr(entry, "fields", ()):
        out.setdefault(f.path, []).append((f.name, f.path))
    return out


def _alias_for(column: str, aliases: dict[str, list[tuple[str, str]]]) -> list[str]:
    names = []
    for path, items in aliases.items():
        if column == path:
            names += [a for a, _ in items]
        elif column.startswith(path + ".") or column.startswith(path + "["):
            names += [a + column[len(path):] for a, _ in items]
    return names


def csv_name(topic: str) -> str:
    """File name of a topic's CSV: ``/guidance/drag`` -> ``guidance__drag.csv``."""
    return re.sub(r"[^A-Za-z0-9_]", "_", topic.strip("/").replace("/", "__")) + ".csv"


def _cell(v: Any) -> Any:
    if isinstance(v, bool):
        return int(v)
    if isinstance(v, (bytes, bytearray)):
        return v.hex()
    return v  # floats print with repr (round-trip exact), strings as they are


def export_csv(bag_dir: Path, out_dir: Path, topics: list[str] | None = None) -> dict[str, Path]:
    """Write one CSV per topic of a bag.

    Columns: ``time_s`` (log time in seconds), ``log_time_ns``, then every leaf field in message
    order (``header.stamp.sec``, ``header.stamp.nanosec``, ``header.frame_id``, ``vector.x``,
    arrays as ``covariance[0]`` ...), each contract signal name (``reentry_common.topics``)
    right after the column it names. Variable-length arrays give the union of the columns seen;
    a message without a column leaves it empty.

    Parameters
    ----------
    bag_dir : Path
        The bag directory.
    out_dir : Path
        Where the CSVs go (created).
    topics : list of str, optional
        Only these topics.

    Returns
    -------
    dict
        Topic name -> CSV path.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows: dict[str, list[dict[str, Any]]] = {}
    columns: dict[str, dict[str, None]] = {}
    for m in read_messages(bag_dir, topics):
        row = {"time_s": m.log_time_ns / 1e9, "log_time_ns": m.log_time_ns}
        cols = columns.setdefault(m.topic, dict.fromkeys(TIME_COLUMNS))
        for path, value in flatten(m.msg):
            row[path] = _cell(value)
            cols.setdefault(path, None)
        rows.setdefault(m.topic, []).append(row)
    written = {}
    for topic, trows in rows.items():
        aliases = contract_aliases(topic)
        header: list[str] = []
        source: dict[str, str] = {}
        for col in columns[topic]:
            header.append(col)
            for alias in _alias_for(col, aliases):
                if alias not in source and alias not in columns[topic]:
                    header.append(alias)
                    source[alias] = col
        path = out_dir / csv_name(topic)
        with path.open("w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(header)
            for row in trows:
                w.writerow([row.get(source.get(c, c), "") for c in header])
        written[topic] = path
    return written
