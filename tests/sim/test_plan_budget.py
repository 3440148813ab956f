"""Typed planning verdicts: a plan, `unreachable` (GoalUnreachableError) or `unknown` (PlanBudgetError, the
states or the time budget), all SearchLimitErrors for older callers; and `mage plan`'s line and exit code."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.cli.app import main
from mage_cli.errors import GoalUnreachableError, PlanBudgetError, SearchLimitError
from mage_cli.hag.io import load_hag
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import shortest_plan

ROOT = Path(__file__).parent.parent.parent
MICROWAVE = ROOT / "examples" / "hag_v2" / "keypad_microwave.yaml"
TINY_OVEN = ROOT / "tests" / "fixtures" / "tiny_oven.yaml"
HARD = ("cook time=86min40s", "status=running", "power=3")  # 13 presses: more than a handful of states


def _setup(*clauses: str) -> tuple[Simulator, dict]:
    sim = Simulator(load_hag(MICROWAVE))
    return sim, dict(sim.resolve_condition(c) for c in clauses)


def test_states_budget_is_unknown() -> None:
    sim, goal = _setup(*HARD)
    with pytest.raises(PlanBudgetError) as caught:
        shortest_plan(sim, sim.initial_state(), goal, max_expansions=5)
    err = caught.value
    assert isinstance(err, SearchLimitError) and not isinstance(err, GoalUnreachableError)
    assert err.budget == "states" and err.states == 5 and err.seconds >= 0


def test_time_budget_is_unknown() -> None:
    sim, goal = _setup(*HARD)
    with pytest.raises(PlanBudgetError) as caught:
        shortest_plan(sim, sim.initial_state(), goal, time_limit=1e-6)
    assert caught.value.budget == "time" and caught.value.states >= 1 and caught.value.seconds > 0


def test_generous_budget_finds_the_plan() -> None:
    sim, goal = _setup("cook time=1min30s", "status=running")
    plan = shortest_plan(sim, sim.initial_state(), goal, max_expansions=10_000, time_limit=30)
    assert [str(a) for a in plan] == ["press(start/+30 sec, 3)"]


def test_unreachable_is_proved_not_searched() -> None:
    """The abstraction answers before any search: even a budget of one state gets the `unreachable` verdict."""
    sim, goal = _setup("entry field=cook_time", "status=running")
    with pytest.raises(GoalUnreachableError) as caught:
        shortest_plan(sim, sim.initial_state(), goal, max_expansions=1)
    assert caught.value.condition == "entry field=cook_time and status=running"
    assert "press(time cook) (which needs status one of idle, finished)" in caught.value.why


def test_v1_exhausted_search_is_unreachable() -> None:
    """A v1 HAG keeps its search; when every state was searched the verdict is `unreachable`, with a why."""
    sim = Simulator(load_hag(TINY_OVEN))
    state = sim.initial_state()
    goals = [{c: v} for c in sim.components if sim.domain(c) for v in sim.domain(c)]
    verdicts = []
    for goal in goals:
        try:
            shortest_plan(sim, state, goal)
            verdicts.append("plan")
        except GoalUnreachableError as err:
            assert err.condition and err.why
            verdicts.append("unreachable")
    assert "plan" in verdicts


@pytest.mark.parametrize(("args", "code", "start"), [
    (("-g", "cook time=1min30s", "-g", "status=running"), 0, "verdict: plan: 3 presses in 1 line"),
    (("-g", "entry field=clock", "-g", "status=running"), 3, "verdict: unreachable: entry field=clock and status=running: "),
    (("-g", "cook time>=100min"), 3, "verdict: unreachable: cook time at least 100min: cook time holds values"),
    ((*(x for c in HARD for x in ("-g", c)), "--max-states", "5"), 4, "verdict: unknown: the states budget ran out after 5"),
    ((*(x for c in HARD for x in ("-g", c)), "--time-limit", "0.001"), 4, "verdict: unknown: the time budget ran out"),
])
def test_cli_verdict_line_and_code(args: tuple[str, ...], code: int, start: str, capsys: pytest.CaptureFixture) -> None:
    assert main(["plan", str(MICROWAVE), *args]) == code
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(start), lines
    assert bool(captured.out.strip()) == (code == 0)
