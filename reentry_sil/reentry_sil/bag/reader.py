"""Reading bags: a scanner that tolerates a missing summary, ``read_messages``, ``recover``.

The scanner walks the data section record by record and stops at the first record that is
cut short (a process killed mid-write) or whose chunk fails its CRC; everything before it is
returned. It never needs the summary, so a bag left by a killed run reads up to its last
complete chunk. ``recover`` rewrites such a file with a summary (like ``mcap recover``) so
readers that need one (``rosbags``, rosbag2) open it too.
"""
from __future__ import annotations

import os
import struct
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Iterator, NamedTuple

from . import _mcap as M
from .metadata import TopicEntry, build_metadata, read_metadata_yaml, write_metadata_yaml, \
    serialized_metadata
from .schema import qos_from_yaml, typestore

__all__ = ["BagMessage", "ScanResult", "scan_mcap", "find_mcap", "read_messages", "recover",
           "BagError"]

_U16 = struct.Struct("<H").unpack_from
_U32 = struct.Struct("<I").unpack_from
_U64 = struct.Struct("<Q").unpack_from
_MSG = struct.Struct("<HIQQ").unpack_from


class BagError(Exception):
    """A bag directory or MCAP file that cannot be read."""


class BagMessage(NamedTuple):
    """One message: topic, type, log time (ns) and the decoded message (or CDR bytes)."""

    topic: str
    msgtype: str
    log_time_ns: int
    msg: Any


@dataclass
class Schema:
    id: int
    name: str
    encoding: str
    data: bytes


@dataclass
class Channel:
    id: int
    schema_id: int
    topic: str
    message_encoding: str
    metadata: dict[str, str]


@dataclass
class ChunkInfo:
    offset: int
    start_ns: int
    end_ns: int
    compression: str
    compressed_size: int
    uncompressed_size: int
    message_count: int


@dataclass
class ScanResult:
    """What a linear scan of an MCAP file found."""

    path: Path
    size: int
    profile: str = ""
    library: str = ""
    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    metadata: list[tuple[str, dict[str, str]]] = field(default_factory=list)
    attachments: list[dict[str, Any]] = field(default_factory=list)
    chunks: list[ChunkInfo] = field(default_factory=list)
    # (log_time, file order, channel id, sequence, publish time, data)
    messages: list[tuple[int, int, int, int, int, bytes]] = field(default_factory=list)
    data_end: bool = False  # a DataEnd record was reached: the data section is whole
    footer: bool = False  # a valid footer and end magic
    summary: bool = False  # the footer points at a summary
    statistics: dict[str, Any] | None = None
    truncated_at: int | None = None  # offset of the first unreadable record, if any
    problem: str = ""

    @property
    def complete(self) -> bool:
        return self.data_end and self.footer and self.truncated_at is None


def _str(buf: bytes | memoryview, at: int) -> tuple[str, int]:
    (n,) = _U32(buf, at)
    return bytes(buf[at + 4:at + 4 + n]).decode("utf-8"), at + 4 + n


def _map(buf: bytes | memoryview, at: int) -> tuple[dict[str, str], int]:
    (n,) = _U32(buf, at)
    end = at + 4 + n
    at += 4
    out = {}
    while at < end:
        k, at = _str(buf, at)
        v, at = _str(buf, at)
        out[k] = v
    return out, end


def _decompress(compression: str, data: bytes, size: int) -> bytes:
    if compression == "":
        return bytes(data)
    if compression == "zstd":
        import zstandard

        return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
    if compression == "lz4":
        import lz4.frame

        return lz4.frame.decompress(data)
    raise BagError(f"unsupported chunk compression {compression!r}")


def _parse_statistics(body: memoryview) -> dict[str, Any]:
    (count,) = _U64(body, 0)
    (schemas,) = _U16(body, 8)
    channels, attachments, metadata, chunks = struct.unpack_from("<IIII", body, 10)
    start, end = struct.unpack_from("<QQ", body, 26)
    (n,) = _U32(body, 42)
    per = {}
    for at in range(46, 46 + n, 10):
        (cid,) = _U16(body, at)
        (c,) = _U64(body, at + 2)
        per[cid] = c
    return {"message_count": count, "schema_count": schemas, "channel_count": channels,
            "attachment_count": attachments, "metadata_count": metadata, "chunk_count": chunks,
            "message_start_time": start, "message_end_time": end, "channel_message_counts": per}


