"""Deterministic builders of documents for the `mage collect` tests: real manuals, image-only and garbage
text-layer PDFs, and hostile inputs (encrypted, truncated, page and deflate bombs, a huge PNG).

Everything is built in memory from code, fast, and byte-identical from run to run.
"""

from __future__ import annotations

import datetime
import io
import struct
import zlib

PAGE_W, PAGE_H = 612.0, 792.0  # US letter in points
_FIXED_DATE = datetime.datetime(2024, 1, 1, tzinfo=datetime.timezone.utc)
# Pixels per point of the text images drawn into image-only pages (150 dpi).
_IMAGE_SCALE = 150 / 72
GARBAGE_LAYER = ("/g123/g45/g67/g89 /g12/g3 g12g45g33g7 (cid:12)(cid:44)(cid:3)(cid:87) /uni0041/uni0042 "
                 "/H1/H2/C0 0x3F0x2A <0041><0042><0043> /g201/g17/g88")


def library_manual_pdf(category: str = "dishwasher", index: int = 0) -> bytes:
    """The PDF manual of one library instance (real text layer in Helvetica, vector figures)."""
    from mage_cli.library.manual import build_pages
    from mage_cli.library.manual.pdf import manual_pdf
    from mage_cli.library.variants import build_instance

    hag = build_instance(category, index)
    return manual_pdf(build_pages(hag), hag)


def library_page_texts(category: str = "dishwasher", index: int = 0) -> list[str]:
    """The source text of every page of `library_manual_pdf(category, index)`."""
    from mage_cli.library.manual import page_texts
    from mage_cli.library.variants import build_instance

    return page_texts(build_instance(category, index))


def _fpdf():  # type: ignore[no-untyped-def]
    from fpdf import FPDF

    pdf = FPDF(unit="pt", format=(PAGE_W, PAGE_H))
    pdf.set_creation_date(_FIXED_DATE)
    pdf.set_auto_page_break(False)
    pdf.set_margins(0, 0, 0)
    return pdf


def text_pdf(pages: list[str]) -> bytes:
    """A PDF with one page per string, each line of it written in Helvetica 11 pt (latin-1 text)."""
    pdf = _fpdf()
    pdf.set_font("helvetica", "", 11)
    for text in pages:
        pdf.add_page()
        y = 60.0
        for line in text.split("\n"):
            if line:
                pdf.text(56, y, line)
            y += 15.0
    return bytes(pdf.output())


def text_image(text: str, *, width: int = round(PAGE_W * _IMAGE_SCALE), height: int = round(PAGE_H * _IMAGE_SCALE),
               size: int = 30) -> "object":
    """A white grayscale PIL image of a page with `text` drawn line by line in Pillow's bundled font."""
    from PIL import Image, ImageDraw, ImageFont

    image = Image.new("L", (width, height), 255)
    draw = ImageDraw.Draw(image)
    font = ImageFont.load_default(size=size)
    left = round(56 * _IMAGE_SCALE)
    y = round(60 * _IMAGE_SCALE)
    for line in text.split("\n"):
        for piece in _wrap(line, font, width - 2 * left) if line else [""]:
            if piece:
                draw.text((left, y), piece, fill=0, font=font)
            y += round(size * 1.5)
    return image


def _wrap(line: str, font: "object", width: int) -> list[str]:
    """`line` broken at spaces into pieces no wider than `width` pixels in `font`."""
    pieces: list[str] = []
    current = ""
    for word in line.split(" "):
        candidate = f"{current} {word}" if current else word
        if current and font.getlength(candidate) > width:  # type: ignore[attr-defined]
            pieces.append(current)
            current = word
        else:
            current = candidate
    pieces.append(current)
    return pieces


def _png(image: "object") -> bytes:
    buf = io.BytesIO()
    image.save(buf, format="PNG", optimize=False)  # type: ignore[attr-defined]
    return buf.getvalue()


