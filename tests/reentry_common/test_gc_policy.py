"""The garbage-collection policy: no automatic collection inside a flight's steps, startup objects frozen in nodes.

The independent witness is CPython's own ``gc.callbacks``, called at the start and end of every collection.
"""

import gc

import pytest

from reentry_common.gc_policy import collector_paused, freeze_startup_objects


@pytest.fixture
def collections():
    """The generations of the collections that start while the test runs; every gc setting restored after."""
    seen: list[int] = []

    def record(phase, info):
        if phase == "start":
            seen.append(info["generation"])

    thresholds, enabled = gc.get_threshold(), gc.isenabled()
    gc.callbacks.append(record)
    try:
        yield seen
    finally:
        gc.callbacks.remove(record)
        gc.set_threshold(*thresholds)
        gc.unfreeze()
        gc.enable() if enabled else gc.disable()


def _make_cycles(count: int) -> None:
    for _ in range(count):
        a: list = []
        a.append(a)


def test_the_collector_is_paused_in_the_block_and_restored_after_it_even_on_an_error(collections):
    """Inside the block no collection starts however many cyclic objects are made (threshold 10: outside it one
    starts every few allocations); after it, even when the block raised, collection is enabled again, and a
    collector that was off before stays off."""
    gc.enable()
    gc.set_threshold(10)
    with collector_paused():
        collections.clear()
        assert not gc.isenabled()
        _make_cycles(5000)
        assert collections == []
    assert gc.isenabled()
    _make_cycles(5000)
    assert collections  # enabled again: collections start
    with pytest.raises(RuntimeError), collector_paused():
        raise RuntimeError("in the block")
    assert gc.isenabled()
    gc.disable()
    with collector_paused():
        pass
    assert not gc.isenabled()


def test_a_flight_of_the_plain_loop_runs_no_collection_in_its_steps(collections):
    """The direct loop flies with the collector paused: with a threshold that would start a collection every 10
    allocations, the IXV flight's steps after the first (to 120 s) start none (``stop_when`` runs after each
    step, in the flight); the collector is enabled again after the flight."""
    from pathlib import Path

    from reentry_sil.runs.direct_loop import FlightSetup, fly_closed_loop

    setup = FlightSetup.from_files(Path(__file__).resolve().parents[2] / "scenarios" / "ixv_nominal.yaml")
    in_steps: list[list[int]] = []

    def stop_when(point, out):
        if not in_steps:
            collections.clear()
        in_steps.append(list(collections))
        return point.time_s >= 120.0

    gc.enable()
    gc.set_threshold(10)
    result = fly_closed_loop(setup, pre_entry_bank_rad=0.5, stop_when=stop_when)
    assert result.stop_reason == "window_end" and len(in_steps) >= 120
    assert in_steps[-1] == []
    assert gc.isenabled()
    _make_cycles(100)
    assert collections  # and collects again


def test_frozen_startup_objects_are_left_out_of_later_collections(collections):
    """After the freeze every object alive is in the permanent generation (``gc.get_freeze_count``), and a
    full collection finds nothing of them to traverse: the objects tracked in generations 0-2 are only those
    made after it."""
    keep = [[i] for i in range(20000)]  # startup objects of a node: tracked, alive
    freeze_startup_objects()
    assert gc.get_freeze_count() >= len(keep)
    made_after = [[i] for i in range(10)]
    tracked = gc.get_objects()
    assert not any(x is keep[0] or x is keep[-1] for x in tracked)
    assert any(x is made_after[0] for x in tracked)
