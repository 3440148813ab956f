"""An exported tiny dataset, read by a reader that follows the authors' trainer
(Niko-kang/AppliancePlan `src/dataset/sft_dataset.py`, Qwen2-VL-Finetune style `llava_to_openai`,
`src/params.py` image folder, `eval/test_bbox.py` box parsing).

The reader is written here, independently of `mage_cli.synth.export`, and mirrors what their code
does with each sample:
- `image` present -> a str becomes [str]; each path that does not exist as given (relative to the
  current folder!) is joined to `--image_folder`; every image then gets opened;
  present but empty -> their `torch.cat` of no pixel values fails; `video` -> the video branch;
- conversations are taken in (user, assistant) pairs, `human`/`gpt` mapped to `user`/`assistant`;
- each `<image>` (with the newlines around it) becomes one `<|vision_start|><|image_pad|><|vision_end|>`,
  and Qwen's processor needs one pad per image;
- grounding answers are parsed the way test_bbox.py parses its ground truth.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import Any

import pytest

from mage_cli.cli.app import main

pytest.importorskip("pybullet")  # grounding boxes and observation images are rendered

VISION = "<|vision_start|><|image_pad|><|vision_end|>"
ROLES = {"human": "user", "gpt": "assistant"}
BBOX = re.compile(r'\{"bbox_2d":\s*\[([^\]]+)\]\}')  # test_bbox.py's first (JSON) box form


class LoaderError(Exception):
    """What would make the authors' trainer fail or misread a sample."""


def _image_files(sample: dict[str, Any], image_folder: str | None) -> list[str]:
    if "image" not in sample:
        if "video" in sample:
            raise LoaderError("video key: the loader would read videos")
        return []
    files = sample["image"]
    if isinstance(files, str):
        files = [files]
    if not files:
        raise LoaderError("`image` present but empty: torch.cat of no pixel values")
    resolved = []
    for name in files:
        if not os.path.exists(name):
            if name.startswith("http"):
                raise LoaderError(f"{name}: taken for a URL")
            if image_folder is None:
                raise LoaderError(f"{name}: not found and no image_folder to join it to")
            name = os.path.join(image_folder, name)
        if not os.path.isfile(name):
            raise LoaderError(f"{name}: no such image")
        from PIL import Image

        with Image.open(name) as img:
            img.verify()
        resolved.append(name)
    return resolved


def read_like_authors(path: Path, image_folder: str | None) -> list[dict[str, Any]]:
    """Every sample as (messages, images) the way their SupervisedDataset builds it; LoaderError otherwise."""
    data = json.loads(path.read_text(encoding="utf-8"))
    if not isinstance(data, list):
        raise LoaderError("the data file must be a JSON list")
    read = []
    for sample in data:
        if "conversations" not in sample:
            raise LoaderError(f"{sample.get('id')}: no conversations")
        images = _image_files(sample, image_folder)
        turns = sample["conversations"]
        if len(turns) % 2:
            raise LoaderError(f"{sample.get('id')}: odd number of turns (read in pairs)")
        messages = []
        for k, turn in enumerate(turns):
            expected = "human" if k % 2 == 0 else "gpt"
            if turn.get("from") != expected:
                raise LoaderError(f"{sample.get('id')}: turn {k} is {turn.get('from')!r}, not {expected}")
            text = re.sub(r"\n?<image>\n?", VISION, turn["value"])
            messages.append({"role": ROLES[turn["from"]], "content": text})
        pads = sum(m["content"].count("<|image_pad|>") for m in messages if m["role"] == "user")
        if pads != len(images):
            raise LoaderError(f"{sample.get('id')}: {pads} image pads for {len(images)} images")
        if any("<|image_pad|>" in m["content"] or "<|video_pad|>" in m["content"]
               for m in messages if m["role"] == "assistant"):
            raise LoaderError(f"{sample.get('id')}: vision tokens in an answer")
        if not all(m["content"].strip() for m in messages if m["role"] == "assistant"):
            raise LoaderError(f"{sample.get('id')}: empty answer")
        read.append({"sample": sample, "messages": messages, "images": images})
    ids = [r["sample"].get("id") for r in read]
    if len(set(ids)) != len(ids):
        raise LoaderError("repeated ids")
    return read


def _no_conflicts(read: list[dict[str, Any]]) -> None:
    """No two samples of one objective with the same inputs (image files and prompt) and other targets."""
    targets: dict[str, str] = {}
    for r in read:
        key = json.dumps([r["sample"]["objective"], [os.path.realpath(p) for p in r["images"]],
                          [m["content"] for m in r["messages"] if m["role"] == "user"]])
        answer = json.dumps([m["content"] for m in r["messages"] if m["role"] == "assistant"])
        assert targets.setdefault(key, answer) == answer, f"{r['sample']['id']}: same inputs, other target"


