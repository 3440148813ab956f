"""Canonical camera views of an `ApplianceScene`, TinyRenderer images and per-part boxes from masks."""

from __future__ import annotations

import random
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p

from mage_cli.sim.bullet.scene import ApplianceScene

VIEWS = ("front", "oblique", "top")
FOV = 45.0
MARGIN = 1.35  # how much wider than the body the view is
LIGHT = (0.6, -1.2, 1.6)  # towards the light: front-right, above


@dataclass(frozen=True)
class Camera:
    """A look-at pinhole camera in world coordinates."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float]
    fov: float
    near: float
    far: float


@dataclass
class Observation:
    """One rendered view: rgb uint8 HxWx3, metric depth float32 HxW, segmentation int32 HxW."""

    view: str
    rgb: np.ndarray
    depth: np.ndarray
    seg: np.ndarray
    camera: Camera


def camera(scene: ApplianceScene, view: str) -> Camera:
    """The canonical `front`, `oblique` (front-right, from above) or `top` (oblique top-down) camera."""
    w, d, h = scene.dims
    target = np.array([0.0, 0.0, h / 2])
    reach = 0.5 / np.tan(np.radians(FOV / 2)) * MARGIN
    if view == "front":
        direction, extent = np.array([0.0, -1.0, 0.0]), max(w, h)
    elif view == "oblique":
        direction, extent = np.array([0.55, -0.75, 0.4]), float(np.linalg.norm([w, d, h])) * 0.85
    elif view == "top":
        direction, extent = np.array([0.0, -0.6, 1.0]), max(w, d, 0.5 * h)
        target = np.array([0.0, -d * 0.1, h * 0.75])
    else:
        raise ValueError(f"unknown view {view!r}; use one of {', '.join(VIEWS)}")
    dist = reach * extent + (d / 2 if view == "front" else 0.0)
    eye = target + direction / np.linalg.norm(direction) * dist
    return Camera(tuple(eye), tuple(target), (0.0, 0.0, 1.0), FOV, 0.02, dist * 4 + 2.0)


def random_camera(scene: ApplianceScene, rng: random.Random) -> Camera:
    """A randomised camera in front of the appliance: azimuth within 60° of the front, elevation 0-45°,
    distance and aim jittered, so training images are not all taken from three poses."""
    w, d, h = scene.dims
    azimuth, elevation = np.radians(rng.uniform(-60, 60)), np.radians(rng.uniform(0, 45))
    direction = np.array([np.sin(azimuth) * np.cos(elevation), -np.cos(azimuth) * np.cos(elevation), np.sin(elevation)])
    target = np.array([rng.uniform(-0.1, 0.1) * w, 0.0, h * rng.uniform(0.4, 0.6)])
    reach = 0.5 / np.tan(np.radians(FOV / 2)) * MARGIN
    dist = reach * float(np.linalg.norm([w, d, h])) * 0.85 * rng.uniform(0.9, 1.15) + d / 2
    eye = target + direction * dist
    return Camera(tuple(eye), tuple(target), (0.0, 0.0, 1.0), FOV, 0.02, dist * 4 + 2.0)


def render(scene: ApplianceScene, view: str, size: int = 224, cam: Camera | None = None) -> Observation:
    """Render one canonical view (or the given camera, e.g. `random_camera`) with TinyRenderer:
    rgb, metric depth and object+link segmentation."""
    cam = cam if cam is not None else camera(scene, view)
    view_m = p.computeViewMatrix(cam.eye, cam.target, cam.up, physicsClientId=scene.client)
    proj_m = p.computeProjectionMatrixFOV(cam.fov, 1.0, cam.near, cam.far, physicsClientId=scene.client)
    _, _, rgba, zbuf, seg = p.getCameraImage(
        size, size, view_m, proj_m, renderer=p.ER_TINY_RENDERER,
        flags=p.ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX, lightDirection=LIGHT, lightAmbientCoeff=0.55,
        lightDiffuseCoeff=0.5, lightSpecularCoeff=0.05, shadow=0, physicsClientId=scene.client)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(size, size, 4)[:, :, :3].copy()
    z = np.asarray(zbuf, dtype=np.float32).reshape(size, size)
    depth = (cam.far * cam.near / (cam.far - (cam.far - cam.near) * z)).astype(np.float32)
    return Observation(view, rgb, depth, np.asarray(seg, dtype=np.int32).reshape(size, size), cam)


def decode_seg(seg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(body uid, link index) per pixel; background is (-1, -1), a body's base link is -1."""
    valid = seg >= 0
    body = np.where(valid, seg & ((1 << 24) - 1), -1)
    link = np.where(valid, (seg >> 24) - 1, -1)
    return body, link


def part_mask(scene: ApplianceScene, obs: Observation, part_id: str) -> np.ndarray:
    """Boolean mask of the visible pixels of a part."""
    body, link = decode_seg(obs.seg)
    return (body == scene.body) & (link == scene.link_of[part_id])


def part_boxes(scene: ApplianceScene, obs: Observation) -> dict[str, dict[str, Any]]:
    """Per part: {"box": [x1, y1, x2, y2]} (pixels, inclusive-exclusive) of its visible pixels, or {"hidden": True}."""
    body, link = decode_seg(obs.seg)
    mine = body == scene.body
    out: dict[str, dict[str, Any]] = {}
    for pid, index in scene.link_of.items():
        ys, xs = np.nonzero(mine & (link == index))
        out[pid] = ({"box": [int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1]}
                    if len(xs) else {"hidden": True})
    return out


def save_png(obs: Observation, path: str | Path) -> None:
    """Write the rgb image as PNG."""
    from PIL import Image

    Image.fromarray(obs.rgb).save(str(path))
