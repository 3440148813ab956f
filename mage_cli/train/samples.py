"""Training samples of the six objectives, built from a `mage dataset build` folder.

Main objectives: part grounding (image + name -> box), open-loop planning (-> the whole plan) and
closed-loop adjustment (-> the corrective action). Auxiliary ones: manual-part alignment (box -> name,
point -> name, name -> point), key-step action prediction (next step, remaining steps, press counts,
rotations) and part-state judgement. Every sample is (prompt, answer, image or none); the loss is on
the answer tokens only. Bench appliances are never read, whatever the dataset holds.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator

from mage_cli.hag.io import load_hag
from mage_cli.hag.manual import ManualFilesError, read_page_texts
from mage_cli.hag.model import Hag
from mage_cli.plan.text import parse_plan
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.errors import DatasetError
from mage_cli.fileio import read_jsonl
from mage_cli.synth.aux import ALIGNMENT_KINDS, KEY_STEP_KINDS, STATE_KINDS
from mage_cli.train.prompts import (IMAGE_SLOT, aux_prompt, ground_prompt, manual_block, manual_modes,
                                    manual_page_numbers, observation_block, plan_prompt, step_prompt)

MAIN_OBJECTIVES = ("grounding", "open_loop", "closed_loop")
AUX_OBJECTIVES = ("alignment", "key_steps", "part_state")
OBJECTIVES = MAIN_OBJECTIVES + AUX_OBJECTIVES
FOLLOW_SHARE = 1 / 3  # tasks that give an undisturbed closed-loop sample (the dataset's own `none` steps add more)
AUX_FAMILY = {**{k: "alignment" for k in ALIGNMENT_KINDS}, **{k: "key_steps" for k in KEY_STEP_KINDS},
              **{k: "part_state" for k in STATE_KINDS}}


@dataclass(frozen=True)
class Sample:
    """One next-token-prediction sample."""

    id: str
    objective: str
    prompt: str
    answer: str
    images: tuple[str, ...] = ()  # image paths, one per image slot of the prompt, in order


@dataclass(frozen=True)
class InputConfig:
    """How inputs are written: manual as digest/text/both, observation as text or image."""

    manual: str = "digest"     # comma list of digest, text, pages (page images)
    observation: str = "text"  # text | image
    max_manual_chars: int = 4000
    max_pages: int = 4         # page images per prompt with `pages`


class DatasetReader:
    """Reads a dataset folder lazily (HAGs and page text cached per appliance)."""

    def __init__(self, root: Path | str, inputs: InputConfig = InputConfig()) -> None:
        self.root = Path(root)
        self.inputs = inputs
        if not (self.root / "dataset.json").exists():
            raise DatasetError(f"{self.root} is not a dataset folder (no dataset.json)",
                               fix="build one with `mage dataset build --out DIR`")
        self._hags: dict[str, Hag] = {}
        self._manuals: dict[str, tuple[str, tuple[str, ...]]] = {}
        self._sims: dict[str, Simulator] = {}

    def hag(self, appliance: str) -> Hag:
        """The appliance's HAG from the dataset's library."""
        if appliance not in self._hags:
            self._hags[appliance] = load_hag(self.root / "library" / appliance / "hag.yaml")
        return self._hags[appliance]

    def simulator(self, appliance: str) -> Simulator:
        """The symbolic simulator of an appliance (to replay plan prefixes)."""
        if appliance not in self._sims:
            self._sims[appliance] = Simulator(self.hag(appliance))
        return self._sims[appliance]

    def manual(self, appliance: str) -> tuple[str, tuple[str, ...]]:
        """The manual block of an appliance as the model reads it, and the page images it names."""
        if appliance not in self._manuals:
            hag = self.hag(appliance)
            modes = manual_modes(self.inputs.manual)
            pages = self._page_texts(hag) if "text" in modes else ()
            images: tuple[str, ...] = ()
            if "pages" in modes:
                folder = self.root / "library" / appliance / "pages"
                images = tuple(str(folder / f"page-{n:02d}.png") for n in manual_page_numbers(hag, self.inputs.max_pages))
                missing = [p for p in images if not Path(p).exists()]
                if missing:
                    raise DatasetError(f"{missing[0]} is missing (--manual pages reads page images)",
                                       fix="build the dataset with manuals (without --no-manuals)")
            block = manual_block(hag, self.inputs.manual, pages, self.inputs.max_manual_chars, len(images))
            self._manuals[appliance] = (block, images)
        return self._manuals[appliance]

    def _page_texts(self, hag: Hag) -> tuple[str, ...]:
        """The page text the library wrote for `hag` (its folder's page text files)."""
        try:
            return read_page_texts(hag, self.root / "library" / hag.id)
        except ManualFilesError as err:
            raise DatasetError(f"{err.message} (--manual text reads the page text files)", where=err.where,
                               fix="build the dataset with manuals (without --no-manuals)") from None

    def view_image(self, appliance: str, relative: str) -> str:
        """The path of a rendered view named in a grounding or alignment record."""
        return str(self.root / "library" / appliance / "views" / relative)

    def records(self, name: str, splits: tuple[str, ...]) -> Iterator[dict[str, Any]]:
        """Records of one JSONL file of the dataset, in the given splits (never `bench`)."""
        path = self.root / name
        if not path.exists():
            raise DatasetError(f"{path} is missing", fix="rebuild the dataset with `mage dataset build`")
        for record in read_jsonl(path):
            if record.get("split") in splits and record.get("split") != "bench":
                yield record


def _observation(reader: DatasetReader, hag: Hag, state: dict[str, Any], image: str | None) -> tuple[str, tuple[str, ...]]:
    use_image = reader.inputs.observation == "image" and image is not None
    return observation_block(hag, state, use_image), ((image,) if use_image and image else ())


def _open_loop(reader: DatasetReader, task: dict[str, Any]) -> Sample:
    hag = reader.hag(task["appliance"])
    image = str(reader.root / task["image"]) if task.get("image") else None
    observation, seen = _observation(reader, hag, task["initial"], image)
    manual, pages = reader.manual(hag.id)
    return Sample(task["id"], "open_loop", plan_prompt(manual, observation, task["instruction"]), task["plan_text"],
                  pages + seen)


def _closed_loop(reader: DatasetReader, step: dict[str, Any]) -> Sample:
    hag = reader.hag(step["appliance"])
    image = str(reader.root / step["image"]) if step.get("image") else None
    observation, seen = _observation(reader, hag, step["state"], image)
    manual, pages = reader.manual(hag.id)
    prompt = step_prompt(manual, observation, step["instruction"], step["reference_plan"], step["history"])
    return Sample(step["id"], "closed_loop", prompt, step["corrective_text"], pages + seen)


def _follow(reader: DatasetReader, task: dict[str, Any]) -> Sample | None:
    """Closed loop without a disturbance: at a state the plan predicts, the next action is the plan's next
    step. Without these a model only ever sees disturbed states in the step prompt and, run step by step
    (the sequential track), "corrects" states that need no correction."""
    lines = [line.strip() for line in task["plan_text"].splitlines() if line.strip()]
    if not lines:
        return None
    rng = random.Random(f"follow:{task['id']}")
    if rng.random() >= FOLLOW_SHARE:
        return None
    done = rng.randrange(len(lines))
    sim = reader.simulator(task["appliance"])
    state, _, refusal = sim.run(sim.from_dict(task["initial"]), parse_plan("\n".join(lines[:done])))
    if refusal is not None:  # a plan the dataset validated always runs; skip rather than teach a wrong state
        return None
    hag = reader.hag(task["appliance"])
    manual, pages = reader.manual(hag.id)
    observation = observation_block(hag, sim.to_dict(state), False)
    prompt = step_prompt(manual, observation, task["instruction"], task["plan_text"], lines[:done])
    return Sample(f"{task['id']}-f{done}", "closed_loop", prompt, lines[done], pages)


def _grounding(reader: DatasetReader, query: dict[str, Any]) -> Sample:
    box = "[" + ", ".join(str(int(round(v))) for v in query["box"]) + "]"
    return Sample(query["id"], "grounding", ground_prompt(query["name"]), box,
                  (reader.view_image(query["appliance"], query["image"]),))


def _aux(reader: DatasetReader, record: dict[str, Any], states: dict[str, dict[str, Any]]) -> Sample:
    hag = reader.hag(record["appliance"])
    family = AUX_FAMILY[record["kind"]]
    if family == "alignment":  # as for grounding: image samples stay short, without the manual block
        view = reader.view_image(hag.id, f"{hag.id}/{record['image']}.png")
        return Sample(record["id"], family, aux_prompt("", f"Observation: {IMAGE_SLOT}", record["question"]),
                      record["answer"], (view,))
    state = record.get("state") or states.get(record.get("source", ""))
    observation = observation_block(hag, state, False) if state else None
    manual, pages = reader.manual(hag.id)
    return Sample(record["id"], family, aux_prompt(manual, observation, record["question"]), record["answer"], pages)


def build_samples(reader: DatasetReader, objectives: tuple[str, ...], splits: tuple[str, ...] = ("train",),
                  images: bool = True) -> dict[str, list[Sample]]:
    """Samples per objective (only those asked for); `images=False` drops objectives that need images."""
    unknown = sorted(set(objectives) - set(OBJECTIVES))
    if unknown:
        raise DatasetError(f"unknown objective {unknown[0]!r}", fix=f"choose from {', '.join(OBJECTIVES)}")
    out: dict[str, list[Sample]] = {name: [] for name in objectives}
    states: dict[str, dict[str, Any]] = {}
    follow: list[Sample] = []
    for task in reader.records("tasks.jsonl", splits):
        states[task["id"]] = task["initial"]
        if "open_loop" in out:
            out["open_loop"].append(_open_loop(reader, task))
        if "closed_loop" in out and reader.inputs.observation == "text":  # no images of undisturbed midway states
            sample = _follow(reader, task)
            if sample is not None:
                follow.append(sample)
    if "closed_loop" in out:
        out["closed_loop"] = [_closed_loop(reader, step) for step in reader.records("closed_loop.jsonl", splits)]
        out["closed_loop"] += follow
    if "grounding" in out and images:
        out["grounding"] = [_grounding(reader, q) for q in reader.records("grounding.jsonl", splits)]
    wanted = {family for family in AUX_OBJECTIVES if family in out}
    if wanted:
        for record in reader.records("aux.jsonl", splits):
            family = AUX_FAMILY.get(record["kind"])
            if family in wanted and (images or family != "alignment"):
                out[family].append(_aux(reader, record, states))
    return out


def mixture(samples: dict[str, list[Sample]], weights: dict[str, float], count: int, seed: int) -> list[Sample]:
    """`count` samples drawn objective by objective in proportion to `weights` (deterministic in `seed`)."""
    rng = random.Random(f"mixture:{seed}")
    names = [n for n in sorted(samples) if samples[n] and weights.get(n, 0) > 0]
    if not names:
        raise DatasetError("no training samples for the chosen objectives",
                           fix="check the dataset's train split and the --objectives / --no-aux flags")
    pools = {n: list(samples[n]) for n in names}
    cursors = {n: len(pools[n]) for n in names}
    chosen = []
    for _ in range(count):
        name = rng.choices(names, [weights[n] for n in names])[0]
        if cursors[name] >= len(pools[name]):  # a new epoch of this objective: reshuffle
            rng.shuffle(pools[name])
            cursors[name] = 0
        chosen.append(pools[name][cursors[name]])
        cursors[name] += 1
    return chosen


def bucketed(order: list[Sample], batch_size: int, group: int = 8) -> list[Sample]:
    """The same samples, each run of `group` batches re-split by length, so a batch pads little.

    Batches keep their place in the run's order, so the mixture over time is unchanged.
    """
    out: list[Sample] = []
    span = batch_size * group
    for start in range(0, len(order), span):
        chunk = sorted(order[start:start + span], key=lambda s: (len(s.prompt) + len(s.answer), len(s.images)))
        batches = [chunk[k:k + batch_size] for k in range(0, len(chunk), batch_size)]
        rng = random.Random(f"bucket:{start}")
        rng.shuffle(batches)
        out += [sample for batch in batches for sample in batch]
    return out
