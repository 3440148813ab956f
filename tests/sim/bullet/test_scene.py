"""The pybullet appliance scene: state round trips through joints, masks, boxes and occlusion."""

from __future__ import annotations

import random

import numpy as np
import pybullet as p
import pytest

from mage_cli.hag.io import load_hag_dict
from mage_cli.library.registry import ALL_CATEGORIES
from mage_cli.library.variants import build_instance
from mage_cli.sim.bullet.render import VIEWS, decode_seg, part_boxes, part_mask, render, save_png
from mage_cli.sim.bullet.scene import ApplianceScene
from mage_cli.sim.symbolic.engine import Simulator


def make(category: str, index: int = 0) -> tuple[ApplianceScene, Simulator]:
    hag = load_hag_dict(build_instance(category, index))
    return ApplianceScene(hag), Simulator(hag)


@pytest.fixture
def scene_of():
    made: list[ApplianceScene] = []

    def _make(category: str, index: int = 0) -> tuple[ApplianceScene, Simulator]:
        scene, sim = make(category, index)
        made.append(scene)
        return scene, sim

    yield _make
    for scene in made:
        scene.close()


def physical(scene: ApplianceScene, state: dict) -> dict:
    """The part and object entries of a symbolic state that the scene represents."""
    keys = {pid for pid, part in scene.parts.items() if part.stateful} | set(scene.object_body)
    return {k: v for k, v in state.items() if k in keys}


@pytest.mark.parametrize("category", ALL_CATEGORIES)
def test_random_states_round_trip_through_joints(scene_of, category):
    scene, sim = scene_of(category)
    assert set(scene.link_of) == {part.id for part in scene.hag.parts}
    rng = random.Random(7)
    for steps in (0, 3, 8, 15):
        state = sim.to_dict(sim.random_walk(rng, steps))
        scene.set_state(state)
        read = scene.read_state()
        assert read == physical(scene, state)
        assert set(read) == set(physical(scene, sim.to_dict(sim.initial_state())))


@pytest.mark.parametrize("category", ["microwave", "washing_machine", "oven", "refrigerator"])
def test_other_instances_round_trip(scene_of, category):
    scene, sim = scene_of(category, 3)
    rng = random.Random(1)
    for steps in (2, 6, 12):
        state = sim.to_dict(sim.random_walk(rng, steps))
        scene.set_state(state)
        assert scene.read_state() == physical(scene, state)


def test_every_node_of_every_part_round_trips(scene_of):
    for category in ("microwave", "dishwasher", "induction_cooktop", "waffle_maker", "mixer"):
        scene, _ = scene_of(category)
        for pid, part in scene.parts.items():
            for node in part.nodes if part.stateful else ():
                scene.set_state({pid: node.id})
                assert scene.read_state()[pid] == node.id


def test_every_object_value_round_trips(scene_of):
    for category in ("oven", "refrigerator", "induction_cooktop", "mixer", "waffle_maker"):
        scene, _ = scene_of(category)
        for obj in scene.hag.objects:
            for value in [v for loc in obj.locations for v in (loc, f"held:{loc}")]:
                scene.set_state({obj.id: value})
                assert scene.read_state()[obj.id] == value


def test_unknown_node_is_refused(scene_of):
    scene, _ = scene_of("microwave")
    with pytest.raises(KeyError):
        scene.set_state({"door": "ajar"})


def test_joint_targets_follow_hag(scene_of):
    scene, _ = scene_of("microwave")
    door = scene.hag.part("door")
    scene.set_state({"door": "open"})
    assert scene.joint_position("door") == pytest.approx(np.pi / 2)
    scene.set_state({"door": "closed"})
    assert scene.joint_position("door") == pytest.approx(0.0)
    assert door.kind == "door"
    knob = next(part for part in scene.hag.parts if part.kind in ("knob", "dial"))
    node = knob.nodes[-1]
    scene.set_state({knob.id: node.id})
    assert scene.joint_position(knob.id) == pytest.approx(np.radians(node.angle))


def test_scenes_coexist_with_own_clients(scene_of):
    a, _ = scene_of("microwave")
    b, _ = scene_of("oven")
    assert a.client != b.client
    a.set_state({"door": "open"})
    assert b.read_state()["door"] == "closed"
    assert a.read_state()["door"] == "open"


