"""A render cache: each distinct (appliance, drawn state, view, size) is drawn once, as a PNG.

The key is what the image depends on (`ApplianceScene.drawn_key`): joint positions rather than HAG
nodes (a momentary button looks the same pressed or not), display text rather than the variables
behind it, object poses, and `hidden` for objects in a shut cavity. States that differ only in what
cannot be seen share one image; a test renders such pairs and checks the pixels are equal. Files live
at ``root/<appliance>/<view>-<size>-<sha1 of the canonical key json>.png`` and are written
atomically; the same state always gives a byte-identical PNG.
"""

from __future__ import annotations

import hashlib
import io
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from mage_cli.executor import Executor, LocalExecutor
from mage_cli.fileio import write_bytes_atomic
from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.model import Hag
from mage_cli.sim.bullet.render import render
from mage_cli.sim.bullet.scene import ApplianceScene


def canonical_json(state: Mapping[str, Any]) -> str:
    """Sorted, compact, ASCII JSON of a state."""
    return json.dumps(dict(state), sort_keys=True, separators=(",", ":"), ensure_ascii=True, default=str)


def state_key(state: Mapping[str, Any]) -> str:
    """sha1 hex digest of the canonical JSON of a state."""
    return hashlib.sha1(canonical_json(state).encode("ascii")).hexdigest()


def png_bytes(rgb: Any) -> bytes:
    """Deterministic PNG encoding of an HxWx3 uint8 array (no metadata, fixed compression)."""
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(rgb).save(buf, format="PNG", compress_level=6)
    return buf.getvalue()


def _as_hag(hag: Hag | Mapping[str, Any]) -> Hag:
    return hag if isinstance(hag, Hag) else load_hag_dict(dict(hag), str(hag.get("id", "<memory>")))


class RenderCache:
    """PNG renders under `root`, one ApplianceScene per appliance for the life of the cache."""

    def __init__(self, root: Path | str) -> None:
        self.root = Path(root)
        self.renders = 0  # images actually drawn by this cache (not found on disk)
        self.hits = 0
        self._scenes: dict[str, ApplianceScene] = {}

    def scene(self, hag: Hag) -> ApplianceScene:
        """The scene of an appliance, built once."""
        scene = self._scenes.get(hag.id)
        if scene is None:
            scene = self._scenes[hag.id] = ApplianceScene(hag)
        return scene

    def physical_state(self, hag: Hag, state: Mapping[str, Any]) -> dict[str, Any]:
        """The full physical state drawn for `state` (initial values fill the gaps)."""
        scene = self.scene(hag)
        full = scene.initial_state()
        full.update({k: v for k, v in state.items() if k in full})
        return full

    def path(self, hag: Hag | Mapping[str, Any], state: Mapping[str, Any], view: str = "front",
             size: int = 224) -> Path:
        """Where the image of `state` lives (whether drawn yet or not)."""
        hag = _as_hag(hag)
        key = state_key(self.scene(hag).drawn_key(state))
        return self.root / hag.id / f"{view}-{int(size)}-{key}.png"

    def image(self, hag: Hag | Mapping[str, Any], state: Mapping[str, Any], view: str = "front",
              size: int = 224) -> Path:
        """The PNG of `state` seen from `view`, drawn only if not cached yet."""
        hag = _as_hag(hag)
        full = self.physical_state(hag, state)
        out = self.path(hag, full, view, size)
        if out.exists():
            self.hits += 1
            return out
        scene = self.scene(hag)
        scene.set_state(full)
        write_bytes_atomic(out, png_bytes(render(scene, view, int(size)).rgb))
        self.renders += 1
        return out

    def close(self) -> None:
        """Close every scene."""
        for scene in self._scenes.values():
            scene.close()
        self._scenes.clear()

    def __enter__(self) -> RenderCache:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@dataclass(frozen=True)
class _RenderJob:
    """One appliance's states to render, as a (spawned, so pickled) worker receives them."""

    raw: dict[str, Any]            # the HAG as a plain dict
    states: list[dict[str, Any]]
    root: str                      # the cache folder
    view: str
    size: int


def _render_group(job: _RenderJob) -> tuple[list[str], int]:
    """Worker: render the states of one appliance; returns paths and how many were drawn."""
    with RenderCache(Path(job.root)) as cache:
        hag = _as_hag(job.raw)
        paths = [str(cache.image(hag, state, job.view, job.size)) for state in job.states]
        return paths, cache.renders


@dataclass(frozen=True)
class RenderBatch:
    """The PNGs of a `render_many` call (in input order) and how many of them had to be drawn."""

    paths: list[Path]
    drawn: int


def render_many(items: Sequence[tuple[Mapping[str, Any], Mapping[str, Any]]], root: Path | str,
                view: str = "front", size: int = 224, jobs: int = 1, executor: Executor | None = None) -> RenderBatch:
    """Cached PNGs of many (raw HAG dict, state) pairs, one work item per appliance, on `executor`
    (default: a local pool of `jobs` processes). The images are the same bytes whoever draws them."""
    groups: dict[str, tuple[dict[str, Any], list[int]]] = {}
    for i, (raw, _) in enumerate(items):
        ident = str(raw.get("id"))
        groups.setdefault(ident, (dict(raw), []))[1].append(i)
    folder = str(Path(root).resolve())  # absolute, for workers with another working folder
    work = [_RenderJob(raw, [dict(items[i][1]) for i in idx], folder, view, int(size)) for raw, idx in groups.values()]
    runner = executor if executor is not None else LocalExecutor(jobs)
    results = list(runner.map(_render_group, work))
    out: list[Path | None] = [None] * len(items)
    for (_, idx), (paths, _) in zip(groups.values(), results):
        for i, path in zip(idx, paths):
            out[i] = Path(root) / Path(path).relative_to(folder)  # under `root` as the caller named it
    return RenderBatch(out, sum(drawn for _, drawn in results))  # type: ignore[arg-type]
