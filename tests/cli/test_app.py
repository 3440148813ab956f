"""The `mage` command line: help, pending stages, plan/sim, library generation (resumable, deterministic)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from mage_cli.cli.app import main

STAGES = ("collect", "annotate", "synth-plans", "inject", "train", "eval", "robot")


def run_mage(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mage_cli", *args], capture_output=True, text=True, input=stdin,
                          timeout=300)


def test_help_lists_every_subcommand() -> None:
    result = run_mage("--help")
    assert result.returncode == 0
    for name in (*STAGES, "validate", "library", "plan", "sim", "actions"):
        assert f"  {name} " in result.stdout, name


def test_eval_with_a_missing_checkpoint_is_one_clear_line() -> None:
    result = run_mage("eval", "--track", "sequential", "--model", "no-such-ckpt/")
    assert result.returncode == 1 and result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "no-such-ckpt" in lines[0] and "fix:" in lines[0]


def test_robot_with_an_unknown_noise_level_is_one_clear_line(tiny_oven_path: Path, tmp_path: Path) -> None:
    result = run_mage("robot", "run", str(tiny_oven_path), "--out", str(tmp_path / "ep"), "--noise", "loud")
    assert result.returncode == 1 and result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "loud" in lines[0] and "off, low, high" in lines[0]


def test_plan_then_sim_reaches_goal(tiny_oven_path: Path) -> None:
    planned = run_mage("plan", str(tiny_oven_path), "-g", "status=finished", "-g", "baking tray=oven rack")
    assert planned.returncode == 0, planned.stderr
    lines = planned.stdout.strip().splitlines()
    assert len(lines) == 7 and "press(start button, 1)" in lines
    executed = run_mage("sim", str(tiny_oven_path), "-g", "status=finished", "-g", "tray=rack", stdin=planned.stdout)
    assert executed.returncode == 0, executed.stderr
    states = [json.loads(line) for line in executed.stdout.splitlines()]
    assert states[-1]["state"]["status"] == "finished" and states[-1]["state"]["tray"] == "rack"


def test_sim_refusal_is_one_line(tiny_oven_path: Path, tmp_path: Path) -> None:
    plan = tmp_path / "plan.txt"
    plan.write_text("open(door)\npress(start button, 1)\n", encoding="utf-8")
    result = run_mage("sim", str(tiny_oven_path), str(plan))
    assert result.returncode == 1
    assert result.stderr.strip() == (f"error: {plan}:2: press(start button, 1) refused (guard_violated): "
                                     "start button: close the door and set a time first (fix: correct this step of the plan)")
    assert "Traceback" not in result.stderr


def test_bad_goal_names_fix(tiny_oven_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["plan", str(tiny_oven_path), "-g", "timer knob=7min"]) == 1
    err = capsys.readouterr().err
    assert "timer knob has no position '7min'" in err and "use one of: 0min, 5min, 10min" in err


def test_unknown_category_suggests(capsys: pytest.CaptureFixture) -> None:
    assert main(["library", "show", "microwav"]) == 1
    assert "did you mean 'microwave'" in capsys.readouterr().err


def test_library_show_validates(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["library", "show", "microwave", "--index", "4"]) == 0
    path = tmp_path / "m.yaml"
    path.write_text(capsys.readouterr().out, encoding="utf-8")
    assert main(["validate", str(path)]) == 0
