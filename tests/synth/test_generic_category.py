"""A category outside the library's 22 (a baby-bottle washer, `tests/fixtures/bottle_washer.yaml`) through the
pipeline: it validates, synth-plans draws its tasks from the generic templates, every plan replays in the
simulator, and `mage plan --goal` plans on its printed labels (quoted in the plan text where needed)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mage_cli.cli.app import main
from mage_cli.hag.io import load_hag, problems_in_file
from mage_cli.library.registry import ALL_CATEGORIES
from mage_cli.plan.text import format_plan, parse_plan
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.synth.plans import SynthConfig, tasks_for_hag
from mage_cli.synth.templates import TEMPLATE_DIR, TemplateError, templates_for

FIXTURE = Path(__file__).parent.parent / "fixtures" / "bottle_washer.yaml"


def test_fixture_is_a_valid_v2_hag_of_a_new_category(capsys: pytest.CaptureFixture) -> None:
    hag = load_hag(FIXTURE)
    assert hag.category == "bottle_washer" and hag.category not in ALL_CATEGORIES
    assert not (TEMPLATE_DIR / "bottle_washer.yaml").exists()
    assert problems_in_file(FIXTURE) == []
    assert main(["validate", str(FIXTURE)]) == 0
    assert "1 file(s) checked, 0 problem(s)" in capsys.readouterr().err


def test_generic_templates_stand_in_for_a_category_without_templates() -> None:
    tset = templates_for("bottle_washer", TEMPLATE_DIR, generic=True)
    assert tset.generic and tset.category == "bottle_washer"
    ids = {t.id for t in tset.templates}
    assert any(i.startswith("generic.") for i in ids) and any(i.startswith("common.") for i in ids)
    with pytest.raises(TemplateError, match="no templates for category 'bottle_washer'"):
        templates_for("bottle_washer", TEMPLATE_DIR)  # without the fallback (a v1 HAG) the rule stays


def test_a_template_folder_without_generic_templates_uses_the_shipped_ones(tmp_path: Path) -> None:
    (tmp_path / "microwave.yaml").write_text((TEMPLATE_DIR / "microwave.yaml").read_text(encoding="utf-8"))
    tset = templates_for("bottle_washer", tmp_path, generic=True)
    assert tset.source == str(TEMPLATE_DIR / "_generic.yaml")
    assert tset.templates == templates_for("bottle_washer", TEMPLATE_DIR, generic=True).templates


def test_synthesis_draws_verified_tasks_from_the_generic_templates() -> None:
    hag = load_hag(FIXTURE)
    records = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=30, seed=3), str(FIXTURE))
    assert len(records) >= 25
    assert {r["template"].split(".")[0] for r in records} <= {"generic", "common"}
    assert any(r["template"].startswith("generic.") for r in records)
    sim = Simulator(hag)
    quoted = 0
    for record in records:
        assert record["category"] == "bottle_washer"
        actions = parse_plan(record["plan_text"])
        assert format_plan(actions) == record["plan_text"]
        end, _, refusal = sim.run(sim.from_dict(record["initial"]), actions)
        assert refusal is None and sim.satisfies(end, record["goal_conditions"]), record["id"]
        quoted += '"' in record["plan_text"]
    assert quoted  # labels with commas and parentheses are quoted in plan text
    starts = [r for r in records if "press(Start/Pause, 1)" in r["plan_text"].splitlines()]
    assert starts and all('push("water tank (1/2 L)")' in r["plan_text"] for r in starts)  # the tank comes first
    again = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=30, seed=3), str(FIXTURE))
    assert json.dumps(again) == json.dumps(records)


def test_cli_synth_plans_on_the_new_category(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "plans.jsonl"
    assert main(["synth-plans", str(FIXTURE), "-n", "6", "-o", str(out)]) == 0
    records = [json.loads(line) for line in out.read_text(encoding="utf-8").splitlines()]
    assert len(records) == 6 and all(r["appliance"] == "bottle_washer_demo" for r in records)


def test_plan_goal_on_printed_labels(capsys: pytest.CaptureFixture) -> None:
    capsys.readouterr()
    assert main(["plan", str(FIXTURE), "--goal", "status=running", "--goal", "program=Dry only, 45 °C",
                 "--goal", "dry time=45min"]) == 0
    plan = capsys.readouterr().out.strip()
    assert plan.splitlines() == ["press(Dry time +, 3)", 'press("Program (P)", 1)', 'pull("water tank (1/2 L)")',
                                 'push("water tank (1/2 L)")', "press(Start/Pause, 1)"]
    hag = load_hag(FIXTURE)
    sim = Simulator(hag)
    end, _, refusal = sim.run(sim.initial_state(), parse_plan(plan))
    assert refusal is None
    assert sim.to_dict(end)["program"] == "dry" and sim.to_dict(end)["status"] == "running"


def test_start_without_water_is_refused_with_the_manuals_words() -> None:
    sim = Simulator(load_hag(FIXTURE))
    _, _, refusal = sim.run(sim.initial_state(), parse_plan("press(Start/Pause, 1)"))
    assert refusal is not None and "fill the water tank (1/2 L)" in refusal.message
