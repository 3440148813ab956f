"""Builders for HAG parts, variables and logic, shared by every category of the library.

Each builder returns plain dicts in the HAG file format (docs/hag-format.md). Category modules
combine them; `mage_cli.library.variants` adds the document and page layers.
"""

from __future__ import annotations

import random
from typing import Any, Iterable, Sequence

from mage_cli.plan.values import format_duration

BY = "mage-library"


def prov(page: int | None = None, status: str = "verified") -> dict[str, Any]:
    """Provenance record; `page` is filled in when the manual's pages are laid out."""
    out: dict[str, Any] = {"status": status, "by": BY}
    if page is not None:
        out["page"] = page
    return out


def slug(text: str) -> str:
    """An id from free text: 'Start/Pause' -> 'start_pause'."""
    out = "".join(ch if ch.isalnum() else "_" for ch in text.lower())
    while "__" in out:
        out = out.replace("__", "_")
    return out.strip("_") or "x"


def _part(pid: str, name: str, kind: str, states: dict[str, Any], *, aliases: Sequence[str] = (),
          layout: dict[str, Any] | None = None, description: str | None = None) -> dict[str, Any]:
    part: dict[str, Any] = {"id": pid, "name": name}
    if aliases:
        part["aliases"] = [a for a in aliases if a.lower() != name.lower()]
    part["kind"] = kind
    part["pages"] = []
    if layout:
        part["layout"] = layout
    part["boxes"] = {}
    if description:
        part["description"] = description
    part["provenance"] = prov()
    part["states"] = states
    return part


def binary(pid: str, name: str, kind: str, *, states: tuple[str, str], actions: tuple[str, str],
           initial: str | None = None, labels: tuple[str, str] | None = None, requires: dict | None = None,
           effects: tuple[dict | None, dict | None] = (None, None), irreversible: bool = False,
           **extra: Any) -> dict[str, Any]:
    """A two-state part: states[0] -a0-> states[1] -a1-> states[0] (a1 omitted if irreversible)."""
    a, b = states
    labels = labels or (a.replace("_", " "), b.replace("_", " "))
    forward: dict[str, Any] = {"from": a, "to": b, "action": actions[0]}
    back: dict[str, Any] = {"from": b, "to": a, "action": actions[1]}
    for edge, eff in ((forward, effects[0]), (back, effects[1])):
        if requires:
            edge["requires"] = dict(requires)
        if eff:
            edge["effects"] = eff
    edges = [forward]
    if irreversible:
        forward["irreversible"] = True
    else:
        edges.append(back)
    graph = {"type": "binary", "initial": initial or a,
             "nodes": [{"id": a, "label": labels[0]}, {"id": b, "label": labels[1]}], "edges": edges}
    return _part(pid, name, kind, graph, **extra)


def door(pid: str = "door", name: str = "door", *, kind: str = "door", **extra: Any) -> dict[str, Any]:
    """A hinged door or lid: closed <-> open by open/close."""
    return binary(pid, name, kind, states=("closed", "open"), actions=("open", "close"), **extra)


def lid_lift(pid: str, name: str, **extra: Any) -> dict[str, Any]:
    """A lid that is lifted and lowered: down <-> up."""
    return binary(pid, name, "lid", states=("down", "up"), actions=("lift", "lower"), **extra)


def power_button(pid: str, name: str, *, effects_off: dict | None = None, **extra: Any) -> dict[str, Any]:
    """A latching power button: off <-> on by press."""
    return binary(pid, name, "button", states=("off", "on"), actions=("press", "press"),
                  effects=(None, effects_off), **extra)


def rocker(pid: str, name: str, **extra: Any) -> dict[str, Any]:
    """A rocker/toggle switch: off <-> on by toggle."""
    return binary(pid, name, "switch", states=("off", "on"), actions=("toggle", "toggle"), **extra)


