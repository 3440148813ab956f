"""A panel layout for HAGs written without one, so that the pybullet scene can draw them.

The scene draws only parts with a `layout` (a rectangle on a face of the body). Library instances and
the v2 examples carry one; a schema_version 2 HAG written by hand from a manual usually does not, and
its scene would be a bare box with nothing to press and no display to read. `auto_layout` gives such a
HAG a plain, deterministic panel on the front face:

- a door fills the left of the front face and the controls take a column on its right; without a door
  the controls span the front face (a lid lies on the top face, drawers and trays fill the bottom);
- displays come first in the control area, one band each, then the other controls in a grid in the
  order the HAG lists them (the order a manual's panel diagram usually numbers them).

Only HAGs of schema_version 2 in which no part has a layout are laid out; everything else (every v1
file, any HAG with a layout of its own) is returned unchanged, so its images stay the same.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

from mage_cli.hag.model import Hag, Part

DOOR = {"face": "front", "x": 0.04, "y": 0.06, "w": 0.62, "h": 0.88}
LID = {"face": "top", "x": 0.1, "y": 0.1, "w": 0.8, "h": 0.8}
COLUMN = (0.70, 0.06, 0.26, 0.88)  # x, y, w, h of the control area beside a door
FULL = (0.08, 0.06, 0.84, 0.60)  # the control area of a front face without a door
BOTTOM = (0.08, 0.70, 0.84, 0.24)  # drawers and trays below the controls
DISPLAY_H = 0.10  # height of one display band (face fraction)
MARGIN = 0.15  # fraction of a grid cell left free around a control
BIG_KINDS = ("drawer", "tray")


def needs_layout(hag: Hag) -> bool:
    """Whether `auto_layout` lays out this HAG: schema_version 2 and no part with a face to sit on."""
    return hag.schema_version >= 2 and bool(hag.parts) and not any(p.layout.get("face") for p in hag.parts)


def _rect(x: float, y: float, w: float, h: float, face: str = "front") -> dict[str, Any]:
    return {"face": face, "x": round(x, 4), "y": round(y, 4), "w": round(w, 4), "h": round(h, 4)}


def _grid(parts: list[Part], area: tuple[float, float, float, float], columns: int) -> dict[str, dict[str, Any]]:
    """Controls in rows of `columns` cells filling `area`, each cell shrunk by MARGIN; cells stay about
    square on the face (at most as tall as wide) so knobs and keys keep their shape."""
    x0, y0, w, h = area
    rows = max(1, math.ceil(len(parts) / columns))
    cell_w, cell_h = w / columns, min(h / rows, w / columns)
    out = {}
    for k, part in enumerate(parts):
        row, col = divmod(k, columns)
        out[part.id] = _rect(x0 + col * cell_w + cell_w * MARGIN / 2, y0 + row * cell_h + cell_h * MARGIN / 2,
                             cell_w * (1 - MARGIN), cell_h * (1 - MARGIN))
    return out


def panel_layout(hag: Hag) -> dict[str, dict[str, Any]]:
    """Part id -> layout rectangle for every part of `hag` (see the module docstring)."""
    doors = [p for p in hag.parts if p.kind == "door"]
    lids = [p for p in hag.parts if p.kind == "lid"]
    big = [p for p in hag.parts if p.kind in BIG_KINDS]
    displays = [p for p in hag.parts if p.is_display]
    controls = [p for p in hag.parts if p not in doors + lids + big + displays]
    out: dict[str, dict[str, Any]] = {}
    if doors:  # one door takes the opening; further doors share it side by side
        width = DOOR["w"] / len(doors)
        for k, door in enumerate(doors):
            out[door.id] = _rect(DOOR["x"] + k * width, DOOR["y"], width, DOOR["h"])
    for k, lid in enumerate(lids):
        width = LID["w"] / len(lids)
        out[lid.id] = _rect(LID["x"] + k * width, LID["y"], width, LID["h"], "top")
    x, y, w, h = COLUMN if doors else (FULL if big else (FULL[0], FULL[1], FULL[2], FULL[3] + BOTTOM[3]))
    if big:
        if doors:  # below the controls in the column
            h, bottom = h * 0.7, (x, y + h * 0.72, w, h * 0.28)
        else:
            bottom = BOTTOM
        bx, by, bw, bh = bottom
        for k, part in enumerate(big):
            out[part.id] = _rect(bx, by + k * bh / len(big), bw, bh / len(big) * 0.9)
    for part in displays:
        out[part.id] = _rect(x, y, w, DISPLAY_H * 0.9)
        y, h = y + DISPLAY_H, h - DISPLAY_H
    if controls:
        columns = (3 if len(controls) > 8 else 2) if doors else min(len(controls), 6)
        out.update(_grid(controls, (x, y, w, max(h, 0.05)), columns))
    return out


def auto_layout(hag: Hag) -> Hag:
    """`hag` with a panel layout on every part when it has none (schema_version 2 only), else `hag`."""
    if not needs_layout(hag):
        return hag
    layout = panel_layout(hag)
    parts = tuple(dataclasses.replace(p, layout=layout[p.id]) if p.id in layout else p for p in hag.parts)
    return dataclasses.replace(hag, parts=parts)
