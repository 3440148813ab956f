"""mage-bench versions: the current lock and the kept earlier one, and a folder verified against the lock of
the version it says it is (or the one asked for). Small fake folders: building the real bench is the
`bench` fixture's job (tests/eval/conftest.py)."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

import mage_cli.eval.bench as bench
from mage_cli.cli.app import main
from mage_cli.eval.bench import (BENCH_VERSION, FILES, OLD_LOCKS, BenchError, bench_versions, folder_version,
                                 load_bench, lock_for, verify)


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def fake_bench(root: Path, version: str | None, hag_text: str) -> dict:
    """A one-appliance folder laid out like mage-bench (manifest naming `version`), and its matching lock."""
    (root / "hags").mkdir(parents=True)
    (root / "hags" / "tiny_oven.yaml").write_text(hag_text, encoding="utf-8")
    for name in ("tasks.jsonl", "closed_loop.jsonl", "grounding.jsonl", "manuals.sha256"):
        (root / name).write_text("", encoding="utf-8")
    (root / "appliances.txt").write_text("tiny_oven\n", encoding="utf-8")
    (root / "hags.sha256").write_text(f"{_sha(root / 'hags' / 'tiny_oven.yaml')}  hags/tiny_oven.yaml\n",
                                      encoding="utf-8")
    files = {name: _sha(root / name) for name in FILES}
    if version is not None:
        (root / "manifest.json").write_text(json.dumps({"version": version, "files": files}), encoding="utf-8")
    return {"version": version or "fake", "files": files}


@pytest.fixture
def locks(tmp_path: Path, tiny_oven_text: str, monkeypatch: pytest.MonkeyPatch) -> dict[str, Path]:
    """Two folders, one of the current version and one of mage-bench-2, with the committed locks pointed
    at locks that match each; the other version's lock never matches."""
    current = tmp_path / "current"
    old = tmp_path / "old"
    lock_current = fake_bench(current, BENCH_VERSION, tiny_oven_text)
    lock_old = fake_bench(old, "mage-bench-2", tiny_oven_text + "# as the earlier version wrote it\n")
    paths = {}
    for name, lock in (("current", lock_current), ("old", lock_old)):
        path = tmp_path / f"{name}.lock.json"
        path.write_text(json.dumps(lock), encoding="utf-8")
        paths[name] = path
    monkeypatch.setattr(bench, "LOCK", paths["current"])
    monkeypatch.setitem(bench.OLD_LOCKS, "mage-bench-2", paths["old"])
    return {"current": current, "old": old}


def test_the_committed_locks_cover_the_same_files_and_name_their_versions() -> None:
    current = json.loads(bench.LOCK.read_text(encoding="utf-8"))
    assert current["version"] == BENCH_VERSION == "mage-bench-4"
    assert set(current["files"]) == set(FILES)
    assert set(OLD_LOCKS) == {"mage-bench-3", "mage-bench-2"}
    old = json.loads(OLD_LOCKS["mage-bench-2"].read_text(encoding="utf-8"))
    assert old["version"] == "mage-bench-2" and set(old["files"]) == set(FILES)
    # the earlier version's checksums are the ones it was published with, not the new bench's
    assert old["files"]["tasks.jsonl"].startswith("27853ff85f6e")
    assert old["files"] != current["files"]
    three = json.loads(OLD_LOCKS["mage-bench-3"].read_text(encoding="utf-8"))
    # bench-4 is bench-3's items with the manuals as the library writes them now
    assert three["version"] == "mage-bench-3" and three["files"]["manuals.sha256"] != current["files"]["manuals.sha256"]
    assert {k: v for k, v in three["files"].items() if k != "manuals.sha256"} == \
        {k: v for k, v in current["files"].items() if k != "manuals.sha256"}
    assert bench_versions() == ("mage-bench-4", "mage-bench-3", "mage-bench-2")


def test_a_folder_is_verified_against_the_lock_of_its_version(locks: dict[str, Path]) -> None:
    assert folder_version(locks["old"]) == "mage-bench-2"
    assert verify(locks["current"]) == BENCH_VERSION
    assert verify(locks["old"]) == "mage-bench-2"
    loaded = load_bench(locks["old"])
    assert loaded.version == "mage-bench-2" and list(loaded.hags) == ["tiny_oven"]
    assert load_bench(locks["current"]).version == BENCH_VERSION


def test_asking_for_another_version_checks_that_versions_lock(locks: dict[str, Path]) -> None:
    with pytest.raises(BenchError) as err:
        verify(locks["old"], BENCH_VERSION)
    assert BENCH_VERSION in err.value.message
    with pytest.raises(BenchError) as err:
        verify(locks["current"], "mage-bench-2")
    assert "earlier version" in err.value.fix


def test_an_unknown_version_is_refused_with_the_known_ones(locks: dict[str, Path], tmp_path: Path) -> None:
    with pytest.raises(BenchError) as err:
        verify(locks["current"], "mage-bench-9")
    assert "mage-bench-4, mage-bench-3, mage-bench-2" in err.value.fix
    (locks["current"] / "manifest.json").write_text(json.dumps({"version": "mage-bench-0"}), encoding="utf-8")
    with pytest.raises(BenchError):
        load_bench(locks["current"])


def test_a_folder_without_a_manifest_is_checked_as_the_current_version(tmp_path: Path, tiny_oven_text: str,
                                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    lock = fake_bench(tmp_path / "bare", None, tiny_oven_text)
    (tmp_path / "lock.json").write_text(json.dumps(lock), encoding="utf-8")
    monkeypatch.setattr(bench, "LOCK", tmp_path / "lock.json")
    assert folder_version(tmp_path / "bare") is None
    assert verify(tmp_path / "bare") == BENCH_VERSION
    assert lock_for(BENCH_VERSION) == lock


def test_cli_verify_takes_a_version(locks: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "verify", str(locks["old"])]) == 0
    assert "mage-bench-2" in capsys.readouterr().err
    assert main(["bench", "verify", str(locks["old"]), "--version", BENCH_VERSION]) != 0
    err = capsys.readouterr().err
    assert "Traceback" not in err and len([line for line in err.splitlines() if line.strip()]) == 1
    assert main(["eval", "--bench", str(locks["old"]), "--bench-version", "mage-bench-9", "--track", "open_loop"]) != 0
    assert "unknown mage-bench version" in capsys.readouterr().err
