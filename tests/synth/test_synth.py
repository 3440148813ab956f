"""synth-plans and inject over the whole library: plans reach goals, corrections get back on the plan."""

from __future__ import annotations

import json
import random
import re
import statistics
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest

from mage_cli.cli.app import main
from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.model import Hag
from mage_cli.fileio import dump_yaml
from mage_cli.library.registry import ALL_CATEGORIES
from mage_cli.library.variants import build_instance
from mage_cli.plan.action import Action
from mage_cli.plan.text import format_plan, parse_plan
from mage_cli.schemas import validator
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import distance
from mage_cli.synth.inject import Injector
from mage_cli.synth.plans import SynthConfig, tasks_for_hag

INDICES = (0, 9)


@pytest.fixture(scope="module")
def library_records() -> list[tuple[Simulator, list[dict], list[dict]]]:
    out = []
    for category in ALL_CATEGORIES:
        for index in INDICES:
            hag = load_hag_dict(build_instance(category, index))
            tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=12, seed=3))
            injector = Injector(hag)
            steps = [s for t in tasks for s in injector.records(t, random.Random(t["id"]))]
            out.append((Simulator(hag), tasks, steps))
    return out


def test_every_plan_reaches_its_goal(library_records: list) -> None:
    for sim, tasks, _ in library_records:
        assert len(tasks) >= 10, f"{sim.hag.id}: too few tasks"
        for task in tasks:
            assert not list(validator("task").iter_errors(task))
            actions = [Action.from_json(a) for a in task["plan"]]
            assert format_plan(actions) == task["plan_text"] and parse_plan(task["plan_text"]) == actions
            end, done, refusal = sim.run(sim.from_dict(task["initial"]), actions)
            assert refusal is None, (task["id"], refusal)
            assert sim.to_record(end) == task["goal"]
            assert sim.satisfies(end, task["goal_conditions"])


def test_long_horizon_tasks_are_common(library_records: list) -> None:
    steps = [t["steps"] for _, tasks, _ in library_records for t in tasks]
    assert statistics.mean(steps) >= 6
    assert sum(s >= 8 for s in steps) / len(steps) >= 0.3


def test_corrections_return_to_the_plan(library_records: list) -> None:
    kinds: Counter = Counter()
    for sim, _, steps in library_records:
        for record in steps:
            assert not list(validator("closed_loop").iter_errors(record))
            kinds[record["disturbance"]["kind"]] += 1
            state = sim.from_dict(record["state"])
            expected = record["expected_state"]
            fixed = sim.apply(state, Action.from_json(record["corrective_action"]))
            assert fixed.ok, (record["id"], fixed.refusal)
            if record["disturbance"]["kind"] == "none":
                assert state == sim.from_dict(expected)
                continue
            assert state != sim.from_dict(expected)
            # the correction is on a shortest way back to the state the plan expected
            assert distance(sim, fixed.state, expected) == len(record["recovery"]) - 1
            end, _, refusal = sim.run(state, parse_plan("\n".join(record["recovery"])))
            assert refusal is None and sim.to_record(end) == expected
    assert set(kinds) == {"none", "binary_flip", "mis_touch", "rotation_deviation"}, kinds


def _hag_files(tmp_path: Path) -> list[str]:
    paths = []
    for category, index in (("microwave", 3), ("toaster", 9), ("kettle", 12)):
        path = tmp_path / f"{category}.yaml"
        path.write_text(dump_yaml(build_instance(category, index)), encoding="utf-8")
        paths.append(str(path))
    return paths


def _run(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mage_cli", *args], capture_output=True, text=True, input=stdin,
                          timeout=300)


def test_cli_same_seed_same_bytes_and_pipes(tmp_path: Path) -> None:
    paths = _hag_files(tmp_path)
    first = _run("synth-plans", *paths, "-n", "8", "--seed", "5")
    again = _run("synth-plans", "-", "-n", "8", "--seed", "5", stdin="\n".join(paths) + "\n")
    other = _run("synth-plans", *paths, "-n", "8", "--seed", "6")
    assert first.returncode == 0, first.stderr
    assert first.stdout == again.stdout
    assert first.stdout != other.stdout
    assert len(first.stdout.splitlines()) == 24
    closed = _run("inject", "-", stdin=first.stdout)
    assert closed.returncode == 0, closed.stderr
    assert closed.stdout == _run("inject", "-", stdin=first.stdout).stdout
    records = [json.loads(line) for line in closed.stdout.splitlines()]
    assert records and all(r["task"].startswith(r["appliance"]) for r in records)


