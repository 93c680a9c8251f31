"""rcutils-like loggers: ``[INFO] [1712345678.123456789] [node]: msg`` on stderr.

The line format follows RCUTILS_CONSOLE_OUTPUT_FORMAT (default
``[{severity}] [{time}] [{name}]: {message}``); ``{time}`` is system time, as in rcutils.
Levels are set per logger name (``--ros-args --log-level [name:=]level``) and inherited by
child loggers (``a.b`` from ``a``).
"""
import inspect
import os
import sys
import threading
import time
from enum import IntEnum

__all__ = ['LoggingSeverity', 'get_logger', 'set_logger_level', 'get_logger_effective_level',
           'get_logging_severity_from_string']


class LoggingSeverity(IntEnum):
    UNSET = 0
    DEBUG = 10
    INFO = 20
    WARN = 30
    ERROR = 40
    FATAL = 50


_levels = {'': LoggingSeverity.INFO}
_lock = threading.Lock()
_loggers = {}


def get_logging_severity_from_string(log_severity):
    return LoggingSeverity[log_severity.upper()]


def set_logger_level(name, level, detailed_error=False):
    _levels[name] = LoggingSeverity(level)


def get_logger_effective_level(name):
    while True:
        level = _levels.get(name, LoggingSeverity.UNSET)
        if level != LoggingSeverity.UNSET or not name:
            return level if level != LoggingSeverity.UNSET else _levels['']
        name = name.rpartition('.')[0]


def get_logger(name):
    if not name:
        raise ValueError('Logger name must not be empty.')
    with _lock:
        logger = _loggers.get(name)
        if logger is None:
            logger = _loggers[name] = RcutilsLogger(name)
    return logger


def _emit(severity, name, message, frame):
    fmt = os.environ.get('RCUTILS_CONSOLE_OUTPUT_FORMAT') or \
        '[{severity}] [{time}] [{name}]: {message}'
    now = time.time_ns()
    fields = {
        'severity': severity.name, 'name': name, 'message': message,
        'time': '%d.%09d' % divmod(now, 10 ** 9), 'time_as_nanoseconds': str(now),
        'function_name': frame.f_code.co_name if frame else '',
        'file_name': frame.f_code.co_filename if frame else '',
        'line_number': str(frame.f_lineno) if frame else '0',
    }
    line = fmt
    for key, value in fields.items():
        line = line.replace('{' + key + '}', value)
    with _lock:
        sys.stderr.write(line + '\n')
        sys.stderr.flush()


class RcutilsLogger:

    def __init__(self, name):
        self.name = name
        self._once = set()
        self._skipped = set()
        self._last = {}

    def get_child(self, name):
        if not name:
            raise ValueError('Child logger name must not be empty.')
        return get_logger(f'{self.name}.{name}')

    def set_level(self, level):
        set_logger_level(self.name, level)

    def get_effective_level(self):
        return get_logger_effective_level(self.name)

    def is_enabled_for(self, severity):
        return LoggingSeverity(severity) >= self.get_effective_level()

    def log(self, message, severity, *, once=False, skip_first=False,
            throttle_duration_sec=None, throttle_time_source_type=None, **kwargs):
        severity = LoggingSeverity(severity)
        if not self.is_enabled_for(severity):
            return False
        frame = inspect.currentframe().f_back
        while frame is not None and frame.f_code.co_filename == __file__:
            frame = frame.f_back
        site = (frame.f_code.co_filename, frame.f_lineno) if frame else None
        if once:
            if site in self._once:
                return False
            self._once.add(site)
        if skip_first and site not in self._skipped:
            self._skipped.add(site)
            return False
        if throttle_duration_sec is not None:
            now = time.monotonic()
            last = self._last.get(site)
            if last is not None and now - last < throttle_duration_sec:
                return False
            self._last[site] = now
        _emit(severity, self.name, str(message), frame)
        return True

    def debug(self, message, **kwargs):
        return self.log(message, LoggingSeverity.DEBUG, **kwargs)

    def info(self, message, **kwargs):
        return self.log(message, LoggingSeverity.INFO, **kwargs)

    def warning(self, message, **kwargs):
        return self.log(message, LoggingSeverity.WARN, **kwargs)

    warn = warning

    def error(self, message, **kwargs):
        return self.log(message, LoggingSeverity.ERROR, **kwargs)

    def fatal(self, message, **kwargs):
        return self.log(message, LoggingSeverity.FATAL, **kwargs)
