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
    _check_observations(tmp_path / "a", counts)
    splits: dict[str, set[str]] = {}
    for name in ("tasks.jsonl", "closed_loop.jsonl", "aux.jsonl"):
        for line in (tmp_path / "a" / name).read_text().splitlines():
            record = json.loads(line)
            splits.setdefault(record["appliance"], set()).add(record["split"])
    assert all(len(s) == 1 for s in splits.values()), "an appliance appears in two splits"
    index = [json.loads(line) for line in (tmp_path / "a" / "library" / "index.jsonl").read_text().splitlines()]
    bench = {r["id"] for r in index if r["split"] == "bench"}
    assert bench and all(splits[a] == ({"bench"} if a in bench else splits[a] - {"bench"}) for a in splits)


def _records(root: Path, name: str) -> list[dict]:
    return [json.loads(line) for line in (root / name).read_text().splitlines()]


def _check_observations(root: Path, counts: dict) -> None:
    """Every task and closed-loop record names an existing observation image of its state."""
    pngs = sorted(p.relative_to(root).as_posix() for p in (root / "observations").rglob("*.png"))
    tasks, steps = _records(root, "tasks.jsonl"), _records(root, "closed_loop.jsonl")
    named = {r["image"] for r in tasks + steps}
    assert counts["observations"] == len(pngs) == len(named) > 0 and named == set(pngs)
    assert len(named) < len(tasks) + len(steps)  # repeated states share one image
    for record in tasks + steps:
        assert record["image"].startswith(f"observations/{record['appliance']}/front-224-")
    aux_images = {a["image"] for a in _records(root, "aux.jsonl") if a["kind"].startswith("part_state") and a["image"]}
    assert aux_images and aux_images <= named  # part-state questions about a drawn state reuse its image


def test_observations_resume_and_can_be_turned_off(tmp_path: Path) -> None:
    out = tmp_path / "ds"
    assert _build(out, "--no-manuals") == 0
    before = _files(out)
    victim = sorted((out / "observations").rglob("*.png"))[0]
    victim.unlink()  # an interrupted build: one image missing, the others are reused as they are
    stamps = {p: p.stat().st_mtime_ns for p in (out / "observations").rglob("*.png")}
    assert _build(out, "--no-manuals") == 0
    assert _files(out) == before
    assert all(p.stat().st_mtime_ns == t for p, t in stamps.items())
    off = tmp_path / "off"
    assert _build(off, "--no-manuals", "--no-observations") == 0
    assert not (off / "observations").exists()
    assert json.loads((off / "dataset.json").read_text())["counts"]["observations"] == 0
    assert all(r["image"] is None for r in _records(off, "closed_loop.jsonl"))
    assert all("image" not in r for r in _records(off, "tasks.jsonl"))


def test_export_and_stats(tmp_path: Path, capsys) -> None:
    out = tmp_path / "ds"
    assert _build(out) == 0
    assert main(["dataset", "export", str(out), "--out", str(tmp_path / "all.json"), "--split", "all"]) == 0
    samples = json.loads((tmp_path / "all.json").read_text())
    assert len(samples) > 50
    for sample in samples:
        human = sample["conversations"][0]["value"]
        assert human.count("<image>") == len(sample.get("image", []))  # text-only samples have no `image` key
        assert sample["conversations"][1]["from"] == "gpt" and sample["conversations"][1]["value"]
    assert any(len(s.get("image", [])) > 5 for s in samples)  # open-loop samples carry the manual pages
    aligned = [s for s in samples if "-box_to_name-" in s["id"]]  # boxes come from rendered views
    assert aligned and all((out / s["image"][0]).is_file() for s in aligned)  # paths relative to the dataset
    observed = [s for s in samples if "Current observation: <image>" in s["conversations"][0]["value"]]
    assert observed and all((out / s["image"][-1]).is_file() and s["image"][-1].startswith("observations/")
                            for s in observed)
    capsys.readouterr()
    assert main(["stats", str(out)]) == 0
    table = capsys.readouterr().out
    assert "#Tasks" in table and "#Closed-loop steps" in table and "microwave" in table
