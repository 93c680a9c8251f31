"""Fixtures for the rclpy_compat tests: a fresh context per test, on its own domain id."""
import itertools
import os

import pytest

from rclpy_compat.context import Context

_domains = itertools.count(100 + os.getpid() % 50 * 2)


@pytest.fixture
def make_context(monkeypatch):
    """make_context(args=None) -> an initialized in-process Context on an unused domain id."""
    monkeypatch.delenv('RMW_IMPLEMENTATION', raising=False)
    monkeypatch.delenv('ROS_DOMAIN_ID', raising=False)
    made = []

    def make(args=None):
        context = Context()
        context.init(['test'] + list(args or []), domain_id=next(_domains))
        made.append(context)
        return context

    yield make
    for context in made:
        context.try_shutdown()


@pytest.fixture
def context(make_context):
    return make_context()
