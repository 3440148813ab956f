"""HAG v2 programs and timers: each misuse is reported as `file:line: message` with the fix; v1 files
cannot use them."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.hag.io import load_hag, problems_in_file
from mage_cli.hag.program import Const, Per, Read, Sum, Table

FIXTURES = Path(__file__).parent.parent / "fixtures"
TIME = FIXTURES / "v2_time.yaml"
SOAK = "        duration: {table: {by: menu, values: {white: 20min, quick: 5min}}}\n"
COOK = "        duration: {sum: [{variable: hours}, {variable: minutes}]}\n"
WARM = "    keep_warm: {for: 12h}\n"
TIMER = "    - {id: hour_moves_on, when: {mode: set_hour}, after: 5s, effects: {set: {mode: set_minute}}}\n"

# kind -> (replacements (old, new), the text whose (last) line the problem must name, words in the problem);
# None: the first line of the last replacement
BROKEN: dict[str, tuple[list[tuple[str, str]], str | None, str]] = {
    "unknown variable in a sum": ([(COOK, COOK.replace("variable: hours", "variable: hourz"))], None,
                                  "unknown variable 'hourz' in a duration"),
    "enum variable as a duration": ([(COOK, COOK.replace("variable: hours", "variable: menu"))], None,
                                    "'menu' is not a digits or duration variable"),
    "table missing a value of its key": ([(SOAK, SOAK.replace(", quick: 5min", ""))], None,
                                         "the table by 'menu' has no duration for 'quick'; add them or a `default`"),
    "table with a value its key does not have": ([(SOAK, SOAK.replace("quick: 5min", "quick: 5min, brown: 1h"))], None,
                                                 "'menu' has no value 'brown'"),
    "table keyed by a number": ([(SOAK, SOAK.replace("by: menu", "by: hours"))], None,
                                "a table is keyed by an enum variable or a part with states; 'hours' is not one"),
    "table by two keys missing an inner value": (
        [(SOAK, "        duration: {table: {by: [menu, size], values: {white: {small: 20min, large: 30min}, "
                "quick: {small: 5min}}}}\n")], None, "the table by 'size' has no duration for 'large'"),
    "duration without a unit": ([(WARM, "    keep_warm: {for: 12}\n")], None,
                                "12 has no unit; write a duration such as 12s, 12min or 12h"),
    "duration that is not one": ([(WARM, "    keep_warm: {for: twelve hours}\n")], None, "bad duration 'twelve hours'"),
    "negative time": ([(TIMER, TIMER.replace("after: 5s", "after: -5s"))], None, "-5s is negative; times must be positive"),
    "zero time": ([(TIMER, TIMER.replace("after: 5s", "after: 0s"))], None, "a duration of 0s never lasts"),
    "timer without after": ([(TIMER, TIMER.replace("after: 5s, ", ""))], None,
                            "timer 'hour_moves_on' needs `after`: how long until it fires, e.g. after: 5s"),
    "timer that never fires": ([(TIMER, TIMER.replace("after: 5s", "after: {infinite: true}"))], None,
                               "timer 'hour_moves_on' would never fire"),
    "timer on an unknown component": ([(TIMER, TIMER.replace("when: {mode: set_hour}", "when: {mood: set_hour}"))], None,
                                      "condition names unknown component 'mood'"),
    "timer effects on an unknown value": ([(TIMER, TIMER.replace("mode: set_minute", "mode: set_second"))], None,
                                          "'mode' has no value 'set_second'"),
    "timer restarted by an unknown part": ([(TIMER, TIMER.replace("after: 5s", "after: 5s, restart: {parts: [dial]}"))],
                                           0, "timer restart names unknown part 'dial'"),
    "two timers with one id": ([(TIMER, TIMER + TIMER.replace("mode: set_hour", "mode: normal"))],
                               "    - {id: hour_moves_on, when: {mode: normal}",
                               "two timers are called 'hour_moves_on'"),
    "infinite run with on_finish": ([(COOK, "        duration: {infinite: true}\n"),
                                     (WARM, "    on_finish: {set: {mode: normal}}\n")], None,
                                    "an infinite program never finishes, so on_finish never applies"),
    "keep_warm on a program that never finishes": ([(COOK, "        duration: {infinite: true}\n")], "    keep_warm:",
                                                   "keep_warm follows the program's end, but this program never finishes"),
    "infinite stage before another": ([(SOAK, "        duration: {infinite: true}\n")], None,
                                      "stage 'soak' never ends, so the stages after it never run"),
    "keep_warm with on_finish setting the status": ([(WARM, WARM + "    on_finish: {set: {status: idle}}\n")], "    on_finish:",
                                                    "drop the status from on_finish"),
    "stage variable without a stage id": ([("values: [none, soak, cook]", "values: [none, soak]")], "    stage: stage",
                                          "stage variable 'stage' has no value 'cook'"),
    "remaining not a duration variable": ([("    remaining: time_left\n", "    remaining: menu\n")], None,
                                          "remaining 'menu' is not a duration variable"),
    "remaining read by a duration": ([("    remaining: time_left\n", "    remaining: hours\n")], None,
                                     "a duration reads it; show the time left in a variable of its own"),
    "delay status the status variable lacks": ([("    delay: {duration: {variable: delay}}\n",
                                                 "    delay: {duration: {variable: delay}, status: waiting}\n")], None,
                                               "needs the value 'waiting' for the delayed start"),
    "two kinds in one duration": ([(COOK, "        duration: {value: 5min, variable: hours}\n")], None,
                                  "a duration needs exactly one of value, part, variable, sum, table, per, infinite, "
                                  "not value and variable"),
    "format without a variable": ([(COOK, "        duration: {value: 5min, format: mmss}\n")], None,
                                  "format reads a digits variable; it goes with `variable`"),
    "per on an enum variable": ([(COOK, "        duration: {per: {variable: menu, each: 100, takes: 2min}}\n")], None,
                                "per reads a number variable (a weight, a quantity); 'menu' is not one"),
    "both duration and stages": ([("    stage: stage\n", "    duration: 1h\n    stage: stage\n")], "    status: status",
                                 "a program needs either `duration` or `stages` (not both)"),
}


@pytest.fixture
def text() -> str:
    return TIME.read_text(encoding="utf-8")


def test_fixture_is_valid() -> None:
    assert problems_in_file(TIME) == []
    hag = load_hag(TIME)
    program = hag.program
    assert [s.id for s in program.stages] == ["soak", "cook"]
    assert program.stages[0].duration == Table(("menu",), {("white",): Const(1200), ("quick",): Const(300)})
    assert program.stages[1].duration == Sum((Read("hours", "variable"), Read("minutes", "variable")))
    assert program.keep_warm.duration == Const(12 * 3600) and program.keep_warm.status == "keep_warm"
    assert program.delay.status == "delayed" and program.remaining == "time_left"
    assert [t.id for t in hag.timers] == ["hour_moves_on", "minute_confirms"]


@pytest.mark.parametrize("kind", sorted(BROKEN))
def test_misuse_gets_file_and_line(kind: str, text: str, tmp_path: Path) -> None:
    replacements, marker, words = BROKEN[kind]
    broken = text
    for old, new in replacements:
        assert broken.count(old) == 1, f"{kind}: the mutation must apply once to the fixture"
        broken = broken.replace(old, new)
    path = tmp_path / "broken.yaml"
    path.write_text(broken, encoding="utf-8")
    problems = problems_in_file(path)
    hits = [p for p in problems if words in p]
    assert hits, f"{kind}: expected {words!r} in {problems}"
    line = broken[:broken.rindex(marker or replacements[-1][1])].count("\n") + 1
    assert hits[0].startswith(f"{path}:{line}: "), (hits[0], line)
    assert "\n" not in hits[0]


def test_per_reads_each_in_the_variables_unit(text: str, tmp_path: Path) -> None:
    broken = text.replace("  - {id: menu,", "  - {id: weight, name: weight, type: number, min: 100, max: 2000, "
                                           "step: 100, unit: g, initial: 500}\n  - {id: menu,")
    broken = broken.replace(COOK, "        duration: {per: {variable: weight, each: 100 s, takes: 2min}}\n")
    path = tmp_path / "per.yaml"
    path.write_text(broken, encoding="utf-8")
    problems = problems_in_file(path)
    assert any("each:" in p and "'s'" in p for p in problems), problems
    good = broken.replace("each: 100 s", "each: 100 g")
    path.write_text(good, encoding="utf-8")
    assert problems_in_file(path) == []
    assert load_hag(path).program.stages[1].duration == Per("weight", 100.0, 120)


def test_v1_file_cannot_use_timers_or_stages(text: str, tmp_path: Path) -> None:
    oven = (FIXTURES / "tiny_oven.yaml").read_text(encoding="utf-8")
    assert "logic:" in oven
    path = tmp_path / "v1.yaml"
    path.write_text(oven.replace("logic:\n", "logic:\n  timers:\n    - {id: t, after: 5s, effects: {}}\n", 1),
                    encoding="utf-8")
    problems = problems_in_file(path)
    assert problems and "schema_version 2 only" in problems[0], problems
    line = oven[:oven.index("logic:\n")].count("\n") + 2  # the first key inside logic: the timers
    assert problems[0].startswith(f"{path}:{line}: ")
    as_v1 = text.replace("schema_version: 2", "schema_version: 1")
    path.write_text(as_v1, encoding="utf-8")
    assert any("schema_version 2 only" in p for p in problems_in_file(path))
