"""ShareGPT/LLaVA export: layout, one <image> placeholder per image, no `image` key without images,
grounding boxes, conflict and loader-rule checks, atomic JSON list, typed errors."""

from __future__ import annotations

import json
import random
from functools import lru_cache
from pathlib import Path
from typing import Any

import pytest

from mage_cli.cli.app import main
from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.model import Hag
from mage_cli.library.variants import build_instance
from mage_cli.plan.vocabulary import VOCABULARY
from mage_cli.synth.aux import aux_samples
from mage_cli.synth.export import (IMAGE, ExportError, check_samples, conflicts, export_dataset, export_sharegpt,
                                   model_box, model_image_size, sample_problems, sharegpt_aux, sharegpt_closed_loop,
                                   sharegpt_grounding, sharegpt_open_loop, to_sharegpt)
from mage_cli.synth.inject import Injector
from mage_cli.synth.plans import SynthConfig, tasks_for_hag

PAGES = ["library/microwave_00000/pages/page-03.png", "library/microwave_00000/pages/page-05.png"]
OBS = "observations/microwave_00000/front-224-0001.png"


@lru_cache(maxsize=None)
def _data() -> tuple[Hag, list[dict[str, Any]], list[dict[str, Any]], list[dict[str, Any]]]:
    data = build_instance("microwave", 0)
    data["parts"][0]["boxes"] = {"front": {"box": [10, 20, 110, 220]}}
    hag = load_hag_dict(data)
    tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=4))
    injector = Injector(hag)
    loops = [r for t in tasks for r in injector.records(t, random.Random(0))]
    return hag, tasks, loops, aux_samples(hag, tasks, loops, random.Random(0))


def _check_layout(sample: dict[str, Any]) -> None:
    assert set(sample) <= {"id", "objective", "image", "conversations"}
    assert "image" not in sample or sample["image"]  # never `"image": []`
    human, gpt = sample["conversations"]
    assert human["from"] == "human" and gpt["from"] == "gpt" and gpt["value"]
    assert human["value"].count(IMAGE) == len(sample.get("image", []))
    assert IMAGE not in gpt["value"] and sample_problems(sample) == []


def test_open_loop_has_pages_observation_state_instruction_actions_and_plan() -> None:
    hag, tasks, _, _ = _data()
    sample = sharegpt_open_loop(tasks[0], PAGES, image=OBS, hag=hag)
    _check_layout(sample)
    human = sample["conversations"][0]["value"]
    assert sample["image"] == [*PAGES, OBS] and human.startswith(f"{IMAGE}\n{IMAGE}\n")
    assert f"Current observation: {IMAGE}\nCurrent state: " in human and "microwave door: closed" in human
    assert tasks[0]["instruction"] in human and all(f"- {name}(" in human for name in VOCABULARY)
    assert sample["conversations"][1]["value"] == tasks[0]["plan_text"] and sample["objective"] == "open_loop"
    text_only = sharegpt_open_loop(tasks[0], [], hag=hag)
    _check_layout(text_only)
    assert "image" not in text_only and "Current state: " in text_only["conversations"][0]["value"]


def test_open_loop_inputs_tell_initial_states_apart() -> None:
    """Two tasks with one instruction but different starts must not look alike (their plans differ)."""
    hag, tasks, _, _ = _data()
    task = tasks[0]
    other = {**task, "id": "other", "initial": {**task["initial"], "door": "open"}, "plan_text": "close(door)"}
    samples = [sharegpt_open_loop(t, PAGES, hag=hag) for t in (task, other)]
    assert conflicts(samples) == []
    bare = [{**s, "conversations": [{"from": "human", "value": task["instruction"]}, s["conversations"][1]]}
            for s in samples]  # the old export's input: no state, no observation
    assert conflicts(bare) == [(task["id"], "other")]


def test_closed_loop_observation_image_and_state_text() -> None:
    hag, _, loops, _ = _data()
    record = loops[0]
    text = sharegpt_closed_loop(record, PAGES, hag=hag)
    _check_layout(text)
    human = text["conversations"][0]["value"]
    assert len(text["image"]) == 2 and "Current state: " in human and "microwave door: " in human
    assert record["reference_plan"] in human and all(step in human for step in record["history"])
    assert text["conversations"][1]["value"] == record["corrective_text"]
    with_image = sharegpt_closed_loop(record, PAGES, image=OBS, hag=hag)
    _check_layout(with_image)
    assert with_image["image"] == [*PAGES, OBS]
    assert f"Current observation: {IMAGE}\nCurrent state: " in with_image["conversations"][0]["value"]


