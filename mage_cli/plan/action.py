"""The structured Action: a vocabulary name with typed arguments."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Union

from mage_cli.errors import PlanSyntaxError
from mage_cli.plan.quoting import format_argument
from mage_cli.plan.values import Rotation, format_duration
from mage_cli.plan.vocabulary import VOCABULARY

ArgValue = Union[str, int, Rotation]


@dataclass(frozen=True)
class Action:
    """One atomic action. Arguments keep the names as written (resolution is the simulator's job)."""

    name: str
    args: tuple[ArgValue, ...]

    def __post_init__(self) -> None:
        spec = VOCABULARY.get(self.name)
        if spec is None:
            raise PlanSyntaxError(f"unknown action {self.name!r}",
                                  fix=f"use one of: {', '.join(VOCABULARY)}")
        if len(self.args) != len(spec.params):
            raise PlanSyntaxError(f"{self.name} takes {len(spec.params)} argument(s), got {len(self.args)}",
                                  fix=f"write {self.name}({', '.join(p for p, _ in spec.params)})")

    def arg(self, param: str) -> ArgValue:
        """The argument named `param` in the vocabulary."""
        names = [p for p, _ in VOCABULARY[self.name].params]
        return self.args[names.index(param)]

    @property
    def target(self) -> str:
        """The part or object the action is about ('' for wait)."""
        return "" if self.name == "wait" else str(self.args[0])

    def to_json(self) -> dict[str, Any]:
        """Structured record matching schemas/action.schema.json."""
        out: dict[str, Any] = {}
        for (param, ptype), value in zip(VOCABULARY[self.name].params, self.args):
            if ptype == "rotation":
                assert isinstance(value, Rotation)
                out[param] = {"direction": value.direction, "degrees": value.degrees}
            else:
                out[param] = value
        return {"name": self.name, "args": out}

    @classmethod
    def from_json(cls, record: dict[str, Any]) -> "Action":
        """Inverse of to_json."""
        name = record["name"]
        spec = VOCABULARY.get(name)
        if spec is None:
            raise PlanSyntaxError(f"unknown action {name!r}", fix=f"use one of: {', '.join(VOCABULARY)}")
        args: list[ArgValue] = []
        for param, ptype in spec.params:
            value = record["args"][param]
            if ptype == "rotation":
                value = Rotation(value["direction"], float(value["degrees"]))
            args.append(value)
        return cls(name, tuple(args))

    def __str__(self) -> str:
        parts = []
        for (_, ptype), value in zip(VOCABULARY[self.name].params, self.args):
            if ptype == "duration":
                parts.append(format_duration(int(value)))
            elif isinstance(value, str):  # a name or label: quoted only when it would not read back bare
                parts.append(format_argument(value))
            else:
                parts.append(str(value))
        return f"{self.name}({', '.join(parts)})"
