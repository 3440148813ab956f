"""Check the reference HAGs of examples/reference against the real manuals in ../shared/manuals.

For each reference HAG this reads its manual page by page (a PDF through pypdfium2, a .txt as one page),
checks that the HAG's `document.page_count` is the manual's page count, and that every part's name, or
one of its aliases, occurs as whole words in the text of one of the pages the part lists (case-insensitive,
runs of white space as one space, ligatures and soft hyphens unfolded). It prints per manual what
matched, and with `--suggest` the further pages (in the HAG's language) where a part's names occur that
its `pages` do not list, and the listed pages that name it by none of its names. The manuals are only
read, never copied into the project.

Exit status: 0 when every check passes, or with a "skipped: ..." line when the manuals are absent (the
test suite never needs them); 1 when a name or a page count does not match.

    python scripts/check_reference_hags.py [--shared DIR] [--suggest]
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parent.parent
REFERENCE = ROOT / "examples" / "reference"
# manual file in shared/manuals -> its reference HAG (the file names of examples/hag_v2)
MANUALS = {
    "coffee_machine_delonghi_esam3300_en_fr_es_it.pdf": "delonghi_esam3300.yaml",
    "dishwasher_zanussi_zdln5521_en_de.pdf": "zanussi_zdln5521.yaml",
    "microwave_dw395hcg_manual_en.txt": "microwave_dw395hcg.yaml",
    "washing_machine_samsung_sw75v9w_en.pdf": "samsung_sw75v9w.yaml",
}
# what PDF text layers put in place of plain letters: ligatures, curly quotes, and pdfium's soft hyphen
# (U+FFFE at a line end, where a word was split: the two halves are joined)
_FOLD = {"\ufb01": "fi", "\ufb02": "fl", "\ufb00": "ff", "\u2019": "'", "\u2018": "'", "\u201c": '"',
         "\u201d": '"', "\u00a0": " "}


def squash(text: str) -> str:
    """Lower case, ligatures and quotes unfolded, split words joined, white space folded to one space."""
    text = re.sub(r"[\ufffe\u00ad]\s*", "", text)
    for old, new in _FOLD.items():
        text = text.replace(old, new)
    return re.sub(r"\s+", " ", text.lower()).strip()


def page_texts(path: Path) -> list[str]:
    """The manual's pages as squashed text, page 1 first (a plain-text manual is one page)."""
    if path.suffix == ".txt":
        return [squash(path.read_text(encoding="utf-8", errors="replace"))]
    import pypdfium2  # the `collect` extra; main() checks it is there

    doc = pypdfium2.PdfDocument(str(path))
    try:
        return [squash(doc[i].get_textpage().get_text_range()) for i in range(len(doc))]
    finally:
        doc.close()


def names_on(name: str, text: str) -> bool:
    """Whether the squashed page `text` holds `name` as whole words ("auto" is not named by "automatic")."""
    return re.search(r"(?<![a-z0-9])" + re.escape(squash(name)) + r"(?![a-z0-9])", text) is not None


def part_names(part: dict[str, Any]) -> list[str]:
    """The part's name, then its aliases."""
    return [part["name"], *part.get("aliases", ())]


def check_manual(manual: Path, hag_path: Path, suggest: bool) -> bool:
    """Print one manual's report; True when its page count and every part's name check out."""
    hag = yaml.safe_load(hag_path.read_text(encoding="utf-8"))
    pages = page_texts(manual)
    count_ok = hag["document"]["page_count"] == len(pages)
    print(f"{hag_path.name}: follows {manual.name} ({len(pages)} page(s); HAG page_count "
          f"{hag['document']['page_count']}{'' if count_ok else ' MISMATCH'})")
    # the pages in the HAG's language: a multilingual manual names its parts again in the others
    own = set(hag["document"].get("languages", {}).get(hag["document"]["language"], range(1, len(pages) + 1)))
    missing = []
    for part in hag["parts"]:
        listed = part.get("pages", [])
        hit = next(((name, page) for name in part_names(part) for page in listed
                    if 1 <= page <= len(pages) and names_on(name, pages[page - 1])), None)
        if hit is None:
            missing.append(part)
            print(f"  MISSING  {part['name']!r}: no name or alias on its pages {listed}")
            continue
        name, page = hit
        via = "" if name == part["name"] else f" (as {name!r})"
        print(f"  ok       {part['name']!r} on page {page}{via}")
        if suggest:
            more = sorted({n for name in part_names(part) for n, text in enumerate(pages, 1)
                           if n in own and names_on(name, text)} - set(listed))
            unnamed = [n for n in listed if 1 <= n <= len(pages)
                       and not any(names_on(name, pages[n - 1]) for name in part_names(part))]
            if more:
                print(f"           also named on page(s) {more}, not listed")
            if unnamed:
                print(f"           listed page(s) {unnamed} name it by none of its names")
    found = len(hag["parts"]) - len(missing)
    print(f"  {found}/{len(hag['parts'])} parts named on a page they list")
    return count_ok and not missing


def main() -> int:
    """Check every reference HAG whose manual is present; 0 when all pass or the manuals are absent."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shared", type=Path, default=ROOT.parent / "shared",
                        help="the folder holding manuals/ (default: ../shared next to the checkout)")
    parser.add_argument("--suggest", action="store_true", help="also list pages that name a part but are not listed, and listed pages that do not name it")
    args = parser.parse_args()
    folder = args.shared / "manuals"
    present = [name for name in MANUALS if (folder / name).is_file()]
    if not present:
        print(f"skipped: no reference manuals in {folder}")
        return 0
    if any(name.endswith(".pdf") for name in present):
        try:
            import pypdfium2  # noqa: F401 (only checking that it is installed)
        except ImportError:
            print('error: reading the PDF manuals needs pypdfium2 (fix: pip install "mage-cli[collect]")',
                  file=sys.stderr)
            return 1
    results = [check_manual(folder / name, REFERENCE / MANUALS[name], args.suggest) for name in present]
    for name in MANUALS:
        if name not in present:
            print(f"{MANUALS[name]}: skipped, {name} not in {folder}")
    print(f"{sum(results)}/{len(results)} reference HAGs pass")
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
