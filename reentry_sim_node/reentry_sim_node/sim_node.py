"""reentry_sim_node: the truth plant as a ROS 2 node, in lockstep with the flight software.

Publishes ``/clock`` and the truth topics of step k, waits for the bank
command stamped k, integrates to k + 1 and publishes again, until the
triggered Mach (or another stop condition). The plant is the clock source, so
its own timers run on the steady clock; every other node runs on the sim time
it publishes (``use_sim_time``).
"""

from __future__ import annotations

import math
import sys
import time

from reentry_common.lockstep import StepOutputs, missing_subscribers, start_gate_outputs
from reentry_common.messages import (
    fill_imu,
    fill_odometry,
    fill_vector3_stamped,
    read_vector3_stamped,
    set_stamp,
    set_time,
)
from reentry_common.node_main import run_node
from reentry_common.node_parameters import declare_node_parameters
from reentry_common.ros import Node, message_type
from reentry_common.ros import clock as ros_clock
from reentry_common.topics import PLANT, TOPICS, publisher_qos, topic

from .corridor_monitor import corridor_statuses
from .entry_plant import StopReason
from .parameters import SimNodeParameters
from .plant_builder import build_plant

__all__ = ["ReentrySimNode", "main"]


_WAITING, _RUNNING, _DONE = "waiting", "running", "done"