def cyclic_button(pid: str, name: str, options: Sequence[tuple[str, str]], *, initial: str | None = None,
                  requires: dict | None = None, **extra: Any) -> dict[str, Any]:
    """A button that advances through options on each press, wrapping around."""
    nodes = [{"id": i, "label": label} for i, label in options]
    edges = []
    for k, (i, _) in enumerate(options):
        edge: dict[str, Any] = {"from": i, "to": options[(k + 1) % len(options)][0], "action": "press"}
        if requires:
            edge["requires"] = dict(requires)
        edges.append(edge)
    graph = {"type": "discrete", "initial": initial or options[0][0], "nodes": nodes, "edges": edges}
    return _part(pid, name, "button", graph, **extra)


def knob(pid: str, name: str, values: Sequence[float], *, unit: str, quantity: str, step_angle: float,
         label: Any = None, increase: str = "clockwise", wrap: bool = False, one_way: bool = False,
         initial_index: int = 0, requires: dict | None = None, kind: str = "knob",
         labels: Sequence[str] | None = None, **extra: Any) -> dict[str, Any]:
    """A continuous knob discretised into detents `values`, `step_angle` degrees apart."""
    decrease = "counterclockwise" if increase == "clockwise" else "clockwise"
    fmt = label or (lambda v: f"{v:g}{unit}")
    nodes = []
    for k, value in enumerate(values):
        nodes.append({"id": f"{slug(quantity)}_{k}", "label": labels[k] if labels else fmt(value),
                      "value": value, "angle": round(k * step_angle, 3)})
    edges = []
    count = len(values)
    pairs = [(k, k + 1) for k in range(count - 1)] + ([(count - 1, 0)] if wrap else [])
    for a, b in pairs:
        up: dict[str, Any] = {"from": nodes[a]["id"], "to": nodes[b]["id"], "action": "rotate",
                              "direction": increase, "angle": step_angle}
        down: dict[str, Any] = {"from": nodes[b]["id"], "to": nodes[a]["id"], "action": "rotate",
                                "direction": decrease, "angle": step_angle}
        for edge in (up, down):
            if requires:
                edge["requires"] = dict(requires)
        if one_way:
            up["irreversible"] = True
            edges.append(up)
        else:
            edges.extend([up, down])
    graph = {"type": "continuous", "quantity": quantity, "unit": unit,
             "initial": nodes[initial_index]["id"], "nodes": nodes, "edges": edges}
    return _part(pid, name, kind, graph, **extra)


def dial(pid: str, name: str, options: Sequence[tuple[str, str]], *, step_angle: float, wrap: bool = True,
         values: Sequence[float] | None = None, unit: str | None = None, increase: str = "clockwise",
         requires: dict | None = None, **extra: Any) -> dict[str, Any]:
    """A discrete rotary selector (program dial) with labelled positions."""
    decrease = "counterclockwise" if increase == "clockwise" else "clockwise"
    nodes = []
    for k, (i, label) in enumerate(options):
        node: dict[str, Any] = {"id": i, "label": label, "angle": round(k * step_angle, 3)}
        if values is not None:
            node["value"] = values[k]
        nodes.append(node)
    count = len(options)
    pairs = [(k, k + 1) for k in range(count - 1)] + ([(count - 1, 0)] if wrap and count > 2 else [])
    edges = []
    for a, b in pairs:
        for src, dst, direction in ((a, b, increase), (b, a, decrease)):
            edge: dict[str, Any] = {"from": options[src][0], "to": options[dst][0], "action": "rotate",
                                    "direction": direction, "angle": step_angle}
            if requires:
                edge["requires"] = dict(requires)
            edges.append(edge)
    graph: dict[str, Any] = {"type": "discrete", "initial": options[0][0], "nodes": nodes, "edges": edges}
    if unit:
        graph["unit"] = unit
    return _part(pid, name, "dial", graph, **extra)


def slider(pid: str, name: str, options: Sequence[tuple[str, str]], *, kind: str = "slider",
           requires: dict | None = None, **extra: Any) -> dict[str, Any]:
    """A multi-position slide switch: set(part, position) between any two positions."""
    nodes = [{"id": i, "label": label} for i, label in options]
    edges = []
    for a, _ in options:
        for b, _ in options:
            if a != b:
                edge: dict[str, Any] = {"from": a, "to": b, "action": "set"}
                if requires:
                    edge["requires"] = dict(requires)
                edges.append(edge)
    graph = {"type": "discrete", "initial": options[0][0], "nodes": nodes, "edges": edges}
    return _part(pid, name, kind, graph, **extra)


