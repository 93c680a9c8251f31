"""``BagWriter``: a rosbag2 (Jazzy, MCAP storage) bag directory written without ROS."""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Mapping

from ._mcap import McapFileWriter
from .metadata import TopicEntry, build_metadata, serialized_metadata, write_metadata_yaml
from .schema import QosProfile, msgdef, qos_list, qos_to_yaml, type_hash

__all__ = ["BagWriter", "RUN_INFO_RECORD", "LIBRARY", "stringify_run_info", "media_type_for"]

RUN_INFO_RECORD = "reentry_sil"  # name of the MCAP metadata record holding run_info
ROSBAG2_RECORD = "rosbag2"  # rosbag2_storage_mcap's record (key serialized_metadata)
LIBRARY = "reentry_sil.bag 1"  # fixed: the file must not depend on who wrote it, or when
BAG_STATE_KEY = "reentry_sil.bag_state"  # custom_data: recording | closed | recovered
DEFAULT_CHUNK_SIZE = 64 * 1024
DEFAULT_CHUNK_SPAN_NS = 10_000_000_000


def stringify_run_info(run_info: Mapping[str, Any]) -> dict[str, str]:
    """Run info as an MCAP/rosbag2 string map: strings as they are, anything else as JSON."""
    out = {}
    for key, value in run_info.items():
        out[str(key)] = value if isinstance(value, str) else json.dumps(value, sort_keys=True,
                                                                        default=str)
    return out


def media_type_for(name: str) -> str:
    """A media type from a file name (YAML, JSON, text, else octet-stream)."""
    low = name.lower()
    if low.endswith((".yaml", ".yml")):
        return "application/yaml"
    if low.endswith(".json"):
        return "application/json"
    if low.endswith((".txt", ".md", ".csv")):
        return "text/plain"
    return "application/octet-stream"


