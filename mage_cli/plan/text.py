"""Plan text in the paper's format: one `name(arg, arg, ...)` per line.

`format_plan(parse_plan(text)) == text` for canonical text, and
`parse_plan(format_plan(actions)) == actions` for any actions. A name or label that would not read back
bare (a comma, a parenthesis, a leading quote, surrounding spaces) is written in double quotes:
`set(program, "Cottons, 40 °C")`; see `mage_cli.plan.quoting`.
"""

from __future__ import annotations

import re

from mage_cli.errors import PlanSyntaxError
from mage_cli.plan.action import Action, ArgValue
from mage_cli.plan.quoting import QuoteError, format_argument, scan_arguments, split_arguments
from mage_cli.plan.values import parse_duration, parse_rotation
from mage_cli.plan.vocabulary import VOCABULARY

_LINE = re.compile(r"^\s*([A-Za-z_]+)\s*\((.*)\)\s*$")
# The authors' scorer finds actions anywhere in free text with this shape.
_ANYWHERE = re.compile(r"([A-Za-z_]+)\s*\(([^()\n]*)\)")
_SEPARATORS = re.compile(r"[,()]")
_CALL = re.compile(r"([A-Za-z_]+)\s*\(")  # the same start, for text with quoted arguments


def _convert(ptype: str, raw: str) -> ArgValue:
    if not raw:
        raise PlanSyntaxError("empty argument", fix="fill every argument")
    if ptype == "count":
        if not raw.isdigit() or int(raw) < 1:
            raise PlanSyntaxError(f"bad press count {raw!r}", fix="write a whole number of presses >= 1")
        return int(raw)
    if ptype == "duration":
        return parse_duration(raw)
    if ptype == "rotation":
        return parse_rotation(raw)
    return raw


def parse_action(text: str) -> Action:
    """Parse one action such as `rotate(timer knob, 10min, clockwise 60°)`."""
    match = _LINE.match(text)
    if not match:
        raise PlanSyntaxError(f"not an action: {text.strip()!r}", fix="write name(arg, ...), e.g. press(start button, 1)")
    name = match.group(1).lower()
    spec = VOCABULARY.get(name)
    if spec is None:
        raise PlanSyntaxError(f"unknown action {match.group(1)!r}", fix=f"use one of: {', '.join(VOCABULARY)}")
    try:
        raw_args = split_arguments(match.group(2))
    except QuoteError as err:
        raise PlanSyntaxError(f"{err} in {text.strip()!r}",
                              fix='quote a name as "..." with \\" for a quote and \\\\ for a backslash') from None
    if len(raw_args) != len(spec.params):
        raise PlanSyntaxError(
            f"{name} takes {len(spec.params)} argument(s), got {len(raw_args)}",
            fix=f"write {name}({', '.join(p for p, _ in spec.params)})",
        )
    args = tuple(_convert(ptype, raw) for (_, ptype), raw in zip(spec.params, raw_args))
    return Action(name, args)


def parse_plan(text: str, *, source: str = "<plan>") -> list[Action]:
    """Parse plan text, one action per line; blank lines are ignored. Errors name the line."""
    actions = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        try:
            actions.append(parse_action(line))
        except PlanSyntaxError as err:
            raise PlanSyntaxError(err.message, where=f"{source}:{number}", fix=err.fix) from None
    return actions


def format_action(action: Action) -> str:
    """Canonical text of one action."""
    return str(action)


def format_plan(actions: list[Action]) -> str:
    """Canonical plan text: one action per line, no trailing newline."""
    return "\n".join(format_action(a) for a in actions)


def format_call(name: str, args: list[str]) -> str:
    """`name(a, b)` re-written from arguments `find_actions` found: an argument is quoted when a comma, a
    parenthesis, a leading quote or surrounding space would misread it; any other argument (an empty one
    too) is written as found, so a re-written quote-free action is the text it always was."""
    return f"{name}({', '.join(_refound(a) for a in args)})"


def _refound(arg: str) -> str:
    return format_argument(arg) if arg and (arg != arg.strip() or arg[0] == '"' or _SEPARATORS.search(arg)) else arg


def find_actions(text: str) -> list[tuple[str, list[str]]]:
    """Lenient extraction as the authors' scorer does: every `name(args)` in free text, lower-cased,
    arguments split on commas and stripped. Names outside the vocabulary are kept (they score as wrong).
    A quoted argument is one argument (its commas and parentheses included), unescaped."""
    lowered = text.lower()
    if '"' not in lowered:  # the plain reading, unchanged
        found = []
        for match in _ANYWHERE.finditer(lowered):
            body = match.group(2).strip()
            found.append((match.group(1), [a.strip() for a in body.split(",")] if body else []))
        return found
    return _find_quoted(lowered)


def _find_quoted(text: str) -> list[tuple[str, list[str]]]:
    """find_actions on text holding quotes: the same starts, arguments read by scan_arguments."""
    found, pos = [], 0
    while True:
        match = _CALL.search(text, pos)
        if match is None:
            return found
        got = scan_arguments(text, match.end(), inner_parens=False, line_breaks=False)
        if got is None:  # no action starts in this name (as the plain pattern finds none): look further on
            pos = match.end()
            continue
        found.append((match.group(1), got[0]))
        pos = got[1]
