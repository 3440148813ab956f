"""Export to the ShareGPT/LLaVA JSON list the authors' trainer reads (Niko-kang/AppliancePlan).

One sample is ``{"id", "objective", "image": [paths], "conversations": [{"from": "human", "value": ...},
{"from": "gpt", "value": ...}]}``. The rules follow what their loader (`src/dataset/sft_dataset.py`)
does with a sample:

- `image` is read whenever the key is present, and a sample with the key but no image placeholder
  ends in `torch.cat([])`; so a text-only sample has no `image` key at all (an empty list fails);
- each `<image>` in a human turn becomes one image's vision tokens, so their count equals the
  number of paths, in order; gpt turns hold none; a `video` key and Qwen's own vision tokens
  (`<|image_pad|>`, `<video>`, ...) never appear;
- turns are read in (human, gpt) pairs, so there is an even number of them, alternating;
- a path that does not exist as given is joined to `--image_folder`: paths here are relative to the
  dataset root (pass the dataset folder as `--image_folder`), or absolute with `absolute_paths`.

Keys other than `image`, `video` and `conversations` are ignored by the loader; `objective` names
which of mage's training objectives a sample belongs to. Manual pages come first, then the
observation image. Grounding answers are `{"bbox_2d": [x1, y1, x2, y2]}` in pixels of the image as
the model sees it (Qwen2.5-VL resizes to multiples of 28), the form `eval/test_bbox.py` parses first.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, Sequence

from mage_cli.errors import MageError
from mage_cli.fileio import write_text_atomic
from mage_cli.hag.io import load_hag
from mage_cli.hag.model import Hag
from mage_cli.plan.vocabulary import VOCABULARY

IMAGE = "<image>"
EXPORT_VERSION = 1
SPLITS = ("train", "validation", "bench", "all")
OBJECTIVES = ("open_loop", "closed_loop", "grounding", "alignment", "key_steps", "part_state")
# Tokens the loader or Qwen's processor give a meaning; a literal one in a text would shift the image count.
RESERVED = ("<video>", "<|image_pad|>", "<|video_pad|>", "<|vision_start|>", "<|vision_end|>")
# Qwen2.5-VL's resize, with the pixel bounds of the authors' DataArguments (src/params.py): box targets
# are in pixels of the resized image, which is what the model sees and what test_bbox.py maps back.
PATCH = 28
MIN_PIXELS = 3136
MAX_PIXELS = 12845056
DATASET_FILES = (("tasks.jsonl", "task"), ("closed_loop.jsonl", "closed_loop"), ("aux.jsonl", "aux"),
                 ("grounding.jsonl", "grounding"))
PagesFor = Callable[[dict[str, Any]], Sequence[str]]


class ExportError(MageError):
    """A dataset cannot be exported, or an exported sample would break the authors' loader."""


def aux_family(kind: str) -> str:
    """The training objective of an aux record kind: alignment, key_steps or part_state."""
    # imported here: train/prompts.py and the OpenAI planner import this module for describe_state,
    # and synth.aux pulls in the simulator
    from mage_cli.synth.aux import ALIGNMENT_KINDS, KEY_STEP_KINDS, STATE_KINDS

    for family, kinds in (("alignment", ALIGNMENT_KINDS), ("key_steps", KEY_STEP_KINDS), ("part_state", STATE_KINDS)):
        if kind in kinds:
            return family
    raise ExportError(f"unknown aux kind {kind!r}", fix="regenerate the aux records with this mage")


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


