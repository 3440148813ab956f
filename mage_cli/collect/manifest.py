"""The manifest of a collection folder (`manifest.jsonl`): one line per document kept or dropped, and why.

Lines are appended and flushed one at a time (fsync'd), so a run killed midway leaves every finished
decision on disk; a torn last line (kill -9 in the middle of a write) is ignored on reading, and the next
run decides that document again.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

from mage_cli.errors import RecordError
from mage_cli.schemas import check_version, iter_errors

MANIFEST_NAME = "manifest.jsonl"
SCHEMA_VERSION = 1


def manifest_record(**fields: Any) -> dict[str, Any]:
    """A manifest line with its schema_version, empty fields left out, checked against the schema."""
    record = {"schema_version": SCHEMA_VERSION, **{k: v for k, v in fields.items() if v is not None}}
    problems = list(iter_errors("collect_manifest", record))
    if problems:
        path, message = problems[0]
        raise RecordError(f"manifest record is not valid: {message}", where=".".join(map(str, path)) or "record",
                          fix="report this as a bug in mage collect")
    return record


def read_manifest(path: Path) -> Iterator[dict[str, Any]]:
    """The records of a manifest, oldest first; a torn (unterminated, unparsable) last line is skipped."""
    if not path.exists():
        return
    lines = path.read_bytes().split(b"\n")
    for number, raw in enumerate(lines, 1):
        if not raw.strip():
            continue
        try:
            record = json.loads(raw)
        except ValueError:
            if number == len(lines):  # the last line has no newline: a write cut short by a kill
                return
            raise RecordError(f"line {number} is not JSON", where=f"{path}:{number}",
                              fix="remove the line (the document is decided again on the next run)") from None
        check_version("collect_manifest", record, f"{path}:{number}")
        yield record


def append_record(path: Path, record: dict[str, Any]) -> None:
    """Append one record as a line, flushed and fsync'd; a torn last line left by a kill is cut off first."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.exists() and path.stat().st_size:
        with path.open("rb") as handle:
            handle.seek(-1, os.SEEK_END)
            torn = handle.read(1) != b"\n"
        if torn:
            data = path.read_bytes()
            with path.open("r+b") as handle:
                handle.truncate(data.rfind(b"\n") + 1)
    with path.open("ab") as handle:
        handle.write((json.dumps(record, ensure_ascii=False, sort_keys=False) + "\n").encode("utf-8"))
        handle.flush()
        os.fsync(handle.fileno())


@dataclass
class ManifestState:
    """What earlier runs decided: the last record per (source, sha256, options) and the kept manuals by sha256."""

    decided: dict[tuple[str, str, str], dict[str, Any]] = field(default_factory=dict)
    kept: dict[str, dict[str, Any]] = field(default_factory=dict)  # sha256 -> record
    sources: dict[str, dict[str, Any]] = field(default_factory=dict)  # source -> last record

    @classmethod
    def load(cls, path: Path) -> "ManifestState":
        """The state of the manifest at `path` (empty when it does not exist)."""
        state = cls()
        for record in read_manifest(path):
            state.note(record)
        return state

    def note(self, record: dict[str, Any]) -> None:
        """Take a new record into account."""
        self.sources[record["source"]] = record
        sha = record.get("sha256")
        if sha:
            self.decided[(record["source"], sha, record.get("options", ""))] = record
            if record["status"] == "kept":
                self.kept.setdefault(sha, record)