def test_bad_inputs_give_one_line_and_write_nothing(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    paths = _hag_files(tmp_path)
    out = tmp_path / "plans.jsonl"
    bad_templates = tmp_path / "templates"
    bad_templates.mkdir()
    (bad_templates / "microwave.yaml").write_text("schema_version: 1\ncategory: microwave\ntemplates:\n"
                                                  "  - id: microwave.x\n    skeleton: [fly]\n    task: [go]\n")
    cases = [
        (["synth-plans", paths[0], "--templates", str(bad_templates), "-o", str(out)], "microwave.yaml:5"),
        (["synth-plans", str(tmp_path / "missing.yaml"), "-o", str(out)], "no such file"),
        (["synth-plans", str(tmp_path / "nothing-*.yaml"), "-o", str(out)], "no such file"),
    ]
    broken = tmp_path / "broken.yaml"
    # microwave 3 is a keypad panel, a v2 file: any supported version becomes an unsupported one
    broken.write_text(re.sub(r"^schema_version: \d+$", "schema_version: 9", Path(paths[0]).read_text(), flags=re.M))
    cases.append((["synth-plans", paths[1], str(broken), "-o", str(out)], "schema_version 9 is not supported"))
    for argv, words in cases:
        capsys.readouterr()
        assert main(argv) == 1, argv
        err = capsys.readouterr().err.strip()
        assert words in err and len(err.splitlines()) == 1 and "Traceback" not in err, err
        assert not out.exists()
    empty = _run("synth-plans", stdin="")
    assert empty.returncode == 1 and "no HAG files given" in empty.stderr
    garbage = _run("inject", "-", stdin="not json\n")
    assert garbage.returncode == 1 and "<stdin>:1: not JSON" in garbage.stderr


def test_a_v1_hag_of_a_category_without_templates_gets_the_generic_ones(tmp_path: Path) -> None:
    # a category outside the library's 22 is not an error anywhere in the pipeline, v1 files included
    source = Path(__file__).resolve().parents[2] / "examples" / "hag" / "microwave.yaml"
    unknown = tmp_path / "juicer.yaml"
    unknown.write_text(source.read_text(encoding="utf-8").replace("category: microwave", "category: juicer"))
    out = tmp_path / "tasks.jsonl"
    assert main(["synth-plans", str(unknown), "-n", "8", "-o", str(out)]) == 0
    records = [json.loads(line) for line in out.read_text().splitlines()]
    assert records and all(r["category"] == "juicer" for r in records)
    assert all(r["template"].split(".")[0] in ("generic", "common") for r in records)


# ----- HAG v2 numeric fields (issue 12): a mis-touch is one step off, or a neighbouring keypad digit


def _first_v2(category: str, style: str) -> Hag:
    for index in range(60):
        data = build_instance(category, index)
        if data["instance"]["style"] == style and data["schema_version"] == 2:
            return load_hag_dict(data)
    raise AssertionError(f"no v2 {category} {style} in the first 60 instances")


@pytest.mark.parametrize("category, style", [("bread_machine", "lcd_keys"), ("microwave", "keypad"),
                                             ("oven", "range_keypad"), ("kettle", "base_presets")])
def test_v2_mis_touches_are_one_step_off_or_a_neighbouring_digit(category: str, style: str) -> None:
    from mage_cli.synth.inject import KEYPAD_NEIGHBOURS

    hag = _first_v2(category, style)
    sim = Simulator(hag)
    injector = Injector(hag)
    seen = Counter()
    for task in tasks_for_hag(hag, SynthConfig(tasks_per_appliance=26, seed=5)):
        actions = [Action.from_json(a) for a in task["plan"]]
        path = sim.trajectory(sim.from_dict(task["initial"]), actions)
        for before, action, expected in zip(path.states, actions, path.states[1:]):
            for kind, part, detail, disturbed in injector.disturbances(before, action, expected):
                if kind != "mis_touch":
                    continue
                moved = [v for v in sim.numerics if disturbed[sim.index[v]] != expected[sim.index[v]]]
                if detail.startswith("typed "):
                    wrong, right = detail.split()[1], detail.split()[4].rstrip(":")
                    assert wrong in KEYPAD_NEIGHBOURS[right], detail
                    assert injector.digit_of[part][1] == right
                    seen["digit"] += 1
                elif moved and not isinstance(expected[sim.index[moved[0]]], str) \
                        and injector.digit_of.get(part) is None:
                    (var,) = moved
                    numeric = sim.numerics[var]
                    have, want = disturbed[sim.index[var]], expected[sim.index[var]]
                    assert have in (numeric.shift(want, 1), numeric.shift(want, -1)), (detail, have, want)
                    assert f"shows {numeric.display_text(have)} instead of {numeric.display_text(want)}" in detail
                    seen["step"] += 1
    assert seen["digit" if "keypad" in style else "step"] > 0, seen


def test_v2_recovery_gets_back_onto_the_plan() -> None:
    for category, style in (("microwave", "keypad"), ("bread_machine", "lcd_keys")):
        hag = _first_v2(category, style)
        sim = Simulator(hag)
        injector = Injector(hag, none_share=0.0)
        records = [r for t in tasks_for_hag(hag, SynthConfig(tasks_per_appliance=26, seed=6))
                   for r in injector.records(t, random.Random(t["id"])) if r["disturbance"]["kind"] == "mis_touch"]
        assert records, category
        for record in records:
            end, _, refusal = sim.run(sim.from_dict(record["state"]), parse_plan("\n".join(record["recovery"])))
            assert refusal is None and sim.satisfies(end, record["expected_state"]), record["id"]
            if category == "bread_machine" and record["disturbance"]["detail"].startswith("pressed") and \
                    "timer delay" in record["disturbance"]["detail"]:
                # one step too far on a +/- timer: the press-counting planner steps back once with the other key
                assert len(record["recovery"]) == 1 and record["recovery"][0].endswith(", 1)"), record["recovery"]
