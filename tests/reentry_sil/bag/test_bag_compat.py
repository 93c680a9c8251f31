"""The bag opens with independent readers: the ``mcap`` package, ``rosbags``, Foxglove's decoder."""
from __future__ import annotations

import json

import pytest
import yaml
from mcap.reader import NonSeekingReader, make_reader
from mcap.records import Chunk, DataEnd
from mcap.stream_reader import StreamReader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import Reader as Rosbag2Reader

from reentry_sil.bag import msgdef, type_hash
from reentry_sil.bag.samples import MIX_TOPICS
from reentry_sil.bag.schema import typestore


def _counts(messages):
    out = {}
    for topic, *_ in messages:
        out[topic] = out.get(topic, 0) + 1
    return out


@pytest.mark.parametrize("compression", ["zstd", "lz4", "none"])
def test_mcap_reader_sees_ros2_profile_schemas_channels_and_statistics(tmp_path, mix, tools, compression):
    """Against the ``mcap`` package's seeking reader (CRCs validated): header profile ``ros2``;
    one schema per type named ``pkg/msg/Type``, encoding ``ros2msg``, text = ``msgdef``; channels
    with ``cdr`` encoding and the ``offered_qos_profiles`` / ``topic_type_hash`` metadata rosbag2
    writes; Statistics counts equal to what was written; chunk indexes with the chosen
    compression and message indexes for every chunk; every message read back byte-identical."""
    out = tools.write_bag(tmp_path / "bag", mix, compression=compression)
    with (out / "bag_0.mcap").open("rb") as f:
        reader = make_reader(f, validate_crcs=True)
        assert reader.get_header().profile == "ros2"
        summary = reader.get_summary()
        assert summary is not None and summary.statistics is not None
        types = set(MIX_TOPICS.values())
        assert {s.name for s in summary.schemas.values()} == types
        for s in summary.schemas.values():
            assert s.encoding == "ros2msg"
            assert s.data.decode() == msgdef(s.name)
        assert {c.topic for c in summary.channels.values()} == set(MIX_TOPICS)
        for c in summary.channels.values():
            assert c.message_encoding == "cdr"
            qos = yaml.safe_load(c.metadata["offered_qos_profiles"])
            assert qos[0]["history"] == "keep_last"
            assert qos[0]["reliability"] == ("best_effort" if c.topic == "/clock" else "reliable")
            assert set(qos[0]) == {"history", "depth", "reliability", "durability", "deadline",
                                   "lifespan", "liveliness", "liveliness_lease_duration",
                                   "avoid_ros_namespace_conventions"}
            assert c.metadata["topic_type_hash"] == typestore().hash_rihs01(MIX_TOPICS[c.topic])
        st = summary.statistics
        assert st.message_count == len(mix)
        by_topic = {summary.channels[cid].topic: n for cid, n in st.channel_message_counts.items()}
        assert by_topic == _counts(mix)
        assert st.message_start_time == mix[0][2] and st.message_end_time == mix[-1][2]
        assert st.chunk_count == len(summary.chunk_indexes) >= 5
        assert st.attachment_count == 2
        expected_comp = "" if compression == "none" else compression
        for ci in summary.chunk_indexes:
            assert ci.compression == expected_comp
            assert ci.message_index_offsets and ci.message_index_length > 0
        got = [(c.topic, m.log_time, m.data) for _, c, m in reader.iter_messages(log_time_order=True)]
        assert got == [(t, lt, d) for t, _, lt, d, _ in mix]


