"""ROS command-line arguments, parsed as rcl does (rcl/src/rcl/arguments.c).

Handled after ``--ros-args`` (up to ``--`` or the end; several sections allowed):
``-r/--remap [node:]from:=to`` (``__node``/``__name``, ``__ns`` and topic names),
``-p/--param [node:]name:=yaml_value`` (stored under node ``/**`` unless prefixed),
``--params-file FILE``, ``--log-level [logger:=]level``; the logging and enclave flags are
accepted and ignored. Any other flag is an error, as in rcl.

Parameter overrides are kept as rcl keeps its ``rcl_params_t``: node names in order of first
appearance, each with its parameters, later values replacing earlier ones. A node takes, in
that order, the entries whose name matches its fully qualified name, with ``/*`` and ``/**``
wildcards (rclpy/src/rclpy/node.cpp, ``_populate_node_parameters_from_rcl_params``).
"""
import re

import yaml

from rclpy_compat.exceptions import InvalidROSArgsError, UnknownROSArgsError

ROS_ARGS_FLAG = '--ros-args'
_IGNORED_FLAGS = {'--enable-rosout-logs', '--disable-rosout-logs', '--enable-stdout-logs',
                  '--disable-stdout-logs', '--enable-external-lib-logs',
                  '--disable-external-lib-logs'}
_IGNORED_WITH_VALUE = {'-e', '--enclave', '--log-config-file', '--log-file-name'}


class _Loader(yaml.SafeLoader):
    """YAML 1.1 plus '1e3'-style floats, which rcl's parser reads as doubles (strtod)."""


_Loader.add_implicit_resolver(
    'tag:yaml.org,2002:float',
    re.compile(r'^[-+]?(\d+(\.\d*)?|\.\d+)[eE][-+]?\d+$'), list('-+0123456789.'))


def parse_yaml_value(text):
    return yaml.load(text, Loader=_Loader)


class Arguments:
    """The ROS part of one argument list."""

    def __init__(self, args=None):
        self.remaps = []            # (node_name or None, from, to)
        self.params = {}            # node name -> {param: value}, in rcl_params_t order
        self.log_levels = []        # (logger name or '', level)
        self.unparsed = []          # non-ROS arguments
        if args:
            self._parse(list(args))

    def _parse(self, args):
        in_ros = False
        i = 0
        while i < len(args):
            arg = args[i]
            i += 1
            if arg == ROS_ARGS_FLAG:
                in_ros = True
                continue
            if not in_ros:
                self.unparsed.append(arg)
                continue
            if arg == '--':
                in_ros = False
                continue
            if arg in _IGNORED_FLAGS:
                continue
            if arg in ('-r', '--remap', '-p', '--param', '--params-file', '--log-level') or \
                    arg in _IGNORED_WITH_VALUE:
                if i >= len(args):
                    raise InvalidROSArgsError(f"Couldn't parse trailing {arg} flag. No rule found.")
                value = args[i]
                i += 1
                if arg in ('-r', '--remap'):
                    self._remap_rule(value)
                elif arg in ('-p', '--param'):
                    self._param_rule(value)
                elif arg == '--params-file':
                    self.add_params_file(value)
                elif arg == '--log-level':
                    self._log_level(value)
                continue
            raise UnknownROSArgsError(f'Found unknown ROS arguments: {arg!r}')

    @staticmethod
    def _split_rule(rule, what):
        if ':=' not in rule:
            raise InvalidROSArgsError(f"Couldn't parse {what} rule: '{rule}'")
        lhs, _, rhs = rule.partition(':=')
        node = None
        if ':' in lhs:
            node, _, lhs = lhs.partition(':')
        if not lhs or not rhs and what != 'parameter':
            raise InvalidROSArgsError(f"Couldn't parse {what} rule: '{rule}'")
        return node, lhs, rhs

    def _remap_rule(self, rule):
        node, lhs, rhs = self._split_rule(rule, 'remap')
        self.remaps.append((node, '__node' if lhs == '__name' else lhs, rhs))

    def _param_rule(self, rule):
        node, name, text = self._split_rule(rule, 'parameter')
        self._set(node or '/**', name, parse_yaml_value(text))

    def _log_level(self, rule):
        if ':=' in rule:
            name, _, level = rule.partition(':=')
        else:
            name, level = '', rule
        self.log_levels.append((name, level))

    def _set(self, node_name, name, value):
        self.params.setdefault(node_name, {})[name] = value

    def add_params_file(self, path):
        try:
            with open(path) as f:
                doc = yaml.load(f, Loader=_Loader)
        except OSError as exc:
            raise InvalidROSArgsError(f'Failed to parse parameters from file {path!r}: {exc}')
        if not isinstance(doc, dict):
            raise InvalidROSArgsError(f"Failed to parse parameters from file '{path}'")
        self._walk(doc, '', path)

    def _walk(self, tree, prefix, path):
        for key, value in tree.items():
            if not isinstance(value, dict):
                raise InvalidROSArgsError(
                    f"Failed to parse parameters from file '{path}': "
                    f"expected a node name or 'ros__parameters' at '{prefix}{key}'")
            name = prefix + str(key)
            if 'ros__parameters' in value:
                self.params.setdefault(name, {})
                self._flatten(name, value['ros__parameters'] or {}, '')
            else:
                self._walk(value, name.rstrip('/') + '/', path)

    def _flatten(self, node_name, tree, prefix):
        for key, value in tree.items():
            if isinstance(value, dict):
                self._flatten(node_name, value, f'{prefix}{key}.')
            else:
                self._set(node_name, f'{prefix}{key}', value)

    def parameters_for(self, node_fqn):
        """Override values for one node, as rclpy's Node.get_parameters() collects them."""
        result = {}
        for node_name, params in self.params.items():
            if not node_name.startswith('/'):
                node_name = '/' + node_name
            pattern = node_name.replace('/*', r'(/\w+)')
            if re.fullmatch(pattern, node_fqn):
                result.update(params)
        return result

    def remap(self, node_name, key):
        """Replacement for ``__node``/``__ns`` of a node, or None."""
        for node, lhs, rhs in self.remaps:
            if lhs == key and node in (None, node_name):
                return rhs
        return None

    def topic_remaps(self, node_name):
        return [(lhs, rhs) for node, lhs, rhs in self.remaps
                if not lhs.startswith('__') and node in (None, node_name)]


def remove_ros_args(args=None):
    """Arguments without the ROS part (rclpy.utilities.remove_ros_args)."""
    import sys
    return Arguments(sys.argv if args is None else args).unparsed
