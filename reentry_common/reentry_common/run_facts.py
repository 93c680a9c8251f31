"""Parameters that several nodes declare because they are facts of the run, declared once here.

A run gives them one value for every node that declares them (``reentry_sil.runs.run_parameters``):
the scenario (plant and guidance), the GNC step (plant and control) and the recorder the start gate
waits for (all four nodes, ``reentry_common.lockstep``). The vehicle file is
declared by the plant (the truth) and the guidance (its onboard model) separately: a dispersed
flight gives them different vehicles.
"""
from __future__ import annotations

from typing import Any

from .node_parameters import describe

__all__ = ["scenario_file_parameter", "vehicle_file_parameter", "gnc_step_parameter", "recorder_node_parameter",
           "required_scenario_file", "SHARED_BY_NODES"]

# The run's facts and the nodes that declare each (reentry_common.topics node names).
SHARED_BY_NODES = {"scenario_file": ("reentry_sim_node", "guidance_node"),
                   "gnc_step_s": ("reentry_sim_node", "control_node"),
                   "recorder_node": ("reentry_sim_node", "navigation_node", "guidance_node", "control_node")}


def scenario_file_parameter() -> Any:
    return describe("", "scenario YAML path: entry interface and target (required)")


def vehicle_file_parameter(what: str) -> Any:
    return describe("", f"vehicle YAML path of {what}; empty: the scenario's, else the shipped IXV-like vehicle")


def gnc_step_parameter() -> Any:
    return describe(1.0, "GNC step [s]: one plant step per bank command, the controller's time step",
                    minimum=0.0, exclusive_minimum=True)


def recorder_node_parameter() -> Any:
    # Every node gates on it for the topics it publishes (a volatile sample written before its writer
    # matched the recorder is lost), the plant also on the recorder's subscriptions to every topic.
    return describe("", "a recorder node that must subscribe to every contract topic, matched by this node's "
                    "writers, before the first step (empty: none)")


def required_scenario_file(node: str, path: str) -> str:
    """The scenario file a node must be given (``scenario_file`` has an empty default)."""
    if not path:
        from .config import ConfigError

        raise ConfigError(f"{node}: invalid parameter: scenario_file is required (a scenario YAML path)")
    return path
