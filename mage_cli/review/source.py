"""The draft file under review and the page files beside it: loaded and checked before the page opens.

A draft to review must be a YAML mapping that validates (drafts validate: docs/hag-format.md, "Drafts"),
and the page images and texts it names must be there, because the page shows each proposal's evidence
on them. Each failure is one HagError naming the file and the fix.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from mage_cli.errors import HagError
from mage_cli.fileio import line_of, read_yaml_with_lines, sha256_hex
from mage_cli.hag.validate import check_hag


@dataclass(frozen=True)
class DraftFile:
    """A loaded draft: its path, document, the folder its relative paths start from, and the text's sha256."""

    path: Path
    data: dict[str, Any]
    folder: Path
    sha256: str

    def page(self, number: int) -> dict[str, Any] | None:
        """The `pages` entry of page `number` in the draft as loaded."""
        return next((p for p in self.data.get("pages") or () if p.get("number") == number), None)

    def page_file(self, number: int, field: str = "file") -> Path | None:
        """The page's image (`file`) or text (`text_file`) on disk, or None when the page names none."""
        page = self.page(number)
        name = page.get(field) if page else None
        return self.folder / str(name) if name else None

    def page_text(self, number: int) -> str:
        """The page's text ("" when it has no text file)."""
        path = self.page_file(number, "text_file")
        return path.read_text(encoding="utf-8", errors="replace") if path is not None else ""


def load_draft(path: Path | str) -> DraftFile:
    """Read and check a draft (see the module docstring)."""
    path = Path(path)
    data, lines = read_yaml_with_lines(path)  # HagError: missing, a folder, not UTF-8, not YAML
    if not isinstance(data, dict):
        raise HagError(f"is not a HAG: the top level is a {type(data).__name__}, not a mapping", where=str(path),
                       fix="pass the draft `mage annotate` wrote (FOLDER/annotated.yaml)")
    problems = check_hag(data)
    if problems:
        more = f" (and {len(problems) - 1} more problem(s))" if len(problems) > 1 else ""
        raise HagError(problems[0].message + more, where=f"{path}:{line_of(lines, problems[0].path)}",
                       fix=f"run `mage validate {path}` to list every problem and fix them, then review it")
    folder = path.parent
    for i, page in enumerate(data["pages"]):
        for field, what in (("file", "image"), ("text_file", "text")):
            name = page.get(field)
            if name and not (folder / str(name)).is_file():
                raise HagError(f"page {page['number']}'s {what} {name} is missing",
                               where=f"{path}:{line_of(lines, ('pages', i, field))}",
                               fix="review the draft in the folder `mage collect` wrote it in, with its pages/ "
                                   "(or collect the manual again)")
    return DraftFile(path, data, folder, sha256_hex(path.read_bytes()))
