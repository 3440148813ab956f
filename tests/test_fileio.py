"""The ground-floor file module: atomic writes and their modes, JSONL in and out, sha256, YAML."""

from __future__ import annotations

import hashlib
import io
import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from mage_cli.errors import DatasetError, HagError, RecordError
from mage_cli.fileio import (dump_yaml, iter_jsonl, json_line, jsonl_text, parse_yaml_with_lines, read_jsonl, read_yaml,
                             read_yaml_with_lines, sha256_file, sha256_hex, write_bytes_atomic, write_json, write_jsonl,
                             write_text_atomic)


def _mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


@pytest.fixture
def keep_umask():
    """Restore the process umask after a test that sets its own."""
    old = os.umask(0o022)
    os.umask(old)
    yield
    os.umask(old)


@pytest.mark.parametrize("mask", [0o022, 0o077, 0o002])
def test_an_atomic_write_gets_the_mode_a_plain_open_gets(tmp_path: Path, keep_umask: None, mask: int) -> None:
    os.umask(mask)
    plain = tmp_path / "plain.txt"
    with open(plain, "w", encoding="utf-8") as handle:
        handle.write("x")
    write_text_atomic(tmp_path / "atomic.txt", "x")
    write_bytes_atomic(tmp_path / "atomic.bin", b"x")
    assert _mode(tmp_path / "atomic.txt") == _mode(tmp_path / "atomic.bin") == _mode(plain) == 0o666 & ~mask
    if mask == 0o022:
        assert _mode(plain) == 0o644


def test_an_atomic_write_keeps_an_existing_files_mode_as_open_does(tmp_path: Path) -> None:
    target = tmp_path / "kept.txt"
    target.write_text("old")
    target.chmod(0o640)
    write_text_atomic(target, "new")
    assert target.read_text() == "new" and _mode(target) == 0o640


def test_an_atomic_write_makes_folders_and_leaves_no_temporary_file(tmp_path: Path) -> None:
    target = tmp_path / "a" / "b" / "out.txt"
    write_text_atomic(target, "één\r\nline\n")
    assert target.read_bytes() == "één\r\nline\n".encode()  # UTF-8, newlines exactly as given
    with pytest.raises(TypeError):
        write_bytes_atomic(target, "not bytes")  # type: ignore[arg-type]
    assert target.read_bytes() == "één\r\nline\n".encode()  # a failed write leaves the old file
    assert [p.name for p in target.parent.iterdir()] == ["out.txt"]


def test_record_lines_keep_the_serialisation_the_checksums_were_made_with() -> None:
    record = {"z": 1, "a": ["é", None, 1.5], "m": {"k": True}}
    assert json_line(record) == json.dumps(record, ensure_ascii=False, separators=(", ", ": "))
    assert json_line(record) == '{"z": 1, "a": ["é", null, 1.5], "m": {"k": true}}'
    assert json_line(record, sort_keys=True, ensure_ascii=True) == json.dumps(record, sort_keys=True)
    assert jsonl_text([record, {"b": 2}]) == json_line(record) + "\n" + '{"b": 2}\n'
    assert jsonl_text([]) == ""


def test_jsonl_written_and_read_back(tmp_path: Path) -> None:
    records = [{"id": "a", "text": "ü"}, {"id": "b"}]
    assert write_jsonl(tmp_path / "r.jsonl", records) == 2
    assert list(read_jsonl(tmp_path / "r.jsonl")) == records
    write_json(tmp_path / "m.json", {"b": "ü", "a": 1})
    assert (tmp_path / "m.json").read_text() == '{\n  "b": "\\u00fc",\n  "a": 1\n}\n'


def test_blank_lines_are_skipped_and_numbers_count_every_line() -> None:
    stream = io.StringIO('{"a": 1}\n\n   \n{"a": 2}\n')
    assert list(iter_jsonl(stream, "s")) == [(1, {"a": 1}), (4, {"a": 2})]


@pytest.mark.parametrize("content, message", [
    (b'{"a": 1}\n{"a": \n', "not JSON"),
    (b'{"a": 1}\n\xff\xfe{"a": 2}\n', "not UTF-8 text"),
    (b'{"a": 1}\n[1, 2]\n', "must be a JSON object"),
])
def test_a_bad_line_is_one_typed_error_naming_file_and_line(tmp_path: Path, content: bytes, message: str) -> None:
    path = tmp_path / "bad.jsonl"
    path.write_bytes(content)
    with pytest.raises(RecordError) as info:
        list(read_jsonl(path))
    assert info.value.where == f"{path}:2" and message in info.value.message
    assert isinstance(info.value, DatasetError)  # callers catching the dataset error still catch it
    assert "\n" not in info.value.one_line()


def test_missing_files_and_folders_are_record_errors(tmp_path: Path) -> None:
    with pytest.raises(RecordError, match="no such file"):
        list(read_jsonl(tmp_path / "missing.jsonl"))
    with pytest.raises(RecordError, match="folder"):
        list(read_jsonl(tmp_path))


def test_sha256_of_files_and_text(tmp_path: Path) -> None:
    data = os.urandom(3 << 20)  # more than one read block
    (tmp_path / "blob").write_bytes(data)
    assert sha256_file(tmp_path / "blob") == hashlib.sha256(data).hexdigest()
    assert sha256_hex("é") == hashlib.sha256("é".encode()).hexdigest() == sha256_hex("é".encode())


def test_yaml_keeps_lines_and_names_the_file(tmp_path: Path) -> None:
    data, lines = parse_yaml_with_lines("a: 1\nb:\n  - x\n  - y\n", "t.yaml")
    assert data == {"a": 1, "b": ["x", "y"]} and lines[("b", 1)] == 4
    with pytest.raises(HagError) as info:
        parse_yaml_with_lines("a: 1\na: 2\n", "t.yaml")
    assert info.value.where == "t.yaml:2" and "duplicate key" in info.value.message
    bad = tmp_path / "bad.yaml"
    bad.write_text("a: [1\nb: 2\n")
    for reader in (read_yaml, read_yaml_with_lines):
        with pytest.raises(HagError) as info:
            reader(bad)
        assert info.value.where.startswith(f"{bad}:") and "YAML syntax error" in info.value.message
    good = tmp_path / "good.yaml"
    good.write_text(dump_yaml({"name": "Ofen", "note": "two\nlines", "z": [1, 2]}))
    assert read_yaml(good) == read_yaml_with_lines(good)[0] == {"name": "Ofen", "note": "two\nlines", "z": [1, 2]}
    assert "note: |" in good.read_text()  # multi-line text as a literal block


def test_the_module_imports_nothing_heavy() -> None:
    code = "import sys, mage_cli.fileio; print(sorted(m for m in sys.modules if m.startswith(('yaml', 'mage_cli'))))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "['mage_cli', 'mage_cli.errors', 'mage_cli.fileio']"
