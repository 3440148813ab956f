"""The collection manifest: append-only JSONL, torn last lines, schema versions."""

from __future__ import annotations

import json

import pytest

from mage_cli.collect.manifest import ManifestState, append_record, manifest_record, read_manifest
from mage_cli.errors import RecordError, SchemaVersionError

SHA = "0" * 64


def _kept(source: str = "a.pdf") -> dict:
    return manifest_record(source=source, sha256=SHA, kind="pdf", status="kept", reason="kept", manual="x_00000000",
                           page_count=3, pages_kept=3, options="0123456789abcdef")


def test_records_round_trip_and_the_state_knows_what_was_decided(tmp_path) -> None:
    path = tmp_path / "manifest.jsonl"
    append_record(path, _kept())
    append_record(path, manifest_record(source="b.pdf", status="dropped", reason="encrypted", message="b.pdf: encrypted"))
    records = list(read_manifest(path))
    assert [r["status"] for r in records] == ["kept", "dropped"]
    state = ManifestState.load(path)
    assert state.kept[SHA]["manual"] == "x_00000000"
    assert state.decided[("a.pdf", SHA, "0123456789abcdef")]["manual"] == "x_00000000"
    assert state.sources["b.pdf"]["reason"] == "encrypted"


def test_a_torn_last_line_is_ignored_then_cut_before_the_next_append(tmp_path) -> None:
    path = tmp_path / "manifest.jsonl"
    append_record(path, _kept())
    with path.open("ab") as handle:
        handle.write(b'{"schema_version": 1, "source": "c.pdf", "sta')  # kill -9 mid-write
    assert len(list(read_manifest(path))) == 1
    append_record(path, _kept("d.pdf"))
    lines = path.read_text().splitlines()
    assert [json.loads(line)["source"] for line in lines] == ["a.pdf", "d.pdf"]


def test_a_broken_line_in_the_middle_names_the_line(tmp_path) -> None:
    path = tmp_path / "manifest.jsonl"
    path.write_text('not json\n' + json.dumps(_kept()) + "\n")
    with pytest.raises(RecordError, match="line 1 is not JSON"):
        list(read_manifest(path))


def test_unknown_schema_versions_and_invalid_records_are_refused(tmp_path) -> None:
    path = tmp_path / "manifest.jsonl"
    path.write_text(json.dumps({**_kept(), "schema_version": 9}) + "\n")
    with pytest.raises(SchemaVersionError, match="not supported"):
        list(read_manifest(path))
    with pytest.raises(RecordError, match="not valid"):
        manifest_record(source="x", status="maybe", reason="kept")
