"""Prompt texts shared by training and inference, so that a checkpoint sees at test time exactly what it
was trained on.

Inputs follow the paper (manual, observation, instruction, history) in a compact written form a small
model can read on a CPU: the manual as a *part digest* (every operable part with its states in their
order and, for knobs, the angle of each position — what the manual's operating pages say) or as the
extracted page text; the observation as a state caption or an image. Numbers the model must combine
(current position, target position, degrees per position) sit side by side in one line per part.
"""

from __future__ import annotations

from typing import Any, Mapping, Sequence

from mage_cli.hag.model import Hag, Part
from mage_cli.hag.numeric import Numeric
from mage_cli.plan.values import format_degrees
from mage_cli.synth.export import describe_state

IMAGE_SLOT = "<|image|>"  # replaced by the vision tokens of one image


def _part_line(part: Part) -> str:
    head = f"- {part.name} ({part.kind})"
    if not part.nodes:
        verbs = ", ".join(part.actions()) or "none"
        return f"{head}: {verbs}"
    states = []
    for node in part.nodes:
        angle = f" {format_degrees(node.angle)}°" if node.angle is not None else ""
        states.append(f"{node.label}{angle}")
    endless = " (endless)" if any(e.action == "rotate" and e.source == part.nodes[-1].id
                                  and e.target == part.nodes[0].id for e in part.edges) else ""
    return f"{head}: {', '.join(states)}{endless}"


ENTRY_TEXT = {"mmss": "m:ss", "hhmm": "h:mm", "number": "number", "minutes": "minutes", "seconds": "seconds"}
COMPARE_TEXT = {"ge": ">=", "gt": ">", "le": "<=", "lt": "<", "eq": "is"}


def _numeric_text(numeric: Numeric, value: Any, *, amount: bool = False) -> str:
    """A numeric value (or, with `amount`, a signed change) as plans and goals write it, numbers with their
    unit ('1min30s', '8:00', '180 °C', '+10s'); a partial keypad entry as `typed 80`."""
    if isinstance(value, str):
        return f"typed {value}"
    text = numeric.amount_text(value) if amount else numeric.text(value)
    if amount and value > 0:
        text = "+" + text
    return f"{text} {numeric.unit}" if numeric.type == "number" and numeric.unit else text


def _value_text(hag: Hag, comp: str, value: Any) -> str:
    """A value of a component as the digest writes it: a node's label, a numeric value as plan text."""
    numerics = hag.numerics
    if comp in numerics:
        return _numeric_text(numerics[comp], value)
    part = next((p for p in hag.parts if p.id == comp), None)
    if part is not None and part.nodes:
        return next((n.label for n in part.nodes if n.id == value), str(value))
    return str(value).replace("_", " ")


def _condition_text(hag: Hag, cond: Mapping[str, Any]) -> str:
    """A condition in a few words: `status is running`, `cook time >= 1s`, `entry field is cook time or none`."""
    names = {p.id: p.name for p in hag.parts} | {v.id: v.name for v in hag.variables}
    clauses = []
    for comp, spec in cond.items():
        name = names.get(comp, comp)
        if isinstance(spec, Mapping) and "not" in spec:
            clauses.append(f"{name} is not {_value_text(hag, comp, spec['not'])}")
        elif isinstance(spec, Mapping) and "in" in spec:
            clauses.append(f"{name} is " + " or ".join(_value_text(hag, comp, v) for v in spec["in"]))
        elif isinstance(spec, Mapping):
            clauses.append(" and ".join(f"{name} {COMPARE_TEXT.get(op, op)} {_value_text(hag, comp, v)}"
                                        for op, v in spec.items()))
        elif isinstance(spec, (list, tuple)):
            clauses.append(f"{name} is " + " or ".join(_value_text(hag, comp, v) for v in spec))
        else:
            clauses.append(f"{name} is {_value_text(hag, comp, spec)}")
    return ", ".join(clauses)


