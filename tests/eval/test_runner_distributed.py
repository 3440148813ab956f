"""`mage eval` past one process: tracks on Ray workers (each loads the bench and makes the planner) and
the openai planner's queries in threads give the same records as one process."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Callable, Iterator

import pytest

from mage_cli.eval.bench import Bench
from mage_cli.eval.images import Observations
from mage_cli.eval.planners import get_planner
from mage_cli.eval.runner import EvalError, PlannerSpec, TrackRunner
from mage_cli.executor import make_executor
from tests.eval.chat_stub import ChatStub

TRACKS = ("grounding", "open_loop", "closed_loop", "sequential")


def _reference_answers(bench: Bench) -> Callable[[dict], str]:
    """A chat answer for each request: the reference plan of the task it names, or for a step query the
    reference step after the executed history."""
    plans = {t["instruction"]: t["plan_text"].splitlines() for t in bench.tasks}
    plans.update({s["instruction"]: s["reference_plan"].splitlines() for s in bench.steps})

    def answer(body: dict) -> str:
        text = body["messages"][1]["content"][-1]["text"]
        plan = next((p for instruction, p in plans.items() if f"Instruction: {instruction}\n" in text), ["wait(1s)"])
        if "Executed so far:" not in text:
            return "\n".join(plan)
        history = text.split("Executed so far:\n", 1)[1].split("\nAvailable actions:", 1)[0]
        history = history.split("\nCurrent observation:", 1)[0]
        count = 0 if history.startswith("(nothing yet)") else len(history.splitlines())
        return plan[min(count, len(plan) - 1)]

    return answer


@pytest.fixture
def slow_server(bench: Bench) -> Iterator[ChatStub]:
    server = ChatStub(_reference_answers(bench), delay=0.05)
    yield server
    server.close()


def test_concurrent_openai_queries_give_the_same_records(bench: Bench, slow_server: ChatStub) -> None:
    planner = get_planner("openai", endpoint=slow_server.url, model="stub")
    serial = {name: TrackRunner(bench, planner).run(name, limit=12) for name in ("open_loop", "sequential")}
    assert slow_server.most == 1
    threaded = {name: TrackRunner(bench, planner, concurrency=8).run(name, limit=12)
                for name in ("open_loop", "sequential")}
    assert threaded == serial
    assert slow_server.most > 1  # several requests really were in flight at once
    assert sum(r["scores"]["sim_success"] for r in serial["open_loop"]) > 6  # the stub answers real plans


def test_concurrency_is_refused_for_planners_that_compute(bench: Bench) -> None:
    with pytest.raises(EvalError) as info:
        TrackRunner(bench, get_planner("oracle"), concurrency=4)
    assert "--concurrency" in info.value.one_line() and "openai" in info.value.one_line()


def test_cli_refuses_concurrency_with_the_oracle(bench: Bench, capsys: pytest.CaptureFixture[str]) -> None:
    from mage_cli.cli.app import main

    assert main(["eval", "--bench", str(bench.root), "--concurrency", "4", "--limit", "1"]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("error: --concurrency:")


def test_tracks_on_ray_workers_match_one_process(ray_runtime, bench: Bench, tmp_path: Path,
                                                 slow_server: ChatStub) -> None:
    oracle = get_planner("oracle")
    local = {name: TrackRunner(bench, oracle).run(name, limit=8) for name in TRACKS}
    with make_executor("ray") as executor:
        runner = TrackRunner(bench, oracle, executor=executor, spec=PlannerSpec("oracle", {}))
        remote = {name: runner.run(name, limit=8, journal=tmp_path / f"{name}.records.jsonl") for name in TRACKS}
        assert remote == local
        assert json.loads((tmp_path / "open_loop.records.jsonl").read_text().splitlines()[0]) == local["open_loop"][0]
        # an image planner on the workers: they render the observations into the shared folder
        spec = PlannerSpec("openai", {"endpoint": slow_server.url, "model": "stub"})
        planner = get_planner("openai", **spec.options)
        with Observations(tmp_path / "obs-local") as obs:
            here = TrackRunner(bench, planner, observations=obs).run("closed_loop", limit=4)
        with Observations(tmp_path / "obs-ray") as obs:
            there = TrackRunner(bench, planner, observations=obs, executor=executor, spec=spec).run("closed_loop", limit=4)
    assert there == here and all(r["observation"] for r in there)
    pngs = lambda root: {p.relative_to(root): p.read_bytes() for p in root.rglob("*.png")}  # noqa: E731
    assert pngs(tmp_path / "obs-ray") == pngs(tmp_path / "obs-local") != {}
