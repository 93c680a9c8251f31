"""Launch the re-entry SIL on a ROS 2 Jazzy machine: the plant and the three flight-software nodes.

    ros2 launch reentry_sil reentry_sil.launch.py scenario:=/path/to/ixv_nominal.yaml
    ros2 launch reentry_sil reentry_sil.launch.py scenario:=S params_file:=D/parameters.yaml \\
        record:=true bag:=/tmp/ixv_bag

Launch arguments:

* ``scenario`` (required): the scenario YAML, given to the plant and to guidance as
  ``scenario_file``.
* ``params_file`` (optional): one more ROS-layout parameter file (``node: {ros__parameters:
  ...}``) applied to every node after its installed defaults, e.g. the ``parameters.yaml`` that
  ``reentry-sil run`` writes (it carries the pre-entry bank the pre-flight sweep chose; without
  it guidance flies the default ``pre_entry_bank_deg``). A ``scenario`` or ``params_file`` that is not a
  file ends the launch with one error line (launch_ros itself would only warn and skip the file).
* ``use_sim_time`` (default ``true``): the flight software (navigation, guidance, control) runs
  on the ``/clock`` the plant publishes; the plant is the clock source and never uses sim time.
* ``record`` (default ``false``): also run ``ros2 bag record -s mcap`` on the contract topics
  (``reentry_common.topics``) into ``bag`` (default: a time-stamped folder in the current
  directory); every node is then given ``recorder_node:=rosbag2_recorder``: each opens its inputs
  only once its writers have matched the recorder, and the plant publishes step 0 only once the
  recorder also subscribes to every contract topic, so the bag starts at t = 0.

Each node reads its installed defaults, ``share/<package>/config/<package>.yaml``. The run ends
when the plant exits (the flight reached a stop condition, or a lockstep timeout): that shuts the
whole launch down, which stops the recorder cleanly (SIGINT).

This file follows the Jazzy launch / launch_ros API; it was not run here (no ROS 2 on the
development machine): tests/packaging/test_launch_file.py compiles it and checks what it starts.
"""
import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import (
    DeclareLaunchArgument,
    EmitEvent,
    ExecuteProcess,
    LogInfo,
    OpaqueFunction,
    RegisterEventHandler,
)
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node
from launch_ros.parameter_descriptions import ParameterValue

from reentry_common.topics import CONTROL, GUIDANCE, NAVIGATION, PLANT, TOPICS

_TRUE = ('true', '1', 'yes', 'on')
BAG_RECORDER = 'rosbag2_recorder'  # the node name of ros2 bag record (its default)


def _default_parameters(package):
    return os.path.join(get_package_share_directory(package), 'config', package + '.yaml')


def _flag(context, name):
    return LaunchConfiguration(name).perform(context).strip().lower() in _TRUE


def _require_file(argument, path):
    # launch_ros only warns about a missing parameter file and skips it (the flight would run on the
    # installed defaults); an exception here ends the launch with launch's one error line.
    if not os.path.isfile(path):
        raise RuntimeError(f'{argument}:={path} is not a file')


def _launch_setup(context, *args, **kwargs):
    scenario = LaunchConfiguration('scenario').perform(context)
    params_file = LaunchConfiguration('params_file').perform(context)
    _require_file('scenario', scenario)
    if params_file:
        _require_file('params_file', params_file)
    use_sim_time = _flag(context, 'use_sim_time')
    extra = [params_file] if params_file else []
    files = {'scenario_file': ParameterValue(scenario, value_type=str)}

    def node(name, parameters):  # package == executable == node name (reentry_common.topics.NODES)
        return Node(package=name, executable=name, name=name, output='screen', emulate_tty=True,
                    parameters=[_default_parameters(name), *extra, parameters])

    # Every node waits until its writers have matched the recorder, the plant (step 0) also until the
    # recorder subscribes to every contract topic.
    recorder = {'recorder_node': ParameterValue(BAG_RECORDER, value_type=str)} if _flag(context, 'record') else {}
    flight_software = [
        node(NAVIGATION, {'use_sim_time': use_sim_time, **recorder}),
        node(GUIDANCE, {**files, 'use_sim_time': use_sim_time, **recorder}),
        node(CONTROL, {'use_sim_time': use_sim_time, **recorder}),
    ]
    plant = node(PLANT, {**files, 'use_sim_time': False, **recorder})

    def plant_exited(event, context):
        return [LogInfo(msg=f'{PLANT} exited with status {event.returncode}: shutting the SIL down'),
                EmitEvent(event=Shutdown(reason=f'{PLANT} exited ({event.returncode})'))]

    actions = [RegisterEventHandler(OnProcessExit(target_action=plant, on_exit=plant_exited)), *flight_software]
    if _flag(context, 'record'):
        bag = LaunchConfiguration('bag').perform(context)
        cmd = ['ros2', 'bag', 'record', '-s', 'mcap']
        if bag:
            cmd += ['-o', bag]
        cmd += ['--topics', *[t.name for t in TOPICS]]
        actions.append(ExecuteProcess(cmd=cmd, output='screen', name='ros2_bag_record'))
    actions.append(plant)
    return actions


def generate_launch_description():
    return LaunchDescription([
        DeclareLaunchArgument('scenario', description='scenario YAML (entry interface and target)'),
        DeclareLaunchArgument('params_file', default_value='',
                              description='extra ROS-layout parameter file for every node (optional)'),
        DeclareLaunchArgument('use_sim_time', default_value='true',
                              description='run navigation, guidance and control on the /clock of the plant'),
        DeclareLaunchArgument('record', default_value='false',
                              description='record the contract topics with ros2 bag record -s mcap'),
        DeclareLaunchArgument('bag', default_value='',
                              description='bag folder to create when record is true (default: time-stamped)'),
        OpaqueFunction(function=_launch_setup),
    ])
