"""`mage observe RECORDS.jsonl`: add observation images to task or closed-loop records (a rerun after
synthesis): every intermediate state of a task's plan, the disturbed state of a closed-loop step."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Annotated

import typer

from mage_cli.cli.console import check_output_dir, check_output_file, log, read_text_input
from mage_cli.cli.options import derive
from mage_cli.errors import MageError
from mage_cli.executor.config import ExecutorOptions
from mage_cli.extras import requires_extra


def _read(path: str) -> tuple[str, list[dict]]:
    """(record kind, records) of a task or closed-loop JSONL file or stdin, read once."""
    from mage_cli.synth.jsonl import read_records

    text, _ = read_text_input(None if path == "-" else Path(path), "record JSONL")
    if not text.strip():
        raise MageError("no records in the input", where="<stdin>" if path == "-" else path,
                        fix="pass the JSONL of `mage synth-plans` or `mage inject`")
    first = next((line for line in text.splitlines() if line.strip()), "")
    kind = "closed_loop" if '"disturbance"' in first else "task"
    return kind, list(read_records(io.StringIO(text), "<stdin>" if path == "-" else path, kind))


@derive
def observe(
    records: Annotated[str, typer.Argument(help="plans.jsonl or closed_loop.jsonl (with `hag` paths).")],
    run: ExecutorOptions,
    images: Annotated[Path, typer.Option(help="Render cache folder; records refer to images by relative path.")] = Path("observations"),
    view: Annotated[str, typer.Option(help="Camera view: front, oblique or top.")] = "front",
    size: Annotated[int, typer.Option(min=16, max=4096, help="Image size in pixels.")] = 224,
    jobs: Annotated[int, typer.Option(min=1, help="Worker processes (appliances split between them; same images).")] = 1,
    out: Annotated[Path | None, typer.Option("--out", "-o", help="Write here (atomically) instead of stdout.")] = None,
) -> None:
    """Render (cached: each distinct state once) and reference the observation image of every state."""
    from mage_cli.hag.io import load_hag
    from mage_cli.sim.symbolic.engine import Simulator
    from mage_cli.synth.jsonl import write_records

    with requires_extra("mage observe"):
        from mage_cli.sim.bullet.cache import render_many

    check_output_file(out)
    check_output_dir(images, "--images")
    run.check()
    kind, rows = _read(records)
    hags: dict[str, tuple] = {}
    wanted: list[list[dict]] = []  # the states each row needs an image of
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
            wanted.append([row["state"]])
            continue
        path = sim.trajectory(sim.from_dict(row["initial"]), row["plan"])
        if not path.ok:  # images of states the plan never reaches would teach the wrong thing
            raise MageError(f"record {row['id']}: its plan is refused at {path.refused} ({path.refusal.message})",
                            where=records, fix="pass records written by synth-plans, whose plans are verified")
        wanted.append([sim.to_dict(s) for s in path.states])
    items = [(hags[row["hag"]][0].raw, state) for row, states in zip(rows, wanted) for state in states]
    with run.open(jobs) as executor:
        batch = render_many(items, images, view, size, executor=executor)
    names = iter(str(p.relative_to(images)) for p in batch.paths)
    for row, states in zip(rows, wanted):
        if kind == "closed_loop":
            row["image"] = next(names)
        else:
            row["images"] = [next(names) for _ in states]
    write_records(rows, out)
    log(f"{len(rows)} {kind} records: {batch.drawn} states drawn, {len(items) - batch.drawn} reused, images in {images}")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("observe")(observe)
