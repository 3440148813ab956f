"""mage-bench and the tracks: deterministic benchmark, the oracle scores 100% on simulator metrics."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.eval.bench import BenchError, verify
from mage_cli.eval.planners import PlanQuery, StepQuery, get_planner
from mage_cli.eval.tracks import run_track, summarize


def test_bench_matches_the_committed_lock_and_has_paper_scale(bench) -> None:
    assert len(bench.hags) == 100 and all(h.split == "bench" for h in bench.hags.values())
    assert len(bench.tasks) >= 950 and len(bench.steps) >= 800 and len(bench.grounding) >= 1000
    verify(bench.root)
    path = bench.root / "tasks.jsonl"
    original = path.read_bytes()
    path.write_text("tampered\n")
    try:
        with pytest.raises(BenchError):
            verify(bench.root)
    finally:
        path.write_bytes(original)


@pytest.mark.parametrize("track, keys", [("grounding", ("iou", "iou_50", "map_50")),
                                         ("open_loop", ("sim_success", "sim_completion")),
                                         ("closed_loop", ("sim_step_success",)),
                                         ("sequential", ("task_success", "task_completion"))])
def test_oracle_is_perfect_on_simulator_metrics_and_random_is_not(bench, track: str, keys: tuple[str, ...]) -> None:
    oracle = summarize(run_track(track, bench, get_planner("oracle"), limit=60))["total"]
    rand = summarize(run_track(track, bench, get_planner("random"), limit=60))["total"]
    for key in keys:
        assert oracle[key] == 100.0
        assert rand[key] < 60.0


class _Garbage:
    name = "garbage"

    def plan(self, query: PlanQuery) -> str:
        return "I would open the door, then PRESS(start)!!\n<<>>"

    def next_action(self, query: StepQuery) -> str:
        return "rotate(no such knob, 5min, sideways)"

    def ground(self, query) -> str:
        return "the door is at the left"


def test_garbage_answers_are_failures_with_reasons(bench) -> None:
    for track in ("grounding", "open_loop", "closed_loop", "sequential"):
        records = run_track(track, bench, _Garbage(), limit=10)
        assert len(records) == 10
        assert all(r["failure"] for r in records if not any(r["scores"].values()))


def test_cli_eval_writes_report(bench, tmp_path: Path) -> None:
    from mage_cli.cli.app import main

    out = tmp_path / "report"
    assert main(["eval", "--planner", "oracle", "--bench", str(bench.root), "--limit", "5", "--out", str(out),
                 "--track", "closed_loop"]) in (0, None)
    import json

    summary = json.loads((out / "summary.json").read_text())
    assert summary["benchmark"] == "mage-bench-4" and summary["tracks"]["closed_loop"]["total"]["sim_step_success"] == 100.0
    assert "| **total** |" in (out / "report.md").read_text()


def test_tracks_own_their_items_and_metrics(bench) -> None:
    from mage_cli.eval.tracks import Track, tracks

    assert tracks.names() == ["open_loop", "closed_loop", "sequential", "grounding"]
    lists = {"open_loop": bench.tasks, "closed_loop": bench.steps, "sequential": bench.tasks, "grounding": bench.grounding}
    for name in tracks:
        track = tracks.get(name)
        assert isinstance(track, Track) and track.name == name
        assert track.queries(bench) is lists[name]
        wanted = {item["id"] for item in track.queries(bench)[:3]}
        part = track.only(bench, wanted)
        assert [i["id"] for i in track.queries(part)] == [i["id"] for i in track.queries(bench)[:3]]
        records = run_track(name, bench, get_planner("random"), limit=4)
        assert records and all(tuple(r["scores"]) == track.metrics for r in records), name


def test_manual_pages_are_read_from_the_files_the_library_wrote(bench, tmp_path: Path) -> None:
    import shutil

    from mage_cli.eval.tracks import _Context
    from mage_cli.hag.manual import ManualFilesError, read_page_texts
    from mage_cli.library.manual import page_texts

    for hag in list(bench.hags.values())[::9]:  # the files hold exactly what the writer writes
        assert _Context(bench).pages(hag.id) == tuple(page_texts(dict(hag.raw)))
    hag = next(iter(bench.hags.values()))
    folder = tmp_path / hag.id
    shutil.copytree(bench.root / "manuals" / hag.id, folder)
    first = folder / hag.raw["pages"][0]["text_file"]
    first.write_bytes("edited\r\npage\n".encode())  # what is on disk is what a planner reads, byte for byte
    assert read_page_texts(hag, folder)[0] == "edited\r\npage\n"
    first.unlink()
    with pytest.raises(ManualFilesError, match="page 1 has no text file"):
        read_page_texts(hag, folder)


# ----- extended goals (the goal language of docs/hag-format.md, Goals) in the scorers
class _Scripted:
    """Answers one fixed plan, and in the sequential track its next line (then waits)."""

    name = "scripted"

    def __init__(self, lines: list[str]) -> None:
        self.lines = lines

    def plan(self, query: PlanQuery) -> str:
        return "\n".join(self.lines)

    def next_action(self, query: StepQuery) -> str:
        done = len(query.history)
        return self.lines[done] if done < len(self.lines) else "wait(1s)"


def _ordering_bench(tmp_path: Path):
    from mage_cli.eval.bench import Bench
    from mage_cli.hag.io import load_hag
    from mage_cli.hag.manual import page_text_path
    from mage_cli.sim.symbolic.engine import Simulator

    hag = load_hag(Path(__file__).parent.parent.parent / "examples" / "hag_v2" / "keypad_microwave.yaml")
    for page in hag.raw["pages"]:
        path = page_text_path(tmp_path / "manuals" / hag.id, page)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(f"page {page['number']}")
    sim = Simulator(hag)
    goal = {"$goal": 2, "all": {"status": "finished"},
            "order": [{"holds": {"power": 7}, "before": {"status": "running"}}]}
    task = {"id": "keypad_microwave-t0001", "appliance": hag.id, "category": "microwave", "split": "bench",
            "instruction": "Cook at power 7 until done.", "initial": sim.to_dict(sim.initial_state()),
            "goal_conditions": goal, "plan_text": "press(power level, 3)\npress(start/+30 sec, 1)\nwait(30s)",
            "steps": 1}
    return Bench(tmp_path, {hag.id: hag}, [task], [])


@pytest.mark.parametrize("lines, success, completion", [
    (["press(power level, 3)", "press(start/+30 sec, 1)", "wait(30s)"], 1.0, 1.0),
    # the same end state, but the power was set after cooking: the ordering fails, the end condition holds
    (["press(start/+30 sec, 1)", "wait(30s)", "press(power level, 3)"], 0.0, 0.5),
])
def test_tracks_judge_ordering_on_the_trajectory(tmp_path: Path, lines: list[str], success: float,
                                                 completion: float) -> None:
    bench = _ordering_bench(tmp_path)
    planner = _Scripted(lines)
    [open_loop] = run_track("open_loop", bench, planner)
    assert open_loop["scores"]["sim_success"] == success
    assert open_loop["scores"]["sim_completion"] == completion
    [sequential] = run_track("sequential", bench, planner)
    assert sequential["scores"]["task_success"] == success
    assert sequential["scores"]["task_completion"] == completion


def test_the_oracle_plans_extended_goals(tmp_path: Path) -> None:
    bench = _ordering_bench(tmp_path)
    [record] = run_track("open_loop", bench, get_planner("oracle"))
    assert record["output"] == "press(power level, 3)\npress(start/+30 sec, 1)\nwait(30s)"
    assert record["scores"]["sim_success"] == 1.0
