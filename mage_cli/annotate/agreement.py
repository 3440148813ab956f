"""Plan agreement of a draft with its reference HAG: tasks synthesized on the reference, each planned on the
draft (start and goal carried over by part names and setting labels), and the draft's plan executed in the
reference's simulator; a task agrees when that execution reaches the task's goal.

A task the draft cannot express (a goal on something the draft lacks), cannot plan (no plan, or none in the
time given) or plans wrongly (refused or short of the goal in the reference) disagrees; the reason is kept.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

from mage_cli.annotate.score import matched_parts, name_key
from mage_cli.errors import MageError

# Per task, on the draft: a budget of expanded states, not seconds, so that the figure does not depend on how
# busy the machine is (a draft whose logic runs away must not stall the bench either).
PLAN_STATES = 3000


@dataclass
class Agreement:
    """How many tasks agree, and why each of the others does not ({reason: count})."""

    tasks: int = 0
    agreed: int = 0
    reasons: dict[str, int] = field(default_factory=dict)

    @property
    def rate(self) -> float:
        return self.agreed / max(1, self.tasks)

    def miss(self, reason: str) -> None:
        """Count one disagreeing task under `reason`."""
        self.reasons[reason] = self.reasons.get(reason, 0) + 1


class _Carrier:
    """Carries component values from the reference's ids to the draft's, by names and labels."""

    def __init__(self, draft: Mapping[str, Any], truth: Mapping[str, Any]) -> None:
        self.part_of: dict[str, dict] = {}  # truth component id -> draft part
        self.truth_parts = {p["id"]: p for p in truth.get("parts", [])}
        self.truth_objects = {o["id"] for o in truth.get("objects", []) or []}
        self.truth_vars = {v["id"]: v for v in truth.get("variables", []) or []}
        for ours, theirs in matched_parts(draft, truth):
            self.part_of[theirs["id"]] = ours
        draft_vars = {name_key(v.get("name", v["id"])): v for v in draft.get("variables", []) or []}
        draft_vars.update({name_key(v["id"]): v for v in draft.get("variables", []) or []})
        self.var_of = {}
        for var in truth.get("variables", []) or []:
            found = draft_vars.get(name_key(var.get("name", var["id"]))) or draft_vars.get(name_key(var["id"]))
            if found is not None:
                self.var_of[var["id"]] = found
        draft_objects = {name_key(o.get("name", o["id"])): o for o in draft.get("objects", []) or []}
        self.object_of = {o["id"]: draft_objects[name_key(o.get("name", o["id"]))] for o in truth.get("objects", []) or []
                          if name_key(o.get("name", o["id"])) in draft_objects}
        truth_places = {loc["id"]: name_key(loc.get("name", loc["id"])) for loc in truth.get("locations", []) or []}
        draft_places = {name_key(loc.get("name", loc["id"])): loc["id"] for loc in draft.get("locations", []) or []}
        self.place_of = {lid: draft_places[name] for lid, name in truth_places.items() if name in draft_places}
        for obj in truth.get("objects", []) or []:  # a place named otherwise: its rank in the object's places
            ours = self.object_of.get(obj["id"])
            if ours is not None and len(ours.get("locations", [])) == len(obj.get("locations", [])):
                for theirs_place, our_place in zip(obj["locations"], ours["locations"]):
                    self.place_of.setdefault(theirs_place, our_place)
        draft_place_names = {loc["id"]: loc.get("name", loc["id"]) for loc in draft.get("locations", []) or []}
        truth_place_names = {loc["id"]: loc.get("name", loc["id"]) for loc in truth.get("locations", []) or []}
        self.place_names = {draft_place_names[ours]: truth_place_names[theirs] for theirs, ours in self.place_of.items()
                            if ours in draft_place_names and theirs in truth_place_names}
        theirs_status = ((truth.get("logic") or {}).get("program") or {}).get("status")
        ours_status = ((draft.get("logic") or {}).get("program") or {}).get("status")
        draft_var_ids = {v["id"]: v for v in draft.get("variables", []) or []}
        if theirs_status and ours_status in draft_var_ids and theirs_status not in self.var_of:
            self.var_of[theirs_status] = draft_var_ids[ours_status]  # the program's status, whatever its name
        # draft part name -> reference part name, for the draft's plans run in the reference
        self.names = {ours["name"]: self.truth_parts[theirs_id]["name"] for theirs_id, ours in self.part_of.items()}

    def _shown_number(self, comp: str, value: Any) -> float | int | None:
        """The number a reference enum variable's display shows for `value` ('t160' shown as '160°C' -> 160):
        a manual tells such a setting by what the display shows."""
        var = self.truth_vars.get(comp)
        if var is None or var.get("type") != "enum":
            return None
        match = re.match(r"^\s*(-?\d+(?:\.\d+)?)", str((var.get("display") or {}).get(str(value), "")))
        if not match:
            return None
        number = float(match.group(1))
        return int(number) if number.is_integer() else number

    def kind(self, comp: str) -> str:
        """What a reference component is, for a disagreement's reason ('an object', 'a variable', ...)."""
        if comp in self.truth_parts:
            return "a part's setting" if comp in self.part_of else "a part"
        if comp in self.truth_objects:
            return "an object's place" if comp in self.object_of else "an object"
        if comp in self.var_of:
            return "a variable's value"
        return "a variable"

    def value(self, comp: str, value: Any) -> tuple[str, Any] | None:
        """(draft component, draft value) for a reference component's value, or None."""
        if comp in self.part_of:
            ours, theirs = self.part_of[comp], self.truth_parts[comp]
            label = next((n.get("label", n["id"]) for n in (theirs.get("states") or {}).get("nodes", [])
                          if str(n["id"]) == str(value)), value)
            node = next((n["id"] for n in (ours.get("states") or {}).get("nodes", [])
                         if name_key(n.get("label", n["id"])) == name_key(label)), None)
            return (ours["id"], node) if node is not None else None
        if comp in self.object_of:
            held, where = ("held:", str(value)[5:]) if str(value).startswith("held:") else ("", str(value))
            place = self.place_of.get(where)  # 'held:reservoir': held above a place, carried by that place
            return (self.object_of[comp]["id"], held + place) if place is not None else None
        if comp in self.var_of:
            var = self.var_of[comp]
            values = [str(v) for v in var.get("values", [])]
            if values:
                match = next((v for v in values if name_key(v) == name_key(value)), None)
                return (var["id"], match) if match is not None else None
            if var.get("type") == "number":
                shown = self._shown_number(comp, value)
                if shown is not None:
                    return var["id"], shown
            return var["id"], value
        return None


