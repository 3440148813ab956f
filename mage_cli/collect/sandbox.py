"""Run one document's parsing in a child process bounded in wall time and address space (`run_limited`).

A hostile PDF can inflate a few megabytes into gigabytes or make a parser loop for minutes, and pdfium
aborts the whole process when an allocation fails. So the work runs in a child with RLIMIT_AS set; the
parent waits on a pipe with a deadline and turns every way the child can end into a result or a
`CollectError` with a manifest reason: "timeout", "too_much_memory", "crashed", or the child's own.
The child is forked from a small server process (`forkserver`), not from this one, so that the cap
bounds what the document takes; where there is no fork (Windows) it is a spawned process.
"""

from __future__ import annotations

import os
import signal
import time
from typing import Any, Callable, TypeVar

from mage_cli.collect import forkserver
from mage_cli.errors import CollectError, MissingExtraError

T = TypeVar("T")

# How often the parent looks at the child (its result pipe, whether it still runs, its address space).
_POLL_SECONDS = 0.02
# A child killed by one of these signals while its address space had reached this share of the cap is
# taken to have run out of memory: pdfium and the C++ runtime abort (or fault) when an allocation fails,
# which leaves no Python MemoryError to report, so the peak seen from the outside is the evidence.
_MEMORY_SIGNALS = {signal.SIGABRT, signal.SIGSEGV, signal.SIGBUS, signal.SIGILL, signal.SIGTRAP, signal.SIGKILL}
_NEAR_CAP = 0.5
_NEAR_CAP_ABORT = 0.25