def _change_texts(hag: Hag, comp: str) -> list[str]:
    """How the parts change numeric variable `comp` (keypad digits apart): `timer + +10min`, `clear sets 0s`,
    each with the condition under which it does (`when status is running`)."""
    numeric = hag.numerics[comp]
    out: list[str] = []
    for part in hag.parts:
        for edge in part.edges:
            fx = edge.effects
            changes = []
            if comp in fx.set:
                changes.append(f"sets {_value_text(hag, comp, fx.set[comp])}")
            if comp in fx.shift:
                changes.append(_numeric_text(numeric, numeric.step * fx.shift[comp], amount=True))
            if comp in fx.add:
                changes.append(_numeric_text(numeric, fx.add[comp], amount=True))
            if comp in fx.clear:
                changes.append(f"clears to {_value_text(hag, comp, hag.variable(comp).initial)}")
            if not changes:
                continue
            verb = "" if edge.action == "press" else f" ({edge.action}{f' {edge.duration}s' if edge.duration else ''})"
            when = f" when {_condition_text(hag, edge.when)}" if edge.when else ""
            out.append(f"{part.name}{verb} {' and '.join(changes)}{when}")
    return list(dict.fromkeys(out))


def _keypad_texts(hag: Hag, comp: str) -> list[str]:
    """The keypad that types into `comp`: its keys from the lowest digit to the highest, per condition."""
    numeric = hag.numerics[comp]
    groups: dict[str, dict[str, str]] = {}
    for part in hag.parts:
        for edge in part.edges:
            digit = edge.effects.append.get(comp)
            if digit is not None:
                when = f" when {_condition_text(hag, edge.when)}" if edge.when else ""
                groups.setdefault(when, {}).setdefault(digit, part.name)
    out = []
    for when, keys in groups.items():
        ordered = [keys[d] for d in sorted(keys)]
        named = ordered[0] if len(ordered) == 1 else f"{ordered[0]} .. {ordered[-1]}"
        out.append(f"keypad {ENTRY_TEXT.get(numeric.entry or '', numeric.entry)} ({named}){when}")
    return out


def numeric_line(hag: Hag, comp: str) -> str:
    """One numeric variable (schema_version 2) in the digest: its range, step, unit and ends, then the
    keys that change it, instead of every value (a 13-hour delay timer is one line, not 79 states)."""
    var, numeric = hag.variable(comp), hag.numerics[comp]
    unit = f" {numeric.unit}" if numeric.unit else ""
    head = f"- {var.name}: {numeric.text(numeric.min)} to {numeric.text(numeric.max)}{unit}, " \
           f"step {numeric.amount_text(numeric.step)}{', wraps' if numeric.at_end == 'wrap' else ''}"
    return "; ".join([head, *_keypad_texts(hag, comp), *_change_texts(hag, comp)])


def manual_digest(hag: Hag) -> str:
    """The manual as a part digest: parts with states (and knob angles), numeric settings (v2: range,
    step, unit, keys and keypad), objects, locations."""
    lines = [f"Appliance: {hag.display_name}", "Parts:"]
    lines += [_part_line(part) for part in hag.parts if part.actions()]  # displays and labels take no action
    if hag.numerics:
        lines.append("Settings:")
        lines += [numeric_line(hag, comp) for comp in hag.numerics]
    if hag.objects:
        lines.append("Objects: " + "; ".join(o.name for o in hag.objects))
    if hag.locations:
        lines.append("Places: " + "; ".join(loc.name for loc in hag.locations))
    return "\n".join(lines)


MANUAL_PARTS = ("digest", "text", "pages")
PAGE_PRIORITY = ("product_overview", "operating_instructions", "programs_settings")


class ManualSpecError(ValueError):
    """A `--manual` value names no known input."""


def manual_modes(spec: str) -> tuple[str, ...]:
    """The parts of a `--manual` value: a comma list of digest, text and pages (`both` = digest,text)."""
    modes = tuple(m.strip() for m in spec.replace("both", "digest,text").split(",") if m.strip())
    bad = [m for m in modes if m not in MANUAL_PARTS]
    if bad or not modes:
        raise ManualSpecError(f"--manual {spec!r}: choose a comma list of {', '.join(MANUAL_PARTS)}")
    return modes


