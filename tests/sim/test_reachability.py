"""Unreachability proofs: sound against exhaustive search on small random panels (enum variables, a door,
guarded keys, interlocks, rules, a program, a small numeric variable; and v2 panels with timers, chords,
focus fields, hold-to-repeat, stages, delayed start and keep-warm), the dev set's unreachable tasks, and the words."""

from __future__ import annotations

import subprocess
import sys
from collections import deque
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mage_cli.errors import GoalUnreachableError
from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.sim.symbolic import reachability
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.numeric_search import presses
from mage_cli.sim.symbolic.reachability import prove_unreachable
from mage_cli.sim.symbolic.search import shortest_plan
from sim_testkit import PROV, fewest_actions

EXAMPLES = Path(__file__).parent.parent.parent / "examples" / "hag_v2"
ENUMS = {"a": ["a0", "a1", "a2"], "b": ["b0", "b1"], "status": ["idle", "running", "finished"]}


def _button(pid: str, edges: list[dict[str, Any]]) -> dict[str, Any]:
    return {"id": pid, "name": pid.replace("_", " "), "kind": "button", "provenance": PROV,
            "states": {"type": "momentary", "edges": edges}}


@st.composite
def conditions(draw: st.DrawFn, comps: tuple[str, ...]) -> dict[str, Any]:
    """A guard of zero to two clauses on the enum variables, the door and the numeric variable."""
    out: dict[str, Any] = {}
    for comp in draw(st.lists(st.sampled_from(comps), max_size=2, unique=True)):
        if comp == "door":
            out[comp] = draw(st.sampled_from(["open", "closed"]))
        elif comp == "n":
            out[comp] = {draw(st.sampled_from(["ge", "le"])): draw(st.integers(0, 6))}
        else:
            values = ENUMS[comp]
            out[comp] = draw(st.one_of(st.sampled_from(values),
                                       st.lists(st.sampled_from(values), min_size=1, max_size=2, unique=True),
                                       st.sampled_from(values).map(lambda v: {"not": v})))
    return out


@st.composite
def panels(draw: st.DrawFn) -> tuple[dict[str, Any], dict[str, Any]]:
    """A random small panel and a goal on it."""
    comps = ("a", "b", "status", "door", "n")
    parts: list[dict[str, Any]] = [
        {"id": "door", "name": "door", "kind": "door", "provenance": PROV,
         "states": {"type": "binary", "initial": "closed", "nodes": [{"id": "closed", "label": "closed"},
                                                                     {"id": "open", "label": "open"}],
                    "edges": [{"from": "closed", "to": "open", "action": "open", **({"requires": draw(conditions(comps))})},
                              {"from": "open", "to": "closed", "action": "close"}]}}]
    for k in range(draw(st.integers(2, 5))):
        edges = []
        for _ in range(draw(st.integers(1, 2))):
            effects: dict[str, Any] = {}
            sets = {c: draw(st.sampled_from(ENUMS[c]))
                    for c in draw(st.lists(st.sampled_from(["a", "b", "status"]), max_size=2, unique=True))}
            if sets:
                effects["set"] = sets
            move = draw(st.sampled_from(["none", "inc", "dec", "set", "clear"]))
            if move in ("inc", "dec"):
                effects[move] = {"n": draw(st.integers(1, 2))}
            elif move == "set":
                effects.setdefault("set", {})["n"] = draw(st.integers(0, 6))
            elif move == "clear":
                effects["clear"] = ["n"]
            if not effects:
                effects = {"set": {"a": "a1"}}
            edge: dict[str, Any] = {"action": draw(st.sampled_from(["press", "press", "hold"])), "effects": effects}
            if edge["action"] == "hold":
                edge["duration"] = "3s"
            for key in ("when", "requires"):
                cond = draw(conditions(comps))
                if cond:
                    edge[key] = cond
            edges.append(edge)
        parts.append(_button(f"key_{k}", edges))
    logic: dict[str, Any] = {}
    if draw(st.booleans()):
        logic["interlocks"] = [{"id": "lock", "when": draw(conditions(("a", "b", "status", "door"))) or {"b": "b1"},
                                "blocks": {"parts": [f"key_{draw(st.integers(0, len(parts) - 2))}"]},
                                "message": "locked"}]
    if draw(st.booleans()):
        logic["rules"] = [{"id": "r", "when": draw(conditions(("a", "b", "door", "status"))) or {"door": "open"},
                           "set": {draw(st.sampled_from(["a", "b"])): "a0"}}]
        if "b" in logic["rules"][0]["set"]:
            logic["rules"][0]["set"] = {"b": "b0"}
    if draw(st.booleans()):
        logic["program"] = {"status": "status", "duration": {"value": "1min"},
                            "on_finish": {"set": {"a": draw(st.sampled_from(ENUMS["a"]))}}}
    variables = [{"id": c, "name": c, "type": "enum", "values": v, "initial": v[0]} for c, v in ENUMS.items()]
    variables.append({"id": "n", "name": "n", "type": "number", "min": 0, "max": 6,
                      "at_end": draw(st.sampled_from(["clamp", "wrap"])), "initial": draw(st.integers(0, 6))})
    hag: dict[str, Any] = {"schema_version": 2, "id": "random_panel", "category": "oven", "split": "train",
                           "document": {"id": "m", "brand": "T", "model": "T", "language": "en", "source": "test",
                                        "page_count": 1},
                           "pages": [{"number": 1, "type": "cover"}], "parts": parts, "variables": variables}
    if logic:
        hag["logic"] = logic
    goal: dict[str, Any] = {}
    for comp in draw(st.lists(st.sampled_from(comps), min_size=1, max_size=3, unique=True)):
        if comp == "door":
            goal[comp] = draw(st.sampled_from(["open", "closed"]))
        elif comp == "n":
            goal[comp] = draw(st.one_of(st.integers(0, 6), st.integers(0, 6).map(lambda v: {"ge": v})))
        else:
            goal[comp] = draw(st.sampled_from(ENUMS[comp]))
    return hag, goal


