"""reentry_sil/launch/reentry_sil.launch.py, checked without ROS 2.

launch / launch_ros cannot be installed here, so the file is (1) compiled, (2) read as an AST
to check it imports only names that exist in the Jazzy launch, launch_ros and
ament_index_python APIs, and (3) executed against small stand-ins of those modules whose
constructors take the Jazzy keyword arguments only (read in ros2/launch and ros2/launch_ros),
so a misspelt or removed argument fails here. What (3) checks: the four contract nodes are
started by package == executable == node name with their installed config YAML first, the
optional params file next and the scenario / use_sim_time last; the plant's exit shuts the
launch down; record:=true adds ``ros2 bag record -s mcap`` on every contract topic. Nothing
here proves the file runs under a real ``ros2 launch``.
"""
import ast
import py_compile
import runpy
import sys
import types
from pathlib import Path

import pytest

from reentry_common.topics import CONTROL, GUIDANCE, NAVIGATION, NODES, PLANT, TOPICS

# The Jazzy API names the launch file may import (module -> names).
JAZZY_API = {
    "launch": {"LaunchDescription", "LaunchContext", "LaunchService"},
    "launch.actions": {"DeclareLaunchArgument", "EmitEvent", "ExecuteProcess", "LogInfo", "OpaqueFunction",
                       "RegisterEventHandler", "TimerAction", "Shutdown", "GroupAction", "IncludeLaunchDescription",
                       "SetEnvironmentVariable"},
    "launch.event_handlers": {"OnProcessExit", "OnProcessStart", "OnShutdown", "OnExecutionComplete", "OnProcessIO"},
    "launch.events": {"Shutdown"},
    "launch.substitutions": {"LaunchConfiguration", "PathJoinSubstitution", "TextSubstitution",
                             "EnvironmentVariable", "PythonExpression", "FindExecutable"},
    "launch.conditions": {"IfCondition", "UnlessCondition"},
    "launch_ros.actions": {"Node", "SetParameter", "SetUseSimTime", "PushRosNamespace"},
    "launch_ros.parameter_descriptions": {"ParameterValue", "ParameterFile", "Parameter"},
    "launch_ros.substitutions": {"FindPackageShare"},
    "ament_index_python.packages": {"get_package_share_directory"},
}
# Keyword arguments of launch.actions.ExecuteProcess (Jazzy) that launch_ros.actions.Node passes on.
EXECUTE_PROCESS_KWARGS = {"output", "emulate_tty", "name", "cwd", "env", "additional_env", "shell",
                          "sigterm_timeout", "sigkill_timeout", "on_exit", "respawn", "respawn_delay",
                          "prefix", "log_cmd", "condition", "output_format", "cached_output"}
SHARE = "/opt/ws/install/{pkg}/share/{pkg}"


@pytest.fixture
def launch_file(repo):
    return repo / "reentry_sil" / "launch" / "reentry_sil.launch.py"


def test_launch_file_compiles(launch_file, tmp_path):
    """The file is valid Python for the interpreter ros2 launch would use."""
    py_compile.compile(str(launch_file), cfile=str(tmp_path / "launch.pyc"), doraise=True)


def test_launch_file_imports_only_jazzy_launch_api(launch_file):
    """Every `from launch... import X` names an API of Jazzy's launch / launch_ros / ament_index_python."""
    tree = ast.parse(launch_file.read_text())
    seen = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module.split(".")[0] in ("launch", "launch_ros",
                                                                              "ament_index_python"):
            assert node.module in JAZZY_API, node.module
            for alias in node.names:
                assert alias.name in JAZZY_API[node.module], f"{node.module}.{alias.name}"
                seen.add(node.module)
    assert {"launch", "launch_ros.actions", "launch.event_handlers", "launch.events"} <= seen
    functions = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    assert "generate_launch_description" in functions


# -- stand-ins of the launch API (keyword signatures as in Jazzy) ---------------------------------
class _Action:
    def __init__(self, **kwargs):
        self.kwargs = kwargs


class LaunchDescription:
    def __init__(self, initial_entities=None):
        self.entities = list(initial_entities or [])


