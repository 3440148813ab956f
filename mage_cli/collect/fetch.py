"""HTTP for `mage collect`: an allowlist checked on every redirect hop, robots.txt, a per-host rate limit,
a byte cap, retries with backoff, safe file names, and a content-hash store so that a rerun downloads
nothing it already has.

Every failure is a CollectError whose `reason` is a manifest code: `off_allowlist`, `robots_disallowed`,
`redirect_loop`, `too_many_redirects`, `too_large`, `timeout`, `connection_error`, `bad_url`, `http_<status>`.
"""

from __future__ import annotations

import email.utils
import hashlib
import json
import os
import re
import tempfile
import time
import unicodedata
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterator
from urllib.parse import unquote, urldefrag, urljoin, urlsplit
from urllib.robotparser import RobotFileParser

import httpx

from mage_cli import __version__
from mage_cli.errors import CollectError

# where a site operator reads who is crawling (robots.txt groups match the "mage-collect" token)
PROJECT_URL = "https://github.com/mage-manuals/mage"
USER_AGENT = f"mage-collect/{__version__} (+{PROJECT_URL})"
REDIRECT_STATUSES = frozenset({301, 302, 303, 307, 308})
RETRY_AFTER_CAP = 60.0  # seconds: a server asking for a longer pause is treated as failing for now
ROBOTS_MAX_BYTES = 512 * 1024  # RFC 9309 asks crawlers to parse at least 500 KiB; the rest is ignored
FILENAME_MAX_CHARS = 120

# Media type -> extensions it may carry (the first is the one added when a name has none of them).
EXTENSIONS: dict[str, tuple[str, ...]] = {
    "application/pdf": ("pdf",),
    "text/html": ("html", "htm"),
    "application/xhtml+xml": ("xhtml", "html", "htm"),
    "text/plain": ("txt", "text"),
    "image/png": ("png",),
    "image/jpeg": ("jpg", "jpeg"),
    "image/tiff": ("tif", "tiff"),
    "image/webp": ("webp",),
    "application/json": ("json",),
    "application/xml": ("xml",),
    "text/xml": ("xml",),
    "application/zip": ("zip",),
}
# Extensions that name the server's script, not the file it sends ("download.php" serving a PDF).
SCRIPT_EXTENSIONS = frozenset({"php", "asp", "aspx", "jsp", "cgi", "pl", "do", "action", "cfm"})
# Names Windows refuses as files whatever their extension.
_RESERVED = frozenset({"con", "prn", "aux", "nul", *(f"com{i}" for i in range(1, 10)),
                       *(f"lpt{i}" for i in range(1, 10))})
_UNSAFE_CHARS = re.compile(r'[<>:"/\\|?*]')


@dataclass(frozen=True)
class FetchConfig:
    """How the fetcher may talk to the web.

    `allow`: hosts that may be fetched; an entry matches the host and its subdomains on any port, a
    `host:port` entry only that port. `timeout` bounds connecting and each read (seconds). `retries`
    extra attempts after a timeout, connection error, 429 or 5xx, waiting `backoff * 2**attempt` seconds.
    `host_interval`: minimum seconds between two requests to one host.
    """

    allow: tuple[str, ...]
    max_bytes: int = 64 * 2**20
    timeout: float = 20.0
    retries: int = 2
    backoff: float = 1.0
    host_interval: float = 1.0
    max_redirects: int = 5
    user_agent: str = USER_AGENT
    respect_robots: bool = True


@dataclass(frozen=True)
class Fetched:
    """A successful download: the URL asked for, the URL that answered, the body and its hash.
    `content_type` is the Content-Type header as sent (None when absent); `filename` is safe to write."""

    url: str
    final_url: str
    status: int
    content_type: str | None
    filename: str
    data: bytes
    sha256: str


# ---------------------------------------------------------------------------------------------------------------------
# Safe file names


