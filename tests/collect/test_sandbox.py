"""run_limited: results and errors come back from the child; time, memory and crashes are bounded."""

from __future__ import annotations

import os
import time

import pytest

from mage_cli.collect.pdf import extract_pdf
from mage_cli.collect.sandbox import run_limited
from mage_cli.errors import CollectError
from tests.collect.docs_fixtures import deflate_bomb_pdf, text_pdf

GIB = 2**30


def _pid_and_square(x: int) -> tuple[int, int]:
    return os.getpid(), x * x


def _raise_collect() -> None:
    raise CollectError("bad page", reason="unreadable", where="a.pdf#page=2", fix="try another copy")


def _raise_value() -> None:
    raise ValueError("broken thing\nsecond line")


def _sleep() -> None:
    time.sleep(60)


def _allocate() -> bytes:
    return bytes(4 * GIB)


def _abort() -> None:
    os.abort()


def test_result_comes_back_from_a_child() -> None:
    pid, value = run_limited(_pid_and_square, 7, seconds=10, memory_bytes=4 * GIB, where="x")
    assert value == 49 and pid != os.getpid()


def test_extract_pdf_in_a_child() -> None:
    pages = run_limited(_extract, text_pdf(["Hello from the child."]), seconds=30, memory_bytes=4 * GIB, where="c.pdf")
    assert pages[0].text == "Hello from the child." and pages[0].png


def _extract(data: bytes) -> list:
    return extract_pdf(data, where="c.pdf", dpi=30)


def test_collect_error_is_reraised_as_is() -> None:
    with pytest.raises(CollectError) as info:
        run_limited(_raise_collect, seconds=10, memory_bytes=4 * GIB, where="x")
    err = info.value
    assert (err.message, err.reason, err.where, err.fix) == ("bad page", "unreadable", "a.pdf#page=2", "try another copy")


def test_other_exception_is_a_crash_in_one_line() -> None:
    with pytest.raises(CollectError) as info:
        run_limited(_raise_value, seconds=10, memory_bytes=4 * GIB, where="x")
    assert info.value.reason == "crashed" and "ValueError: broken thing" in info.value.message
    assert "\n" not in info.value.one_line()


def test_timeout_kills_the_child() -> None:
    with pytest.raises(CollectError) as info:
        run_limited(_sleep, seconds=0.5, memory_bytes=4 * GIB, where="slow.pdf")
    assert info.value.reason == "timeout" and info.value.where == "slow.pdf"


def test_memory_error_in_the_child() -> None:
    with pytest.raises(CollectError) as info:
        run_limited(_allocate, seconds=10, memory_bytes=GIB, where="x")
    assert info.value.reason == "too_much_memory"


def test_abort_far_below_the_cap_is_a_crash() -> None:
    with pytest.raises(CollectError) as info:
        run_limited(_abort, seconds=10, memory_bytes=64 * GIB, where="x")
    assert info.value.reason == "crashed" and "SIGABRT" in info.value.message


def test_deflate_bomb_is_bounded() -> None:
    bomb = deflate_bomb_pdf()  # 1 GiB of drawing operators in a ~2 MB file
    assert len(bomb) < 4 * 2**20
    start = time.monotonic()
    with pytest.raises(CollectError) as info:
        run_limited(_extract, bomb, seconds=5, memory_bytes=GIB, where="bomb.pdf")
    assert info.value.reason in ("timeout", "too_much_memory")
    assert time.monotonic() - start < 30  # bounded by the limits, not by the bomb
