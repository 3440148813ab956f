"""Export to the ShareGPT/LLaVA JSON layout the authors release.

One sample is ``{"id", "image": [paths], "conversations": [{"from": "human", "value": ...},
{"from": "gpt", "value": ...}]}``; the human turn holds one ``<image>`` placeholder per image, in the
order of ``image``. Manual pages come first, then (closed loop) the current observation.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, Sequence

from mage_cli.fileio import write_json
from mage_cli.hag.model import Hag
from mage_cli.plan.vocabulary import VOCABULARY

IMAGE = "<image>"
PagesFor = Callable[[dict[str, Any]], Sequence[str]]


def action_set_text() -> str:
    """The action vocabulary as a bulleted list, `name(params): description` per line."""
    return "\n".join(f"- {spec.name}({', '.join(p for p, _ in spec.params)}): {spec.description}"
                     for spec in VOCABULARY.values())


def describe_state(state: Mapping[str, Any], hag: Hag | None = None) -> str:
    """A state as `name: value` pairs; with the HAG, names and labels instead of ids."""
    if hag is None:
        return "; ".join(f"{comp}: {value}" for comp, value in state.items())
    parts = {p.id: p for p in hag.parts}
    variables = {v.id: v for v in hag.variables}
    objects = {o.id: o for o in hag.objects}
    locations = {loc.id: loc.name for loc in hag.locations}
    items = []
    for comp, value in state.items():
        if comp in parts and parts[comp].nodes:
            label = next((n.label for n in parts[comp].nodes if n.id == value), str(value))
            items.append(f"{parts[comp].name}: {label}")
        elif comp in variables:
            items.append(f"{variables[comp].name}: {value if value != '' else 'empty'}")
        elif comp in objects:
            text = str(value)
            held = text.startswith("held:")
            where = locations.get(text[5:] if held else text, text)
            items.append(f"{objects[comp].name}: {'held at ' + where if held else where}")
        else:
            items.append(f"{comp}: {value}")
    return "; ".join(items)


def _sample(ident: str, images: Sequence[str], human: str, gpt: str) -> dict[str, Any]:
    count = human.count(IMAGE)
    if count != len(images):
        raise ValueError(f"{ident}: {count} {IMAGE} placeholder(s) for {len(images)} image(s)")
    return {"id": ident, "image": list(images),
            "conversations": [{"from": "human", "value": human}, {"from": "gpt", "value": gpt}]}


def _pages_block(manual_pages: Sequence[str]) -> str:
    if not manual_pages:
        return ""
    return "".join(f"{IMAGE}\n" for _ in manual_pages) + "These are pages of the appliance's manual.\n"


def sharegpt_open_loop(task: dict[str, Any], manual_pages: Sequence[str]) -> dict[str, Any]:
    """An open-loop planning sample: manual pages + instruction + action set -> the plan text."""
    human = (f"{_pages_block(manual_pages)}Task: {task['instruction']}\n"
             f"Available actions:\n{action_set_text()}\n"
             "Write the plan, one action per line.")
    return _sample(task["id"], manual_pages, human, task["plan_text"])


def sharegpt_closed_loop(record: dict[str, Any], manual_pages: Sequence[str], *,
                         hag: Hag | None = None) -> dict[str, Any]:
    """A closed-loop sample: instruction, reference plan, history and observation -> the corrective action.

    The observation is the record's image when it has one, else a textual state description.
    """
    history = "\n".join(f"{i}. {step}" for i, step in enumerate(record["history"], 1)) or "none"
    images = list(manual_pages)
    if record.get("image"):
        observation = f"Current observation: {IMAGE}"
        images.append(record["image"])
    else:
        observation = f"Current state: {describe_state(record['state'], hag)}"
    human = (f"{_pages_block(manual_pages)}Task: {record['instruction']}\n"
             f"Reference plan:\n{record['reference_plan']}\n"
             f"Steps done so far:\n{history}\n{observation}\n"
             "What is the next action?")
    return _sample(record["id"], images, human, record["corrective_text"])


def sharegpt_aux(sample: dict[str, Any], *, images: Mapping[str, str] | None = None,
                 hag: Hag | None = None) -> dict[str, Any]:
    """An auxiliary sample: the question (with its image, else the state as text) -> the answer.

    `images` maps an aux record's `image` (a view name or path) to the image path to export.
    """
    image = sample.get("image")
    paths: list[str] = []
    prefix = ""
    if image:
        paths.append((images or {}).get(image, image))
        prefix = f"{IMAGE}\n"
    elif sample.get("state"):
        prefix = f"Current state: {describe_state(sample['state'], hag)}\n"
    return _sample(sample["id"], paths, prefix + sample["question"], sample["answer"])


def record_kind(record: dict[str, Any]) -> str:
    """`sharegpt`, `aux`, `closed_loop` or `task`: which layout a record has."""
    if "conversations" in record:
        return "sharegpt"
    if "question" in record and "kind" in record:
        return "aux"
    if "corrective_text" in record:
        return "closed_loop"
    if "plan_text" in record:
        return "task"
    raise ValueError(f"{record.get('id', '<no id>')}: not a task, closed-loop, aux or ShareGPT record")


def to_sharegpt(record: dict[str, Any], manual_pages: Sequence[str] = ()) -> dict[str, Any]:
    """Any record (task, closed-loop, aux, or already ShareGPT) as a ShareGPT sample."""
    kind = record_kind(record)
    if kind == "sharegpt":
        count = sum(turn["value"].count(IMAGE) for turn in record["conversations"] if turn["from"] == "human")
        images = record.get("image") or []
        if count != len(images):
            raise ValueError(f"{record['id']}: {count} {IMAGE} placeholder(s) for {len(images)} image(s)")
        return record
    if kind == "aux":
        return sharegpt_aux(record)
    if kind == "closed_loop":
        return sharegpt_closed_loop(record, manual_pages)
    return sharegpt_open_loop(record, manual_pages)


def export_sharegpt(records_iter: Iterable[dict[str, Any]], out_path: Path, *,
                    pages_for: PagesFor | None = None) -> int:
    """Write records as one ShareGPT JSON list, atomically; return the number of samples.

    `pages_for(record)` gives a record's manual page images (default: none).
    """
    samples = [to_sharegpt(r, pages_for(r) if pages_for and record_kind(r) in ("task", "closed_loop") else ())
               for r in records_iter]
    write_json(Path(out_path), samples, indent=1, ensure_ascii=False)
    return len(samples)
