"""A HAG's manual as it lies on disk: the page text files the library's renderer wrote (or, later, the
text extracted from a collected manual), read back in the HAG's page order.

Readers (evaluation prompts, training samples) take the page text from these files instead of
regenerating it, so they see exactly what was written and never depend on how it was generated.
Each page's file is its `pages[].text_file`, relative to the manual folder; without one (or with an
absolute path or one that leaves the folder, which the renderer also refuses) it is
`pages/page-NN.txt`.
"""

from __future__ import annotations

from pathlib import Path

from mage_cli.errors import MageError
from mage_cli.hag.model import Hag


class ManualFilesError(MageError):
    """A manual page file the HAG names is missing or not UTF-8 text."""


def page_text_path(folder: Path, page: dict) -> Path:
    """Where the text of one page (an entry of the HAG's `pages`) lies under the manual folder."""
    default = f"pages/page-{int(page['number']):02d}.txt"
    relative = Path(str(page.get("text_file") or default))
    if relative.is_absolute() or ".." in relative.parts:
        relative = Path(default)
    return Path(folder) / relative


def read_page_texts(hag: Hag, folder: Path | str) -> tuple[str, ...]:
    """The text of every page of `hag`'s manual from the files in `folder`, in page order."""
    texts = []
    for page in hag.raw.get("pages", []) or []:
        path = page_text_path(Path(folder), page)
        try:
            # bytes, not read_text: universal newlines would rewrite any "\r" the page holds
            texts.append(path.read_bytes().decode("utf-8"))
        except FileNotFoundError:
            raise ManualFilesError(f"manual page {page['number']} has no text file", where=str(path),
                                   fix="write the manual (e.g. rebuild without --no-manuals)") from None
        except (OSError, UnicodeDecodeError) as err:
            raise ManualFilesError(f"manual page {page['number']} cannot be read: {err}", where=str(path),
                                   fix="rebuild the manual files") from None
    return tuple(texts)
