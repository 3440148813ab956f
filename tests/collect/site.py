"""A loopback web site for the crawler's tests: a ThreadingHTTPServer on 127.0.0.1 (port 0) in a daemon
thread, serving a dict of routes that tests extend, and `default_site()`: a made-up appliance maker's site
with one product's manuals, decoys and every bad case the fetcher must survive.

The product is the generated library's dishwasher 0 (its brand and model are whatever the library prints
on the manual's cover: `MODEL`, read from `build_instance("dishwasher", 0)["document"]`).
"""

from __future__ import annotations

import functools
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

from fpdf import FPDF


@dataclass
class Route:
    """One answer: status, headers, body; `delay_s` before the status line (a slow server);
    `length=False` sends no Content-Length (the body ends when the connection closes)."""

    status: int = 200
    headers: dict[str, str] = field(default_factory=dict)
    body: bytes = b""
    delay_s: float = 0.0
    length: bool = True


@dataclass(frozen=True)
class Request:
    """A request the site received."""

    method: str
    path: str
    headers: dict[str, str]
    body: bytes


class _Handler(BaseHTTPRequestHandler):
    server: "_Server"

    def log_message(self, format: str, *args: Any) -> None:  # quiet: tests read site.requests instead
        pass

    def _answer(self, method: str) -> None:
        size = int(self.headers.get("Content-Length") or 0)
        body = self.rfile.read(size) if size else b""
        site = self.server.site
        with site.lock:
            site.requests.append(Request(method, self.path, dict(self.headers.items()), body))
            route = site.routes.get(self.path) or site.routes.get(self.path.split("?", 1)[0])
        route = route or Route(404, {"Content-Type": "text/html"}, b"<html><body>Not found</body></html>")
        try:
            if route.delay_s:
                time.sleep(route.delay_s)
            self.send_response(route.status)
            for name, value in route.headers.items():
                self.send_header(name, value)
            if route.length:
                self.send_header("Content-Length", str(len(route.body)))
            self.end_headers()
            if method != "HEAD":
                self.wfile.write(route.body)
        except (BrokenPipeError, ConnectionResetError):  # the client gave up (a timeout test)
            pass

    def do_GET(self) -> None:  # noqa: N802 (the stdlib's naming)
        self._answer("GET")

    def do_POST(self) -> None:  # noqa: N802
        self._answer("POST")

    def do_HEAD(self) -> None:  # noqa: N802
        self._answer("HEAD")


class _Server(ThreadingHTTPServer):
    daemon_threads = True
    site: "FixtureSite"


