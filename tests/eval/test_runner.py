"""Resumable runs, worker processes, reports in the paper's layout, `mage eval compare`."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mage_cli.cli.app import main
from mage_cli.eval.planners import PlanQuery, StepQuery, get_planner
from mage_cli.eval.report import paper_table
from mage_cli.eval.runner import EvalError, TrackRunner, open_run, read_journal
from mage_cli.eval.tracks import run_track


class _Counting:
    """The oracle, counting the queries it answers; optionally failing after `fail_after` of them."""

    name = "counting"
    uses_images = False

    def __init__(self, fail_after: int | None = None) -> None:
        self.inner = get_planner("oracle")
        self.calls = 0
        self.fail_after = fail_after

    def _count(self) -> None:
        if self.fail_after is not None and self.calls >= self.fail_after:
            raise KeyboardInterrupt  # the run is stopped midway
        self.calls += 1

    def plan(self, query: PlanQuery) -> str:
        self._count()
        return self.inner.plan(query)

    def next_action(self, query: StepQuery) -> str:
        self._count()
        return self.inner.next_action(query)


def test_an_interrupted_track_resumes_without_redoing_records(bench, tmp_path: Path) -> None:
    journal = tmp_path / "open_loop.records.jsonl"
    with pytest.raises(KeyboardInterrupt):
        TrackRunner(bench, _Counting(fail_after=5)).run("open_loop", limit=12, journal=journal)
    assert len(read_journal(journal)) == 5
    with journal.open("a") as handle:  # killed while writing the sixth record
        handle.write('{"track": "open_loop", "id": "half')
    again = _Counting()
    records = TrackRunner(bench, again).run("open_loop", limit=12, journal=journal)
    assert again.calls == 7  # only the queries without a finished record
    assert records == run_track("open_loop", bench, get_planner("oracle"), limit=12)
    assert journal.read_text().splitlines() == [json.dumps(r, ensure_ascii=False, separators=(", ", ": "))
                                                for r in records]  # rewritten whole, in benchmark order
    done = _Counting()
    assert TrackRunner(bench, done).run("open_loop", limit=12, journal=journal) == records and done.calls == 0


def test_a_broken_line_inside_a_record_file_is_an_error(tmp_path: Path) -> None:
    journal = tmp_path / "grounding.records.jsonl"
    journal.write_text('{"id": "a"}\nnot json\n{"id": "b"}\n')
    with pytest.raises(EvalError) as info:
        read_journal(journal)
    assert f"{journal}:2" in info.value.one_line()


def test_a_folder_of_another_run_is_refused_unless_fresh(tmp_path: Path) -> None:
    config = {"planner": "oracle", "limit": 5}
    assert open_run(tmp_path, config) is False
    assert open_run(tmp_path, config) is True
    (tmp_path / "open_loop.records.jsonl").write_text('{"id": "x"}\n')
    with pytest.raises(EvalError) as info:
        open_run(tmp_path, {"planner": "random", "limit": 5})
    assert "differs in: planner" in info.value.one_line() and "--fresh" in info.value.one_line()
    assert open_run(tmp_path, {"planner": "random", "limit": 5}, fresh=True) is False
    assert not (tmp_path / "open_loop.records.jsonl").exists()


def test_worker_processes_give_the_same_records(bench) -> None:
    with TrackRunner(bench, get_planner("oracle"), jobs=2) as runner:
        parallel = {name: runner.run(name, limit=40) for name in ("grounding", "open_loop", "closed_loop", "sequential")}
    for name, records in parallel.items():
        assert records == run_track(name, bench, get_planner("oracle"), limit=40), name
    with TrackRunner(bench, get_planner("random"), jobs=2) as runner:
        assert runner.run("sequential", limit=30) == run_track("sequential", bench, get_planner("random"), limit=30)


def test_paper_table_puts_categories_in_columns() -> None:
    summary = {"toaster": {"iou": 10.0, "iou_50": 5.0, "map_50": 4.0, "n": 2},
               "oven": {"iou": 20.0, "iou_50": 15.0, "map_50": 12.5, "n": 3},
               "total": {"iou": 16.0, "iou_50": 11.0, "map_50": 9.0, "n": 5}}
    lines = paper_table("grounding", [("me", summary)]).splitlines()
    assert lines[2] == "| run | metric | oven | toaster | **Total** |"  # the paper's category order, Total last
    assert lines[4] == '| me | avg IoU / IoU>=0.5 (paper "mAP@0.5") | 20.00/15.00 | 10.00/5.00 | **16.00/11.00** |'
    assert lines[5] == "| me | mAP@0.5 (ranked AP) | 12.50 | 4.00 | **9.00** |"
    assert lines[6] == "| | queries | 3 | 2 | 5 |"


def test_cli_reports_resume_and_compare(bench, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    a, b = tmp_path / "oracle", tmp_path / "random"
    for planner, out in (("oracle", a), ("random", b)):
        assert main(["eval", "--planner", planner, "--bench", str(bench.root), "--limit", "30", "--out", str(out),
                     "--track", "grounding"]) in (0, None)
    summary = json.loads((a / "summary.json").read_text())
    assert summary["figures"]["grounding"]["map_50"] == 100.0 and summary["config"]["images"] is None
    assert not (a / "observations").exists()  # the oracle does not look at images: nothing is rendered
    report = (a / "report.md").read_text()
    assert "| run | metric | oven | toaster |" in report and "mAP@0.5 (ranked AP)" in report
    assert (a / "charts" / "grounding.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    random_map = json.loads((b / "summary.json").read_text())["figures"]["grounding"]["map_50"]
    capsys.readouterr()
    assert main(["eval", "compare", str(a / "summary.json"), str(b), "--out", str(tmp_path / "cmp")]) in (0, None)
    shown = capsys.readouterr().out
    assert f"| grounding | mAP@0.5 (ranked AP) | 100.00 | {random_map:.2f} | {random_map - 100:+.2f} |" in shown
    assert "| oracle | mAP@0.5 (ranked AP) |" in shown and "| random | mAP@0.5 (ranked AP) |" in shown
    assert (tmp_path / "cmp" / "compare.md").read_text() + "\n" == shown
    assert (tmp_path / "cmp" / "charts" / "compare-grounding.png").exists()
    # The same command again resumes: every record is already there.
    assert main(["eval", "--planner", "oracle", "--bench", str(bench.root), "--limit", "30", "--out", str(a),
                 "--track", "grounding"]) in (0, None)
    assert "grounding: resuming, 30/30 records already done" in capsys.readouterr().err
    assert main(["eval", "--planner", "random", "--bench", str(bench.root), "--limit", "30", "--out", str(a),
                 "--track", "grounding"]) == 1
    assert "holds records of another run (differs in: planner)" in capsys.readouterr().err
