"""schema_version 2 HAGs in the pybullet scene and the Gymnasium env: numeric displays drawn from the
values, numeric actions (`press(plus, 5)`), and a panel laid out for HAGs written without a layout."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.library.variants import build_instance
from mage_cli.sim.bullet.autolayout import auto_layout, needs_layout
from mage_cli.sim.bullet.env import ApplianceEnv
from mage_cli.sim.bullet.render import part_boxes, part_mask, render
from mage_cli.sim.bullet.scene import ApplianceScene

ROOT = Path(__file__).resolve().parents[3]
FIXTURE = ROOT / "tests" / "fixtures" / "tiny_v2.yaml"


def _tiny_with_display() -> dict:
    """tiny_v2 (no part has a layout) with a display of its cook time, temperature and clock."""
    data = yaml.safe_load(FIXTURE.read_text(encoding="utf-8"))
    data["parts"].append({"id": "display", "name": "display", "kind": "display",
                          "provenance": {"page": 2, "status": "verified", "by": "test"},
                          "shows": ["cook_time", "temp", "clock", "status"], "states": {"type": "display"}})
    return data


def _overlap(a: dict, b: dict) -> bool:
    return a["x"] < b["x"] + b["w"] and b["x"] < a["x"] + a["w"] and a["y"] < b["y"] + b["h"] and b["y"] < a["y"] + a["h"]


def test_a_v2_hag_without_layout_gets_a_panel_without_overlaps() -> None:
    hag = load_hag_dict(_tiny_with_display())
    assert needs_layout(hag)
    laid = auto_layout(hag)
    assert [p.id for p in laid.parts] == [p.id for p in hag.parts]
    rects = {p.id: dict(p.layout) for p in laid.parts}
    for pid, rect in rects.items():
        assert rect["face"] in ("front", "top")
        assert 0 <= rect["x"] and rect["x"] + rect["w"] <= 1 and 0 <= rect["y"] and rect["y"] + rect["h"] <= 1, pid
        assert rect["w"] > 0.02 and rect["h"] > 0.02, pid
    ids = sorted(rects)
    assert not [(a, b) for a in ids for b in ids if a < b and rects[a]["face"] == rects[b]["face"]
                and _overlap(rects[a], rects[b])]
    assert rects["door"]["x"] + rects["door"]["w"] <= rects["display"]["x"]  # controls beside the door
    assert auto_layout(hag) == laid  # deterministic


@pytest.mark.parametrize("hag", [
    load_hag_dict(build_instance("microwave", 3)),  # v1: as before
    load_hag(ROOT / "examples" / "hag_v2" / "keypad_microwave.yaml"),  # v2 with its own layout
], ids=["v1", "v2_laid_out"])
def test_hags_with_a_layout_are_left_alone(hag) -> None:
    assert not needs_layout(hag) and auto_layout(hag) is hag


def test_every_part_of_a_v2_hag_without_layout_is_drawn() -> None:
    hag = load_hag_dict(_tiny_with_display())
    with ApplianceScene(hag) as scene:
        assert set(scene.parts) == {p.id for p in hag.parts}
        boxes = part_boxes(scene, render(scene, "front", 224))
        visible = {pid for pid, box in boxes.items() if "box" in box}
        assert visible == {p.id for p in hag.parts}
        assert scene.display_text["display"] == ("0:00", "150°C  12:00")


TASK = {"id": "tiny_v2_t0", "appliance": "tiny_v2", "instruction": "Cook for 50 seconds.", "initial": {},
        "goal_conditions": {"cook_time": 50, "status": "running"}}


def test_env_steps_numeric_actions_and_the_display_pixels_follow() -> None:
    env = ApplianceEnv(hags=[_tiny_with_display()], size=224)  # digits need pixels
    try:
        obs0, info = env.reset(seed=0, options={"task": TASK})
        assert info["state"]["cook_time"] == 0
        obs1, reward, terminated, _, info = env.step("press(plus, 5)")
        assert info["valid"] and info["state"]["cook_time"] == 50 and not terminated
        scene = env.scene("tiny_v2")
        assert scene.display_text["display"] == ("0:50", "150°C  12:00")
        assert not np.array_equal(obs0["image"], obs1["image"])
        obs2, _, _, _, info = env.step("press(temperature up, 3)")  # 6 steps of 10 from 150 wrap past 200
        assert info["state"]["temp"] == 100 and scene.display_text["display"][1] == "100°C  12:00"
        obs3, _, _, _, info = env.step("press(digit 1, 2)")  # 0:50 then 1 1 is 50:11, past the 10 min maximum
        assert not info["valid"] and info["refusal_kind"] == "bad_parameter"
        assert info["state"]["cook_time"] == 50 and np.array_equal(obs3["image"], obs2["image"])
        _, reward, terminated, _, info = env.step("press(start, 1)")
        assert terminated and reward == 1.0 and scene.display_text["display"][1].endswith("RUN")
    finally:
        env.close()


def test_only_the_display_region_changes_between_two_values() -> None:
    hag = load_hag_dict(_tiny_with_display())
    with ApplianceScene(hag) as scene:
        before = render(scene, "front", 224)
        scene.set_state({"cook_time": 90, "temp": 180})
        assert scene.display_text["display"] == ("1:30", "180°C  12:00")
        after = render(scene, "front", 224)
        mask = part_mask(scene, before, "display")
        changed = np.any(before.rgb != after.rgb, axis=2)
        assert changed[mask].sum() > 20 and not changed[~mask].any()
        scene.set_state({"cook_time": 0, "temp": 150})
        assert np.array_equal(render(scene, "front", 224).rgb, before.rgb)


def test_a_v2_example_in_the_env_types_a_time_on_its_keypad() -> None:
    hag = load_hag(ROOT / "examples" / "hag_v2" / "keypad_microwave.yaml")
    task = {"id": "kp_t0", "appliance": hag.id, "instruction": "Cook 1:30 at power 7.", "initial": {},
            "goal_conditions": {"cook_time": 90, "power": 7, "status": "running"}}
    env = ApplianceEnv(hags=[hag], size=64)
    try:
        env.reset(seed=0, options={"task": task})
        texts = []
        for line in ("press(time cook, 1)", "press(digit 1, 1)", "press(digit 3, 1)", "press(digit 0, 1)",
                     "press(power level, 3)", "press(start/+30 sec, 1)"):
            _, reward, terminated, _, info = env.step(line)
            assert info["valid"], (line, info["refusal"])
            texts.append(env.scene(hag.id).display_text["display"])
        assert [t[0] for t in texts] == ["0:00", "0:01", "0:13", "1:30", "1:30", "1:30"]
        assert texts[-1][1] == "7  RUN" and terminated and reward == 1.0
    finally:
        env.close()
