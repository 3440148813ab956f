"""Quoted arguments in plan text, for labels as real panels print them (`Cottons, 40 °C`, `Pizza (12")`).

An argument is written bare, exactly as before, unless it would not read back bare: then it is written in
double quotes, with `\\` and `"` escaped (and line breaks as `\\n` or `\\uXXXX`, so that one action stays one
line). A quoted argument is one whose first non-space character is `"`; a `"` anywhere else in a bare
argument is an ordinary character (`12" pizza` reads as written), so every bare plan text reads as before.
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Optional

# Characters `str.splitlines` breaks a line at: inside quotes they are escaped, so an action stays one line.
LINE_BREAKS = "\n\r\x0b\x0c\x1c\x1d\x1e\x85\u2028\u2029"
# What makes a bare argument read back differently: the separator, the call's parentheses, a line break.
_SPECIAL = re.compile("[,()" + re.escape(LINE_BREAKS) + "]")
_ESCAPE_OUT = {"\\": "\\\\", '"': '\\"', "\n": "\\n"}
_ESCAPE_IN = {"\\": "\\", '"': '"', "n": "\n"}
_HEX4 = re.compile(r"[0-9a-fA-F]{4}")


class QuoteError(ValueError):
    """A quoted argument that does not read: unterminated, a bad escape, or text after the closing quote."""


def needs_quotes(text: str) -> bool:
    """Whether `text` must be quoted to read back as itself: empty, a comma, a parenthesis or a line break,
    leading or trailing space (a bare argument is stripped), or a leading `"` (it would open a quote)."""
    return not text or text != text.strip() or text[0] == '"' or _SPECIAL.search(text) is not None


def quote(text: str) -> str:
    """`text` in double quotes with `\\`, `"` and line breaks escaped."""
    out = []
    for char in text:
        if char in _ESCAPE_OUT:
            out.append(_ESCAPE_OUT[char])
        elif char in LINE_BREAKS:
            out.append(f"\\u{ord(char):04x}")
        else:
            out.append(char)
    return '"' + "".join(out) + '"'


@lru_cache(maxsize=8192)  # plans repeat a few names; formatting runs for every action synthesis writes
def format_argument(text: str) -> str:
    """A name or label as a plan argument: bare when it reads back bare, else quoted."""
    return quote(text) if needs_quotes(text) else text


def read_quoted(text: str, start: int) -> tuple[str, int]:
    """The value of the quoted argument whose opening `"` is at `start`, and the index after its closing `"`.
    Raises QuoteError when it does not read."""
    out: list[str] = []
    pos, end = start + 1, len(text)
    while pos < end:
        char = text[pos]
        if char == '"':
            return "".join(out), pos + 1
        if char in LINE_BREAKS:
            break
        if char == "\\":
            nxt = text[pos + 1:pos + 2]
            if nxt in _ESCAPE_IN:
                out.append(_ESCAPE_IN[nxt])
                pos += 2
                continue
            if nxt == "u" and _HEX4.fullmatch(text, pos + 2, pos + 6):
                out.append(chr(int(text[pos + 2:pos + 6], 16)))
                pos += 6
                continue
            raise QuoteError(f"bad escape {text[pos:pos + 2]!r} in a quoted argument")
        out.append(char)
        pos += 1
    raise QuoteError("a quoted argument has no closing quote")


def _skip_space(text: str, pos: int) -> int:
    while pos < len(text) and text[pos].isspace() and text[pos] not in LINE_BREAKS:
        pos += 1
    return pos


def split_arguments(body: str) -> list[str]:
    """The arguments of one action, `body` being the text between its parentheses: split on commas outside
    quotes, bare arguments stripped, quoted ones unescaped. Without a `"` this is the plain comma split."""
    if not body.strip():
        return []
    if '"' not in body:
        return [a.strip() for a in body.split(",")]
    args: list[str] = []
    pos = 0
    while True:
        pos = _skip_space(body, pos)
        if body[pos:pos + 1] == '"':
            value, pos = read_quoted(body, pos)
            pos = _skip_space(body, pos)
            if pos < len(body) and body[pos] != ",":
                raise QuoteError(f"text after a quoted argument: {body[pos:].strip()!r}")
        else:
            comma = body.find(",", pos)
            comma = len(body) if comma < 0 else comma
            value, pos = body[pos:comma].strip(), comma
        args.append(value)
        if pos >= len(body):
            return args
        pos += 1  # past the comma


def scan_arguments(text: str, start: int, *, inner_parens: bool, line_breaks: bool) -> Optional[tuple[list[str], int]]:
    """Lenient reading of a call's arguments in free text, from `start` (just after its `(`) to the first `)`
    outside a quoted argument: the arguments (bare ones stripped, quoted ones unescaped) and the index after
    that `)`; None when there is no such `)`, or a bare part meets `(` (unless `inner_parens`) or a line
    break (unless `line_breaks`). A quote that does not read (unterminated, text after it) is read bare, as if
    quotes meant nothing; so text without a well-formed quoted argument reads exactly as a plain scan."""
    args: list[str] = []
    pos, end = start, len(text)
    while True:
        value = _scan_quoted(text, pos, line_breaks)
        if value is not None:
            args.append(value[0])
            pos = value[1]
        else:
            stop = pos
            while stop < end and text[stop] not in ",)":
                if (text[stop] == "(" and not inner_parens) or (text[stop] == "\n" and not line_breaks):
                    return None
                stop += 1
            if stop >= end:
                return None
            args.append(text[pos:stop].strip())
            pos = stop
        if text[pos] == ")":
            if len(args) == 1 and value is None and not args[0]:
                return [], pos + 1  # `open()`: no arguments, as the plain comma split reads it
            return args, pos + 1
        pos += 1  # past the comma


def _scan_quoted(text: str, pos: int, line_breaks: bool) -> Optional[tuple[str, int]]:
    """A well-formed quoted argument at `pos` (after spaces) followed by `,` or `)`: its value and the index
    of that `,` or `)`; else None (the caller reads the argument bare)."""
    first = pos
    while first < len(text) and text[first].isspace() and (line_breaks or text[first] != "\n"):
        first += 1
    if text[first:first + 1] != '"':
        return None
    try:
        value, after = read_quoted(text, first)
    except QuoteError:
        return None
    while after < len(text) and text[after].isspace() and (line_breaks or text[after] != "\n"):
        after += 1
    return (value, after) if text[after:after + 1] in (",", ")") else None
