"""control_node: the drag-tracking bank controller as a ROS 2 node.

Fires on each guidance step (``/guidance/drag`` + ``/guidance/bank`` of one
stamp) and publishes the rate-limited bank command to the plant, stamped with
the input's stamp: one :class:`~control_node.control_step.ControlStep` (hold the
bank guidance asks for in pre-entry, else the PID on drag).
"""
from __future__ import annotations

import sys

from reentry_common.lockstep import StepOutputs, input_gate_outputs, when_outputs_heard
from reentry_common.messages import fill_vector3_stamped, read_vector3_stamped
from reentry_common.node_main import run_node
from reentry_common.node_parameters import declare_node_parameters
from reentry_common.ros import Node, message_type
from reentry_common.stamp_sync import StampSynchronizer
from reentry_common.topics import CONTROL, publisher_qos, topic

from .control_step import ControlStep
from .parameters import ControlNodeParameters

__all__ = ["ControlNode", "main"]

class ControlNode(Node):
    NODE_NAME = CONTROL

    def __init__(self, **kwargs):
        super().__init__(CONTROL, **kwargs)
        self.params = declare_node_parameters(self, ControlNodeParameters)
        self.control = ControlStep(self.params, self.params.gnc_step_s)
        cmd = topic("/control/bank_command")
        self._cmd_type = message_type(cmd.type)
        outputs = StepOutputs(self)
        self._pub = outputs.create_publisher(self._cmd_type, cmd.name, publisher_qos(cmd))
        self._sync = StampSynchronizer(["drag", "bank"], self._on_step, on_repeat=outputs.republish)
        when_outputs_heard(self, input_gate_outputs(CONTROL, self.params.recorder_node), self._open_inputs)

    def _open_inputs(self):
        for name, key in (("/guidance/drag", "drag"), ("/guidance/bank", "bank")):
            t = topic(name)
            self.create_subscription(message_type(t.type), name,
                                     lambda msg, k=key: self._sync.add(k, read_vector3_stamped(msg)[0], msg), t.depth)

    def _on_step(self, t_ns, drag_msg, bank_msg):
        _, drag_ref, drag_meas, q = read_vector3_stamped(drag_msg)
        _, sign, pre_entry_bank, hold_bank = read_vector3_stamped(bank_msg)
        cmd = self.control.step(drag_ref, drag_meas, q, sign, pre_entry_bank, hold_bank)
        self._pub.publish(fill_vector3_stamped(self._cmd_type(), t_ns, cmd.bank_rad, cmd.bank_unlimited_rad,
                                               cmd.cos_bank))


def main(args=None) -> int:
    return run_node(ControlNode, args)


if __name__ == "__main__":
    sys.exit(main())
