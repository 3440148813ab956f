"""The action vocabulary: every action name with its typed parameters."""

from __future__ import annotations

from dataclasses import dataclass

PARAM_TYPES = ("part", "count", "duration", "state", "rotation", "object", "location")


@dataclass(frozen=True)
class ActionSpec:
    """One action of the vocabulary."""

    name: str
    group: str  # "appliance" | "object" | "timing"
    params: tuple[tuple[str, str], ...]  # (parameter name, parameter type)
    description: str


VOCABULARY: dict[str, ActionSpec] = {
    spec.name: spec
    for spec in (
        ActionSpec("press", "appliance", (("part", "part"), ("count", "count")), "press a button N times"),
        ActionSpec("hold", "appliance", (("part", "part"), ("duration", "duration")),
                   "press and hold a button for a duration (child lock, power off)"),
        ActionSpec("rotate", "appliance", (("part", "part"), ("target", "state"), ("rotation", "rotation")),
                   "turn a knob or dial by an angle to a labelled position"),
        ActionSpec("open", "appliance", (("part", "part"),), "open a door, lid or drawer"),
        ActionSpec("close", "appliance", (("part", "part"),), "close a door, lid or drawer"),
        ActionSpec("push", "appliance", (("part", "part"),), "push a lever, drawer or slider in or down"),
        ActionSpec("pull", "appliance", (("part", "part"),), "pull a lever, drawer or handle out or up"),
        ActionSpec("lift", "appliance", (("part", "part"),), "lift a lid, arm or basket"),
        ActionSpec("lower", "appliance", (("part", "part"),), "lower a lid, arm or basket"),
        ActionSpec("set", "appliance", (("part", "part"), ("target", "state")),
                   "move a slider or switch to a named position"),
        ActionSpec("toggle", "appliance", (("part", "part"),), "flip a rocker or toggle switch"),
        ActionSpec("pick", "object", (("object", "object"),), "grasp an object where it is"),
        ActionSpec("move", "object", (("object", "object"), ("source", "location"), ("destination", "location")),
                   "carry a held object from one location to another"),
        ActionSpec("place", "object", (("object", "object"), ("location", "location")),
                   "release a held object at a location"),
        ActionSpec("wait", "timing", (("duration", "duration"),), "wait for a duration"),
    )
}

APPLIANCE_ACTIONS = tuple(n for n, s in VOCABULARY.items() if s.group == "appliance")
OBJECT_ACTIONS = tuple(n for n, s in VOCABULARY.items() if s.group == "object")


def action_schema() -> dict:
    """JSON Schema of a structured action record, generated from the vocabulary."""
    type_schema = {
        "part": {"type": "string", "minLength": 1},
        "object": {"type": "string", "minLength": 1},
        "location": {"type": "string", "minLength": 1},
        "state": {"type": "string", "minLength": 1},
        "count": {"type": "integer", "minimum": 1},
        "duration": {"type": "integer", "minimum": 0, "description": "seconds"},
        "rotation": {
            "type": "object",
            "required": ["direction", "degrees"],
            "additionalProperties": False,
            "properties": {"direction": {"enum": ["clockwise", "counterclockwise"]},
                           "degrees": {"type": "number", "exclusiveMinimum": 0}},
        },
    }
    variants = []
    for spec in VOCABULARY.values():
        variants.append({
            "type": "object",
            "required": ["name", "args"],
            "additionalProperties": False,
            "description": spec.description,
            "properties": {
                "name": {"const": spec.name},
                "args": {
                    "type": "object",
                    "required": [p for p, _ in spec.params],
                    "additionalProperties": False,
                    "properties": {p: type_schema[t] for p, t in spec.params},
                },
            },
        })
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": "https://mage.dev/schemas/action.schema.json",
        "title": "mage structured action",
        "schema_version": 1,
        "oneOf": variants,
    }
