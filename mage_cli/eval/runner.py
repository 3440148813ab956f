"""Running tracks for `mage eval`: resumable record files and optional worker processes.

Records are appended to a track's record file (`<out>/<track>.records.jsonl`, one JSON object a line,
flushed after each) as they are made. A rerun in the same folder with the same run config (`run.json`)
reads them back and asks the planner only the queries not answered yet; a torn last line (a run killed
while writing) is dropped. When a track is complete its file is rewritten atomically in benchmark order.

With `jobs > 1` forked worker processes answer one appliance at a time: an idle worker takes the next
appliance it answered in an earlier track (so a planner's per-appliance memo stays warm), else one no
worker has seen, else the last one waiting for the busiest worker. Every appliance's queries are
answered in benchmark order by one process, so the records equal a one-process run's.
"""

from __future__ import annotations

import json
import multiprocessing as mp
import os
import queue
import time
import traceback
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterator, Literal

from mage_cli.errors import MageError
from mage_cli.executor import Executor
from mage_cli.eval.bench import Bench
from mage_cli.eval.images import Observations
from mage_cli.eval.planners import Planner
from mage_cli.eval.tracks import _Context, select, tracks
from mage_cli.fileio import json_line, write_json, write_jsonl

RUN_FILE = "run.json"
Progress = Callable[[str, int, int], None]  # (track, records done, records in the track)


class EvalError(MageError):
    """An evaluation run cannot start, resume or finish."""


def open_run(out: Path, config: dict[str, Any], *, fresh: bool = False) -> bool:
    """Start a run in `out`, or resume the one there; True when resuming. A folder holding another run's
    records (a different config) raises EvalError unless `fresh`, which discards them."""
    out = Path(out)
    path = out / RUN_FILE
    if fresh:
        for old in (*out.glob("*.records.jsonl"), path):
            old.unlink(missing_ok=True)
    if path.exists():
        try:
            previous = json.loads(path.read_text(encoding="utf-8")).get("config")
        except (json.JSONDecodeError, AttributeError):
            previous = None
        if previous != config:
            changed = sorted(k for k in set(config) | set(previous or {}) if (previous or {}).get(k) != config.get(k))
            raise EvalError(f"this folder holds records of another run (differs in: {', '.join(changed) or 'run.json'})",
                            where=str(out), fix="pass another --out, or --fresh to discard the earlier records")
        return True
    write_json(path, {"config": config})
    return False


def read_journal(path: Path) -> dict[str, dict[str, Any]]:
    """Records already in a record file, by id; a torn last line is cut off the file."""
    path = Path(path)
    if not path.exists():
        return {}
    data = path.read_bytes()
    done: dict[str, dict[str, Any]] = {}
    offset = 0
    for line in data.splitlines(keepends=True):
        try:
            record = json.loads(line)
            if not line.endswith(b"\n"):
                raise ValueError("unterminated")
        except ValueError:
            if offset + len(line) < len(data):
                raise EvalError("a record line is not JSON", where=f"{path}:{len(done) + 1}",
                                fix="delete the file (or pass --fresh) to redo that track") from None
            with path.open("r+b") as handle:  # the run was killed while writing this line
                handle.truncate(offset)
            break
        if isinstance(record, dict) and "id" in record:
            done[record["id"]] = record
        offset += len(line)
    return done


@dataclass(frozen=True)
class _Job:
    """What a forked worker process works with (handed over by fork, never pickled)."""

    worker: int                       # its index among the workers
    inbox: Any                        # requests from the parent (a multiprocessing queue; None stops it)
    outbox: Any                       # replies to the parent (one queue shared by all workers)
    bench: Bench
    planner: Planner
    observations: Observations | None
    parent: int                       # the parent's pid: a worker whose parent is gone stops


@dataclass(frozen=True)
class _Request:
    """Answer the queries `ids` (one appliance's) of track `track`."""

    track: str
    ids: frozenset[str]


