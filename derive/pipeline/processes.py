"""Worker processes that never outlive their run and stop at once when it is interrupted.

Standard library only, so that a script (the sphere's sweep) can share it without importing
SymPy. Two things a plain :class:`~concurrent.futures.ProcessPoolExecutor` gets wrong here:

- ``Executor.map`` cancels its pending futures from the calling thread when an interrupt
  unwinds it. If the workers are then stopped, the pool's own thread may find them dead
  before it has seen the cancellations, and fails every pending future, the cancelled ones
  included: CPython 3.11 raises ``InvalidStateError`` in that thread, whose traceback then
  ends the run's output. :func:`in_order` waits on futures without cancelling any; the pool's
  thread alone cancels them, at :func:`stop`.
- A worker whose parent is killed (SIGKILL) would live on, holding the parent's inherited
  locks: :func:`die_with_parent` ends it with its parent.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor

#: prctl(2) option: the signal the kernel sends this process when its parent ends (Linux)
PR_SET_PDEATHSIG = 1


def die_with_parent(parent: int) -> None:
    """End this process when ``parent`` ends, however it ends (a SIGKILL included): the
    kernel sends SIGKILL on the parent's death (prctl PR_SET_PDEATHSIG, Linux), and a
    watchdog thread, for the platforms without it, exits once the parent is gone. A parent
    that died before this call is caught by the first look."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):  # pragma: no cover - not Linux
        pass
    if os.getppid() != parent:
        os._exit(1)

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, name="die-with-parent", daemon=True).start()


def start_worker(parent: int | None) -> None:
    """What every worker does first: it ends with ``parent`` (if given), and leaves an
    interrupt or a termination to its parent, which stops it."""
    if parent is not None:
        die_with_parent(parent)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def take_interrupts() -> None:
    """Let Ctrl-C (SIGINT) and SIGTERM reach this process whatever it inherited: a parent
    that ignores SIGINT (a shell's background job, a test runner) or blocks it passes that
    on through exec, and the run would then not stop. SIGINT raises KeyboardInterrupt; a
    handler already installed is kept."""
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT, signal.SIGTERM})
    if signal.getsignal(signal.SIGINT) in (signal.SIG_IGN, signal.SIG_DFL, None):
        signal.signal(signal.SIGINT, signal.default_int_handler)


@contextlib.contextmanager
def pool(workers: int, initializer: Callable[..., None] = start_worker,
         initargs: tuple | None = None) -> Iterator[ProcessPoolExecutor]:
    """A pool of ``workers`` forked processes, each started by ``initializer(*initargs)``
    (by default :func:`start_worker` with this process's id), stopped at once (:func:`stop`)
    if the block is left by an exception, an interrupt included; else shut down in order."""
    if initargs is None:
        initargs = (os.getpid(),)
    executor = ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork"),
                                   initializer=initializer, initargs=initargs)
    try:
        yield executor
    except BaseException:
        stop(executor)
        raise
    executor.shutdown(wait=True)


def stop(executor: ProcessPoolExecutor) -> None:
    """Terminate the workers without waiting for their tasks; the pool's own thread fails
    or cancels the futures left (none of them was cancelled by another thread)."""
    for process in list((getattr(executor, "_processes", None) or {}).values()):
        process.terminate()
    executor.shutdown(wait=False, cancel_futures=True)


def in_order(executor: ProcessPoolExecutor, fn: Callable, items: Iterable) -> list:
    """``fn`` of each item in the pool, the results in the items' order: ``Executor.map``
    without its cancellations on the way out (see the module's docstring)."""
    futures = [executor.submit(fn, item) for item in items]
    return [future.result() for future in futures]
