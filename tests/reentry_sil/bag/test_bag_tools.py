"""Our reader and tools: time order, info numbers, CSV export, stored run info, determinism."""
from __future__ import annotations

import csv

import pytest
import yaml

from reentry_sil.bag import BagWriter, bag_info, export_csv, format_bag_info, read_messages, scan_mcap
from reentry_sil.bag.csv_export import csv_name
from reentry_sil.bag.samples import MIX_TOPICS


def test_read_messages_yields_log_time_order_with_ties_in_file_order(tmp_path, mix, tools):
    """Against the written sequence: messages written out of time order (later steps first,
    inside and across chunks) come back sorted by log time, equal log times in write order;
    decoded values equal the originals; ``raw`` gives the exact CDR bytes; ``topics`` filters."""
    steps = [mix[i:i + 15] for i in range(0, len(mix), 15)]
    order = []
    for a, b in zip(steps[0::2], steps[1::2]):  # swap each pair of steps: time goes back
        order += b + a
    tools.write_bag(tmp_path / "bag", order, chunk_size=4096)
    got = list(read_messages(tmp_path / "bag", raw=True))
    expected = sorted(order, key=lambda m: m[2])  # stable: ties stay in write order
    assert [(g.topic, g.log_time_ns, g.msg) for g in got] == [(t, lt, d) for t, _, lt, d, _ in expected]
    assert len(scan_mcap(tmp_path / "bag" / "bag_0.mcap").chunks) > 10
    decoded = list(read_messages(tmp_path / "bag", topics=["/sim/corridor", "/clock"]))
    ref = [m for m in expected if m[0] in ("/sim/corridor", "/clock")]
    assert [(d.topic, d.msgtype, d.log_time_ns, tools.leaves(d.msg)) for d in decoded] == \
        [(t, ty, lt, tools.leaves(m)) for t, ty, lt, _, m in ref]


def test_bag_info_numbers(bag, tools):
    """Against the written mix: counts per topic and in total, 1 Hz rates, duration, start and
    end, zstd chunk compression and chunk count (equal to the summary's), run info and
    attachments; summary Statistics and metadata.yaml agree with the scan; the text lists them."""
    info = bag_info(bag.path)
    n = len(bag.messages)
    assert info["complete"] and info["has_summary"] and info["statistics_match"] is True
    assert info["message_count"] == n
    assert info["start_ns"] == 0 and info["end_ns"] == (tools.STEPS - 1) * 10**9
    assert info["duration_s"] == tools.STEPS - 1
    topics = {t["name"]: t for t in info["topics"]}
    assert {k: v["type"] for k, v in topics.items()} == MIX_TOPICS
    assert all(t["count"] == tools.STEPS and t["rate_hz"] == pytest.approx(1.0) for t in topics.values())
    assert topics["/clock"]["qos"][0]["reliability"] == "best_effort"
    c = info["compression"]
    assert c["formats"] == ["zstd"] and c["chunks"] == 6  # 10 s chunk span over 60 s
    assert c["uncompressed_bytes"] > 2 * c["compressed_bytes"]
    assert info["run_info"]["git_revision"] == "0123abc"
    assert {a["name"] for a in info["attachments"]} == {"scenario.yaml", "params.yaml"}
    assert info["metadata_yaml"]["matches_file"] and info["metadata_yaml"]["bag_state"] == "closed"
    text = format_bag_info(info)
    assert "Messages:     900" in text and "/guidance/drag" in text and "complete" in text
    assert "geometry_msgs/msg/Vector3Stamped" in text and "scenario.yaml" in text


def test_export_csv_flattens_fields_with_contract_aliases(bag, tmp_path, tools):
    """Against the messages written and the contract (``reentry_common.topics``): one CSV per
    topic; a time column in seconds; flattened fields (``header.stamp.sec``, ``vector.x``,
    ``pose.covariance[35]``, ``status[3].values[2].value``); the contract's signal name right
    after the field it names (``drag_reference_mps2`` after ``vector.x``); exact float text."""
    files = export_csv(bag.path, tmp_path / "csv")
    assert set(files) == set(MIX_TOPICS)
    assert files["/guidance/drag"].name == csv_name("/guidance/drag") == "guidance__drag.csv"
    with files["/guidance/drag"].open() as fh:
        rows = list(csv.reader(fh))
    head = rows[0]
    assert head[:2] == ["time_s", "log_time_ns"]
    assert head[head.index("vector.x") + 1] == "drag_reference_mps2"
    assert head[head.index("vector.y") + 1] == "drag_measured_mps2"
    assert "header.stamp.sec" in head and "header.frame_id" in head
    ref = [m for m in bag.messages if m[0] == "/guidance/drag"]
    assert len(rows) - 1 == len(ref)
    r5 = dict(zip(head, rows[6]))
    m5 = ref[5][4]
    assert float(r5["time_s"]) == 5.0 and r5["header.stamp.sec"] == "5"
    assert r5["vector.x"] == repr(m5.vector.x) == r5["drag_reference_mps2"]
    with files["/sim/odometry"].open() as fh:
        odom = list(csv.DictReader(fh))
    assert odom[3]["pose.covariance[0]"] == repr(float(bag.messages[3 * 15 + 1][4].pose.covariance[0]))
    assert "pose.covariance[35]" in odom[0] and odom[0]["child_frame_id"] == "base_link"
    assert odom[2]["position_ecef_m.x"] == odom[2]["pose.pose.position.x"]
    with files["/sim/corridor"].open() as fh:
        diag = list(csv.DictReader(fh))
    assert diag[7]["status[3].name"] == "corridor/ceiling"
    assert diag[7]["status[2].level"] == "1"  # step 7: load factor WARN
    assert diag[7]["status[3].values[2].value"] == bag.messages[7 * 15 + 8][4].status[3].values[2].value


