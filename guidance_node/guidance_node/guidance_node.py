"""guidance_node: the entry guidance (Shuttle-style or spline profile) as a ROS 2 node.

Fires on each navigation step (``/nav/odometry`` + ``/nav/imu`` of one stamp),
runs :class:`~guidance_node.entry_guidance.EntryGuidance` once, and publishes
the drag reference and bank sign for control, plus range and lateral
telemetry, all stamped with the input's stamp.
"""
from __future__ import annotations

import sys

from reentry_common.atmosphere import us76
from reentry_common.lockstep import StepOutputs, input_gate_outputs, when_outputs_heard
from reentry_common.messages import fill_vector3_stamped, read_imu, read_odometry, set_stamp
from reentry_common.node_main import run_node
from reentry_common.node_parameters import declare_node_parameters
from reentry_common.ros import Node, message_type
from reentry_common.run_facts import required_scenario_file
from reentry_common.scenario import load_scenario
from reentry_common.stamp_sync import StampSynchronizer
from reentry_common.topics import GUIDANCE, TOPICS, publisher_qos, topic

from .guidance_step import build_guidance, guidance_model_for, guidance_step, guidance_vehicle
from .parameters import GuidanceNodeParameters

__all__ = ["GuidanceNode", "main"]


class GuidanceNode(Node):
    NODE_NAME = GUIDANCE

    def __init__(self, **kwargs):
        super().__init__(GUIDANCE, **kwargs)
        self.params = declare_node_parameters(self, GuidanceNodeParameters)
        scenario = load_scenario(required_scenario_file(GUIDANCE, self.params.scenario_file))
        model = guidance_model_for(scenario, guidance_vehicle(self.params, scenario))
        self.guidance = build_guidance(self.params, scenario, model)
        self._atmosphere = us76()
        self._types = {x.name: message_type(x.type) for x in TOPICS if x.publisher == GUIDANCE}
        outputs = StepOutputs(self)
        self._pub = {name: outputs.create_publisher(cls, name, publisher_qos(topic(name)))
                     for name, cls in self._types.items()}
        self._sync = StampSynchronizer(["odom", "imu"], self._on_step, on_repeat=outputs.republish)
        when_outputs_heard(self, input_gate_outputs(GUIDANCE, self.params.recorder_node), self._open_inputs)

    def _open_inputs(self):
        for name, key, reader in (("/nav/odometry", "odom", read_odometry), ("/nav/imu", "imu", read_imu)):
            t = topic(name)
            self.create_subscription(message_type(t.type), name,
                                     lambda msg, k=key, r=reader: self._sync.add(k, r(msg)[0], msg), t.depth)

    def _on_step(self, t_ns, odom, imu):
        _, position, orientation, velocity = read_odometry(odom)
        _, _, force = read_imu(imu)
        nav, out = guidance_step(self.guidance, t_ns / 1e9, position, orientation, velocity, force, self._atmosphere)
        v3, pub = self._types["/guidance/drag"], self._pub
        pub["/guidance/drag"].publish(fill_vector3_stamped(
            v3(), t_ns, out.drag_reference_mps2, nav.drag_mps2, nav.dynamic_pressure_pa))
        pub["/guidance/bank"].publish(fill_vector3_stamped(
            v3(), t_ns, out.bank_sign, self.guidance.pre_entry_bank_rad, out.hold_bank_rad))
        pub["/guidance/range"].publish(fill_vector3_stamped(
            v3(), t_ns, out.range_to_go_m, out.predicted_range_m, out.range_error_m))
        pub["/guidance/lateral"].publish(fill_vector3_stamped(
            v3(), t_ns, out.heading_error_rad, out.heading_deadband_rad, self.guidance.lateral.reversals))
        pub["/guidance/status"].publish(self._status(t_ns, out))

    def _status(self, t_ns, out):
        msg = self._types["/guidance/status"]()
        set_stamp(msg, t_ns)
        status_type = message_type("diagnostic_msgs/msg/DiagnosticStatus")
        kv = message_type("diagnostic_msgs/msg/KeyValue")
        st = status_type()
        st.level = status_type.OK
        st.name = "guidance"
        st.message = out.phase.value
        st.hardware_id = GUIDANCE
        st.values = [kv(key=k, value=repr(float(v))) for k, v in out.profile_status]
        msg.status = [st]
        return msg


def main(args=None) -> int:
    return run_node(GuidanceNode, args)


if __name__ == "__main__":
    sys.exit(main())