def test_mcap_stream_reader_validates_crcs_and_finds_metadata_and_attachments(bag):
    """Against the ``mcap`` non-seeking (stream) reader with CRC validation (chunk CRCs and the
    DataEnd data-section CRC): all messages in file order; the ``rosbag2`` metadata record's
    ``serialized_metadata`` parses as rosbag2 metadata whose last copy counts every message; the
    ``reentry_sil`` record holds the run info as strings; scenario and parameter YAML files are
    attachments with their exact bytes."""
    with bag.mcap.open("rb") as f:
        msgs = [(c.topic, m.log_time, m.data) for _, c, m in
                NonSeekingReader(f, validate_crcs=True).iter_messages()]
    assert msgs == [(t, lt, d) for t, _, lt, d, _ in bag.messages]
    with bag.mcap.open("rb") as f:  # the CRCs are there to validate (0 would skip the check)
        records = list(StreamReader(f, emit_chunks=True, validate_crcs=True).records)
    assert all(r.uncompressed_crc for r in records if isinstance(r, Chunk))
    assert [r.data_section_crc != 0 for r in records if isinstance(r, DataEnd)] == [True]
    with bag.mcap.open("rb") as f:
        reader = make_reader(f)
        metadata = list(reader.iter_metadata())
        attachments = {a.name: a for a in reader.iter_attachments()}
    rosbag2 = [m for m in metadata if m.name == "rosbag2"]
    assert len(rosbag2) == 2  # at the first message and at close, as rosbag2's writer does
    final = yaml.safe_load(rosbag2[-1].metadata["serialized_metadata"])
    assert final["version"] == 9 and final["storage_identifier"] == "mcap"
    assert final["message_count"] == len(bag.messages)
    assert yaml.safe_load(rosbag2[0].metadata["serialized_metadata"])["message_count"] == 0
    (info,) = [m.metadata for m in metadata if m.name == "reentry_sil"]
    assert info["scenario"] == "ixv_nominal" and info["seed"] == "7"
    assert json.loads(info["parameters"]) == bag.run_info["parameters"]
    assert attachments["scenario.yaml"].data == bag.attachments["scenario.yaml"].encode()
    assert attachments["params.yaml"].data == bag.attachments["params.yaml"].encode()
    assert attachments["params.yaml"].media_type == "application/yaml"


def test_rosbags_anyreader_lists_topics_and_deserializes_every_message(bag, tools):
    """Against ``rosbags`` (``AnyReader`` on the bag directory): the topics with their types and
    counts from metadata.yaml; the types rebuilt from *our schema text* hash (RIHS01) to the
    recorded ``type_description_hash`` (AnyReader checks); every message deserializes to the
    values that were serialized, at its log time."""
    with AnyReader([bag.path]) as reader:
        conns = {c.topic: c for c in reader.connections}
        assert {t: c.msgtype for t, c in conns.items()} == MIX_TOPICS
        assert {t: c.msgcount for t, c in conns.items()} == _counts(bag.messages)
        got = [(c.topic, ts, tools.leaves(reader.deserialize(raw, c.msgtype)))
               for c, ts, raw in reader.messages()]
    assert got == [(t, lt, tools.leaves(m)) for t, _, lt, _, m in bag.messages]


def test_rosbags_rosbag2_reader_reads_metadata_and_storage(bag):
    """Against ``rosbags.rosbag2.Reader``: version-9 metadata.yaml accepted, message count,
    duration and start time agree with what was written, and the MCAP storage's connections
    match the metadata's (topic, type, QoS) so every message is delivered."""
    with Rosbag2Reader(bag.path) as reader:
        assert reader.message_count == len(bag.messages)
        assert reader.start_time == bag.messages[0][2]
        assert reader.duration == bag.messages[-1][2] - bag.messages[0][2] + 1
        assert reader.ros_distro == "jazzy"
        assert sum(1 for _ in reader.messages()) == len(bag.messages)
        assert reader.storage.metadata.custom["scenario"] == "ixv_nominal"


