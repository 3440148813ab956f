"""The manual renderer: a HAG's manual as PDF, page texts and page images.

`render_manual(hag, out_dir)` writes `manual.pdf`, `pages/page-NN.txt` and `pages/page-NN.png`
for every page of `hag["pages"]`; `page_texts(hag)` returns the page texts without writing.
Output is deterministic: the same HAG gives byte-identical files.
"""

from __future__ import annotations

from mage_cli.library.manual.blocks import Page
from mage_cli.library.manual.draw import IMAGE_H, IMAGE_W
from mage_cli.library.manual.render import ManualFiles, WrittenFile, render_manual
from mage_cli.library.manual.text import build_pages, page_texts

__all__ = ["IMAGE_H", "IMAGE_W", "ManualFiles", "Page", "WrittenFile", "build_pages", "page_texts", "render_manual"]
