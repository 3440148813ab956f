"""`mage dataset build/export` and `mage stats`: deterministic, split-safe, complete manifest."""

from __future__ import annotations

import json
from pathlib import Path

from mage_cli.cli.app import main


def _build(out: Path, *extra: str) -> int:
    return main(["dataset", "build", "--out", str(out), "--count", "6", "--tasks", "8", "--jobs", "1",
                 "--categories", "microwave,toaster,dishwasher", *extra])


def _files(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_dataset_is_deterministic_and_never_mixes_bench(tmp_path: Path) -> None:
    assert _build(tmp_path / "a", "--no-manuals") == 0
    assert _build(tmp_path / "b", "--no-manuals") == 0
    assert _files(tmp_path / "a") == _files(tmp_path / "b")
    manifest = json.loads((tmp_path / "a" / "dataset.json").read_text())
    counts = manifest["counts"]
    assert counts["appliances"] == 6 and counts["tasks"] == sum(counts["tasks_by_split"].values())
    assert set(manifest["files"]) == {"tasks.jsonl", "closed_loop.jsonl", "aux.jsonl", "grounding.jsonl",
                                      "library/index.jsonl"}
    assert counts["grounding"] > 0
    splits: dict[str, set[str]] = {}
    for name in ("tasks.jsonl", "closed_loop.jsonl", "aux.jsonl"):
        for line in (tmp_path / "a" / name).read_text().splitlines():
            record = json.loads(line)
            splits.setdefault(record["appliance"], set()).add(record["split"])
    assert all(len(s) == 1 for s in splits.values()), "an appliance appears in two splits"
    index = [json.loads(line) for line in (tmp_path / "a" / "library" / "index.jsonl").read_text().splitlines()]
    bench = {r["id"] for r in index if r["split"] == "bench"}
    assert bench and all(splits[a] == ({"bench"} if a in bench else splits[a] - {"bench"}) for a in splits)


def test_export_and_stats(tmp_path: Path, capsys) -> None:
    out = tmp_path / "ds"
    assert _build(out) == 0
    assert main(["dataset", "export", str(out), "--out", str(tmp_path / "all.json"), "--split", "all"]) == 0
    samples = json.loads((tmp_path / "all.json").read_text())
    assert len(samples) > 50
    for sample in samples:
        human = sample["conversations"][0]["value"]
        assert human.count("<image>") == len(sample["image"])
        assert sample["conversations"][1]["from"] == "gpt" and sample["conversations"][1]["value"]
    assert any(len(s["image"]) > 5 for s in samples)  # open-loop samples carry the manual pages
    aligned = [s for s in samples if "-box_to_name-" in s["id"]]  # boxes come from rendered views
    assert aligned and all(Path(s["image"][0]).is_file() for s in aligned)
    capsys.readouterr()
    assert main(["stats", str(out)]) == 0
    table = capsys.readouterr().out
    assert "#Tasks" in table and "#Closed-loop steps" in table and "microwave" in table
