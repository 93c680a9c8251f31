"""The lockstep start gate and recovery on the runtime (issue 15 items 1 and 4): the chain flies with and
without use_sim_time; the gate waits until each writer counts its subscribers, not only until the graph
shows them, and with recorder_node set until the writers count the recorder too; a message lost anywhere in
the chain is sent again and the flight ends in the same state as an undisturbed one. In-process runs on the
rclpy_compat bus, each on its own context and domain id."""
from __future__ import annotations

import math
import time

import pytest
import yaml

from reentry_common.topics import CONTROL, GUIDANCE, NAVIGATION, PLANT
from reentry_sil.runs.run_parameters import run_parameters, write_parameters_file

FLIGHT_S = 6.0


def _params(repo, tmp_path, use_sim_time=True, **plant):
    plant = {"max_time_s": FLIGHT_S, "start_timeout_s": 3.0, "command_timeout_s": 3.0, **plant}
    path = write_parameters_file(run_parameters(repo / "scenarios" / "ixv_nominal.yaml", None, {PLANT: plant}),
                                 tmp_path / "parameters.yaml")
    doc = yaml.safe_load(path.read_text())
    for node in (NAVIGATION, GUIDANCE, CONTROL):
        doc[node]["ros__parameters"]["use_sim_time"] = use_sim_time
    path.write_text(yaml.safe_dump(doc))
    return path


def _fly(params, timeout_s=15.0, watch=None):
    """Fly the four nodes on one executor; returns the plant (destroyed) after it is done or the timeout."""
    from control_node.control_node import ControlNode
    from guidance_node.guidance_node import GuidanceNode
    from navigation_node.navigation_node import NavigationNode
    from reentry_common.ros import executors, rclpy
    from reentry_sim_node.sim_node import ReentrySimNode

    rclpy.init(args=["t", "--ros-args", "--params-file", str(params)])
    nodes = []
    try:
        nodes = [ReentrySimNode(), NavigationNode(), GuidanceNode(), ControlNode()]
        executor = executors.SingleThreadedExecutor()
        for node in nodes:
            executor.add_node(node)
        deadline = time.monotonic() + timeout_s
        while not nodes[0].done and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.02)
            if watch:
                watch(nodes)
        return nodes[0]
    finally:
        for node in reversed(nodes):
            node.destroy_node()
        rclpy.try_shutdown()


def _final(plant):
    return plant.plant.time_s, tuple(plant.plant.truth().position_ecef_m), plant.steps_published


@pytest.mark.parametrize("use_sim_time", [True, False])
def test_the_chain_flies_with_and_without_sim_time(repo, tmp_path, use_sim_time):
    """use_sim_time:=false (the launch file offers it): nobody subscribes to /clock, the plant must fly anyway."""
    plant = _fly(_params(repo, tmp_path, use_sim_time))
    assert plant.done and plant.exit_code == 0, plant.failure
    assert plant.steps_published == int(FLIGHT_S) + 1


@pytest.fixture
def undisturbed(repo, tmp_path_factory):
    plant = _fly(_params(repo, tmp_path_factory.mktemp("undisturbed")))
    assert plant.exit_code == 0, plant.failure
    return _final(plant)


@pytest.mark.parametrize("lost", [{"/sim/imu": 1}, {"/nav/odometry": 2}, {"/guidance/bank": 3},
                                  {"/control/bank_command": 4, "/sim/odometry": 6}])
def test_a_lost_message_is_sent_again_and_the_flight_is_unchanged(repo, tmp_path, monkeypatch, undisturbed, lost):
    """A transport that drops the n-th message of a topic: the plant sends the step's state again after
    republish_interval_s, nodes that processed the step already send their outputs again, the flight goes on
    and ends in the undisturbed state (nothing is computed twice)."""
    from rclpy_compat import transport

    seen: dict[str, int] = {}
    deliver = transport._BusPublisher.publish

    def lossy(self, data, info):
        name = self.entity.topic
        seen[name] = seen.get(name, 0) + 1
        if lost.get(name) == seen[name]:
            return  # lost on the way: no subscriber gets it
        deliver(self, data, info)

    monkeypatch.setattr(transport._BusPublisher, "publish", lossy)
    t0 = time.monotonic()
    plant = _fly(_params(repo, tmp_path, republish_interval_s=0.2))
    assert plant.done and plant.exit_code == 0, plant.failure
    assert _final(plant) == undisturbed
    assert plant._step_outputs.resent >= 2  # /sim/odometry and /sim/imu of the stalled step
    assert time.monotonic() - t0 < 10.0