class DeclareLaunchArgument(_Action):
    def __init__(self, name, *, default_value=None, description=None, choices=None, **kwargs):
        super().__init__(**kwargs)
        self.name, self.default_value, self.description = name, default_value, description


class ExecuteProcess(_Action):
    def __init__(self, *, cmd, **kwargs):
        assert set(kwargs) <= EXECUTE_PROCESS_KWARGS, set(kwargs) - EXECUTE_PROCESS_KWARGS
        super().__init__(**kwargs)
        self.cmd = cmd


class Node(ExecuteProcess):
    def __init__(self, *, executable, package=None, name=None, namespace=None, exec_name=None, parameters=None,
                 remappings=None, ros_arguments=None, arguments=None, **kwargs):
        super().__init__(cmd=[executable], **kwargs)
        self.executable, self.package, self.name, self.parameters = executable, package, name, parameters


class OpaqueFunction(_Action):
    def __init__(self, *, function, args=None, kwargs=None, **other):
        super().__init__(**other)
        self.function = function


class RegisterEventHandler(_Action):
    def __init__(self, event_handler, **kwargs):
        super().__init__(**kwargs)
        self.event_handler = event_handler


class EmitEvent(_Action):
    def __init__(self, *, event, **kwargs):
        super().__init__(**kwargs)
        self.event = event


class LogInfo(_Action):
    def __init__(self, *, msg, **kwargs):
        super().__init__(**kwargs)
        self.msg = msg


class OnProcessExit:
    def __init__(self, *, target_action=None, on_exit, **kwargs):
        self.target_action, self.on_exit = target_action, on_exit


class Shutdown:  # launch.events.Shutdown
    def __init__(self, *, reason="reason not given", due_to_sigint=False):
        self.reason = reason


class LaunchConfiguration:
    def __init__(self, variable_name, *, default=None):
        self.name = variable_name

    def perform(self, context):
        return context.launch_configurations[self.name]


class ParameterValue:
    def __init__(self, value, *, value_type=None):
        self.value, self.value_type = value, value_type


class _Context:
    def __init__(self, **configurations):
        self.launch_configurations = configurations


def _stub_modules(monkeypatch):
    def module(name, **attrs):
        m = types.ModuleType(name)
        m.__dict__.update(attrs)
        monkeypatch.setitem(sys.modules, name, m)
        return m

    module("launch", LaunchDescription=LaunchDescription)
    module("launch.actions", DeclareLaunchArgument=DeclareLaunchArgument, EmitEvent=EmitEvent,
           ExecuteProcess=ExecuteProcess, LogInfo=LogInfo, OpaqueFunction=OpaqueFunction,
           RegisterEventHandler=RegisterEventHandler)
    module("launch.event_handlers", OnProcessExit=OnProcessExit)
    module("launch.events", Shutdown=Shutdown)
    module("launch.substitutions", LaunchConfiguration=LaunchConfiguration)
    module("launch_ros")
    module("launch_ros.actions", Node=Node)
    module("launch_ros.parameter_descriptions", ParameterValue=ParameterValue)
    module("ament_index_python")
    module("ament_index_python.packages", get_package_share_directory=lambda pkg: SHARE.format(pkg=pkg))


@pytest.fixture
def described(monkeypatch, launch_file):
    """(arguments by name, the OpaqueFunction) of generate_launch_description() on the stand-ins."""
    _stub_modules(monkeypatch)
    namespace = runpy.run_path(str(launch_file))
    ld = namespace["generate_launch_description"]()
    args = {e.name: e for e in ld.entities if isinstance(e, DeclareLaunchArgument)}
    (setup,) = [e for e in ld.entities if isinstance(e, OpaqueFunction)]
    return args, setup


SCENARIO = str(Path(__file__).resolve().parents[2] / "scenarios" / "ixv_nominal.yaml")


def _actions(setup, **overrides):
    conf = {"scenario": SCENARIO, "params_file": "", "use_sim_time": "true", "record": "false", "bag": ""}
    conf.update(overrides)
    context = _Context(**conf)
    return setup.function(context), context


