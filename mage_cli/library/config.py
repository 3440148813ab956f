"""What a library build is: `BuildConfig`, and the one parser of a `--categories` comma list.

Kept apart from `library/build.py` (which imports the generators and the manual writer) so that the
command line can read these declarations when it starts.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional

from mage_cli.config import setting
from mage_cli.errors import MageError, ResolveError
from mage_cli.executor.config import ExecutorOptions
from mage_cli.library.registry import ALL_CATEGORIES


def parse_categories(value: str | None, *, default: tuple[str, ...] = ALL_CATEGORIES,
                     bench_only: bool = False) -> tuple[str, ...]:
    """The categories a `--categories` comma list names, as registry keys (`washing-machine` is
    `washing_machine`); `default` when no list is given. An unknown name raises ResolveError with a
    "did you mean"; a list of only commas raises too (it would build or score nothing and say it
    succeeded); with `bench_only`, so does a library-only category (it has no mage-bench items)."""
    if value is None:
        return default
    from mage_cli.library.registry import BENCHMARK_CATEGORIES, category_module

    names = tuple(v.strip().lower().replace("-", "_").replace(" ", "_") for v in value.split(",") if v.strip())
    if not names:
        raise ResolveError("--categories names no category", where="--categories", fix="see `mage library categories`")
    for name in names:
        category_module(name)  # unknown names raise with "did you mean"
        if bench_only and name not in BENCHMARK_CATEGORIES:  # an eval of it would score nothing
            raise MageError(f"{name!r} has no mage-bench items", where="--categories",
                            fix=f"choose from the benchmark categories: {', '.join(BENCHMARK_CATEGORIES)}")
    return names


def cpu_jobs(jobs: int) -> int:
    """`--jobs 0` means one worker process per CPU."""
    return jobs or os.cpu_count() or 1


@dataclass(frozen=True)
class BuildConfig:
    """What to build: `count` instances over `categories` from `seed`, with or without manuals."""

    out: Path = setting(names=("--out", "-o"), help="Library folder to write (resumes if it exists).")
    count: int = setting(2120, min=1,
                         help="Number of instances (the paper: 2,120), spread evenly over the categories.")
    seed: int = setting(0, help="Library seed; same seed, same bytes.")
    categories: tuple[str, ...] = setting(ALL_CATEGORIES, cli_type=Optional[str], cli_default=None,
                                          parse=parse_categories, help="Comma-separated subset of categories.")
    manuals: bool = setting(True, names=("--manuals/--no-manuals",), help="Render the PDF manual and pages.")
    images: bool = setting(True, names=("--images/--no-images",), help="Render PNG page images.")
    jobs: int = setting(1, cli_default=0, min=0, parse=cpu_jobs, help="Worker processes (0: the CPU count).")
    # where the instances are built (not part of the content: any executor gives the same bytes)
    run: ExecutorOptions = setting(default_factory=ExecutorOptions, compare=False)
    # render the canonical views and write exact part boxes (needs pybullet)
    boxes: bool = setting(False, names=("--boxes/--no-boxes",),
                          help="Render views and write exact part boxes (pybullet).")
    # "train": leave out the held-out benchmark instances (variants.first_index)
    split: str = setting("all", help="all: from index 0 (a benchmark category's first instances are its held-out "
                                     "bench ones); train: leave those out, so a small library trains on every "
                                     "category.")

    def identity(self) -> dict[str, Any]:
        """The fields that define the library's content (resuming requires them to match)."""
        out: dict[str, Any] = {"count": self.count, "seed": self.seed, "categories": list(self.categories),
                               "manuals": self.manuals, "images": self.images, "boxes": self.boxes}
        if self.split != "all":  # absent by default, so libraries built before the option still resume
            out["split"] = self.split
        return out