def manual_page_numbers(hag: Hag, max_pages: int) -> list[int]:
    """The pages a model sees as images: product overview, operating and programme pages, in order."""
    pages = hag.pages
    chosen = [p["number"] for kind in PAGE_PRIORITY for p in pages if p.get("type") == kind]
    return sorted(chosen[:max_pages])


def manual_block(hag: Hag, spec: str, pages: Sequence[str] = (), max_chars: int = 4000, page_images: int = 0) -> str:
    """The manual as the model reads it: page-image slots, the part digest and/or page text (truncated)."""
    modes = manual_modes(spec)
    blocks = []
    if "pages" in modes and page_images:
        blocks.append("Manual pages: " + IMAGE_SLOT * page_images)
    if "digest" in modes:
        blocks.append(manual_digest(hag))
    if "text" in modes:
        blocks.append("Manual text:\n" + "\n".join(pages)[:max_chars])
    return "\n".join(blocks)


def readable_state(hag: Hag, state: Mapping[str, Any]) -> Mapping[str, Any]:
    """`state` with numeric values (schema_version 2) written as plans and goals write them ('1min30s',
    '8:00', '180 °C') and a partial keypad entry as `typed 80`; a v1 state is returned as it is."""
    numerics = hag.numerics
    if not numerics:
        return state
    out: dict[str, Any] = {}
    for comp, value in state.items():
        out[comp] = _numeric_text(numerics[comp], value) if comp in numerics else value
    return out


def observation_block(hag: Hag, state: Mapping[str, Any] | None, image: bool) -> str:
    """The observation: an image slot, or the state caption when the model reads text."""
    if image:
        return f"Observation: {IMAGE_SLOT}"
    return f"Observation: {describe_state(readable_state(hag, state or {}), hag)}"


def plan_progress(lines: Sequence[str], history: Sequence[str]) -> int:
    """How many leading plan lines the history has done, in order, with corrections in between skipped."""
    done = 0
    for action in history:
        if done < len(lines) and action == lines[done]:
            done += 1
    return done


def _marked_plan(reference_plan: str, history: Sequence[str]) -> str:
    """The reference plan with the steps the history has done ticked.

    A ticked plan puts the next step right after the last tick, where a small model can find it.
    Corrective actions between plan steps are not listed: the observation shows their effect, and the
    prompt keeps the one form the model was trained on.
    """
    lines = [line.strip() for line in reference_plan.splitlines() if line.strip()]
    done = plan_progress(lines, [h.strip() for h in history])
    return "Plan:\n" + "\n".join(f"[{'x' if k < done else ' '}] {line}" for k, line in enumerate(lines))


def plan_prompt(manual: str, observation: str, instruction: str) -> str:
    """Open-loop planning: the whole plan, one action per line."""
    return f"{manual}\n{observation}\nTask: {instruction}\nWrite the plan."


def step_prompt(manual: str, observation: str, instruction: str, reference_plan: str,
                history: Sequence[str]) -> str:
    """Closed-loop adjustment: the next action after the executed history."""
    return f"{manual}\nTask: {instruction}\n{_marked_plan(reference_plan, history)}\n{observation}\nNext action?"


def ground_prompt(part: str) -> str:
    """Part grounding: the box of a named part in the observation image.

    The manual is left out: a part's name is what the manual contributes here, and leaving the rest out
    keeps image samples short enough to train on a CPU.
    """
    return f"Observation: {IMAGE_SLOT}\nWhere is the {part}? Answer with a box [x1, y1, x2, y2]."


def aux_prompt(manual: str, observation: str | None, question: str) -> str:
    """An auxiliary question (alignment, key step, part state), with its observation when it has one."""
    head = f"{manual}\n" if manual else ""
    seen = f"{observation}\n" if observation else ""
    return f"{head}{seen}{question}"
