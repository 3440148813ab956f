"""The review history beside the output: `VERIFIED.yaml.history.jsonl`, so a session can be resumed.

Line 1 is a header naming the draft and the sha256 of its bytes; every further line is one change record
(`changes.py`), oldest first. The file is rewritten atomically after every change and undo, so it always
holds exactly the undo stack, and a session stopped at any moment resumes where it was.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from mage_cli.errors import RecordError, ReviewError
from mage_cli.fileio import read_jsonl, write_jsonl
from mage_cli.review.changes import Change

HISTORY_VERSION = 1
HEADER_KEY = "mage_review_history"


def history_path(out: Path) -> Path:
    """Where the history of a review writing `out` lives."""
    return out.with_name(out.name + ".history.jsonl")


def header(draft: Path, sha256: str) -> dict[str, Any]:
    """The history's first line for a draft."""
    return {HEADER_KEY: HISTORY_VERSION, "draft": str(draft), "draft_sha256": sha256}


def write_history(path: Path, head: dict[str, Any], changes: list[Change]) -> None:
    """Replace the history file with the header and `changes`."""
    write_jsonl(path, [head, *changes])


def read_history(path: Path, sha256: str) -> list[Change]:
    """The changes of a history made on the draft whose bytes hash to `sha256`; ReviewError when the file
    is not a review history or was made on another draft (or another version of it)."""
    fresh = "pass --fresh to start the review over (the history is replaced), or another --out"
    try:
        records = list(read_jsonl(path))
    except RecordError as err:
        raise ReviewError(f"the review history cannot be read: {err.message}", where=err.where, fix=fresh) from None
    if not records or records[0].get(HEADER_KEY) != HISTORY_VERSION:
        raise ReviewError("is not a review history (mage review writes one beside its --out)", where=str(path), fix=fresh)
    if records[0].get("draft_sha256") != sha256:
        raise ReviewError(f"the history was made on another version of the draft ({records[0].get('draft')})",
                          where=str(path), fix=fresh)
    changes = records[1:]
    for number, change in enumerate(changes, start=2):
        if not isinstance(change.get("op"), str):
            raise ReviewError("a line of the history is not a change", where=f"{path}:{number}", fix=fresh)
    return changes
