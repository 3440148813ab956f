"""Key frames of the simulated Panda at work, for docs/robot/: pressing a key, turning a knob, opening a
door, pulling a drawer, lifting a lid, picking an object (the episode camera, mid-action).

    python scripts/make_robot_frames.py            # writes docs/robot/*.png and docs/robot/sheet.png
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from PIL import Image

from mage_cli.hag.io import load_hag_dict
from mage_cli.library.variants import build_instance
from mage_cli.robot.backend import PandaBackend
from mage_cli.robot.episode import contact_sheet

OUT = Path(__file__).resolve().parents[1] / "docs" / "robot"
# (file name, category, actions before the one shown, the action shown, where in it: share of its frames)
SHOTS = [
    ("press-key", "kettle", [], "press(temperature - button, 1)", 0.55),
    ("turn-knob", "microwave", [], "rotate(power knob, 100%, clockwise 120°)", 0.55),
    ("open-door", "microwave", [], "open(microwave door)", 0.6),
    ("pull-drawer", "air_fryer", [], "pull(pan drawer)", 0.6),
    ("lift-lid", "ice_maker", [], "open(viewing lid)", 0.6),
    ("pick-object", "toaster", [], "pick(english muffin)", 0.7),
]


def shot(category: str, before: list[str], action: str, share: float, size: int = 320) -> tuple[np.ndarray, str]:
    """The episode-camera frame `share` of the way through `action`, and whether it succeeded."""
    from mage_cli.plan.text import parse_action

    backend = PandaBackend(load_hag_dict(build_instance(category, 0), category), frame_every=12, frame_size=size,
                           observe=False)
    try:
        backend.reset(backend.sim.to_dict(backend.sim.initial_state()))
        for text in before:
            backend.execute(parse_action(text))
        frames = backend.world.recorder.frames
        start = len(frames)
        result = backend.execute(parse_action(action))
        part = frames[start:]
        return part[min(len(part) - 1, int(share * len(part)))], f"{action} -> {'ok' if result.ok else result.failure}"
    finally:
        backend.close()


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    images, captions = [], []
    for name, category, before, action, share in SHOTS:
        image, caption = shot(category, before, action, share)
        Image.fromarray(image).save(OUT / f"{name}.png")
        images.append(image)
        captions.append(caption)
        print(f"{name}: {caption}", file=sys.stderr)
    contact_sheet(images, captions, columns=3, tile=320).save(OUT / "sheet.png")


if __name__ == "__main__":
    main()
