"""`annotate_hag` and `mage annotate`: boxes from renders into HAGs, grounding samples out."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from mage_cli.cli.annotate import register
from mage_cli.hag.io import load_hag, save_hag
from mage_cli.hag.validate import check_hag
from mage_cli.library.variants import build_instance
from mage_cli.schemas import validator
from mage_cli.sim.bullet.annotate import annotate_hag

SIZE = 64


@pytest.fixture(scope="module")
def annotated(tmp_path_factory):
    out = tmp_path_factory.mktemp("annotate")
    data = build_instance("microwave", 0)
    new, samples = annotate_hag(data, size=SIZE, out_dir=out)
    return data, new, samples, out


def test_boxes_filled_and_valid(annotated) -> None:
    data, new, samples, out = annotated
    assert check_hag(new) == []
    assert all(not part.get("boxes") for part in data["parts"])  # the input is left alone
    for part in new["parts"]:
        assert set(part["boxes"]) == {"front", "oblique", "top"}
        for view, entry in part["boxes"].items():
            assert entry["provenance"] == {"status": "proposed", "by": "mage-render"}
            assert entry["image"] == f"{new['id']}/{view}.png"
            if not entry.get("hidden"):
                x1, y1, x2, y2 = entry["box"]
                assert 0 <= x1 < x2 <= SIZE and 0 <= y1 < y2 <= SIZE
    assert "box" in next(p for p in new["parts"] if p["id"] == "door")["boxes"]["front"]
    for view in ("front", "oblique", "top"):
        assert (out / new["id"] / f"{view}.png").is_file()


def test_samples_match_visible_parts(annotated) -> None:
    _, new, samples, out = annotated
    check = validator("grounding")
    for sample in samples:
        assert list(check.iter_errors(sample)) == []
        assert (out / sample["image"]).is_file()
    visible = {(v, p["id"]) for p in new["parts"] for v, e in p["boxes"].items() if "box" in e}
    assert {(s["view"], s["part"]) for s in samples} == visible
    hidden = {(v, p["id"]) for p in new["parts"] for v, e in p["boxes"].items() if e.get("hidden")}
    assert not hidden & {(s["view"], s["part"]) for s in samples}
    assert len({s["id"] for s in samples}) == len(samples)
    bad = dict(samples[0], schema_version=2)
    assert list(check.iter_errors(bad))


def test_hidden_part_has_no_sample() -> None:
    data = build_instance("microwave", 0)
    knob = next(p for p in data["parts"] if p["id"] == "power_knob")
    knob["layout"] = {**knob["layout"], "face": "inside", "behind": "door"}  # behind the closed door
    new, samples = annotate_hag(data, views=["front"], size=SIZE, out_dir=None)
    assert check_hag(new) == []
    entry = next(p for p in new["parts"] if p["id"] == "power_knob")["boxes"]["front"]
    assert entry["hidden"] is True and "image" not in entry
    assert "power_knob" not in {s["part"] for s in samples}


def test_cli(tmp_path: Path) -> None:
    app = typer.Typer()
    register(app)

    @app.command("noop")
    def noop() -> None:  # a second command keeps typer from collapsing the app into one command
        pass

    src = tmp_path / "in"
    data = build_instance("microwave", 1)
    save_hag(data, src / f"{data['id']}.yaml")
    out = tmp_path / "out"
    runner = CliRunner()
    result = runner.invoke(app, ["annotate", str(src), "--views", "front,top", "--size", str(SIZE), "--out", str(out)])
    assert result.exit_code == 0, result.output
    annotated = load_hag(out / f"{data['id']}.yaml")
    assert set(annotated.raw["parts"][0]["boxes"]) == {"front", "top"}
    lines = (out / "grounding.jsonl").read_text().splitlines()
    assert lines and all(json.loads(line)["view"] in ("front", "top") for line in lines)
    assert not load_hag(src / f"{data['id']}.yaml").raw["parts"][0].get("boxes")

    result = runner.invoke(app, ["annotate", str(src / f"{data['id']}.yaml"), "--views", "front", "--size",
                                 str(SIZE), "--out", str(out), "--in-place"])
    assert result.exit_code == 0, result.output
    assert set(load_hag(src / f"{data['id']}.yaml").raw["parts"][0]["boxes"]) == {"front"}

    result = runner.invoke(app, ["annotate", str(src), "--views", "side", "--out", str(out)])
    assert result.exit_code != 0


def test_a_hag_with_no_layout_is_one_clear_line_and_writes_nothing(tmp_path: Path, capsys) -> None:
    from mage_cli.cli.app import main

    fixture = Path(__file__).resolve().parents[2] / "fixtures" / "tiny_oven.yaml"  # v1, written by hand, no layout
    out = tmp_path / "out"
    assert main(["annotate", str(fixture), "--views", "front", "--size", str(SIZE), "--out", str(out)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(fixture) in err[0] and "no part has a layout" in err[0] and "layout:" in err[0]
    assert not out.exists()


def test_a_part_without_a_layout_keeps_its_boxes_and_is_named(tmp_path: Path, capsys) -> None:
    from mage_cli.cli.app import main

    data = build_instance("microwave", 1)
    door = next(p for p in data["parts"] if p["id"] == "door")
    del door["layout"]
    photo_box = {"box": [3, 4, 30, 40], "provenance": {"status": "verified", "by": "a person"}}
    door["boxes"] = {"front": photo_box}
    save_hag(data, tmp_path / "in.yaml")
    assert main(["annotate", str(tmp_path / "in.yaml"), "--views", "front", "--size", str(SIZE),
                 "--out", str(tmp_path / "out")]) in (0, None)
    err = capsys.readouterr().err
    assert "1 part(s) without a layout" in err and "door" in err
    new = load_hag(tmp_path / "out" / f"{data['id']}.yaml").raw
    assert next(p for p in new["parts"] if p["id"] == "door")["boxes"] == {"front": photo_box}
    assert all("front" in p["boxes"] for p in new["parts"] if p["id"] != "door")
    samples = [json.loads(line) for line in (tmp_path / "out" / "grounding.jsonl").read_text().splitlines()]
    assert samples and "door" not in {s["part"] for s in samples}


def test_a_v2_hag_written_without_layout_gets_boxes_on_its_plain_panel(tmp_path: Path) -> None:
    hag = load_hag(Path(__file__).resolve().parents[2] / "fixtures" / "tiny_v2.yaml").raw
    assert not any(p.get("layout") for p in hag["parts"])
    new, samples = annotate_hag(dict(hag), views=["front"], size=SIZE, out_dir=None)
    assert check_hag(new) == [] and {s["part"] for s in samples} == {p["id"] for p in hag["parts"]}