def simulatable(draft: Mapping[str, Any]) -> dict[str, Any]:
    """A copy of a draft the simulator takes: a draft may lack its `split`, which only datasets use."""
    data = dict(draft)
    data.setdefault("split", "bench")
    return data


def _rename_action(action: Any, names: Mapping[str, str], places: Mapping[str, str] | None = None) -> Any:
    """The draft's action in the reference's names: its part (draft name -> reference name in `names`) and,
    for an object's moves, its places (draft place name -> reference place name in `places`)."""
    from mage_cli.plan.action import Action

    if action.name == "wait" or not action.args:
        return action
    if action.name in ("pick", "move", "place"):
        places = places or {}
        return Action(action.name, (action.args[0], *(places.get(str(a), a) for a in action.args[1:])))
    return Action(action.name, (names.get(str(action.args[0]), action.args[0]), *action.args[1:]))


def plan_agreement(draft: Mapping[str, Any], truth: Mapping[str, Any], tasks: Sequence[Mapping[str, Any]],
                   states: int = PLAN_STATES) -> Agreement:
    """Agreement of `draft` with `truth` over `tasks` (task records synthesized on `truth`)."""
    from mage_cli.hag.io import load_hag_dict
    from mage_cli.sim.symbolic.engine import Simulator
    from mage_cli.sim.symbolic.search import shortest_plan

    out = Agreement()
    truth_sim = Simulator(load_hag_dict(dict(truth)))
    try:
        draft_sim = Simulator(load_hag_dict(simulatable(draft)))
    except MageError:
        out.tasks = len(tasks)
        out.reasons["draft does not load"] = len(tasks)
        return out
    carrier = _Carrier(draft, truth)
    for task in tasks:
        out.tasks += 1
        start_values = {}
        for comp, value in (task.get("initial") or {}).items():
            carried = carrier.value(comp, value)
            if carried is not None:
                start_values[carried[0]] = carried[1]
        goal: dict[str, Any] = {}
        lacking = None
        for comp, value in (task.get("goal_conditions") or {}).items():
            carried = carrier.value(comp, value)
            if carried is None:
                lacking = comp
                break
            goal[carried[0]] = carried[1]
        if lacking is not None:
            out.miss(f"the goal needs {carrier.kind(lacking)} the draft lacks")
            continue
        try:
            start = draft_sim.from_dict(start_values)
            plan = shortest_plan(draft_sim, start, goal, max_expansions=states)
        except MageError as err:
            out.miss(f"no plan on the draft ({type(err).__name__})")
            continue
        try:
            actions = [_rename_action(a, carrier.names, carrier.place_names) for a in plan]
            end, _, refusal = truth_sim.run(truth_sim.from_dict(dict(task["initial"])), actions)
        except MageError:
            out.miss("the reference cannot run the plan")
            continue
        if refusal is not None:
            out.miss("the reference refuses a step")
        elif truth_sim.satisfies(end, dict(task["goal_conditions"])):
            out.agreed += 1
        else:
            out.miss("the plan falls short in the reference")
    return out
