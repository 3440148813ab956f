"""Schema-checked JSONL records: `file:line` errors for lines that are not records of the expected kind.

Parsing, serialisation and atomic writing are `mage_cli.fileio`'s; this module adds the record schemas.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any, Iterable, Iterator, TextIO

from mage_cli.errors import RecordError
from mage_cli.fileio import iter_jsonl, json_line, jsonl_text, write_text_atomic
from mage_cli.schemas import SUPPORTED_VERSIONS, iter_errors

__all__ = ["RecordError", "dumps", "read_record_file", "read_records", "write_records"]

dumps = json_line  # the canonical record line; kept under its old name for the record writers


def read_records(stream: Iterable[str | bytes] | TextIO, source: str, schema: str) -> Iterator[dict[str, Any]]:
    """Records of a JSONL stream, each checked against `schema`; errors name `source:line`."""
    expected = SUPPORTED_VERSIONS[schema]
    for number, record in iter_jsonl(stream, source):
        where = f"{source}:{number}"
        if record.get("schema_version") != expected:
            raise RecordError(f"schema_version {record.get('schema_version')!r} is not a {schema} record version "
                              f"this mage reads ({expected})",
                              where=where, fix=f"regenerate the file with this mage, or pass {schema} records")
        for path, message in iter_errors(schema, record):
            raise RecordError(message, where=where, fix=f"see schemas/{schema}.schema.json")
        yield record


def read_record_file(path: str, schema: str) -> list[dict[str, Any]]:
    """All records of a JSONL file (`-` for stdin)."""
    if path == "-":
        if sys.stdin is None or sys.stdin.closed:
            raise RecordError("stdin is closed", where="<stdin>", fix=f"pass a {schema} JSONL file")
        # stdin's bytes, where it has them, so a non-UTF-8 line is named by its number
        return list(read_records(getattr(sys.stdin, "buffer", sys.stdin), "<stdin>", schema))
    file = Path(path)
    if not file.exists():
        raise RecordError("no such file", where=path, fix="check the path")
    if file.is_dir():
        raise RecordError(f"is a folder; a {schema} JSONL file is expected", where=path, fix="pass a JSONL file")
    with file.open("rb") as handle:  # bytes: each line is decoded on its own, so a bad one is named
        return list(read_records(handle, path, schema))


def write_records(records: Iterable[dict[str, Any]], out: Path | None) -> int:
    """Write records as JSONL to `out` atomically, or to stdout; returns the count."""
    text = jsonl_text(records)
    if out is None:
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        write_text_atomic(out, text)
    return text.count("\n")
