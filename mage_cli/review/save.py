"""Saving a review: the verified HAG (or the draft still to finish) written atomically, its files found.

A HAG names its manual, page images, page texts and drawn page boxes' images relative to itself, so a
document saved into another folder than the draft's has those paths rewritten to lead to the same files.
A document that fails validation is not written: the ReviewError carries the first problem.
"""

from __future__ import annotations

import copy
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from mage_cli.errors import ReviewError
from mage_cli.hag.io import save_hag
from mage_cli.review.outcome import Outcome


@dataclass(frozen=True)
class Saved:
    """What a save wrote: the path, whether it is a finished HAG, and why not."""

    path: Path
    finished: bool
    reasons: tuple[str, ...]

    def summary(self) -> str:
        """One line for the reviewer."""
        if self.finished:
            return f"saved the verified HAG to {self.path}"
        return f"saved to {self.path}, still a draft: {'; '.join(self.reasons)}"


def _moved(name: Any, source: Path, target: Path) -> Any:
    """A relative path written in a file in `source`, rewritten for a file in `target` (others as they are)."""
    if not isinstance(name, str) or not name or os.path.isabs(name) or "://" in name:
        return name
    if not (source / name).exists():  # not a file of the draft's (e.g. a render's image name): left alone
        return name
    return Path(os.path.relpath(source / name, target)).as_posix()


def relocate(data: dict[str, Any], source: Path, target: Path) -> dict[str, Any]:
    """A copy of `data` whose file paths lead from folder `target` to the files they led to from `source`."""
    if source.resolve() == target.resolve():
        return data
    out = copy.deepcopy(data)
    document = out.get("document") or {}
    if "file" in document:
        document["file"] = _moved(document["file"], source, target)
    for page in out.get("pages") or ():
        for field in ("file", "text_file"):
            if field in page:
                page[field] = _moved(page[field], source, target)
    for part in out.get("parts") or ():
        for entry in (part.get("boxes") or {}).values():
            if isinstance(entry, dict) and "image" in entry:
                entry["image"] = _moved(entry["image"], source, target)
    return out


def save_outcome(result: Outcome, out: Path, source: Path) -> Saved:
    """Write `result.data` to `out` (atomically; paths relocated from the draft's folder `source`); ReviewError
    naming the first problem when it does not validate."""
    if result.problems:
        more = f" (and {len(result.problems) - 1} more)" if len(result.problems) > 1 else ""
        raise ReviewError(f"not saved: {result.problems[0]}{more}", where=str(out),
                          fix="fix the problems the page lists (or undo the change that made them), then save")
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        save_hag(relocate(result.data, source, out.parent), out)
    except OSError as err:
        raise ReviewError(f"cannot be written ({err.strerror})", where=str(out), fix="pass --out a writable path") from None
    return Saved(out, result.finished, result.reasons)
