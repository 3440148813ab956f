"""Closed-loop interruption injection: disturb intermediate steps, compute the corrective next action.

The paper's three disturbance kinds: a binary part flips unexpectedly, a button is pressed the wrong
number of times, a knob lands at the wrong angle. On HAG v2 numeric fields a mis-touch is what a user
gets wrong on a real panel: a +/- key pressed once too often or too few leaves the value one step off,
and on a keypad a neighbouring digit is typed instead of the intended one (5 for 2 on a phone layout);
the recovery then comes from the press-counting v2 planner (`shortest_plan` on a v2 HAG). The corrective action is the first action of a
shortest plan (A*) from the disturbed state back to the state the reference plan expected, so that
execution can continue with the plan. "none" records teach a model to keep going.
"""

from __future__ import annotations

import random
from typing import Any, Iterator

from mage_cli.errors import MageError
from mage_cli.hag.model import Hag
from mage_cli.plan.action import Action
from mage_cli.plan.values import Rotation
from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.sim.symbolic.search import shortest_plan

CLOSED_LOOP_VERSION = 1
KINDS = ("binary_flip", "mis_touch", "rotation_deviation")
# Keys next to each digit on a phone-layout keypad (1 2 3 / 4 5 6 / 7 8 9 / 0), the digits a finger slips to.
KEYPAD_NEIGHBOURS = {"1": "24", "2": "135", "3": "26", "4": "157", "5": "2468", "6": "359", "7": "48",
                     "8": "5790", "9": "68", "0": "8"}


