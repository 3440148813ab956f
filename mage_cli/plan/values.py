"""Typed action parameters: durations and rotations, with one parser and one formatter each."""

from __future__ import annotations

import re
from dataclasses import dataclass

from mage_cli.errors import PlanSyntaxError

_DURATION_PART = re.compile(r"(\d+(?:\.\d+)?)\s*(h|hours?|hrs?|min|mins|minutes?|m|s|sec|secs|seconds?)(?![a-z])", re.I)
_UNIT_SECONDS = {"h": 3600, "m": 60, "s": 1}


def parse_duration(text: str) -> int:
    """Parse '3s', '2 min', '1min30s', '1 h' into whole seconds."""
    cleaned = text.strip().lower()
    if not cleaned:
        raise PlanSyntaxError("empty duration", fix="write a duration such as 30s or 2min")
    pos, total, matched = 0, 0.0, False
    for match in _DURATION_PART.finditer(cleaned):
        if cleaned[pos:match.start()].strip():
            break
        unit = match.group(2)[0] if not match.group(2).startswith("min") else "m"
        total += float(match.group(1)) * _UNIT_SECONDS["m" if unit == "m" else unit]
        pos, matched = match.end(), True
    if not matched or cleaned[pos:].strip():
        raise PlanSyntaxError(f"bad duration {text!r}", fix="write a duration such as 30s, 2min or 1min30s")
    return int(round(total))


def format_duration(seconds: int) -> str:
    """Canonical duration text: '45s', '2min', '1min30s', '2h'."""
    if seconds < 0:
        raise ValueError("negative duration")
    if seconds == 0:
        return "0s"
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    if hours and not minutes and not secs:
        return f"{hours}h"
    minutes += hours * 60
    text = f"{minutes}min" if minutes else ""
    return text + (f"{secs}s" if secs else "")


def format_degrees(value: float) -> str:
    """Degrees without a trailing '.0'."""
    return str(int(value)) if float(value).is_integer() else f"{value:g}"


@dataclass(frozen=True)
class Rotation:
    """A rotation: direction and a positive angle in degrees."""

    direction: str  # "clockwise" | "counterclockwise"
    degrees: float

    def signed(self) -> float:
        """Clockwise positive, counterclockwise negative."""
        return self.degrees if self.direction == "clockwise" else -self.degrees

    def __str__(self) -> str:
        return f"{self.direction} {format_degrees(self.degrees)}°"


_ROTATION = re.compile(
    r"^(?:rotate\s+|turn\s+)?(?P<dir>clockwise|counterclockwise|counter-clockwise|anticlockwise|anti-clockwise|cw|ccw)?"
    r"\s*(?:by\s+)?(?P<num>[+-]?\d+(?:\.\d+)?)\s*(?:°|deg|degrees?)?\s*(?P<dir2>clockwise|counterclockwise|cw|ccw)?$",
    re.I,
)


def parse_rotation(text: str) -> Rotation:
    """Parse 'clockwise 60°', 'rotate counterclockwise 30°', '-30°' (counterclockwise) into a Rotation."""
    match = _ROTATION.match(text.strip())
    if not match:
        raise PlanSyntaxError(f"bad rotation {text!r}", fix="write a rotation such as 'clockwise 60°'")
    word = (match.group("dir") or match.group("dir2") or "").lower().replace("-", "")
    number = float(match.group("num"))
    if word in ("counterclockwise", "anticlockwise", "ccw"):
        direction = "counterclockwise"
    elif word in ("clockwise", "cw"):
        direction = "clockwise"
    else:
        direction = "clockwise" if number >= 0 else "counterclockwise"
    if word and number < 0:
        raise PlanSyntaxError(f"bad rotation {text!r}: a direction and a negative angle",
                              fix="write a positive angle after the direction")
    if abs(number) == 0:
        raise PlanSyntaxError(f"bad rotation {text!r}: zero angle", fix="omit the rotate action")
    return Rotation(direction, abs(number))
