"""Dataset statistics (Table 1 layout), plots that are byte-stable, and the `stats` command."""

from __future__ import annotations

import importlib.util
import json
import random
from pathlib import Path
from typing import Any

import pytest
import typer
import yaml
from typer.testing import CliRunner

from mage_cli.cli.stats import register
from mage_cli.errors import MageError
from mage_cli.hag.io import load_hag
from mage_cli.library.build import BuildConfig, finish_build, iter_build
from mage_cli.synth.aux import aux_samples
from mage_cli.synth.inject import Injector
from mage_cli.synth.plans import SynthConfig, tasks_for_hag
from mage_cli.synth.stats import PLOT_NAMES, dataset_stats, format_table, write_plots


def _write_jsonl(path: Path, records: list[dict[str, Any]]) -> None:
    path.write_text("".join(json.dumps(r) + "\n" for r in records), encoding="utf-8")


@pytest.fixture(scope="module")
def dataset(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, list[dict[str, Any]]]]:
    root = tmp_path_factory.mktemp("dataset")
    config = BuildConfig(out=root / "library", count=4, categories=("microwave", "washing_machine"),
                         manuals=False, jobs=1)
    built = list(iter_build(config))
    finish_build(config, built)
    hag_file = root / "library" / built[0].hag
    data = yaml.safe_load(hag_file.read_text(encoding="utf-8"))
    data["parts"][0]["boxes"] = {"front": {"box": [1, 2, 3, 4]}, "side": {"box": [5, 6, 7, 8]}, "top": {"hidden": True}}
    data["parts"][1]["boxes"] = {"front": {"box": [9, 9, 19, 19]}}
    hag_file.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    records: dict[str, list[dict[str, Any]]] = {"tasks": [], "closed_loop": [], "aux": []}
    for entry in built:
        hag = load_hag(root / "library" / entry.hag)
        tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=3))
        injector = Injector(hag)
        loops = [r for t in tasks for r in injector.records(t, random.Random(0))]
        records["tasks"] += tasks
        records["closed_loop"] += loops
        records["aux"] += aux_samples(hag, tasks, loops, random.Random(0))
    for name, items in records.items():
        _write_jsonl(root / f"{name}.jsonl", items)
    return root, records


def test_counts_by_split_and_category(dataset: tuple[Path, dict[str, list[dict[str, Any]]]]) -> None:
    root, records = dataset
    stats = dataset_stats(root)
    index = [json.loads(line) for line in (root / "library" / "index.jsonl").read_text().splitlines()]
    total = stats["splits"]["total"]
    steps = sorted(t["steps"] for t in records["tasks"])
    assert total["manuals"] == 4 and total["boxes"] == 3
    assert total["pages"] == sum(r["pages"] for r in index) and total["parts"] == sum(r["parts"] for r in index)
    assert total["tasks"] == len(records["tasks"]) and total["closed_loop_steps"] == len(records["closed_loop"])
    assert total["aux"] == len(records["aux"])
    assert total["mean_steps"] == round(sum(steps) / len(steps), 2)
    n = len(steps)
    assert total["median_steps"] == (steps[n // 2] if n % 2 else (steps[n // 2 - 1] + steps[n // 2]) / 2)
    splits = [s for s in stats["splits"] if s != "total"]
    assert set(splits) == {r["split"] for r in index}
    assert sum(stats["splits"][s]["tasks"] for s in splits) == total["tasks"]
    assert set(stats["categories"]) == {"microwave", "washing_machine"}
    assert sum(c["manuals"] for c in stats["categories"].values()) == 4
    assert sum(stats["plan_lengths"].values()) == total["tasks"]
    assert sum(sum(c.values()) for c in stats["actions"].values()) == sum(steps)
    counts = [n for _, n in stats["part_frequency"]]
    assert counts == sorted(counts, reverse=True)


def test_table_has_paper_rows(dataset: tuple[Path, dict[str, list[dict[str, Any]]]]) -> None:
    table = format_table(dataset_stats(dataset[0]))
    for label in ("#Manuals", "#Pages", "#Parts", "#Boxes", "#Tasks", "Mean steps", "Median steps",
                  "#Closed-loop steps"):
        assert f"| {label} |" in table
    assert "| microwave |" in table and "| washing_machine |" in table
    assert "total" in table.splitlines()[0]


def test_plots_are_byte_identical(dataset: tuple[Path, dict[str, list[dict[str, Any]]]], tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    stats = dataset_stats(dataset[0])
    first = write_plots(stats, tmp_path / "a")
    second = write_plots(json.loads(json.dumps(stats)), tmp_path / "b")
    assert [p.name for p in first] == list(PLOT_NAMES)
    for a, b in zip(first, second):
        assert a.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert a.read_bytes() == b.read_bytes()


def test_missing_library_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(MageError, match="index.jsonl"):
        dataset_stats(tmp_path)


def test_optional_files_may_be_missing(tmp_path: Path) -> None:
    config = BuildConfig(out=tmp_path / "library", count=1, categories=("toaster",), manuals=False, jobs=1)
    finish_build(config, list(iter_build(config)))
    stats = dataset_stats(tmp_path)
    assert stats["files"] == {"index": True, "tasks": False, "closed_loop": False, "aux": False}
    assert stats["splits"]["total"]["tasks"] == 0 and stats["splits"]["total"]["mean_steps"] is None
    assert "| Mean steps | - |" in format_table(stats)


def test_stats_command(dataset: tuple[Path, dict[str, list[dict[str, Any]]]], tmp_path: Path) -> None:
    app = typer.Typer()

    @app.callback()
    def _root() -> None:
        """Test app."""

    register(app)
    runner = CliRunner()
    result = runner.invoke(app, ["stats", str(dataset[0]), "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout) == json.loads(json.dumps(dataset_stats(dataset[0])))
    table = runner.invoke(app, ["stats", str(dataset[0])])
    assert table.exit_code == 0 and table.stdout.startswith("|  |")
    if importlib.util.find_spec("matplotlib") is not None:
        plotted = runner.invoke(app, ["stats", str(dataset[0]), "--plots", str(tmp_path / "plots")])
        assert plotted.exit_code == 0
        assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == sorted(PLOT_NAMES)
        assert "wrote 3 plot(s)" in plotted.stderr