def _split_params(header: str) -> list[tuple[str, str]]:
    """`a; k1=v1; k2="v;2"` -> [(k1, v1), (k2, v;2)], honouring quoted strings and backslash escapes."""
    params: list[tuple[str, str]] = []
    pieces: list[str] = []
    current: list[str] = []
    quoted, index = False, 0
    while index < len(header):
        char = header[index]
        # a backslash escapes only a quote or a backslash: servers send Windows paths ("C:\\x\\y.pdf")
        # unescaped, and their folders must still be recognised as folders
        if quoted and char == "\\" and header[index + 1: index + 2] in ('"', "\\"):
            current.append(header[index + 1])
            index += 2
            continue
        if char == '"':
            quoted = not quoted
        elif char == ";" and not quoted:
            pieces.append("".join(current))
            current = []
        else:
            current.append(char)
        index += 1
    pieces.append("".join(current))
    for piece in pieces[1:]:
        key, sep, value = piece.partition("=")
        if sep:
            params.append((key.strip().lower(), value.strip()))
    return params


def content_disposition_filename(header: str | None) -> str | None:
    """The file name a Content-Disposition header proposes: `filename*` (RFC 5987, percent-encoded with a
    charset) wins over `filename` (RFC 6266 §4.3); None when there is none. Not yet made safe."""
    if not header:
        return None
    plain: str | None = None
    for key, value in _split_params(header):
        if key == "filename*":
            charset, _, rest = value.partition("'")
            _, _, encoded = rest.partition("'")
            try:
                return unquote(encoded, encoding=charset or "utf-8", errors="replace")
            except LookupError:  # an unknown charset: the bytes as UTF-8 is the best guess
                return unquote(encoded, errors="replace")
        if key == "filename" and plain is None:
            plain = value
    return plain


def _media_type(content_type: str | None) -> str:
    return (content_type or "").split(";")[0].strip().lower()


def _clean(name: str) -> str:
    """The last path component of `name` with control and reserved characters replaced, dots and spaces
    trimmed at the ends (a leading dot would hide the file, trailing ones vanish on Windows)."""
    name = unicodedata.normalize("NFC", name).replace("\\", "/")
    name = name.rsplit("/", 1)[-1]
    name = re.sub(r"^[A-Za-z]:", "", name)  # a drive letter ("C:evil.pdf")
    name = "".join("_" if unicodedata.category(c) in ("Cc", "Cf", "Zl", "Zp") else c for c in name)
    name = _UNSAFE_CHARS.sub("_", name)
    name = name.strip(" .")
    return "" if set(name) <= {"_", "."} else name


def safe_filename(name: str | None, url: str, content_type: str | None, data_sha256: str) -> str:
    """A file name safe to write inside a folder: from `name` (a Content-Disposition header value or a bare
    name), else the URL's last path segment; no folders, `..`, absolute paths, drive letters, control
    characters or leading dots; at most FILENAME_MAX_CHARS; an extension that fits `content_type`; falls
    back to `<sha256[:12]>.<ext>`."""
    proposed = None
    if name:
        looks_like_header = ";" in name or name.strip().lower().startswith(("attachment", "inline", "form-data"))
        proposed = content_disposition_filename(name) if looks_like_header else name
    candidates = [proposed] if proposed else []
    try:
        candidates.append(unquote(urlsplit(url).path.rsplit("/", 1)[-1]))
    except ValueError:
        pass
    media = _media_type(content_type)
    wanted = EXTENSIONS.get(media, ())
    for candidate in candidates:
        cleaned = _clean(candidate or "")
        if not cleaned:
            continue
        stem, dot, ext = cleaned.rpartition(".")
        if not dot or not re.fullmatch(r"[A-Za-z0-9]{1,8}", ext):
            stem, ext = cleaned, ""
        if wanted and ext.lower() not in wanted:
            if ext.lower() in SCRIPT_EXTENSIONS:
                ext = ""
            stem, ext = (f"{stem}.{ext}" if ext else stem), wanted[0]
        stem = stem.strip(" .")
        if not stem:
            continue
        if stem.split(".")[0].lower() in _RESERVED:
            stem = "_" + stem
        room = FILENAME_MAX_CHARS - (len(ext) + 1 if ext else 0)
        stem = stem[:room].rstrip(" .")
        return f"{stem}.{ext}" if ext else stem
    return f"{data_sha256[:12]}.{wanted[0] if wanted else 'bin'}"


