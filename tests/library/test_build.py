"""`mage library generate`: folders, manifest, byte-identical reruns, resuming after interruption."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mage_cli.cli.app import main


def _files(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def _generate(out: Path, *extra: str) -> int:
    return main(["library", "generate", "--out", str(out), "--count", "4", "--categories", "microwave,toaster",
                 "--jobs", "1", *extra])


def test_generate_is_deterministic_and_complete(tmp_path: Path) -> None:
    assert _generate(tmp_path / "a") == 0
    assert _generate(tmp_path / "b") == 0
    a, b = _files(tmp_path / "a"), _files(tmp_path / "b")
    assert a == b
    manifest = json.loads(a["library.json"])
    assert manifest["complete"] and manifest["counts"]["instances"] == 4
    index = [json.loads(line) for line in a["index.jsonl"].decode().splitlines()]
    assert [r["id"] for r in index] == ["microwave_00000", "toaster_00000", "microwave_00001", "toaster_00001"]
    for record in index:
        folder = tmp_path / "a" / record["id"]
        assert (folder / "hag.yaml").exists() and (folder / "manual.pdf").exists()
        assert len(list((folder / "pages").glob("page-*.png"))) == record["pages"]
        assert len(list((folder / "pages").glob("page-*.txt"))) == record["pages"]
    assert main(["validate", str(tmp_path / "a")]) == 0


def test_interrupted_run_resumes(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "lib"
    assert _generate(out, "--no-images") == 0
    before = _files(out)
    (out / "toaster_00001" / "hag.yaml").unlink()  # as if killed before this instance finished
    (out / "toaster_00001" / "manual.pdf").write_bytes(b"partial")
    capsys.readouterr()
    assert _generate(out, "--no-images") == 0
    assert "(3 resumed)" in capsys.readouterr().err
    assert _files(out) == before


def test_other_settings_are_refused(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "lib"
    assert _generate(out, "--no-manuals") == 0
    capsys.readouterr()
    assert main(["library", "generate", "--out", str(out), "--count", "4", "--seed", "9", "--no-manuals",
                 "--categories", "microwave,toaster"]) == 1
    err = capsys.readouterr().err
    assert "built with other settings" in err and "--force" in err and "Traceback" not in err