def sample_problems(sample: Mapping[str, Any]) -> list[str]:
    """What in one sample the authors' loader would reject or misread (empty when it reads it as meant)."""
    problems: list[str] = []
    turns = sample.get("conversations")
    if not isinstance(turns, list) or not turns or len(turns) % 2:
        return ["`conversations` must be a non-empty list of (human, gpt) turn pairs"]
    for k, turn in enumerate(turns):
        role = "human" if k % 2 == 0 else "gpt"
        if not isinstance(turn, dict) or turn.get("from") != role or not isinstance(turn.get("value"), str):
            problems.append(f"turn {k} must be {{'from': '{role}', 'value': text}}")
        elif role == "gpt" and not turn["value"].strip():
            problems.append(f"turn {k}: empty answer")
    if problems:
        return problems
    if "video" in sample:
        problems.append("a `video` key makes the loader read videos")
    images: list[Any] = []
    if "image" in sample:
        images = sample["image"]
        if not isinstance(images, list) or not images or not all(isinstance(p, str) and p for p in images):
            problems.append("`image` must be a non-empty list of paths; leave the key out for text-only samples")
            images = images if isinstance(images, list) else []
        relative_urls = [p for p in images if isinstance(p, str) and p.startswith("http")]
        if relative_urls:
            problems.append(f"{relative_urls[0]}: the loader takes a path starting with 'http' for a URL")
    placeholders = sum(t["value"].count(IMAGE) for t in turns[0::2])
    if placeholders != len(images):
        problems.append(f"{placeholders} {IMAGE} placeholder(s) for {len(images)} image(s)")
    if any(IMAGE in t["value"] for t in turns[1::2]):
        problems.append(f"an answer holds {IMAGE}")
    reserved = [tok for tok in RESERVED for t in turns if tok in t["value"]]
    if reserved:
        problems.append(f"the text holds the reserved token {reserved[0]}")
    return problems


def _sample(ident: str, objective: str, images: Sequence[str], human: str, gpt: str) -> dict[str, Any]:
    sample: dict[str, Any] = {"id": ident, "objective": objective}
    if images:  # no key at all for text-only samples: `"image": []` crashes the loader
        sample["image"] = list(images)
    sample["conversations"] = [{"from": "human", "value": human}, {"from": "gpt", "value": gpt}]
    problems = sample_problems(sample)
    if problems:
        raise ExportError(problems[0], where=ident)
    return sample


def _pages_block(manual_pages: Sequence[str]) -> str:
    if not manual_pages:
        return ""
    return "".join(f"{IMAGE}\n" for _ in manual_pages) + "These are pages of the appliance's manual.\n"


def _observation_block(state: Mapping[str, Any], image: str | None, hag: Hag | None) -> str:
    # The state text goes with the image: renders are shared by states that differ only in what
    # cannot be seen (see sim/bullet/cache.py), and such states can need different actions.
    seen = f"Current observation: {IMAGE}\n" if image else ""
    return f"{seen}Current state: {describe_state(state, hag)}\n"


def sharegpt_open_loop(task: dict[str, Any], manual_pages: Sequence[str] = (), *, image: str | None = None,
                       hag: Hag | None = None) -> dict[str, Any]:
    """An open-loop planning sample: manual pages, initial observation and state, instruction, action set
    -> the plan text. `image` is the exported path of the initial-state observation, if any."""
    human = (f"{_pages_block(manual_pages)}{_observation_block(task['initial'], image, hag)}"
             f"Task: {task['instruction']}\nAvailable actions:\n{action_set_text()}\n"
             "Write the plan, one action per line.")
    return _sample(task["id"], "open_loop", [*manual_pages, *([image] if image else [])], human, task["plan_text"])


def sharegpt_closed_loop(record: dict[str, Any], manual_pages: Sequence[str] = (), *, image: str | None = None,
                         hag: Hag | None = None) -> dict[str, Any]:
    """A closed-loop sample: instruction, reference plan, history, observation and state -> the corrective
    action. `image` is the exported path of the observation, if any."""
    history = "\n".join(f"{i}. {step}" for i, step in enumerate(record["history"], 1)) or "none"
    human = (f"{_pages_block(manual_pages)}Task: {record['instruction']}\n"
             f"Reference plan:\n{record['reference_plan']}\n"
             f"Steps done so far:\n{history}\n{_observation_block(record['state'], image, hag)}"
             "What is the next action?")
    return _sample(record["id"], "closed_loop", [*manual_pages, *([image] if image else [])], human,
                   record["corrective_text"])


