"""HAG v2 (numeric variables): every misuse gets its own `file:line: message`; v1 files read unchanged."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.errors import HagError
from mage_cli.hag.io import load_hag, problems_in_file

FIXTURES = Path(__file__).parent.parent / "fixtures"
EXAMPLES = Path(__file__).parent.parent.parent / "examples"

# kind -> (text to replace, replacement, words expected in the first problem). The expected line is the
# line where the replacement starts in the mutated file.
BROKEN = {
    "min above max": ("    min: 100\n", "    min: 300\n", "min 300 is above max 200"),
    "step does not divide the range": ("    step: 10\n    unit", "    step: 30\n    unit", "step 30 does not divide"),
    "initial out of range": ("    initial: 150\n", "    initial: 250\n", "outside its range 100..200"),
    "initial off the step grid": ("    initial: 150\n", "    initial: 155\n", "not min plus whole steps of 10"),
    "numeric variable without max": ("    max: 200\n", "", "needs max"),
    "duration bound without unit": ("    max: 10min\n", "    max: 600\n", "600 has no unit"),
    "clock time not quoted": ("    min: \"1:00\"\n", "    min: 1:00\n", "in quotes"),
    "unit on a duration": ("    step: 10s\n", "    step: 10s\n    unit: s\n", "drop unit"),
    "entry that does not fit the type": ("    unit: °C\n", "    unit: °C\n    entry: hhmm\n",
                                          "entry hhmm reads digits as a time or duration, not a number"),
    "numeric keys on an enum": ("values: [idle, running, finished], initial: idle}",
                                "values: [idle, running, finished], initial: idle, step: 2}",
                                "step is for number, duration and time variables, not enum"),
    "inc names an unknown variable": ("effects: {inc: cook_time}", "effects: {inc: cook_tme}",
                                      "'cook_tme' is an unknown component"),
    "inc names a non-numeric variable": ("effects: {inc: cook_time}", "effects: {inc: status}",
                                         "'status' is not a numeric variable"),
    "dec names a part": ("effects: {dec: {cook_time: 1}}", "effects: {dec: {door: 1}}",
                         "dec needs a numeric variable"),
    "add names a non-numeric variable": ("effects: {add: {cook_time: 1min}}", "effects: {add: {status: 1min}}",
                                         "add needs a numeric variable"),
    "add without a unit": ("effects: {add: {cook_time: 1min}}", "effects: {add: {cook_time: 60}}",
                           "60 has no unit"),
    "add in the wrong unit": ("effects: {inc: {temp: 2}}", "effects: {add: {temp: 30s}}",
                              "is in 's', but the variable counts in '°C'"),
    "add off the step": ("effects: {add: {cook_time: 1min}}", "effects: {add: {cook_time: 15s}}",
                         "not a whole number of steps of 10s"),
    "keypad on an enum variable": ("effects: {append: {cook_time: \"1\"}}", "effects: {append: {status: \"1\"}}",
                                   "append needs a digits variable or a numeric variable with a keypad entry"),
    "keypad on a numeric variable without entry": ("effects: {append: {cook_time: \"1\"}}",
                                                   "effects: {append: {temp: \"1\"}}", "has no `entry`"),
    "keypad typing a letter": ("effects: {append: {cook_time: \"1\"}}", "effects: {append: {cook_time: \"x\"}}",
                               "a keypad types digits"),
    "set outside the range": ("effects: {set: {status: idle, temp: 150}", "effects: {set: {status: idle, temp: 250}",
                              "set 'temp' to 250, outside its range"),
    "set a duration without unit": ("effects: {set: {status: idle, temp: 150}",
                                    "effects: {set: {status: idle, cook_time: 30}", "30 has no unit"),
    "comparison on a part": ("requires: {door: closed, cook_time: {ge: 10s}}", "requires: {door: {ge: 1}}",
                             "'door' is not a numeric variable"),
    "comparison without unit": ("requires: {door: closed, cook_time: {ge: 10s}}",
                                "requires: {door: closed, cook_time: {ge: 10}}", "10 has no unit"),
    "unknown comparison": ("requires: {door: closed, cook_time: {ge: 10s}}",
                           "requires: {door: closed, cook_time: {atleast: 10s}}", "comparisons ge, gt, le, lt"),
}


@pytest.fixture
def tiny_v2_text() -> str:
    return (FIXTURES / "tiny_v2.yaml").read_text(encoding="utf-8")


def test_fixture_is_valid() -> None:
    assert problems_in_file(FIXTURES / "tiny_v2.yaml") == []
    hag = load_hag(FIXTURES / "tiny_v2.yaml")
    assert hag.schema_version == 2 and hag.counts_presses
    assert hag.variable("cook_time").numeric.max == 600
    assert hag.variable("clock").initial == 12 * 3600


@pytest.mark.parametrize("kind", sorted(BROKEN))
def test_misuse_gets_file_and_line(kind: str, tiny_v2_text: str, tmp_path: Path) -> None:
    old, new, words = BROKEN[kind]
    assert tiny_v2_text.count(old) >= 1, "the mutation must apply to the fixture"
    text = tiny_v2_text.replace(old, new, 1)
    line = tiny_v2_text[:tiny_v2_text.index(old)].count("\n") + 1 + (new.startswith("    step: 10s\n") or
                                                                       new.startswith("    unit: °C\n"))
    path = tmp_path / "broken.yaml"
    path.write_text(text, encoding="utf-8")
    problems = problems_in_file(path)
    assert problems, f"{kind}: not detected"
    first = problems[0]
    assert words in first, first
    if kind not in ("numeric variable without max", "unknown comparison"):
        assert first.startswith(f"{path}:{line}: "), first
    assert "\n" not in first


def test_v1_file_cannot_declare_numeric_variables(tiny_v2_text: str, tmp_path: Path) -> None:
    path = tmp_path / "v1.yaml"
    path.write_text(tiny_v2_text.replace("schema_version: 2", "schema_version: 1"), encoding="utf-8")
    problems = problems_in_file(path)
    assert problems and "'duration' is not one of ['enum', 'digits']" in problems[0]
    assert problems[0].startswith(f"{path}:19: ")


def test_unknown_version_refused_with_fix(tiny_v2_text: str, tmp_path: Path) -> None:
    path = tmp_path / "v9.yaml"
    path.write_text(tiny_v2_text.replace("schema_version: 2", "schema_version: 9"), encoding="utf-8")
    with pytest.raises(HagError) as info:
        load_hag(path)
    line = info.value.one_line()
    assert line.startswith(f"{path}:1: schema_version 9 is not supported (this mage reads hag versions 1 and 2)")
    assert "fix: upgrade mage" in line
    path.write_text(tiny_v2_text.replace("schema_version: 2", "schema_version: 0"), encoding="utf-8")
    assert "set schema_version: 2" in problems_in_file(path)[0]


def test_v1_files_read_unchanged(tiny_oven_path: Path) -> None:
    """Every v1 example still validates and loads as version 1: the typed model is v2, v1 a subset."""
    for path in sorted((EXAMPLES / "hag").glob("*.yaml")) + [tiny_oven_path]:
        assert problems_in_file(path) == [], path
        hag = load_hag(path)
        assert hag.schema_version == 1 and not hag.counts_presses and hag.numerics == {}


def test_v2_examples_are_valid_and_small() -> None:
    paths = sorted((EXAMPLES / "hag_v2").glob("*.yaml"))
    assert paths
    for path in paths:
        assert problems_in_file(path) == [], path
        assert len(path.read_text(encoding="utf-8").splitlines()) <= 300, path


# ----- labels as real panels print them (v2), the v1 name rule, categories outside the library's 22

PANEL_LABELS = [("    name: plus\n", '    name: "Start/+30 sec, quick"\n'),
                ("    name: minus\n", "    name: Pizza (12\")\n"),
                ("{id: open, label: open}", "{id: open, label: 'open (1/2 way): 180 °C'}"),
                ("{id: status, name: status,", "{id: status, name: \"status, \\\"run\\\" (P)\",")]


def _with_labels(text: str) -> str:
    for old, new in PANEL_LABELS:
        assert old in text, old
        text = text.replace(old, new, 1)
    return text


def test_v2_names_and_labels_may_hold_commas_parentheses_and_quotes(tiny_v2_text: str, tmp_path: Path) -> None:
    path = tmp_path / "labels.yaml"
    path.write_text(_with_labels(tiny_v2_text), encoding="utf-8")
    assert problems_in_file(path) == []
    hag = load_hag(path)
    names = {p.id: p.name for p in hag.parts}
    assert names["plus"] == "Start/+30 sec, quick" and names["minus"] == 'Pizza (12")'
    assert hag.variable("status").name == 'status, "run" (P)'


def test_v1_keeps_its_name_rule_with_file_and_line(tiny_oven_path: Path, tmp_path: Path) -> None:
    text = tiny_oven_path.read_text(encoding="utf-8")
    name = next(line for line in text.splitlines() if line.strip().startswith("name:") and "(" not in line)
    path = tmp_path / "v1.yaml"
    path.write_text(text.replace(name, name.rstrip() + " (main), left", 1), encoding="utf-8")
    line = text[:text.index(name)].count("\n") + 1
    problems = problems_in_file(path)
    assert problems and problems[0].startswith(f"{path}:{line}: ")
    assert "must be a name without commas, parentheses or line breaks" in problems[0]


def test_v2_name_with_a_line_break_is_refused_with_its_line(tiny_v2_text: str, tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    text = tiny_v2_text.replace("    name: plus\n", '    name: "plus\\nminus"\n', 1)
    path.write_text(text, encoding="utf-8")
    line = text[:text.index('"plus\\nminus"')].count("\n") + 1
    problems = problems_in_file(path)
    assert problems and problems[0].startswith(f"{path}:{line}: ") and "must be a name on one line" in problems[0]


def test_any_id_shaped_category_is_accepted(tiny_v2_text: str, tmp_path: Path) -> None:
    path = tmp_path / "washer.yaml"
    for version in ("2", "1"):
        text = tiny_v2_text.replace("category: microwave", "category: bottle_washer")
        if version == "1":  # a v1 file of a new category (no numeric variables)
            text = (FIXTURES / "tiny_oven.yaml").read_text(encoding="utf-8")
            text = text.replace(f"category: {load_hag(FIXTURES / 'tiny_oven.yaml').category}", "category: juicer")
        assert "category: bottle_washer" in text or "category: juicer" in text
        path.write_text(text, encoding="utf-8")
        assert problems_in_file(path) == [], version
    path.write_text(tiny_v2_text.replace("category: microwave", "category: Bottle Washer"), encoding="utf-8")
    problems = problems_in_file(path)
    assert problems and "an id of lowercase letters, digits and _" in problems[0] and f"{path}:3: " in problems[0]
