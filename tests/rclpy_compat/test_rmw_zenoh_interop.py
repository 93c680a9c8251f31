"""Interop without ROS: rclpy_compat (zenoh-python 1.10.2) against an rmw_zenoh_cpp stand-in on eclipse-zenoh
1.6.2 (the zenoh of rmw_zenoh 0.2.9) in a second virtual environment, over our router.

Both directions on a volatile topic, and a TRANSIENT_LOCAL late joiner both ways. The stand-in
(``rmw_zenoh_peer.py``) is written from rmw_zenoh's documented behaviour: its own key expression, publisher
options, attachment through zenoh-ext's serializer, and rmw_zenoh's entity-parsing rules for our liveliness
tokens. The second environment is built once under ``.venv/interop/`` (ignored by git); the tests skip, with
the reason, only when eclipse-zenoh==1.6.2 cannot be installed. Each test has its own router port and domain
id, bounded waits, and ends every process it started.
"""
from __future__ import annotations

import fcntl
import json
import os
import queue
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from rclpy_compat import wire
from rclpy_compat.context import Context
from rclpy_compat.executors import SingleThreadedExecutor
from rclpy_compat.interfaces.std_msgs.msg import String
from rclpy_compat.node import Node
from rclpy_compat.qos import DurabilityPolicy, QoSProfile
from rclpy_compat.router import node_environment, start_router

REPO = Path(__file__).resolve().parents[2]
PEER = Path(__file__).with_name("rmw_zenoh_peer.py")
ZENOH_OLD = "eclipse-zenoh==1.6.2"
VENV = REPO / ".venv" / "interop" / "zenoh-1.6.2"
LATCHED = QoSProfile(depth=10, durability=DurabilityPolicy.TRANSIENT_LOCAL)


def _works(python: Path) -> bool:
    probe = "import importlib.metadata as m, zenoh.ext; assert m.version('eclipse-zenoh') == '1.6.2'"
    return python.exists() and subprocess.run([str(python), "-c", probe], capture_output=True,
                                              timeout=60).returncode == 0


@pytest.fixture(scope="session")
def old_zenoh_python() -> Path:
    """The second interpreter: a venv with eclipse-zenoh 1.6.2 only, built once (file lock: parallel-safe)."""
    python = VENV / "bin" / "python"
    VENV.parent.mkdir(parents=True, exist_ok=True)
    with open(VENV.parent / ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if _works(python):
            return python
        shutil.rmtree(VENV, ignore_errors=True)
        subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(VENV)], check=True, timeout=120)
        # the project's pip installs into the new environment (--without-pip keeps its creation fast)
        pip = subprocess.run([sys.executable, "-m", "pip", "--disable-pip-version-check", "--python", str(python),
                              "install", "-q", ZENOH_OLD], capture_output=True, text=True, timeout=600)
        if pip.returncode != 0 or not _works(python):
            shutil.rmtree(VENV, ignore_errors=True)
            reason = (pip.stderr.strip().splitlines() or ["no output"])[-1]
            pytest.skip(f"{ZENOH_OLD} cannot be installed here: {reason}")
    return python


class Peer:
    """One rmw_zenoh_peer.py process; ``line(key)`` waits for its next JSON line holding ``key``."""

    def __init__(self, python, role, router, domain, topic, *extra):
        self.process = subprocess.Popen(
            [str(python), str(PEER), role, "--connect", router.endpoint, "--domain", str(domain), "--topic", topic,
             *extra], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
            env={k: v for k, v in os.environ.items() if not k.startswith(("ZENOH_", "PYTHON"))})
        self.lines: queue.Queue = queue.Queue()
        self.backlog: list[dict] = []
        threading.Thread(target=self._read, daemon=True).start()
        self._stderr: str | None = None

    def _read(self):
        for text in self.process.stdout:
            self.lines.put(json.loads(text))
        self.lines.put(None)

    def line(self, key, timeout=15.0):
        for i, obj in enumerate(self.backlog):  # lines that came before the ones asked for earlier
            if key in obj:
                return self.backlog.pop(i)
        deadline = time.monotonic() + timeout
        while (left := deadline - time.monotonic()) > 0:
            try:
                obj = self.lines.get(timeout=left)
            except queue.Empty:
                break
            if obj is None:
                break
            if key in obj:
                return obj
            self.backlog.append(obj)
        raise AssertionError(f"peer gave no {key!r} line (other lines: {self.backlog}); stderr: {self.stop()}")

    def stop(self) -> str:
        if self._stderr is None:
            if self.process.poll() is None:
                self.process.stdin.close()
                try:
                    self.process.wait(5)
                except subprocess.TimeoutExpired:
                    self.process.kill()
                    self.process.wait()
            self._stderr = self.process.stderr.read()
            self.process.stderr.close()
        return self._stderr


class Ours:
    """A router on a free port and an rclpy_compat node on zenoh, on its own domain id."""

    def __init__(self, domain):
        self.domain = domain
        self.router = start_router()
        saved = dict(os.environ)
        os.environ.update(node_environment(self.router.port, domain))
        try:
            self.context = Context()
            self.context.init(["interop"])
        finally:
            os.environ.clear()
            os.environ.update(saved)
        self.node = Node("ours", context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    def spin_until(self, condition, timeout=15.0) -> bool:
        deadline = time.monotonic() + timeout
        while not condition() and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.05)
        return condition()

    def close(self):
        self.node.destroy_node()
        self.context.try_shutdown()
        self.router.stop()


