"""The topic contract: the one source of truth for topic names, types, fields and frames.

Only standard interfaces (common_interfaces and rosgraph_msgs), no custom ones.
Scalar signals travel in stamped standard messages; where no message names
them, a ``geometry_msgs/Vector3Stamped`` carries three related scalars and
this table names its components (``drag_reference_mps2 = /guidance/drag
vector.x``). Tools (CSV export, plots, the docs' table) read the names here.

Every message of step k is stamped with the sim time of step k (k seconds
for the default 1 s step). Frames: ``earth`` = ECEF (REP 105),
``base_link`` = the vehicle body with REP 103 axes (x forward, y left, z up).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

__all__ = ["Field", "Topic", "TOPICS", "topic", "publisher_qos", "NODES", "GuidancePhase"]

PLANT = "reentry_sim_node"
NAVIGATION = "navigation_node"
GUIDANCE = "guidance_node"
CONTROL = "control_node"
NODES = (PLANT, NAVIGATION, GUIDANCE, CONTROL)


class GuidancePhase(str, Enum):
    """The guidance phases; on the wire by name (``value``): the ``message`` of the ``guidance``
    status of ``/guidance/status``, so Foxglove and a CSV show the name. The Shuttle-style profile
    flies pre_entry, heat_rate, constant_drag, transition; the spline profile (thesis ch. 4)
    pre_entry, heat_flux_peak, connection, straight_line, transition (the same energy-linear law)."""

    PRE_ENTRY = "pre_entry"  # constant bank until the pre-entry dynamic pressure
    HEAT_RATE = "heat_rate"
    CONSTANT_DRAG = "constant_drag"
    TRANSITION = "transition"
    HEAT_FLUX_PEAK = "heat_flux_peak"  # spline: nodes 11-14 (H1-H3)
    CONNECTION = "connection"  # spline: nodes 10-11 (C1-C3)
    STRAIGHT_LINE = "straight_line"  # spline: nodes 4-10 (S1-S6)

    @property
    def index(self) -> int:
        """Position in the enumeration (0 = pre-entry); the index of the phase signal of the reports."""
        return list(GuidancePhase).index(self)


@dataclass(frozen=True)
class Field:
    name: str  # the signal's name, with its unit
    path: str  # the field path inside the message
    description: str = ""


@dataclass(frozen=True)
class Topic:
    name: str
    type: str  # pkg/msg/Type
    publisher: str
    subscribers: tuple[str, ...]
    frame: str
    description: str
    fields: tuple[Field, ...] = field(default_factory=tuple)
    depth: int = 10  # subscriptions: KEEP_LAST(depth), RELIABLE, VOLATILE; publishers: publisher_qos


def publisher_qos(t: Topic):
    """The QoS every publisher of the contract offers: RELIABLE, VOLATILE, KEEP_ALL (``depth`` kept for the
    record). KEEP_ALL because rmw_zenoh gives a RELIABLE publisher congestion control BLOCK only with KEEP_ALL
    and DROP otherwise (rmw_publisher_data.cpp; rclpy_compat does the same): with KEEP_LAST a recorder process
    starved of CPU lost most samples of some topics while the loop flew on (measured with two runs and a sweep
    at once: 4 of 1212 /control/bank_command, 259 of 1212 /guidance/status in the bag). With BLOCK the writer
    waits for it and the bag is whole. A DDS RMW's KEEP_ALL reliable writer likewise waits for a reliable reader."""
    from .ros import qos

    return qos.QoSProfile(history=qos.HistoryPolicy.KEEP_ALL, depth=t.depth,
                          reliability=qos.ReliabilityPolicy.RELIABLE, durability=qos.DurabilityPolicy.VOLATILE)


def _v3(x: str, y: str, z: str, dx: str = "", dy: str = "", dz: str = "") -> tuple[Field, ...]:
    return (Field(x, "vector.x", dx), Field(y, "vector.y", dy), Field(z, "vector.z", dz))


