"""A fork server for the sandbox: one small process, started once per `mage` process with only the parsers
imported, that forks a child per document (`ForkServer.start`).

Why not fork `mage` itself: an address-space cap (RLIMIT_AS) counts only new mappings, and a long-lived
process with torch loaded, many threads and their malloc arenas, and freed but still mapped heap hands a
forked child hundreds of MiB it can fill without mapping anything. An inflating PDF was then parsed for
minutes instead of being stopped at its memory budget. A fork of a multi-threaded process can also inherit
a lock another thread held. Why not multiprocessing's forkserver: its children re-import the caller's main
script, which a script that starts work at import time turns into a crash.

Protocol, over a Unix socket pair (requests are served one at a time; `ForkServer` holds a lock):
the parent sends a one-byte request with two pipe ends (the child reads its job from the first and writes
its messages to the second); the server forks, answers with the child's pid (8 bytes), waits for it and
answers with its exit code (4 bytes, negative for a signal, as multiprocessing reports it). The job is a
pickled (function, args) pair the child runs; what it sends back is up to the function.
"""

from __future__ import annotations

import json
import os
import select
import signal
import socket
import struct
import subprocess
import sys
import threading
from multiprocessing.connection import Connection
from typing import Any, Callable

# Modules the server imports once so that every child starts with them: what a child imports after its
# address space is capped counts against the document's budget (numpy and its BLAS alone map tens of
# MiB). A missing optional one is skipped here; the child that needs it reports it missing.
PRELOAD = ("mage_cli.collect.sandbox", "mage_cli.collect.extract", "mage_cli.collect.pdf",
           "mage_cli.collect.images", "mage_cli.collect.ocr", "mage_cli.collect.textlayer", "pypdfium2", "numpy",
           "PIL.Image", "PIL.PngImagePlugin", "PIL.JpegImagePlugin", "tesserocr", "tessdata")
_PID = struct.Struct("!q")
_CODE = struct.Struct("!i")
# How often the server, while a child runs, looks whether its own parent is still there.
_WATCH_SECONDS = 0.05


def available() -> bool:
    """True where a fork server can run (POSIX with fork and fd passing)."""
    return hasattr(os, "fork") and hasattr(socket, "send_fds") and hasattr(socket, "AF_UNIX")


def die_with_parent() -> None:
    """Ask Linux to SIGKILL this process when its parent dies; elsewhere a no-op."""
    if not sys.platform.startswith("linux"):
        return
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG = 1
    except (OSError, AttributeError):
        pass


def _read_exactly(sock: socket.socket, size: int) -> bytes:
    data = b""
    while len(data) < size:
        chunk = sock.recv(size - len(data))
        if not chunk:
            raise EOFError("the fork server closed its socket")
        data += chunk
    return data


