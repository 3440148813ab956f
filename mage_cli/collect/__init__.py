"""`mage collect`: real manuals in (files, URL lists, an allowlisted crawl), page images and text out (text
layer with an OCR fallback), filters (page count, resolution, language, duplicates), page types, and the
document and page layers of a HAG draft per manual.

Modules, one job each: `model` (the records passed between stages), `sniff` (what a file is), `pdf`
(pypdfium2: render and text), `textlayer` (is a text layer real text), `ocr` (rapidocr), `images`
(photographed or scanned pages), `html` (HTML manuals and links), `fetch` (HTTP with an allowlist,
robots.txt, budgets and a content-hash store), `crawl` (the agent loop), `policy` (which links to follow
and which candidates to keep), `language`, `dedup`, `pagetype`, `draft` (the HAG draft), `manifest`
(the JSONL of kept and dropped), `pipeline` (one manual from bytes to its folder).
"""
