"""JSONL records in and out: schema-checked reading with `file:line` errors, atomic writing."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any, Iterable, Iterator, TextIO

from mage_cli.errors import MageError
from mage_cli.hag.io import write_text_atomic
from mage_cli.schemas import SUPPORTED_VERSIONS, iter_errors


class RecordError(MageError):
    """A JSONL input line is not a valid record."""


def read_records(stream: TextIO, source: str, schema: str) -> Iterator[dict[str, Any]]:
    """Records of a JSONL stream, each checked against `schema`; errors name `source:line`."""
    expected = SUPPORTED_VERSIONS[schema]
    for number, line in enumerate(stream, start=1):
        if not line.strip():
            continue
        where = f"{source}:{number}"
        try:
            record = json.loads(line)
        except json.JSONDecodeError as err:
            raise RecordError(f"not JSON ({err.msg})", where=where, fix="give one JSON object per line") from None
        if not isinstance(record, dict) or record.get("schema_version") != expected:
            found = record.get("schema_version") if isinstance(record, dict) else None
            raise RecordError(f"schema_version {found!r} is not a {schema} record version this mage reads ({expected})",
                              where=where, fix=f"regenerate the file with this mage, or pass {schema} records")
        for path, message in iter_errors(schema, record):
            raise RecordError(message, where=where, fix=f"see schemas/{schema}.schema.json")
        yield record


def read_record_file(path: str, schema: str) -> list[dict[str, Any]]:
    """All records of a JSONL file (`-` for stdin)."""
    try:
        if path == "-":
            if sys.stdin is None or sys.stdin.closed:
                raise RecordError("stdin is closed", where="<stdin>", fix=f"pass a {schema} JSONL file")
            return list(read_records(sys.stdin, "<stdin>", schema))
        file = Path(path)
        if not file.exists():
            raise RecordError("no such file", where=path, fix="check the path")
        if file.is_dir():
            raise RecordError(f"is a folder; a {schema} JSONL file is expected", where=path, fix="pass a JSONL file")
        with file.open(encoding="utf-8") as handle:
            return list(read_records(handle, path, schema))
    except UnicodeDecodeError:
        raise RecordError("not UTF-8 text", where="<stdin>" if path == "-" else path,
                          fix=f"pass {schema} records as UTF-8 JSONL") from None


def dumps(record: dict[str, Any]) -> str:
    """One canonical JSON line (stable key order as built, UTF-8)."""
    return json.dumps(record, ensure_ascii=False, separators=(", ", ": "))


def write_records(records: Iterable[dict[str, Any]], out: Path | None) -> int:
    """Write records as JSONL to `out` atomically, or to stdout; returns the count."""
    text = "".join(dumps(r) + "\n" for r in records)
    if out is None:
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        write_text_atomic(out, text)
    return text.count("\n")
