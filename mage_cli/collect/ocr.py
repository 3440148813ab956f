"""OCR of page images with rapidocr (`ocr_png`), and the character error rate used to measure it (`cer`).

The engine loads three ONNX models (a second or so), so it is created once per process, on first use.
rapidocr is the optional extra [ocr]; without it `ocr_png` raises MissingExtraError.
"""

from __future__ import annotations

import re
import threading
from dataclasses import dataclass
from typing import Any

from mage_cli.errors import MissingExtraError
from mage_cli.extras import install_hint

_ENGINE: Any = None
_ENGINE_LOCK = threading.Lock()
# Two boxes are on the same row when their vertical centres are closer than this share of the smaller height.
_SAME_ROW = 0.5


@dataclass(frozen=True)
class OcrResult:
    """What OCR read on a page: the text in reading order, a confidence 0..1 and the lines it came from.

    `lines` holds (text, score, box) per detected line in reading order, box = (x0, y0, x1, y1) in pixels.
    `confidence` is the mean line score weighted by each line's characters (0.0 when nothing was read).
    """

    text: str
    confidence: float
    lines: tuple[tuple[str, float, tuple[float, float, float, float]], ...]


def ocr_available() -> bool:
    """True when rapidocr (with onnxruntime) can be imported, without loading its models."""
    import importlib.util

    try:
        return all(importlib.util.find_spec(name) is not None for name in ("rapidocr_onnxruntime", "onnxruntime"))
    except (ImportError, ValueError):
        return False


def _engine() -> Any:
    """The process's rapidocr engine, created on first use."""
    global _ENGINE
    with _ENGINE_LOCK:
        if _ENGINE is None:
            try:
                from rapidocr_onnxruntime import RapidOCR
            except ImportError as err:
                raise MissingExtraError(f"OCR needs the optional dependency 'rapidocr_onnxruntime', which is not "
                                        f"installed; install it with {install_hint('ocr')}",
                                        extra="ocr", module=getattr(err, "name", None) or "rapidocr_onnxruntime") from err
            _ENGINE = RapidOCR()
        return _ENGINE


def _reading_order(items: list[tuple[str, float, tuple[float, float, float, float]]]
                   ) -> list[list[tuple[str, float, tuple[float, float, float, float]]]]:
    """Lines grouped into rows (top to bottom), each row sorted left to right."""
    rows: list[list[tuple[str, float, tuple[float, float, float, float]]]] = []
    for item in sorted(items, key=lambda it: ((it[2][1] + it[2][3]) / 2, it[2][0])):
        box = item[2]
        centre, height = (box[1] + box[3]) / 2, box[3] - box[1]
        if rows:
            last = rows[-1]
            row_centre = sum((b[1] + b[3]) / 2 for _, _, b in last) / len(last)
            row_height = min(b[3] - b[1] for _, _, b in last)
            if abs(centre - row_centre) <= _SAME_ROW * max(1.0, min(height, row_height)):
                last.append(item)
                continue
        rows.append([item])
    return [sorted(row, key=lambda it: it[2][0]) for row in rows]


def ocr_png(png: bytes) -> OcrResult:
    """OCR of one page image (PNG or JPEG bytes): text in reading order, confidence and lines.

    Raises MissingExtraError when rapidocr is not installed.
    """
    import numpy as np
    from PIL import Image
    import io

    engine = _engine()
    with Image.open(io.BytesIO(png)) as image:
        # rapidocr takes BGR arrays (OpenCV's order).
        array = np.asarray(image.convert("RGB"))[:, :, ::-1].copy()
    result, _ = engine(array)
    items: list[tuple[str, float, tuple[float, float, float, float]]] = []
    for points, text, score in result or []:
        text = str(text).strip()
        if not text:
            continue
        xs = [float(p[0]) for p in points]
        ys = [float(p[1]) for p in points]
        items.append((text, float(score), (min(xs), min(ys), max(xs), max(ys))))
    rows = _reading_order(items)
    ordered = tuple(item for row in rows for item in row)
    text = "\n".join(" ".join(item[0] for item in row) for row in rows)
    weight = sum(len(item[0]) for item in ordered)
    confidence = sum(item[1] * len(item[0]) for item in ordered) / weight if weight else 0.0
    return OcrResult(text=text, confidence=round(confidence, 4), lines=ordered)


def _fold(text: str) -> str:
    """Whitespace runs folded to one space, ends stripped."""
    return re.sub(r"\s+", " ", text).strip()


def cer(reference: str, hypothesis: str) -> float:
    """Character error rate: Levenshtein distance / len(reference), after folding whitespace runs to one
    space (0.0 for two empty texts, 1.0 for an empty reference against a non-empty hypothesis)."""
    ref, hyp = _fold(reference), _fold(hypothesis)
    if not ref:
        return 0.0 if not hyp else 1.0
    return _levenshtein(ref, hyp) / len(ref)


def _levenshtein(a: str, b: str) -> int:
    """Edit distance, one DP row at a time (O(len(b)) memory), vectorised with numpy when available."""
    if not b:
        return len(a)
    try:
        import numpy as np
    except ImportError:
        return _levenshtein_lists(a, b)
    codes_b = np.fromiter((ord(ch) for ch in b), dtype=np.int64, count=len(b))
    offsets = np.arange(len(b) + 1, dtype=np.int64)
    prev = offsets.copy()
    for i, ch in enumerate(a, start=1):
        cost = (codes_b != ord(ch)).astype(np.int64)
        # Deletion and substitution come from the previous row; insertion runs along this row, which is
        # cur[j] = min_k<=j (t[k] + j - k): a running minimum of t[k] - k, shifted back by j.
        t = np.empty_like(prev)
        t[0] = i
        np.minimum(prev[1:] + 1, prev[:-1] + cost, out=t[1:])
        prev = np.minimum.accumulate(t - offsets) + offsets
    return int(prev[-1])


def _levenshtein_lists(a: str, b: str) -> int:
    """The same edit distance with plain lists (no numpy)."""
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, start=1):
        cur = [i] + [0] * len(b)
        for j, cb in enumerate(b, start=1):
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb))
        prev = cur
    return prev[-1]