TOPICS: tuple[Topic, ...] = (
    Topic(
        "/clock",
        "rosgraph_msgs/msg/Clock",
        PLANT,
        (NAVIGATION, GUIDANCE, CONTROL),
        "",
        "sim time of the step being published; every node runs with use_sim_time",
        (Field("clock_s", "clock", "sim time"),),
    ),
    # --- plant (truth) -------------------------------------------------------------------------
    Topic(
        "/sim/odometry",
        "nav_msgs/msg/Odometry",
        PLANT,
        (NAVIGATION,),
        "earth -> base_link",
        "truth state: ECEF position, body attitude, Earth-relative velocity in base_link (Odometry convention)",
        (
            Field("position_ecef_m", "pose.pose.position"),
            Field("orientation_earth_base_link", "pose.pose.orientation"),
            Field("velocity_body_mps", "twist.twist.linear"),
        ),
    ),
    Topic(
        "/sim/imu",
        "sensor_msgs/msg/Imu",
        PLANT,
        (NAVIGATION,),
        "base_link",
        "truth specific force: the aerodynamic acceleration in base_link (what an accelerometer measures); "
        "no angular velocity (3-DoF: covariance[0] = -1)",
        (Field("specific_force_body_mps2", "linear_acceleration"), Field("orientation_earth_base_link", "orientation")),
    ),
    Topic(
        "/sim/navsat",
        "sensor_msgs/msg/NavSatFix",
        PLANT,
        (),
        "earth",
        "truth geodetic position (WGS84; latitude/longitude in degrees and altitude in metres, as NavSatFix defines)",
        (Field("latitude_deg", "latitude"), Field("longitude_deg", "longitude"), Field("altitude_m", "altitude")),
    ),
    Topic(
        "/sim/flight_path",
        "geometry_msgs/msg/Vector3Stamped",
        PLANT,
        (),
        "",
        "truth Earth-relative speed, flight-path angle (positive up) and heading (clockwise from north)",
        _v3("speed_mps", "flight_path_angle_rad", "heading_rad"),
    ),
    Topic(
        "/sim/aero",
        "geometry_msgs/msg/Vector3Stamped",
        PLANT,
        (),
        "",
        "truth Mach number, angle of attack and bank angle applied over the step",
        _v3("mach", "angle_of_attack_rad", "bank_achieved_rad"),
    ),
    Topic(
        "/sim/loads",
        "geometry_msgs/msg/Vector3Stamped",
        PLANT,
        (),
        "",
        "truth drag acceleration, dynamic pressure and load factor",
        _v3("drag_mps2", "dynamic_pressure_pa", "load_factor_g"),
    ),
    Topic(
        "/sim/heating",
        "geometry_msgs/msg/Vector3Stamped",
        PLANT,
        (),
        "",
        "truth stagnation heat flux, integrated heat load and lift acceleration",
        _v3("heat_flux_wpm2", "heat_load_jpm2", "lift_mps2"),
    ),
    Topic(
        "/sim/corridor",
        "diagnostic_msgs/msg/DiagnosticArray",
        PLANT,
        (),
        "",
        "corridor monitoring: one status per limit (heat flux, dynamic pressure, load factor, ceiling), "
        "OK / WARN / ERROR, with value, limit and margin; and a 'flight' status whose message is 'running' "
        "or, on the last step, the stop reason",
    ),
    # --- navigation ----------------------------------------------------------------------------
    Topic(
        "/nav/odometry",
        "nav_msgs/msg/Odometry",
        NAVIGATION,
        (GUIDANCE,),
        "earth -> base_link",
        "navigated state (pass-through of the truth, optional noise, bias and latency)",
        (
            Field("position_ecef_m", "pose.pose.position"),
            Field("orientation_earth_base_link", "pose.pose.orientation"),
            Field("velocity_body_mps", "twist.twist.linear"),
        ),
    ),
    Topic(
        "/nav/imu",
        "sensor_msgs/msg/Imu",
        NAVIGATION,
        (GUIDANCE,),
        "base_link",
        "navigated specific force (pass-through, optional noise, bias and latency)",
        (Field("specific_force_body_mps2", "linear_acceleration"),),
    ),
    # --- guidance ------------------------------------------------------------------------------
    Topic(
        "/guidance/drag",
        "geometry_msgs/msg/Vector3Stamped",
        GUIDANCE,
        (CONTROL,),
        "",
        "the drag reference, the navigated (sensed) drag and the dynamic pressure estimate for gain scheduling",
        _v3("drag_reference_mps2", "drag_measured_mps2", "dynamic_pressure_estimate_pa"),
    ),
    Topic(
        "/guidance/bank",
        "geometry_msgs/msg/Vector3Stamped",
        GUIDANCE,
        (CONTROL,),
        "",
        "lateral bank sign (+1 right, -1 left), the pre-entry bank magnitude, and the bank magnitude control "
        "must hold (pre-entry), NaN when control tracks the drag reference",
        _v3("bank_sign", "pre_entry_bank_rad", "hold_bank_rad"),
    ),
    Topic(
        "/guidance/range",
        "geometry_msgs/msg/Vector3Stamped",
        GUIDANCE,
        (),
        "",
        "range-to-go on the great circle, range predicted along the reference, and their difference",
        _v3("range_to_go_m", "predicted_range_m", "range_error_m"),
    ),
    Topic(
        "/guidance/lateral",
        "geometry_msgs/msg/Vector3Stamped",
        GUIDANCE,
        (),
        "",
        "heading error to the target, the reversal deadband, and the number of bank reversals so far",
        _v3("heading_error_rad", "heading_deadband_rad", "reversals"),
    ),
    Topic(
        "/guidance/status",
        "diagnostic_msgs/msg/DiagnosticArray",
        GUIDANCE,
        (),
        "",
        "the guidance phase by name (status 'guidance': message = GuidancePhase value, e.g. heat_rate) and the "
        "reference profile's coefficients (full precision), one status per step",
    ),
    # --- control -------------------------------------------------------------------------------
    Topic(
        "/control/bank_command",
        "geometry_msgs/msg/Vector3Stamped",
        CONTROL,
        (PLANT,),
        "",
        "bank command to the plant after the rate limiter, the command before it, and the cos(bank) output",
        _v3("bank_command_rad", "bank_unlimited_rad", "cos_bank"),
    ),
)

_BY_NAME = {t.name: t for t in TOPICS}


def topic(name: str) -> Topic:
    """The contract entry of a topic."""
    return _BY_NAME[name]
