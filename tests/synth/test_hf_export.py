"""`mage dataset export --format hf`: Parquet shards that `datasets` loads back, with every record, its
split and its image; the same bytes on a rerun; a one-line refusal of an existing folder."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mage_cli.cli.app import main
from mage_cli.schemas import validator


@pytest.fixture(scope="module")
def dataset(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Two appliances (one train, one bench), three tasks each, with boxes and observation images."""
    out = tmp_path_factory.mktemp("hf") / "ds"
    assert main(["dataset", "build", "--out", str(out), "--count", "2", "--tasks", "3", "--jobs", "1",
                 "--categories", "kettle,waffle_maker", "--observations", "--no-manuals"]) == 0
    return out


def _lines(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]


def test_export_loads_back_with_datasets(dataset: Path, tmp_path: Path) -> None:
    import datasets
    from PIL import Image

    out = tmp_path / "hf"
    assert main(["dataset", "export", str(dataset), "--format", "hf", "--out", str(out)]) == 0
    manifest = json.loads((out / "export.json").read_text())
    validator("hf_export").validate(manifest)
    tasks = _lines(dataset / "tasks.jsonl")
    loaded = datasets.load_dataset(str(out), "open_loop")
    splits = {t["split"] for t in tasks}
    assert set(loaded) == splits and len(splits) == 2
    assert {s: len(loaded[s]) for s in splits} == {s: sum(t["split"] == s for t in tasks) for s in splits}
    assert manifest["counts"]["open_loop"] == {s: len(loaded[s]) for s in sorted(splits)}
    first = next(t for t in tasks if t["split"] == sorted(splits)[0])
    row = loaded[sorted(splits)[0]][0]
    assert row["id"] == first["id"] and json.loads(row["initial"]) == first["initial"]
    assert json.loads(row["plan"]) == first["plan"]
    assert isinstance(row["image"], Image.Image)  # an image feature, decoded by datasets
    with Image.open(dataset / first["image"]) as png:
        assert row["image"].size == png.size and row["image"].tobytes() == png.convert(row["image"].mode).tobytes()
    # every config, through the generic parquet loader too, with the counts of its record file
    for config, name in (("closed_loop", "closed_loop.jsonl"), ("grounding", "grounding.jsonl"), ("aux", "aux.jsonl")):
        files = sorted(str(p) for p in (out / "data" / config).glob("*.parquet"))
        table = datasets.load_dataset("parquet", data_files={"rows": files})["rows"]
        assert len(table) == len(_lines(dataset / name)), config
    grounding = datasets.load_dataset(str(out), "grounding")
    box = next(iter(grounding.values()))[0]
    assert isinstance(box["box"], list) and len(box["box"]) == 4 and isinstance(box["image"], Image.Image)
    card = (out / "README.md").read_text()
    assert card.startswith("---\nconfigs:\n- config_name: open_loop") and all(k in card for k in manifest["files"])


def test_export_is_byte_identical_and_refuses_an_existing_folder(dataset: Path, tmp_path: Path,
                                                                  capsys: pytest.CaptureFixture[str]) -> None:
    trees = []
    for name in ("a", "b"):
        assert main(["dataset", "export", str(dataset), "--format", "hf", "--out", str(tmp_path / name)]) == 0
        root = tmp_path / name
        trees.append({str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()})
    assert trees[0] == trees[1] and len(trees[0]) >= 6
    capsys.readouterr()
    assert main(["dataset", "export", str(dataset), "--format", "hf", "--out", str(tmp_path / "a")]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "already exists" in err
    assert main(["dataset", "export", str(dataset), "--format", "parquet", "--out", str(tmp_path / "c")]) == 1
    assert "unknown export format" in capsys.readouterr().err


def test_missing_hf_extra_is_one_line(dataset: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                      capsys: pytest.CaptureFixture[str]) -> None:
    import sys

    monkeypatch.setitem(sys.modules, "datasets", None)
    assert main(["dataset", "export", str(dataset), "--format", "hf", "--out", str(tmp_path / "x")]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and 'mage-cli[hf]' in err
    assert not (tmp_path / "x").exists()