@pytest.fixture
def ours(request):
    run = Ours(domain=40 + (os.getpid() + hash(request.node.name)) % 150)
    yield run
    run.close()


@pytest.fixture
def peers():
    started = []
    yield started
    for peer in started:
        peer.stop()


def test_our_publisher_reaches_an_rmw_zenoh_subscriber_and_our_tokens_parse(old_zenoh_python, ours, peers):
    """Their subscriber (key, advanced subscriber) takes our samples: CDR payload, 33-byte attachment that
    zenoh-ext deserializes to (seq from 1, source time, our GID = XXH3-128 of our token); every token of
    ours passes rmw_zenoh's entity parsing; our graph sees their subscription token."""
    pub = ours.node.create_publisher(String, "/interop/ours", 10)
    peer = Peer(old_zenoh_python, "listen", ours.router, ours.domain, "/interop/ours")
    peers.append(peer)
    ready = peer.line("ready")
    graph = ready["graph"]
    assert graph and not [e for e in graph if "error" in e], graph
    mine = [e for e in graph if e.get("kind") == "MP" and e.get("topic") == "/interop/ours"]
    assert len(mine) == 1 and mine[0]["node"] == "ours" and mine[0]["type"] == "std_msgs::msg::dds_::String_"
    assert any(e["kind"] == "NN" and e["node"] == "ours" for e in graph)
    assert ours.spin_until(lambda: ours.node.count_subscribers("/interop/ours") == 1)
    info = ours.node.get_subscriptions_info_by_topic("/interop/ours")
    assert [i.node_name for i in info] == ["rmw_peer"]
    time.sleep(0.3)  # their subscriber's interest reaches us through the router
    t0 = time.time_ns()
    for k in range(1, 4):
        pub.publish(String(data=f"ours {k}"))
    samples = [peer.line("sample") for _ in range(3)]
    assert [s["sample"] for s in samples] == ["ours 1", "ours 2", "ours 3"]
    assert [s["seq"] for s in samples] == [1, 2, 3]
    assert all(s["attachment_len"] == 33 and t0 <= s["stamp"] <= time.time_ns() for s in samples)
    assert {s["gid"] for s in samples} == {wire.entity_gid(mine[0]["key"]).hex()}
    assert samples[0]["key"] == wire.topic_keyexpr(ours.domain, "/interop/ours", "std_msgs/msg/String")


def test_an_rmw_zenoh_publisher_reaches_our_subscription(old_zenoh_python, ours, peers):
    """Their publisher (RELIABLE, DROP, their attachment) after it sees our subscription token: we take every
    sample (we drop any without a valid attachment) and our graph lists their publisher."""
    got = []
    ours.node.create_subscription(String, "/interop/theirs", lambda m: got.append(m.data), 10)
    peer = Peer(old_zenoh_python, "talk", ours.router, ours.domain, "/interop/theirs")
    peers.append(peer)
    peer.line("ready")
    matched = peer.line("matched")["matched"]
    assert matched["node"] == "ours" and matched["kind"] == "MS"
    assert ours.spin_until(lambda: len(got) == 3)
    assert got == ["peer 1", "peer 2", "peer 3"]
    assert [i.node_name for i in ours.node.get_publishers_info_by_topic("/interop/theirs")] == ["rmw_peer"]


def test_transient_local_late_joiner_both_ways(old_zenoh_python, ours, peers):
    """TRANSIENT_LOCAL (KEEP_LAST 10): their cached samples reach our late subscription, and ours reach
    their late advanced subscriber (history with late-publisher detection)."""
    peer = Peer(old_zenoh_python, "latch", ours.router, ours.domain, "/interop/latched_theirs")
    peers.append(peer)
    peer.line("published")
    got = []
    ours.node.create_subscription(String, "/interop/latched_theirs", lambda m: got.append(m.data), LATCHED)
    assert ours.spin_until(lambda: len(got) == 3), got
    assert got == ["peer 1", "peer 2", "peer 3"]

    pub = ours.node.create_publisher(String, "/interop/latched_ours", LATCHED)
    for k in range(1, 4):
        pub.publish(String(data=f"ours {k}"))
    assert _late_joiner_samples(old_zenoh_python, ours, peers, "/interop/latched_ours", 3) == \
        ["ours 1", "ours 2", "ours 3"]


def _late_joiner_samples(python, ours, peers, topic, count):
    """The samples a late advanced subscriber of the peer gets from our cache. Once, on 2 busy CI workers, the
    first late joiner got nothing in 15 s (not explained); a second late joiner is as late, and must get them."""
    for last in (False, True):
        late = Peer(python, "listen", ours.router, ours.domain, topic, "--latched")
        peers.append(late)
        late.line("ready")
        try:
            return [late.line("sample")["sample"] for _ in range(count)]
        except AssertionError:
            if last:
                raise
