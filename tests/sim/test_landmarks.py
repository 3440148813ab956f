"""The v2 search's bounds: the landmark bound, the per-component press tables and the relevance projection.

Each bound must stay admissible (never above the true presses left), or the planner stops returning shortest
plans; random panels with cycling menus, focus fields chosen by a key, +/- keys on the focused field, a guarded
start, hold-to-repeat and a rule check that against brute force."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.landmarks import landmarks_for
from mage_cli.sim.symbolic.numeric_search import PRESS, independent_groups, numeric_planner, press_bound, presses
from mage_cli.sim.symbolic.search import _abstraction, _heuristic_for, shortest_plan
from sim_testkit import PROV, assert_shortest_in_presses, fewest_single_presses, press_key

EXAMPLES = Path(__file__).parent.parent.parent / "examples" / "hag_v2"


def _menu_key(values: list[str]) -> dict[str, Any]:
    """A key that steps `menu` round its values, one edge per value (selected by `when`)."""
    edges = [{"action": "press", "when": {"menu": v}, "effects": {"set": {"menu": values[(i + 1) % len(values)]}}}
             for i, v in enumerate(values)]
    return {"id": "menu_key", "name": "menu key", "kind": "button", "provenance": PROV,
            "states": {"type": "momentary", "edges": edges}}


@st.composite
def panels(draw: st.DrawFn) -> tuple[dict[str, Any], dict[str, Any]]:
    """A random panel: a cycling menu, two numeric fields behind a focus chosen by a key, +/- on the focused
    field, a start guarded on the menu and a field, sometimes a rule and a reset key; and a goal on it."""
    menu = [f"m{i}" for i in range(draw(st.integers(2, 5)))]
    size = draw(st.integers(3, 8))
    variables = [
        {"id": "status", "name": "status", "type": "enum", "values": ["idle", "running", "paused"]},
        {"id": "menu", "name": "menu", "type": "enum", "values": menu, "initial": draw(st.sampled_from(menu))},
        {"id": "a", "name": "a", "type": "number", "min": 0, "max": size - 1, "at_end": draw(st.sampled_from(["clamp", "wrap"]))},
        {"id": "b", "name": "b", "type": "number", "min": 0, "max": size - 1, "at_end": "clamp"},
        {"id": "field", "name": "field", "type": "focus", "fields": ["a", "b"], "initial": "none"},
    ]
    plus = press_key("plus", {"inc": "@field"}, {"status": "idle"})
    if draw(st.booleans()):  # hold-to-repeat: the touch is a press, then a step every `every` while held
        every = draw(st.sampled_from(["0.5s", "1s"]))
        plus["states"]["edges"].append({"action": "hold", "duration": "1s", "repeat": {"every": every},
                                        "requires": {"status": "idle"}, "effects": {"inc": "@field"}})
    parts = [_menu_key(menu), press_key("select", {"next": "field"}), plus]
    if draw(st.booleans()):
        parts.append(press_key("minus", {"dec": "@field"}, {"status": "idle"}))
    start_guard: dict[str, Any] = {"status": "idle"}
    if draw(st.booleans()):
        start_guard["menu"] = draw(st.lists(st.sampled_from(menu), min_size=1, max_size=len(menu), unique=True))
    if draw(st.booleans()):
        start_guard["a"] = {"ge": draw(st.integers(0, size - 1))}
    parts.append(press_key("start", {"set": {"status": "running", "field": "none"}}, start_guard))
    if draw(st.booleans()):
        parts.append(press_key("cancel", {"set": {"status": "idle"}, "clear": ["a", "b"]}))
    rules = []
    if draw(st.booleans()):
        parts.append(press_key("pause", {"set": {"status": "paused"}}, {"status": "running"}))
        rules.append({"id": "paused_resets_menu", "when": {"status": "paused"}, "set": {"menu": menu[0]}})
    goal: dict[str, Any] = {}
    for comp, values in (("menu", menu), ("a", list(range(size))), ("b", list(range(size))),
                         ("status", ["idle", "running", "paused"])):
        if draw(st.booleans()):
            goal[comp] = draw(st.sampled_from(values))
    if not goal:
        goal["a"] = size - 1
    hag = {"schema_version": 2, "id": "landmark_panel", "category": "oven", "split": "train",
           "document": {"id": "m", "brand": "T", "model": "T", "language": "en", "source": "test", "page_count": 1},
           "pages": [{"number": 1, "type": "cover"}], "parts": parts, "variables": variables,
           "logic": {"rules": rules} if rules else {}}
    return hag, goal


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(panels())
def test_bounds_are_admissible_and_plans_shortest(panel: tuple[dict[str, Any], dict[str, Any]]) -> None:
    data, goal = panel
    sim = Simulator(load_hag_dict(data))
    expected = fewest_single_presses(sim, goal)
    start = sim.initial_state()
    planner = numeric_planner(sim)
    if expected is not None:
        assert landmarks_for(sim).count(start, goal, planner.achiever_presses) <= expected + 1e-9
        assert _heuristic_for(sim).presses(start, {c: v for c, v in goal.items() if c not in sim.numerics}) <= expected
        bound = press_bound(planner, _heuristic_for(sim), start, independent_groups(planner.touch, goal), goal)
        assert bound // PRESS <= expected
    assert_shortest_in_presses(sim, goal, expected)


def test_a_cycling_menu_counts_every_press() -> None:
    """Porridge is three presses of the menu key from White rice: both the press table and the landmark
    bound say so (before, a clause off its value counted one press)."""
    sim = Simulator(load_hag(EXAMPLES / "rice_cooker_hr_min.yaml"))
    start = sim.initial_state()
    assert _heuristic_for(sim).presses(start, {"menu": "porridge"}) == 3
    assert landmarks_for(sim).count(start, {"menu": "porridge"}) == 3


def test_the_bound_sees_every_key_a_preset_needs() -> None:
    """A brown-rice preset for 7:30 takes 7 actions (menu, Timer, Hr twice, Min twice, Start): the bound at
    the start says 6 (Hr edits the preset only after Timer chose it, one hold makes an even number of
    steps); the old bound, a max over merged clauses, said 2."""
    sim = Simulator(load_hag(EXAMPLES / "rice_cooker_hr_min.yaml"))
    goal = {"menu": "brown_rice", "status": "preset", "preset_h": 7 * 3600, "preset_min": 30 * 60}
    planner = numeric_planner(sim)
    bound = press_bound(planner, _heuristic_for(sim), sim.initial_state(), independent_groups(planner.touch, goal), goal)
    assert bound // PRESS == 6
    assert sum(presses(a) for a in shortest_plan(sim, sim.initial_state(), goal)) == 7


def test_unread_components_leave_the_search_key() -> None:
    """A goal on the cooking time does not read the clock's hours: two states that differ only there are
    one search node; the cooking time itself stays in the key."""
    sim = Simulator(load_hag(EXAMPLES / "microwave_dw395hcg.yaml"))
    key = _abstraction(sim, {"cook_time": 720, "status": "running"})
    state = sim.initial_state()
    other = list(state)
    other[sim.index["clock_h"]] = (state[sim.index["clock_h"]] + 5) % 24
    assert key(state) == key(tuple(other))
    longer = list(state)
    longer[sim.index["cook_time"]] = 720
    assert key(state) != key(tuple(longer))
    assert "clock_h" not in sim.relevance({"cook_time"}).reads
    assert "clock_h" in sim.relevance({"clock_h"}).reads


def test_a_keypad_field_that_refuses_digits_stays_in_the_key() -> None:
    """A typed digit the field refuses refuses the whole press, so the field's value decides what a key
    does: it is read even when the goal does not name it."""
    sim = Simulator(load_hag(EXAMPLES / "keypad_microwave.yaml"))
    typed = {c for part in sim.parts.values() for e in part.edges for c in e.effects.append if c in sim.numerics}
    assert typed
    relevance = sim.relevance({"status"})
    for comp in typed:
        if any(comp in e.effects.append for p in sim.parts.values() if p.id in relevance.parts for e in p.edges):
            assert comp in relevance.reads