def image_only_pdf(pages: list[str]) -> bytes:
    """A PDF whose pages show `pages` as images (text drawn with PIL at 150 dpi, ~14 pt), with no text layer."""
    pdf = _fpdf()
    for text in pages:
        pdf.add_page()
        pdf.image(io.BytesIO(_png(text_image(text))), x=0, y=0, w=PAGE_W, h=PAGE_H)
    return bytes(pdf.output())


GARBAGE_PAGE_TEXT = ("Cleaning the filter\nTurn the filter anticlockwise and lift it out.\n"
                     "Rinse it under running water.\nRefit the filter and turn it clockwise.")


def garbage_text_pdf() -> bytes:
    """One page whose text layer is glyph-id garbage while the page shows `GARBAGE_PAGE_TEXT` as an image.

    The garbage is written first and the image drawn over it, like a PDF whose fonts lost their
    ToUnicode maps: what a reader sees and what the text layer says disagree.
    """
    pdf = _fpdf()
    pdf.add_page()
    pdf.set_font("helvetica", "", 11)
    y = 60.0
    for start in range(0, len(GARBAGE_LAYER), 60):
        pdf.text(56, y, GARBAGE_LAYER[start:start + 60])
        y += 15.0
    pdf.image(io.BytesIO(_png(text_image(GARBAGE_PAGE_TEXT))), x=0, y=0, w=PAGE_W, h=PAGE_H)
    return bytes(pdf.output())


ENCRYPTED_PASSWORD = "secret"


def encrypted_pdf() -> bytes:
    """A text PDF encrypted with the user password `ENCRYPTED_PASSWORD` (RC4-128: pypdf does it without the
    optional `cryptography` package, which AES needs)."""
    from pypdf import PdfReader, PdfWriter

    writer = PdfWriter(clone_from=PdfReader(io.BytesIO(text_pdf(["A secret page."]))))
    writer.encrypt(user_password=ENCRYPTED_PASSWORD, owner_password="owner", algorithm="RC4-128")
    buf = io.BytesIO()
    writer.write(buf)
    return buf.getvalue()


