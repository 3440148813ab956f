"""The executor contract, the local process-pool executor and the executor registry."""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import Any, Protocol, TypeVar, runtime_checkable

from mage_cli.errors import MageError
from mage_cli.registry import Registry

T = TypeVar("T")
R = TypeVar("R")


class ExecutorError(MageError):
    """Fanned-out work could not run: no cluster to reach, or a work item lost more often than retried."""


@runtime_checkable
class Executor(Protocol):
    """Maps a picklable module-level function over items; results in input order."""

    name: str
    jobs: int

    def map(self, fn: Callable[[T], R], items: Iterable[T], *, chunksize: int = 1) -> Iterator[R]:
        """fn(item) for every item, yielded in input order as they become ready."""
        ...

    def close(self) -> None:
        """Release what the executor holds (worker processes, a cluster connection it opened)."""
        ...

    def __enter__(self) -> "Executor": ...

    def __exit__(self, *exc: object) -> None: ...


class LocalExecutor:
    """A spawn-context process pool of `jobs` workers on this machine; one job runs in this process."""

    name = "local"

    def __init__(self, jobs: int = 1, address: str | None = None) -> None:
        check_executor(self.name, address)
        self.jobs = max(1, int(jobs))

    def map(self, fn: Callable[[T], R], items: Iterable[T], *, chunksize: int = 1) -> Iterator[R]:
        """fn over items, in a pool when there are several jobs and several items."""
        work: Sequence[T] = items if isinstance(items, Sequence) else list(items)
        if self.jobs <= 1 or len(work) <= 1:
            yield from map(fn, work)
            return
        with multiprocessing.get_context("spawn").Pool(min(self.jobs, len(work))) as pool:
            yield from pool.imap(fn, work, chunksize=max(1, chunksize))

    def close(self) -> None:
        """Nothing to release: each map owns its pool."""

    def __enter__(self) -> LocalExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


executors: Registry[Any] = Registry("executors")
executors.register("local", LocalExecutor)
executors.register("ray", "mage_cli.executor.ray_backend:RayExecutor")


def check_executor(name: str, address: str | None = None) -> None:
    """Refuse, before any work, an unknown executor ("did you mean"), one whose extra is not installed,
    or a cluster address given to an executor that takes none."""
    from mage_cli.extras import check_installed

    cls = executors.get(name)
    requires = tuple(getattr(cls, "requires", ()))
    if requires:
        check_installed(f"--executor {getattr(cls, 'name', name)}", *requires)
    if address and not getattr(cls, "takes_address", False):
        raise ExecutorError(f"--ray-address is only for --executor ray, not {getattr(cls, 'name', name)}",
                            where="--ray-address", fix="add --executor ray, or drop --ray-address")


def make_executor(name: str = "local", *, jobs: int = 1, address: str | None = None) -> Executor:
    """The executor called `name` ("did you mean" for unknown names), for `jobs` workers."""
    return executors.get(name)(jobs=jobs, address=address)