def test_launch_arguments(described):
    """scenario (required), params_file (optional), use_sim_time (default true), record (default false), bag."""
    args, _ = described
    assert set(args) == {"scenario", "params_file", "use_sim_time", "record", "bag"}
    assert args["scenario"].default_value is None  # required
    assert args["params_file"].default_value == ""
    assert args["use_sim_time"].default_value == "true"
    assert args["record"].default_value == "false"
    assert all(a.description for a in args.values())


def test_starts_the_four_contract_nodes_with_their_installed_yaml(described):
    """Four Node actions, package == executable == name == the contract's node names; installed YAML first;
    sim time for the flight software only; scenario_file for the plant and guidance."""
    _, setup = described
    actions, _ = _actions(setup)
    nodes = {a.name: a for a in actions if isinstance(a, Node)}
    assert set(nodes) == set(NODES)
    for name, node in nodes.items():
        assert node.package == node.executable == name
        assert node.parameters[0] == f"{SHARE.format(pkg=name)}/config/{name}.yaml"
        assert len(node.parameters) == 2
        last = node.parameters[-1]
        assert last["use_sim_time"] is (name != PLANT)
        if name in (PLANT, GUIDANCE):
            assert last["scenario_file"].value == SCENARIO and last["scenario_file"].value_type is str
        else:
            assert "scenario_file" not in last
        assert "recorder_node" not in last
    assert not [a for a in actions if type(a) is ExecuteProcess]  # no recorder unless record:=true


def test_use_sim_time_false_and_extra_params_file(described, tmp_path):
    """use_sim_time:=false reaches the flight software; params_file goes after the defaults, before the overrides."""
    _, setup = described
    params = tmp_path / "parameters.yaml"
    params.write_text("{}\n")
    actions, _ = _actions(setup, use_sim_time="false", params_file=str(params))
    for node in (a for a in actions if isinstance(a, Node)):
        assert node.parameters[1] == str(params)
        assert node.parameters[-1]["use_sim_time"] is False


def test_plant_exit_shuts_the_launch_down(described):
    """OnProcessExit on the plant action emits launch.events.Shutdown."""
    _, setup = described
    actions, context = _actions(setup)
    handlers = [a.event_handler for a in actions if isinstance(a, RegisterEventHandler)]
    assert len(handlers) == 1 and isinstance(handlers[0], OnProcessExit)
    assert handlers[0].target_action.name == PLANT
    out = handlers[0].on_exit(types.SimpleNamespace(returncode=1), context)
    assert any(isinstance(a, EmitEvent) and isinstance(a.event, Shutdown) for a in out)


def test_record_runs_ros2_bag_record_on_every_contract_topic(described):
    """record:=true: `ros2 bag record -s mcap -o BAG --topics <every contract topic>`, and every node waits for it."""
    _, setup = described
    actions, _ = _actions(setup, record="true", bag="/tmp/ixv_bag")
    (bag,) = [a for a in actions if type(a) is ExecuteProcess]
    assert bag.cmd[:5] == ["ros2", "bag", "record", "-s", "mcap"]
    assert bag.cmd[bag.cmd.index("-o") + 1] == "/tmp/ixv_bag"
    topics = bag.cmd[bag.cmd.index("--topics") + 1:]
    assert topics == [t.name for t in TOPICS]
    for name in (PLANT, NAVIGATION, GUIDANCE, CONTROL):
        node = next(a for a in actions if isinstance(a, Node) and a.name == name)
        assert node.parameters[-1]["recorder_node"].value == "rosbag2_recorder", name


@pytest.mark.parametrize("argument", ["params_file", "scenario"])
def test_a_missing_file_ends_the_launch_with_one_line(described, tmp_path, argument):
    """launch_ros only warns 'Parameter file path is not a file' and skips it: the flight would run on the
    installed defaults. The launch file raises instead; launch prints one 'Caught exception in launch' line."""
    _, setup = described
    missing = str(tmp_path / "nope.yaml")
    with pytest.raises(RuntimeError) as exc:
        _actions(setup, **{argument: missing})
    assert str(exc.value) == f"{argument}:={missing} is not a file"