def reachable(sim: Simulator, goal: dict[str, Any]) -> bool:
    """Exhaustive breadth-first search over every action from the initial state."""
    start = sim.initial_state()
    seen, queue = {start}, deque([start])
    while queue:
        state = queue.popleft()
        if sim.satisfies(state, goal):
            return True
        for _, nxt in sim.successors(state):
            if nxt not in seen:
                seen.add(nxt)
                queue.append(nxt)
    return False


def fewest_presses(sim: Simulator, goal: dict[str, Any]) -> int:
    """Fewest one-press actions (a press, a hold, a door, a wait) from the initial state to the goal."""
    found = fewest_actions(sim, goal, lambda state: (a for a in sim.candidate_actions(state) if presses(a) == 1))
    if found is None:
        raise AssertionError("reachable goal not reached")
    return found


def test_proofs_are_sound_and_not_vacuous() -> None:
    """Never a proof for a reachable goal, and the planner's verdict matches exhaustive search; and the
    random panels do produce proofs (soundness is not passing by proving nothing)."""
    proved = {"unreachable": 0, "proved": 0}

    @settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(panels())
    def check(panel: tuple[dict[str, Any], dict[str, Any]]) -> None:
        data, goal = panel
        sim = Simulator(load_hag_dict(data))
        truth = reachable(sim, goal)
        blocked = prove_unreachable(sim, sim.initial_state(), goal)
        if truth:
            assert blocked is None, (goal, blocked)
            plan = shortest_plan(sim, sim.initial_state(), goal)
            assert sim.satisfies(sim.trajectory(sim.initial_state(), plan).end, goal)
            assert sum(presses(a) for a in plan) == fewest_presses(sim, goal), plan  # still shortest in presses
        else:
            proved["unreachable"] += 1
            proved["proved"] += blocked is not None
            with pytest.raises(GoalUnreachableError):
                shortest_plan(sim, sim.initial_state(), goal)
            if blocked is not None:
                assert set(blocked.components) <= set(goal) and blocked.why

    check()
    assert proved["unreachable"] >= 10 and proved["proved"] >= proved["unreachable"] // 3, proved


def _microwave() -> Simulator:
    return Simulator(load_hag(EXAMPLES / "keypad_microwave.yaml"))


def _goal(sim: Simulator, *clauses: str) -> dict[str, Any]:
    return dict(sim.resolve_condition(c) for c in clauses)


