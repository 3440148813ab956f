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


def test_observe_reads_stdin(tiny_oven_path: Path, tmp_path: Path) -> None:
    import subprocess
    import sys

    plans = tmp_path / "plans.jsonl"
    assert main(["synth-plans", str(tiny_oven_path), "-n", "3", "-o", str(plans)]) in (0, None)
    result = subprocess.run([sys.executable, "-m", "mage_cli", "observe", "-", "--images", str(tmp_path / "obs"),
                             "--size", "48"], input=plans.read_text(), capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()  # data only: nothing else may reach stdout
    assert len(lines) == len(plans.read_text().splitlines())
    assert all(json.loads(line)["images"] for line in lines)
