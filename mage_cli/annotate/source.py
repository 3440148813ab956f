"""A `mage collect` manual folder as the annotator reads it: the draft, and each page's text and type."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from mage_cli.errors import HagError


@dataclass(frozen=True)
class CollectedManual:
    """The draft (hag.yaml) of a collected manual with its page texts and types, in page order."""

    folder: Path
    draft: dict[str, Any]
    texts: tuple[str, ...]
    types: tuple[str, ...]
    numbers: tuple[int, ...]


def read_collected(folder: Path) -> CollectedManual:
    """Read a `mage collect` output folder (FOLDER/hag.yaml and the page text files it names)."""
    folder = Path(folder)
    draft_path = folder / "hag.yaml"
    if not draft_path.is_file():
        raise HagError("no hag.yaml here: not a folder `mage collect` wrote", where=str(folder),
                       fix="pass a manual's folder from `mage collect FILE --out DIR` (DIR/<manual>/)")
    try:
        draft = yaml.safe_load(draft_path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as err:
        raise HagError(f"cannot read the draft: {' '.join(str(err).split())}", where=str(draft_path),
                       fix="collect the manual again") from None
    if not isinstance(draft, dict) or not isinstance(draft.get("pages"), list):
        raise HagError("the draft has no pages list", where=str(draft_path), fix="collect the manual again")
    texts, types, numbers = [], [], []
    for index, page in enumerate(draft["pages"]):
        name = page.get("text_file") if isinstance(page, dict) else None
        path = folder / str(name) if name else None
        if path is None or not path.is_file():
            raise HagError(f"page {index + 1}'s text file {name!r} is missing", where=f"{draft_path}:pages[{index}]",
                           fix="collect the manual again (the page folder is incomplete)")
        image = page.get("file")
        if image and not (folder / str(image)).is_file():
            raise HagError(f"page {index + 1}'s image {image!r} is missing", where=f"{draft_path}:pages[{index}]",
                           fix="collect the manual again (the page folder is incomplete)")
        texts.append(path.read_text(encoding="utf-8"))
        types.append(str(page.get("type", "")))
        numbers.append(int(page.get("number", index + 1)))
    return CollectedManual(folder, draft, tuple(texts), tuple(types), tuple(numbers))
