"""The paper's string metrics behave as the authors' code does; simulator metrics accept equivalent plans."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.errors import ResolveError
from mage_cli.eval.metrics import closed_loop_rule, exact_match, execute, iou, metrics, sim_completion, sim_success, step_match
from mage_cli.hag.io import load_hag
from mage_cli.sim.symbolic.engine import Simulator

REFERENCE = "open(oven door)\nrotate(timer knob, 5min, clockwise 30°)\nclose(oven door)"


def test_exact_match_folds_whitespace_and_case() -> None:
    assert exact_match("Open(oven  door)\nrotate(timer knob,5min,clockwise 30°)\nclose(oven door)", REFERENCE) == 1.0
    assert exact_match("Sure! open(oven door) rotate(timer knob, 5min, clockwise 30°) close(oven door)", REFERENCE) == 1.0
    assert exact_match("open(oven door)\nclose(oven door)", REFERENCE) == 0.0


def test_step_match_counts_the_correct_prefix_without_folding() -> None:
    assert step_match("open(oven door)\nrotate(timer knob, 5min, clockwise 60°)\nclose(oven door)", REFERENCE) == 1 / 3
    assert step_match("open(oven  door)", REFERENCE) == 0.0  # no whitespace folding here, as in the authors' code
    assert step_match(REFERENCE, REFERENCE) == 1.0


def test_closed_loop_rule_ignores_the_middle_argument() -> None:
    ref = "rotate(timer knob, 5min, clockwise 30°)"
    assert closed_loop_rule("rotate(timer knob, 10min, clockwise 30°)\nwait(5min)", ref) == 1.0
    assert closed_loop_rule("rotate(timer knob, 5min, clockwise 60°)", ref) == 0.0
    assert closed_loop_rule("press(start button, 1)", "press(start button, 2)") == 0.0
    assert closed_loop_rule("garbage", ref) == 0.0


def test_simulator_metrics_accept_equivalent_plans(tiny_oven_path: Path) -> None:
    sim = Simulator(load_hag(tiny_oven_path))
    initial = sim.to_dict(sim.initial_state())
    goal = {"timer": "t5", "tray": "rack"}
    reference = "pick(baking tray)\nopen(door)\nmove(baking tray, counter, oven rack)\nplace(baking tray, oven rack)\n" \
                "rotate(timer knob, 5min, clockwise 30°)"
    reordered = "rotate(timer knob, 5min, clockwise 30°)\nopen(door)\npick(baking tray)\n" \
                "move(baking tray, counter, oven rack)\nplace(baking tray, oven rack)"
    assert sim_success(sim, initial, goal, reference) == sim_success(sim, initial, goal, reordered) == 1.0
    assert exact_match(reordered, reference) == 0.0
    assert sim_completion(sim, initial, goal, "rotate(timer knob, 5min, clockwise 30°)\npress(start button, 1)") == 0.5
    end, done, why = execute(sim, initial, "open(door)\nfly(away)\nclose(door)")
    assert done == 1 and end["door"] == "open" and "unknown action 'fly'" in why


def test_iou_and_registry() -> None:
    assert iou([0, 0, 10, 10], [0, 0, 10, 10]) == 1.0
    assert iou([0, 0, 10, 10], [5, 0, 15, 10]) == pytest.approx(1 / 3)
    assert iou(None, [0, 0, 1, 1]) == 0.0
    assert metrics.get("exact_match") is exact_match
    with pytest.raises(ResolveError) as info:
        metrics.get("step_mach")
    assert "did you mean 'step_match'" in info.value.one_line()
