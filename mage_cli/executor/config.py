"""The command-line options that choose an executor (`--executor`, `--ray-address`), shared by the
commands that fan out. Kept free of imports so the command line reads it when it starts."""

from __future__ import annotations

from dataclasses import dataclass

from mage_cli.config import setting


@dataclass(frozen=True)
class ExecutorOptions:
    """Which executor runs the fanned-out work, and for `ray`, which cluster."""

    executor: str = setting("local", help="Where the work runs: local (a process pool of --jobs workers) or "
                                          "ray (a Ray cluster; pip install 'mage-cli[ray]').")
    ray_address: str | None = setting(None, help="--executor ray: the cluster (auto, or ray://HOST:PORT, or "
                                                 "HOST:PORT); default: a local Ray runtime of --jobs CPUs.")
