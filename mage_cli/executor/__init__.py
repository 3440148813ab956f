"""Where fanned-out work runs: an `Executor` maps a module-level function over work items, in order.

Every stage that fans out over appliances or queries (`mage library generate`, `mage dataset build`,
`mage observe`, `mage bench build`, `mage eval`) hands its items to one. `local` is a process pool on
this machine (today's `--jobs N`); `ray` sends the items to a Ray cluster as tasks (the `ray` extra).
Results always come back in input order, and each item is a pure function of its arguments, so the
outputs are byte-identical whichever executor ran them. Plug-ins register under the entry-point group
`mage.executors` (a class taking `jobs` and `address`).
"""

from __future__ import annotations

from mage_cli.executor.base import (Executor, ExecutorError, LocalExecutor, check_executor, executors,
                                    make_executor)
from mage_cli.executor.config import ExecutorOptions

__all__ = ["Executor", "ExecutorError", "ExecutorOptions", "LocalExecutor", "check_executor", "executors", "make_executor"]
