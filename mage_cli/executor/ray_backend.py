"""`--executor ray`: work items as Ray tasks on a cluster (or a local Ray runtime), results in order.

Items are grouped `chunksize` to a task. A task whose worker process or node dies is retried by Ray
(`retries` times, then the run stops with a one-line error; what was already written stays, so a
rerun resumes as with the local executor). Exceptions raised by the work itself are not retried: a
mage error comes back as itself, anything else as an `ExecutorError` naming its type. At most
`window` tasks are in flight, so a large build never holds every result in the object store at once.
Every node must have the same mage installed, and the output folder must be on storage that every
node sees (a shared file system), since workers write their files there.
"""

from __future__ import annotations

import logging
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from typing import Any, TypeVar

from mage_cli.errors import MageError
from mage_cli.executor.base import ExecutorError
from mage_cli.extras import requires_extra

T = TypeVar("T")
R = TypeVar("R")


def apply_chunk(fn: Callable[[T], R], chunk: list[T]) -> list[R]:
    """What one Ray task runs: fn over its items."""
    return [fn(item) for item in chunk]


class RayExecutor:
    """Connects to (or starts) a Ray runtime when created; `close` disconnects (and stops one it started)."""

    name = "ray"
    requires = ("ray",)  # the modules `check_executor` wants installed before any work
    takes_address = True

    def __init__(self, jobs: int = 1, address: str | None = None, *, retries: int = 3) -> None:
        with requires_extra("--executor ray"):
            import ray
        self._ray = ray
        self.jobs = max(1, int(jobs))
        self.retries = max(0, int(retries))
        self.address = address
        self._owned = not ray.is_initialized()  # a runtime someone else opened (a test's, a notebook's) stays
        if self._owned:
            self._connect(address)
        self._task = ray.remote(max_retries=self.retries, retry_exceptions=False)(apply_chunk)

    def _connect(self, address: str | None) -> None:
        options: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False,
                                   "logging_level": logging.WARNING}
        try:
            if address:
                self._ray.init(address=address, **options)
            else:
                self._ray.init(num_cpus=self.jobs, **options)
        except (ConnectionError, RuntimeError, ValueError) as err:
            where = address or "a local Ray runtime"
            raise ExecutorError(f"cannot reach the Ray cluster ({' '.join(str(err).split())[:160]})", where=where,
                                fix="start one with `ray start --head`, then pass --ray-address auto or "
                                    "HOST:PORT") from None

    @property
    def cpus(self) -> int:
        """The CPUs of the cluster (at least 1)."""
        return max(1, int(self._ray.cluster_resources().get("CPU", 1)))

    def map(self, fn: Callable[[T], R], items: Iterable[T], *, chunksize: int = 1) -> Iterator[R]:
        """fn over items as Ray tasks of `chunksize` items; yielded in input order."""
        size = max(1, int(chunksize))
        window = 2 * self.cpus
        fn_ref = self._ray.put(fn)
        pending: deque[Any] = deque()
        chunk: list[T] = []
        for item in items:
            chunk.append(item)
            if len(chunk) == size:
                pending.append(self._task.remote(fn_ref, chunk))
                chunk = []
                while len(pending) >= window:
                    yield from self._get(pending.popleft())
        if chunk:
            pending.append(self._task.remote(fn_ref, chunk))
        while pending:
            yield from self._get(pending.popleft())

    def _get(self, ref: Any) -> list[Any]:
        exceptions = self._ray.exceptions
        try:
            return self._ray.get(ref)
        except exceptions.RayTaskError as err:
            cause = getattr(err, "cause", None)
            if isinstance(cause, MageError):
                raise cause from None
            name = type(cause).__name__ if cause is not None else "error"
            raise ExecutorError(f"a work item failed on the Ray cluster ({name}: "
                                f"{' '.join(str(cause or err).split())[:160]})",
                                fix="rerun with --executor local --jobs 1 to see it here") from None
        except (exceptions.WorkerCrashedError, exceptions.NodeDiedError, exceptions.ObjectLostError,
                exceptions.RaySystemError) as err:
            raise ExecutorError(f"a work item lost its Ray worker {self.retries + 1} times "
                                f"({type(err).__name__})",
                                fix="rerun: finished work is kept and the run resumes") from None

    def close(self) -> None:
        """Disconnect from the cluster (stopping the local runtime this executor started)."""
        if self._owned and self._ray.is_initialized():
            self._ray.shutdown()
        self._owned = False

    def __enter__(self) -> RayExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
