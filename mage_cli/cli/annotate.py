"""`mage annotate HAG...`: fill part boxes from pybullet renders and write grounding samples."""

from __future__ import annotations

from pathlib import Path
from collections import Counter
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import check_output_dir, hag_inputs, log
from mage_cli.errors import HagError
from mage_cli.extras import requires_extra



def _read(path: Path) -> dict:
    from mage_cli.hag.io import load_hag

    if not path.is_file():
        raise HagError("no such file", where=str(path), fix="check the path")
    return dict(load_hag(path).raw)


def _collected_folders(items: list[str] | None) -> tuple[list[Path], list[str]]:
    """(the `mage collect` manual folders among the inputs, the other inputs). A collect output folder
    (with its manifest) stands for each manual folder in it."""
    folders: list[Path] = []
    rest: list[str] = []
    for item in items or []:
        path = Path(item)
        if _is_collected(path):
            folders.append(path)
        elif path.is_dir() and (path / "manifest.jsonl").is_file():
            folders.extend(sorted(p.parent for p in path.glob("*/hag.yaml") if _is_collected(p.parent)))
        else:
            rest.append(item)
    return folders, rest


def _is_collected(folder: Path) -> bool:
    """A manual folder `mage collect` wrote: its hag.yaml is a draft of stage collected (a library
    appliance's folder has a hag.yaml and pages too, but a finished HAG, which is rendered as before)."""
    draft_path = folder / "hag.yaml"
    if not (folder.is_dir() and draft_path.is_file() and (folder / "pages").is_dir()):
        return False
    import yaml

    try:
        data = yaml.safe_load(draft_path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return False
    draft = data.get("draft") if isinstance(data, dict) else None
    return isinstance(draft, dict) and draft.get("stage") == "collected"


def _annotate_manuals(folders: list[Path]) -> None:
    """Propose the part layer of each collected manual: FOLDER/annotated.yaml, beside collect's draft."""
    from mage_cli.annotate.draft import annotate_collected
    from mage_cli.annotate.source import read_collected
    from mage_cli.hag.io import save_hag
    from mage_cli.hag.validate import check_hag

    for folder in folders:
        draft, parts = annotate_collected(read_collected(folder))
        problems = check_hag(draft)
        if problems:
            raise HagError(f"the annotated draft fails validation: {problems[0].message}", where=str(folder),
                           fix="report this as a bug in mage annotate")
        save_hag(draft, folder / "annotated.yaml")
        kinds = ", ".join(f"{k} {n}" for k, n in sorted(Counter(p.kind for p in parts).items(), key=lambda x: (-x[1], x[0])))
        typer.echo(f"annotated {folder}: {len(parts)} part(s) proposed{f' ({kinds})' if kinds else ''} -> "
                   f"{folder / 'annotated.yaml'}")


def annotate(
    hags: Annotated[Optional[list[str]], typer.Argument(help="HAG files, folders or globs, or manual folders `mage collect` wrote; none or '-': read paths from stdin.")] = None,
    views: Annotated[str, typer.Option(help="Comma-separated views to render: front, oblique, top.")] = "front,oblique,top",
    size: Annotated[int, typer.Option(min=16, max=4096, help="Image side in pixels.")] = 224,
    out: Annotated[Path, typer.Option("--out", "-o", help="Folder for images, grounding.jsonl and annotated HAGs.")] = Path("annotated"),
    in_place: Annotated[bool, typer.Option("--in-place", help="Overwrite the input HAGs (atomically) instead of writing DIR/<id>.yaml.")] = False,
) -> None:
    """Render each appliance, write per-view part boxes into its HAG and grounding samples to DIR/grounding.jsonl.

    A manual folder from `mage collect` instead gets its part layer proposed from the manual's legends
    (parts, kinds, the pages naming them, the text each was read from): FOLDER/annotated.yaml."""
    folders, hags = _collected_folders(hags)
    if folders:
        _annotate_manuals(folders)
        if not hags:
            return
    from mage_cli.hag.io import save_hag
    from mage_cli.hag.validate import check_hag
    from mage_cli.synth.jsonl import write_records

    with requires_extra("mage annotate"):
        from mage_cli.sim.bullet.annotate import annotate_hag, laid_out_parts, parse_views

    check_output_dir(out)
    paths = hag_inputs(hags, "mage annotate examples/hag/*.yaml --out out/")
    chosen = parse_views(views)
    samples = []
    for path in paths:
        raw = _read(path)
        drawn = set(laid_out_parts(raw))
        undrawn = [p["id"] for p in raw["parts"] if p["id"] not in drawn]
        try:
            data, found = annotate_hag(raw, views=chosen, size=size, out_dir=out)
        except HagError as err:
            raise HagError(err.message, where=str(path), fix=err.fix) from None
        if undrawn:
            log(f"warning: {path}: {len(undrawn)} part(s) without a layout get no rendered box and keep the boxes "
                f"they have: {', '.join(undrawn[:8])}{' ...' if len(undrawn) > 8 else ''}")
        problems = check_hag(data)
        if problems:
            raise HagError(f"annotated HAG fails validation: {problems[0]}", where=str(path),
                           fix="report this as a bug in mage annotate")
        save_hag(data, path if in_place else out / f"{data['id']}.yaml")
        samples.extend(found)
    count = write_records(samples, out / "grounding.jsonl")
    log(f"{count} grounding samples from {len(paths)} appliance(s) in {len(chosen)} view(s) -> {out}")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("annotate")(annotate)
