"""Display parts in the pybullet scene: a textured panel whose image follows the HAG state."""

from __future__ import annotations

import numpy as np
import pytest

from mage_cli.hag.io import load_hag_dict
from mage_cli.library.variants import build_instance
from mage_cli.sim.bullet.cache import RenderCache
from mage_cli.sim.bullet.display import display_image, texture_size
from mage_cli.sim.bullet.render import part_boxes, part_mask, render
from mage_cli.sim.bullet.scene import ApplianceScene


def _instance(category: str, style: str) -> dict:
    for index in range(40):
        raw = build_instance(category, index)
        if raw["instance"]["style"] == style:
            return raw
    raise AssertionError(f"no {style} {category} in 40 instances")


@pytest.fixture
def keypad():
    hag = load_hag_dict(_instance("microwave", "keypad"))
    with ApplianceScene(hag) as scene:
        yield scene


def test_rendered_image_changes_with_the_display_text_and_only_there(keypad):
    scene = keypad
    before = render(scene, "front", 224)
    box = part_boxes(scene, before)["display"]["box"]
    assert box[2] - box[0] >= 10 and box[3] - box[1] >= 4  # the display is visible from the front
    scene.set_state({"cook_time": "130"})
    assert scene.display_text["display"][0] == "1:30"
    after = render(scene, "front", 224)
    mask = part_mask(scene, before, "display")
    changed = np.any(before.rgb != after.rgb, axis=2)
    assert changed[mask].sum() > 10  # the digits changed on the panel ...
    assert not changed[~mask].any()  # ... and nothing else did
    assert np.array_equal(before.seg, after.seg)
    scene.set_state({"cook_time": 0})  # the empty field of the v2 keypad (0:00)
    assert np.array_equal(render(scene, "front", 224).rgb, before.rgb)  # back to the first text, same pixels


def test_each_distinct_text_is_loaded_once(keypad):
    scene = keypad
    loaded = scene.textures.loaded
    for digits in ("5", "130", "5", "130", 0):  # typed digits, then the empty (v2) field
        scene.set_state({"cook_time": digits})
    assert scene.textures.loaded == loaded + 2  # '0:05' and '1:30'; '0:00' was the initial text
    scene.set_state({"door": "open"})  # not shown: no new texture
    assert scene.textures.loaded == loaded + 2


def test_unlit_display_is_dark_and_lights_with_power():
    hag = load_hag_dict(_instance("air_fryer", "dial_display"))
    with ApplianceScene(hag) as scene:
        assert scene.display_text["display"] == ("", "")
        dark = render(scene, "front", 224)
        scene.set_state({"power": "on"})
        main, detail = scene.display_text["display"]
        assert main.endswith(":00") and "°C" in detail
        lit = render(scene, "front", 224)
        mask = part_mask(scene, dark, "display")
        assert lit.rgb[mask].astype(int).sum() > dark.rgb[mask].astype(int).sum()  # lit text is brighter


def test_shown_variables_are_part_of_the_drawn_state(tmp_path):
    hag = load_hag_dict(_instance("microwave", "keypad"))
    with RenderCache(tmp_path) as cache:
        assert "cook_time" in cache.scene(hag).initial_state()
        idle = cache.image(hag, {"cook_time": 0})
        typed = cache.image(hag, {"cook_time": "130"})
        again = cache.image(hag, {"cook_time": "130", "not_shown": 1})
    assert idle != typed and typed == again and cache.renders == 2
    hidden = load_hag_dict(_instance("microwave", "mechanical"))  # no display: variables are not drawn
    with ApplianceScene(hidden) as scene:
        assert not scene.displays and "status" not in scene.initial_state()


def test_display_image_is_deterministic_and_sized():
    size = texture_size(0.1, 0.04)
    assert size == (256, 102)
    a = display_image("12:00", "100%  RUN", size)
    b = display_image("12:00", "100%  RUN", size)
    assert a.size == size and a.tobytes() == b.tobytes()
    assert a.tobytes() != display_image("12:30", "100%  RUN", size).tobytes()
    assert texture_size(0.1, 0.001)[1] == 64 and texture_size(0.01, 0.1)[1] == 256  # clamped aspect