def test_mode_and_cooking_never_together() -> None:
    sim = _microwave()
    goal = _goal(sim, "entry field=clock", "status=running")
    with pytest.raises(GoalUnreachableError) as caught:
        shortest_plan(sim, sim.initial_state(), goal)
    err = caught.value
    assert err.proved  # shown by the abstraction, not by a search run to exhaustion
    assert err.condition == "entry field=clock and status=running"
    assert "press(clock) (which needs status one of idle, finished)" in err.why
    assert "status=running comes only from press(start/+30 sec)" in err.why


def test_out_of_range_goal_names_the_range() -> None:
    sim = _microwave()
    blocked = prove_unreachable(sim, sim.initial_state(), _goal(sim, "cook time>=100min", "status=running"))
    assert blocked is not None and blocked.components == ("cook_time",)
    assert blocked.why == "cook time holds values from 0s to 99min59s in steps of 1s"


def test_child_lock_while_cooking() -> None:
    """The issue's example: the lock's hold needs status idle and the interlock blocks Start while the lock is
    on, so "child lock on while cooking" is impossible; on the shipped panel (hold works while cooking) it is not."""
    sim = _microwave()
    goal = _goal(sim, "child lock=on", "status=running")
    assert prove_unreachable(sim, sim.initial_state(), goal) is None
    assert shortest_plan(sim, sim.initial_state(), goal)  # start, then hold stop/clear
    data = yaml.safe_load((EXAMPLES / "keypad_microwave.yaml").read_text(encoding="utf-8"))
    stop = next(p for p in data["parts"] if p["id"] == "stop_clear")
    for edge in stop["states"]["edges"]:
        if edge["action"] == "hold":
            edge["requires"] = {"status": "idle"}
    locked = Simulator(load_hag_dict(data))
    blocked = prove_unreachable(locked, locked.initial_state(), goal)
    assert blocked is not None and blocked.condition == "child lock=on and status=running"
    assert "child lock=on comes only from hold(stop/clear) (which needs status=idle)" in blocked.why
    assert "(blocked while child lock=on" in blocked.why
    with pytest.raises(GoalUnreachableError):
        shortest_plan(locked, locked.initial_state(), goal)


def test_unmodelled_construct_gets_no_proof(monkeypatch: pytest.MonkeyPatch) -> None:
    """A HAG using a model field the analysis does not know is never proved unreachable (soundness first)."""
    sim = _microwave()
    goal = _goal(sim, "entry field=clock", "status=running")
    known = dict(reachability._KNOWN)
    known[type(sim.hag)] = known[type(sim.hag)] - {"rules"}
    monkeypatch.setattr(reachability, "_KNOWN", known)
    fresh = Simulator(load_hag(EXAMPLES / "keypad_microwave.yaml"))
    assert prove_unreachable(fresh, fresh.initial_state(), goal) is None


def test_small_numeric_variable_is_tracked_jointly() -> None:
    """The bread maker's delay (79 values) is tracked with the status: the program's end zeroes it and the
    timer keys need the machine idle, so a delay while finished is proved impossible, without a search."""
    sim = Simulator(load_hag(EXAMPLES / "bread_maker.yaml"))
    blocked = prove_unreachable(sim, sim.initial_state(), _goal(sim, "delay=1h", "status=finished"))
    assert blocked is not None and blocked.condition == "delay=1h and status=finished"
    assert "status=finished comes only from the program's end (which also makes delay=0s)" in blocked.why
    assert prove_unreachable(sim, sim.initial_state(), _goal(sim, "delay=1h", "status=running")) is None


# ----- the dev set: every `expect: unreachable` task gets its verdict from the abstraction, in under 1 s
DEVSET = Path(__file__).parent.parent.parent / "bench" / "devset_tasks.yaml"
# what the abstraction cannot prove (the search still answers, slowly): the rice cooker's preset is at least
# 1 h ahead only through the first Start edge shadowing the second (edge order is not modelled) and the
# arithmetic of `delay: until: end` (the delay less the cooking time), which the abstraction ignores
UNPROVED = {("rice_cooker_hr_min.yaml", ("status=preset", "preset hours=0h"))}


def _unreachable_tasks() -> list[tuple[str, tuple[str, ...]]]:
    tasks = yaml.safe_load(DEVSET.read_text(encoding="utf-8"))
    return [(Path(t["hag"]).name, tuple(t["goal"])) for t in tasks if t.get("expect") == "unreachable"]


