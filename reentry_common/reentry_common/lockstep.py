"""Start-up of the lockstep chain: open a node's inputs once its outputs are heard.

A data-driven node (navigation, guidance, control) publishes one output per
input. If it took inputs before the nodes downstream subscribed, a step could
be published into the void and the lockstep would stall. So each node creates
its subscriptions only once every output topic has the subscriber nodes the
topic contract names; the plant, which starts the chain, waits the same way
for its own outputs. Polling runs on the steady clock: sim time does not move
before the chain is up.
"""
from __future__ import annotations

from typing import Callable

from .ros import clock as ros_clock
from .topics import TOPICS

__all__ = ["contract_outputs", "missing_subscribers", "when_outputs_heard"]


def contract_outputs(node_name: str) -> dict[str, tuple[str, ...]]:
    """{topic: subscriber nodes} of the contract topics this node publishes to someone."""
    return {t.name: t.subscribers for t in TOPICS if t.publisher == node_name and t.subscribers}


def missing_subscribers(node, outputs: dict[str, tuple[str, ...]]) -> list[str]:
    """'topic <- node' for every contract subscriber not yet matched."""
    missing = []
    for topic_name, subscribers in outputs.items():
        present = {info.node_name for info in node.get_subscriptions_info_by_topic(topic_name)}
        missing += [f"{topic_name} <- {s}" for s in subscribers if s not in present]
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
