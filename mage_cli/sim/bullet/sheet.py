"""A contact sheet of an appliance: each canonical view, with each visible part's box and name."""

from __future__ import annotations

import colorsys
import zlib
from pathlib import Path
from typing import Any, Mapping, Sequence

from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.model import Hag
from mage_cli.sim.bullet.render import VIEWS, part_boxes, render
from mage_cli.sim.bullet.scene import ApplianceScene


def box_color(part_id: str) -> tuple[int, int, int]:
    """A stable, bright outline colour per part."""
    hue = (zlib.crc32(part_id.encode()) % 360) / 360
    return tuple(int(c * 255) for c in colorsys.hsv_to_rgb(hue, 0.9, 1.0))  # type: ignore[return-value]


def contact_sheet(hag: Hag | Mapping[str, Any], out_png: Path | str, views: Sequence[str] = VIEWS,
                  size: int = 224, state: Mapping[str, Any] | None = None) -> Path:
    """Render `views` of `hag` (in `state`, default initial) side by side, each visible part boxed and
    named; the sheet is (size * len(views)) x size pixels. Returns the PNG path."""
    from PIL import Image, ImageDraw, ImageFont

    if not isinstance(hag, Hag):
        hag = load_hag_dict(dict(hag), str(hag.get("id", "<memory>")))
    out_png = Path(out_png)
    sheet = Image.new("RGB", (size * len(views), size), (255, 255, 255))
    font = ImageFont.load_default()
    with ApplianceScene(hag) as scene:
        full = scene.initial_state()
        full.update({k: v for k, v in (state or {}).items() if k in full})
        scene.set_state(full)
        for col, view in enumerate(views):
            obs = render(scene, view, size)
            tile = Image.fromarray(obs.rgb)
            draw = ImageDraw.Draw(tile)
            for pid, entry in part_boxes(scene, obs).items():
                if "box" not in entry:
                    continue
                x1, y1, x2, y2 = entry["box"]
                color = box_color(pid)
                draw.rectangle([x1, y1, max(x1, x2 - 1), max(y1, y2 - 1)], outline=color, width=1)
                name = scene.parts[pid].name or pid
                tx, ty = x1 + 1, max(0, y1 - 11)
                left, top, right, bottom = draw.textbbox((tx, ty), name, font=font)
                draw.rectangle([left - 1, top - 1, right + 1, bottom + 1], fill=(0, 0, 0))
                draw.text((tx, ty), name, fill=color, font=font)
            draw.text((3, size - 13), view, fill=(0, 0, 0), font=font)
            sheet.paste(tile, (col * size, 0))
    out_png.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(str(out_png))
    return out_png
