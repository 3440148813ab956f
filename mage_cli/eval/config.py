"""What an evaluation run is: `EvalConfig`, and the options each built-in planner declares
(`OpenAIOptions`, `HFOptions`; random and oracle take none from the command line).

The planners' option classes live here rather than in their modules (`eval/openai_planner.py`,
`train/planner.py`) because the command line reads them when it starts, and those modules import the
simulator, the HTTP client and torch; each planner class names its options class (`Options`) and
the tests hold the two to the same parameter names.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional

from mage_cli.config import setting
from mage_cli.executor.config import ExecutorOptions
from mage_cli.library.config import parse_categories


def _bench_categories(value: str | None) -> tuple[str, ...]:
    # an eval of a library-only category would score nothing: refused like an unknown name
    return parse_categories(value, default=(), bench_only=True)


@dataclass(frozen=True)
class OpenAIOptions:
    """The `openai` planner's command-line options (`OpenAIPlanner(endpoint, model, ...)`)."""

    endpoint: str | None = setting(None, help="OpenAI-compatible base URL for --planner openai.")
    model: str | None = setting(None, names=("--model-name",), help="Model name for --planner openai.")

    def kwargs(self) -> dict[str, Any]:
        """The planner's keyword arguments: only those given (the planner's own defaults otherwise)."""
        return {k: v for k, v in (("endpoint", self.endpoint), ("model", self.model)) if v}


@dataclass(frozen=True)
class HFOptions:
    """The `hf` planner's command-line options (`HFPlanner(path, temperature, constrain, ...)`)."""

    path: Path | None = setting(None, names=("--model",), help="A checkpoint directory (the `hf` planner).")
    constrain: str = setting("state", help="hf planner decoding: none, grammar or state (see `mage train`).")
    temperature: float = setting(0.1, min=0.0, max=10.0, help="hf planner sampling temperature (0 = greedy).")
    threads: int = setting(0, min=0, help="hf planner: torch threads per worker (0 = the CPUs split over --jobs).")
    monitor: bool = setting(True, names=("--monitor/--no-monitor",),
                            help="hf planner: follow the plan while the state is as it predicts; ask the model "
                                 "only after a disturbance.")

    def kwargs(self, jobs: int) -> dict[str, Any]:
        """The planner's keyword arguments (in the order run.json has always recorded them)."""
        # one thread per core in all: torch threads of several workers oversubscribe a small CPU badly
        per_worker = self.threads if self.threads > 0 else max(1, (os.cpu_count() or 1) // max(1, jobs))
        return {"path": str(self.path) if self.path else None, "constrain": self.constrain,
                "temperature": self.temperature, "threads": per_worker, "monitor": self.monitor}


@dataclass(frozen=True)
class EvalConfig:
    """One `mage eval` run: which tracks, which planner (with its options), which bench, where to."""

    track: str = setting("all", help="grounding, open_loop, closed_loop, sequential, or all.")
    planner: str = setting("oracle", help="Planner name: random, oracle, or a plug-in.")
    bench: Path = setting(Path("build/mage-bench"), help="Built mage-bench folder (`mage bench build`).")
    bench_version: str | None = setting(None, help="The mage-bench version to check --bench as (default: what its "
                                                   "manifest.json says, else the current one), e.g. mage-bench-2.")
    out: Path | None = setting(None, help="Write records, summary.json and report.md here.")
    limit: int | None = setting(None, min=1, help="Only the first N queries per track.")
    categories: tuple[str, ...] = setting((), cli_type=Optional[str], cli_default=None, parse=_bench_categories,
                                          help="Comma-separated categories.")
    no_images: bool = setting(False, names=("--no-images",),
                              help="Never render observations (planners get the state as text).")
    images: Path | None = setting(None, help="Observation image cache (default OUT/observations, else "
                                             "BENCH/observations).")
    jobs: int = setting(1, min=1, help="Worker processes (appliances split between them; same records).")
    run: ExecutorOptions = setting(default_factory=ExecutorOptions)
    concurrency: int = setting(1, min=1, max=256, help="Queries in flight at once, in threads (planners that wait on "
                                                       "a server: openai); same records.")
    fresh: bool = setting(False, names=("--fresh",),
                          help="Discard the records of an earlier run in --out instead of resuming.")
    openai: OpenAIOptions = setting(default_factory=OpenAIOptions)
    hf: HFOptions = setting(default_factory=HFOptions)

    @classmethod
    def from_cli(cls, values: dict[str, Any]) -> "EvalConfig":
        """The config from command-line values: `--model DIR` alone means the checkpoint planner."""
        if values["hf"].path is not None and values.get("planner") == "oracle":
            values = {**values, "planner": "hf"}
        return cls(**values)

    def planner_options(self) -> dict[str, Any]:
        """The keyword arguments of the chosen planner: its declared options, none for the others."""
        if self.planner == "openai":
            return self.openai.kwargs()
        if self.planner == "hf":
            return self.hf.kwargs(self.jobs)
        return {}
