"""Robot episodes: a mis-press under noise is recovered in the closed loop, seeded runs replay byte for
byte, and `mage robot run` writes its folder (closed loop and a plan open loop)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pytest.importorskip("pybullet")

from mage_cli.eval.planners import get_planner  # noqa: E402
from mage_cli.hag.io import load_hag_dict  # noqa: E402
from mage_cli.library.variants import build_instance  # noqa: E402
from mage_cli.robot.episode import EpisodeConfig, run_episode  # noqa: E402
from mage_cli.robot.noise import Noise, noise_level  # noqa: E402
from mage_cli.schemas import iter_errors  # noqa: E402
from mage_cli.synth.plans import SynthConfig, tasks_for_hag  # noqa: E402
from tests.cli.test_app import run_mage  # noqa: E402

ROOT = Path(__file__).parent.parent.parent
KETTLE = ROOT / "examples" / "hag" / "kettle.yaml"


def press_task(category: str) -> tuple:
    hag = load_hag_dict(build_instance(category, 0), category)
    tasks = [t for t in tasks_for_hag(hag, SynthConfig(tasks_per_appliance=10))
             if t["plan"] and all(a["name"] == "press" for a in t["plan"])]
    return hag, tasks[0]


def test_a_neighbouring_key_pressed_under_noise_is_recovered_by_the_oracle() -> None:
    # the coffee machine's six keys sit 39 mm apart: aimed with 12 mm of offset noise, some presses land
    # on a neighbour, which the joints register; the oracle sees the real state and plans around it
    hag, task = press_task("coffee_machine")
    noise = Noise(offset=0.012, depth=0.2)
    for seed in range(12):
        episode = run_episode(hag, task, get_planner("oracle"), EpisodeConfig(noise=noise, noise_name="custom", seed=seed))
        wrong = [r for r in episode.results if r.failure == "wrong_part"]
        if wrong:
            assert any(not r.startswith(wrong[0].action.split(",")[0]) for r in wrong[0].registered)
            assert episode.success and episode.ended == "goal"
            assert len(episode.results) > len(task["plan"])  # steps were added to undo the mis-press
            return
    pytest.fail("no seed in 0..11 pressed a neighbouring key")


def test_a_seeded_noisy_episode_replays_byte_for_byte(tmp_path: Path) -> None:
    hag, task = press_task("kettle")
    config = EpisodeConfig(noise=noise_level("high"), noise_name="high", seed=5, frame_every=120)
    for run in ("a", "b"):
        run_episode(hag, task, get_planner("oracle"), config, tmp_path / run)
    for name in ("steps.jsonl", "episode.json", "episode.gif", "sheet.png", "observations/step_000.png"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    record = json.loads((tmp_path / "a" / "episode.json").read_text())
    assert list(iter_errors("robot_episode", record)) == []
    for line in (tmp_path / "a" / "steps.jsonl").read_text().splitlines():
        assert list(iter_errors("robot_step", json.loads(line))) == []


def test_robot_run_writes_the_episode_folder_closed_loop_and_open_loop(tmp_path: Path) -> None:
    closed = run_mage("robot", "run", str(KETTLE), "--out", str(tmp_path / "closed"), "--no-gif",
                      "--task", "kettle_00012-t0001")  # lower the jug, push the switch lever, wait
    assert closed.returncode == 0, closed.stderr
    summary = json.loads(closed.stdout)
    assert summary["success"] and summary["mode"] == "closed_loop" and summary["planner"] == "oracle"
    assert {p.name for p in (tmp_path / "closed").iterdir()} >= {"steps.jsonl", "episode.json", "timings.json", "sheet.png",
                                                                 "observations"}
    # replayed open loop, the actions the closed loop ran (its retries included) give the same episode
    executed = [json.loads(line)["action"] for line in (tmp_path / "closed" / "steps.jsonl").read_text().splitlines()]
    plan = tmp_path / "plan.txt"
    plan.write_text("\n".join(executed) + "\n")
    opened = run_mage("robot", "run", str(KETTLE), "--out", str(tmp_path / "open"), "--plan", str(plan),
                      "--task", summary["task"]["id"])
    assert opened.returncode == 0, opened.stderr
    record = json.loads(opened.stdout)
    assert record["mode"] == "open_loop" and record["planner"] is None and record["steps"] == len(executed)
    assert record["success"] and record["sim_seconds"] == summary["sim_seconds"]
    assert (tmp_path / "open" / "episode.gif").read_bytes()[:6] == b"GIF89a"


def test_robot_reach_lists_every_operable_part() -> None:
    result = run_mage("robot", "reach", str(KETTLE))
    assert result.returncode == 0, result.stderr
    lines = [json.loads(line) for line in result.stdout.splitlines()]
    assert "placement" in lines[0]
    parts = {line["part"]: line for line in lines[1:]}
    assert parts and all(line["reachable"] for line in parts.values())
    assert {"press"} <= {line["primitive"] for line in parts.values()}
