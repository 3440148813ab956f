"""The `openai` planner against a local OpenAI-compatible server: prompt shape, scoring of its answers."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Iterator

import pytest

from mage_cli.eval.planners import PlannerError, PlanQuery, StepQuery, get_planner
from mage_cli.hag.io import load_hag
from tests.eval.chat_stub import ChatStub


_Server = ChatStub  # answers from a list or a function of the request; `.requests` records them


@pytest.fixture
def server() -> Iterator[_Server]:
    srv = _Server(["Sure:\nopen(oven door)\nrotate(timer knob, 5min, clockwise 30°)", "close(oven door)"])
    yield srv
    srv.httpd.shutdown()


def test_prompt_carries_manual_instruction_and_history(server: _Server, tiny_oven_path: Path, tmp_path: Path) -> None:
    hag = load_hag(tiny_oven_path)
    page = tmp_path / "page-01.png"
    page.write_bytes(b"\x89PNG fake")
    planner = get_planner("openai", endpoint=server.url, model="qwen-vl")
    plan = planner.plan(PlanQuery(hag=hag, instruction="Set 5 minutes.", manual_pages=("Turn the timer knob.",),
                                  manual_images=(str(page),), initial={"door": "closed", "timer": "t0"}))
    assert "rotate(timer knob, 5min, clockwise 30°)" in plan
    body = server.requests[0]["body"]
    assert server.requests[0]["path"] == "/v1/chat/completions" and body["model"] == "qwen-vl"
    content = body["messages"][1]["content"]
    assert content[0]["type"] == "image_url" and content[0]["image_url"]["url"].startswith("data:image/png;base64,")
    texts = "\n".join(c["text"] for c in content if c["type"] == "text")
    assert "Turn the timer knob." in texts and "Set 5 minutes." in texts and "oven door: closed" in texts
    step = planner.next_action(StepQuery(hag=hag, instruction="Set 5 minutes.", reference_plan=plan,
                                         history=("open(oven door)",), state={"door": "open"}))
    assert step == "close(oven door)"
    assert "Executed so far:\nopen(oven door)" in server.requests[1]["body"]["messages"][1]["content"][-1]["text"]


def test_unreachable_endpoint_is_a_planner_error(tiny_oven_path: Path) -> None:
    planner = get_planner("openai", endpoint="http://127.0.0.1:9/v1", retries=0)
    with pytest.raises(PlannerError) as info:
        planner.plan(PlanQuery(hag=load_hag(tiny_oven_path), instruction="x"))
    assert "planner endpoint http://127.0.0.1:9/v1/chat/completions failed" in info.value.one_line()


def _small_bench(hag, root: Path):
    """A one-appliance benchmark in memory: synthesized tasks and disturbance steps, and the manual's page
    text on disk (where planners' page text is read from)."""
    import random

    from mage_cli.eval.bench import Bench
    from mage_cli.library.manual import render_manual
    from mage_cli.synth.inject import Injector
    from mage_cli.synth.plans import SynthConfig, tasks_for_hag

    render_manual(dict(hag.raw), root / "manuals" / hag.id, images=False)
    tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=2, seed=5), "appliance.yaml")
    steps = [s for t in tasks for s in Injector(hag, none_share=0.0).records(t, random.Random(t["id"]))]
    return Bench(root, {hag.id: hag}, tasks, steps, [])


def _sent_images(request: dict) -> list[bytes]:
    import base64

    content = request["body"]["messages"][1]["content"]
    return [base64.b64decode(c["image_url"]["url"].split(",", 1)[1]) for c in content if c["type"] == "image_url"]


def _text(request: dict) -> str:
    return request["body"]["messages"][1]["content"][-1]["text"]


