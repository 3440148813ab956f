"""Building a library on disk: one folder per instance (HAG + manual), a manifest, resumable.

Layout of a library folder::

    library.json            # manifest: schema_version, config, counts (written first, then last)
    index.jsonl             # one record per instance, in plan order
    <instance id>/hag.yaml  # written last, so its presence marks a finished instance
    <instance id>/manual.pdf, pages/page-NN.png, pages/page-NN.txt
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import yaml

from mage_cli import __version__
from mage_cli.errors import MageError
from mage_cli.executor import Executor
from mage_cli.fileio import dump_yaml, sha256_hex, write_json, write_jsonl
from mage_cli.hag.io import save_hag
from mage_cli.hag.validate import check_hag
from mage_cli.library.config import BuildConfig
from mage_cli.library.registry import ALL_CATEGORIES
from mage_cli.library.variants import SPLITS, build_instance, instance_id, library_plan

MANIFEST = "library.json"
INDEX = "index.jsonl"
MANIFEST_VERSION = 1


class LibraryError(MageError):
    """A library folder cannot be built or resumed."""


@dataclass(frozen=True)
class InstanceRecord:
    """One built instance, as listed in index.jsonl."""

    id: str
    category: str
    index: int
    split: str
    style: str
    pages: int
    parts: int
    hag: str
    sha256: str
    bytes: int
    resumed: bool = field(default=False, compare=False)

    def to_json(self) -> dict[str, Any]:
        """The index.jsonl record (without run-dependent fields)."""
        out = asdict(self)
        out.pop("resumed")
        return out


def _folder_bytes(folder: Path) -> int:
    return sum(p.stat().st_size for p in folder.rglob("*") if p.is_file() and not p.name.endswith(".tmp"))


def _record(folder: Path, hag: dict[str, Any], text: str, resumed: bool) -> InstanceRecord:
    return InstanceRecord(id=hag["id"], category=hag["category"], index=hag["instance"]["index"], split=hag["split"],
                          style=hag["instance"]["style"], pages=len(hag["pages"]), parts=len(hag["parts"]),
                          hag=f"{hag['id']}/hag.yaml", sha256=sha256_hex(text),
                          bytes=_folder_bytes(folder), resumed=resumed)


def _unrendered(data: Any, hag: dict[str, Any]) -> Any:
    """The HAG document `data` with each part's rendered boxes put back as they are in the un-rendered `hag`."""
    if not isinstance(data, dict) or not isinstance(data.get("parts"), list) or \
            len(data["parts"]) != len(hag.get("parts", [])):
        return None
    parts = []
    for part, plain in zip(data["parts"], hag["parts"]):
        if not isinstance(part, dict):
            return None
        part = dict(part)
        if "boxes" in plain:
            part["boxes"] = plain["boxes"]  # keeps the key where it was (annotation fills it in place)
        else:
            part.pop("boxes", None)
        parts.append(part)
    return {**data, "parts": parts}


def finished_text(folder: Path, hag: dict[str, Any], boxes: bool) -> str | None:
    """The hag.yaml text of `folder` when it holds this instance, finished with these settings; else None.

    hag.yaml is written last, so its presence marks a finished instance. With boxes its parts carry
    the rendered boxes, which the un-rendered `hag` lacks: the file matches when it equals `hag`
    once its boxes are put back as `hag` has them, so a resumed build need not render the views again
    to find out.
    """
    target = folder / "hag.yaml"
    if not target.is_file():
        return None
    try:
        text = target.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None  # unreadable: built again
    expected = dump_yaml(hag)
    if not boxes:
        return text if text == expected else None
    if not (folder / "grounding.jsonl").is_file():
        return None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError:
        return None
    if not isinstance(data, dict) or not all(isinstance(p, dict) and p.get("boxes") for p in data.get("parts") or []):
        return None  # written without boxes: render them now
    plain = _unrendered(data, hag)
    return text if plain is not None and dump_yaml(plain) == expected else None


