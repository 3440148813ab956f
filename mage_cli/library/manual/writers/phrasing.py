"""Small phrasing helpers shared by the page writers (the lexicon's words live in `describe.py`)."""

from __future__ import annotations

from mage_cli.library.manual.describe import cap


def sentence(text: str) -> str:
    """Capitalised, with a final full stop."""
    text = cap(text.strip())
    return text if text.endswith((".", "!", "?", ":")) else text + "."


def times_words(count: int) -> str:
    """'once', 'twice', 'three times', '4 times'."""
    return {1: "once", 2: "twice", 3: "three times"}.get(count, f"{count} times")
