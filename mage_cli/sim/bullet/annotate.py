"""Fill a HAG's per-view part boxes from pybullet renders, and emit grounding samples.

`annotate_hag` renders the canonical views of the HAG's `ApplianceScene`, writes each part's box
(pixels of a `size` x `size` image, inclusive-exclusive) or `hidden: true` into `parts[i].boxes`
with provenance `{status: proposed, by: mage-render}`, and returns one grounding sample per visible
part and view (schemas/grounding.schema.json). The HAG schema's box entries allow `box`, `hidden`,
`image` and `provenance` only, so the image size is carried by the samples (and implied by the
`image` the entry names when images are written), not by the HAG.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any, Iterable

from mage_cli.errors import HagError
from mage_cli.hag.io import load_hag_dict
from mage_cli.sim.bullet.autolayout import auto_layout
from mage_cli.sim.bullet.render import VIEWS, part_boxes, render, save_png
from mage_cli.sim.bullet.scene import ApplianceScene

GROUNDING_VERSION = 1
PROVENANCE = {"status": "proposed", "by": "mage-render"}


def parse_views(text: str | Iterable[str]) -> tuple[str, ...]:
    """'front,top' or a list -> validated view names."""
    items = [v.strip() for v in (text.split(",") if isinstance(text, str) else text) if v.strip()]
    unknown = [v for v in items if v not in VIEWS]
    if unknown or not items:
        from mage_cli.errors import MageError

        raise MageError(f"unknown view(s): {', '.join(unknown) or '(none given)'}",
                        fix=f"use a comma-separated subset of {','.join(VIEWS)}")
    return tuple(dict.fromkeys(items))


def image_path(appliance: str, view: str) -> str:
    """Where a view's image lives, relative to the output folder."""
    return f"{appliance}/{view}.png"


def laid_out_parts(hag_dict: dict[str, Any]) -> list[str]:
    """Ids of the parts the scene draws: those with a `layout.face` (a schema_version 2 HAG written with
    no layout at all gets a plain panel, `autolayout`, so every part of it is drawn)."""
    hag = auto_layout(load_hag_dict(hag_dict))
    return [p.id for p in hag.parts if p.layout.get("face")]


def annotate_hag(hag_dict: dict[str, Any], *, views: Iterable[str] = VIEWS, size: int = 224,
                 out_dir: Path | None = None) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """(a copy of the HAG with part boxes filled per view, grounding samples of the visible parts).

    With `out_dir`, each view's rgb image is saved to `out_dir/<appliance>/<view>.png`. A HAG none of
    whose parts the scene draws raises HagError (its views would show no part); a part the scene does
    not draw (no `layout.face`) keeps the boxes it has, e.g. ones drawn on a photo (`laid_out_parts`)."""
    views = parse_views(list(views))
    if size < 16:
        raise ValueError(f"size must be at least 16 pixels, got {size}")
    hag = load_hag_dict(hag_dict)
    drawn = set(laid_out_parts(hag_dict))
    if not drawn:
        raise HagError("no part has a layout, so a render would show none of them and give no box",
                       where=str(hag_dict.get("id", "HAG")),
                       fix="give the parts a `layout: {face: front, x: .., y: .., w: .., h: ..}` (docs/hag-format.md), "
                           "or set schema_version: 2 to get a plain panel laid out for you")
    data = copy.deepcopy(hag_dict)
    appliance = str(data["id"])
    samples: list[dict[str, Any]] = []
    per_view: dict[str, dict[str, dict[str, Any]]] = {}
    with ApplianceScene(hag) as scene:
        for view in views:
            obs = render(scene, view, size)
            if out_dir is not None:
                target = Path(out_dir) / image_path(appliance, view)
                target.parent.mkdir(parents=True, exist_ok=True)
                save_png(obs, target)
            per_view[view] = part_boxes(scene, obs)
    for part in data["parts"]:
        if part["id"] not in drawn:
            continue  # not in the scene: its boxes (if any) came from elsewhere and stay as they are
        boxes = dict(part.get("boxes") or {})
        for view in views:
            found = per_view[view].get(part["id"], {"hidden": True})
            entry: dict[str, Any] = {"box": found["box"]} if "box" in found else {"hidden": True}
            if out_dir is not None:
                entry["image"] = image_path(appliance, view)
            entry["provenance"] = dict(PROVENANCE)
            boxes[view] = entry
            if "box" in entry:
                samples.append({
                    "schema_version": GROUNDING_VERSION,
                    "id": f"{appliance}:{view}:{part['id']}",
                    "appliance": appliance,
                    "category": data.get("category", hag.category),
                    "split": data.get("split", hag.split),
                    "view": view,
                    "image": image_path(appliance, view),
                    "size": [size, size],
                    "part": part["id"],
                    "name": part["name"],
                    "box": list(entry["box"]),
                })
        part["boxes"] = boxes
    return data, samples
