"""Spatial augmentation of rendered views that moves part boxes with the pixels.

One random similarity transform per call: a random crop (up to `crop` of the side) zoomed back to
the full size, a random scale about the centre, a random shift, and (only with `flip=True`, since
it swaps the meaning of left and right) a horizontal mirror. Pixels are sampled nearest-neighbour,
so a mask warped with the same transform stays inside the warped boxes.

Boxes are `{"box": [x1, y1, x2, y2]}` in pixels (inclusive-exclusive) or `{"hidden": True}`; warped
boxes are clipped to the image and a part whose box leaves the image becomes hidden.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np


@dataclass(frozen=True)
class Similarity:
    """x' = sx * x + tx, y' = a * y + ty in continuous pixel coordinates (sx = -a when flipped)."""

    a: float
    tx: float
    ty: float
    flip: bool
    width: int
    height: int

    @property
    def sx(self) -> float:
        return -self.a if self.flip else self.a

    def point(self, x: float, y: float) -> tuple[float, float]:
        return self.sx * x + self.tx, self.a * y + self.ty


def sample_transform(rng: random.Random, height: int, width: int, *, crop: float = 0.15,
                     scale: tuple[float, float] = (0.8, 1.2), shift: float = 0.1, flip: bool = False) -> Similarity:
    """Draw one transform; the same rng state gives the same transform."""
    c = rng.uniform(0.0, crop)
    ox, oy = rng.uniform(0.0, c * width), rng.uniform(0.0, c * height)
    s = rng.uniform(*scale)
    dx, dy = rng.uniform(-shift, shift) * width, rng.uniform(-shift, shift) * height
    mirrored = flip and rng.random() < 0.5
    zoom = 1.0 / (1.0 - c)
    a = zoom * s
    # x -> ((x - ox) * zoom - W/2) * s + W/2 + dx
    tx = -ox * zoom * s - width / 2 * s + width / 2 + dx
    ty = -oy * zoom * s - height / 2 * s + height / 2 + dy
    if mirrored:
        tx = width - tx  # x' = W - (a x + tx)
    return Similarity(a, tx, ty, mirrored, width, height)


def warp(array: np.ndarray, t: Similarity, fill: Any = 0) -> np.ndarray:
    """Apply `t` to an HxW or HxWxC array (nearest neighbour; uncovered pixels get `fill`)."""
    h, w = array.shape[:2]
    xs = (np.arange(w) + 0.5 - t.tx) / t.sx
    ys = (np.arange(h) + 0.5 - t.ty) / t.a
    xi, yi = np.floor(xs).astype(int), np.floor(ys).astype(int)
    okx, oky = (xi >= 0) & (xi < w), (yi >= 0) & (yi < h)
    out = np.full_like(array, fill)
    src = array[np.clip(yi, 0, h - 1)][:, np.clip(xi, 0, w - 1)]
    keep = oky[:, None] & okx[None, :]
    out[keep] = src[keep]
    return out


def warp_box(box: list[float], t: Similarity) -> list[int] | None:
    """The warped, clipped integer box covering every warped pixel of `box`; None if none is left."""
    x1, y1 = t.point(box[0], box[1])
    x2, y2 = t.point(box[2], box[3])
    lx, hx = sorted((x1, x2))
    ly, hy = sorted((y1, y2))
    out = [max(0, math.floor(lx)), max(0, math.floor(ly)), min(t.width, math.ceil(hx)), min(t.height, math.ceil(hy))]
    if out[2] <= out[0] or out[3] <= out[1]:
        return None
    return out


def warp_boxes(boxes: Mapping[str, Mapping[str, Any]], t: Similarity) -> dict[str, dict[str, Any]]:
    """Warp every part's box; other keys of an entry are kept, parts that leave the image become hidden."""
    out: dict[str, dict[str, Any]] = {}
    for pid, entry in boxes.items():
        if entry.get("hidden") or "box" not in entry:
            out[pid] = dict(entry)
            continue
        moved = warp_box(entry["box"], t)
        rest = {k: v for k, v in entry.items() if k not in ("box", "hidden")}
        out[pid] = rest | ({"box": moved} if moved is not None else {"hidden": True})
    return out


def augment(image: np.ndarray, boxes: Mapping[str, Mapping[str, Any]], rng: random.Random, *, crop: float = 0.15,
            scale: tuple[float, float] = (0.8, 1.2), shift: float = 0.1,
            flip: bool = False) -> tuple[np.ndarray, dict[str, dict[str, Any]]]:
    """A randomly cropped/scaled/shifted (optionally mirrored) image and its boxes moved to match."""
    if crop < 0 or crop >= 1:
        raise ValueError(f"crop must be in [0, 1), got {crop}")
    t = sample_transform(rng, image.shape[0], image.shape[1], crop=crop, scale=scale, shift=shift, flip=flip)
    return warp(image, t), warp_boxes(boxes, t)
