"""One review session: the draft file, the review of it, its history file, Try-it and saving.

A session opened on a draft whose output already has a history (`history.py`) resumes it: the recorded
changes are replayed on the draft, so the page opens where the last session stopped. Every change and
undo rewrites the history; saving writes the output (`save.py`). The web page (`server.py`) drives one
session; tests drive it directly.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from mage_cli.errors import ReviewError
from mage_cli.review.changes import Change
from mage_cli.review.history import header, history_path, read_history, write_history
from mage_cli.review.model import Review
from mage_cli.review.save import Saved, save_outcome
from mage_cli.review.source import DraftFile, load_draft
from mage_cli.review.tryit import TryIt

DEFAULT_OUT_NAME = "verified.yaml"  # beside the draft, as collect's hag.yaml and annotate's annotated.yaml


def default_out(draft: Path) -> Path:
    """Where a review of `draft` is saved when no --out is given."""
    return draft.with_name(DEFAULT_OUT_NAME)


class ReviewSession:
    """A draft under review by `by`, saved to `out` (default: verified.yaml beside the draft)."""

    def __init__(self, draft: Path | str, *, by: str, out: Path | str | None = None, fresh: bool = False) -> None:
        self.source: DraftFile = load_draft(draft)
        self.out = Path(out) if out is not None else default_out(self.source.path)
        if self.out.resolve() == self.source.path.resolve():
            raise ReviewError("the output is the draft itself", where=str(self.out),
                              fix="pass --out another file: the draft is kept as it was")
        self.history = history_path(self.out)
        self.review = Review(self.source.data, by=by)
        self.resumed = 0
        if self.history.exists() and not fresh:
            changes = read_history(self.history, self.source.sha256)
            for number, change in enumerate(changes, start=2):
                try:
                    self.review.apply(change)
                except ReviewError as err:
                    raise ReviewError(f"the history does not replay on the draft: {err.message}",
                                      where=f"{self.history}:{number}",
                                      fix="pass --fresh to start the review over (the history is replaced)") from None
            self.resumed = len(changes)
        self.tryit = TryIt()
        self.saved: Saved | None = None
        self._saved_at = len(self.review.changes) if self.resumed == 0 else -1

    @property
    def data(self) -> dict[str, Any]:
        """The document as reviewed so far."""
        return self.review.data

    @property
    def unsaved(self) -> bool:
        """Whether there are changes since the last save (a resumed session counts as unsaved)."""
        return self._saved_at != len(self.review.changes)

    def record(self) -> None:
        """Write the history as it is now (after every change and undo)."""
        try:
            write_history(self.history, header(self.source.path, self.source.sha256), self.review.changes)
        except OSError as err:
            raise ReviewError(f"the review history cannot be written ({err.strerror})", where=str(self.history),
                              fix="pass --out a file in a writable folder") from None

    def change(self, change: Change) -> None:
        """Apply a change record (as the page sends it) and record it."""
        self.review.apply(change)
        self.record()

    def undo(self) -> Change:
        """Take back the last change and record that."""
        change = self.review.undo()
        self.record()
        return change

    def save(self) -> Saved:
        """Write the output now (ReviewError, nothing written, when it does not validate)."""
        self.saved = save_outcome(self.review.outcome(), self.out, self.source.folder)
        self._saved_at = len(self.review.changes)
        self.record()
        return self.saved

    def page_image(self, number: int) -> Path:
        """Page `number`'s image file; ReviewError when the draft has none."""
        path = self.source.page_file(number, "file")
        if path is None or not path.is_file():
            raise ReviewError(f"page {number} has no image", where=f"page {number}", fix="pick another page")
        return path
