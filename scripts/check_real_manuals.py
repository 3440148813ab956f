"""Sanity check of the HAG v2 dev set against the real manuals in ../shared/manuals (issue #12).

For each `examples/hag_v2/*.yaml` this finds the manual it follows (the file whose name holds the HAG's
`document.model`, letters and digits only: ESAM3300 -> ...esam3300...pdf), prints the manual's page
count (pdfinfo, else pypdf) against the HAG's `page_count`, and checks that the name of every control
the HAG models (buttons, keys, dials, knobs, doors, ...; "button", "key", "dial" and a turning
direction dropped) occurs in the manual's text. Hand-written panels follow no real manual and are
listed as such. The manuals are only read, never copied into the project.

Exit status: 0 when every check passes, or with a "skipped: ..." line when the folder is absent (the
test suite never needs it); 1 when a name or a page count does not match.

    python scripts/check_real_manuals.py [--shared ../shared] [--examples examples/hag_v2]
"""

from __future__ import annotations

import argparse
import logging
import re
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
# part kinds that are controls or openings a manual names (displays and `other` parts are not; chords
# are made of parts, so their keys are checked as parts)
CONTROL_KINDS = {"door", "lid", "button", "knob", "dial", "switch", "lever", "slider", "drawer", "handle", "key",
                 "tray"}
GENERIC = re.compile(r"\b(button|key|dial|anticlockwise|clockwise)\b")


def _squash(text: str) -> str:
    """Lower case, ligatures unfolded, runs of white space as one space."""
    text = text.lower().replace("\ufb01", "fi").replace("\ufb02", "fl").replace("\u2019", "'")
    return re.sub(r"\s+", " ", text)


def _pdf_reader(path: Path):  # noqa: ANN202 (pypdf is optional: the `pdf` extra)
    """A pypdf reader, for machines without poppler-utils."""
    from pypdf import PdfReader

    logging.getLogger("pypdf").setLevel(logging.ERROR)  # its repair warnings on these files are not ours
    return PdfReader(path)


def manual_text(path: Path) -> str:
    """The text of a manual: a .txt as it is, a PDF through pdftotext (or pypdf when it is missing)."""
    if path.suffix == ".txt":
        return path.read_text(encoding="utf-8", errors="replace")
    if shutil.which("pdftotext"):
        return subprocess.run(["pdftotext", "-layout", str(path), "-"], check=True, capture_output=True,
                              text=True).stdout
    return "\n".join(page.extract_text() or "" for page in _pdf_reader(path).pages)


def page_count(path: Path) -> int:
    """Pages of a PDF (pdfinfo, or pypdf); a plain-text manual counts as one page."""
    if path.suffix == ".txt":
        return 1
    if shutil.which("pdfinfo"):
        out = subprocess.run(["pdfinfo", str(path)], check=True, capture_output=True, text=True).stdout
        return int(re.search(r"^Pages:\s+(\d+)", out, re.M).group(1))
    return len(_pdf_reader(path).pages)


def control_names(hag: dict) -> list[str]:
    """The names a manual would print for the HAG's controls, generic words dropped."""
    names = []
    for part in hag["parts"]:
        if part["kind"] in CONTROL_KINDS:
            name = re.sub(r"\s+", " ", GENERIC.sub(" ", part["name"].lower())).strip()
            if name and name not in names:
                names.append(name)
    return names


def find_manual(manuals: Path, model: str) -> Path | None:
    """The manual whose file name holds the model (letters and digits only), if any."""
    key = re.sub(r"[^a-z0-9]", "", model.lower())
    hits = sorted(p for p in manuals.iterdir() if p.suffix in (".pdf", ".txt") and key and key in p.name.lower())
    return hits[0] if hits else None


def check(path: Path, manuals: Path) -> bool:
    """Print one HAG's report; True when its checks pass (or it follows no real manual)."""
    hag = yaml.safe_load(path.read_text(encoding="utf-8"))
    doc = hag["document"]
    manual = find_manual(manuals, doc["model"])
    if manual is None:
        print(f"{path.name}: hand-written panel ({doc['brand']} {doc['model']}), no real manual")
        return True
    pages = page_count(manual)
    text = _squash(manual_text(manual))
    names = control_names(hag)
    missing = [name for name in names if name not in text]
    ok = not missing and pages == doc["page_count"]
    print(f"{path.name}: follows {manual.name} ({pages} pages; HAG page_count {doc['page_count']}"
          f"{'' if pages == doc['page_count'] else ' MISMATCH'})")
    print(f"  {len(names) - len(missing)}/{len(names)} control names found in the manual text"
          + (f"; missing: {', '.join(missing)}" if missing else ""))
    return ok


def main() -> int:
    """Check every dev-set HAG that follows a real manual; 0 when all pass or the folder is absent."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shared", type=Path, default=Path("../shared"))
    parser.add_argument("--examples", type=Path, default=ROOT / "examples" / "hag_v2")
    args = parser.parse_args()
    manuals = args.shared / "manuals"
    if not manuals.is_dir():
        print(f"skipped: {manuals} not found")
        return 0
    results = [check(path, manuals) for path in sorted(args.examples.glob("*.yaml"))]
    print(f"{sum(results)}/{len(results)} dev-set HAGs pass")
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