def model_image_size(width: int, height: int) -> tuple[int, int]:
    """(width, height) of an image as Qwen2.5-VL sees it in the authors' trainer: sides rounded to
    multiples of 28, scaled into [MIN_PIXELS, MAX_PIXELS] with the aspect ratio kept."""
    h = max(PATCH, round(height / PATCH) * PATCH)
    w = max(PATCH, round(width / PATCH) * PATCH)
    if h * w > MAX_PIXELS:
        beta = math.sqrt(height * width / MAX_PIXELS)
        h = max(PATCH, math.floor(height / beta / PATCH) * PATCH)
        w = max(PATCH, math.floor(width / beta / PATCH) * PATCH)
    elif h * w < MIN_PIXELS:
        beta = math.sqrt(MIN_PIXELS / (height * width))
        h = math.ceil(height * beta / PATCH) * PATCH
        w = math.ceil(width * beta / PATCH) * PATCH
    return w, h


def model_box(box: Sequence[float], width: int, height: int) -> list[int] | None:
    """A box [x1, y1, x2, y2] in pixels of an image of `width` x `height`, as integer pixels of the image
    the model sees, clipped to W-1/H-1 as test_bbox.py clips its ground truth (so what it reads back is
    what the model was taught); None when nothing is left of the box."""
    new_w, new_h = model_image_size(width, height)
    sx, sy = new_w / width, new_h / height
    x1, x2 = sorted((round(box[0] * sx), round(box[2] * sx)))
    y1, y2 = sorted((round(box[1] * sy), round(box[3] * sy)))
    x1, x2 = (max(0, min(v, new_w - 1)) for v in (x1, x2))
    y1, y2 = (max(0, min(v, new_h - 1)) for v in (y1, y2))
    return [x1, y1, x2, y2] if x2 > x1 and y2 > y1 else None


def sharegpt_grounding(record: dict[str, Any], image: str, size: tuple[int, int]) -> dict[str, Any] | None:
    """A part-grounding sample: a rendered view and a part name -> `{"bbox_2d": [x1, y1, x2, y2]}`.

    `size` is the (width, height) of the image file; None when the box vanishes at the model's size."""
    box = model_box(record["box"], *size)
    if box is None:
        return None
    human = (f"{IMAGE}\nThis is the {record['view']} view of the appliance. Where is the {record['name']}? "
             'Answer with its bounding box as {"bbox_2d": [x1, y1, x2, y2]} in pixels.')
    return _sample(record["id"], "grounding", [image], human, json.dumps({"bbox_2d": box}))


def sharegpt_aux(sample: dict[str, Any], *, image: str | None = None, initial: Mapping[str, Any] | None = None,
                 hag: Hag | None = None) -> dict[str, Any]:
    """An auxiliary sample: the question, with its image, else its state as text -> the answer.

    `image` is the exported path of the record's image; `initial` is the initial state of the task a
    key-step question is about, given as text when the record has no image and no state of its own.
    """
    if image:
        prefix = f"{IMAGE}\n"
    elif sample.get("state"):
        prefix = f"Current state: {describe_state(sample['state'], hag)}\n"
    elif initial:
        prefix = f"Initial state: {describe_state(initial, hag)}\n"
    else:
        prefix = ""
    return _sample(sample["id"], aux_family(sample["kind"]), [image] if image else [], prefix + sample["question"],
                   sample["answer"])


def record_kind(record: dict[str, Any]) -> str:
    """`sharegpt`, `aux`, `grounding`, `closed_loop` or `task`: which layout a record has."""
    if "conversations" in record:
        return "sharegpt"
    if "question" in record and "kind" in record:
        return "aux"
    if "box" in record and "view" in record:
        return "grounding"
    if "corrective_text" in record:
        return "closed_loop"
    if "plan_text" in record:
        return "task"
    raise ExportError("not a task, closed-loop, aux, grounding or ShareGPT record", where=record.get("id", "<no id>"))