def test_the_gate_waits_for_the_writer_to_count_its_subscribers(repo, tmp_path, monkeypatch):
    """The graph shows every subscriber at once here; a writer that has not matched them yet
    (get_subscription_count() == 0, as Fast DDS before the match) holds the plant's first step back."""
    from rclpy_compat.publisher import Publisher

    # The writers match 0.5 s after the executor first spins (not after the test starts: building the nodes can
    # take longer than that on a loaded machine, which left no time before the match to look at).
    matched = {"at": math.inf}
    count = Publisher.get_subscription_count
    monkeypatch.setattr(Publisher, "get_subscription_count",
                        lambda self: count(self) if time.monotonic() >= matched["at"] else 0)
    early = []

    def watch(nodes):
        if matched["at"] == math.inf:
            matched["at"] = time.monotonic() + 0.5
        if time.monotonic() < matched["at"] - 0.05:
            early.append(nodes[0].steps_published)

    plant = _fly(_params(repo, tmp_path), watch=watch)
    assert plant.exit_code == 0, plant.failure
    assert early and set(early) == {0}


def _spin_until(executor, condition, seconds):
    deadline = time.monotonic() + seconds
    while not condition() and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.02)
    return condition()


@pytest.mark.parametrize("node_name", [NAVIGATION, GUIDANCE, CONTROL])
def test_a_node_opens_its_inputs_only_once_its_writers_matched_the_recorder(repo, tmp_path, node_name):
    """recorder_node set (a run sets it on every node): with its contract subscribers all up, a node still takes
    no input until the recorder subscribes to every topic it publishes (its writers then count it). Without that,
    its first samples could go out before its writers matched the recorder, lost to the bag."""
    from control_node.control_node import ControlNode
    from guidance_node.guidance_node import GuidanceNode
    from navigation_node.navigation_node import NavigationNode
    from reentry_common.lockstep import CLOCK, contract_outputs
    from reentry_common.ros import Node, executors, message_type, rclpy
    from reentry_common.topics import TOPICS, topic

    cls = {NAVIGATION: NavigationNode, GUIDANCE: GuidanceNode, CONTROL: ControlNode}[node_name]
    params = _params(repo, tmp_path, recorder_node="reentry_recorder")  # a run fact: every node gets it
    assert yaml.safe_load(params.read_text())[node_name]["ros__parameters"]["recorder_node"] == "reentry_recorder"
    inputs = {t.name for t in TOPICS if node_name in t.subscribers and t.name != CLOCK}

    def subscribe(name, topics):
        n = Node(name)
        for t in topics:
            n.create_subscription(message_type(topic(t).type), t, lambda msg: None, 10)
        return n

    rclpy.init(args=["t", "--ros-args", "--params-file", str(params)])
    nodes = []
    try:
        wanted = contract_outputs(node_name)
        for stand_in in sorted({s for subs in wanted.values() for s in subs}):  # the contract's subscribers
            nodes.append(subscribe(stand_in, [t for t, subs in wanted.items() if stand_in in subs]))
        node = cls()
        nodes.append(node)
        executor = executors.SingleThreadedExecutor()
        for n in nodes:
            executor.add_node(n)

        def opened():
            return {s.topic_name for s in node.subscriptions} & inputs

        assert not _spin_until(executor, opened, 0.5)  # the gate polls every 20 ms: it had 25 chances
        nodes.append(subscribe("reentry_recorder", [t.name for t in TOPICS if t.publisher == node_name]))
        executor.add_node(nodes[-1])
        assert _spin_until(executor, lambda: opened() == inputs, 10.0), opened()
    finally:
        for n in reversed(nodes):
            n.destroy_node()
        rclpy.try_shutdown()