@dataclass(frozen=True)
class _Reply:
    """A worker's message: a record, the CPU seconds of a finished request, or an error line."""

    kind: Literal["record", "done", "error"]
    worker: int
    payload: Any  # the record (dict), the CPU seconds (float) or the error (str)


@dataclass(frozen=True)
class _Worker:
    """A started worker process and its inbox."""

    process: Any
    inbox: Any


def _serve(job: _Job) -> None:
    """Worker loop: run requests on this process's appliances, send records back."""
    if job.observations is not None:
        job.observations.detach()
    tasks_by_id = {t["id"]: t for t in job.bench.tasks}
    while True:
        try:
            request = job.inbox.get(timeout=2.0)
        except queue.Empty:
            if os.getppid() != job.parent:
                return
            continue
        if request is None:
            if job.observations is not None:
                job.observations.close()
            return
        started = time.process_time()
        try:
            track = tracks.get(request.track)
            subset = track.only(job.bench, request.ids)
            for record in track(subset, job.planner, _Context(subset, tasks_by_id, job.observations)):
                job.outbox.put(_Reply("record", job.worker, record))
                if os.getppid() != job.parent:  # the parent is gone: stop working for nobody
                    os._exit(1)
            job.outbox.put(_Reply("done", job.worker, time.process_time() - started))
        except MageError as err:
            job.outbox.put(_Reply("error", job.worker, err.one_line()))
        except Exception:  # noqa: BLE001 - an unexpected failure must reach the parent, not hang it
            job.outbox.put(_Reply("error", job.worker, traceback.format_exc(limit=4).strip().splitlines()[-1]))


@dataclass(frozen=True)
class PlannerSpec:
    """How a worker on another machine makes the planner: its registry name and keyword arguments."""

    name: str
    options: dict[str, Any]


@dataclass(frozen=True)
class _Chunk:
    """One appliance's pending queries of one track, as an executor's worker receives them."""

    bench: str                        # the benchmark folder (on storage every worker sees)
    version: str
    planner: PlannerSpec
    track: str
    ids: tuple[str, ...]
    images: tuple[str, str, int] | None  # (observation folder, view, size) when the planner looks at images


_WORKER_BENCH: dict[tuple[str, str], tuple[Bench, dict[str, dict[str, Any]]]] = {}  # with its tasks by id
_WORKER_PLANNER: dict[str, tuple[Planner, Observations | None]] = {}


def _worker_state(chunk: _Chunk) -> tuple[Bench, dict[str, dict[str, Any]], Planner, Observations | None]:
    """The bench, planner and observations of a worker process, each made once per process (a Ray
    worker answers many chunks; loading a checkpoint for each would cost more than the answers). The
    bench is read without its checksums: the parent verified the folder before sending any work."""
    from mage_cli.eval.bench import load_bench
    from mage_cli.eval.planners import get_planner

    where = (chunk.bench, chunk.version)
    if where not in _WORKER_BENCH:
        _WORKER_BENCH.clear()
        bench = load_bench(Path(chunk.bench), chunk.version, check=False)
        _WORKER_BENCH[where] = (bench, {t["id"]: t for t in bench.tasks})
    key = json.dumps([chunk.planner.name, chunk.planner.options, chunk.images], sort_keys=True, default=str)
    if key not in _WORKER_PLANNER:
        for _, old in _WORKER_PLANNER.values():
            if old is not None:
                old.close()
        _WORKER_PLANNER.clear()
        observations = Observations(*chunk.images) if chunk.images else None
        _WORKER_PLANNER[key] = (get_planner(chunk.planner.name, **chunk.planner.options), observations)
    return (*_WORKER_BENCH[where], *_WORKER_PLANNER[key])


def answer_chunk(chunk: _Chunk) -> tuple[list[dict[str, Any]], float]:
    """Executor worker: the records of one chunk's queries and the CPU seconds they took."""
    started = time.process_time()
    bench, tasks_by_id, planner, observations = _worker_state(chunk)
    track = tracks.get(chunk.track)
    part = track.only(bench, set(chunk.ids))
    records = list(track(part, planner, _Context(part, tasks_by_id, observations)))
    return records, time.process_time() - started