def test_aux_samples_export_with_view_images() -> None:
    hag, _, _, aux = _data()
    families = set()
    for record in aux:
        image = "library/microwave_00000/views/microwave_00000/front.png" if record["image"] else None
        sample = sharegpt_aux(record, image=image, hag=hag)
        _check_layout(sample)
        families.add(sample["objective"])
        assert sample.get("image") == ([image] if image else None)
        assert sample["conversations"][1]["value"] == record["answer"]
    assert families == {"alignment", "part_state", "key_steps"}
    key_step = next(r for r in aux if r["kind"] == "next_step")
    with_state = sharegpt_aux(key_step, initial={"door": "open"}, hag=hag)
    assert with_state["conversations"][0]["value"].startswith("Initial state: microwave door: open\n")


def test_model_image_size_and_boxes_follow_qwen_resize() -> None:
    assert model_image_size(224, 224) == (224, 224)
    assert model_image_size(800, 1035) == (812, 1036)  # sides rounded to multiples of 28
    assert model_image_size(10, 10) == (56, 56)  # at least MIN_PIXELS
    w, h = model_image_size(8000, 6000)
    assert w * h <= 12845056 and w % 28 == 0 and h % 28 == 0
    assert model_box([35, 51, 139, 172], 224, 224) == [35, 51, 139, 172]
    assert model_box([0, 0, 224, 224], 224, 224) == [0, 0, 223, 223]  # clipped as test_bbox.py clips
    assert model_box([100, 50, 200, 150], 200, 200) == [98, 49, 195, 147]  # 200 px -> 196 px, scaled
    assert model_box([223, 10, 224, 20], 224, 224) is None


def test_grounding_sample_answers_a_bbox_2d_box() -> None:
    record = {"id": "m:front:door", "view": "front", "name": "microwave door", "box": [35, 51, 139, 224]}
    sample = sharegpt_grounding(record, "library/m/views/m/front.png", (224, 224))
    assert sample is not None
    _check_layout(sample)
    assert sample["objective"] == "grounding" and sample["image"] == ["library/m/views/m/front.png"]
    assert "microwave door" in sample["conversations"][0]["value"]
    assert json.loads(sample["conversations"][1]["value"]) == {"bbox_2d": [35, 51, 139, 223]}
    assert sample["conversations"][1]["value"] == '{"bbox_2d": [35, 51, 139, 223]}'  # test_bbox.py's regex form


def _pair(human: str, gpt: str = "y", **extra: Any) -> dict[str, Any]:
    return {"id": "x", **extra, "conversations": [{"from": "human", "value": human}, {"from": "gpt", "value": gpt}]}


@pytest.mark.parametrize("sample, problem", [
    (_pair("text", image=[]), "non-empty list"),
    (_pair("no image", image=["a.png"]), "placeholder"),
    (_pair(f"{IMAGE}{IMAGE}", image=["a.png"]), "placeholder"),
    (_pair(f"{IMAGE}", gpt=f"{IMAGE}", image=["a.png"]), "answer holds"),
    (_pair("a", video=["v.mp4"]), "video"),
    (_pair("see <|image_pad|>"), "reserved"),
    (_pair(f"{IMAGE}", image=["http_cache/a.png"]), "URL"),
    ({"id": "x", "conversations": [{"from": "human", "value": "a"}]}, "pairs"),
    ({"id": "x", "conversations": [{"from": "gpt", "value": "a"}, {"from": "human", "value": "b"}]}, "turn 0"),
    (_pair("a", gpt=" "), "empty answer"),
])
def test_loader_rules_are_checked(sample: dict[str, Any], problem: str) -> None:
    assert any(problem in p for p in sample_problems(sample))
    with pytest.raises(ExportError, match=problem):
        to_sharegpt(sample)


def test_check_samples_refuses_repeated_ids_and_conflicts() -> None:
    check_samples([_pair("a"), {**_pair("a"), "id": "z"}])  # same input, same answer: fine
    with pytest.raises(ExportError, match="used twice"):
        check_samples([_pair("a"), _pair("b")])
    with pytest.raises(ExportError, match="identical inputs and different answers"):
        check_samples([_pair("a", gpt="1"), {**_pair("a", gpt="2"), "id": "z"}])
    # one objective at a time: the same question may have another answer in another objective
    check_samples([_pair("a", gpt="1", objective="p"), {**_pair("a", gpt="2", objective="q"), "id": "z"}])
    with pytest.raises(ExportError, match="not a task"):
        to_sharegpt({"id": "x"})