# ---------------------------------------------------------------------------------------------------------------------
# The content store


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


class ContentStore:
    """Downloaded bodies by sha256 under `folder/blobs/`, and `folder/index.jsonl`: one line per fetch,
    `{"url", "sha256", "final_url", "content_type", "filename", "status"}`; the last line for a URL wins.

    Blobs are written to a temporary file and renamed into place, so a blob is whole or absent; index lines
    are flushed one by one, so a kill leaves at most a torn last line, which loading ignores."""

    INDEX = "index.jsonl"

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)
        self.blobs = self.folder / "blobs"
        self.blobs.mkdir(parents=True, exist_ok=True)
        self.index_path = self.folder / self.INDEX
        self._index: dict[str, dict[str, Any]] = {}
        self.ignored_lines = 0
        self._load()

    def _load(self) -> None:
        if not self.index_path.exists():
            return
        with self.index_path.open("rb") as handle:
            for raw in handle:
                try:
                    record = json.loads(raw.decode("utf-8"))
                except (UnicodeDecodeError, ValueError):
                    self.ignored_lines += 1  # a torn line from a killed run
                    continue
                if isinstance(record, dict) and isinstance(record.get("url"), str) \
                        and isinstance(record.get("sha256"), str):
                    self._index[record["url"]] = record
                else:
                    self.ignored_lines += 1

    def blob_path(self, sha256: str) -> Path:
        """Where the blob with this hash lives (whether or not it is there)."""
        if not re.fullmatch(r"[0-9a-f]{64}", sha256):
            raise ValueError(f"not a sha256 hex digest: {sha256!r}")
        return self.blobs / sha256[:2] / sha256

    def has(self, sha256: str) -> bool:
        """Whether a blob with this hash is stored."""
        try:
            return self.blob_path(sha256).is_file()
        except ValueError:
            return False

    def read(self, sha256: str) -> bytes:
        """The stored blob's bytes (FileNotFoundError when absent)."""
        return self.blob_path(sha256).read_bytes()

    def urls(self) -> list[str]:
        """The URLs the index holds, in the order first recorded."""
        return list(self._index)

    def put(self, fetched: Fetched) -> None:
        """Store a download: its blob (once per hash) and an index line for its URL."""
        path = self.blob_path(fetched.sha256)
        if not self._intact(path, fetched.sha256):
            path.parent.mkdir(parents=True, exist_ok=True)
            handle, temp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
            try:
                with os.fdopen(handle, "wb") as out:
                    out.write(fetched.data)
                    out.flush()
                    os.fsync(out.fileno())
                os.replace(temp, path)
            except BaseException:
                Path(temp).unlink(missing_ok=True)
                raise
        record = {"url": fetched.url, "sha256": fetched.sha256, "final_url": fetched.final_url,
                  "content_type": fetched.content_type, "filename": fetched.filename, "status": fetched.status}
        line = json.dumps(record, ensure_ascii=False, sort_keys=True) + "\n"
        with self.index_path.open("ab") as out:
            # a torn last line (no newline) must not swallow the next record
            if out.tell() > 0 and not self._ends_with_newline():
                out.write(b"\n")
            out.write(line.encode("utf-8"))
            out.flush()
        self._index[fetched.url] = record

    @staticmethod
    def _intact(path: Path, sha256: str) -> bool:
        try:
            return _sha256(path.read_bytes()) == sha256
        except OSError:
            return False

    def _ends_with_newline(self) -> bool:
        with self.index_path.open("rb") as handle:
            handle.seek(-1, os.SEEK_END)
            return handle.read(1) == b"\n"

    def get(self, url: str) -> Fetched | None:
        """The stored download of `url`, or None (not stored, blob missing or not matching its hash)."""
        record = self._index.get(url)
        if record is None:
            return None
        try:
            data = self.read(record["sha256"])
        except (OSError, ValueError):
            return None
        if _sha256(data) != record["sha256"]:
            return None
        return Fetched(url=url, final_url=str(record.get("final_url") or url), status=int(record.get("status") or 200),
                       content_type=record.get("content_type"), filename=str(record.get("filename") or ""),
                       data=data, sha256=record["sha256"])


