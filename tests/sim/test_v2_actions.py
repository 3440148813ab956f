"""HAG v2 actions in the simulator: focus, mode-dependent keys, press vs hold, hold-to-repeat, chords and
exogenous events; and the v2 planner with hold-to-repeat checked against brute force on random panels."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mage_cli.errors import ResolveError
from mage_cli.hag.display import display_lines, flashing
from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import shortest_plan
from sim_testkit import PROV, assert_shortest_in_presses, fewest_actions

ROOT = Path(__file__).parent.parent.parent
EXAMPLE = ROOT / "examples" / "hag_v2" / "dehumidifier_actions.yaml"


@pytest.fixture(scope="module")
def sim() -> Simulator:
    return Simulator(load_hag(EXAMPLE))


def _run(sim: Simulator, *actions: str, state: Any = None) -> Any:
    path = sim.trajectory(sim.initial_state() if state is None else state, actions)
    assert path.ok, (path.refused, path.refusal)
    return path.end


def _get(sim: Simulator, state: Any, comp: str) -> Any:
    return state[sim.index[comp]]


# ----- focus and modes
def test_focus_moves_and_keys_edit_the_focused_field(sim: Simulator) -> None:
    on = _run(sim, "press(power, 1)")
    assert _get(sim, on, "timer_field") == "none"
    state = _run(sim, "press(+, 2)", state=on)  # no field focused: + sets the target humidity
    assert _get(sim, state, "humidity") == 60 and _get(sim, state, "timer_hours") == 0
    state = _run(sim, "press(timer, 1)", "press(+, 3)", state=on)
    assert _get(sim, state, "timer_field") == "timer_hours" and _get(sim, state, "timer_hours") == 3
    state = _run(sim, "press(timer, 1)", "press(+, 2)", "press(-, 3)", state=state)  # minutes: 0 +20 -30 wraps
    assert _get(sim, state, "timer_minutes") == 50 and _get(sim, state, "timer_hours") == 3
    state = _run(sim, "press(timer, 1)", state=state)  # `next` is cyclic: back to the hours
    assert _get(sim, state, "timer_field") == "timer_hours"
    assert _get(sim, _run(sim, "press(-, 4)", state=state), "timer_hours") == 24  # wraps below 0


def test_resolved_effects_name_the_focused_field(sim: Simulator) -> None:
    plus = sim.parts["plus"]
    edge = next(e for e in plus.edges if e.action == "press" and not e.when)
    assert edge.effects.focus and edge.effects.touched() == {"timer_hours", "timer_minutes"}
    state = _run(sim, "press(power, 1)", "press(timer, 2)")
    resolved = sim.resolved_effects(state, edge.effects)
    assert dict(resolved.shift) == {"timer_minutes": 1} and not resolved.focus


def test_display_shows_the_focused_field(sim: Simulator) -> None:
    hag, display = sim.hag, sim.hag.part("display")
    values = sim.to_dict(_run(sim, "press(power, 1)", "press(timer, 1)", "press(+, 8)"))
    assert flashing(hag, display, values) == ("timer_hours",)
    assert display_lines(hag, display, values) == ("50%", "[8]  0")
    values["timer_field"] = "none"
    assert flashing(hag, display, values) == () and display_lines(hag, display, values) == ("50%", "8  0")


def test_no_new_behaviour_without_focus() -> None:
    hag = load_hag(ROOT / "examples" / "hag_v2" / "keypad_microwave.yaml")
    assert all(not e.effects.focus for p in hag.parts for e in p.edges)
    assert flashing(hag, hag.part("display"), {}) == ()


# ----- press vs hold, hold-to-repeat
def test_press_and_hold_on_one_key(sim: Simulator) -> None:
    state = _run(sim, "press(power, 1)", "press(timer, 1)", "press(+, 5)")
    held = _run(sim, "hold(timer, 3s)", state=state)  # hold 3 s: cancel the timer, no press
    assert sim.diff(state, held) == {"timer_hours": 0, "timer_field": "none"}
    short = _run(sim, "hold(timer, 2s)", state=state)  # a shorter hold is a press: next field
    assert sim.diff(state, short) == {"timer_field": "timer_minutes"}
    assert _run(sim, "hold(timer, 10s)", state=state) == held  # longer than 3 s: still the 3 s gesture


def test_hold_shorter_than_every_edge_without_press_is_refused() -> None:
    data = _panel([_key("lock", [{"action": "hold", "duration": "3s", "effects": {"set": {"status": "running"}}}])],
                  [_status()])
    sim = Simulator(load_hag_dict(data))
    refusal = sim.apply(sim.initial_state(), "hold(lock, 1s)").refusal
    assert refusal.kind == "bad_parameter" and "at least 3s" in refusal.message
    assert sim.apply(sim.initial_state(), "hold(lock, 3s)").ok


@pytest.mark.parametrize("held, humidity", [(0, 55), (1, 60), (2, 70), (3, 80), (30, 80)])
def test_hold_to_repeat_steps(sim: Simulator, held: int, humidity: int) -> None:
    """The touch is a press (+5), then a step at 1 s and every 0.5 s: 2 s held is 1 + 3 steps."""
    state = _run(sim, "press(power, 1)", f"hold(+, {held}s)")
    assert _get(sim, state, "humidity") == humidity


def test_repeat_offers_every_landing_once(sim: Simulator) -> None:
    on = _run(sim, "press(power, 1)")
    holds = [str(a) for a in sim.candidate_actions(on) if a.name == "hold" and a.args[0] == "+"]
    assert holds == ["hold(+, 1s)", "hold(+, 2s)", "hold(+, 3s)"]  # 60, 70, then 80 (the clamped end)
    hours = _run(sim, "press(timer, 1)", state=on)
    offered = [a for a in sim.candidate_actions(hours) if a.name == "hold" and a.args[0] == "+"]
    landings = {_get(sim, sim.apply(hours, a).state, "timer_hours") for a in offered}
    # every second adds two steps (2, 4, ... 24), then round the 25-value ring (1, 3, ... 23) until 0 again
    assert landings == set(range(1, 25))
    fresh = Simulator(sim.hag)  # the landings found by one run are what apply computes on its own
    for action in offered:
        assert fresh.apply(hours, action).state == sim.apply(hours, action).state


def test_repeat_stops_when_its_requirement_fails() -> None:
    edges = [{"action": "press", "effects": {"inc": "x"}},
             {"action": "hold", "duration": "1s", "repeat": {"every": "1s"}, "requires": {"x": {"le": 4}},
              "effects": {"inc": "x"}}]
    sim = Simulator(load_hag_dict(_panel([_key("up", edges)], [_number("x", 0, 20)])))
    # the touch makes 1; firings at 1 s, 2 s, ... make 2, 3, 4, 5; at 5 the requirement x <= 4 fails
    assert sim.apply(sim.initial_state(), "hold(up, 10s)").state[sim.index["x"]] == 5


# ----- chords
def test_chord_resolves_by_name_and_keys(sim: Simulator) -> None:
    locked = _run(sim, "hold(timer + power, 3s)")
    assert _get(sim, locked, "child_lock") == "on"
    assert sim.apply(locked, "press(+, 1)").refusal.kind == "guard_violated"  # the lock blocks keys
    assert _get(sim, _run(sim, "hold(power + timer, 3s)", state=locked), "child_lock") == "off"  # not the chord
    assert _get(sim, _run(sim, "hold(lock_chord, 5s)", state=locked), "child_lock") == "off"
    assert sim.apply(sim.initial_state(), "hold(timer + power, 1s)").refusal.kind == "bad_parameter"
    assert sim.resolve_part("Timer + Power").id == "lock_chord"
    assert "hold(timer + power, 3s)" in [str(a) for a in sim.candidate_actions(sim.initial_state())]


def test_plan_text_keeps_a_chord_name_whole() -> None:
    from mage_cli.plan.text import parse_action

    assert parse_action("hold(timer + power, 3s)") == Action("hold", ("timer + power", 3))


# ----- exogenous events
def test_events_happen_but_are_never_candidates(sim: Simulator) -> None:
    assert sim.events(sim.initial_state()) == ()
    on = _run(sim, "press(power, 1)", "press(timer, 1)")
    assert sim.events(on) == ("bucket_full",)
    full = sim.happen(on, "bucket fills")
    assert full.ok and sim.diff(on, full.state) == {"power": "off", "bucket_state": "full", "timer_field": "none"}
    assert sim.apply(full.state, "press(power, 1)").refusal.message == "power: empty the bucket first"
    assert sim.happen(full.state, "bucket_full").refusal.kind == "guard_violated"
    assert all("bucket" not in str(a) or a.name == "pull" for a in sim.candidate_actions(on))
    with pytest.raises(ResolveError):
        sim.happen(on, "flood")
    emptied = _run(sim, "pull(bucket)", "push(bucket)", "press(power, 1)", state=full.state)
    assert _get(sim, emptied, "power") == "on"  # re-planned after the event: empty the bucket, power on


def test_cli_sim_event(tmp_path: Path) -> None:
    plan = tmp_path / "plan.txt"
    plan.write_text("press(power, 1)\nhold(+, 2s)\npull(bucket)\n", encoding="utf-8")
    cmd = [sys.executable, "-m", "mage_cli", "sim", str(EXAMPLE), str(plan)]
    done = subprocess.run(cmd + ["--event", "2:bucket_full"], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert '"event": "bucket_full"' in lines[3] and '"power": "off"' in lines[3]
    done = subprocess.run(cmd + ["--event", "bucket_full"], capture_output=True, text=True, check=False)
    assert done.returncode == 1 and "bucket fills cannot happen now: needs power on" in done.stderr
    assert "Traceback" not in done.stderr


# ----- the v2 planner
def test_planner_uses_holds_and_chords(sim: Simulator) -> None:
    def plan(goal: dict[str, Any]) -> list[str]:
        return [str(a) for a in shortest_plan(sim, sim.initial_state(), goal)]

    assert plan({"humidity": 80}) == ["press(power, 1)", "hold(+, 3s)"]
    assert plan({"humidity": 75}) == ["press(power, 1)", "press(+, 1)", "hold(+, 2s)"]
    assert plan({"child_lock": "on"}) == ["hold(timer + power, 3s)"]
    eight = plan({"timer_hours": 8, "timer_minutes": 30})
    assert sum(1 for _ in eight) == 6 and "hold(+, 4s)" in eight


# ----- random panels against brute force
def _key(pid: str, edges: list[dict[str, Any]]) -> dict[str, Any]:
    return {"id": pid, "name": pid.replace("_", " "), "kind": "button", "provenance": PROV,
            "states": {"type": "momentary", "edges": edges}}


def _status() -> dict[str, Any]:
    return {"id": "status", "name": "status", "type": "enum", "values": ["idle", "running"]}


def _number(vid: str, low: int, high: int, step: int = 1, at_end: str = "clamp", initial: int | None = None) -> dict:
    var = {"id": vid, "name": vid, "type": "number", "min": low, "max": high, "step": step, "at_end": at_end}
    if initial is not None:
        var["initial"] = initial
    return var


def _panel(parts: list[dict[str, Any]], variables: list[dict[str, Any]]) -> dict[str, Any]:
    return {"schema_version": 2, "id": "random_panel", "category": "oven", "split": "train",
            "document": {"id": "m", "brand": "T", "model": "T", "language": "en", "source": "test", "page_count": 1},
            "pages": [{"number": 1, "type": "cover"}], "parts": parts, "variables": variables}


@st.composite
def repeat_panels(draw: st.DrawFn) -> tuple[dict[str, Any], dict[str, Any]]:
    """A random panel with hold-to-repeat keys, maybe a focus over two fields, and a goal on it."""
    step = draw(st.sampled_from([1, 5]))
    count = draw(st.integers(2, 12))
    at_end = draw(st.sampled_from(["clamp", "wrap"]))
    x = _number("x", 0, (count - 1) * step, step, at_end, draw(st.integers(0, count - 1)) * step)
    focus = draw(st.booleans())
    variables = [_status(), x]
    target_var = "@f" if focus else "x"
    if focus:
        size = draw(st.integers(2, 7))
        variables.append(_number("y", 0, size - 1, 1, draw(st.sampled_from(["clamp", "wrap"])),
                                 draw(st.integers(0, size - 1))))
        variables.append({"id": "f", "name": "field", "type": "focus", "fields": ["x", "y"],
                          "initial": draw(st.sampled_from(["x", "y", "none"]))})

    def repeat_edge(sign: str) -> dict[str, Any]:  # every 2 s at the slowest: see `ring` below
        every = draw(st.sampled_from(["0.5s", "1s", "2s"]))
        duration = draw(st.sampled_from(["2s", "3s"]) if every == "2s" else st.sampled_from(["1s", "2s"]))
        steps = draw(st.integers(1, 2))
        return {"action": "hold", "duration": duration, "repeat": {"every": every},
                "effects": {sign: {target_var: steps} if steps > 1 else target_var}}

    up = [{"action": "press", "effects": {"inc": {target_var: draw(st.integers(1, 2))}}}]
    if focus and draw(st.booleans()):  # the touch itself may give the focus (then the hold repeats on it)
        up.insert(0, {"action": "press", "when": {"f": "none"}, "effects": {"set": {"f": "x"}}})
    up.append(repeat_edge("inc"))
    parts = [_key("up", up)]
    if draw(st.booleans()):
        down = [{"action": "press", "effects": {"dec": target_var}}]
        if draw(st.booleans()):
            down.append(repeat_edge("dec"))
        parts.append(_key("down", down))
    if draw(st.booleans()):  # press vs hold on one key: press clears, hold 2 s sets to the initial of another
        parts.append(_key("reset", [{"action": "press", "effects": {"clear": ["x"]}},
                                    {"action": "hold", "duration": "2s",
                                     "effects": {"add": {"x": step * draw(st.sampled_from([2, 3]))}}}]))
    if focus:
        parts.append(_key("sel", [{"action": "press", "effects": {"next": "f"}}]))
    threshold = draw(st.integers(0, count - 1)) * step
    guarded = draw(st.booleans())
    if guarded:
        parts.append(_key("go", [{"action": "press", "requires": {"x": {"ge": threshold}},
                                  "effects": {"set": {"status": "running"}}}]))
    goal: dict[str, Any] = {"x": draw(st.integers(0, count - 1)) * step}
    if focus and draw(st.booleans()):
        goal["y"] = draw(st.integers(0, variables[2]["max"]))
    if guarded and draw(st.booleans()):
        goal["status"] = "running"
    return _panel(parts, variables), goal


def brute_force(sim: Simulator, goal: dict[str, Any], longest_hold: int) -> int | None:
    """Fewest actions (single presses and holds of every whole-second duration) to the goal."""
    actions = [Action("press", (p.name, 1)) for p in sim.hag.parts]
    actions += [Action("hold", (p.name, d)) for p in sim.hag.parts if "hold" in p.actions()
                for d in range(0, longest_hold + 1)]
    return fewest_actions(sim, goal, lambda state: actions)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(repeat_panels())
def test_plans_with_hold_to_repeat_are_shortest(panel: tuple[dict[str, Any], dict[str, Any]]) -> None:
    data, goal = panel
    sim = Simulator(load_hag_dict(data))
    ring = max(v["max"] // v["step"] + 1 for v in data["variables"] if v["type"] == "number")
    expected = brute_force(sim, goal, longest_hold=3 + 2 * (ring + 1))  # round every ring at the slowest repeat
    assert_shortest_in_presses(sim, goal, expected)


def test_inline_chord_with_a_requirement() -> None:
    """A chord of one edge may be written inline; its `requires` guards it (interlocks do not)."""
    import yaml

    data = yaml.safe_load(EXAMPLE.read_text(encoding="utf-8"))
    chord = data["logic"]["chords"][0]
    del chord["edges"]
    chord.update(action="hold", duration="3s", requires={"power": "on"}, effects={"set": {"child_lock": "on"}})
    sim = Simulator(load_hag_dict(data))
    refusal = sim.apply(sim.initial_state(), "hold(power + timer, 3s)").refusal
    assert refusal.kind == "guard_violated" and refusal.message == "timer + power: needs power on"
    assert _get(sim, _run(sim, "press(power, 1)", "hold(power + timer, 3s)"), "child_lock") == "on"
