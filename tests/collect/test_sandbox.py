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


def _say_and_exit() -> None:
    os.write(2, b"warming up\nfatal: the font table is broken\n\n")
    os._exit(3)


def test_a_child_that_dies_without_a_result_is_reported_with_its_last_words() -> None:
    with pytest.raises(CollectError) as info:
        run_limited(_say_and_exit, seconds=10, memory_bytes=4 * GIB, where="x")
    message = info.value.one_line()
    assert info.value.reason == "crashed" and "exit status 3" in message
    assert "it said: fatal: the font table is broken" in message and "warming up" not in message


def test_abort_far_below_the_cap_is_a_crash() -> None:
    with pytest.raises(CollectError) as info:
        run_limited(_abort, seconds=10, memory_bytes=64 * GIB, where="x")
    assert info.value.reason == "crashed" and "SIGABRT" in info.value.message


def test_deflate_bomb_is_bounded() -> None:
    bomb = deflate_bomb_pdf()  # 1 GiB of drawing operators in a ~2 MB file
    assert len(bomb) < 4 * 2**20
    with pytest.raises(CollectError) as info:  # bounded by the limits, not by the bomb
        run_limited(_extract, bomb, seconds=5, memory_bytes=GIB, where="bomb.pdf")
    assert info.value.reason in ("timeout", "too_much_memory")


def note_pid_and_wait(path: str) -> bytes:
    """Write this process's pid to `path`, then outlive any test."""
    from pathlib import Path

    Path(path).write_text(str(os.getpid()))
    time.sleep(60)
    return b"x" * 200_000  # more than a pipe holds: a child that kept the pipe's reader would block here


_ORPHAN_SCRIPT = """
import sys
from mage_cli.collect.sandbox import run_limited
from tests.collect.test_sandbox import note_pid_and_wait

run_limited(note_pid_and_wait, sys.argv[1], seconds=120, memory_bytes=2**30, where="t")
"""


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as handle:
            return handle.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


@pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="reads /proc (Linux)")
def test_a_killed_parent_leaves_no_child_behind(tmp_path) -> None:
    import signal
    import subprocess
    import sys
    from pathlib import Path

    pid_file = tmp_path / "child.pid"
    root = Path(__file__).resolve().parents[2]
    parent = subprocess.Popen([sys.executable, "-c", _ORPHAN_SCRIPT, str(pid_file)], cwd=tmp_path,
                              env={**os.environ, "PYTHONPATH": str(root)})
    deadline = time.monotonic() + 60
    while not pid_file.exists() or not pid_file.read_text():
        assert time.monotonic() < deadline and parent.poll() is None, "the child never started"
        time.sleep(0.05)
    child = int(pid_file.read_text())
    assert _alive(child)
    parent.send_signal(signal.SIGKILL)
    parent.wait(timeout=30)
    deadline = time.monotonic() + 10
    while _alive(child) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not _alive(child), "the sandboxed child outlived its killed parent"



# A parent that freed a lot of heap keeps it mapped: a child forked from it could fill that space without
# mapping anything, past any address-space cap (an inflating PDF was then parsed for minutes).
_FREED_HEAP_SCRIPT = """
import sys
from mage_cli.collect.sandbox import run_limited
from tests.collect.docs_fixtures import deflate_bomb_pdf
from tests.collect.test_sandbox import _extract

spare = bytearray(30 * 2**20)
del spare  # glibc now serves blocks up to 30 MiB from the heap instead of mapping them
blocks = [bytearray(2**20) for _ in range(1500)]
last = blocks[-1]
del blocks  # 1.5 GiB of freed heap, kept mapped below the last block
try:
    run_limited(_extract, deflate_bomb_pdf(2**26), seconds=120, memory_bytes=48 * 2**20, where="bomb.pdf")
except Exception as err:
    print(getattr(err, "reason", type(err).__name__))
"""


def test_a_parent_with_freed_heap_does_not_widen_the_budget(tmp_path) -> None:
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    done = subprocess.run([sys.executable, "-c", _FREED_HEAP_SCRIPT], cwd=tmp_path, capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(root)}, timeout=300)
    assert done.stdout.strip() == "too_much_memory", (done.stdout, done.stderr[-500:])