# proved, but only by the full proof (thousands of joint values), which the planner tries once its search
# gave up: the quick one before the search is too small for it
AFTER_SEARCH = {("rice_cooker_hr_min.yaml", ("menu=quick", "status=preset"))}


def test_an_edge_fires_only_when_no_earlier_edge_is_selected() -> None:
    """A delay key whose first press gives 3 h and every later press one hour more (the engine selects the
    first edge whose `when` holds): 1 h and 2 h are never set, and the proof says so at once instead of a
    search running out of states; 4 h is two presses."""
    key = {"id": "delay_key", "name": "delay key", "kind": "button", "provenance": PROV,
           "states": {"type": "momentary", "edges": [
               {"action": "press", "when": {"delay": "0s"}, "effects": {"set": {"delay": "3h"}}},
               {"action": "press", "effects": {"inc": "delay"}}]}}
    hag = {"schema_version": 2, "id": "delay_panel", "category": "washer", "split": "train",
           "document": {"id": "m", "brand": "T", "model": "T", "language": "en", "source": "test", "page_count": 1},
           "pages": [{"number": 1, "type": "cover"}], "parts": [key],
           "variables": [{"id": "delay", "name": "delay", "type": "duration", "min": "0s", "max": "18h",
                          "step": "1h", "initial": "0s"}]}
    sim = Simulator(load_hag_dict(hag))
    for hours in (1, 2):
        blocked = prove_unreachable(sim, sim.initial_state(), {"delay": hours * 3600}, quick=True)
        assert blocked is not None and blocked.components == ("delay",), hours
    assert sum(presses(a) for a in shortest_plan(sim, sim.initial_state(), {"delay": 4 * 3600})) == 2
    samsung = Simulator(load_hag(EXAMPLES / "samsung_sw75v9w.yaml"))
    with pytest.raises(GoalUnreachableError):
        shortest_plan(samsung, samsung.initial_state(), {"delay": 2 * 3600}, max_expansions=2_000)



@pytest.mark.parametrize("hag, goal", [t for t in _unreachable_tasks() if t not in UNPROVED])
def test_devset_unreachable_tasks_are_proved(hag: str, goal: tuple[str, ...]) -> None:
    """The proof, and the planner's verdict from it (not from a search run to exhaustion). How long they
    take is bench/bench_plan_v2.py's to report, not a test's."""
    sim = Simulator(load_hag(EXAMPLES / hag))
    wanted = _goal(sim, *goal)
    assert prove_unreachable(sim, sim.initial_state(), wanted) is not None
    if (hag, goal) in AFTER_SEARCH:
        return
    with pytest.raises(GoalUnreachableError) as caught:
        shortest_plan(sim, sim.initial_state(), wanted, time_limit=5.0)
    assert caught.value.proved, goal
    assert caught.value.why


def test_timers_on_the_keypad_microwave_keep_its_proofs() -> None:
    """The keypad microwave's idle timer no longer makes it unmodelled: the CLI answers 'unreachable' (exit
    3, a proof), where the search used to run to its budget (`unknown`, exit 4)."""
    for goal in (["cook time>=100min"], ["entry field=clock", "status=running"]):
        done = subprocess.run([sys.executable, "-m", "mage_cli", "plan", str(EXAMPLES / "keypad_microwave.yaml"),
                               *[x for g in goal for x in ("--goal", g)]], capture_output=True, text=True, timeout=60)
        assert done.returncode == 3, done.stderr
        assert "unreachable" in done.stdout + done.stderr


def test_a_goal_only_an_event_reaches_is_unreachable_for_a_plan() -> None:
    """Exogenous events are the environment's: plans never contain one, so the bucket filling (an event) is
    no way to a goal, and the dehumidifier's full bucket with the power on is proved unreachable."""
    sim = Simulator(load_hag(EXAMPLES / "dehumidifier_actions.yaml"))
    assert sim.hag.events
    blocked = prove_unreachable(sim, sim.initial_state(), _goal(sim, "power=on", "water level=full"))
    assert blocked is not None and blocked.why == "nothing makes water level=full from this start"


