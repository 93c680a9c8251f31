"""Where the cases fly: this process, local worker processes, or a Dask distributed cluster.

Every backend yields ``(row, trajectory)`` per case as cases finish, in any order; the table is
sorted by case id afterwards, so the result does not depend on the backend or the order.

* ``jobs == 1``: in this process (no pool).
* ``jobs > 1``: a ``multiprocessing`` pool (fork); workers ignore Ctrl-C and die quietly on SIGTERM, the
  parent terminates them on an interrupt (Ctrl-C or SIGTERM), so no process is left.
* ``scheduler``: ``distributed.Client(address)``; the context is scattered once to every worker;
  a worker that dies has its cases run again by the scheduler (its ``allowed-failures``).
  No home-made distributed layer: for a Slurm/PBS cluster start the scheduler and workers with
  dask-jobqueue and pass its address (docs/campaigns.md).
"""

from __future__ import annotations

import multiprocessing
import signal
from typing import Iterable, Iterator

from .cases import Case
from .flight import CampaignContext, fly_case

__all__ = ["run_cases"]

_WORKER_CONTEXT: CampaignContext | None = None


def _init_worker(context: CampaignContext) -> None:
    global _WORKER_CONTEXT
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C and ends the pool
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # the pool ends a worker with SIGTERM: quietly, not the CLI's way
    _WORKER_CONTEXT = context


def _fly_in_worker(case: Case):
    return fly_case(_WORKER_CONTEXT, case)


def _local_pool(context: CampaignContext, cases: list[Case], jobs: int) -> Iterator:
    pool = multiprocessing.get_context("fork").Pool(jobs, _init_worker, (context,))
    try:
        yield from pool.imap_unordered(_fly_in_worker, cases, chunksize=1)
        pool.close()
    except BaseException:
        pool.terminate()
        raise
    finally:
        pool.join()


def _dask(context: CampaignContext, cases: list[Case], address: str) -> Iterator:
    from distributed import Client, as_completed

    with Client(address) as client:
        shared = client.scatter(context, broadcast=True)
        futures = client.map(
            fly_case,
            [shared] * len(cases),
            cases,
            pure=False,
            key=[f"reentry-case-{c.case_id}-{c.seed}" for c in cases],
        )
        try:
            for future in as_completed(futures):
                yield future.result()
        except BaseException:
            client.cancel(futures)
            raise


def run_cases(context: CampaignContext, cases: list[Case], jobs: int = 1, scheduler: str | None = None) -> Iterable:
    """``(row, trajectory)`` of every case, as they finish."""
    if not cases:
        return iter(())
    if scheduler:
        return _dask(context, cases, scheduler)
    if jobs > 1:
        return _local_pool(context, cases, min(jobs, len(cases)))
    return (fly_case(context, c) for c in cases)
