"""Spatial augmentation: boxes follow the pixels, parts pushed out become hidden, seeded rngs repeat."""

from __future__ import annotations

import random

import numpy as np
import pytest

from mage_cli.hag.io import load_hag_dict
from mage_cli.library.variants import build_instance
from mage_cli.sim.bullet.augment import Similarity, augment, sample_transform, warp, warp_boxes
from mage_cli.sim.bullet.render import decode_seg, part_boxes, render
from mage_cli.sim.bullet.scene import ApplianceScene

SIZE = 96


@pytest.fixture(scope="module")
def rendered():
    scene = ApplianceScene(load_hag_dict(build_instance("microwave", 0)))
    try:
        obs = render(scene, "front", SIZE)
        yield scene, obs, part_boxes(scene, obs)
    finally:
        scene.close()


def part_masks(scene, seg: np.ndarray) -> dict[str, np.ndarray]:
    body, link = decode_seg(seg)
    return {pid: (body == scene.body) & (link == index) for pid, index in scene.link_of.items()}


def check_consistent(scene, seg: np.ndarray, boxes: dict) -> None:
    for pid, mask in part_masks(scene, seg).items():
        ys, xs = np.nonzero(mask)
        if boxes[pid].get("hidden"):
            assert len(xs) == 0, pid
            continue
        x1, y1, x2, y2 = boxes[pid]["box"]
        assert 0 <= x1 < x2 <= SIZE and 0 <= y1 < y2 <= SIZE
        if len(xs):
            assert xs.min() >= x1 and xs.max() < x2 and ys.min() >= y1 and ys.max() < y2, pid


@pytest.mark.parametrize("flip", [False, True])
def test_boxes_follow_the_transform(rendered, flip: bool) -> None:
    scene, obs, boxes = rendered
    assert not boxes["door"].get("hidden")
    for seed in range(8):
        image, moved = augment(obs.rgb, boxes, random.Random(seed), flip=flip)
        assert image.shape == obs.rgb.shape and image.dtype == obs.rgb.dtype
        t = sample_transform(random.Random(seed), SIZE, SIZE, flip=flip)
        seg = warp(obs.seg, t, fill=-1)
        check_consistent(scene, seg, moved)
        # the box is tight up to a pixel of rounding
        ys, xs = np.nonzero(part_masks(scene, seg)["door"])
        x1, y1, x2, y2 = moved["door"]["box"]
        assert xs.min() - x1 <= 1 and x2 - xs.max() - 1 <= 1


def test_flip_only_when_asked(rendered) -> None:
    _, obs, boxes = rendered
    flips = {sample_transform(random.Random(s), SIZE, SIZE).flip for s in range(20)}
    assert flips == {False}
    assert {sample_transform(random.Random(s), SIZE, SIZE, flip=True).flip for s in range(20)} == {False, True}
    mirror = Similarity(1.0, SIZE, 0.0, True, SIZE, SIZE)
    x1, y1, x2, y2 = boxes["door"]["box"]
    assert warp_boxes(boxes, mirror)["door"]["box"] == [SIZE - x2, y1, SIZE - x1, y2]
    assert np.array_equal(warp(obs.rgb, mirror), obs.rgb[:, ::-1])


def test_parts_pushed_out_become_hidden(rendered) -> None:
    scene, obs, boxes = rendered
    away = Similarity(1.0, SIZE * 2.0, 0.0, False, SIZE, SIZE)
    moved = warp_boxes(boxes | {"extra": {"box": [1, 1, 5, 5], "provenance": {"status": "proposed"}}}, away)
    assert all(entry.get("hidden") for entry in moved.values())
    assert moved["extra"] == {"hidden": True, "provenance": {"status": "proposed"}}
    hidden_some = False
    for seed in range(40):
        image, moved = augment(obs.rgb, boxes, random.Random(seed), shift=0.7, scale=(1.0, 1.6))
        seg = warp(obs.seg, sample_transform(random.Random(seed), SIZE, SIZE, shift=0.7, scale=(1.0, 1.6)), fill=-1)
        check_consistent(scene, seg, moved)
        hidden_some |= any(e.get("hidden") for e in moved.values())
    assert hidden_some


def test_deterministic(rendered) -> None:
    _, obs, boxes = rendered
    a = augment(obs.rgb, boxes, random.Random(3))
    b = augment(obs.rgb, boxes, random.Random(3))
    c = augment(obs.rgb, boxes, random.Random(4))
    assert np.array_equal(a[0], b[0]) and a[1] == b[1]
    assert a[1] != c[1]
    with pytest.raises(ValueError):
        augment(obs.rgb, boxes, random.Random(0), crop=1.0)