def truncated_pdf() -> bytes:
    """The first 40% of a text PDF: a header, part of its objects, no cross-reference table, no trailer."""
    data = text_pdf(["First page of a manual.", "Second page."])
    return data[: len(data) * 2 // 5]


def _assemble(objects: list[bytes], root: int = 1) -> bytes:
    """A PDF file from numbered object bodies (object i+1 is objects[i]) with a correct xref table."""
    out = bytearray(b"%PDF-1.7\n%\xe2\xe3\xcf\xd3\n")
    offsets = []
    for number, body in enumerate(objects, start=1):
        offsets.append(len(out))
        out += b"%d 0 obj\n" % number + body + b"\nendobj\n"
    xref = len(out)
    out += b"xref\n0 %d\n0000000000 65535 f \n" % (len(objects) + 1)
    for offset in offsets:
        out += b"%010d 00000 n \n" % offset
    out += b"trailer\n<< /Size %d /Root %d 0 R >>\nstartxref\n%d\n%%%%EOF\n" % (len(objects) + 1, root, xref)
    return bytes(out)


def page_bomb_pdf(pages: int = 1_000_000) -> bytes:
    """A tiny PDF whose page tree claims `pages` pages: each /Pages node lists the node below it ten times.

    Only a few objects exist; a reader that walks the whole tree (or trusts /Count to size an array)
    does `pages` units of work.
    """
    levels = []
    count = 1
    while count < pages:
        count *= 10
        levels.append(count)
    # Objects: 1 catalog, 2 the page, 3 its content, then one /Pages node per level (leaf level first).
    objects = [b"", b"", b"<< /Length 0 >>\nstream\n\nendstream"]
    first_node = 4
    for depth, node_count in enumerate(levels):
        number = first_node + depth
        child = 2 if depth == 0 else number - 1
        parent = b" /Parent %d 0 R" % (number + 1) if depth + 1 < len(levels) else b""
        declared = pages if depth + 1 == len(levels) else node_count
        kids = b" ".join(b"%d 0 R" % child for _ in range(10))
        objects.append(b"<< /Type /Pages /Kids [%s] /Count %d%s >>" % (kids, declared, parent))
    root_pages = first_node + len(levels) - 1
    objects[0] = b"<< /Type /Catalog /Pages %d 0 R >>" % root_pages
    objects[1] = (b"<< /Type /Page /Parent %d 0 R /MediaBox [0 0 612 792] /Contents 3 0 R >>" % first_node)
    return _assemble(objects)


def _deflate_repeated(unit: bytes, total: int) -> bytes:
    """A zlib stream that inflates to `unit` repeated up to `total` bytes, built without compressing it all.

    After the first chunk fills the window, every further chunk of the same bytes compresses to the same
    output (back-references into an identical window), so that output is simply repeated.
    """
    chunk = (unit * (2**20 // len(unit) + 1))[: 2**20 - 2**20 % len(unit)]
    comp = zlib.compressobj(9)
    first = comp.compress(chunk) + comp.flush(zlib.Z_SYNC_FLUSH)
    second = comp.compress(chunk) + comp.flush(zlib.Z_SYNC_FLUSH)
    third = comp.compress(chunk) + comp.flush(zlib.Z_SYNC_FLUSH)
    if second != third:  # the repetition trick needs a stable block; fall back to compressing it all
        comp = zlib.compressobj(9)
        body = b"".join(comp.compress(chunk) for _ in range(total // len(chunk)))
        return body + comp.flush()
    n = max(total // len(chunk), 2)
    body = first + second * (n - 1)
    # Finish the stream properly: an empty final block and the Adler-32 of the whole inflated data.
    adler = 1
    one = zlib.adler32(chunk)
    for _ in range(n):
        adler = _adler_combine(adler, one, len(chunk))
    return body + b"\x03\x00" + struct.pack(">I", adler)


def _adler_combine(adler1: int, adler2: int, len2: int) -> int:
    """Adler-32 of A+B from adler32(A), adler32(B) and len(B) (the zlib combine formula)."""
    base = 65521
    rem = len2 % base
    sum1 = adler1 & 0xFFFF
    sum2 = (rem * sum1) % base
    sum1 += (adler2 & 0xFFFF) + base - 1
    sum2 += ((adler1 >> 16) & 0xFFFF) + ((adler2 >> 16) & 0xFFFF) + base - rem
    sum1 %= base
    sum2 %= base
    return (sum2 << 16) | sum1


def deflate_bomb_pdf(inflated_bytes: int = 2**30) -> bytes:
    """A one-page PDF whose FlateDecode content stream inflates to about `inflated_bytes` bytes of drawing
    operators (a short path, repeated), while the file stays around a thousandth of that size."""
    content = _deflate_repeated(b"1 1 m 2 2 l S\n", inflated_bytes)
    objects = [
        b"<< /Type /Catalog /Pages 2 0 R >>",
        b"<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
        b"<< /Type /Page /Parent 2 0 R /MediaBox [0 0 612 792] /Contents 4 0 R >>",
        b"<< /Length %d /Filter /FlateDecode >>\nstream\n" % len(content) + content + b"\nendstream",
    ]
    return _assemble(objects)


def huge_png(width: int = 40000, height: int = 40000) -> bytes:
    """A valid, small grayscale PNG whose header claims `width` x `height` pixels (all white).

    The IDAT holds only the first rows; a decoder that trusts the header allocates width*height bytes.
    """
    def chunk(kind: bytes, body: bytes) -> bytes:
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    rows = (b"\x00" + b"\xff" * width) * min(height, 16)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows, 9))
            + chunk(b"IEND", b""))
