"""The lockstep chain's start gate and its recovery from a lost message.

A data-driven node (navigation, guidance, control) publishes one output per
input. If it took inputs before the nodes downstream subscribed, a step could
be published into the void and the lockstep would stall. So each node creates
its subscriptions only once every output topic has the subscriber nodes the
topic contract names *and* its own writer counts them
(``Publisher.get_subscription_count()``: in Fast DDS the graph shows a reader
before the writer has matched it, and a volatile sample written in between is
lost). The plant, which starts the chain, waits the same way for its own
outputs, except ``/clock``: rclpy subscribes a node to it only with
``use_sim_time`` (``time_source.py``), and the data chain needs none of it, so
the gate holds with and without sim time. Polling runs on the steady clock:
sim time does not move before the chain is up.

With a recorder (the ``recorder_node`` parameter, set on every node of a run),
each node also waits until its writers count that recorder on every topic it
publishes (:func:`input_gate_outputs`; for the same reason: a sample written
before the match is lost to the bag), and the plant until the recorder's
subscriptions to every contract topic are in the graph
(:func:`start_gate_outputs`). Since each node opens its inputs only then, the
whole chain has matched the recorder before the plant's first step.

A message lost later (any middleware) is recovered by :class:`StepOutputs`:
the plant sends step k's state again after a short interval, and a node that
receives a step it has already processed (the stamp synchroniser's
``on_repeat``) sends its outputs of that step again instead of computing them
twice.
"""
from __future__ import annotations

from typing import Callable

from .ros import clock as ros_clock
from .topics import TOPICS

__all__ = ["CLOCK", "StepOutputs", "contract_outputs", "input_gate_outputs", "missing_subscribers",
           "start_gate_outputs", "when_outputs_heard"]

CLOCK = "/clock"


def contract_outputs(node_name: str) -> dict[str, tuple[str, ...]]:
    """{topic: subscriber nodes} of the contract topics this node publishes to someone."""
    return {t.name: t.subscribers for t in TOPICS if t.publisher == node_name and t.subscribers}


def start_gate_outputs(node_name: str, recorder_node: str = "") -> dict[str, tuple[str, ...]]:
    """What the chain's first node waits for: its contract outputs but ``/clock``, and a recorder on every topic."""
    outputs = {name: subs for name, subs in contract_outputs(node_name).items() if name != CLOCK}
    if recorder_node:
        for t in TOPICS:
            outputs[t.name] = tuple(outputs.get(t.name, ())) + (recorder_node,)
    return outputs


def input_gate_outputs(node_name: str, recorder_node: str = "") -> dict[str, tuple[str, ...]]:
    """What a data-driven node waits for before it opens its inputs: its contract outputs, and with
    ``recorder_node`` that recorder on every topic the node publishes (contract subscribers or not)."""
    outputs = contract_outputs(node_name)
    if recorder_node:
        for t in TOPICS:
            if t.publisher == node_name:
                outputs[t.name] = tuple(outputs.get(t.name, ())) + (recorder_node,)
    return outputs


def missing_subscribers(node, outputs: dict[str, tuple[str, ...]]) -> list[str]:
    """'topic <- node' for every subscriber of ``outputs`` not in the graph, and 'topic: writer matched k of n'
    where the node's own writer counts fewer subscriptions than ``outputs`` names."""
    missing = []
    writers: dict[str, list] = {}
    for pub in node.publishers:
        writers.setdefault(pub.topic_name, []).append(pub)
    for topic_name, subscribers in outputs.items():
        present = {info.node_name for info in node.get_subscriptions_info_by_topic(topic_name)}
        absent = [f"{topic_name} <- {s}" for s in subscribers if s not in present]
        missing += absent
        for pub in [] if absent else writers.get(topic_name, []):
            matched = pub.get_subscription_count()
            if matched < len(subscribers):
                missing.append(f"{topic_name}: writer matched {matched} of {len(subscribers)}")
    return missing


def when_outputs_heard(node, outputs: dict[str, tuple[str, ...]], then: Callable[[], None],
                       period_s: float = 0.02):
    """Call ``then()`` once, as soon as every output has its subscriber nodes; returns the polling timer."""
    steady = ros_clock.Clock(clock_type=ros_clock.ClockType.STEADY_TIME)
    state = {"timer": None}

    def check():
        if state["timer"] is None or missing_subscribers(node, outputs):
            return
        node.destroy_timer(state["timer"])
        state["timer"] = None
        then()

    state["timer"] = node.create_timer(period_s, check, clock=steady)
    return state["timer"]


class _RememberingPublisher:
    """A publisher that keeps the last message it published (for :meth:`StepOutputs.republish`)."""

    def __init__(self, publisher, last: dict):
        self._publisher, self._last = publisher, last

    def publish(self, msg) -> None:
        self._last[self._publisher] = msg
        self._publisher.publish(msg)

    def __getattr__(self, name: str):
        return getattr(self._publisher, name)


class StepOutputs:
    """Creates a node's publishers and sends its last messages on the contract's chain topics again."""

    def __init__(self, node, resend_topics: tuple[str, ...] | None = None):
        self._node = node
        chain = start_gate_outputs(node.get_name())
        self._resend = tuple(chain) if resend_topics is None else resend_topics
        self._last: dict = {}
        self.resent = 0  # messages sent again

    def create_publisher(self, msg_type, topic_name: str, qos_or_depth):
        return _RememberingPublisher(self._node.create_publisher(msg_type, topic_name, qos_or_depth), self._last)

    def republish(self, _stamp_ns: int | None = None) -> int:
        """Publish the last message of every chain topic again (in creation order); returns how many."""
        sent = 0
        for pub, msg in list(self._last.items()):
            if pub.topic_name in self._resend:
                pub.publish(msg)
                sent += 1
        self.resent += sent
        return sent