def test_rules_that_always_apply_rule_out_unsettled_values() -> None:
    """Opening the keypad microwave's door pauses cooking (a rule), so no step ends running with the door open;
    without that rule the same goal is reachable and gets no proof."""
    sim = _microwave()
    goal = _goal(sim, "status=running", "door=open")
    assert prove_unreachable(sim, sim.initial_state(), goal) is not None
    data = yaml.safe_load((EXAMPLES / "keypad_microwave.yaml").read_text(encoding="utf-8"))
    data["logic"]["rules"] = [r for r in data["logic"]["rules"] if r["id"] != "door_pauses"]
    loose = Simulator(load_hag_dict(data))
    assert prove_unreachable(loose, loose.initial_state(), goal) is None
    assert shortest_plan(loose, loose.initial_state(), goal)


# ----- v2 constructs: timers, chords, focus fields, hold-to-repeat, program stages, delay and keep-warm
V2_ENUMS = {"a": ["a0", "a1", "a2"], "b": ["b0", "b1"],
            "status": ["idle", "running", "finished", "delayed", "keep_warm", "paused"], "stage": ["none", "s1", "s2"]}


@st.composite
def v2_conditions(draw: st.DrawFn) -> dict[str, Any]:
    """A guard of zero to two clauses on the enum variables, the focus and the two numeric fields."""
    out: dict[str, Any] = {}
    for comp in draw(st.lists(st.sampled_from(["a", "b", "status", "f", "x", "y"]), max_size=2, unique=True)):
        if comp in ("x", "y"):
            out[comp] = {draw(st.sampled_from(["ge", "le"])): draw(st.integers(0, 3))}
        elif comp == "f":
            out[comp] = draw(st.sampled_from(["x", "y", "none"]))
        else:
            out[comp] = draw(st.one_of(st.sampled_from(V2_ENUMS[comp][:4]),
                                       st.sampled_from(V2_ENUMS[comp][:4]).map(lambda v: {"not": v})))
    return out


@st.composite
def v2_effects(draw: st.DrawFn) -> dict[str, Any]:
    """Effects on the enum variables, the numeric fields directly or through the focus, and the focus."""
    effects: dict[str, Any] = {}
    sets = {c: draw(st.sampled_from(V2_ENUMS[c][:3])) for c in
            draw(st.lists(st.sampled_from(["a", "b", "status"]), max_size=2, unique=True))}
    move = draw(st.sampled_from(["none", "inc", "dec", "clear", "next", "setf"]))
    target = draw(st.sampled_from(["@f", "@f", "x"]))
    if move in ("inc", "dec"):
        effects[move] = {target: draw(st.integers(1, 2))}
    elif move == "clear":
        effects["clear"] = [target]
    elif move == "next":
        effects["next"] = "f"
    elif move == "setf":
        sets["f"] = draw(st.sampled_from(["x", "y", "none"]))
    if sets:
        effects["set"] = sets
    return effects or {"set": {"a": "a1"}}


