"""Run one document's parsing in a child process bounded in wall time and address space (`run_limited`).

A hostile PDF can inflate a few megabytes into gigabytes or make a parser loop for minutes, and pdfium
aborts the whole process when an allocation fails. So the work runs in a forked child with RLIMIT_AS
set; the parent waits on a pipe with a deadline and turns every way the child can end into a result or
a `CollectError` with a manifest reason: "timeout", "too_much_memory", "crashed", or the child's own.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
import time
from typing import Any, Callable, TypeVar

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


def _die_with_parent() -> None:
    """Ask Linux to SIGKILL this process when its parent dies (a `mage collect` killed with -9 leaves no
    orphan behind); elsewhere a no-op."""
    if not sys.platform.startswith("linux"):
        return
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        pass


def _child(conn: Any, memory_bytes: int, fn: Callable[..., Any], args: tuple[Any, ...], err_fd: int = -1,
           reader: Any = None, parent: int = 0) -> None:
    """The child's body: cap the address space, run fn, send back ("ok", result) or what went wrong."""
    import faulthandler
    import os

    # The parent's end of the pipe, inherited by the fork, is closed here: were it kept, a child whose
    # parent was killed would block for ever writing a result into a pipe no one else reads.
    if reader is not None:
        reader.close()
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})  # the fork inherited it blocked
    _die_with_parent()
    if parent and os.getppid() != parent:  # the parent died before the request above took effect
        os._exit(1)
    if err_fd >= 0:  # the child's stderr goes to a file the parent reads if the child dies
        os.dup2(err_fd, 2)

    # A crash here is reported by the parent as a reason; an inherited fault handler would only add a
    # traceback dump on stderr for every bomb.
    faulthandler.disable()
    try:
        import resource

        # the budget is what the document may add: a parent with torch loaded already maps over a GiB
        cap = _vm_size() + memory_bytes
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
    except (ImportError, ValueError, OSError):
        pass  # no cap on this platform: the wall-clock limit still holds
    try:
        message: tuple[Any, ...] = ("ok", fn(*args))
    except CollectError as err:
        message = ("collect", err.message, err.reason, err.where, err.fix)
    except MissingExtraError as err:
        message = ("extra", err.message, err.extra, err.module, err.where)
    except MemoryError:
        message = ("memory",)
    except BaseException as err:  # noqa: BLE001 - everything else is reported as a crash, in one line
        text = str(err).strip().splitlines()
        message = ("crash", type(err).__name__, text[0] if text else "")
    try:
        conn.send(message)
    except MemoryError:
        conn.send(("memory",))
    except Exception as err:  # an unpicklable result
        conn.send(("crash", type(err).__name__, str(err).splitlines()[0] if str(err) else ""))
    finally:
        conn.close()


def _context() -> Any:
    """fork where there is one (Linux: the child inherits loaded modules, no re-import), else spawn."""
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("fork" if "fork" in methods and sys.platform != "darwin" else "spawn")


def run_limited(fn: Callable[..., T], *args: Any, seconds: float, memory_bytes: int, where: str) -> T:
    """fn(*args) run in a child process with `memory_bytes` of address space and `seconds` of wall time.

    Returns fn's result (pickled back). Raises CollectError: "timeout" (the child was killed at the
    deadline), "too_much_memory" (MemoryError, or killed by the cap), "crashed" (any other exception or
    death), or the CollectError fn raised itself (same message, reason, where and fix). `memory_bytes` is
    what the child may map beyond the address space it inherits from this process.
    """
    import tempfile

    ctx = _context()
    receive, send = ctx.Pipe(duplex=False)
    errors = tempfile.TemporaryFile()
    forked = ctx.get_start_method() == "fork"  # a spawned child inherits no pipe end and no parent pid to check
    proc = ctx.Process(target=_child, args=(send, memory_bytes, fn, args, errors.fileno(),
                                            receive if forked else None, os.getpid() if forked else 0), daemon=True)
    deadline = time.monotonic() + seconds
    base = _vm_size()  # what the forked child starts with: its peak beyond this is what the document took
    # SIGINT is held back while forking: a Ctrl-C landing inside fork()'s at-fork hooks (logging's lock
    # release) is reported as "Exception ignored" and lost, and the run would go on; held, it is raised here.
    blocked = hasattr(signal, "pthread_sigmask") and forked
    if blocked:
        signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        proc.start()
    finally:
        if blocked:
            signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    send.close()  # the child holds the only writer: EOF on `receive` means it is gone
    peak = 0
    message: tuple[Any, ...] | None = None
    try:
        while True:
            if receive.poll(_POLL_SECONDS):
                try:
                    message = receive.recv()
                except (EOFError, OSError):
                    message = None
                break
            if proc.pid is not None:
                peak = max(peak, _vm_peak(proc.pid))
            if not proc.is_alive():
                break
            if time.monotonic() > deadline:
                proc.kill()
                proc.join()
                raise CollectError(f"parsing took longer than {seconds:g} s and was stopped", reason="timeout",
                                   where=where, fix="the file may be a decompression bomb or badly damaged; "
                                   "raise the time limit only for a file you trust")
    finally:
        receive.close()
        if proc.is_alive() and message is None:
            proc.kill()
        proc.join()
    errors.seek(0)
    said = errors.read(64 * 1024).lower()
    errors.close()
    if message is None:
        code = proc.exitcode
        # pdfium returns errors on damaged input and aborts when an allocation fails; the failed allocation
        # itself (a 64 MiB inflate buffer) never shows in the peak, so an abort needs less evidence
        grown = peak - base
        out_of_memory = (grown >= _NEAR_CAP * memory_bytes or any(word in said for word in _OOM_WORDS)
                         or (code == -signal.SIGABRT and grown >= _NEAR_CAP_ABORT * memory_bytes))
        if code is not None and code < 0 and -code in _MEMORY_SIGNALS and out_of_memory:
            raise _memory_error(memory_bytes, where)
        how = f"signal {signal.Signals(-code).name}" if code is not None and code < 0 else f"exit status {code}"
        # an abort leaves no trace of the allocation that failed: say that memory may be why
        maybe = (f", perhaps out of its {memory_bytes / 2**20:.0f} MiB memory budget"
                 if code == -signal.SIGABRT else "")
        raise CollectError(f"the parser died ({how}{maybe})", reason="crashed", where=where,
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


def _memory_error(memory_bytes: int, where: str) -> CollectError:
    """The CollectError for a child that ran out of its address space."""
    return CollectError(f"parsing needed more than {memory_bytes / 2**20:.0f} MiB of memory and was stopped",
                        reason="too_much_memory", where=where,
                        fix="the file may be a decompression bomb; raise the memory limit only for a file you trust")

