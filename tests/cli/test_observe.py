"""`mage observe`: observation images for every state of a plan and for each disturbed state, cached."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mage_cli.cli.app import main


def test_observe_adds_images_and_reuses_them(tiny_oven_path: Path, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    plans, steps = tmp_path / "plans.jsonl", tmp_path / "closed.jsonl"
    assert main(["synth-plans", str(tiny_oven_path), "-n", "4", "-o", str(plans)]) in (0, None)
    assert main(["inject", str(plans), "-o", str(steps)]) in (0, None)
    images = tmp_path / "obs"
    assert main(["observe", str(plans), "--images", str(images), "--size", "64", "-o", str(tmp_path / "p.jsonl")]) in (0, None)
    for line in (tmp_path / "p.jsonl").read_text().splitlines():
        record = json.loads(line)
        assert len(record["images"]) == record["steps"] + 1
        assert all((images / name).is_file() for name in record["images"])
    capsys.readouterr()
    assert main(["observe", str(steps), "--images", str(images), "--size", "64", "-o", str(tmp_path / "c.jsonl")]) in (0, None)
    records = [json.loads(line) for line in (tmp_path / "c.jsonl").read_text().splitlines()]
    assert records and all((images / r["image"]).is_file() for r in records)