def _vm_status(pid: int | str, field: bytes) -> int:
    """A size field (VmPeak, VmSize) of /proc/PID/status in bytes (0 when it cannot be read: exited, not Linux)."""
    try:
        with open(f"/proc/{pid}/status", "rb") as handle:
            for line in handle:
                if line.startswith(field + b":"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return 0


def _vm_peak(pid: int) -> int:
    """The peak virtual size of a live process in bytes."""
    return _vm_status(pid, b"VmPeak")


def _vm_size() -> int:
    """This process's current virtual size in bytes."""
    return _vm_status("self", b"VmSize")


# What the C and C++ runtimes print when an allocation fails before they abort (the child's stderr).
_OOM_WORDS = (b"out of memory", b"bad_alloc", b"cannot allocate memory", b"memoryerror", b"oom")


def _sandboxed(memory_bytes: int, fn: Callable[..., Any], args: tuple[Any, ...], err_path: str, conn: Any) -> None:
    """The child's body: cap the address space, send ("base", its size), run fn, send back ("ok", result)
    or what went wrong."""
    import faulthandler

    if err_path:  # the child's stderr goes to a file the parent reads if the child dies
        err_fd = os.open(err_path, os.O_WRONLY | os.O_APPEND)
        os.dup2(err_fd, 2)
        os.close(err_fd)
    # A crash here is reported by the parent as a reason; an inherited fault handler would only add a
    # traceback dump on stderr for every bomb.
    faulthandler.disable()
    try:
        import resource

        base = _vm_size()  # the budget is what the document may add to what the child starts with
        resource.setrlimit(resource.RLIMIT_AS, (base + memory_bytes, base + memory_bytes))
    except (ImportError, ValueError, OSError):
        base = 0  # no cap on this platform: the wall-clock limit still holds
    try:
        conn.send(("base", base))
        message: tuple[Any, ...] = ("ok", fn(*args))
    except CollectError as err:
        message = ("collect", err.message, err.reason, err.where, err.fix)
    except MissingExtraError as err:
        message = ("extra", err.message, err.extra, err.module, err.where)
    except MemoryError:
        message = ("memory",)
    except BaseException as err:  # noqa: BLE001 - everything else is reported as a crash, in one line
        message = crash_message(err)
    try:
        conn.send(message)
    except MemoryError:
        conn.send(("memory",))
    except Exception as err:  # an unpicklable result
        conn.send(crash_message(err))
    finally:
        conn.close()


def crash_message(err: BaseException) -> tuple[str, str, str]:
    """The child's ("crash", exception type, first line of its message) for an exception it cannot report
    otherwise (`run_limited` turns it into a "crashed" CollectError)."""
    text = str(err).strip().splitlines()
    return ("crash", type(err).__name__, text[0] if text else "")


class _Spawned:
    """A child started by multiprocessing's spawn (no fork server here), with `forkserver.Child`'s interface."""

    def __init__(self, target: Callable[..., None], args: tuple[Any, ...]) -> None:
        import multiprocessing

        ctx = multiprocessing.get_context("spawn")
        self.messages, send = ctx.Pipe(duplex=False)
        self._proc = ctx.Process(target=target, args=(*args, send), daemon=True)
        self._proc.start()
        send.close()  # the child holds the only writer: EOF on `messages` means it is gone
        self.pid = self._proc.pid

    def kill(self) -> None:
        """SIGKILL (TerminateProcess) the child."""
        self._proc.kill()

    def wait(self) -> int | None:
        """The child's exit code once it has exited."""
        self._proc.join()
        return self._proc.exitcode


def _start(memory_bytes: int, fn: Callable[..., Any], args: tuple[Any, ...], err_path: str) -> Any:
    job = (memory_bytes, fn, args, err_path)
    if forkserver.available():
        return forkserver.ForkServer.get().start(_sandboxed, job)
    return _Spawned(_sandboxed, job)


def start_server() -> None:
    """Start the fork server now, so that it imports the parsers while the caller loads its own models;
    `run_limited` starts it on first use otherwise."""
    if forkserver.available():
        forkserver.ForkServer.get()


def _wait_for_message(child: Any, deadline: float, seconds: float, where: str) -> tuple[tuple[Any, ...] | None, int, int]:
    """The child's last message (None when it died without one), its starting and its peak address space."""
    base = peak = 0
    while True:
        if child.messages.poll(_POLL_SECONDS):
            try:
                message = child.messages.recv()
            except (EOFError, OSError):
                return None, base, peak
            if message[0] != "base":
                return message, base, peak
            base = message[1]
            continue
        peak = max(peak, _vm_peak(child.pid))
        if time.monotonic() > deadline:
            raise CollectError(f"parsing took longer than {seconds:g} s and was stopped", reason="timeout",
                               where=where, fix="the file may be a decompression bomb or badly damaged; "
                               "raise the time limit only for a file you trust")


def run_limited(fn: Callable[..., T], *args: Any, seconds: float, memory_bytes: int, where: str) -> T:
    """fn(*args) run in a child process with `memory_bytes` of address space and `seconds` of wall time.

    fn must be importable by name (a module-level function). Returns fn's result (pickled back). Raises
    CollectError: "timeout" (the child was killed at the deadline), "too_much_memory" (MemoryError, or
    killed by the cap), "crashed" (any other exception or death), or the CollectError fn raised itself
    (same message, reason, where and fix). `memory_bytes` is what the child may map beyond the address
    space it starts with.
    """
    import tempfile

    deadline = time.monotonic() + seconds
    with tempfile.NamedTemporaryFile(prefix="mage-sandbox-", suffix=".err") as errors:
        child = _start(memory_bytes, fn, args, errors.name)
        message = None
        try:
            message, base, peak = _wait_for_message(child, deadline, seconds, where)
        finally:
            child.messages.close()
            if message is None:
                child.kill()
            try:
                code = child.wait()
            except (EOFError, OSError):  # the fork server itself is gone; the next call starts another
                code = None
        errors.seek(0)
        stderr = errors.read(64 * 1024)
        said = stderr.lower()
    if message is None:
        # pdfium returns errors on damaged input and aborts when an allocation fails; the failed allocation
        # itself (a 64 MiB inflate buffer) never shows in the peak, so an abort needs less evidence
        grown = peak - base if base else 0
        out_of_memory = (grown >= _NEAR_CAP * memory_bytes or any(word in said for word in _OOM_WORDS)
                         or (code == -signal.SIGABRT and grown >= _NEAR_CAP_ABORT * memory_bytes))
        if code is not None and code < 0 and -code in _MEMORY_SIGNALS and out_of_memory:
            raise _memory_error(memory_bytes, where)
        how = f"signal {signal.Signals(-code).name}" if code is not None and code < 0 else f"exit status {code}"
        # an abort leaves no trace of the allocation that failed: say that memory may be why
        maybe = (f", perhaps out of its {memory_bytes / 2**20:.0f} MiB memory budget"
                 if code == -signal.SIGABRT else "")
        last = _last_line(stderr)
        raise CollectError(f"the parser died ({how}{maybe}{'; it said: ' + last if last else ''})", reason="crashed", where=where,
                           fix="the file is probably damaged or a decompression bomb; try another copy")
    kind = message[0]
    if kind == "ok":
        return message[1]  # type: ignore[no-any-return]
    if kind == "collect":
        raise CollectError(message[1], reason=message[2], where=message[3], fix=message[4])
    if kind == "extra":
        raise MissingExtraError(message[1], extra=message[2], module=message[3], where=message[4])
    if kind == "memory":
        raise _memory_error(memory_bytes, where)
    detail = f"{message[1]}: {message[2]}" if message[2] else message[1]
    raise CollectError(f"the parser failed ({detail})", reason="crashed", where=where,
                       fix="the file is probably damaged; try another copy")


def _last_line(stderr: bytes, width: int = 160) -> str:
    """The child's last non-empty stderr line, shortened to `width` characters ("" when it said nothing)."""
    lines = [line.strip() for line in stderr.decode("utf-8", errors="replace").splitlines() if line.strip()]
    if not lines:
        return ""
    return lines[-1] if len(lines[-1]) <= width else lines[-1][: width - 3] + "..."


def _memory_error(memory_bytes: int, where: str) -> CollectError:
    """The CollectError for a child that ran out of its address space."""
    return CollectError(f"parsing needed more than {memory_bytes / 2**20:.0f} MiB of memory and was stopped",
                        reason="too_much_memory", where=where,
                        fix="the file may be a decompression bomb; raise the memory limit only for a file you trust")