class Injector:
    """Disturbances and corrections for the tasks of one appliance."""

    def __init__(self, hag: Hag, *, none_share: float = 0.3, second_share: float = 0.0) -> None:
        self.hag = hag
        self.sim = Simulator(hag)
        self.none_share = none_share
        self.second_share = second_share  # chance of a second disturbed step (another kind) in the same task
        # v2 keypads: part name -> (numeric variable, digit), and (variable, digit) -> the key's name
        self.digit_of: dict[str, tuple[str, str]] = {}
        self.key_for: dict[tuple[str, str], str] = {}
        for part in hag.parts:
            for edge in part.edges:
                for var, digit in edge.effects.append.items():
                    if var in self.sim.numerics and not part.stateful:
                        self.digit_of.setdefault(part.name, (var, str(digit)))
                        self.key_for.setdefault((var, str(digit)), part.name)

    def _states(self, task: dict[str, Any]) -> tuple[list[Action], list[State]]:
        actions = [Action.from_json(a) for a in task["plan"]]
        path = self.sim.trajectory(self.sim.from_dict(task["initial"]), actions)
        if not path.ok:
            raise ValueError(f"{task['id']}: reference plan refused at {path.refused}: {path.refusal.message}")
        return actions, list(path.states)

    def disturbances(self, before: State, action: Action, expected: State) -> Iterator[tuple[str, str, str, State]]:
        """(kind, part name, detail, disturbed state) for every disturbance applicable at this step."""
        sim = self.sim
        if action.name == "press":
            count = int(action.args[1])
            for wrong in (count + 1, count - 1):
                if wrong >= 1:
                    result = sim.apply(before, Action("press", (action.args[0], wrong)))
                    if result.ok and result.state != expected:
                        yield ("mis_touch", str(action.args[0]),
                               f"pressed {wrong} times instead of {count}{self._off_by(expected, result.state)}",
                               result.state)
            typed = self.digit_of.get(str(action.args[0]))
            if typed is not None:
                var, digit = typed
                for other in KEYPAD_NEIGHBOURS.get(digit, ""):
                    key = self.key_for.get((var, other))
                    if key is None:
                        continue
                    result = sim.apply(before, Action("press", (key, count)))
                    if result.ok and result.state != expected:
                        yield ("mis_touch", str(action.args[0]),
                               f"typed {other} instead of {digit}{self._off_by(expected, result.state)}", result.state)
        if action.name == "rotate":
            part = sim.resolve_part(str(action.args[0]))
            rotation: Rotation = action.args[2]
            for other in sim._rotate_candidates(part, before[sim.index[part.id]]):
                degrees = other.args[2].degrees
                if other.args[2].direction == rotation.direction and degrees != rotation.degrees and \
                        abs(degrees - rotation.degrees) <= max(rotation.degrees / 2, 45):
                    result = sim.apply(before, other)
                    if result.ok and result.state != expected:
                        yield ("rotation_deviation", part.name,
                               f"turned {other.args[2]} to {other.args[1]} instead of {rotation} to {action.args[1]}",
                               result.state)
        for part in sim.hag.parts:
            if part.type == "binary":
                current = expected[sim.index[part.id]]
                other = next(n.id for n in part.nodes if n.id != current)
                flipped = sim.settle(sim.from_dict({part.id: other}, base=expected))
                if flipped != expected:
                    yield ("binary_flip", part.name,
                           f"{part.name} went from {part.node(current).label} to {part.node(other).label}", flipped)

    def _off_by(self, expected: State, disturbed: State) -> str:
        """': the delay shows 1:10 instead of 1:00' for the numeric fields a mis-touch left wrong (v2)."""
        sim = self.sim
        told = []
        for var, numeric in sim.numerics.items():
            have, want = disturbed[sim.index[var]], expected[sim.index[var]]
            if have != want:
                told.append(f"the {sim.variables[var].name} shows {numeric.display_text(have)} instead of "
                            f"{numeric.display_text(want)}")
        return (": " + " and ".join(told)) if told else ""

    def records(self, task: dict[str, Any], rng: random.Random) -> list[dict[str, Any]]:
        """Closed-loop records for one task: one disturbed step (a second of another kind with probability
        `second_share`) and sometimes one undisturbed step."""
        actions, states = self._states(task)
        out = []
        steps = list(range(1, len(actions)))  # intermediate steps: something remains to do afterwards
        by_kind: dict[str, list[tuple[int, str, str, State]]] = {}
        for t in steps:
            for kind, part, detail, disturbed in self.disturbances(states[t - 1], actions[t - 1], states[t]):
                by_kind.setdefault(kind, []).append((t, part, detail, disturbed))
        kinds = sorted(by_kind)
        rng.shuffle(kinds)  # every kind present in this plan is equally likely
        for kind in kinds:
            t, part, detail, disturbed = rng.choice(by_kind[kind])
            try:
                recovery = shortest_plan(self.sim, disturbed, self.sim.to_dict(states[t]), max_expansions=5_000)
            except MageError:
                continue  # not recoverable (e.g. an irreversible flip): no training triple
            if recovery:
                out.append(self._record(task, t, actions, states, kind, part, detail, disturbed, recovery))
                if len(out) > 1 or self.second_share <= 0 or rng.random() >= self.second_share:
                    break
        if steps and rng.random() < self.none_share:
            t = rng.choice(steps)
            out.append(self._record(task, t, actions, states, "none", "", "", states[t], [actions[t]]))
        return out

    def _record(self, task: dict[str, Any], t: int, actions: list[Action], states: list[State], kind: str,
                part: str, detail: str, disturbed: State, recovery: list[Action]) -> dict[str, Any]:
        disturbance: dict[str, Any] = {"kind": kind}
        if part:
            disturbance.update(part=part, detail=detail)
        record = {
            "schema_version": CLOSED_LOOP_VERSION, "id": f"{task['id']}-s{t:02d}-{kind}", "task": task["id"],
            "appliance": task["appliance"], "category": task["category"], "split": task["split"],
            "instruction": task["instruction"], "reference_plan": task["plan_text"], "step": t,
            "history": [str(a) for a in actions[:t]], "disturbance": disturbance,
            "state": self.sim.to_record(disturbed), "expected_state": self.sim.to_record(states[t]),
            "corrective_action": recovery[0].to_json(), "corrective_text": str(recovery[0]),
            "recovery": [str(a) for a in recovery], "image": None,
        }
        if "hag" in task:
            record["hag"] = task["hag"]
        return record