def test_foxglove_decoder_parses_schema_text(bag, tools):
    """Against Foxglove's Python ROS 2 decoder (``mcap_ros2.decoder``, a port of the parser in
    Foxglove's app): our ``ros2msg`` texts (rosbag2's ``MSG:`` layout) parse, and CDR decodes to
    the same field values as rosbags' typestore for every type of the mix."""
    with bag.mcap.open("rb") as f:
        decoded = {}
        for _, channel, message, obj in make_reader(f, decoder_factories=[DecoderFactory()]).iter_decoded_messages():
            decoded.setdefault(channel.topic, (message.log_time, obj))
    first = {}
    for t, _, lt, _, m in bag.messages:
        first.setdefault(t, (lt, m))
    assert set(decoded) == set(MIX_TOPICS)
    odom = decoded["/sim/odometry"][1]
    ref = first["/sim/odometry"][1]
    assert odom.pose.pose.position.x == ref.pose.pose.position.x
    assert list(odom.pose.covariance) == ref.pose.covariance.tolist()
    diag = decoded["/sim/corridor"][1]
    ref_d = first["/sim/corridor"][1]
    assert [s.name for s in diag.status] == [s.name for s in ref_d.status]
    assert diag.status[0].values[2].value == ref_d.status[0].values[2].value
    assert decoded["/clock"][1].clock.sec == ref.header.stamp.sec


def test_schema_text_has_rosbag2_layout():
    """Against rosbag2_cpp ``LocalMessageDefinitionSource::get_full_text`` (read in ros2/rosbag2):
    root fields first, then each dependency once, depth first in sorted order, each after a blank
    line, 80 ``=`` and ``MSG: pkg/Type``; the hash is the typestore's RIHS01."""
    text = msgdef("nav_msgs/msg/Odometry")
    sep = "\n\n" + "=" * 80 + "\nMSG: "
    parts = text.split(sep)
    assert parts[0].splitlines()[0] == "std_msgs/Header header"
    names = [p.split("\n", 1)[0] for p in parts[1:]]
    assert names == ["geometry_msgs/PoseWithCovariance", "geometry_msgs/Pose", "geometry_msgs/Point",
                     "geometry_msgs/Quaternion", "geometry_msgs/TwistWithCovariance",
                     "geometry_msgs/Twist", "geometry_msgs/Vector3", "std_msgs/Header",
                     "builtin_interfaces/Time"]
    assert type_hash("std_msgs/msg/String") == (
        "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18")


def test_metadata_yaml_parses_and_counts_match(bag):
    """Against rosbag2's ``metadata.yaml`` v9 layout (``rosbag2_storage/yaml.hpp``): every field
    rosbag2 decodes is present with its type; counts per topic and in total, start and duration,
    the file entry and the run info in ``custom_data`` match what was written."""
    doc = yaml.safe_load((bag.path / "metadata.yaml").read_text())
    info = doc["rosbag2_bagfile_information"]
    assert info["version"] == 9 and info["storage_identifier"] == "mcap"
    assert info["relative_file_paths"] == ["bag_0.mcap"] and (bag.path / "bag_0.mcap").exists()
    assert info["message_count"] == len(bag.messages)
    assert info["starting_time"]["nanoseconds_since_epoch"] == bag.messages[0][2]
    assert info["duration"]["nanoseconds"] == bag.messages[-1][2] - bag.messages[0][2]
    assert info["compression_format"] == "" and info["compression_mode"] == ""
    assert info["files"] == [{"path": "bag_0.mcap",
                              "starting_time": {"nanoseconds_since_epoch": bag.messages[0][2]},
                              "duration": info["duration"], "message_count": len(bag.messages)}]
    topics = {t["topic_metadata"]["name"]: t for t in info["topics_with_message_count"]}
    assert {k: v["message_count"] for k, v in topics.items()} == _counts(bag.messages)
    for name, t in topics.items():
        md = t["topic_metadata"]
        assert md["type"] == MIX_TOPICS[name] and md["serialization_format"] == "cdr"
        assert isinstance(md["offered_qos_profiles"], list)  # v9: a list, not a YAML string
        assert md["type_description_hash"].startswith("RIHS01_")
    assert info["ros_distro"] == "jazzy"
    assert info["custom_data"]["scenario"] == "ixv_nominal"
    assert info["custom_data"]["reentry_sil.bag_state"] == "closed"