def test_run_info_and_attachments_read_back_with_our_scanner(bag):
    """Against what the writer was given: the ``reentry_sil`` metadata record holds every
    run-info key as a string (non-strings as JSON); attachments are byte-exact with YAML media
    type; the final ``rosbag2`` record's serialized metadata counts every message."""
    scan = scan_mcap(bag.mcap)
    records = dict(scan.metadata[:1])
    assert set(records["reentry_sil"]) == set(bag.run_info)
    assert records["reentry_sil"]["command"] == bag.run_info["command"]
    assert yaml.safe_load(records["reentry_sil"]["parameters"]) == bag.run_info["parameters"]
    atts = {a["name"]: a for a in scan.attachments}
    assert atts["scenario.yaml"]["data"].decode() == bag.attachments["scenario.yaml"]
    assert atts["params.yaml"]["media_type"] == "application/yaml"
    last = [m for name, m in scan.metadata if name == "rosbag2"][-1]
    assert yaml.safe_load(last["serialized_metadata"])["message_count"] == len(bag.messages)


def test_same_messages_give_byte_identical_files(tmp_path, mix, tools):
    """Determinism against a second write: the same input written twice (other folder, later
    time) gives byte-identical ``.mcap`` and ``metadata.yaml`` (no wall clock, host or path
    inside); one changed value changes the file (the comparison can fail)."""
    a = tools.write_bag(tmp_path / "a" / "bag", mix)
    b = tools.write_bag(tmp_path / "b" / "bag", mix)
    assert (a / "bag_0.mcap").read_bytes() == (b / "bag_0.mcap").read_bytes()
    assert (a / "metadata.yaml").read_bytes() == (b / "metadata.yaml").read_bytes()
    changed = list(mix)
    t, ty, lt, data, m = changed[100]
    changed[100] = (t, ty, lt, data[:-1] + bytes([data[-1] ^ 1]), m)
    c = tools.write_bag(tmp_path / "c" / "bag", changed)
    assert (c / "bag_0.mcap").read_bytes() != (a / "bag_0.mcap").read_bytes()


def test_writer_rejects_misuse(tmp_path):
    """Against the API contract: a non-empty directory, an unknown topic, a duplicate topic and
    an unknown compression are errors, not silent bad bags."""
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "x").write_text("x")
    with pytest.raises(FileExistsError):
        BagWriter(tmp_path / "full", run_info={})
    with pytest.raises(ValueError):
        BagWriter(tmp_path / "badcomp", run_info={}, compression="brotli")
    with BagWriter(tmp_path / "bag", run_info={}) as w:
        w.add_topic("/clock", "rosgraph_msgs/msg/Clock")
        with pytest.raises(ValueError):
            w.add_topic("/clock", "rosgraph_msgs/msg/Clock")
        with pytest.raises(KeyError):
            w.write("/nope", 0, b"\x00\x01\x00\x00")
        with pytest.raises(KeyError):
            w.add_topic("/x", "no_pkg/msg/Nothing")


def test_bag_without_messages_lists_its_topics(tmp_path):
    """A bag closed before any message (mcap's Writer keeps Schema and Channel records in the
    open chunk, so they are only in the summary): ``bag_info`` and the ``mcap`` reader still
    list every topic with its type and a zero count; ``read_messages`` yields nothing."""
    from mcap.reader import make_reader

    with BagWriter(tmp_path / "bag", run_info={"scenario": "empty"}) as w:
        for topic, msgtype in MIX_TOPICS.items():
            w.add_topic(topic, msgtype)
    info = bag_info(tmp_path / "bag")
    assert info["complete"] and info["message_count"] == 0
    assert {t["name"]: (t["type"], t["count"]) for t in info["topics"]} == \
        {t: (ty, 0) for t, ty in MIX_TOPICS.items()}
    assert list(read_messages(tmp_path / "bag")) == []
    with (tmp_path / "bag" / "bag_0.mcap").open("rb") as f:
        summary = make_reader(f, validate_crcs=True).get_summary()
    assert {c.topic for c in summary.channels.values()} == set(MIX_TOPICS)
    assert summary.statistics.message_count == 0
