"""The start gate's lists (reentry_common.lockstep): with a recorder, every node waits for it on the topics it
publishes, and a writer that has not matched the recorder yet holds the gate closed (a volatile sample written
before the match is lost to the bag). Pure functions and a stand-in node: no runtime."""
from types import SimpleNamespace

import pytest

from reentry_common.lockstep import (
    CLOCK,
    contract_outputs,
    input_gate_outputs,
    missing_subscribers,
    start_gate_outputs,
)
from reentry_common.topics import CONTROL, GUIDANCE, NAVIGATION, PLANT, TOPICS

RECORDER = "reentry_recorder"
DATA_NODES = (NAVIGATION, GUIDANCE, CONTROL)


@pytest.mark.parametrize("node", DATA_NODES)
def test_without_a_recorder_a_node_waits_for_its_contract_subscribers_only(node):
    assert input_gate_outputs(node) == input_gate_outputs(node, "") == contract_outputs(node)


@pytest.mark.parametrize("node", DATA_NODES)
def test_a_node_waits_for_the_recorder_on_every_topic_it_publishes_and_no_other(node):
    gate = input_gate_outputs(node, RECORDER)
    published = {t.name for t in TOPICS if t.publisher == node}
    assert set(gate) == published  # telemetry without contract subscribers too (/guidance/status)
    for name, subscribers in gate.items():
        assert subscribers == (*contract_outputs(node).get(name, ()), RECORDER), name


def test_the_guidance_telemetry_nobody_subscribes_to_is_gated_on_the_recorder():
    assert "/guidance/status" not in contract_outputs(GUIDANCE)
    assert input_gate_outputs(GUIDANCE, RECORDER)["/guidance/status"] == (RECORDER,)


def test_the_plant_still_waits_for_the_recorder_on_every_topic_but_clock_for_its_contract_subscribers():
    gate = start_gate_outputs(PLANT, RECORDER)
    assert set(gate) == {t.name for t in TOPICS}
    assert gate[CLOCK] == (RECORDER,)
    assert gate["/sim/odometry"] == (NAVIGATION, RECORDER)
    assert gate["/control/bank_command"] == (RECORDER,)  # another node's topic: the recorder in the graph
    assert start_gate_outputs(PLANT) == {n: s for n, s in contract_outputs(PLANT).items() if n != CLOCK}


class _Writer:
    def __init__(self, topic_name, matched):
        self.topic_name, self.matched = topic_name, matched

    def get_subscription_count(self):
        return self.matched


def _node(subscribers: dict[str, tuple[str, ...]], matched: dict[str, int]):
    """A stand-in node: the graph shows ``subscribers`` on each topic; its writer on a topic counts ``matched``."""
    return SimpleNamespace(
        publishers=[_Writer(t, n) for t, n in matched.items()],
        get_subscriptions_info_by_topic=lambda t: [SimpleNamespace(node_name=s) for s in subscribers.get(t, ())],
    )


def test_a_writer_not_yet_matched_to_the_recorder_holds_the_gate():
    """The graph shows control's contract subscriber and the recorder, but its writer counts only the plant."""
    gate = input_gate_outputs(CONTROL, RECORDER)
    graph = {"/control/bank_command": (PLANT, RECORDER)}
    assert missing_subscribers(_node(graph, {"/control/bank_command": 1}), gate) == [
        "/control/bank_command: writer matched 1 of 2"
    ]
    assert missing_subscribers(_node(graph, {"/control/bank_command": 2}), gate) == []
    # without the recorder in the gate, the same writer would have let the node open its inputs
    assert missing_subscribers(_node(graph, {"/control/bank_command": 1}), input_gate_outputs(CONTROL)) == []


def test_a_recorder_absent_from_the_graph_is_named():
    gate = input_gate_outputs(GUIDANCE, RECORDER)
    graph = {name: subs[:-1] for name, subs in gate.items()}  # the contract subscribers only
    missing = missing_subscribers(_node(graph, {name: len(graph[name]) for name in gate}), gate)
    assert missing == [f"{name} <- {RECORDER}" for name in gate]