def test_export_writes_a_json_list(tmp_path: Path) -> None:
    hag, tasks, loops, aux = _data()
    out = tmp_path / "out" / "sharegpt.json"
    records = [*tasks, *loops, *[{**a, "image": None} for a in aux if a["kind"] not in ("box_to_name", "point_to_name",
                                                                                    "name_to_point")]]
    count = export_sharegpt(iter(records), out, pages_for=lambda r: PAGES)
    data = json.loads(out.read_text(encoding="utf-8"))
    assert count == len(data) == len(records)
    for sample in data:
        _check_layout(sample)
    assert [s["id"] for s in data] == [r["id"] for r in records]
    assert any("image" not in s for s in data)  # text-only aux samples carry no `image` key
    assert not list(out.parent.glob("*.tmp")) and not list(out.parent.glob(".*"))
    again = tmp_path / "again.json"
    export_sharegpt(data, again)  # ShareGPT samples pass through unchanged
    assert again.read_bytes() == out.read_bytes()


def test_missing_or_wrong_dataset_folder_is_a_typed_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(ExportError, match="no such dataset folder"):
        export_dataset(tmp_path / "nope", tmp_path / "o.json")
    with pytest.raises(ExportError, match="not a dataset folder"):
        export_dataset(tmp_path, tmp_path / "o.json")
    (tmp_path / "dataset.json").write_text("{}")
    with pytest.raises(ExportError, match="unknown split"):
        export_dataset(tmp_path, tmp_path / "o.json", split="bogus")
    with pytest.raises(ExportError, match="tasks.jsonl is missing"):
        export_dataset(tmp_path, tmp_path / "o.json")
    capsys.readouterr()
    assert main(["dataset", "export", str(tmp_path / "nope"), "--out", str(tmp_path / "o.json")]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no such dataset folder" in err and "Traceback" not in err
    assert not (tmp_path / "o.json").exists() and not (tmp_path / "o.json.meta").exists()


def _grounding(appliance: str, box: list[int]) -> dict[str, Any]:
    return {"schema_version": 1, "id": f"{appliance}:front:door", "appliance": appliance, "category": "toaster",
            "split": "train", "view": "front", "image": f"{appliance}/front.png", "size": [300, 200],
            "part": "door", "name": "door", "box": box}


def test_grounding_follows_the_dataset_split_and_the_image_size(tmp_path: Path) -> None:
    """grounding.jsonl keeps the library's split; toaster_00008 is a validation appliance of the dataset."""
    from PIL import Image

    (tmp_path / "dataset.json").write_text(json.dumps({"config": {"seed": 0}}))
    for name in ("tasks.jsonl", "closed_loop.jsonl", "aux.jsonl"):
        (tmp_path / name).write_text("")
    records = [_grounding("toaster_00000", [30, 20, 150, 100]), _grounding("toaster_00008", [0, 0, 300, 200])]
    (tmp_path / "grounding.jsonl").write_text("".join(json.dumps(r) + "\n" for r in records))
    for record in records:
        view = tmp_path / "library" / record["appliance"] / "views" / record["image"]
        view.parent.mkdir(parents=True)
        Image.new("RGB", (300, 200)).save(view)
    out = tmp_path / "out" / "train.json"
    summary = export_dataset(tmp_path, out)
    train = json.loads(out.read_text())
    assert summary.samples == 1 and summary.objectives["grounding"] == 1 and summary.image_folder == ".."
    assert train[0]["id"] == "toaster_00000:front:door"
    assert train[0]["image"] == ["library/toaster_00000/views/toaster_00000/front.png"]
    # 300 x 200 is seen as 308 x 196 (multiples of 28): the box is scaled to those pixels
    assert json.loads(train[0]["conversations"][1]["value"]) == {"bbox_2d": [31, 20, 154, 98]}
    validation = json.loads((export_dataset(tmp_path, tmp_path / "v.json", split="validation").out).read_text())
    assert [s["id"] for s in validation] == ["toaster_00008:front:door"]
    assert json.loads(validation[0]["conversations"][1]["value"]) == {"bbox_2d": [0, 0, 307, 195]}
    with pytest.raises(ExportError, match="is a folder"):
        export_dataset(tmp_path, tmp_path / "library")
    with pytest.raises(ExportError, match="overwrite a file of the dataset"):
        export_dataset(tmp_path, tmp_path / "tasks.jsonl")
    with pytest.raises(ExportError, match="no bench samples"):
        export_dataset(tmp_path, tmp_path / "b.json", split="bench")
    (tmp_path / "library" / "toaster_00000" / "views" / "toaster_00000" / "front.png").unlink()
    with pytest.raises(ExportError, match="is missing from the dataset"):
        export_dataset(tmp_path, out)
    assert json.loads(out.read_text()) == train  # a failed export leaves the previous file as it was