# ---------------------------------------------------------------------------------------------------------------------
# The fetcher


def _host_key(url: str) -> str:
    """`host:port` of a URL (lowercase, default port filled in): the unit of rate limiting and robots."""
    parts = urlsplit(url)
    port = parts.port or (443 if parts.scheme == "https" else 80)
    host = (parts.hostname or "").rstrip(".")
    return f"[{host}]:{port}" if ":" in host else f"{host}:{port}"


def _retry_after(value: str | None) -> float | None:
    """Seconds a Retry-After header asks for (delta-seconds or an HTTP date), None when unreadable."""
    if not value:
        return None
    value = value.strip()
    if value.isdigit():
        return float(value)
    try:
        when = email.utils.parsedate_to_datetime(value)
    except (TypeError, ValueError):
        return None
    return max(0.0, when.timestamp() - time.time())


@dataclass
class _Response:
    url: str
    status: int
    headers: httpx.Headers
    data: bytes


class Fetcher:
    """GET with every safety check of `config`; `store` (optional) answers URLs already downloaded.

    `clock` and `sleep` drive the per-host rate limit and the retry backoff (tests pass fakes).
    `network_requests` counts HTTP requests sent (robots.txt, redirects and retries included)."""

    def __init__(self, config: FetchConfig, *, store: ContentStore | None = None,
                 clock: Callable[[], float] = time.monotonic, sleep: Callable[[float], None] = time.sleep) -> None:
        self.config = config
        self.store = store
        self.clock = clock
        self.sleep = sleep
        self.network_requests = 0
        try:
            self._allow = [self._parse_entry(entry) for entry in config.allow]
        except ValueError as err:
            raise CollectError(f"allowlist entry not a host or host:port ({err})", reason="bad_config",
                               fix="write entries like example.com or 127.0.0.1:8080") from None
        self._last_request: dict[str, float] = {}
        self._robots: dict[str, RobotFileParser | None] = {}
        self._robots_why: dict[str, str] = {}
        # environment proxies and .netrc credentials are not applied: requests go exactly where the
        # allowlist says, and no stored password is ever sent to a crawled host
        self._client = httpx.Client(follow_redirects=False, trust_env=False,
                                    timeout=httpx.Timeout(config.timeout),
                                    headers={"User-Agent": config.user_agent})

    def close(self) -> None:
        """Close the connection pool."""
        self._client.close()

    def __enter__(self) -> Fetcher:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- checks ----------------------------------------------------------------------------------------------------

    @staticmethod
    def _parse_entry(entry: str) -> tuple[str, int | None]:
        text = entry.strip().lower()
        text = re.sub(r"^[a-z][a-z0-9+.-]*://", "", text).split("/", 1)[0]
        parts = urlsplit("//" + text)
        return (parts.hostname or "").rstrip("."), parts.port

    def allowed(self, url: str) -> bool:
        """Whether `url`'s host (and port) is on the allowlist."""
        try:
            parts = urlsplit(url)
            host, port = (parts.hostname or "").rstrip("."), parts.port
        except ValueError:
            return False
        if not host:
            return False
        port = port or (443 if parts.scheme == "https" else 80)
        for entry_host, entry_port in self._allow:
            if entry_port is not None and entry_port != port:
                continue
            if host == entry_host or host.endswith("." + entry_host):
                return True
        return False

    def _check_url(self, url: str, asked: str) -> None:
        try:
            parts = urlsplit(url)
            ok = parts.scheme in ("http", "https") and bool(parts.hostname)
        except ValueError:
            ok = False
        if not ok:
            raise CollectError(f"{url} is not an http(s) URL", reason="bad_url",
                               fix="give an absolute http:// or https:// URL")
        if not self.allowed(url):
            via = "" if url == asked else f" (redirected from {asked})"
            raise CollectError(f"{url}{via} is on a host off the allowlist", reason="off_allowlist",
                               fix=f"add {urlsplit(url).hostname} to the allowlist if it is to be crawled")

    def _robots_for(self, url: str) -> tuple[RobotFileParser | None, str]:
        """The parsed robots.txt of `url`'s host (fetched once), or None with why everything is disallowed."""
        parts = urlsplit(url)
        key = f"{parts.scheme}://{_host_key(url)}"
        if key not in self._robots:
            robots_url = f"{parts.scheme}://{parts.netloc}/robots.txt"
            try:
                response = self._follow(robots_url, robots=False, cap=ROBOTS_MAX_BYTES, truncate=True)
                status, body = response.status, response.data
            except CollectError as err:
                if err.reason.startswith("http_4") and err.reason != "http_429":
                    status, body = 404, b""
                else:
                    # RFC 9309 §2.3.1.3-4: an unreachable robots.txt or a server error means complete
                    # disallow (the site may be overloaded, or hiding its rules by accident); a crawler
                    # must not read that as permission
                    self._robots[key] = None
                    self._robots_why[key] = f"{robots_url} could not be read ({err.reason})"
                    return None, self._robots_why[key]
            parser = RobotFileParser(robots_url)
            if status >= 400:
                parser.allow_all = True  # 4xx: "unavailable", RFC 9309 §2.3.1.3: no rules at all
            else:
                parser.parse(body.decode("utf-8", "replace").splitlines())
            self._robots[key] = parser
        parser = self._robots[key]
        return parser, self._robots_why.get(key, "")

    def _check_robots(self, url: str, asked: str) -> None:
        if not self.config.respect_robots:
            return
        parser, why = self._robots_for(url)
        if parser is None:
            raise CollectError(f"{url} not fetched: {why}, so robots rules count as disallowing all",
                               reason="robots_disallowed",
                               fix="retry later, or leave the host out")
        if not parser.can_fetch(self.config.user_agent, url):
            via = "" if url == asked else f" (redirected from {asked})"
            raise CollectError(f"{url}{via} is disallowed by robots.txt", reason="robots_disallowed",
                               fix="leave it out: the site asks crawlers not to fetch it")

    # -- requests --------------------------------------------------------------------------------------------------

    def _wait_turn(self, url: str) -> None:
        """Sleep until `host_interval` has passed since the last request to this host."""
        key = _host_key(url)
        last = self._last_request.get(key)
        if last is not None:
            wait = self.config.host_interval - (self.clock() - last)
            if wait > 0:
                self.sleep(wait)
        self._last_request[key] = self.clock()

    def _once(self, url: str, cap: int, truncate: bool) -> _Response:
        """One GET; the body is read only for a final (non-redirect, non-error) answer, up to `cap` bytes."""
        with self._client.stream("GET", url) as response:
            status = response.status_code
            if status in REDIRECT_STATUSES or status >= 400:
                return _Response(url, status, response.headers, b"")
            length = response.headers.get("Content-Length", "")
            if length.strip().isdigit() and int(length) > cap and not truncate:
                raise CollectError(f"{url} is {int(length)} bytes, over the {cap}-byte cap", reason="too_large", fix="raise max_bytes if this file is wanted")
            chunks: list[bytes] = []
            size = 0
            # iter_bytes yields decoded bytes, so a small gzip bomb is capped at its unpacked size
            for chunk in response.iter_bytes():
                size += len(chunk)
                if size > cap:
                    if truncate:
                        chunks.append(chunk[: len(chunk) - (size - cap)])
                        break
                    raise CollectError(f"{url} sent more than the {cap}-byte cap", reason="too_large", fix="raise max_bytes if this file is wanted")
                chunks.append(chunk)
            return _Response(url, status, response.headers, b"".join(chunks))

    def _attempts(self, url: str, cap: int, truncate: bool) -> _Response:
        """`_once` with retries on timeouts, connection errors, 429 and 5xx; the last failure raised."""
        last_error: CollectError | None = None
        for attempt in range(self.config.retries + 1):
            delay = self.config.backoff * 2 ** attempt
            self._wait_turn(url)
            self.network_requests += 1
            try:
                response = self._once(url, cap, truncate)
            except httpx.TimeoutException:
                last_error = CollectError(f"{url} timed out after {self.config.timeout:g} s "
                                          f"({attempt + 1} attempt(s))", reason="timeout",
                                          fix="retry later or raise the timeout")
            except httpx.InvalidURL as err:
                raise CollectError(f"{url} is not a valid URL ({err})", reason="bad_url",
                                   fix="give an absolute http:// or https:// URL") from None
            except (httpx.RequestError, OSError) as err:
                last_error = CollectError(f"{url} could not be reached ({type(err).__name__}: "
                                          f"{' '.join(str(err).split()) or 'no detail'}; {attempt + 1} attempt(s))",
                                          reason="connection_error",
                                          fix="check the host name and that the site is up")
            else:
                status = response.status
                if status != 429 and status < 500:
                    return response
                last_error = CollectError(f"{url} answered HTTP {status} ({attempt + 1} attempt(s))",
                                          reason=f"http_{status}",
                                          fix="retry later: the server is failing or rate-limiting")
                if status == 429:
                    asked_for = _retry_after(response.headers.get("Retry-After"))
                    if asked_for is not None:
                        if asked_for > RETRY_AFTER_CAP:
                            break  # waiting that long is not worth holding the crawl; give up on it
                        delay = max(delay, asked_for)
            if attempt < self.config.retries:
                self.sleep(delay)
        assert last_error is not None
        raise last_error

    def _follow(self, url: str, *, robots: bool, cap: int | None = None, truncate: bool = False) -> _Response:
        """GET `url`, following redirects by hand so that each hop is checked (allowlist, robots)."""
        cap = self.config.max_bytes if cap is None else cap
        seen = {url}
        current = url
        for hop in range(self.config.max_redirects + 1):
            self._check_url(current, url)
            if robots:
                self._check_robots(current, url)
            response = self._attempts(current, cap, truncate)
            if response.status in REDIRECT_STATUSES:
                location = response.headers.get("Location", "").strip()
                if not location:
                    raise CollectError(f"{current} answered HTTP {response.status} without a Location",
                                       reason=f"http_{response.status}",
                                       fix="report the broken redirect to the site, or leave the URL out")
                target = urldefrag(urljoin(current, location)).url
                if target in seen:
                    raise CollectError(f"{url} redirects in a loop (back to {target})", reason="redirect_loop", fix="leave the URL out: the site's redirects go round in circles")
                seen.add(target)
                current = target
                continue
            if response.status >= 400:
                raise CollectError(f"{current} answered HTTP {response.status}", reason=f"http_{response.status}", fix="check the URL; the page may have moved or been removed")
            return response
        raise CollectError(f"{url} redirects more than {self.config.max_redirects} times", reason="too_many_redirects", fix="raise max_redirects, or give the final URL directly")

    def get(self, url: str) -> Fetched:
        """Download `url` (fragment dropped), or answer it from the store without network; raises CollectError."""
        url = urldefrag(url.strip()).url
        self._check_url(url, url)
        if self.store is not None:
            stored = self.store.get(url)
            if stored is not None:
                self._check_url(stored.final_url, url)  # the allowlist may have narrowed since
                return stored
        response = self._follow(url, robots=True)
        content_type = response.headers.get("Content-Type")
        digest = _sha256(response.data)
        name = safe_filename(response.headers.get("Content-Disposition"), response.url, content_type, digest)
        fetched = Fetched(url=url, final_url=response.url, status=response.status, content_type=content_type,
                          filename=name, data=response.data, sha256=digest)
        if self.store is not None:
            self.store.put(fetched)
        return fetched


def iter_store(store: ContentStore) -> Iterator[Fetched]:
    """Every download the store holds (the latest per URL), in the order first recorded."""
    for url in store.urls():
        fetched = store.get(url)
        if fetched is not None:
            yield fetched
