"""When Python's cyclic garbage collector may run: not inside a flight's steps.

A full (generation-2) collection traverses every object the process tracks. In a process that has planned a
flight, or flown a campaign's cases, one takes 20-26 ms on the 2-core development machine (fifty spline guidance
steps), and it comes about once per flight, in whatever step the allocation count crosses its threshold
(``scripts/bench_guidance_profiles.py``, "largest in one flight"). Reference counting frees everything that is not
in a reference cycle either way, so these measures change when memory is reclaimed, never a number:

* :func:`collector_paused`: the plain loop flies with automatic collection off and restores it after; the few
  cycles a flight makes are collected after it.
* :func:`freeze_startup_objects`: a node, once constructed, moves every object made so far (modules, the vehicle's
  tables, the guidance model, the corridor) to the permanent generation (``gc.freeze``), so the collections of its
  run traverse only what the run made since.
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["collector_paused", "freeze_startup_objects"]


@contextmanager
def collector_paused() -> Iterator[None]:
    """Automatic garbage collection off for the block, then as it was (also after an exception)."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def freeze_startup_objects() -> None:
    """Collect what startup left unreachable, then exempt every remaining object from later collections."""
    gc.collect()
    gc.freeze()