class Child:
    """One forked child: its pid, the connection its messages arrive on, and its exit code."""

    def __init__(self, server: "ForkServer", pid: int, messages: Connection) -> None:
        self.pid = pid
        self.messages = messages
        self._server = server
        self._code: int | None = None

    def kill(self) -> None:
        """SIGKILL the child unless its exit was already collected."""
        if self._code is None:
            try:
                os.kill(self.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass

    def wait(self) -> int:
        """The child's exit code (negative: the signal that ended it), once it has exited; ends the request."""
        if self._code is None:
            try:
                self._code = _CODE.unpack(_read_exactly(self._server.sock, _CODE.size))[0]
            except BaseException:
                self._server.close()  # the answer may be half read: the next request gets a new server
                raise
            finally:
                self._server.lock.release()
        return self._code


class ForkServer:
    """The parent's handle on a running server process (`ForkServer.get()` starts one per process)."""

    _instance: "ForkServer | None" = None
    _instance_lock = threading.Lock()

    def __init__(self) -> None:
        ours, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
        paths = [path for path in sys.path if isinstance(path, str) and path]
        command = [sys.executable, "-c", "from mage_cli.collect.forkserver import serve; serve()",
                   str(theirs.fileno()), str(os.getpid()), json.dumps(paths)]
        # a new session: a Ctrl-C in the terminal reaches `mage` (which stops its child), not the server
        # one BLAS thread: the server stays single-threaded (each fork would stop and restart BLAS's
        # threads), and no child parses with matrix products
        env = {**os.environ, "OPENBLAS_NUM_THREADS": os.environ.get("OPENBLAS_NUM_THREADS", "1")}
        self.process = subprocess.Popen(command, pass_fds=(theirs.fileno(),), stdin=subprocess.DEVNULL, env=env,
                                        start_new_session=True, close_fds=True)
        theirs.close()
        self.sock = ours
        self.owner = os.getpid()
        self.lock = threading.Lock()
        self.closed = False

    def close(self) -> None:
        """Close our end: the server kills a running child and exits."""
        self.closed = True
        self.sock.close()

    @classmethod
    def get(cls) -> "ForkServer":
        """This process's server, started on first use (again after a fork of this process or its death)."""
        with cls._instance_lock:
            server = cls._instance
            if (server is None or server.closed or server.owner != os.getpid()
                    or server.process.poll() is not None):
                server = cls._instance = cls()
            return server

    def start(self, fn: Callable[..., Any], args: tuple[Any, ...]) -> Child:
        """Fork a child that runs fn(*args, messages) and return it; fn's own messages arrive on
        `Child.messages`. Blocks while another request is being served."""
        self.lock.acquire()
        try:
            job_read, job_write = os.pipe()
            messages_read, messages_write = os.pipe()
            try:
                socket.send_fds(self.sock, [b"F"], [job_read, messages_write])
            finally:
                os.close(job_read)
                os.close(messages_write)
            pid = _PID.unpack(_read_exactly(self.sock, _PID.size))[0]
        except BaseException:
            self.close()
            self.lock.release()
            raise
        child = Child(self, pid, Connection(messages_read, writable=False))
        job = Connection(job_write, readable=False)
        try:
            job.send((fn, args))
        except (BrokenPipeError, OSError):
            pass  # the child died before reading its job: its exit code says how
        finally:
            job.close()
        return child


def _run_child(job_fd: int, messages_fd: int) -> None:
    job = Connection(job_fd, writable=False)
    messages = Connection(messages_fd, readable=False)
    try:
        fn, args = job.recv()
    except BaseException as err:  # noqa: BLE001 - an unimportable function is the caller's to report
        from mage_cli.collect.sandbox import crash_message

        messages.send(crash_message(err))
        return
    finally:
        job.close()
    fn(*args, messages)


def _parent_gone(sock: socket.socket, parent: int) -> bool:
    """True when the parent exited: reparented, or its end of the socket closed."""
    if os.getppid() != parent:
        return True
    readable, _, _ = select.select([sock], [], [], 0)
    return bool(readable) and not sock.recv(1, socket.MSG_PEEK)


def _wait_for(pid: int, sock: socket.socket, parent: int) -> int | None:
    """The child's exit code, or None when the parent went first (the child is killed then)."""
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            return os.waitstatus_to_exitcode(status)
        if _parent_gone(sock, parent):
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            return None
        select.select([sock], [], [], _WATCH_SECONDS)


def serve() -> None:
    """The server's main loop (argv: socket fd, parent pid, sys.path as JSON); ends with its parent.

    The server watches its parent itself rather than asking Linux to kill it with the parent: that request
    follows the thread that started the server, and `mage` may start it from a worker thread.
    """
    fd, parent, paths = int(sys.argv[1]), int(sys.argv[2]), json.loads(sys.argv[3])
    if os.getppid() != parent:
        return
    sys.path[:0] = [path for path in paths if path not in sys.path]
    for name in PRELOAD:
        try:
            __import__(name)
        except ImportError:
            pass
    sock = socket.socket(fileno=fd)
    me = os.getpid()
    while True:
        try:
            request, fds, _flags, _address = socket.recv_fds(sock, 1, 2)
        except OSError:
            return
        if not request or len(fds) != 2:
            return  # the parent closed its end
        pid = os.fork()
        if pid == 0:
            code = 1
            try:
                sock.close()
                die_with_parent()  # the server is single-threaded: this follows the server itself
                if os.getppid() == me:  # else the server died before the request took effect
                    _run_child(*fds)
                    code = 0
            finally:
                os._exit(code)
        for child_fd in fds:
            os.close(child_fd)
        sock.sendall(_PID.pack(pid))
        code = _wait_for(pid, sock, parent)
        if code is None:
            return
        sock.sendall(_CODE.pack(code))
