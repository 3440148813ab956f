"""Check the library against the real manuals in ../shared/manuals (skips when they are absent).

For each real manual whose category the library has, this extracts its text (pypdf) and reports
how many of the control names our generator uses for that category (over 60 instances) also
occur in the real manual — a realism check of the names and controls we model. The manuals are
only read here, never copied into the project.

    python scripts/check_real_files.py [--shared ../shared]
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

from mage_cli.library.registry import ALL_CATEGORIES
from mage_cli.library.variants import build_instance


def manual_text(path: Path) -> str:
    """Text of a real manual (PDF via pypdf, or a .txt file), lower-cased with ligatures unfolded."""
    if path.suffix == ".txt":
        text = path.read_text(encoding="utf-8", errors="replace")
    else:
        from pypdf import PdfReader

        text = "\n".join(page.extract_text() or "" for page in PdfReader(path).pages)
    return text.lower().replace("\ufb01", "fi").replace("\ufb02", "fl")


def control_words(category: str, count: int = 60) -> set[str]:
    """Content words of every part name the generator uses for `category`."""
    words: set[str] = set()
    for index in range(count):
        for part in build_instance(category, index)["parts"]:
            for word in re.findall(r"[a-z]{3,}", part["name"].lower()):
                if word not in {"button", "key", "the", "and", "knob", "dial", "number"}:
                    words.add(word)
    return words


def main() -> int:
    """Report per manual; exit 0 (skipped) when the shared folder is absent."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shared", type=Path, default=Path(__file__).resolve().parents[2] / "shared")
    args = parser.parse_args()
    folder = args.shared / "manuals"
    if not folder.is_dir():
        print(f"skipped: {folder} not found (the real manuals are not shipped with mage)")
        return 0
    failures = 0
    for path in sorted(folder.iterdir()):
        category = next((c for c in sorted(ALL_CATEGORIES, key=len, reverse=True) if path.name.startswith(c)), None)
        if category is None or path.suffix not in (".pdf", ".txt"):
            continue
        text = manual_text(path)
        ours = control_words(category)
        found = sorted(w for w in ours if w in text)
        share = len(found) / max(1, len(ours))
        print(f"{path.name}: {len(text):,} chars; {len(found)}/{len(ours)} of our {category} control words occur "
              f"({share:.0%}): {', '.join(found[:20])}")
        print(f"  not in this manual: {', '.join(sorted(set(ours) - set(found))[:20])}")
        if share < 0.3:
            failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