class ReentrySimNode(Node):
    NODE_NAME = PLANT

    def __init__(self, **kwargs):
        super().__init__(PLANT, **kwargs)
        self.params = declare_node_parameters(self, SimNodeParameters, on_change=self._on_parameters)
        self.plant = build_plant(self.params)
        self.vehicle = self.plant.dynamics.vehicle

        self._step_outputs = StepOutputs(self)  # sends step k's state again when its command is late
        self._pub = {
            t.name: self._step_outputs.create_publisher(message_type(t.type), t.name, publisher_qos(t))
            for t in TOPICS
            if t.publisher == PLANT
        }
        self._types = {t.name: message_type(t.type) for t in TOPICS if t.publisher == PLANT}
        cmd = topic("/control/bank_command")
        self.create_subscription(message_type(cmd.type), cmd.name, self._on_bank_command, cmd.depth)
        self._outputs = start_gate_outputs(PLANT, self.params.recorder_node)  # a recorder hears every topic from step 0
        # The plant is the clock source: its own polling runs on the steady clock, whatever use_sim_time says.
        self._ticker = self.create_timer(
            0.005, self._tick, clock=ros_clock.Clock(clock_type=ros_clock.ClockType.STEADY_TIME)
        )

        self._state = _WAITING
        self._created = time.monotonic()
        self._published_at = 0.0
        self._sent_at = 0.0  # last (re)publication of the step's state
        self._due_at: float | None = None  # wall time of the next publication (real-time factor)
        self._wall_start = 0.0
        self._step_ns = 0
        self._last_bank = 0.0
        self.exit_code = 0
        self.failure: str | None = None
        self.steps_published = 0
        self.command_latencies_s: list[float] = []  # publish of step k -> its bank command (the 4-hop chain)

    def _on_parameters(self, params: SimNodeParameters):
        """A set while flying (real_time_factor, progress_interval_s, corridor_warn_margin): the pacing
        restarts from the current step, so a new real-time factor applies from now on."""
        if params.real_time_factor != self.params.real_time_factor and self._state == _RUNNING:
            rtf = params.real_time_factor
            self._wall_start = time.monotonic() - (self.plant.time_s / rtf if rtf > 0.0 else 0.0)
        self.params = params

    # -- lockstep -----------------------------------------------------------------------------
    @property
    def done(self) -> bool:
        return self._state == _DONE

    def _tick(self):
        now = time.monotonic()
        if self._state == _WAITING:
            missing = missing_subscribers(self, self._outputs)
            if not missing:
                self._state = _RUNNING
                self._wall_start = now
                self.get_logger().info(f"the flight software is up after {now - self._created:.2f} s: flying")
                self._publish_step()
            elif now - self._created > self.params.start_timeout_s:
                self._fail(
                    f"the flight software did not subscribe within {self.params.start_timeout_s:g} s "
                    f"(missing {', '.join(missing)}): are the nodes running, on the same ROS_DOMAIN_ID?"
                )
        elif self._state == _RUNNING:
            if self._due_at is not None:
                if now >= self._due_at:
                    self._due_at = None
                    self._publish_step()
            elif now - self._published_at > self.params.command_timeout_s:
                self._on_missing_command()
            elif 0.0 < (every := self.params.republish_interval_s) <= now - self._sent_at and \
                    now - self._published_at + every <= self.params.command_timeout_s:  # time left for an answer
                self._sent_at = now
                self._step_outputs.republish()

    def _on_missing_command(self):
        t = self._step_ns / 1e9
        if self.params.on_missing_command == "hold" and not self.plant.stopped:
            self.get_logger().warning(
                f"no bank command for t = {t:g} s within {self.params.command_timeout_s:g} s: "
                f"holding the last command ({math.degrees(self._last_bank):.2f} deg)"
            )
            self._advance(self._last_bank)
        elif self.params.on_missing_command == "hold":
            # The last step: its command would not be flown anyway; hold ends the flight as it stands.
            self.get_logger().warning(f"no bank command for the last step (t = {t:g} s): ending the flight")
            self._finish()
        else:
            self._fail(
                f"no bank command for t = {t:g} s within {self.params.command_timeout_s:g} s: "
                "control_node did not answer (is it running, same ROS_DOMAIN_ID?)"
            )

    def _on_bank_command(self, msg):
        if self._state != _RUNNING or self._due_at is not None:
            return
        stamp, bank, _, _ = read_vector3_stamped(msg)
        if stamp != self._step_ns:
            return  # not the command of the step being flown
        self.command_latencies_s.append(time.monotonic() - self._published_at)
        if self.plant.stopped:
            self._finish()
            return
        self._advance(bank)

    def _advance(self, bank_rad: float):
        self._last_bank = bank_rad
        self.plant.step(bank_rad)
        if self.params.real_time_factor > 0.0:
            due = self._wall_start + self.plant.time_s / self.params.real_time_factor
            if due > time.monotonic():
                self._due_at = due
                return
        self._publish_step()

    def _finish(self):
        reason = self.plant.stop_reason
        level = self.get_logger().info if reason == StopReason.MACH_TRIGGER else self.get_logger().warning
        lat = sorted(self.command_latencies_s)
        p50, p90 = (lat[len(lat) // 2], lat[(9 * len(lat)) // 10]) if lat else (math.nan, math.nan)
        level(
            f"flight ended at t = {self.plant.time_s:.3f} s: {StopReason.DESCRIPTIONS.get(reason, reason)} "
            f"({self.steps_published} steps in {time.monotonic() - self._wall_start:.2f} s of wall time; "
            f"step -> command latency p50 {p50 * 1e3:.2f} ms, p90 {p90 * 1e3:.2f} ms)"
        )
        self._state = _DONE

    def _fail(self, message: str):
        self.get_logger().error(message)
        self.failure = message
        self.exit_code = 1
        self._state = _DONE

    # -- outputs ------------------------------------------------------------------------------
    def _publish_step(self):
        t_ns = self._step_ns = self.plant.stamp_ns
        out = self.plant.truth()
        fp = out.flight
        types, pub = self._types, self._pub
        every = self.params.progress_interval_s
        if (
            every > 0.0
            and self.plant.stop_reason == StopReason.RUNNING
            and self.plant.step_index % max(1, round(every / self.params.gnc_step_s)) == 0
        ):
            self.get_logger().info(
                f"t = {fp.time_s:6.0f} s: altitude {fp.altitude_m / 1e3:6.1f} km, "
                f"speed {fp.speed_mps:6.0f} m/s, Mach {fp.mach:5.2f}"
            )

        # The navigation's inputs first, so the chain starts while the rest goes out.
        pub["/sim/odometry"].publish(
            fill_odometry(
                types["/sim/odometry"](), t_ns, out.position_ecef_m, out.orientation_xyzw, out.velocity_body_mps
            )
        )
        pub["/sim/imu"].publish(fill_imu(types["/sim/imu"](), t_ns, out.orientation_xyzw, out.specific_force_body_mps2))
        clock = types["/clock"]()
        set_time(clock.clock, t_ns)
        pub["/clock"].publish(clock)
        fix = types["/sim/navsat"]()
        set_stamp(fix, t_ns, "earth")
        fix.latitude, fix.longitude, fix.altitude = (
            math.degrees(fp.latitude_rad),
            math.degrees(fp.longitude_rad),
            fp.altitude_m,
        )
        fix.status.status = type(fix.status).STATUS_FIX
        fix.position_covariance_type = type(fix).COVARIANCE_TYPE_UNKNOWN
        pub["/sim/navsat"].publish(fix)
        v3 = types["/sim/flight_path"]
        pub["/sim/flight_path"].publish(
            fill_vector3_stamped(v3(), t_ns, fp.speed_mps, fp.flight_path_angle_rad, fp.heading_rad)
        )
        pub["/sim/aero"].publish(fill_vector3_stamped(v3(), t_ns, fp.mach, fp.alpha_rad, fp.bank_rad))
        pub["/sim/loads"].publish(
            fill_vector3_stamped(v3(), t_ns, fp.drag_mps2, fp.dynamic_pressure_pa, fp.load_factor_g)
        )
        pub["/sim/heating"].publish(
            fill_vector3_stamped(v3(), t_ns, fp.heat_flux_wpm2, fp.heat_load_jpm2, fp.lift_mps2)
        )
        pub["/sim/corridor"].publish(self._corridor_message(t_ns, fp))
        self._published_at = self._sent_at = time.monotonic()
        self.steps_published += 1

    def _corridor_message(self, t_ns, fp):
        array_type = self._types["/sim/corridor"]
        msg = array_type()
        set_stamp(msg, t_ns)
        status_type = message_type("diagnostic_msgs/msg/DiagnosticStatus")
        kv_type = message_type("diagnostic_msgs/msg/KeyValue")
        levels = (status_type.OK, status_type.WARN, status_type.ERROR)
        statuses = []
        for s in corridor_statuses(
            fp, self.vehicle.limits, self.params.corridor_warn_margin, self.plant.dynamics.earth
        ):
            st = status_type()
            st.level = levels[s.level]
            st.name = f"corridor/{s.name}"
            st.message = s.message
            st.hardware_id = PLANT
            st.values = [
                kv_type(key=k, value=v)
                for k, v in (
                    ("value", f"{s.value:.6g}"),
                    ("limit", f"{s.limit:.6g}"),
                    ("margin", f"{s.margin:.4f}"),
                    ("unit", s.unit),
                )
            ]
            statuses.append(st)
        flight = status_type()
        reason = self.plant.stop_reason
        flight.level = status_type.OK if reason in (StopReason.RUNNING, StopReason.MACH_TRIGGER) else status_type.WARN
        flight.name = "flight"
        flight.message = reason  # running, or the stop reason of the last step
        flight.hardware_id = PLANT
        flight.values = [kv_type(key="time_s", value=repr(float(self.plant.time_s)))]
        statuses.append(flight)
        msg.status = statuses
        return msg


def main(args=None) -> int:
    return run_node(ReentrySimNode, args)


if __name__ == "__main__":
    sys.exit(main())
