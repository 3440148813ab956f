"""extract_image: pixel limits from the header, EXIF orientation, normalised PNG, corrupt files refused."""

from __future__ import annotations

import io

import pytest
from PIL import Image

from mage_cli.collect.images import extract_image
from mage_cli.collect.model import Limits
from mage_cli.errors import CollectError
from tests.collect.docs_fixtures import huge_png


def _encode(image: Image.Image, fmt: str, **kwargs) -> bytes:  # type: ignore[no-untyped-def]
    buf = io.BytesIO()
    image.save(buf, format=fmt, **kwargs)
    return buf.getvalue()


def _reason(data: bytes, limits: Limits = Limits()) -> str:
    with pytest.raises(CollectError) as info:
        extract_image(data, where="photo", limits=limits)
    assert info.value.where == "photo"
    return info.value.reason


def test_png_page() -> None:
    record = extract_image(_encode(Image.new("L", (120, 160), 200), "PNG"), where="scan.png")
    assert (record.number, record.text, record.text_source) == (1, "", "none")
    assert (record.width, record.height) == (120, 160)
    assert record.cues["image_area"] == 1.0
    with Image.open(io.BytesIO(record.png)) as image:
        assert image.format == "PNG" and image.size == (120, 160) and image.mode == "L"


def test_exif_orientation_is_applied() -> None:
    image = Image.new("RGB", (300, 200), (255, 255, 255))
    image.paste((0, 0, 0), (0, 0, 30, 30))  # a black corner, top left as stored
    exif = image.getexif()
    exif[0x0112] = 6  # rotate 90 degrees clockwise to display
    record = extract_image(_encode(image, "JPEG", exif=exif, quality=95), where="photo.jpg")
    assert (record.width, record.height) == (200, 300)
    with Image.open(io.BytesIO(record.png)) as shown:
        assert shown.getpixel((190, 10))[0] < 60  # the corner is now top right
        assert shown.getpixel((10, 10))[0] > 200


def test_transparency_is_flattened_onto_white() -> None:
    record = extract_image(_encode(Image.new("RGBA", (10, 10), (0, 0, 0, 0)), "PNG"), where="a.png")
    with Image.open(io.BytesIO(record.png)) as image:
        assert image.mode == "RGB" and image.getpixel((5, 5)) == (255, 255, 255)


def test_huge_png_is_refused_from_its_header() -> None:
    data = huge_png()
    assert len(data) < 10_000
    assert _reason(data) == "image_too_large"
    assert _reason(_encode(Image.new("L", (100, 100)), "PNG"), Limits(max_image_pixels=9_999)) == "image_too_large"


def test_pil_bomb_guard_counts_as_too_large() -> None:
    # Under our limit but over PIL's own guard (2 x 89 Mpx): still refused, with the same reason.
    assert _reason(huge_png(20000, 20000), Limits(max_image_pixels=10**9)) == "image_too_large"


def test_corrupt_inputs_are_unreadable() -> None:
    png = _encode(Image.new("RGB", (200, 200), (10, 120, 30)), "PNG")
    jpeg = _encode(Image.new("RGB", (200, 200), (10, 120, 30)), "JPEG")
    assert _reason(png[: len(png) // 2]) == "unreadable"
    assert _reason(jpeg[:200]) == "unreadable"
    assert _reason(b"not an image at all") == "unreadable"
    assert _reason(_encode(Image.new("RGB", (20, 20)), "GIF")) == "unreadable"  # only PNG and JPEG


def test_file_size_limit() -> None:
    assert _reason(_encode(Image.new("L", (50, 50)), "PNG"), Limits(max_file_bytes=10)) == "too_large"
