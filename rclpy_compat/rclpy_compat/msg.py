"""Message classes of the rosbags ROS2_JAZZY typestore, made usable like rosidl-generated ones.

Each class subclasses the rosbags dataclass (so ``isinstance`` and rosbags' serializers still
work) and adds what rclpy code expects: default construction with nested defaults
(``Odometry()``), keyword construction, field-wise equality and a rosidl-like repr.
Arrays and sequences of numbers are numpy arrays, as rosbags deserializes them.
"""
import importlib
import sys
import types

import numpy as np
from rosbags.interfaces import Nodetype
from rosbags.typesys import Stores, get_typestore

# One typestore for the process. Its ``types`` map points at the classes below, so
# ``deserialize_cdr`` builds them directly.
TYPESTORE = get_typestore(Stores.ROS2_JAZZY)

# numpy dtypes as rosbags deserializes them (serde.utils.ndtype: byte -> int8, char -> uint8)
_DTYPES = {
    'bool': np.bool_, 'byte': np.int8, 'char': np.uint8, 'int8': np.int8, 'uint8': np.uint8,
    'int16': np.int16, 'uint16': np.uint16, 'int32': np.int32, 'uint32': np.uint32,
    'int64': np.int64, 'uint64': np.uint64, 'float32': np.float32, 'float64': np.float64,
}
_SCALARS = {'bool': False, 'float32': 0.0, 'float64': 0.0}

_classes = {}


def _default_factory(desc):
    kind, arg = desc
    if kind == Nodetype.BASE:
        name = arg[0]
        if name in ('string', 'bounded_string'):
            return str
        value = _SCALARS.get(name, 0)
        return lambda: value
    if kind == Nodetype.NAME:  # a nested message: its class is looked up when first built
        return lambda: _classes[arg]()
    sub, size = arg
    if sub[0] == Nodetype.BASE and sub[1][0] in _DTYPES:
        dtype = _DTYPES[sub[1][0]]
        n = size if kind == Nodetype.ARRAY else 0
        return lambda: np.zeros(n, dtype=dtype)
    if kind == Nodetype.ARRAY:
        item = _default_factory(sub)
        return lambda: [item() for _ in range(size)]
    return list


def _equal(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.array_equal(a, b)
    return a == b


def _make_class(typename):
    base = TYPESTORE.types[typename]
    _, fields = TYPESTORE.fielddefs[typename]
    names = tuple(name for name, _ in fields)
    known = frozenset(names)
    factories = tuple(_default_factory(desc) for _, desc in fields)
    named_factories = tuple(zip(names, factories))
    count = len(names)
    pkg, _, short = typename.split('/')

    def __init__(self, *args, **kwargs):
        if len(args) == count:  # positional: the deserializer's fast path
            base.__init__(self, *args)
            return
        if args:
            raise TypeError(f'{short}() takes keyword arguments only')
        if not kwargs:
            base.__init__(self, *[f() for f in factories])
            return
        unknown = kwargs.keys() - known
        assert not unknown, \
            'Invalid arguments passed to constructor: %s' % ', '.join(sorted(unknown))
        base.__init__(self, *[kwargs[n] if n in kwargs else f() for n, f in named_factories])

    def __eq__(self, other):
        if not isinstance(other, base):
            return NotImplemented
        return all(_equal(getattr(self, n), getattr(other, n)) for n in names)

    def __repr__(self):
        inner = ', '.join(f'{n}={getattr(self, n)!r}' for n in names)
        return f'{pkg}.msg.{short}({inner})'

    cls = type(short, (base,), {
        '__init__': __init__, '__eq__': __eq__, '__hash__': None, '__repr__': __repr__,
        '__module__': f'rclpy_compat.interfaces.{pkg}.msg', '__qualname__': short,
        '_fields_and_field_types': names,
    })
    return cls


def get_message(typename):
    """Return the message class of ``pkg/msg/Type`` (like rosidl_runtime_py's get_message)."""
    parts = typename.split('/')
    if len(parts) == 2:
        parts.insert(1, 'msg')
    try:
        return _classes['/'.join(parts)]
    except KeyError:
        raise ValueError(
            f"unknown message type '{typename}' (not in the rosbags ROS2_JAZZY typestore)"
        ) from None


def typename_of(msg_or_cls):
    """``pkg/msg/Type`` of a message class or instance."""
    return msg_or_cls.__msgtype__


def serialize(msg):
    """CDR bytes (with the 4-byte encapsulation header) of a message."""
    return bytes(TYPESTORE.serialize_cdr(msg, msg.__msgtype__))


def deserialize(data, msg_type):
    """Message of class ``msg_type`` from CDR bytes. Its arrays are writable (they view a
    private copy of the bytes), as a received rclpy message's are."""
    return TYPESTORE.deserialize_cdr(memoryview(bytearray(data)), msg_type.__msgtype__)


def _build():
    for typename in list(TYPESTORE.fielddefs):
        _classes[typename] = _make_class(typename)
    # Serializers and deserializers are generated lazily, after this: they see our classes.
    TYPESTORE.types.update(_classes)
    # Module-like access: rclpy_compat.interfaces.<pkg>.msg.<Type>
    root = importlib.import_module('rclpy_compat.interfaces')
    for typename, cls in _classes.items():
        pkg, sub, short = typename.split('/')
        pkg_name = f'{root.__name__}.{pkg}'
        pkg_mod = sys.modules.get(pkg_name)
        if pkg_mod is None:
            pkg_mod = sys.modules[pkg_name] = types.ModuleType(pkg_name)
            pkg_mod.__path__ = []
            setattr(root, pkg, pkg_mod)
        sub_name = f'{pkg_name}.{sub}'
        sub_mod = sys.modules.get(sub_name)
        if sub_mod is None:
            sub_mod = sys.modules[sub_name] = types.ModuleType(sub_name)
            setattr(pkg_mod, sub, sub_mod)
        setattr(sub_mod, short, cls)


_build()
