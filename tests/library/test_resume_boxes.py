"""Resuming a library build with boxes renders only the appliances that were not finished (issue 11:
the render used to run before the resume check, so every appliance was rendered again)."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("pybullet")

import mage_cli.sim.bullet.annotate as annotate_module  # noqa: E402
from mage_cli.library.build import BuildConfig, finish_build, iter_build  # noqa: E402


class RenderSpy:
    """Wraps the real `annotate_hag` (it still renders) and records which appliances it rendered."""

    def __init__(self) -> None:
        self.real = annotate_module.annotate_hag
        self.rendered: list[str] = []

    def __call__(self, hag_dict: dict, **kwargs: object) -> tuple[dict, list[dict]]:
        self.rendered.append(str(hag_dict["id"]))
        return self.real(hag_dict, **kwargs)


def _build(out: Path) -> list:
    config = BuildConfig(out=out, count=3, categories=("kettle", "toaster"), manuals=False, images=False,
                         boxes=True, jobs=1)
    records = list(iter_build(config))
    finish_build(config, records)
    return records


def _stamps(root: Path) -> dict[str, int]:
    return {str(p.relative_to(root)): p.stat().st_mtime_ns for p in sorted(root.rglob("*")) if p.is_file()}


def test_resumed_box_build_renders_only_unfinished_appliances(tmp_path: Path,
                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    spy = RenderSpy()
    monkeypatch.setattr(annotate_module, "annotate_hag", spy)
    out = tmp_path / "lib"
    first = _build(out)
    assert spy.rendered == ["kettle_00000", "toaster_00000", "kettle_00001"]
    assert all((out / r.id / "views" / r.id / "front.png").is_file() for r in first)
    views = {k: v for k, v in _stamps(out).items() if "/views/" in k or k.endswith("grounding.jsonl")}
    (out / "toaster_00000" / "hag.yaml").unlink()  # as if killed before this instance finished

    spy.rendered.clear()
    second = _build(out)
    assert spy.rendered == ["toaster_00000"]
    assert [r.resumed for r in second] == [True, False, True]
    assert [r.to_json() for r in second] == [r.to_json() for r in first]
    after = _stamps(out)
    unchanged = {k: v for k, v in views.items() if not k.startswith("toaster_00000/")}
    assert unchanged and all(after[k] == v for k, v in unchanged.items()), "finished appliances were rendered again"

    spy.rendered.clear()
    third = _build(out)
    assert spy.rendered == [] and all(r.resumed for r in third)


def test_a_hag_written_without_boxes_is_rendered_on_a_box_build(tmp_path: Path,
                                                                monkeypatch: pytest.MonkeyPatch) -> None:
    """A folder finished without boxes does not pass for a finished box build."""
    out = tmp_path / "lib"
    config = BuildConfig(out=out, count=1, categories=("kettle",), manuals=False, images=False, jobs=1)
    finish_build(config, list(iter_build(config)))
    spy = RenderSpy()
    monkeypatch.setattr(annotate_module, "annotate_hag", spy)
    boxed = BuildConfig(out=out, count=1, categories=("kettle",), manuals=False, images=False, boxes=True, jobs=1)
    records = list(iter_build(boxed, force=True))
    assert spy.rendered == ["kettle_00000"] and not records[0].resumed
    assert "boxes:" in (out / "kettle_00000" / "hag.yaml").read_text(encoding="utf-8")
