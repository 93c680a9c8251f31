"""The one parameter mechanism (reentry_common.node_parameters): each spec's checks, the descriptor it gives
ROS (fields as rcl_interfaces has them), the generic loader, and a running node refusing out-of-range sets."""

import math
from dataclasses import dataclass

import pytest

from reentry_common.config import ConfigError
from reentry_common.node_parameters import (
    NodeParameters,
    declare_node_parameters,
    describe,
    load_node_parameters,
    parameter_specs,
)


@dataclass(frozen=True)
class _Params(NodeParameters):
    gain: float = describe(0.5, "a gain [-]", minimum=0.0, exclusive_minimum=True, maximum=1.0, read_only=False)
    count: int = describe(3, "a count [-]", minimum=2)
    mode: str = describe("a", "a mode", choices=("a", "b"))
    flag: bool = describe(False, "a flag")
    bias: list = describe([0.0, 0.0], "a bias [m]", length=2)
    low: float = describe(1.0, "lower end [m]", read_only=False)
    high: float = describe(2.0, "upper end [m]", read_only=False)

    def check_rules(self):
        if not self.low < self.high:
            raise ValueError(f"low must be below high, got {self.low} and {self.high}")


@pytest.mark.parametrize(
    "changes,message",
    [
        ({"gain": 0.0}, "gain must be in (0, 1], got 0.0"),  # exclusive bound
        ({"gain": 1.5}, "gain must be in (0, 1], got 1.5"),
        ({"gain": math.nan}, "gain must be a finite number"),
        ({"gain": True}, "gain must be a number, got True"),
        ({"count": 1}, "count must be >= 2, got 1"),
        ({"count": 2.0}, "count must be an integer, got 2.0"),
        ({"mode": "c"}, "mode must be one of a, b, got 'c'"),
        ({"flag": 1}, "flag must be true or false, got 1"),
        ({"bias": [0.0]}, "bias must be a list of 2 finite numbers"),
        ({"low": 3.0}, "low must be below high, got 3.0 and 2.0"),
    ],
)
def test_each_rule_refuses_with_the_name_and_the_rule(changes, message):
    with pytest.raises(ValueError, match=None) as err:
        _Params(**changes)
    assert str(err.value).startswith(message)


def test_an_integer_is_taken_for_a_float_and_the_bounds_are_inclusive_where_declared():
    p = _Params(gain=1, count=2, bias=[1, 2])
    assert p.gain == 1.0 and type(p.gain) is float and p.bias == [1.0, 2.0]


def test_the_descriptor_carries_the_range_and_read_only_as_rclpy_has_them():
    """rcl_interfaces/ParameterDescriptor: floating_point_range/integer_range with from_value, to_value, step
    (closed; an unbounded side is +-inf or the int64 limit), additional_constraints, read_only."""
    from reentry_common import ros

    specs = parameter_specs(_Params)
    d = specs["gain"].descriptor(ros)
    r = d.floating_point_range[0]
    assert (r.from_value, r.to_value, r.step) == (0.0, 1.0, 0.0) and not d.read_only
    assert d.additional_constraints == "in (0, 1]" and d.description == "a gain [-]"
    i = specs["count"].descriptor(ros).integer_range[0]
    assert (i.from_value, i.to_value, i.step) == (2, 2**63 - 1, 1)
    m = specs["mode"].descriptor(ros)
    assert m.read_only and not len(m.floating_point_range) and m.additional_constraints == "one of a, b"


def test_the_generic_loader_reads_a_ros_layout_file(tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("n:\n  ros__parameters:\n    use_sim_time: true\n    gain: 1\n    mode: b\n")
    assert load_node_parameters(_Params, "n", f) == _Params(gain=1.0, mode="b")
    f.write_text("n:\n  ros__parameters:\n    gian: 0.3\n")
    with pytest.raises(
        ConfigError, match=r"p.yaml: n.ros__parameters: unknown parameter 'gian' \(did you mean 'gain'\?\)"
    ):
        load_node_parameters(_Params, "n", f)
    f.write_text("n:\n  ros__parameters:\n    gain: 2.0\n")
    with pytest.raises(ConfigError, match=r"n.ros__parameters: gain must be in \(0, 1\], got 2.0"):
        load_node_parameters(_Params, "n", f)


@pytest.fixture
def runtime():
    from reentry_common.ros import USING_REAL_RCLPY, rclpy

    rclpy.init(args=["t"])
    yield USING_REAL_RCLPY
    rclpy.try_shutdown()


def test_a_running_node_refuses_a_value_outside_its_range(runtime):
    """Through the parameter API the parameter services call (set_parameters): the declared range refuses
    1.5, the exclusive bound 0.0, a rule between fields too; read-only parameters refuse any value; an
    accepted set reaches the node through on_change."""
    from reentry_common.ros import Node, Parameter

    node = Node("param_test")
    seen = []
    declare_node_parameters(node, _Params, on_change=seen.append)
    try:
        assert node.describe_parameter("gain").floating_point_range[0].to_value == 1.0
        for value in (1.5, 0.0):
            res = node.set_parameters([Parameter("gain", value=value)])[0]
            assert not res.successful and "gain" in res.reason
        assert not node.set_parameters([Parameter("low", value=5.0)])[0].successful  # low >= high
        assert not node.set_parameters([Parameter("count", value=4)])[0].successful  # read-only
        assert node.get_parameter("gain").value == 0.5 and not seen
        assert node.set_parameters([Parameter("gain", value=0.25)])[0].successful
        assert node.get_parameter("gain").value == 0.25 and seen[-1].gain == 0.25
    finally:
        node.destroy_node()


def test_an_override_out_of_range_is_one_line_at_declaration(runtime):
    from reentry_common.ros import Node, rclpy

    rclpy.try_shutdown()
    rclpy.init(args=["t", "--ros-args", "-p", "gain:=3.0"])
    node = Node("param_test")
    try:
        with pytest.raises(ConfigError) as err:
            declare_node_parameters(node, _Params)
        assert str(err.value).startswith("param_test: invalid parameter: gain must be in (0, 1] (")
        assert "\n" not in str(err.value)
    finally:
        node.destroy_node()


def test_a_list_parameter_with_an_empty_default_is_refused_at_declaration():
    """rclpy infers a declared ``[]`` as a byte array (ros2/rclpy#912), and so does rclpy_compat: an empty list
    default would make the parameter refuse every list of numbers later set."""
    from rclpy_compat.parameter import Parameter

    assert Parameter.Type.from_parameter_value([]) == Parameter.Type.BYTE_ARRAY
    with pytest.raises(TypeError, match="non-empty default"):
        describe([], "speeds [m/s]")
