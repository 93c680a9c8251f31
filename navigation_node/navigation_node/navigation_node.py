"""navigation_node: the navigation solution of the flight software.

A pass-through of the plant's truth (``/sim/odometry``, ``/sim/imu`` ->
``/nav/odometry``, ``/nav/imu``) with the optional errors of
:class:`~navigation_node.navigation_errors.NavigationErrors`, each step fired
by its input and stamped with the input's stamp.
"""
from __future__ import annotations

import sys

from reentry_common.lockstep import StepOutputs, input_gate_outputs, when_outputs_heard
from reentry_common.messages import fill_imu, fill_odometry, read_imu, read_odometry
from reentry_common.node_main import run_node
from reentry_common.node_parameters import declare_node_parameters
from reentry_common.ros import Node, message_type
from reentry_common.stamp_sync import StampSynchronizer
from reentry_common.topics import NAVIGATION, publisher_qos, topic

from .navigation_errors import NavigationErrors
from .parameters import NavigationParameters

__all__ = ["NavigationNode", "main"]


class NavigationNode(Node):
    NODE_NAME = NAVIGATION

    def __init__(self, **kwargs):
        super().__init__(NAVIGATION, **kwargs)
        self.params = declare_node_parameters(self, NavigationParameters)
        self.errors = NavigationErrors(self.params)
        self._odom_type = message_type(topic("/nav/odometry").type)
        self._imu_type = message_type(topic("/nav/imu").type)
        outputs = StepOutputs(self)
        odom, imu = topic("/nav/odometry"), topic("/nav/imu")
        self._odom_pub = outputs.create_publisher(self._odom_type, odom.name, publisher_qos(odom))
        self._imu_pub = outputs.create_publisher(self._imu_type, imu.name, publisher_qos(imu))
        self._sync = StampSynchronizer(["odom", "imu"], self._on_step, on_repeat=outputs.republish)
        when_outputs_heard(self, input_gate_outputs(NAVIGATION, self.params.recorder_node), self._open_inputs)

    def _open_inputs(self):
        for name, key, reader in (("/sim/odometry", "odom", read_odometry), ("/sim/imu", "imu", read_imu)):
            t = topic(name)
            self.create_subscription(message_type(t.type), name,
                                     lambda msg, k=key, r=reader: self._sync.add(k, r(msg)[0], msg), t.depth)

    def _on_step(self, t_ns, odom, imu):
        _, position, orientation, velocity = read_odometry(odom)
        _, _, force = read_imu(imu)
        position, orientation, velocity, force = self.errors.apply(position, orientation, velocity, force)
        self._odom_pub.publish(fill_odometry(self._odom_type(), t_ns, position, orientation, velocity))
        self._imu_pub.publish(fill_imu(self._imu_type(), t_ns, orientation, force))


def main(args=None) -> int:
    return run_node(NavigationNode, args)


if __name__ == "__main__":
    sys.exit(main())
