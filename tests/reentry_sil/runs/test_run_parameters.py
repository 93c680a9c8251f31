"""Every node's parameters: the shipped ROS-layout YAML equals the dataclass defaults, every declared
parameter carries a description (with a unit for numbers) in its descriptor, and a run's parameters
(defaults, files, --set) are checked by the one mechanism."""

import dataclasses

import pytest
import yaml

from reentry_common.node_parameters import parameter_defaults, parameter_specs
from reentry_common.topics import CONTROL, GUIDANCE, NAVIGATION, PLANT
from reentry_sil.runs.run_parameters import NODE_PARAMETER_CLASSES as CLASSES


def _yaml(repo, node):
    data = yaml.safe_load((repo / node / "config" / f"{node}.yaml").read_text())
    assert list(data) == [node] and list(data[node]) == ["ros__parameters"], "ROS layout: node: {ros__parameters}"
    return data[node]["ros__parameters"]


@pytest.mark.parametrize("node", list(CLASSES))
def test_yaml_equals_the_dataclass_defaults(repo, node):
    """<node>/config/<node>.yaml holds every field of the node's dataclass, same value and same YAML type
    (1.0 stays a double, 1 an integer: rcl types a parameter from the file)."""
    values = _yaml(repo, node)
    defaults = parameter_defaults(CLASSES[node])
    assert list(values) == list(defaults)  # same names, in declaration order
    for name, default in defaults.items():
        assert values[name] == default, name
        assert type(values[name]) is type(default), f"{name}: {type(values[name]).__name__} in the YAML"


@pytest.mark.parametrize("node", list(CLASSES))
def test_every_field_has_a_description_with_a_unit(node):
    """describe(default, text): numbers say their unit in brackets ([s], [m/s^2], [-] for none)."""
    for f in dataclasses.fields(CLASSES[node]):
        text = f.metadata.get("description", "")
        assert len(text) > 15, f"{node}.{f.name}: no real description"
        default = parameter_defaults(CLASSES[node])[f.name]
        if isinstance(default, (int, float, list)) and not isinstance(default, bool):
            assert "[" in text and "]" in text, f"{node}.{f.name}: no unit in {text!r}"


def test_descriptions_reach_the_ros_descriptors(repo, tmp_path):
    """The nodes declare every parameter read-only with its description (ros2 param describe shows it)."""
    from control_node.control_node import ControlNode
    from guidance_node.guidance_node import GuidanceNode
    from navigation_node.navigation_node import NavigationNode
    from reentry_common.ros import rclpy
    from reentry_sim_node.sim_node import ReentrySimNode

    scenario = repo / "scenarios" / "ixv_nominal.yaml"
    rclpy.init(args=["t", "--ros-args", "-p", f"scenario_file:={scenario}"])
    nodes = []
    try:
        for cls, name in (
            (ReentrySimNode, PLANT),
            (NavigationNode, NAVIGATION),
            (GuidanceNode, GUIDANCE),
            (ControlNode, CONTROL),
        ):
            node = cls()
            nodes.append(node)
            texts = {f.name: f.metadata["description"] for f in dataclasses.fields(CLASSES[name])}
            names = list(texts)
            specs = parameter_specs(CLASSES[name])
            for pname, d in zip(names, node.describe_parameters(names)):
                assert d.read_only == specs[pname].read_only, f"{name}.{pname}"
                assert d.description == texts.get(pname, d.description), f"{name}.{pname}"
                assert len(d.description) > 15, f"{name}.{pname}: {d.description!r}"
            declared = set(node.get_parameters_by_prefix("")) - {"use_sim_time"}
            assert declared == set(names), f"{name}: parameters outside the list {declared ^ set(names)}"
    finally:
        for node in nodes:
            node.destroy_node()
        rclpy.try_shutdown()


def test_run_facts_are_one_value_for_every_node(repo):
    """The GNC step set on the plant is the controller's time step too; the scenario is the plant's and the
    guidance's; the recorder the start gate waits for is every node's."""
    from reentry_sil.runs.run_parameters import run_parameters

    params = run_parameters(repo / "scenarios/ixv_nominal.yaml", None,
                            {PLANT: {"gnc_step_s": 0.5, "recorder_node": "reentry_recorder"}})
    assert params[PLANT]["gnc_step_s"] == params[CONTROL]["gnc_step_s"] == 0.5
    assert params[PLANT]["scenario_file"] == params[GUIDANCE]["scenario_file"]
    assert {values["recorder_node"] for values in params.values()} == {"reentry_recorder"}


def test_a_plant_vehicle_override_leaves_the_guidance_on_its_own(repo):
    """--set reentry_sim_node.vehicle_file=F: the plant flies F, the guidance keeps the nominal model."""
    from reentry_sil.runs.run_parameters import run_parameters

    other = str(repo / "reentry_common/reentry_common/data/vehicles/ixv.yaml")
    params = run_parameters(repo / "scenarios/ixv_nominal.yaml", None, {PLANT: {"vehicle_file": other}})
    assert params[PLANT]["vehicle_file"] == other and params[GUIDANCE]["vehicle_file"] == ""


@pytest.mark.parametrize(
    "overrides,fragment",
    [
        ({CONTROL: {"kp": "fast"}}, "--set control_node.kp: kp must be a number, got 'fast'"),
        (
            {CONTROL: {"gain_multiplier": 0.0}},
            "--set control_node.gain_multiplier: gain_multiplier must be in (0, 100]",
        ),
        ({PLANT: {"on_missing_command": "retry"}}, "must be one of abort, hold"),
        ({NAVIGATION: {"specific_force_bias_mps2": [0.0, 1.0]}}, "must be a list of 3 finite numbers"),
        ({GUIDANCE: {"pre_entry_sweep_count": 2.5}}, "pre_entry_sweep_count must be an integer"),
        ({GUIDANCE: {"transition_slope_min": 1e-4}}, "transition_slope_min must be below transition_slope_max"),
        ({CONTROL: {"kpp": 1.0}}, "unknown parameter 'control_node.kpp' (did you mean 'kp'?)"),
        ({"control": {"kp": 1.0}}, "unknown node 'control'"),
    ],
)
def test_bad_overrides_are_refused_in_one_line(repo, overrides, fragment):
    from reentry_common.config import ConfigError
    from reentry_sil.runs.run_parameters import run_parameters

    with pytest.raises(ConfigError) as err:
        run_parameters(repo / "scenarios/ixv_nominal.yaml", None, overrides)
    assert fragment in str(err.value) and "\n" not in str(err.value)
