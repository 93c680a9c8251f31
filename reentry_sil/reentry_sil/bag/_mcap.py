"""A lean MCAP writer (format version 0, https://mcap.dev/spec) for the bag layer.

Why not ``mcap.writer.Writer``: it costs about 3.5 us per message in its Python record
builders, about a third of the recording budget of a run (see ``docs/logging.md``); the hot
path here packs one message record with a single ``struct`` call (about 0.7 us). Everything a
reader sees is plain MCAP: the tests read these files with the ``mcap`` package's readers
(CRC validated) and with ``rosbags``.

Layout written::

    magic, Header, [Schema, Channel, Metadata, Attachment records outside chunks],
    Chunk + its MessageIndex records (one ``write`` each, so a killed process leaves whole
    chunks or a torn last one), ..., DataEnd, Summary (Schemas, Channels, Statistics,
    ChunkIndexes, AttachmentIndexes, MetadataIndexes), SummaryOffsets, Footer, magic.

The file is opened unbuffered: every record group reaches the kernel when it is complete,
so SIGKILL (not a power cut: no fsync) loses at most the open chunk.
"""
from __future__ import annotations

import os
import struct
import zlib
from pathlib import Path
from typing import Callable, Mapping

MAGIC = b"\x89MCAP0\r\n"

OP_HEADER = 0x01
OP_FOOTER = 0x02
OP_SCHEMA = 0x03
OP_CHANNEL = 0x04
OP_MESSAGE = 0x05
OP_CHUNK = 0x06
OP_MESSAGE_INDEX = 0x07
OP_CHUNK_INDEX = 0x08
OP_ATTACHMENT = 0x09
OP_ATTACHMENT_INDEX = 0x0A
OP_STATISTICS = 0x0B
OP_METADATA = 0x0C
OP_METADATA_INDEX = 0x0D
OP_SUMMARY_OFFSET = 0x0E
OP_DATA_END = 0x0F

_MSG_HEAD = struct.Struct("<BQHIQQ")  # opcode, record length, channel, sequence, log, publish
_U16 = struct.Struct("<H")
_U32 = struct.Struct("<I")
_U64 = struct.Struct("<Q")


def _str(s: str) -> bytes:
    b = s.encode("utf-8")
    return _U32.pack(len(b)) + b


def _bytes32(b: bytes) -> bytes:
    return _U32.pack(len(b)) + b


def _map(m: Mapping[str, str]) -> bytes:
    body = b"".join(_str(k) + _str(v) for k, v in sorted(m.items()))
    return _U32.pack(len(body)) + body


def _record(op: int, body: bytes) -> bytes:
    return bytes((op,)) + _U64.pack(len(body)) + body


def make_compressor(compression: str) -> Callable[[bytes], bytes]:
    """The chunk compressor for an MCAP compression name ('zstd', 'lz4' or '')."""
    if compression == "zstd":
        import zstandard

        return zstandard.ZstdCompressor(level=3).compress
    if compression == "lz4":
        import lz4.frame

        return lz4.frame.compress
    if compression in ("", "none"):
        return lambda data: data
    raise ValueError(f"unsupported chunk compression {compression!r} (zstd, lz4 or none)")