class BagWriter:
    """Write a rosbag2 bag directory: ``metadata.yaml`` plus one chunked, compressed ``.mcap``.

    Parameters
    ----------
    out_dir : Path
        The bag directory to create (e.g. ``OUT/bag``); it must not exist or be empty.
    run_info : dict
        How the run was made (command, scenario name, git revision, parameters, ...). Stored as
        the MCAP metadata record ``reentry_sil`` (values as strings, non-strings as JSON) and as
        ``custom_data`` of ``metadata.yaml``.
    compression : {'zstd', 'lz4', 'none'}
        MCAP chunk compression.
    chunk_size : int
        A chunk is closed when its uncompressed payload reaches this many bytes ...
    chunk_span_ns : int or None
        ... or when a message's log time is this far past the chunk's first one. Closed chunks
        reach the kernel at once: a killed run keeps every closed chunk.
    attachments : mapping of str to bytes, str or Path, optional
        Files stored as MCAP attachments (e.g. the scenario YAML and parameter YAML files):
        name -> content, or name -> path of the file to read.
    attachment_time_ns : int
        Log time of the attachments (no wall clock is read anywhere, so equal input gives a
        byte-identical file).

    Notes
    -----
    ``metadata.yaml`` is written at once (no messages, ``bag_state: recording``), again at the
    first message (with the topics) and at ``close``. The ``rosbag2`` MCAP metadata record is
    written at the first message and at close, as rosbag2's ``SequentialWriter`` does at open and
    close. Messages are written in call order; readers sort by log time.
    """

    def __init__(self, out_dir: Path, *, run_info: Mapping[str, Any],
                 compression: str = "zstd", chunk_size: int = DEFAULT_CHUNK_SIZE,
                 chunk_span_ns: int | None = DEFAULT_CHUNK_SPAN_NS,
                 attachments: Mapping[str, bytes | str | Path] | None = None,
                 attachment_time_ns: int = 0) -> None:
        self.out_dir = Path(out_dir)
        self.out_dir.mkdir(parents=True, exist_ok=True)
        if any(self.out_dir.iterdir()):
            raise FileExistsError(f"bag directory {self.out_dir} is not empty")
        self.file_name = f"{self.out_dir.name}_0.mcap"
        self.run_info = stringify_run_info(run_info)
        self.chunk_span_ns = chunk_span_ns
        self._topics: dict[str, TopicEntry] = {}
        self._channel: dict[str, int] = {}
        self._schema: dict[str, int] = {}
        self._seq: dict[str, int] = {}
        self._start = 0
        self._end = 0
        self._count = 0
        self._started = False
        self._state = "recording"
        self._mcap = McapFileWriter(self.out_dir / self.file_name, profile="ros2",
                                    library=LIBRARY, compression=compression,
                                    chunk_size=chunk_size)
        self._mcap.add_metadata(RUN_INFO_RECORD, self.run_info)
        for name, content in (attachments or {}).items():
            if isinstance(content, Path):
                content = content.read_bytes()
            elif isinstance(content, str):
                content = content.encode("utf-8")
            self._mcap.add_attachment(name, media_type_for(name), bytes(content),
                                      log_time=attachment_time_ns)
        self._write_yaml()

    # -- topics ------------------------------------------------------------------------------
    def add_topic(self, name: str, msgtype: str,
                  qos: QosProfile | list[QosProfile] | None = None) -> None:
        """Register a topic: an MCAP schema (once per type) and channel.

        Parameters
        ----------
        name : str
            Topic name, e.g. ``/guidance/drag``.
        msgtype : str
            ``pkg/msg/Type`` of the ROS 2 Jazzy typestore.
        qos : QosProfile or list of QosProfile, optional
            Offered QoS of the publisher(s); default KEEP_LAST(10), RELIABLE, VOLATILE.
        """
        if name in self._topics:
            raise ValueError(f"topic {name} already added")
        profiles = qos_list(qos)
        self._add_topic_raw(name, msgtype, "ros2msg", msgdef(msgtype).encode("utf-8"),
                            profiles, type_hash(msgtype))

    def _add_topic_raw(self, name: str, msgtype: str, schema_encoding: str, schema_data: bytes,
                       qos: list[QosProfile], rihs01: str, qos_text: str | None = None) -> None:
        if msgtype not in self._schema:
            sid = len(self._schema) + 1
            self._mcap.add_schema(sid, msgtype, schema_encoding, schema_data)
            self._schema[msgtype] = sid
        cid = len(self._channel) + 1
        self._mcap.add_channel(cid, self._schema[msgtype], name, "cdr", {
            "offered_qos_profiles": qos_to_yaml(qos) if qos_text is None else qos_text,
            "topic_type_hash": rihs01,
        })
        self._channel[name] = cid
        self._seq[name] = 0
        self._topics[name] = TopicEntry(name, msgtype, qos, rihs01)
        if self._started:
            self._write_yaml()

    @property
    def topics(self) -> dict[str, str]:
        """Registered topics: name -> message type."""
        return {n: t.msgtype for n, t in self._topics.items()}

    # -- messages ----------------------------------------------------------------------------
    def write(self, topic: str, log_time_ns: int, cdr_bytes: bytes, *,
              publish_time_ns: int | None = None) -> None:
        """Append one serialized message.

        Parameters
        ----------
        topic : str
            A topic registered with ``add_topic``.
        log_time_ns : int
            Receive time in ns (the run's sim time: rosbag2's ``recv_timestamp``).
        cdr_bytes : bytes
            The message as CDR with its 4-byte encapsulation header (``serialize_cdr`` output).
        publish_time_ns : int, optional
            Send time (``send_timestamp``); defaults to ``log_time_ns``.
        """
        cid = self._channel.get(topic)
        if cid is None:
            raise KeyError(f"topic {topic} was not added")
        if not self._started:
            self._first_message()
        mc = self._mcap
        if (self.chunk_span_ns is not None and mc.open_chunk_messages
                and log_time_ns - mc.open_chunk_start >= self.chunk_span_ns):
            mc.flush_chunk()
        seq = self._seq[topic] = self._seq[topic] + 1
        entry = self._topics[topic]
        entry.message_count += 1
        if self._count == 0:
            self._start = self._end = log_time_ns
        elif log_time_ns < self._start:
            self._start = log_time_ns
        elif log_time_ns > self._end:
            self._end = log_time_ns
        self._count += 1
        mc.add_message(cid, seq, log_time_ns,
                       log_time_ns if publish_time_ns is None else publish_time_ns, cdr_bytes)

    def flush(self) -> None:
        """Close the open chunk now (it reaches the kernel; no fsync)."""
        self._mcap.flush_chunk()

    @property
    def message_count(self) -> int:
        """Messages written so far."""
        return self._count

    @property
    def durable_message_count(self) -> int:
        """Messages inside closed chunks: what survives if the process is killed now."""
        return self._mcap.flushed_message_count

    # -- metadata ------------------------------------------------------------------------------
    def _info(self) -> dict[str, Any]:
        custom = dict(self.run_info)
        custom[BAG_STATE_KEY] = self._state
        return build_metadata(file_name=self.file_name, topics=list(self._topics.values()),
                              start_ns=self._start, end_ns=self._end,
                              message_count=self._count, custom_data=custom)

    def _write_yaml(self) -> None:
        write_metadata_yaml(self.out_dir, self._info())

    def _first_message(self) -> None:
        self._started = True
        self._mcap.add_metadata(ROSBAG2_RECORD, {"serialized_metadata": serialized_metadata(self._info())})
        self._write_yaml()

    def close(self) -> None:
        """Flush, write the final ``rosbag2`` record, the MCAP summary, and ``metadata.yaml``."""
        if self._mcap.closed:
            return
        self._mcap.flush_chunk()
        self._state = "closed" if self._state == "recording" else self._state
        self._mcap.add_metadata(ROSBAG2_RECORD, {"serialized_metadata": serialized_metadata(self._info())})
        self._mcap.close()
        self._write_yaml()

    def __enter__(self) -> "BagWriter":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
