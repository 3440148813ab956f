"""collect.html: titles, visible text, links with context, HTML manuals split into pages."""

from __future__ import annotations

import pytest

from mage_cli.collect.html import Link, links, manual_sections, page_text, title

PAGE = """<!doctype html><html><head><title>  Kelvor KX-2150
  dishwasher </title><style>p { color: red }</style><script>var x = "<p>not text</p>";</script></head>
<body><nav><a href="/">Home</a> <a href="/support">Support</a></nav>
<h1>Kelvor   KX-2150</h1>
<p>Quiet and <b>efficient</b>.<br>Thirteen place settings.</p>
<noscript>Enable JavaScript</noscript>
<h2>Downloads</h2>
<ul><li>Read the <a href="docs/manual.pdf#page=3">user manual</a> before use.</li>
<li><a href="https://cdn.example.com/brochure.pdf">Brochure</a></li>
<li><a href="mailto:help@example.com">Mail us</a> <a href="javascript:void(0)">menu</a>
<a href="ftp://example.com/x">ftp</a></li>
<li><a href="docs/manual.pdf">the manual again</a></li>
<li><a href="/img"><img src="i.png" alt="Product photo"></a></li></ul>
<div>Footer &amp; more</div></body></html>"""


def test_title_is_folded_and_falls_back_to_h1():
    assert title(PAGE) == "Kelvor KX-2150 dishwasher"
    assert title("<h1> Only  a heading </h1>") == "Only a heading"
    assert title("<p>nothing</p>") == ""


def test_page_text_is_one_line_per_block_without_script_style_nav_noscript():
    text = page_text(PAGE)
    lines = text.splitlines()
    assert lines[0] == "Kelvor KX-2150"
    assert "Quiet and efficient." in lines and "Thirteen place settings." in lines
    assert "Read the user manual before use." in lines
    assert "Footer & more" in lines
    for hidden in ("not text", "color", "Enable JavaScript", "Home", "dishwasher"):
        assert hidden not in text
    assert all(line == " ".join(line.split()) and line for line in lines)


def test_links_are_absolute_http_without_fragments_deduplicated_in_order():
    found = links(PAGE, "http://shop.example.com/kx-2150/")
    urls = [link.url for link in found]
    assert urls == ["http://shop.example.com/", "http://shop.example.com/support",
                    "http://shop.example.com/kx-2150/docs/manual.pdf", "https://cdn.example.com/brochure.pdf",
                    "http://shop.example.com/img"]
    manual = found[2]
    assert manual.text == "user manual"  # the first occurrence wins
    assert manual.context == "Downloads - Read the user manual before use."
    assert found[1].text == "Support"  # a link inside <nav> keeps its text
    assert found[4].text == "Product photo"  # an image link: the alt text
    with pytest.raises(AttributeError):
        manual.url = "x"  # frozen


def test_links_honour_base_and_cut_long_context():
    html = ("<base href='/files/'><p>" + "word " * 100 + "<a href='m.pdf'>manual</a></p>"
            "<a href='http://[bad'>broken</a>")
    (link,) = links(html, "http://example.com/a/b")
    assert link.url == "http://example.com/files/m.pdf"
    assert len(link.context) <= 200 and link.context.endswith("...")
    assert isinstance(link, Link)


def test_a_later_link_with_text_fills_one_without():
    html = "<a href='/m.pdf'><img src=x></a><a href='/m.pdf'>User manual</a>"
    assert [(l.url, l.text) for l in links(html, "http://e.com/")] == [("http://e.com/m.pdf", "User manual")]


def test_manual_sections_split_at_css_page_breaks():
    html = """<html><head><style>.page { page-break-after: always } /* comment */</style></head><body>
    <div class="page"><h1>Safety</h1><p>Read all instructions.</p></div>
    <div class="page"><h2>Cleaning</h2><p>Rinse the filter.</p></div>
    <div style="break-before: page"><p>Troubleshooting</p></div><div class="page"></div></body></html>"""
    assert manual_sections(html) == ["Safety\nRead all instructions.", "Cleaning\nRinse the filter.",
                                     "Troubleshooting"]


def test_manual_sections_inline_page_break_before():
    html = "<p>Cover</p><p style='page-break-before: always'>Page two</p><p style='page-break-before:auto'>same</p>"
    assert manual_sections(html) == ["Cover", "Page two\nsame"]


def test_manual_sections_fall_back_to_h1_h2_then_one_page():
    html = "<p>Intro</p><h1>Safety</h1><p>a</p><h3>sub</h3><h2>Use</h2><p>b</p><script>x</script>"
    assert manual_sections(html) == ["Intro", "Safety\na\nsub", "Use\nb"]
    assert manual_sections("<p>just text</p>") == ["just text"]
    assert manual_sections("<script>x</script>") == []