def scan_mcap(path: Path, *, with_messages: bool = True) -> ScanResult:
    """Scan an MCAP file linearly, tolerating a torn tail and a missing summary.

    Parameters
    ----------
    path : Path
        The ``.mcap`` file.
    with_messages : bool
        Keep message payloads (False still counts messages per chunk).

    Returns
    -------
    ScanResult
        Header, schemas, channels, metadata records, attachments, chunks and messages found
        before the first unreadable record, plus the summary's statistics if the file has one.
    """
    path = Path(path)
    buf = path.read_bytes()
    mv = memoryview(buf)
    size = len(buf)
    res = ScanResult(path=path, size=size)
    if buf[:8] != M.MAGIC:
        raise BagError(f"{path} is not an MCAP file (bad magic)")
    at = 8
    order = 0
    summary_start = None
    if size >= 8 + 8 + 29 and buf[-8:] == M.MAGIC and buf[-37] == M.OP_FOOTER:
        res.footer = True
        (summary_start,) = _U64(mv, size - 37 + 9)
        res.summary = bool(summary_start)
    while at < size:
        if at + 9 > size:
            res.truncated_at, res.problem = at, "record header cut short"
            break
        op = buf[at]
        (length,) = _U64(mv, at + 1)
        body_at = at + 9
        if body_at + length > size:
            res.truncated_at, res.problem = at, f"record 0x{op:02x} cut short"
            break
        body = mv[body_at:body_at + length]
        try:
            if op == M.OP_HEADER:
                res.profile, p = _str(body, 0)
                res.library, _ = _str(body, p)
            elif op == M.OP_SCHEMA:
                _schema(res, body)
            elif op == M.OP_CHANNEL:
                _channel(res, body)
            elif op == M.OP_METADATA:
                name, p = _str(body, 0)
                meta, _ = _map(body, p)
                res.metadata.append((name, meta))
            elif op == M.OP_ATTACHMENT:
                log_time, create_time = struct.unpack_from("<QQ", body, 0)
                name, p = _str(body, 16)
                media, p = _str(body, p)
                (n,) = _U64(body, p)
                data = bytes(body[p + 8:p + 8 + n])
                (crc,) = _U32(body, p + 8 + n)
                if crc and zlib.crc32(bytes(body[:p + 8 + n])) != crc:
                    raise BagError("attachment CRC mismatch")
                res.attachments.append({"name": name, "media_type": media, "data": data,
                                        "log_time": log_time, "create_time": create_time})
            elif op == M.OP_MESSAGE:
                cid, seq, lt, pt = _MSG(body, 0)
                res.messages.append((lt, order, cid, seq, pt,
                                     bytes(body[22:]) if with_messages else b""))
                order += 1
            elif op == M.OP_CHUNK:
                order = _chunk(res, body, at, order, with_messages)
            elif op == M.OP_DATA_END:
                res.data_end = True
                break
            elif op == M.OP_FOOTER:
                break
            # message indexes, summary records in the data section: skipped
        except (BagError, struct.error, UnicodeDecodeError, ValueError, RuntimeError) as err:
            res.truncated_at, res.problem = at, f"record 0x{op:02x} unreadable: {err}"
            break
        at = body_at + length
    if res.summary and summary_start is not None and res.truncated_at is None:
        _read_summary(res, mv, summary_start, size - 37)
    return res


def _schema(res: ScanResult, body: memoryview) -> None:
    (sid,) = _U16(body, 0)
    name, p = _str(body, 2)
    enc, p = _str(body, p)
    (n,) = _U32(body, p)
    res.schemas[sid] = Schema(sid, name, enc, bytes(body[p + 4:p + 4 + n]))


def _channel(res: ScanResult, body: memoryview) -> None:
    cid, sid = struct.unpack_from("<HH", body, 0)
    topic, p = _str(body, 4)
    enc, p = _str(body, p)
    meta, _ = _map(body, p)
    res.channels[cid] = Channel(cid, sid, topic, enc, meta)