@st.composite
def v2_panels(draw: st.DrawFn) -> tuple[dict[str, Any], dict[str, Any]]:
    """A random small v2 panel (keys with focus effects and hold-to-repeat, a chord, a timer, a program with
    stages, a delayed start and keep-warm, an interlock, a rule) and a goal on it."""
    parts: list[dict[str, Any]] = []
    for k in range(draw(st.integers(2, 4))):
        edges = []
        for _ in range(draw(st.integers(1, 2))):
            edge: dict[str, Any] = {"action": draw(st.sampled_from(["press", "press", "hold"])),
                                    "effects": draw(v2_effects())}
            if edge["action"] == "hold":
                edge["duration"] = "2s"
                if draw(st.booleans()):  # a repeating key steps a number, maybe through the focus
                    edge["repeat"] = {"every": "1s"}
                    edge["effects"] = {draw(st.sampled_from(["inc", "dec"])): {draw(st.sampled_from(["@f", "x"])): 1},
                                       **({"set": {"a": "a2"}} if draw(st.booleans()) else {})}
            for key in ("when", "requires"):
                cond = draw(v2_conditions())
                if cond:
                    edge[key] = cond
            edges.append(edge)
        parts.append(_button(f"key_{k}", edges))
    variables: list[dict[str, Any]] = [{"id": c, "name": c, "type": "enum", "values": v, "initial": v[0]}
                                       for c, v in V2_ENUMS.items()]
    variables += [{"id": "x", "name": "x", "type": "number", "min": 0, "max": 3,
                   "at_end": draw(st.sampled_from(["clamp", "wrap"])), "initial": draw(st.integers(0, 3))},
                  {"id": "y", "name": "y", "type": "number", "min": 0, "max": 2, "at_end": "clamp", "initial": 0},
                  {"id": "f", "name": "field", "type": "focus", "fields": ["x", "y"],
                   "initial": draw(st.sampled_from(["x", "y", "none"]))}]
    logic: dict[str, Any] = {}
    if draw(st.booleans()):
        chord: dict[str, Any] = {"action": "hold", "duration": "2s", "effects": draw(v2_effects())}
        cond = draw(v2_conditions())
        if cond:
            chord["requires"] = cond
        logic["chords"] = [{"id": "both", "name": "both", "keys": ["key_0", "key_1"], **chord}]
    if draw(st.booleans()):
        logic["timers"] = [{"id": "t", "when": draw(v2_conditions()) or {"a": "a1"}, "after": "5s",
                            "effects": draw(v2_effects())}]
    if draw(st.booleans()):
        logic["interlocks"] = [{"id": "lock", "when": draw(v2_conditions()) or {"b": "b1"},
                                "blocks": {"parts": [f"key_{draw(st.integers(0, len(parts) - 1))}"]},
                                "message": "locked"}]
    if draw(st.booleans()):
        logic["rules"] = [{"id": "r", "when": draw(v2_conditions()) or {"a": "a2"}, "set": {"b": "b0"}}]
    if draw(st.booleans()):
        program: dict[str, Any] = {"status": "status", "on_finish": {"set": {"a": draw(st.sampled_from(["a0", "a2"]))}}}
        if draw(st.booleans()):
            program["stages"] = [{"id": "s1", "duration": {"value": "1min"}}, {"id": "s2", "duration": {"value": "1min"}}]
            program["stage"] = "stage"
        else:
            program["duration"] = {"value": "1min"}
        if draw(st.booleans()):
            program["delay"] = {"duration": {"value": "1min"}}
        if draw(st.booleans()):
            program["keep_warm"] = {"for": "2min"}
        logic["program"] = program
    hag = _panel_doc(parts, variables)
    if logic:
        hag["logic"] = logic
    goal: dict[str, Any] = {}
    for comp in draw(st.lists(st.sampled_from(["a", "b", "status", "stage", "x", "y", "f"]), min_size=1, max_size=3,
                              unique=True)):
        if comp in ("x", "y"):
            goal[comp] = draw(st.one_of(st.integers(0, 4), st.integers(0, 4).map(lambda v: {"ge": v})))
        elif comp == "f":
            goal[comp] = draw(st.sampled_from(["x", "y", "none"]))
        else:
            goal[comp] = draw(st.sampled_from(V2_ENUMS[comp]))
    return hag, goal


def _panel_doc(parts: list[dict[str, Any]], variables: list[dict[str, Any]]) -> dict[str, Any]:
    return {"schema_version": 2, "id": "random_panel", "category": "oven", "split": "train",
            "document": {"id": "m", "brand": "T", "model": "T", "language": "en", "source": "test", "page_count": 1},
            "pages": [{"number": 1, "type": "cover"}], "parts": parts, "variables": variables}


def test_v2_proofs_are_sound_and_not_vacuous() -> None:
    """Never a proof for a goal exhaustive search reaches, on panels with the v2 constructs; and those
    random panels do produce proofs."""
    proved = {"unreachable": 0, "proved": 0}

    @settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(v2_panels())
    def check(panel: tuple[dict[str, Any], dict[str, Any]]) -> None:
        data, goal = panel
        sim = Simulator(load_hag_dict(data))
        assert reachability.prover(sim).unmodelled is None  # every construct here is modelled
        blocked = prove_unreachable(sim, sim.initial_state(), goal)
        if reachable(sim, goal):
            assert blocked is None, (goal, blocked)
        else:
            proved["unreachable"] += 1
            proved["proved"] += blocked is not None

    check()
    assert proved["unreachable"] >= 10 and proved["proved"] >= proved["unreachable"] // 4, proved
