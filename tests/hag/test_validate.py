"""`mage validate` semantics: each kind of broken HAG gets its own one-line `file:line: message`."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.cli.app import main
from mage_cli.errors import HagError
from mage_cli.hag.io import load_hag, problems_in_file

# kind -> (text to replace, replacement, expected line, expected words in the message)
BROKEN = {
    "unsupported schema_version": ("schema_version: 1", "schema_version: 7", 1, "schema_version 7 is not supported"),
    "missing schema_version": ("schema_version: 1\n", "", 1, "no schema_version"),
    "YAML syntax error": ("  brand: Testco", "  brand: [Testco", 8, "YAML syntax error"),
    "duplicate key": ("  model: TO-1", "  model: TO-1\n  model: TO-2", 9, "duplicate key 'model'"),
    "unknown action": ("{from: closed, to: open, action: open}", "{from: closed, to: open, action: kick}", 31,
                       "unknown action 'kick'"),
    "dangling edge target": ("{from: t10, to: t5, action: rotate", "{from: t10, to: t50, action: rotate", 51,
                             "edge to 't50' is not a state"),
    "unreachable state": ("        - {from: t5, to: t10, action: rotate, direction: clockwise, angle: 30}\n", "", 46,
                          "'t10' of 'timer' is unreachable"),
    "unknown page type": ("type: product_overview", "type: advert", 15, "'advert' is not one of"),
    "cites a missing page": ("pages: [2, 3]\n    provenance: {page: 3, status: verified, by: test}\n    states:\n"
                             "      type: momentary", "pages: [2, 9]\n    provenance: {page: 3, status: verified, by: test}"
                             "\n    states:\n      type: momentary", 55, "cites page 9"),
    "duplicate part id": ("  - id: start\n", "  - id: timer\n", 52, "duplicate id 'timer'"),
    "duplicate name": ("    name: start button", "    name: Timer Knob", 53, "name 'Timer Knob' is used by both"),
    "condition on unknown component": ("requires: {door: closed, timer", "requires: {lid: closed, timer", 61,
                                       "unknown component 'lid'"),
    "effect sets unknown value": ("set: {status: running}", "set: {status: cooking}", 63,
                                  "'status' has no value 'cooking'"),
    "rotate edge without angle": ("{from: t5, to: t0, action: rotate, direction: counterclockwise, angle: 30}",
                                  "{from: t5, to: t0, action: rotate}", 49, "rotate edge needs direction and angle"),
    "binary edge without complement": ("        - {from: open, to: closed, action: close}\n", "", 31,
                                       "no complementary edge"),
    "unknown initial state": ("initial: t0", "initial: t99", 42, "initial state 't99' is not a node"),
    "object at unknown location": ("locations: [counter, rack]", "locations: [counter, shelf]", 74,
                                   "unknown location 'shelf'"),
    "missing provenance": ("    provenance: {page: 3, status: verified, by: test}\n    states:\n      type: binary",
                           "    states:\n      type: binary", 18, "'provenance' is a required property"),
    "name with a comma": ("name: timer knob", "name: timer, knob", 34, "without commas"),
    "wrong page_count": ("page_count: 3", "page_count: 4", 12, "page_count is 4 but 3 pages"),
}


@pytest.mark.parametrize("kind", sorted(BROKEN))
def test_broken_hag_gets_one_line_error(kind: str, tiny_oven_text: str, tmp_path: Path) -> None:
    old, new, line, words = BROKEN[kind]
    assert old in tiny_oven_text, "the mutation must apply to the fixture"
    path = tmp_path / "broken.yaml"
    path.write_text(tiny_oven_text.replace(old, new, 1), encoding="utf-8")
    problems = problems_in_file(path)
    assert problems, f"{kind}: not detected"
    first = problems[0]
    assert first.startswith(f"{path}:{line}: "), first
    assert words in first, first
    assert "\n" not in first


def test_fixture_is_valid(tiny_oven_path: Path) -> None:
    assert problems_in_file(tiny_oven_path) == []
    assert load_hag(tiny_oven_path).id == "tiny_oven"


def test_load_refuses_broken_file_with_location(tiny_oven_text: str, tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(tiny_oven_text.replace("schema_version: 1", "schema_version: 3"), encoding="utf-8")
    with pytest.raises(HagError) as info:
        load_hag(path)
    line = info.value.one_line()
    assert line.startswith(f"{path}:1: schema_version 3 is not supported (this mage reads hag versions 1 and 2)")
    assert "upgrade mage" in line


def test_cli_validate_reports_and_exits_1(tiny_oven_text: str, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    good = tmp_path / "good.yaml"
    good.write_text(tiny_oven_text, encoding="utf-8")
    bad = tmp_path / "bad.yaml"
    bad.write_text(tiny_oven_text.replace("action: open}", "action: kick}"), encoding="utf-8")
    assert main(["validate", str(good)]) == 0
    assert main(["validate", str(tmp_path / "*.yaml")]) == 1
    out, err = capsys.readouterr()
    assert out.strip().splitlines() == [f"{bad}:31: unknown action 'kick' (appliance actions: press, hold, rotate, "
                                        "open, close, push, pull, lift, lower, set, toggle)"]
    assert "Traceback" not in err
    assert "2 file(s) checked, 1 problem(s)" in err


def test_cli_validate_missing_file(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["validate", str(tmp_path / "nope.yaml")]) == 1
    out, _ = capsys.readouterr()
    assert out.strip() == f"{tmp_path / 'nope.yaml'}: no such file (fix: check the path)"


def test_a_program_timed_by_a_part_without_nodes_is_a_problem_not_a_crash() -> None:
    import copy

    from mage_cli.hag.validate import check_hag
    from mage_cli.library.variants import build_instance

    data = copy.deepcopy(build_instance("microwave", 100))
    timer = next(p for p in data["parts"] if p["id"] == data["logic"]["program"]["duration"]["part"])
    timer["states"] = {"type": "continuous"}
    messages = [p.message for p in check_hag(data)]
    assert any("is not a part whose states have values" in m for m in messages)