class FixtureSite:
    """`with FixtureSite() as site:` a server on 127.0.0.1; `site.add(path, ...)`, `site.url(path)`,
    `site.requests` (what it was asked, in order), `site.paths()` (the GET paths)."""

    def __init__(self, routes: dict[str, Route] | None = None) -> None:
        self.routes: dict[str, Route] = dict(routes or {})
        self.requests: list[Request] = []
        self.lock = threading.Lock()
        self._server = _Server(("127.0.0.1", 0), _Handler)
        self._server.site = self
        self.port = self._server.server_address[1]
        self.host = f"127.0.0.1:{self.port}"
        self._thread: threading.Thread | None = None

    def url(self, path: str = "/", host: str | None = None) -> str:
        """The absolute URL of `path` on this site (or under another name, e.g. host="localhost")."""
        return f"http://{host or '127.0.0.1'}:{self.port}{path}"

    def add(self, path: str, status: int = 200, headers: dict[str, str] | None = None, body: bytes | str = b"",
            delay_s: float = 0.0, length: bool = True) -> Route:
        """Serve `path` (exact, or without its query) with this answer."""
        data = body.encode("utf-8") if isinstance(body, str) else body
        route = Route(status, dict(headers or {}), data, delay_s, length)
        with self.lock:
            self.routes[path] = route
        return route

    def page(self, path: str, html: str) -> Route:
        """Serve an HTML page."""
        return self.add(path, 200, {"Content-Type": "text/html; charset=utf-8"}, html)

    def pdf(self, path: str, data: bytes, **headers: str) -> Route:
        """Serve a PDF (extra headers by keyword, `_` for `-`)."""
        return self.add(path, 200, {"Content-Type": "application/pdf",
                                    **{k.replace("_", "-"): v for k, v in headers.items()}}, data)

    def redirect(self, path: str, location: str, status: int = 302) -> Route:
        """Redirect `path` to `location`."""
        return self.add(path, status, {"Location": location})

    def paths(self) -> list[str]:
        """The paths of the GET requests received, in order."""
        with self.lock:
            return [r.path for r in self.requests if r.method == "GET"]

    def clear_log(self) -> None:
        """Forget the requests received so far."""
        with self.lock:
            self.requests.clear()

    def __enter__(self) -> FixtureSite:
        self._thread = threading.Thread(target=self._server.serve_forever, kwargs={"poll_interval": 0.05},
                                        daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._server.shutdown()
        self._server.server_close()


# ---------------------------------------------------------------------------------------------------------------------
# Documents


@functools.lru_cache(maxsize=None)
def library_manual(category: str, index: int) -> tuple[bytes, dict[str, Any]]:
    """A generated manual PDF and its document record (brand, model, page_count)."""
    from mage_cli.library.manual import build_pages
    from mage_cli.library.manual.pdf import manual_pdf
    from mage_cli.library.variants import build_instance

    hag = build_instance(category, index)
    return manual_pdf(build_pages(hag), hag), dict(hag["document"])


def small_pdf(pages: list[list[str]]) -> bytes:
    """A PDF made with fpdf2, one list of lines per page."""
    pdf = FPDF()
    pdf.set_font("helvetica", size=12)
    for lines in pages:
        pdf.add_page()
        for line in lines:
            pdf.multi_cell(0, 7, line, new_x="LMARGIN", new_y="NEXT")
    return bytes(pdf.output())


def product() -> dict[str, Any]:
    """The default site's product: the generated dishwasher 0's document record."""
    return library_manual("dishwasher", 0)[1]


def other_product() -> dict[str, Any]:
    """The other product whose manual the support page links to (a decoy)."""
    return library_manual("dishwasher", 1)[1]


def user_manual() -> bytes:
    """The product's user manual (the library's generated PDF)."""
    return library_manual("dishwasher", 0)[0]


def other_manual() -> bytes:
    """Another product's manual (dishwasher 1)."""
    return library_manual("dishwasher", 1)[0]


@functools.lru_cache(maxsize=None)
def quick_start() -> bytes:
    """A two-page quick-start guide for the product."""
    brand, model = product()["brand"], product()["model"]
    return small_pdf([
        [f"Quick start guide - {brand} {model} dishwasher",
         "Read the safety instructions in the user manual before using the appliance.",
         "1. Open the door and pull out the lower rack.",
         "2. Load the dishes with the soiled sides facing the spray arms.",
         "3. Fill the detergent dispenser and close the lid.",
         "4. Close the door, press the on/off button and choose a programme."],
        ["Cleaning and care",
         "Clean the filter once a week: turn it anticlockwise and rinse it under running water.",
         "Troubleshooting",
         "The appliance does not start: check that the door is closed and the plug is in the socket.",
         f"{brand} {model} - quick start guide, page 2"],
    ])


@functools.lru_cache(maxsize=None)
def spec_sheet() -> bytes:
    """A one-page product specification sheet (a decoy)."""
    brand, model = product()["brand"], product()["model"]
    return small_pdf([[f"{brand} {model} - Product specification sheet",
                       "Dimensions (H x W x D): 850 x 600 x 570 mm", "Capacity: 13 place settings",
                       "Energy class: D", "Noise: 44 dB(A)", "Annual water consumption: 2660 l",
                       "Colour: stainless steel"]])


@functools.lru_cache(maxsize=None)
def brochure() -> bytes:
    """A two-page marketing brochure for the maker's range (a decoy)."""
    brand, model = product()["brand"], product()["model"]
    return small_pdf([
        [f"{brand} dishwashers - brochure 2024", "Discover the range: quiet, efficient, beautifully designed.",
         f"Meet the {model}: spotless results every time.", "Visit your dealer today."],
        ["Why choose us?", "Award-winning design. Five-year guarantee on the motor.",
         "Ask in store about our finance offers."],
    ])


def _page(title: str, body: str) -> str:
    return (f"<!doctype html><html><head><meta charset='utf-8'><title>{title}</title></head><body>"
            "<nav><a href='/'>Home</a> <a href='/products'>Products</a> <a href='/login'>Log in</a> "
            "<a href='/cart'>Cart</a> <a href='/careers'>Careers</a> <a href='/press'>Press</a> "
            "<a href='/de/'>Deutsch</a> <a href='/fr/'>Français</a></nav>"
            f"<main>{body}</main><footer><p>&copy; 2024</p></footer></body></html>")


# What each bad case on the default site is, by path, and the reason the crawl reports for it.
BAD_CASES: dict[str, str] = {
    "/go/mirror": "off_allowlist",
    "/private/service-manual.pdf": "robots_disallowed",
    "/docs/full-manual.pdf": "too_large",
    "/docs/streamed-manual.pdf": "too_large",
    "/docs/care-instructions.pdf": "not a PDF: HTML",
    "/docs/old-manual.pdf": "http_404",
    "/archive/manuals": "http_500",
    "/docs/installation.pdf": "timeout",
    "/go/latest": "redirect_loop",
    "/go/hop0": "too_many_redirects",
    "/docs/addendum.pdf": "empty",
}
OVERSIZED = 300 * 1024  # bytes of the oversized files; the tests' cap is 256 KiB


def default_site() -> FixtureSite:
    """The maker's site: a product page, its support page with the manuals, decoys and bad cases (not
    started: use it in a `with`)."""
    site = FixtureSite()
    brand, model = product()["brand"], product()["model"]
    other = other_product()["model"]
    slug = model.lower()
    site.add("/robots.txt", 200, {"Content-Type": "text/plain"},
             "User-agent: *\nDisallow: /private/\n\nUser-agent: BadBot\nDisallow: /\n")
    site.page("/", _page(f"{brand} {model} dishwasher | {brand} home appliances",
                         f"<h1>{brand} {model} dishwasher</h1>"
                         "<p>Thirteen place settings, quiet running and a half-load option.</p>"
                         f"<p><a href='/support/{slug}'>Support &amp; downloads</a></p>"
                         "<p>See the whole <a href='/docs/range.pdf'>dishwasher range (PDF)</a>.</p>"))
    site.page(f"/support/{slug}", _page(
        f"Support for the {model} | {brand}",
        f"<h1>Support: {brand} {model}</h1>"
        "<h2>Manuals and documents</h2><ul>"
        f"<li><a href='/docs/{model}-user-manual.pdf'>User manual {model} (PDF)</a></li>"
        f"<li><a href='/docs/{slug}-quick-start.pdf'>Quick start guide (PDF)</a></li>"
        f"<li><a href='/docs/{slug}-technical.pdf'>Technical documentation (PDF)</a></li>"
        f"<li><a href='/docs/{slug}-energy-label.pdf'>Energy label (PDF)</a></li>"
        f"<li><a href='/docs/{other}-manual.pdf'>User manual {other} (PDF)</a></li>"
        "<li><a href='/private/service-manual.pdf'>Service manual (PDF)</a></li></ul>"
        "<h2>More downloads</h2><ul>"
        "<li><a href='/download?id=7'>Download instructions (PDF)</a></li>"
        "<li><a href='/download?id=8'>Printable guide (PDF)</a></li>"
        "<li><a href='/go/mirror'>Manual download mirror</a></li>"
        "<li><a href='/docs/full-manual.pdf'>Full manual, print quality (PDF)</a></li>"
        "<li><a href='/docs/streamed-manual.pdf'>Manual, streamed (PDF)</a></li>"
        "<li><a href='/docs/care-instructions.pdf'>Care instructions (PDF)</a></li>"
        "<li><a href='/docs/old-manual.pdf'>Old manual (PDF)</a></li>"
        "<li><a href='/archive/manuals'>Manual archive</a></li>"
        "<li><a href='/docs/installation.pdf'>Installation instructions (PDF)</a></li>"
        "<li><a href='/go/latest'>Latest manual</a></li>"
        "<li><a href='/go/hop0'>Manual (redirect chain)</a></li>"
        "<li><a href='/docs/addendum.pdf'>Manual addendum (PDF)</a></li></ul>"))
    site.pdf(f"/docs/{model}-user-manual.pdf", user_manual())
    site.pdf(f"/docs/{slug}-quick-start.pdf", quick_start())
    site.pdf(f"/docs/{slug}-technical.pdf", spec_sheet())
    site.pdf(f"/docs/{slug}-energy-label.pdf", small_pdf([["Energy label", "Class D"]]))
    site.pdf(f"/docs/{other}-manual.pdf", other_manual())
    site.pdf("/docs/range.pdf", brochure())
    site.pdf("/private/service-manual.pdf", user_manual())
    # copies of the two manuals under hostile Content-Disposition names: dropped as duplicates
    site.pdf("/download", user_manual(), Content_Disposition='attachment; filename="../../etc/passwd.pdf"')
    site.add("/download?id=8", 200, {"Content-Type": "application/pdf",
                                     "Content-Disposition": "attachment; filename=\"/abs/evil.pdf\""}, quick_start())
    site.redirect("/go/mirror", site.url(f"/docs/{model}-user-manual.pdf", host="localhost"))
    site.pdf("/docs/full-manual.pdf", b"%PDF-1.4\n" + b"0" * OVERSIZED)
    site.add("/docs/streamed-manual.pdf", 200, {"Content-Type": "application/pdf"},
             b"%PDF-1.4\n" + b"0" * OVERSIZED, length=False)
    site.page("/docs/care-instructions.pdf", "<html><head><title>Care</title></head><body>"
                                             "<p>Please log in to download.</p></body></html>")
    site.add("/archive/manuals", 500, {"Content-Type": "text/plain"}, "internal error")
    site.add("/docs/installation.pdf", 200, {"Content-Type": "application/pdf"}, user_manual(), delay_s=2.0)
    site.redirect("/go/latest", "/go/latest-b")
    site.redirect("/go/latest-b", "/go/latest")
    for hop in range(8):
        site.redirect(f"/go/hop{hop}", f"/go/hop{hop + 1}")
    site.pdf("/docs/addendum.pdf", b"")
    return site
