"""Local inputs of `mage collect`: files, folders and globs (paths on stdin too) as documents.

A folder whose files are all page images is one manual (its pages in natural name order: page-2 before
page-10); any other folder is searched for manuals of every kind mage reads. A file over the size cap
is refused before it is read.
"""

from __future__ import annotations

import glob
import re
from pathlib import Path
from typing import Iterable, Iterator

from mage_cli.collect.model import Limits, SourceDoc
from mage_cli.collect.sniff import sniff
from mage_cli.errors import CollectError
from mage_cli.fileio import sha256_hex

SUFFIXES = (".pdf", ".png", ".jpg", ".jpeg", ".html", ".htm", ".txt", ".text")
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")


def natural_key(path: Path) -> list[object]:
    """Sort key that orders embedded numbers by value (page-2 before page-10)."""
    return [int(part) if part.isdigit() else part.lower() for part in re.split(r"(\d+)", path.name)]


def _read(path: Path, limits: Limits) -> bytes:
    size = path.stat().st_size
    if size > limits.max_file_bytes:
        raise CollectError(f"{size:,} bytes, over the {limits.max_file_bytes:,}-byte cap", reason="too_large",
                           where=str(path), fix="raise --max-file-mb if the file is a real manual")
    return path.read_bytes()


def file_doc(path: Path, limits: Limits) -> SourceDoc:
    """One file as a document (its kind sniffed from the content, not the name)."""
    data = _read(path, limits)
    return SourceDoc(data=data, name=path.name, source=str(path), sha256=sha256_hex(data), kind=sniff(data, path.name))


def images_doc(folder: Path, images: list[Path], limits: Limits) -> SourceDoc:
    """A folder of page images as one document of kind "images"."""
    members = tuple((image.name, _read(image, limits)) for image in images)
    digest = sha256_hex(b"".join(sha256_hex(data).encode() for _, data in members))
    return SourceDoc(data=b"", name=folder.name, source=str(folder), sha256=digest, kind="images", members=members)


def _expand(item: str) -> list[Path]:
    if any(ch in item for ch in "*?["):
        return [Path(p) for p in sorted(glob.glob(item, recursive=True))]
    return [Path(item)]


def _folder_items(folder: Path) -> list[Path | tuple[Path, list[Path]]]:
    files = sorted((p for p in folder.iterdir() if p.is_file() and p.suffix.lower() in SUFFIXES), key=natural_key)
    if files and all(p.suffix.lower() in IMAGE_SUFFIXES for p in files):
        return [(folder, files)]
    out: list[Path | tuple[Path, list[Path]]] = list(files)
    for sub in sorted((p for p in folder.iterdir() if p.is_dir() and not p.name.startswith(".")), key=natural_key):
        out.extend(_folder_items(sub))
    return out


def iter_local(items: Iterable[str], limits: Limits) -> Iterator[tuple[str, SourceDoc | CollectError]]:
    """(source, document or the error that stopped reading it) for every input, in order; a missing path
    is an error for that input, the rest go on."""
    for item in items:
        paths = _expand(item)
        if not paths:
            yield item, CollectError("no file matches this pattern", reason="not_found", where=item,
                                     fix="check the glob (quote it so the shell does not expand it)")
        for path in paths:
            if path.is_dir():
                entries = _folder_items(path)
                if not entries:
                    yield str(path), CollectError("no manuals in this folder (.pdf, .png/.jpg, .html, .txt)",
                                                  reason="not_found", where=str(path), fix="pass the files themselves")
                for entry in entries:
                    yield from _one(entry, limits)
            elif path.is_file():
                yield from _one(path, limits)
            else:
                yield str(path), CollectError("no such file or folder", reason="not_found", where=str(path),
                                              fix="check the path")


def _one(entry: Path | tuple[Path, list[Path]], limits: Limits) -> Iterator[tuple[str, SourceDoc | CollectError]]:
    try:
        if isinstance(entry, tuple):
            yield str(entry[0]), images_doc(entry[0], entry[1], limits)
        else:
            yield str(entry), file_doc(entry, limits)
    except CollectError as err:
        yield str(entry[0] if isinstance(entry, tuple) else entry), err
    except OSError as err:
        where = str(entry[0] if isinstance(entry, tuple) else entry)
        yield where, CollectError(f"cannot read: {err.strerror or err}", reason="unreadable", where=where,
                                  fix="check the file's permissions")
