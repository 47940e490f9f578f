"""Worker pools stopped by an interrupt: at once, and with nothing raised in the pool's own
thread (whose traceback would end the run's output after its one line)."""

from __future__ import annotations

import os
import signal
import threading
import time
from concurrent.futures import ProcessPoolExecutor

import pytest

from derive.pipeline import processes


def _slow(x: int) -> int:
    time.sleep(30)
    return x


def _interrupted_run(monkeypatch, run) -> tuple[list[str], list]:
    """``run(pool)`` on two workers with many pending tasks, interrupted after 0.3 s. The
    pool's thread is given time to see the dead workers before the shutdown reaches it (the
    window a loaded machine opens by chance). Returns what was raised in other threads and
    the workers."""
    raised: list[str] = []
    manager = None
    monkeypatch.setattr(threading, "excepthook", lambda a: raised.append(a.exc_type.__name__))
    shutdown = ProcessPoolExecutor.shutdown

    def late_shutdown(self, *args, **kwargs):
        time.sleep(0.3)
        return shutdown(self, *args, **kwargs)

    monkeypatch.setattr(ProcessPoolExecutor, "shutdown", late_shutdown)
    workers = []
    stop = processes.stop

    def stop_seen(executor):
        workers.extend(executor._processes.values())
        stop(executor)

    monkeypatch.setattr(processes, "stop", stop_seen)
    # a real SIGINT (a blocked wait is woken by it), raised as KeyboardInterrupt here
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    try:
        with pytest.raises(KeyboardInterrupt):
            with processes.pool(2) as pool:
                pool.submit(os.getpid).result()  # the pool's thread exists
                manager = pool._executor_manager_thread
                timer.start()
                run(pool)
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    manager.join(30)
    assert not manager.is_alive()
    return raised, workers


def test_an_interrupt_stops_the_workers_and_raises_nothing_in_the_pools_thread(monkeypatch):
    raised, workers = _interrupted_run(
        monkeypatch, lambda pool: processes.in_order(pool, _slow, range(50)))
    assert raised == []
    assert len(workers) == 2
    for worker in workers:
        worker.join(5)
        assert worker.exitcode is not None and worker.exitcode < 0  # terminated, not done


def test_the_race_the_pool_avoids_is_real(monkeypatch):
    """The same interrupt through ``Executor.map``, which cancels its futures from this
    thread on the way out: the pool's thread then fails a cancelled future (CPython 3.11).
    Should a later Python stop raising there, this test says so and ``in_order`` may go."""
    raised, _ = _interrupted_run(monkeypatch, lambda pool: list(pool.map(_slow, range(50))))
    assert raised == ["InvalidStateError"]


def test_results_come_in_the_items_order():
    with processes.pool(2) as pool:
        assert processes.in_order(pool, abs, [-3, 2, -1, 0]) == [3, 2, 1, 0]