def test_planning_tracks_send_rendered_observations(tmp_path: Path) -> None:
    pytest.importorskip("pybullet")
    import io

    from PIL import Image

    from mage_cli.eval.images import Observations
    from mage_cli.eval.tracks import run_track
    from mage_cli.hag.io import load_hag_dict
    from mage_cli.library.variants import build_instance
    from mage_cli.sim.bullet.cache import RenderCache

    hag = load_hag_dict(build_instance("kettle", 0, 0))  # a laid-out appliance: its parts are drawn
    bench = _small_bench(hag, tmp_path / "bench")

    def follow_reference(body: dict) -> str:
        """The task's reference plan (plan queries) or its next step after the executed history."""
        text = body["messages"][1]["content"][-1]["text"]
        task = next(t for t in bench.tasks if f"Instruction: {t['instruction']}\n" in text)
        plan = task["plan_text"].splitlines()
        if "Executed so far:" not in text:
            return task["plan_text"]
        history = text.split("Executed so far:\n", 1)[1].split("\nAvailable actions:", 1)[0].splitlines()
        done = 0 if history == ["(nothing yet)"] else len(history)
        return plan[min(done, len(plan) - 1)]

    srv = _Server(follow_reference)
    try:
        planner = get_planner("openai", endpoint=srv.url, model="vl")
        assert planner.uses_images
        with Observations(tmp_path / "obs") as obs:
            open_loop = run_track("open_loop", bench, planner, observations=obs)
            closed = run_track("closed_loop", bench, planner, observations=obs)
            sequential = run_track("sequential", bench, planner, observations=obs)
        with RenderCache(tmp_path / "check") as cache:  # a second cache: the same states give the same PNGs
            initial = cache.image(hag, bench.tasks[0]["initial"]).read_bytes()
            disturbed = cache.image(hag, bench.steps[0]["state"]).read_bytes()
    finally:
        srv.httpd.shutdown()
    saved = lambda rel: (tmp_path / "obs" / rel).read_bytes()  # noqa: E731
    # Open loop: one request per task, its only image the rendered initial state (the state is not in the text).
    first = srv.requests[0]
    assert _sent_images(first) == [initial] == [saved(open_loop[0]["observation"])]
    assert Image.open(io.BytesIO(initial)).size == (224, 224)
    assert "Observation:" not in _text(first)
    assert open_loop[0]["scores"]["sim_success"] == 1.0
    # Closed loop: the image of the disturbed state.
    request = srv.requests[len(open_loop)]
    assert _sent_images(request) == [disturbed] == [saved(closed[0]["observation"])]
    assert "Current observation:" not in _text(request)
    # Sequential: per task a plan query (initial image), then a step query per turn with the image of the
    # state it was asked in, as the record lists them.
    asked = srv.requests[len(open_loop) + len(closed):]
    sent: list[bytes] = []
    for record in sequential:
        count = len(record["observations"])  # one step query per turn; the first turn sees the initial state
        plan_query, turns = asked[0], asked[1:1 + count]
        assert "Write the complete plan" in _text(plan_query) and _sent_images(plan_query) == [saved(record["observations"][0])]
        assert [_sent_images(t) for t in turns] == [[saved(rel)] for rel in record["observations"]]
        sent += [img for t in turns for img in _sent_images(t)]
        asked = asked[1 + len(turns):]
    assert len(set(sent)) >= 2  # the states changed, and so did the images
    assert _sent_images(srv.requests[len(open_loop) + len(closed) + 1]) == [initial]


def test_without_observations_the_state_goes_as_text(tiny_oven_path: Path, tmp_path: Path) -> None:
    from mage_cli.eval.tracks import run_track

    hag = load_hag(tiny_oven_path)
    bench = _small_bench(hag, tmp_path / "bench")
    srv = _Server(["open(oven door)"] * 10)
    try:
        records = run_track("open_loop", bench, get_planner("openai", endpoint=srv.url), limit=1)
    finally:
        srv.httpd.shutdown()
    assert records[0]["observation"] is None and _sent_images(srv.requests[0]) == []
    state = "open" if bench.tasks[0]["initial"].get("door") == "open" else "closed"
    assert f"Observation: oven door: {state}" in _text(srv.requests[0])


def test_cli_renders_observations_for_image_planners_only(bench, tmp_path: Path) -> None:
    pytest.importorskip("pybullet")
    from mage_cli.cli.app import main

    srv = _Server(["press(start button, 1)"] * 20)
    try:
        for flag, out in (([], tmp_path / "images"), (["--no-images"], tmp_path / "text")):
            assert main(["eval", "--planner", "openai", "--endpoint", srv.url, "--bench", str(bench.root),
                         "--track", "closed_loop", "--limit", "2", "--out", str(out), *flag]) in (0, None)
    finally:
        srv.httpd.shutdown()
    records = [json.loads(line) for line in (tmp_path / "images" / "closed_loop.records.jsonl").read_text().splitlines()]
    pngs = sorted((tmp_path / "images" / "observations").rglob("*.png"))
    assert len(records) == 2 and sorted(tmp_path / "images" / "observations" / r["observation"] for r in records) == pngs
    assert [len(_sent_images(r)) for r in srv.requests[:2]] == [1 + len(_page_images(bench, records[0])),
                                                               1 + len(_page_images(bench, records[1]))]
    assert all(r["observation"] is None for r in map(json.loads, (tmp_path / "text" / "closed_loop.records.jsonl")
                                                     .read_text().splitlines()))
    assert not (tmp_path / "text" / "observations").exists()
    assert json.loads((tmp_path / "text" / "run.json").read_text())["config"]["images"] is False


def _page_images(bench, record: dict) -> list[Path]:
    return sorted((bench.root / "manuals" / record["appliance"] / "pages").glob("page-*.png"))[:12]
