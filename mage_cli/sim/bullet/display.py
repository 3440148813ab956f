"""Display textures: the two text lines of a display part drawn as an LCD-like image with PIL.

`display_image` is pure (same lines and size, same pixels); `DisplayTextures` loads each distinct
text into one pybullet client once and hands out texture ids.
"""

from __future__ import annotations

import hashlib
import shutil
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import Any

import pybullet as p

WIDTH = 256  # texture width in pixels; the height follows the display's aspect ratio
MIN_HEIGHT, MAX_HEIGHT = 64, 256
BACKGROUND = (14, 20, 22)
MAIN_COLOR = (120, 235, 255)  # cyan digits, like a backlit LCD
DETAIL_COLOR = (255, 196, 92)  # amber indicators
BEZEL = (60, 64, 68)


def texture_size(width_m: float, height_m: float) -> tuple[int, int]:
    """(width, height) in pixels of the texture of a display `width_m` x `height_m` metres."""
    aspect = height_m / max(width_m, 1e-9)
    return WIDTH, int(min(MAX_HEIGHT, max(MIN_HEIGHT, round(WIDTH * aspect))))


@lru_cache(maxsize=64)
def _font(size: int) -> Any:
    from PIL import ImageFont

    return ImageFont.load_default(size=size)  # Pillow's bundled scalable font: no font files needed


def _fit(draw: Any, text: str, max_w: int, max_h: int) -> Any:
    """The largest bundled font size at which `text` fits in max_w x max_h."""
    size = max(8, int(max_h * 1.5))  # a font's size exceeds the height of most text drawn with it
    while size > 8:
        left, top, right, bottom = draw.textbbox((0, 0), text, font=_font(size))
        if right - left <= max_w and bottom - top <= max_h:
            break
        size -= 2
    return _font(size)


def display_image(main: str, detail: str, size: tuple[int, int]) -> Any:
    """The display's face as an RGB PIL image: `main` large in the upper part, `detail` small below."""
    from PIL import Image, ImageDraw

    w, h = size
    image = Image.new("RGB", (w, h), BEZEL)
    draw = ImageDraw.Draw(image)
    border = max(2, h // 16)
    draw.rectangle([border, border, w - 1 - border, h - 1 - border], fill=BACKGROUND)
    inner_w = w - 4 * border
    split = 0.64 if detail else 1.0
    if main:
        font = _fit(draw, main, inner_w, int((h - 2 * border) * split * 0.78))
        draw.text((w / 2, border + (h - 2 * border) * split / 2), main, fill=MAIN_COLOR, font=font, anchor="mm")
    if detail:
        font = _fit(draw, detail, inner_w, int((h - 2 * border) * (1 - split) * 0.8))
        draw.text((w / 2, border + (h - 2 * border) * (1 + split) / 2), detail, fill=DETAIL_COLOR, font=font,
                  anchor="mm")
    return image


class DisplayTextures:
    """Texture ids of display images in one pybullet client, each distinct (lines, size) loaded once."""

    def __init__(self, client: int) -> None:
        self.client = client
        self.loaded = 0  # textures actually created (the rest were cache hits)
        self._ids: dict[tuple[str, str, tuple[int, int]], int] = {}
        self._folder: Path | None = None

    def texture(self, main: str, detail: str, size: tuple[int, int]) -> int:
        """The texture id showing these lines (pybullet loads textures from files, so each image is
        written once to a private temporary folder)."""
        key = (main, detail, size)
        if key not in self._ids:
            if self._folder is None:
                self._folder = Path(tempfile.mkdtemp(prefix="mage-display-"))
            name = hashlib.sha1(repr(key).encode("utf-8")).hexdigest()
            path = self._folder / f"{name}.png"
            display_image(main, detail, size).save(str(path))
            self._ids[key] = p.loadTexture(str(path), physicsClientId=self.client)
            self.loaded += 1
        return self._ids[key]

    def close(self) -> None:
        """Remove the temporary image files (the textures die with the client)."""
        if self._folder is not None:
            shutil.rmtree(self._folder, ignore_errors=True)
            self._folder = None
        self._ids.clear()
