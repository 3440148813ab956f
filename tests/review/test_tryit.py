"""mage_cli.review.tryit: the simulator on the draft under review, its actions, displays and plans."""

from __future__ import annotations

import copy

import yaml

from mage_cli.review.model import Review
from mage_cli.review.tryit import TryIt, split_goal
from tests.review.drafts import FIXTURES, tiny_draft


def test_the_state_and_the_actions_of_each_part() -> None:
    tryit = TryIt()
    tryit.load(tiny_draft())
    view = tryit.view()
    assert view.error is None and dict(view.state)["door"] == "closed"
    actions = dict(view.actions)
    assert actions["oven door"] == ("open(oven door)",) and "press(start button, 1)" in actions["start button"]
    assert tryit.apply("open(oven door)") == "open(oven door): door=open"
    assert dict(tryit.view().state)["door"] == "open" and tryit.view().actions[0][1] == ("close(oven door)",)
    assert "refused" in tryit.apply("press(start button, 1)")  # the door is open and no time is set
    assert "no part" in tryit.apply("open(oven lid)") or "refused" in tryit.apply("open(oven lid)")


def test_plans_and_verdicts() -> None:
    tryit = TryIt()
    tryit.load(tiny_draft())
    result = tryit.plan("status=running")
    assert result.verdict == "plan" and result.lines == ("rotate(timer knob, 5min, clockwise 30°)", "press(start button, 1)")
    assert tryit.plan("door=open; status=running").verdict == "unreachable"  # the rule stops it when the door opens
    assert tryit.plan("door=ajar").verdict == "error"
    assert split_goal("door=open;\nstatus=running ;") == ["door=open", "status=running"]


def test_the_state_follows_the_draft_and_survives_an_edit() -> None:
    review = Review(tiny_draft(), by="ann")
    tryit = TryIt()
    tryit.load(review.data)
    tryit.apply("open(oven door)")
    review.accept("parts/door")
    tryit.load(review.data)
    assert dict(tryit.view().state)["door"] == "open"
    review.edit_part("parts/door", name="oven door", kind="door", states="type: binary\n")  # the states are gone
    tryit.load(review.data)
    error = tryit.view().error
    assert error.startswith("parts/door/states: a binary part needs nodes") and "Edit" in error


def test_displays_show_what_display_lines_gives() -> None:
    hag = yaml.safe_load((FIXTURES / "tiny_v2.yaml").read_text())
    draft = copy.deepcopy(hag)
    draft.pop("split")
    draft["draft"] = {"stage": "annotated", "by": "test"}
    draft["parts"].append({"id": "display", "name": "display", "kind": "display", "shows": ["cook_time", "temp", "clock"],
                           "states": {"type": "display"}, "provenance": {"status": "proposed", "by": "test"}})
    tryit = TryIt()
    tryit.load(draft)
    view = tryit.view()
    assert view.error is None and view.displays and view.displays == (("display", "0:00", "150°C  12:00"),)
