"""`mage eval` past one process: tracks on Ray workers (each loads the bench and makes the planner) and
the openai planner's queries in threads give the same records as one process."""

from __future__ import annotations

import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Iterator

import pytest

from mage_cli.eval.bench import Bench
from mage_cli.eval.images import Observations
from mage_cli.eval.planners import get_planner
from mage_cli.eval.runner import EvalError, PlannerSpec, TrackRunner
from mage_cli.executor import make_executor

TRACKS = ("grounding", "open_loop", "closed_loop", "sequential")


class _SlowServer:
    """Answers each chat request after `delay` s with the reference plan of the task it names (or, for
    a step query, the reference step after the executed history); counts requests in flight."""

    def __init__(self, bench: Bench, delay: float) -> None:
        self.in_flight = self.most = 0
        plans = {t["instruction"]: t["plan_text"].splitlines() for t in bench.tasks}
        plans.update({s["instruction"]: s["reference_plan"].splitlines() for s in bench.steps})
        lock = threading.Lock()
        outer = self

        def answer(text: str) -> str:
            plan = next((p for instruction, p in plans.items() if f"Instruction: {instruction}\n" in text), ["wait(1s)"])
            if "Executed so far:" not in text:
                return "\n".join(plan)
            done = text.split("Executed so far:\n", 1)[1].split("\n", 1)[0]
            history = text.split("Executed so far:\n", 1)[1].split("\nCurrent observation:", 1)[0]
            count = 0 if done == "(nothing yet)" else len(history.split("\nAvailable actions:", 1)[0].splitlines())
            return plan[min(count, len(plan) - 1)]

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802
                with lock:
                    outer.in_flight += 1
                    outer.most = max(outer.most, outer.in_flight)
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                reply = json.dumps({"choices": [{"message": {
                    "content": answer(body["messages"][1]["content"][-1]["text"])}}]}).encode()
                time.sleep(delay)
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(reply)))
                self.end_headers()
                self.wfile.write(reply)
                with lock:
                    outer.in_flight -= 1

            def log_message(self, *args: object) -> None:
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()


@pytest.fixture
def slow_server(bench: Bench) -> Iterator[_SlowServer]:
    server = _SlowServer(bench, delay=0.05)
    yield server
    server.httpd.shutdown()


def test_concurrent_openai_queries_give_the_same_records(bench: Bench, slow_server: _SlowServer) -> None:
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
                                                 slow_server: _SlowServer) -> None:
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