def to_sharegpt(record: dict[str, Any], manual_pages: Sequence[str] = ()) -> dict[str, Any]:
    """A record whose `image` already holds the path to export, or a ShareGPT sample (checked), as a
    ShareGPT sample. Grounding records need the image size and go through `dataset_samples`."""
    kind = record_kind(record)
    if kind == "sharegpt":
        problems = sample_problems(record)
        if problems:
            raise ExportError(problems[0], where=record.get("id", "<no id>"))
        return record
    if kind == "aux":
        return sharegpt_aux(record, image=record.get("image"))
    if kind == "grounding":
        raise ExportError("a grounding record needs its image's size", where=record["id"],
                          fix="export the dataset folder with `mage dataset export`")
    if kind == "closed_loop":
        return sharegpt_closed_loop(record, manual_pages, image=record.get("image"))
    return sharegpt_open_loop(record, manual_pages, image=record.get("image"))


def _inputs(sample: Mapping[str, Any]) -> str:
    turns = sample["conversations"]
    return json.dumps([sample.get("objective"), sample.get("image", []), [t["value"] for t in turns[0::2]]])


def conflicts(samples: Iterable[Mapping[str, Any]]) -> list[tuple[str, str]]:
    """(id, id) of samples of one objective with identical inputs (images and human turns) but different
    answers: a model cannot learn both, and their training signal cancels."""
    first: dict[str, tuple[str, list[str]]] = {}
    found: list[tuple[str, str]] = []
    for sample in samples:
        key = _inputs(sample)
        answers = [t["value"] for t in sample["conversations"][1::2]]
        seen = first.setdefault(key, (sample["id"], answers))
        if seen[1] != answers:
            found.append((seen[0], sample["id"]))
    return found


def check_samples(samples: Sequence[Mapping[str, Any]]) -> None:
    """Raise ExportError on the first sample the loader would misread, a repeated id, or a conflict."""
    ids: set[str] = set()
    for sample in samples:
        problems = sample_problems(sample)
        if problems:
            raise ExportError(problems[0], where=str(sample.get("id", "<no id>")))
        if sample.get("id") in ids:
            raise ExportError(f"id {sample['id']!r} is used twice", fix="give every sample its own id")
        ids.add(sample.get("id"))
    clash = conflicts(samples)
    if clash:
        raise ExportError(f"{len(clash)} pair(s) of samples have identical inputs and different answers, "
                          f"first {clash[0][0]} and {clash[0][1]}", fix="this is a bug in mage; please report it")


def _write(out: Path, text: str) -> None:
    try:
        write_text_atomic(out, text)
    except OSError as err:
        raise ExportError(f"cannot write: {err.strerror or err}", where=str(out),
                          fix="choose a writable file path for --out") from None


def _samples_text(samples: Sequence[Mapping[str, Any]]) -> str:
    return json.dumps(list(samples), ensure_ascii=False, indent=1) + "\n"


def export_sharegpt(records_iter: Iterable[dict[str, Any]], out_path: Path, *,
                    pages_for: PagesFor | None = None) -> int:
    """Write in-memory records (images already as paths to export) as one ShareGPT JSON list, atomically,
    after the loader's checks; return the number of samples. `pages_for(record)` gives a task's or
    closed-loop record's manual page images (default: none)."""
    samples = [to_sharegpt(r, pages_for(r) if pages_for and record_kind(r) in ("task", "closed_loop") else ())
               for r in records_iter]
    check_samples(samples)
    _write(Path(out_path), _samples_text(samples))
    return len(samples)


@dataclass(frozen=True)
class ExportSummary:
    """What `export_dataset` wrote."""

    out: Path
    meta: Path
    samples: int
    objectives: dict[str, int]
    absolute_paths: bool
    image_folder: str | None  # what to pass as the trainer's --image_folder (relative to `out`'s folder)
    skipped: dict[str, int] = field(default_factory=dict)


