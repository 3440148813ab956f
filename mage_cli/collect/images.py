"""Photographed or scanned manual pages given as image files (PNG, JPEG): checked, oriented, normalised.

The pixel count is read from the header and compared with the limit before any pixel is decoded, so a
small file claiming 40000 x 40000 pixels costs nothing. Refusals: "too_large" (file bytes),
"image_too_large" (pixels), "unreadable" (not a PNG/JPEG, truncated or corrupt).
"""

from __future__ import annotations

import io
import struct
import warnings

from mage_cli.collect.model import Limits, PageRecord
from mage_cli.errors import CollectError

_FORMATS = ("PNG", "JPEG")


def _unreadable(where: str, detail: str) -> CollectError:
    """The CollectError for an image that cannot be decoded."""
    return CollectError(f"the image cannot be read ({detail})", reason="unreadable", where=where,
                        fix="supply an intact PNG or JPEG file")


def _too_large(where: str, width: int, height: int, limit: int) -> CollectError:
    """The CollectError for an image over the pixel limit."""
    return CollectError(f"the image is {width} x {height} pixels, over the limit of {limit} pixels",
                        reason="image_too_large", where=where, fix="downscale the image or raise the pixel limit")


def extract_image(data: bytes, *, where: str, limits: Limits = Limits()) -> PageRecord:
    """A page image file as a one-page record: EXIF orientation applied, re-encoded as PNG (grayscale or RGB),
    no text (OCR comes later), cues image_area = raster_area = 1.0.

    Raises CollectError "too_large", "image_too_large" or "unreadable".
    """
    from PIL import Image, ImageOps

    if len(data) > limits.max_file_bytes:
        raise CollectError(f"the image is {len(data) / 2**20:.1f} MiB, over the limit of "
                           f"{limits.max_file_bytes / 2**20:.0f} MiB", reason="too_large", where=where,
                           fix="downscale the image or raise the file size limit")
    try:
        with warnings.catch_warnings():
            # PIL's own bomb guard (a warning past 89 Mpx, an error past twice that) counts as too large.
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(io.BytesIO(data), formats=list(_FORMATS)) as image:  # lazy: header only
                width, height = image.size
                if width * height > limits.max_image_pixels:
                    raise _too_large(where, width, height, limits.max_image_pixels)
                image.load()
                image = ImageOps.exif_transpose(image) or image
                page = _normalise(image)
    except CollectError:
        raise
    except (Image.DecompressionBombError, Image.DecompressionBombWarning):
        raise _too_large(where, *_header_size(data), min(limits.max_image_pixels, int(Image.MAX_IMAGE_PIXELS or 0))) from None
    except Image.UnidentifiedImageError:
        raise _unreadable(where, "not a PNG or JPEG image") from None
    except (OSError, SyntaxError, ValueError, struct.error, EOFError, IndexError) as err:
        raise _unreadable(where, str(err).splitlines()[0] if str(err) else type(err).__name__) from None
    buf = io.BytesIO()
    page.save(buf, format="PNG", compress_level=6)
    return PageRecord(number=1, text="", text_source="none", png=buf.getvalue(), width=page.width,
                      height=page.height, cues={"image_area": 1.0, "raster_area": 1.0, "font_ratio": 1.0,
                                                 "chars": 0.0, "lines": 0.0})


def _normalise(image: "object") -> "object":
    """The image as 8-bit grayscale ("L") or RGB, transparency flattened onto white."""
    from PIL import Image

    assert isinstance(image, Image.Image)
    if image.mode in ("L", "RGB"):
        return image.copy()
    if image.mode in ("1",):
        return image.convert("L")
    if image.mode.startswith("I;16") or image.mode in ("I", "F"):
        # 16-bit and float scans: scale to 8 bits instead of clipping at 255.
        import numpy as np

        values = np.asarray(image, dtype=np.float64)
        top = float(values.max()) or 1.0
        return Image.fromarray(np.clip(values / top * 255.0, 0, 255).astype(np.uint8), mode="L")
    if image.mode in ("LA", "RGBA", "PA") or (image.mode == "P" and "transparency" in image.info):
        rgba = image.convert("RGBA")
        white = Image.new("RGBA", rgba.size, (255, 255, 255, 255))
        return Image.alpha_composite(white, rgba).convert("RGB")
    return image.convert("RGB")


def _header_size(data: bytes) -> tuple[int, int]:
    """Width and height from a PNG header (0, 0 when not a PNG), for messages only."""
    if data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) >= 24:
        return struct.unpack(">II", data[16:24])
    return 0, 0
