"""What a display part shows for a given state: the text the renderer draws and the manual names.

A display (`kind: display`, `states: {type: display}`) names in `shows` the stateful parts and
variables it reads out, main reading first (numeric variables of schema_version 2 in their `format`,
numbers with their unit: see `numeric_reading`). `display_lines` turns their current values into two
lines: the main reading (a time as ``12:00`` / ``1:30``, a setting's label) and the rest, joined
(``100%  RUN  LOCK``). Values that a real display leaves dark (status idle, a switch that is off,
an empty entry) give no text. While the display's `lit` condition fails both lines are empty.
A field that a focus variable (v2) points at flashes on the panel; its reading is written in brackets
(``[8]  30``) and `flashing` names it.
"""

from __future__ import annotations

from typing import Any, Mapping

from mage_cli.hag.conditions import holds
from mage_cli.hag.model import Hag, Part, duration_seconds
from mage_cli.hag.numeric import Numeric

STATUS_TEXT = {"idle": "", "running": "RUN", "paused": "PAUSE", "finished": "END"}
DARK_VALUES = {"", "off", "idle", "none"}  # enum values a display shows as nothing
TIME_UNITS = ("s", "sec", "min", "h")
DIGIT_FORMATS = {"seconds": 1, "minutes": 60}


def clock(seconds: int) -> str:
    """A time as a display shows it: ``M:SS`` below an hour (``12:00``, ``0:45``), else ``H:MM``."""
    seconds = max(0, int(seconds))
    if seconds < 3600:
        return f"{seconds // 60}:{seconds % 60:02d}"
    return f"{seconds // 3600}:{seconds % 3600 // 60:02d}"


def digits_seconds(digits: str, fmt: str | None) -> int:
    """Seconds of a typed time: `mmss` reads ``130`` as 1:30, `minutes` and `seconds` read the number."""
    if not digits:
        return 0
    if fmt in DIGIT_FORMATS:
        return int(digits) * DIGIT_FORMATS[fmt]
    minutes, secs = divmod(int(digits), 100)
    return minutes * 60 + secs


def reading(hag: Hag, comp: str, value: Any) -> str:
    """How one shown component reads on a display ('' when the display leaves it dark)."""
    program = hag.program
    duration = program.duration if program else {}
    parts = {p.id: p for p in hag.parts}
    if comp in parts:
        part = parts[comp]
        node = part.node(str(value))
        if node.display is not None:
            return node.display
        if part.unit in TIME_UNITS and node.value is not None:
            return clock(duration_seconds(float(node.value), part.unit))
        return "" if node.id in DARK_VALUES else node.label.upper()
    var = hag.variable(comp)
    if var.numeric is not None:  # schema_version 2: the value in the variable's display format
        return numeric_reading(var.numeric, value)
    text = str(value)
    if text in var.display:
        return var.display[text]
    if var.type == "digits":
        if duration.get("variable") == comp:
            return clock(digits_seconds(text, duration.get("format")))
        return text
    if comp in {"status", program.status if program else "status"}:
        return STATUS_TEXT.get(text, text.replace("_", " ").upper())
    if text in DARK_VALUES:
        return ""
    if text == "on" and set(var.values) == {"on", "off"}:  # an indicator: a lock symbol, an ECO lamp
        return "LOCK" if var.name.lower().endswith("lock") else var.name.upper()
    return text.replace("_", " ").upper()


def with_unit(text: str, unit: str | None) -> str:
    """A number with its unit as a display prints it: a symbol or a short unit glued after it (``180°C``,
    ``50%``, ``1.5kg``); a unit written as a word (``level``) is not printed, as panels print symbols."""
    if unit and (len(unit) <= 3 or not unit[0].isalpha()):
        return text + unit.replace(" ", "")
    return text


def numeric_reading(numeric: Numeric, value: Any) -> str:
    """A numeric variable (schema_version 2) on a display: the value in its `format` (``1:30``, ``8:00``),
    a number with its unit (``180°C``); a partial keypad entry as typed, in the field's layout (``0:80``)."""
    text = numeric.display_text(value)
    if numeric.type == "number" and not isinstance(value, str):
        return with_unit(text, numeric.unit)
    return text


def initial_values(hag: Hag) -> dict[str, Any]:
    """The initial value of every stateful part and variable."""
    out: dict[str, Any] = {p.id: p.initial for p in hag.parts if p.stateful}
    out.update({v.id: v.initial for v in hag.variables})
    return out


def display_lines(hag: Hag, part: Part, values: Mapping[str, Any]) -> tuple[str, str]:
    """(main reading, other readings) of display `part` in the state `values` (missing components
    take their initial value)."""
    full = initial_values(hag)
    full.update({k: v for k, v in values.items() if k in full})
    if not holds(part.lit, lambda comp: full[comp]):
        return "", ""
    focused = flashing(hag, part, full)
    texts = [reading(hag, comp, full[comp]) for comp in part.shows]
    if focused:
        texts = [f"[{text}]" if comp in focused else text for comp, text in zip(part.shows, texts)]
    main = texts[0] if texts else ""
    return main, "  ".join(t for t in texts[1:] if t)



def flashing(hag: Hag, part: Part, values: Mapping[str, Any]) -> tuple[str, ...]:
    """The components display `part` shows that flash in the state `values`: the fields focus variables
    point at now (v2), in `shows` order; () for a HAG without focus variables."""
    focuses = [v for v in hag.variables if v.is_focus]
    if not focuses:
        return ()
    pointed = {values.get(v.id, v.initial) for v in focuses}
    return tuple(comp for comp in part.shows if comp in pointed)