class _Dataset:
    """Resolves a dataset folder's images to exported paths, checking each file is there."""

    def __init__(self, root: Path, absolute_paths: bool) -> None:
        self.root = root
        self.absolute = absolute_paths
        self._hags: dict[str, Hag] = {}
        self._sizes: dict[str, tuple[int, int]] = {}

    def path(self, relative: str, where: str) -> str:
        """The exported path of a dataset-relative file; ExportError when it is missing."""
        file = self.root / relative
        if not file.is_file():
            raise ExportError(f"{relative} is missing from the dataset", where=where,
                              fix="rebuild the dataset with `mage dataset build` (it resumes)")
        return file.resolve().as_posix() if self.absolute else Path(relative).as_posix()

    def size(self, relative: str) -> tuple[int, int]:
        """(width, height) of an image file of the dataset, from its header."""
        if relative not in self._sizes:
            from PIL import Image

            with Image.open(self.root / relative) as img:
                self._sizes[relative] = img.size
        return self._sizes[relative]

    def hag(self, appliance: str) -> Hag:
        """The appliance's HAG from the dataset's library (cached)."""
        if appliance not in self._hags:
            self._hags[appliance] = load_hag(self.root / "library" / appliance / "hag.yaml")
        return self._hags[appliance]

    def pages(self, appliance: str) -> list[str]:
        """The appliance's manual page images, in page order (none when built without manuals)."""
        folder = self.root / "library" / appliance / "pages"
        return [self.path(p.relative_to(self.root).as_posix(), appliance) for p in sorted(folder.glob("page-*.png"))]