def _chunk(res: ScanResult, body: memoryview, offset: int, order: int, keep: bool) -> int:
    start, end, usize = struct.unpack_from("<QQQ", body, 0)
    (crc,) = _U32(body, 24)
    comp, p = _str(body, 28)
    (csize,) = _U64(body, p)
    raw = _decompress(comp, body[p + 8:p + 8 + csize], usize)
    if len(raw) != usize:
        raise BagError("chunk size mismatch")
    if crc and zlib.crc32(raw) != crc:
        raise BagError("chunk CRC mismatch")
    rv = memoryview(raw)
    at = 0
    found: list[tuple[int, int, int, int, int, bytes]] = []
    schemas: list[memoryview] = []
    channels: list[memoryview] = []
    while at < usize:
        op = raw[at]
        (length,) = _U64(rv, at + 1)
        rb = rv[at + 9:at + 9 + length]
        if at + 9 + length > usize:
            raise BagError("record overruns its chunk")
        if op == M.OP_MESSAGE:
            cid, seq, lt, pt = _MSG(rb, 0)
            found.append((lt, order, cid, seq, pt, bytes(rb[22:]) if keep else b""))
            order += 1
        elif op == M.OP_SCHEMA:
            schemas.append(rb)
        elif op == M.OP_CHANNEL:
            channels.append(rb)
        at += 9 + length
    for rb in schemas:
        _schema(res, rb)
    for rb in channels:
        _channel(res, rb)
    res.messages.extend(found)
    res.chunks.append(ChunkInfo(offset, start, end, comp, csize, usize, len(found)))
    return order


def _read_summary(res: ScanResult, mv: memoryview, start: int, stop: int) -> None:
    at = start
    while at + 9 <= stop:
        op = mv[at]
        (length,) = _U64(mv, at + 1)
        body = mv[at + 9:at + 9 + length]
        if op == M.OP_STATISTICS:
            res.statistics = _parse_statistics(body)
        at += 9 + length


def find_mcap(bag: Path) -> tuple[Path, dict[str, Any] | None]:
    """The ``.mcap`` file of a bag directory (or a file path) and its metadata.yaml mapping."""
    bag = Path(bag)
    if bag.is_file():
        return bag, read_metadata_yaml(bag.parent)
    if not bag.is_dir():
        raise BagError(f"{bag} is neither a bag directory nor an MCAP file")
    meta = read_metadata_yaml(bag)
    if meta and meta.get("relative_file_paths"):
        path = bag / Path(meta["relative_file_paths"][0]).name
        if path.exists():
            return path, meta
    files = sorted(bag.glob("*.mcap"))
    if len(files) != 1:
        raise BagError(f"{bag}: expected one .mcap file, found {len(files)}")
    return files[0], meta


def _register_missing_types(scan: ScanResult) -> Any:
    """The Jazzy typestore, plus any bag type it lacks (parsed from the bag's schemas)."""
    store = typestore()
    missing = [s for s in scan.schemas.values() if s.name not in store.fielddefs]
    if not missing:
        return store
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    own = get_typestore(Stores.ROS2_JAZZY)
    for s in missing:
        if s.encoding != "ros2msg":
            raise BagError(f"cannot decode {s.name}: schema encoding {s.encoding!r}")
        own.register(get_types_from_msg(s.data.decode("utf-8"), s.name))
    return own


def read_messages(bag_dir: Path, topics: Iterable[str] | None = None, *,
                  raw: bool = False) -> Iterator[BagMessage]:
    """Yield the messages of a bag in log-time order (ties in file order).

    Parameters
    ----------
    bag_dir : Path
        Bag directory (or its ``.mcap`` file). A file without summary (killed run) is read up
        to its last complete chunk.
    topics : iterable of str, optional
        Only these topics.
    raw : bool
        Yield CDR bytes instead of decoded ``rosbags`` messages.

    Yields
    ------
    BagMessage
        ``(topic, msgtype, log_time_ns, msg)``.
    """
    path, _ = find_mcap(bag_dir)
    scan = scan_mcap(path)
    wanted = None if topics is None else set(topics)
    store = None if raw else _register_missing_types(scan)
    chans = {}
    for cid, ch in scan.channels.items():
        sch = scan.schemas.get(ch.schema_id)
        chans[cid] = (ch.topic, sch.name if sch else "")
    for lt, _, cid, _, _, data in sorted(scan.messages, key=lambda m: (m[0], m[1])):
        topic, msgtype = chans[cid]
        if wanted is not None and topic not in wanted:
            continue
        yield BagMessage(topic, msgtype, lt, data if raw else store.deserialize_cdr(data, msgtype))


