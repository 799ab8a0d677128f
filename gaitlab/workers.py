"""Worker processes that start under every launcher and fail the job, never hang, when they cannot.

Two traps sit under a Hydra launcher. joblib's loky workers set the process-wide start method
to ``loky``; a ``spawn`` or ``forkserver`` child replays its parent's start method while it
starts and the standard library cannot find that one, so the child dies. And
``multiprocessing.Pool`` replaces a dead worker for ever, so a pool that cannot start loops
instead of failing. :func:`worker_context` resets a start method the standard library does not
know; :func:`map_in_workers` runs on ``concurrent.futures``, whose pool breaks (and raises) when a
worker dies, and carries an initializer's exception to the caller with its text.
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import FIRST_EXCEPTION, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from multiprocessing.context import BaseContext
from typing import Any, Callable, Iterable, Iterator, Optional

STANDARD_START_METHODS = ("fork", "spawn", "forkserver")


class WorkerError(RuntimeError):
    """A worker process could not start, or died; the message says why and which setting avoids it."""


def worker_context(method: str) -> BaseContext:
    """The standard-library context ``method``, after resetting a process-wide start method the
    standard library cannot find in a child (loky's, inside a joblib job)."""
    if method not in STANDARD_START_METHODS:
        raise ValueError(f"start method {method!r}: choose one of {', '.join(STANDARD_START_METHODS)}")
    current = multiprocessing.get_start_method(allow_none=True)
    if current is not None and current not in STANDARD_START_METHODS:
        multiprocessing.set_start_method(method, force=True)
    return multiprocessing.get_context(method)


class _StartFailure:
    """What a worker's initializer raised, kept to be raised by its first task."""

    error: Optional[BaseException] = None


def _guarded_init(initializer: Callable[..., None], *initargs: Any) -> None:
    # An exception escaping the initializer would kill the worker with its text lost in the child's
    # stderr; kept, the first task raises it and the caller sees it.
    try:
        initializer(*initargs)
    except Exception as error:  # noqa: BLE001 - re-raised by _guarded_call
        _StartFailure.error = error


def _guarded_call(function: Callable[[Any], Any], item: Any) -> Any:
    if _StartFailure.error is not None:
        raise _StartFailure.error
    return function(item)


def map_in_workers(
    function: Callable[[Any], Any],
    items: Iterable[Any],
    n_workers: int,
    initializer: Callable[..., None],
    initargs: tuple = (),
    what: str = "worker",
    fix: str = "",
    start_method: str = "forkserver",
) -> Iterator[Any]:
    """Yield ``function(item)`` for every item, in completion order, from ``n_workers`` processes
    that each ran ``initializer(*initargs)`` once. An exception in the initializer or a task is
    raised here as it was (``ValueError``s, config errors among them, unchanged; anything else as
    a :class:`WorkerError` naming ``what`` and ``fix``), and so is a worker that dies."""
    context = worker_context(start_method)
    pool = ProcessPoolExecutor(n_workers, mp_context=context, initializer=_guarded_init,
                               initargs=(initializer, *initargs))
    try:
        pending = {pool.submit(_guarded_call, function, item) for item in items}
        while pending:
            finished, pending = wait(pending, return_when=FIRST_EXCEPTION)
            for future in finished:
                yield _result(future, what, fix)
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _result(future: Any, what: str, fix: str) -> Any:
    hint = f"; {fix}" if fix else ""
    try:
        return future.result()
    except BrokenProcessPool as error:
        raise WorkerError(f"{what}: a worker process died ({error}){hint}") from error
    except ValueError:
        raise
    except Exception as error:
        raise WorkerError(f"{what}: {type(error).__name__}: {error}{hint}") from error