def _open_dataset(root: Path) -> dict[str, Any]:
    if not root.exists():
        raise ExportError("no such dataset folder", where=str(root),
                          fix="build one with `mage dataset build --out DIR`")
    manifest = root / "dataset.json"
    if not root.is_dir() or not manifest.is_file():
        raise ExportError("not a dataset folder (no dataset.json)", where=str(root),
                          fix="pass a folder written by `mage dataset build`")
    try:
        data = json.loads(manifest.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise ExportError(f"dataset.json cannot be read ({type(err).__name__})", where=str(root),
                          fix="rebuild the dataset with `mage dataset build`") from None
    for name, _ in DATASET_FILES:
        if not (root / name).is_file():
            raise ExportError(f"{name} is missing", where=str(root),
                              fix="rebuild the dataset with `mage dataset build`")
    return data


def dataset_samples(root: Path, *, split: str = "train", pages: bool = True,
                    absolute_paths: bool = False) -> tuple[list[dict[str, Any]], dict[str, int]]:
    """The ShareGPT samples of a `mage dataset build` folder (tasks, closed-loop steps, grounding and aux
    samples of one split, or `all`) and the count of records left out by reason, checked as a whole."""
    from mage_cli.synth.aux import ALIGNMENT_KINDS, KEY_STEP_KINDS
    from mage_cli.synth.dataset import split_for
    from mage_cli.synth.jsonl import read_record_file

    if split not in SPLITS:
        raise ExportError(f"unknown split {split!r}", fix=f"choose one of {', '.join(SPLITS)}")
    root = Path(root)
    manifest = _open_dataset(root)
    seed = int(manifest.get("config", {}).get("seed", 0))
    data = _Dataset(root, absolute_paths)
    records = {name: read_record_file(str(root / name), schema) for name, schema in DATASET_FILES}
    initial = {t["id"]: t["initial"] for t in records["tasks.jsonl"]}
    keep = (lambda r: True) if split == "all" else (lambda r: r["split"] == split)
    samples: list[dict[str, Any]] = []
    page_cache: dict[str, list[str]] = {}

    def pages_of(appliance: str) -> list[str]:
        if appliance not in page_cache:
            page_cache[appliance] = data.pages(appliance) if pages else []
        return page_cache[appliance]

    for task in filter(keep, records["tasks.jsonl"]):
        image = data.path(task["image"], task["id"]) if task.get("image") else None
        samples.append(sharegpt_open_loop(task, pages_of(task["appliance"]), image=image,
                                          hag=data.hag(task["appliance"])))
    for step in filter(keep, records["closed_loop.jsonl"]):
        image = data.path(step["image"], step["id"]) if step.get("image") else None
        samples.append(sharegpt_closed_loop(step, pages_of(step["appliance"]), image=image,
                                            hag=data.hag(step["appliance"])))
    skipped: dict[str, int] = {}
    for query in records["grounding.jsonl"]:
        # grounding.jsonl keeps the library's split; the dataset moves some train appliances to
        # validation (split_for), and the export follows the dataset so the splits never mix
        query = {**query, "split": split_for(query["appliance"], query["split"], seed)}
        if not keep(query):
            continue
        relative = f"library/{query['appliance']}/views/{query['image']}"
        sample = sharegpt_grounding(query, data.path(relative, query["id"]), data.size(relative))
        if sample is None:
            skipped["grounding_box_under_a_pixel"] = skipped.get("grounding_box_under_a_pixel", 0) + 1
            continue
        samples.append(sample)
    for record in filter(keep, records["aux.jsonl"]):
        image = record.get("image")
        if image and record["kind"] in ALIGNMENT_KINDS:  # alignment records name a rendered view
            image = f"library/{record['appliance']}/views/{record['appliance']}/{image}.png"
        # a key-step question names the task and the steps done; what comes next depends on where the
        # task started too (a knob at 30% or at 50% needs another turn)
        start = initial.get(record.get("source", "")) if record["kind"] in KEY_STEP_KINDS else None
        samples.append(sharegpt_aux(record, image=data.path(image, record["id"]) if image else None, initial=start,
                                    hag=data.hag(record["appliance"])))
    if not samples:
        raise ExportError(f"no {split} samples in the dataset", where=str(root),
                          fix="choose another --split (train, validation, bench or all)")
    check_samples(samples)
    return samples, skipped


def export_dataset(root: Path, out: Path, *, split: str = "train", pages: bool = True,
                   absolute_paths: bool = False) -> ExportSummary:
    """Export a dataset folder as one ShareGPT JSON list at `out`, and `out` + `.meta` describing it
    (image path mode, the --image_folder to give the trainer, counts, the list's sha256); both atomic.

    The sidecar does not end in `.json`: the authors' tools/merge_train_data.py merges every `*.json`
    of a folder into the training list."""
    root, out = Path(root), Path(out)
    if out.is_dir():  # refused before the work, not after it
        raise ExportError("is a folder", where=str(out), fix="give --out a file path, e.g. DIR/train.sharegpt.json")
    if root.is_dir() and out.resolve().parent == root.resolve() and out.name in ("dataset.json", *dict(DATASET_FILES)):
        raise ExportError("would overwrite a file of the dataset", where=str(out), fix="choose another --out")
    samples, skipped = dataset_samples(root, split=split, pages=pages, absolute_paths=absolute_paths)
    counts = {name: 0 for name in OBJECTIVES}
    for sample in samples:
        counts[sample["objective"]] = counts.get(sample["objective"], 0) + 1
    text = _samples_text(samples)
    # relative to the list's own folder, so that moving dataset and list together keeps it right
    folder = None if absolute_paths else Path(os.path.relpath(root.resolve(), out.resolve().parent)).as_posix()
    meta = {
        "schema_version": EXPORT_VERSION,
        "format": "ShareGPT/LLaVA list for Niko-kang/AppliancePlan src/train/train_sft.py",
        "image_paths": "absolute" if absolute_paths else "relative to the dataset root",
        "image_folder": folder,
        "split": split,
        "pages": pages,
        "samples": len(samples),
        "objectives": counts,
        "skipped": skipped,
        "sha256": hashlib.sha256(text.encode("utf-8")).hexdigest(),
    }
    meta_path = out.with_name(out.name + ".meta")
    _write(out, text)
    _write(meta_path, json.dumps(meta, indent=2) + "\n")
    return ExportSummary(out=out, meta=meta_path, samples=len(samples), objectives=counts,
                         absolute_paths=absolute_paths, image_folder=folder, skipped=skipped)