def test_instances_differ_in_size_and_colour(scene_of):
    a, _ = scene_of("microwave", 0)
    b, _ = scene_of("microwave", 3)
    assert a.dims != b.dims
    assert a.color != b.color


@pytest.mark.parametrize("category", ALL_CATEGORIES)
def test_boxes_cover_part_masks(scene_of, category):
    scene, sim = scene_of(category)
    scene.set_state(sim.to_dict(sim.random_walk(random.Random(3), 6)))
    visible = 0
    for view in ("front", "oblique"):
        obs = render(scene, view, size=128)
        assert obs.rgb.shape == (128, 128, 3) and obs.rgb.dtype == np.uint8
        assert obs.depth.dtype == np.float32 and obs.seg.dtype == np.int32
        boxes = part_boxes(scene, obs)
        assert set(boxes) == set(scene.link_of)
        for pid, entry in boxes.items():
            mask = part_mask(scene, obs, pid)
            if "hidden" in entry:
                assert not mask.any()
                continue
            visible += 1
            x1, y1, x2, y2 = entry["box"]
            ys, xs = np.nonzero(mask)
            assert (xs.min(), ys.min(), xs.max() + 1, ys.max() + 1) == (x1, y1, x2, y2)  # tight
            inside = np.zeros_like(mask)
            inside[y1:y2, x1:x2] = True
            assert not (mask & ~inside).any()
    assert visible > 0


def test_all_views_render(scene_of, tmp_path):
    scene, _ = scene_of("washing_machine")
    body, _ = decode_seg(render(scene, "front", 64).seg)
    assert (body == scene.body).any()
    for view in VIEWS:
        obs = render(scene, view, size=96)
        assert (decode_seg(obs.seg)[0] == scene.body).mean() > 0.05
        assert np.isfinite(obs.depth).all() and obs.depth.min() > 0
    save_png(obs, tmp_path / "top.png")
    assert (tmp_path / "top.png").stat().st_size > 100
    with pytest.raises(ValueError):
        render(scene, "bottom")


@pytest.mark.parametrize("category,door,inner", [
    ("dishwasher", "door", "lower_basket"),
    ("clothes_dryer", "door", "lint_filter"),
    ("refrigerator", "fridge_door", "crisper"),
])
def test_part_behind_door_hidden_until_open(scene_of, category, door, inner):
    scene, _ = scene_of(category)
    assert scene.hag.part(inner).layout["behind"] == door
    scene.set_state({door: "closed"})
    assert part_boxes(scene, render(scene, "front"))[inner] == {"hidden": True}
    scene.set_state({door: "open"})
    assert "box" in part_boxes(scene, render(scene, "front"))[inner]


def test_object_inside_hidden_until_door_opens(scene_of):
    scene, _ = scene_of("microwave")
    obj = scene.hag.objects[0]
    inside = next(loc for loc in obj.locations if scene.hag.location(loc).inside)

    def seen() -> bool:
        body, _ = decode_seg(render(scene, "oblique").seg)
        return bool((body == scene.object_body[obj.id]).any())

    scene.set_state({"door": "closed", obj.id: inside})
    assert not seen()
    scene.set_state({"door": "open", obj.id: inside})
    assert seen()


def test_image_changes_when_door_opens_and_knob_turns(scene_of):
    scene, _ = scene_of("microwave")
    knob = next(part for part in scene.hag.parts if part.kind in ("knob", "dial"))
    base = render(scene, "front").rgb
    scene.set_state({"door": "open"})
    opened = render(scene, "front").rgb
    assert (np.abs(opened.astype(int) - base).sum(axis=2) > 30).mean() > 0.05
    scene.set_state({knob.id: knob.nodes[-1].id})
    turned = render(scene, "front").rgb
    changed = np.abs(turned.astype(int) - opened).sum(axis=2) > 30
    assert changed.any()
    box = part_boxes(scene, render(scene, "front"))[knob.id]["box"]
    inside = np.zeros_like(changed)
    inside[box[1]:box[3], box[0]:box[2]] = True
    assert changed[~inside].sum() == 0  # only the knob changed


def test_close_disconnects():
    scene, _ = make("kettle")
    client = scene.client
    scene.close()
    assert not p.isConnected(client)
    scene.close()  # idempotent
