"""The live Foxglove server (``reentry-sil run --foxglove``), checked as a Foxglove client would: a WebSocket
client (``foxglove.sdk.v1`` subprotocol) sees every contract topic advertised with its ros2msg schema,
subscribes, and decodes the binary messageData frames with Foxglove's own ros2msg/CDR decoder
(``mcap_ros2``). Free ports only; every wait is bounded; the CLI run is a child process ended by the test."""
from __future__ import annotations

import json
import struct
import subprocess
import time

import pytest
from mcap.records import Schema
from mcap_ros2.decoder import DecoderFactory
from websockets.sync.client import connect

from rclpy_compat.router import free_port
from reentry_common.topics import TOPICS
from reentry_sil.bag.samples import step_messages
from reentry_sil.bag.schema import typestore

SUBPROTOCOL = "foxglove.sdk.v1"
MESSAGE_DATA, TIME = 0x01, 0x02


class Client:
    """A minimal Foxglove WebSocket client: serverInfo, advertise, subscribe, messageData and time frames."""

    def __init__(self, port: int, timeout_s: float = 10.0):
        deadline = time.monotonic() + timeout_s
        while True:
            try:
                self.ws = connect(f"ws://127.0.0.1:{port}", subprotocols=[SUBPROTOCOL], open_timeout=2, legacy=True)
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.05)
        self.info = json.loads(self.ws.recv(timeout=5))
        self.channels = {c["topic"]: c for c in json.loads(self.ws.recv(timeout=5))["channels"]}
        self._subs: dict[int, dict] = {}
        self._decoders = DecoderFactory()

    def subscribe(self, *topics: str) -> None:
        subs = [{"id": i + 1, "channelId": self.channels[t]["id"]} for i, t in enumerate(topics)]
        self._subs.update({s["id"]: self.channels[t] for s, t in zip(subs, topics)})
        self.ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))

    def decode(self, channel: dict, payload: bytes):
        schema = Schema(id=channel["id"], name=channel["schemaName"], encoding=channel["schemaEncoding"],
                        data=channel["schema"].encode())
        return self._decoders.decoder_for(channel["encoding"], schema)(payload)

    def frames(self, count: int, timeout_s: float = 10.0, with_time: bool = True) -> list[tuple[str, int, object]]:
        """(topic or 'time', log time, decoded message or None) of the next binary frames."""
        out, deadline = [], time.monotonic() + timeout_s
        while len(out) < count and time.monotonic() < deadline:
            try:
                frame = self.ws.recv(timeout=max(0.01, deadline - time.monotonic()))
            except TimeoutError:
                break
            if isinstance(frame, str):
                continue
            if frame[0] == MESSAGE_DATA:
                sub, log_time = struct.unpack_from("<IQ", frame, 1)
                channel = self._subs[sub]
                out.append((channel["topic"], log_time, self.decode(channel, frame[13:])))
            elif frame[0] == TIME and with_time:
                out.append(("time", struct.unpack_from("<Q", frame, 1)[0], None))
        return out

    def close(self) -> None:
        self.ws.close()


@pytest.fixture
def live():
    from reentry_sil.live.foxglove_server import FoxgloveLive

    server = FoxgloveLive(port=0)
    yield server
    server.close()


def test_channels_are_advertised_subscribed_and_decoded_with_foxglove_decoder(live):
    """Every contract topic is a cdr channel with its ros2msg schema; what the run publishes comes back,
    decoded by mcap_ros2, with the message's stamp as log time; /clock drives the server time."""
    client = Client(live.port)
    try:
        assert "time" in client.info["capabilities"]
        assert {t: (c["encoding"], c["schemaEncoding"], c["schemaName"]) for t, c in client.channels.items()} == \
            {t.name: ("cdr", "ros2msg", t.type) for t in TOPICS}
        client.subscribe("/sim/odometry", "/clock", "/sim/corridor")
        time.sleep(0.2)  # the subscription reaches the server
        store = typestore()
        sent = {}
        for topic_name, msgtype, msg in step_messages(7):
            cdr = store.serialize_cdr(msg, msgtype)
            sent[topic_name] = msg
            live(topic_name, msgtype, cdr, None, time.time_ns())
        got = client.frames(4)
    finally:
        client.close()
    by_topic = {t: (lt, m) for t, lt, m in got}
    assert set(by_topic) == {"/sim/odometry", "/clock", "/sim/corridor", "time"}
    assert all(lt == 7_000_000_000 for lt, _ in by_topic.values())
    odom = by_topic["/sim/odometry"][1]
    assert odom.pose.pose.position.x == sent["/sim/odometry"].pose.pose.position.x
    assert odom.header.frame_id == sent["/sim/odometry"].header.frame_id
    assert [s.name for s in by_topic["/sim/corridor"][1].status] == [s.name for s in sent["/sim/corridor"].status]


def test_run_with_foxglove_serves_the_flight(repo, tmp_path, reentry_sil_exe, process_tag):
    tag = process_tag()
    """`reentry-sil run --foxglove --foxglove-port P` with the IXV flight paced at 300x (about 4 s): a client
    connecting while it flies sees the channels and decodes /sim/navsat fixes of increasing stamps; exit 0."""
    port = free_port()
    cmd = [reentry_sil_exe, "run", "--scenario", str(repo / "scenarios" / "ixv_nominal.yaml"),
           "--out", str(tmp_path / "out"), "--foxglove", "--foxglove-port", str(port),
           "--set", "reentry_sim_node.real_time_factor=300.0"]
    run = subprocess.Popen(cmd, env=tag.env(), cwd=tmp_path, stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE, text=True)
    try:
        client = Client(port, timeout_s=120.0)  # the server comes up after the plan: ~17 s idle, 30 s and more loaded
        try:
            client.subscribe("/sim/navsat")
            fixes = client.frames(3, timeout_s=20.0, with_time=False)
        finally:
            client.close()
        assert run.wait(60) == 0, run.stderr.read()
    finally:
        if run.poll() is None:
            run.kill()
            run.wait()
        run.stderr.close()
    assert len(fixes) == 3 and all(t == "/sim/navsat" for t, _, _ in fixes)
    stamps = [lt for _, lt, _ in fixes]
    assert stamps == sorted(stamps) and len(set(stamps)) == 3
    assert all(20_000.0 < m.altitude < 130_000.0 for _, _, m in fixes)
    assert not tag.survivors(timeout_s=10.0)
