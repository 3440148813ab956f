"""`mage observe RECORDS.jsonl`: add observation images to task or closed-loop records (a rerun after
synthesis): every intermediate state of a task's plan, the disturbed state of a closed-loop step."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import log
from mage_cli.errors import MageError
from mage_cli.hag.io import load_hag
from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.synth.jsonl import read_record_file, write_records


def _kind(path: str) -> str:
    with (open(path, encoding="utf-8") if path != "-" else open(0, closefd=False)) as handle:
        first = json.loads(next((line for line in handle if line.strip()), "{}"))
    return "closed_loop" if "disturbance" in first else "task"


def observe(
    records: Annotated[str, typer.Argument(help="plans.jsonl or closed_loop.jsonl (with `hag` paths).")],
    images: Annotated[Path, typer.Option(help="Render cache folder; records refer to images by relative path.")] = Path("observations"),
    view: Annotated[str, typer.Option(help="Camera view: front, oblique or top.")] = "front",
    size: Annotated[int, typer.Option(help="Image size in pixels.")] = 224,
    out: Annotated[Optional[Path], typer.Option("--out", "-o", help="Write here (atomically) instead of stdout.")] = None,
) -> None:
    """Render (cached: each distinct state once) and reference the observation image of every state."""
    from mage_cli.sim.bullet.cache import RenderCache

    kind = _kind(records)
    rows = read_record_file(records, kind)
    cache = RenderCache(images)
    hags: dict[str, tuple] = {}
    for row in rows:
        path = row.get("hag")
        if not path or not Path(path).is_file():
            raise MageError(f"record {row['id']} has no readable `hag` path", where=records,
                            fix="run synth-plans/inject on HAG files so records carry their paths")
        if path not in hags:
            hag = load_hag(path)
            hags[path] = (hag, Simulator(hag))
        hag, sim = hags[path]
        if kind == "closed_loop":
            row["image"] = str(cache.image(hag, row["state"], view, size).relative_to(images))
            continue
        state, frames = sim.from_dict(row["initial"]), []
        for action in [None, *row["plan"]]:
            if action is not None:
                state = sim.apply(state, Action.from_json(action)).state
            frames.append(str(cache.image(hag, sim.to_dict(state), view, size).relative_to(images)))
        row["images"] = frames
    write_records(rows, out)
    log(f"{len(rows)} {kind} records: {cache.renders} states drawn, {cache.hits} reused, images in {images}")
    cache.close()


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("observe")(observe)