def recover(bag_dir: Path, out_dir: Path | None = None, *, keep_original: bool = True) -> dict[str, Any]:
    """Rewrite a bag left by a killed run with a summary and a matching ``metadata.yaml``.

    Parameters
    ----------
    bag_dir : Path
        The bag directory.
    out_dir : Path, optional
        Write the recovered bag there (a new directory); default: in place, atomically.
    keep_original : bool
        In place: keep the unrecovered file as ``<name>.mcap.incomplete``.

    Returns
    -------
    dict
        ``messages``, ``chunks``, ``dropped_bytes`` (the torn tail), ``was_complete``, ``path``.
    """
    from .writer import BAG_STATE_KEY, ROSBAG2_RECORD

    bag_dir = Path(bag_dir)
    src, _ = find_mcap(bag_dir)
    scan = scan_mcap(src)
    if scan.profile != "ros2":
        raise BagError(f"{src}: profile {scan.profile!r}, expected ros2")
    target_dir = bag_dir if out_dir is None else Path(out_dir)
    target_dir.mkdir(parents=True, exist_ok=True)
    name = src.name if out_dir is None else f"{target_dir.name}_0.mcap"
    tmp = target_dir / (name + ".recovering")
    if tmp.exists():
        tmp.unlink()
    compression = scan.chunks[0].compression if scan.chunks else "zstd"
    chunk_size = max([c.uncompressed_size for c in scan.chunks] + [64 * 1024])
    w = M.McapFileWriter(tmp, profile=scan.profile, library=scan.library,
                         compression=compression, chunk_size=chunk_size)
    run_info: dict[str, str] = {}
    for rec_name, meta in scan.metadata:
        if rec_name == ROSBAG2_RECORD:
            continue
        if rec_name == "reentry_sil":
            run_info = dict(meta)
        w.add_metadata(rec_name, meta)
    for att in scan.attachments:
        w.add_attachment(att["name"], att["media_type"], att["data"], log_time=att["log_time"],
                         create_time=att["create_time"])
    schema_ids = {}
    for sid in sorted(scan.schemas):
        s = scan.schemas[sid]
        w.add_schema(sid, s.name, s.encoding, s.data)
        schema_ids[sid] = s.name
    topics: dict[int, TopicEntry] = {}
    for cid in sorted(scan.channels):
        ch = scan.channels[cid]
        w.add_channel(cid, ch.schema_id, ch.topic, ch.message_encoding, ch.metadata)
        topics[cid] = TopicEntry(ch.topic, schema_ids.get(ch.schema_id, ""),
                                 qos_from_yaml(ch.metadata.get("offered_qos_profiles", "")),
                                 ch.metadata.get("topic_type_hash", ""),
                                 serialization_format=ch.message_encoding)
    # rewrite chunk by chunk, in the original grouping
    msgs = scan.messages
    starts = set()
    n = 0
    for c in scan.chunks:
        starts.add(n)
        n += c.message_count
    for i, (lt, _, cid, seq, pt, data) in enumerate(msgs):
        if i in starts and i:
            w.flush_chunk()
        w.add_message(cid, seq, lt, pt, data)
        topics[cid].message_count += 1
    w.flush_chunk()
    start = min((m[0] for m in msgs), default=0)
    end = max((m[0] for m in msgs), default=0)
    custom = dict(run_info)
    custom[BAG_STATE_KEY] = "closed" if scan.complete else "recovered"
    info = build_metadata(file_name=name, topics=[topics[c] for c in sorted(topics)],
                          start_ns=start, end_ns=end, message_count=len(msgs), custom_data=custom)
    w.add_metadata(ROSBAG2_RECORD, {"serialized_metadata": serialized_metadata(info)})
    w.close()
    final = target_dir / name
    if out_dir is None and keep_original:
        os.replace(src, src.with_name(src.name + ".incomplete"))
    os.replace(tmp, final)
    write_metadata_yaml(target_dir, info)
    return {"path": str(final), "messages": len(msgs), "chunks": len(scan.chunks),
            "dropped_bytes": 0 if scan.truncated_at is None else scan.size - scan.truncated_at,
            "was_complete": scan.complete, "problem": scan.problem}