def build_one(task: tuple[str, int, int, str, bool, bool, bool]) -> InstanceRecord:
    """Build (or, when its hag.yaml exists, resume) one instance folder."""
    category, index, seed, out, manuals, images, boxes = task
    folder = Path(out) / instance_id(category, index)
    hag = build_instance(category, index, seed)
    # Checked before anything is rendered: resuming a box build must not render every appliance again.
    done = finished_text(folder, hag, boxes)
    if done is not None:
        return _record(folder, hag, done, resumed=True)
    if boxes:
        from mage_cli.sim.bullet.annotate import annotate_hag

        hag, samples = annotate_hag(hag, out_dir=folder / "views")
        write_jsonl(folder / "grounding.jsonl", samples)
    text = dump_yaml(hag)
    target = folder / "hag.yaml"
    problems = check_hag(hag)
    if problems:
        raise LibraryError(f"generated instance is invalid: {problems[0].message}",
                           where=f"{hag['id']}:{'.'.join(map(str, problems[0].path))}",
                           fix=f"this is a bug in mage_cli/library/categories/{category}.py; please report it")
    if manuals:
        from mage_cli.library.manual import render_manual

        render_manual(hag, folder, images=images)
    save_hag(hag, target)
    return _record(folder, hag, text, resumed=False)


def _check_resume(config: BuildConfig) -> None:
    path = config.out / MANIFEST
    if not path.exists():
        return
    try:
        previous = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError:
        return  # a manifest cut off mid-write; it is rewritten below
    if previous.get("schema_version") != MANIFEST_VERSION:
        raise LibraryError(f"library manifest schema_version {previous.get('schema_version')!r} is not supported",
                           where=str(path), fix="build into a new folder with --out")
    if previous.get("config") != config.identity():
        raise LibraryError("this folder holds a library built with other settings", where=str(path),
                           fix="use the same --count/--seed/--categories, a new --out folder, or --force")


def _manifest(config: BuildConfig, records: list[InstanceRecord] | None) -> dict[str, Any]:
    out: dict[str, Any] = {"schema_version": MANIFEST_VERSION, "generator": f"mage-library {__version__}",
                           "config": config.identity(), "complete": records is not None}
    if records is not None:
        out["counts"] = {
            "instances": len(records),
            "by_split": dict(sorted(Counter(r.split for r in records).items())),
            "by_category": {c: n for c, n in Counter(r.category for r in records).items()},
            "pages": sum(r.pages for r in records),
            "parts": sum(r.parts for r in records),
        }
        digest = sha256_hex("".join(r.sha256 for r in records))
        out["sha256"] = digest
    return out


def iter_build(config: BuildConfig, *, force: bool = False, executor: Executor | None = None) -> Iterator[InstanceRecord]:
    """Build the library, yielding each instance record as it finishes (in plan order), on `executor`
    (default: the one `config.run` names, opened and closed here)."""
    for cat in config.categories:
        if cat not in ALL_CATEGORIES:
            from mage_cli.library.registry import category_module

            category_module(cat)  # raises ResolveError with a suggestion
    if config.split not in SPLITS:
        raise LibraryError(f"unknown split {config.split!r}", fix=f"choose one of: {', '.join(SPLITS)}")
    config.out.mkdir(parents=True, exist_ok=True)
    if not force:
        _check_resume(config)
    write_json(config.out / MANIFEST, _manifest(config, None))
    # absolute: a worker on another node (or another working folder) writes into the same folder
    tasks = [(cat, index, config.seed, str(Path(config.out).resolve()), config.manuals, config.images, config.boxes)
             for cat, index in library_plan(config.count, config.categories, config.split)]
    if executor is not None:
        yield from executor.map(build_one, tasks, chunksize=4)
        return
    with config.run.open(config.jobs) as own:
        yield from own.map(build_one, tasks, chunksize=4)


def finish_build(config: BuildConfig, records: list[InstanceRecord]) -> dict[str, Any]:
    """Write index.jsonl and the complete manifest; return the manifest."""
    write_jsonl(config.out / INDEX, (r.to_json() for r in records), sort_keys=True, ensure_ascii=True)
    manifest = _manifest(config, records)
    write_json(config.out / MANIFEST, manifest)
    return manifest
