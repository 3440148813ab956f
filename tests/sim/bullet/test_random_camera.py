"""Randomised cameras: seeded, varied, and boxes still exactly cover each part's visible pixels."""

from __future__ import annotations

import random

import numpy as np

from mage_cli.hag.io import load_hag_dict
from mage_cli.library.variants import build_instance
from mage_cli.sim.bullet.render import part_boxes, part_mask, random_camera, render
from mage_cli.sim.bullet.scene import ApplianceScene


def test_random_cameras_are_seeded_varied_and_boxed() -> None:
    with ApplianceScene(load_hag_dict(build_instance("microwave", 3))) as scene:
        a = random_camera(scene, random.Random(1))
        assert a == random_camera(scene, random.Random(1))
        assert a != random_camera(scene, random.Random(2))
        front = render(scene, "front", 96)
        rng = random.Random(7)
        for _ in range(4):
            obs = render(scene, "random", 96, cam=random_camera(scene, rng))
            assert not np.array_equal(obs.rgb, front.rgb)
            for part, entry in part_boxes(scene, obs).items():
                mask = part_mask(scene, obs, part)
                if "hidden" in entry:
                    assert not mask.any()
                    continue
                x1, y1, x2, y2 = entry["box"]
                ys, xs = np.nonzero(mask)
                assert xs.min() == x1 and ys.min() == y1 and xs.max() + 1 == x2 and ys.max() + 1 == y2
