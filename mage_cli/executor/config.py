"""The command-line options that choose an executor (`--executor`, `--ray-address`), shared by the
commands that fan out. Kept free of imports so the command line reads it when it starts."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from mage_cli.config import setting

if TYPE_CHECKING:
    from mage_cli.executor.base import Executor


@dataclass(frozen=True)
class ExecutorOptions:
    """Which executor runs the fanned-out work, and for `ray`, which cluster."""

    executor: str = setting("local", help="Where the work runs: local (a process pool of --jobs workers) or "
                                          "ray (a Ray cluster; pip install 'mage-cli[ray]').")
    ray_address: str | None = setting(None, help="--executor ray: the cluster (auto, or ray://HOST:PORT, or "
                                                 "HOST:PORT); default: a local Ray runtime of --jobs CPUs.")

    def check(self) -> None:
        """Refuse these options before any work (see `check_executor`)."""
        from mage_cli.executor.base import check_executor

        check_executor(self.executor, self.ray_address)

    def is_local(self) -> bool:
        """Whether they name the local process pool."""
        from mage_cli.executor.base import LocalExecutor, executors

        return executors.get(self.executor) is LocalExecutor

    def open(self, jobs: int) -> "Executor":
        """The executor they name, for `jobs` workers; use it as a context manager to close it."""
        from mage_cli.executor.base import make_executor

        return make_executor(self.executor, jobs=jobs, address=self.ray_address)
