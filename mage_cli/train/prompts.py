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


def manual_digest(hag: Hag) -> str:
    """The manual as a part digest: parts with states (and knob angles), objects, locations."""
    lines = [f"Appliance: {hag.display_name}", "Parts:"]
    lines += [_part_line(part) for part in hag.parts if part.actions()]  # displays and labels take no action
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


def observation_block(hag: Hag, state: Mapping[str, Any] | None, image: bool) -> str:
    """The observation: an image slot, or the state caption when the model reads text."""
    if image:
        return f"Observation: {IMAGE_SLOT}"
    return f"Observation: {describe_state(state or {}, hag)}"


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