def check_concurrency(planner: Planner, concurrency: int, *, distributed: bool = False) -> None:
    """Raise EvalError unless `concurrency` queries at once suit this planner (and no executor is used)."""
    if concurrency <= 1:
        return
    if not getattr(planner, "concurrent", False):
        raise EvalError(f"the {getattr(planner, 'name', 'chosen')} planner answers in this process, one query at a "
                        "time", where="--concurrency",
                        fix="use --concurrency with planners that wait on a server (openai); --jobs for the others")
    if distributed:
        raise EvalError("--concurrency runs queries in threads of this process; it does not combine with an executor",
                        where="--concurrency", fix="drop --executor, or drop --concurrency")


class TrackRunner:
    """Runs tracks for one planner on one benchmark: in this process, in `jobs` forked workers, on an
    executor's workers (`executor` with `spec`: each worker loads the bench and makes the planner
    itself), or with `concurrency` queries at once in threads (planners that wait on a server)."""

    def __init__(self, bench: Bench, planner: Planner, *, jobs: int = 1,
                 observations: Observations | None = None, executor: Executor | None = None,
                 spec: PlannerSpec | None = None, concurrency: int = 1) -> None:
        if executor is not None and spec is None:
            raise EvalError("an executor needs the planner's spec to make the planner on its workers")
        check_concurrency(planner, concurrency, distributed=executor is not None)
        self.bench = bench
        self.planner = planner
        self.observations = observations
        self.executor = executor
        self.spec = spec
        self.concurrency = max(1, int(concurrency))
        self.jobs = max(1, int(jobs)) if "fork" in mp.get_all_start_methods() else 1
        self._tasks_by_id = {t["id"]: t for t in bench.tasks}
        self._owner: dict[str, int] = {}  # appliance -> the worker that last answered its queries
        self.worker_cpu: dict[str, list[float]] = {}  # track -> CPU seconds each worker spent on it
        self._workers: list[_Worker] = []
        self._outbox: Any = None

    def run(self, name: str, *, limit: int | None = None, categories: tuple[str, ...] = (),
            journal: Path | None = None, progress: Progress | None = None) -> list[dict[str, Any]]:
        """The records of track `name` in benchmark order; with `journal`, resumed from and saved to it."""
        track = tracks.get(name)
        subset = select(self.bench, limit=limit, categories=categories)
        items = track.queries(subset)
        wanted = {item["id"] for item in items}
        done = {k: v for k, v in read_journal(journal).items() if k in wanted} if journal else {}
        pending = [item for item in items if item["id"] not in done]
        if progress:
            progress(name, len(done), len(items))
        if pending:
            if journal is not None:
                Path(journal).parent.mkdir(parents=True, exist_ok=True)
            handle = Path(journal).open("a", encoding="utf-8") if journal is not None else None
            try:
                for record in self._records(name, subset, pending):
                    done[record["id"]] = record
                    if handle is not None:
                        handle.write(json_line(record) + "\n")
                        handle.flush()
                    if progress:
                        progress(name, len(done), len(items))
            finally:
                if handle is not None:
                    handle.close()
        records = [done[item["id"]] for item in items]
        if journal is not None:
            write_jsonl(Path(journal), records)
        return records

    def _records(self, name: str, subset: Bench, pending: list[dict[str, Any]]) -> Iterator[dict[str, Any]]:
        if self.concurrency > 1:
            yield from self._threaded(name, subset, pending)
            return
        if self.executor is not None:
            yield from self._distributed(name, pending)
            return
        if self.jobs == 1:
            track = tracks.get(name)
            part = track.only(subset, {item["id"] for item in pending})
            yield from track(part, self.planner, _Context(part, self._tasks_by_id, self.observations))
            return
        self._start()
        chunks: dict[str, set[str]] = {}  # appliance -> its pending query ids (one request each)
        for item in pending:
            chunks.setdefault(item["appliance"], set()).add(item["id"])
        mine: dict[int, list[str]] = {k: [] for k in range(self.jobs)}  # appliances a worker answered before
        unseen: list[str] = []
        for appliance in chunks:
            owner = self._owner.get(appliance)
            (unseen if owner is None else mine[owner]).append(appliance)

        def dispatch(worker: int) -> None:
            """Give an idle worker its own next appliance, else a new one, else the last of the busiest list."""
            if mine[worker]:
                appliance = mine[worker].pop(0)
            elif unseen:
                appliance = unseen.pop(0)
            else:
                victim = max(mine, key=lambda k: len(mine[k]))
                if not mine[victim]:
                    return
                appliance = mine[victim].pop()
            self._owner[appliance] = worker
            busy[worker] = appliance
            self._workers[worker].inbox.put(_Request(name, frozenset(chunks[appliance])))

        busy: dict[int, str] = {}
        for worker in range(self.jobs):
            dispatch(worker)
        while busy:
            try:
                reply = self._outbox.get(timeout=1.0)
            except queue.Empty:
                dead = [k for k in busy if not self._workers[k].process.is_alive()]
                if dead:
                    raise EvalError(f"worker process {dead[0]} died during track {name}",
                                    fix="rerun: finished records are kept; or use --jobs 1") from None
                continue
            if reply.kind == "record":
                yield reply.payload
            elif reply.kind == "done":
                self.worker_cpu.setdefault(name, [0.0] * self.jobs)[reply.worker] += reply.payload
                del busy[reply.worker]
                dispatch(reply.worker)
            else:
                raise EvalError(f"worker {reply.worker}, track {name}: {reply.payload}")

    def _threaded(self, name: str, subset: Bench, pending: list[dict[str, Any]]) -> Iterator[dict[str, Any]]:
        """Each pending query in a thread of its own, `concurrency` at a time; records as they finish."""
        track = tracks.get(name)

        def answer(item_id: str) -> list[dict[str, Any]]:
            part = track.only(subset, {item_id})
            return list(track(part, self.planner, _Context(part, self._tasks_by_id, self.observations)))

        with ThreadPoolExecutor(self.concurrency, thread_name_prefix="mage-eval") as pool:
            futures = [pool.submit(answer, item["id"]) for item in pending]
            try:
                for future in as_completed(futures):
                    yield from future.result()
            finally:
                for future in futures:
                    future.cancel()

    def _distributed(self, name: str, pending: list[dict[str, Any]]) -> Iterator[dict[str, Any]]:
        """One chunk per appliance on the executor; records in benchmark order of the appliances."""
        assert self.executor is not None and self.spec is not None
        by_appliance: dict[str, list[str]] = {}
        for item in pending:
            by_appliance.setdefault(item["appliance"], []).append(item["id"])
        images = ((str(self.observations.root.resolve()), self.observations.view, self.observations.size)
                  if self.observations is not None else None)
        chunks = [_Chunk(str(Path(self.bench.root).resolve()), self.bench.version, self.spec, name, tuple(ids), images)
                  for ids in by_appliance.values()]
        for records, cpu in self.executor.map(answer_chunk, chunks):
            self.worker_cpu.setdefault(name, [0.0])[0] += cpu
            yield from records

    def _start(self) -> None:
        if self._workers:
            return
        context = mp.get_context("fork")
        self._outbox = context.Queue()
        for worker in range(self.jobs):
            inbox = context.Queue()
            job = _Job(worker, inbox, self._outbox, self.bench, self.planner, self.observations, os.getpid())
            process = context.Process(target=_serve, name=f"mage-eval-{worker}", daemon=True, args=(job,))
            process.start()
            self._workers.append(_Worker(process, inbox))

    def close(self) -> None:
        """Stop the worker processes (if any) and close the open render scene."""
        for worker in self._workers:
            if worker.process.is_alive():
                worker.inbox.put(None)
        for worker in self._workers:
            worker.process.join(timeout=5)
            if worker.process.is_alive():
                worker.process.terminate()
                worker.process.join(timeout=5)
        self._workers.clear()
        if self.observations is not None:
            self.observations.close()

    def __enter__(self) -> "TrackRunner":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