class McapFileWriter:
    """Writes one MCAP file record by record; the caller owns ids and ordering.

    Parameters
    ----------
    path : Path
        File to create (must not exist).
    profile, library : str
        Header fields (``ros2`` and a fixed library string: no clock, no host name).
    compression : str
        ``'zstd'``, ``'lz4'`` or ``''``.
    chunk_size : int
        Uncompressed chunk payload size in bytes after which a chunk is closed.
    """

    def __init__(self, path: Path, *, profile: str, library: str, compression: str,
                 chunk_size: int) -> None:
        self.path = Path(path)
        self.compression = "" if compression == "none" else compression
        self._compress = make_compressor(self.compression)
        self.chunk_size = int(chunk_size)
        fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
        self._f = os.fdopen(fd, "wb", buffering=0)
        self._pos = 0
        self._crc = 0
        self.schemas: dict[int, bytes] = {}  # id -> record bytes (repeated in the summary)
        self.channels: dict[int, bytes] = {}
        self.channel_counts: dict[int, int] = {}
        self.chunk_indexes: list[bytes] = []
        self.attachment_indexes: list[bytes] = []
        self.metadata_indexes: list[bytes] = []
        self.message_count = 0
        self.message_start = 0
        self.message_end = 0
        self.flushed_message_count = 0  # messages inside complete chunks on disk
        self._buf = bytearray()
        self._index: dict[int, list[tuple[int, int]]] = {}
        self._chunk_start = 0
        self._chunk_end = 0
        self._chunk_n = 0
        self.closed = False
        self._emit(MAGIC + _record(OP_HEADER, _str(profile) + _str(library)))

    # -- raw output ----------------------------------------------------------------------
    def _emit(self, data: bytes) -> int:
        """Write ``data`` in one call; returns its file offset."""
        at = self._pos
        view = memoryview(data)
        while view:
            n = self._f.write(view)
            view = view[n:]
        self._pos += len(data)
        self._crc = zlib.crc32(data, self._crc)
        return at

    # -- definitions and file-level records ------------------------------------------------
    def add_schema(self, schema_id: int, name: str, encoding: str, data: bytes) -> None:
        rec = _record(OP_SCHEMA, _U16.pack(schema_id) + _str(name) + _str(encoding) + _bytes32(data))
        self.schemas[schema_id] = rec
        self._emit(rec)

    def add_channel(self, channel_id: int, schema_id: int, topic: str, message_encoding: str,
                    metadata: Mapping[str, str]) -> None:
        rec = _record(OP_CHANNEL, _U16.pack(channel_id) + _U16.pack(schema_id) + _str(topic)
                      + _str(message_encoding) + _map(metadata))
        self.channels[channel_id] = rec
        self.channel_counts.setdefault(channel_id, 0)
        self._emit(rec)

    def add_metadata(self, name: str, metadata: Mapping[str, str]) -> None:
        rec = _record(OP_METADATA, _str(name) + _map(metadata))
        at = self._emit(rec)
        self.metadata_indexes.append(_record(
            OP_METADATA_INDEX, _U64.pack(at) + _U64.pack(len(rec)) + _str(name)))

    def add_attachment(self, name: str, media_type: str, data: bytes, *, log_time: int = 0,
                       create_time: int = 0) -> None:
        body = (_U64.pack(log_time) + _U64.pack(create_time) + _str(name) + _str(media_type)
                + _U64.pack(len(data)) + data)
        rec = _record(OP_ATTACHMENT, body + _U32.pack(zlib.crc32(body)))
        at = self._emit(rec)
        self.attachment_indexes.append(_record(
            OP_ATTACHMENT_INDEX, _U64.pack(at) + _U64.pack(len(rec)) + _U64.pack(log_time)
            + _U64.pack(create_time) + _U64.pack(len(data)) + _str(name) + _str(media_type)))

    # -- messages --------------------------------------------------------------------------
    def add_message(self, channel_id: int, sequence: int, log_time: int, publish_time: int,
                    data: bytes) -> None:
        buf = self._buf
        if self._chunk_n == 0:
            self._chunk_start = self._chunk_end = log_time
        elif log_time < self._chunk_start:
            self._chunk_start = log_time
        elif log_time > self._chunk_end:
            self._chunk_end = log_time
        idx = self._index.get(channel_id)
        if idx is None:
            idx = self._index[channel_id] = []
        idx.append((log_time, len(buf)))
        buf += _MSG_HEAD.pack(OP_MESSAGE, 22 + len(data), channel_id, sequence, log_time,
                              publish_time)
        buf += data
        self._chunk_n += 1
        if len(buf) >= self.chunk_size:
            self.flush_chunk()

    @property
    def open_chunk_messages(self) -> int:
        return self._chunk_n

    @property
    def open_chunk_start(self) -> int:
        return self._chunk_start

    def flush_chunk(self) -> None:
        """Close the open chunk (if it holds messages) and write it with its indexes."""
        if self._chunk_n == 0:
            return
        raw = bytes(self._buf)
        packed = self._compress(raw)
        body = (_U64.pack(self._chunk_start) + _U64.pack(self._chunk_end) + _U64.pack(len(raw))
                + _U32.pack(zlib.crc32(raw)) + _str(self.compression) + _U64.pack(len(packed)))
        chunk = _record(OP_CHUNK, body + packed)
        chunk_at = self._pos
        parts = [chunk]
        offsets: dict[int, int] = {}
        at = chunk_at + len(chunk)
        for cid in sorted(self._index):
            entries = self._index[cid]
            self.channel_counts[cid] = self.channel_counts.get(cid, 0) + len(entries)
            rec = _record(OP_MESSAGE_INDEX, _U16.pack(cid) + _U32.pack(16 * len(entries))
                          + b"".join(_U64.pack(t) + _U64.pack(o) for t, o in entries))
            offsets[cid] = at
            at += len(rec)
            parts.append(rec)
        index_len = at - chunk_at - len(chunk)
        self._emit(b"".join(parts))
        offs = b"".join(_U16.pack(c) + _U64.pack(o) for c, o in offsets.items())
        self.chunk_indexes.append(_record(
            OP_CHUNK_INDEX, _U64.pack(self._chunk_start) + _U64.pack(self._chunk_end)
            + _U64.pack(chunk_at) + _U64.pack(len(chunk)) + _U32.pack(len(offs)) + offs
            + _U64.pack(index_len) + _str(self.compression) + _U64.pack(len(packed))
            + _U64.pack(len(raw))))
        if self.message_count == 0:
            self.message_start, self.message_end = self._chunk_start, self._chunk_end
        else:
            self.message_start = min(self.message_start, self._chunk_start)
            self.message_end = max(self.message_end, self._chunk_end)
        self.message_count += self._chunk_n
        self.flushed_message_count = self.message_count
        self._buf = bytearray()
        self._index = {}
        self._chunk_n = 0

    # -- end -------------------------------------------------------------------------------
    def close(self) -> None:
        """Flush the open chunk, write DataEnd, the summary and the footer, close the file."""
        if self.closed:
            return
        self.flush_chunk()
        self._emit(_record(OP_DATA_END, _U32.pack(self._crc)))
        summary_start = self._pos
        groups: list[tuple[int, bytes]] = []

        def group(op: int, records: list[bytes]) -> None:
            if records:
                groups.append((op, b"".join(records)))

        group(OP_SCHEMA, [self.schemas[k] for k in sorted(self.schemas)])
        group(OP_CHANNEL, [self.channels[k] for k in sorted(self.channels)])
        counts = b"".join(_U16.pack(c) + _U64.pack(n) for c, n in sorted(self.channel_counts.items()))
        stats = (_U64.pack(self.message_count) + _U16.pack(len(self.schemas))
                 + _U32.pack(len(self.channels)) + _U32.pack(len(self.attachment_indexes))
                 + _U32.pack(len(self.metadata_indexes)) + _U32.pack(len(self.chunk_indexes))
                 + _U64.pack(self.message_start) + _U64.pack(self.message_end)
                 + _U32.pack(len(counts)) + counts)
        group(OP_STATISTICS, [_record(OP_STATISTICS, stats)])
        group(OP_CHUNK_INDEX, self.chunk_indexes)
        group(OP_ATTACHMENT_INDEX, self.attachment_indexes)
        group(OP_METADATA_INDEX, self.metadata_indexes)
        summary = bytearray()
        offsets = bytearray()
        for op, data in groups:
            offsets += _record(OP_SUMMARY_OFFSET, bytes((op,)) + _U64.pack(summary_start + len(summary))
                               + _U64.pack(len(data)))
            summary += data
        offset_start = summary_start + len(summary)
        tail = bytes(summary) + bytes(offsets)
        footer_head = bytes((OP_FOOTER,)) + _U64.pack(20) + _U64.pack(summary_start) + _U64.pack(offset_start)
        crc = zlib.crc32(footer_head, zlib.crc32(tail))
        self._emit(tail + footer_head + _U32.pack(crc) + MAGIC)
        self._f.close()
        self.closed = True

    def abort(self) -> None:
        """Close the file descriptor without a summary (what a crash leaves, minus the open chunk)."""
        if not self.closed:
            self._f.close()
            self.closed = True
