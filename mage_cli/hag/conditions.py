"""Evaluating HAG conditions (`when`, `requires`, `lit`, ...) against a state mapping: the one reading of a
condition that the HAG layer (displays), the simulator and plan compilation share."""

from __future__ import annotations

from typing import Any, Callable, Hashable, Mapping

from mage_cli.hag.numeric import compare


def value_matches(actual: Any, spec: Any) -> bool:
    """Whether one component value satisfies a condition spec: a value, a list (one of), {not: spec}, or
    for numeric variables a comparison mapping whose keys all hold ({ge: 60, le: 120}; the model reads
    `{eq: v}` for a plain value and `{in: [...]}` for a list)."""
    if isinstance(spec, dict):
        if "not" in spec:
            return not value_matches(actual, spec["not"])
        return all(compare(actual, op, bound) for op, bound in spec.items())
    if isinstance(spec, list):
        return any(str(actual) == str(v) for v in spec)
    return str(actual) == str(spec)


def holds(condition: Mapping[str, Any], get: Callable[[str], Any]) -> bool:
    """Whether every clause of `condition` holds; `get` reads a component's value."""
    for comp, spec in condition.items():  # a plain string spec (the common case) inline: search calls this a lot
        actual = get(comp)
        if spec.__class__ is str:
            if (actual if actual.__class__ is str else str(actual)) != spec:
                return False
        elif not value_matches(actual, spec):
            return False
    return True


def first_failing(condition: Mapping[str, Any], get: Callable[[str], Any]) -> tuple[str, Any] | None:
    """The first clause that does not hold, as (component, spec), or None."""
    for comp, spec in condition.items():
        actual = get(comp)
        if spec.__class__ is str:
            if (actual if actual.__class__ is str else str(actual)) != spec:
                return comp, spec
        elif not value_matches(actual, spec):
            return comp, spec
    return None


def spec_key(spec: Any) -> Hashable:
    """A hashable form of a condition spec (mappings and lists made tuples), for memo keys."""
    if isinstance(spec, dict):
        return tuple(sorted((k, spec_key(v)) for k, v in spec.items()))
    if isinstance(spec, (list, tuple)):
        return tuple(spec_key(v) for v in spec)
    return spec