@pytest.fixture(scope="module")
def dataset(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Two appliances (one train, one bench), four tasks each, with manuals, boxes and observations."""
    out = tmp_path_factory.mktemp("loader") / "ds"
    assert main(["dataset", "build", "--out", str(out), "--count", "2", "--tasks", "4", "--jobs", "1",
                 "--categories", "dishwasher,microwave", "--observations"]) == 0
    return out


def _export(dataset: Path, out: Path, *extra: str) -> None:
    assert main(["dataset", "export", str(dataset), "--out", str(out), *extra]) == 0


def test_every_exported_sample_passes_the_authors_loader(dataset: Path, tmp_path: Path,
                                                         monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "train" / "all.sharegpt.json"
    _export(dataset, out, "--split", "all")
    monkeypatch.chdir(tmp_path)  # not the dataset: relative paths must resolve through image_folder alone
    meta = json.loads((out.parent / (out.name + ".meta")).read_text())
    assert meta["image_paths"] == "relative to the dataset root"
    folder = (out.parent / meta["image_folder"]).resolve()
    assert folder == dataset.resolve()
    read = read_like_authors(out, str(folder))
    by_objective: dict[str, list[dict[str, Any]]] = {}
    for r in read:
        by_objective.setdefault(r["sample"]["objective"], []).append(r)
    assert meta["samples"] == len(read) and meta["objectives"] == {k: len(v) for k, v in by_objective.items()}
    assert {"open_loop", "closed_loop", "grounding", "alignment", "key_steps", "part_state"} == set(by_objective)
    text_only = [r for r in read if "image" not in r["sample"]]
    assert text_only and all(not r["images"] for r in text_only)
    for r in by_objective["open_loop"] + by_objective["closed_loop"]:  # pages, then the observation
        assert "/pages/page-" in r["images"][0] and "/observations/" in r["images"][-1]
        assert "Current state: " in r["messages"][0]["content"]
    for r in read:
        assert all(not os.path.isabs(p) for p in r["sample"].get("image", []))
    _no_conflicts(read)


def test_grounding_targets_read_back_as_test_bbox_reads_them(dataset: Path, tmp_path: Path) -> None:
    out = tmp_path / "g.json"
    _export(dataset, out, "--split", "all", "--no-pages")
    lines = (dataset / "grounding.jsonl").read_text().splitlines()
    records = {json.loads(line)["id"]: json.loads(line) for line in lines}
    grounding = [r for r in read_like_authors(out, str(dataset)) if r["sample"]["objective"] == "grounding"]
    assert len(grounding) == len(records)  # every part box of every view, none lost
    from PIL import Image

    for r in grounding:
        match = BBOX.search(r["messages"][1]["content"])
        assert match, r["messages"][1]["content"]
        box = [float(v) for v in match.group(1).split(",")]
        with Image.open(r["images"][-1]) as img:  # test_bbox.py sizes the box by the last image
            width, height = img.size
        assert (width, height) == (224, 224)  # a multiple of 28: the model sees the pixels as rendered
        source = records[r["sample"]["id"]]["box"]
        assert box == [min(v, 223) for v in source] and box[0] < box[2] and box[1] < box[3]
        assert records[r["sample"]["id"]]["name"] in r["messages"][0]["content"]


def test_train_split_text_only_and_absolute_paths(dataset: Path, tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "abs.json"
    _export(dataset, out, "--absolute-paths", "--no-pages")
    monkeypatch.chdir(tmp_path)
    read = read_like_authors(out, None)  # absolute paths need no image_folder
    assert read and all(os.path.isabs(p) for r in read for p in r["sample"].get("image", []))
    assert {r["sample"]["id"].split("-")[0].split(":")[0] for r in read} == {"dishwasher_00000"}  # train only
    assert json.loads((tmp_path / "abs.json.meta").read_text())["image_folder"] is None
    _no_conflicts(read)


def test_export_is_byte_identical_and_independent_of_the_working_folder(dataset: Path, tmp_path: Path,
                                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    _export(dataset, tmp_path / "a.json", "--split", "all")
    monkeypatch.chdir(dataset)
    _export(dataset, tmp_path / "b.json", "--split", "all")
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()
    assert (tmp_path / "a.json.meta").read_bytes() == (tmp_path / "b.json.meta").read_bytes()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.json", "a.json.meta", "b.json", "b.json.meta"]


@pytest.mark.parametrize("sample, problem", [
    ({"image": [], "conversations": [{"from": "human", "value": "a"}, {"from": "gpt", "value": "b"}]}, "empty"),
    ({"image": ["front.png"], "conversations": [{"from": "human", "value": "a"}, {"from": "gpt", "value": "b"}]},
     "image pads"),
    ({"image": ["nope.png"], "conversations": [{"from": "human", "value": "<image>"}, {"from": "gpt", "value": "b"}]},
     "no such image"),
    ({"conversations": [{"from": "gpt", "value": "a"}, {"from": "human", "value": "b"}]}, "turn 0"),
    ({"conversations": [{"from": "human", "value": "a"}]}, "odd"),
])
def test_the_reader_rejects_what_the_loader_rejects(tmp_path: Path, sample: dict[str, Any], problem: str) -> None:
    """The reader is no rubber stamp: the old export's `"image": []` and other breakages fail it."""
    from PIL import Image

    Image.new("RGB", (28, 28)).save(tmp_path / "front.png")
    path = tmp_path / "bad.json"
    path.write_text(json.dumps([{"id": "x", **sample}]))
    with pytest.raises(LoaderError, match=problem):
        read_like_authors(path, str(tmp_path))