def momentary(pid: str, name: str, edges: Iterable[dict[str, Any]], *, kind: str = "button",
              max_presses: int | None = None, **extra: Any) -> dict[str, Any]:
    """A stateless control acting only through edge effects (start, stop, keypad keys)."""
    graph: dict[str, Any] = {"type": "momentary", "edges": list(edges)}
    if max_presses:
        graph["max_presses"] = max_presses
    return _part(pid, name, kind, graph, **extra)


def display(pid: str, name: str, shows: Sequence[str], *, lit: dict[str, Any] | None = None,
            **extra: Any) -> dict[str, Any]:
    """A display: no actions, it reads out `shows` (main reading first), lit while `lit` holds."""
    part = _part(pid, name, "display", {"type": "display"}, **extra)
    states = part.pop("states")
    part["shows"] = list(shows)
    if lit:
        part["lit"] = dict(lit)
    part["states"] = states  # keep `states` last, like every other part
    return part


def keypad(variable: str, *, max_length: int, names: dict[str, str] | None = None,
           requires: dict | None = None, layout_origin: tuple[float, float] = (0.72, 0.45),
           key_size: float = 0.06) -> list[dict[str, Any]]:
    """Ten digit keys appending to a digits variable, laid out as a phone keypad."""
    keys = []
    order = ["1", "2", "3", "4", "5", "6", "7", "8", "9", "0"]
    for k, digit in enumerate(order):
        row, col = (k // 3, k % 3) if digit != "0" else (3, 1)
        edge: dict[str, Any] = {"action": "press", "effects": {"append": {variable: digit}}}
        if requires:
            edge["requires"] = dict(requires)
        name = (names or {}).get(digit, f"number {digit} key")
        layout = {"face": "front", "x": round(layout_origin[0] + col * key_size * 1.2, 4),
                  "y": round(layout_origin[1] + row * key_size * 1.2, 4), "w": key_size, "h": key_size * 0.8}
        keys.append(momentary(f"key_{digit}", name, [edge], kind="key", max_presses=max_length, layout=layout))
    return keys


def enum_var(vid: str, name: str, values: Sequence[str], initial: str | None = None) -> dict[str, Any]:
    """An enumerated appliance variable."""
    return {"id": vid, "name": name, "type": "enum", "values": list(values), "initial": initial or values[0],
            "provenance": prov()}


def digits_var(vid: str, name: str, max_length: int) -> dict[str, Any]:
    """A number entered digit by digit on a keypad."""
    return {"id": vid, "name": name, "type": "digits", "max_length": max_length, "initial": "",
            "provenance": prov()}


def numeric_var(vid: str, name: str, kind: str, low: Any, high: Any, *, step: Any = None, initial: Any = None,
                unit: str | None = None, wrap: bool = False, entry: str | None = None, max_digits: int | None = None,
                fmt: str | None = None) -> dict[str, Any]:
    """A HAG v2 numeric variable (number, duration or time): its range, step, end behaviour and keypad entry.

    Literals follow docs/hag-format.md: durations as '10min', clock times as '8:00', numbers as numbers.
    An instance with one of these is written as `schema_version: 2` (see variants.build_instance).
    """
    out: dict[str, Any] = {"id": vid, "name": name, "type": kind, "min": low, "max": high}
    if step is not None:
        out["step"] = step
    if unit:
        out["unit"] = unit
    out["at_end"] = "wrap" if wrap else "clamp"
    out["initial"] = low if initial is None else initial
    if entry:
        out["entry"] = entry
        if max_digits is not None:
            out["max_digits"] = max_digits
    if fmt:
        out["format"] = fmt
    out["provenance"] = prov()
    return out


def stepper(pid: str, name: str, variable: str, steps: int, *, requires: dict | None = None,
            message: str | None = None, max_presses: int | None = None, **extra: Any) -> dict[str, Any]:
    """A +/- key: each press moves the numeric `variable` by `steps` steps (negative: down)."""
    edge: dict[str, Any] = {"action": "press"}
    if requires:
        edge["requires"] = dict(requires)
        if message:
            edge["message"] = message
    edge["effects"] = {"inc": {variable: steps}} if steps > 0 else {"dec": {variable: -steps}}
    if abs(steps) == 1:
        edge["effects"] = {"inc": variable} if steps > 0 else {"dec": variable}
    return momentary(pid, name, [edge], max_presses=max_presses, **extra)


def is_numeric_var(var: dict[str, Any]) -> bool:
    """True for a HAG v2 number, duration or time variable."""
    return var.get("type") in ("number", "duration", "time")


def status_var(with_paused: bool = False) -> dict[str, Any]:
    """The program status variable: idle, running, (paused,) finished."""
    values = ["idle", "running"] + (["paused"] if with_paused else []) + ["finished"]
    return enum_var("status", "status", values, "idle")


def interlock(iid: str, when: dict[str, Any], message: str, *, parts: Sequence[str] | None = None,
              all_except: Sequence[str] | None = None) -> dict[str, Any]:
    """A guard that refuses actions on some parts while `when` holds."""
    blocks: dict[str, Any] = {}
    if parts is not None:
        blocks["parts"] = list(parts)
    if all_except is not None:
        blocks["all_except"] = list(all_except)
    return {"id": iid, "when": when, "blocks": blocks, "message": message, "provenance": prov()}


def rule(rid: str, when: dict[str, Any], set_: dict[str, Any], clear: Sequence[str] = ()) -> dict[str, Any]:
    """A reactive rule applied after every action."""
    out: dict[str, Any] = {"id": rid, "when": when, "set": set_}
    if clear:
        out["clear"] = list(clear)
    out["provenance"] = prov()
    return out


def minutes_label(value: float) -> str:
    """Label of a time detent: 0min, 5min, 1min30s."""
    seconds = int(round(value * 60))
    if seconds % 60 == 0:
        return f"{seconds // 60}min"  # one unit along a whole knob: 55min, 60min, 65min
    return format_duration(seconds)


def pick_name(rng: random.Random, options: Sequence[str]) -> str:
    """One name from a synonym list."""
    return options[rng.randrange(len(options))]


def frange(start: float, stop: float, step: float) -> list[float]:
    """Inclusive float range without accumulation drift."""
    count = int(round((stop - start) / step))
    return [round(start + k * step, 6) for k in range(count + 1)]


def grid_layout(count: int, *, x0: float, y0: float, x1: float, y1: float, cols: int,
                size: tuple[float, float]) -> list[dict[str, Any]]:
    """Positions for `count` controls on a panel region, row-major."""
    rows = max(1, -(-count // cols))
    out = []
    for k in range(count):
        r, c = divmod(k, cols)
        cx = x0 + (x1 - x0) * (c + 0.5) / cols
        cy = y0 + (y1 - y0) * (r + 0.5) / rows
        out.append({"face": "front", "x": round(cx - size[0] / 2, 4), "y": round(cy - size[1] / 2, 4),
                    "w": size[0], "h": size[1]})
    return out


def lay(face: str, x: float, y: float, w: float, h: float, behind: str | None = None) -> dict[str, Any]:
    """A part layout on one face (normalised 0..1), optionally behind another part (e.g. a door)."""
    out: dict[str, Any] = {"face": face, "x": round(x, 4), "y": round(y, 4), "w": round(w, 4), "h": round(h, 4)}
    if behind:
        out["behind"] = behind
    return out


def explain(part: dict[str, Any], message: str) -> dict[str, Any]:
    """Give every guarded edge of `part` that has no message of its own the manual's reason."""
    for edge in part["states"]["edges"]:
        if edge.get("requires") and "message" not in edge:
            edge["message"] = message
    return part
