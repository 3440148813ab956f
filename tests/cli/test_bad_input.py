"""Bad input, as a new user gives it: every invocation in TABLE must end with the expected non-zero exit
code, exactly one non-empty line on stderr, no traceback anywhere, and no file left behind.

Invocations run in-process through `mage_cli.cli.app.main(argv)` (main holds no per-run state, so it
is safe to call repeatedly), each in a fresh empty working folder; the shared inputs are built once
per session. Placeholders in argv: {oven} a valid HAG, {bin} random bytes, {empty} an empty folder,
{txtdir} a folder with only a .txt file, {file} an existing text file, {tasks} valid task JSONL,
{nohag} tasks whose `hag` path is missing, {model} a folder of junk, {bench*} small fake benches
checked against a matching fake lock, and other named files of `world` below.

Documented short forms: `mage validate` prints its problems on stdout (one `file:line: message`
each) and the one-line summary on stderr (none with -q); usage errors exit 2, input errors 1.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import sys
from collections import Counter
from pathlib import Path
from typing import Any, NamedTuple

import pytest

from mage_cli.cli.app import main

FIXTURES = Path(__file__).resolve().parent.parent / "fixtures"
RANDOM_BYTES = bytes((i * 73 + 41) % 256 for i in range(512)) + b"\xff\xfe\x00\x80"  # not UTF-8


class Case(NamedTuple):
    """One bad invocation: argv (with placeholders), expected exit code, and how to run it."""

    argv: tuple[str, ...]
    code: int
    stdin: str | None = ""       # text on stdin; None: stdin closed (sys.stdin is None)
    stdout_ok: bool = False      # the command may print on stdout (validate's problem lines)
    block: tuple[str, ...] = ()  # optional dependencies made unimportable for this case
    fake_lock: str | None = None  # run against the lock of this fake bench
    err_lines: int = 1           # stderr lines: 1, or 0 for `validate -q` (problems on stdout only)


def case(*argv: str, code: int = 1, **kw: Any) -> Case:
    return Case(tuple(argv), code, **kw)


U = 2  # usage error
E = 1  # input error

TABLE: list[Case] = [
    # ---- mage
    case("--bogus", code=U), case("frobnicate", code=U), case("-z", code=U), case("--versio", code=U),
    case("validat", "{oven}", code=U),
    # ---- validate
    case("validate", code=U), case("validate", "--bogus", "{oven}", code=U), case("validate", "{empty}"),
    case("validate", "{txtdir}"), case("validate", "{bin}", stdout_ok=True), case("validate", "nosuch.yaml", stdout_ok=True),
    case("validate", "-q", "nosuch.yaml", stdout_ok=True, err_lines=0),
    case("validate", "{garbage}", stdout_ok=True), case("validate", "{listyaml}", stdout_ok=True),
    case("validate", "{emptyyaml}", stdout_ok=True), case("validate", "nomatch/**/*.yaml", stdout_ok=True),
    case("validate", "{binyml}", stdout_ok=True), case("validate", "--quiet=3", "{oven}", code=U),
    # ---- library
    case("library", "categories", "--bogus", code=U), case("library", "categories", "extra", code=U),
    case("library", "categories", "--json=2", code=U),
    case("library", "show", code=U), case("library", "show", "nosuch"), case("library", "show", "microwave", "--index", "-1", code=U),
    case("library", "show", "microwave", "--index", "10000000", code=U), case("library", "show", "microwave", "--index", "abc", code=U),
    case("library", "show", "microwave", "--seed", "abc", code=U), case("library", "show", "microwave", "extra", code=U),
    case("library", "show", "", code=E), case("library", "show", "microwave", "--index", code=U),
    case("library", "split", code=U), case("library", "split", "microwave", code=U),
    case("library", "split", "microwave", "-1", code=U), case("library", "split", "microwave", "abc", code=U),
    case("library", "split", "nosuch", "0"), case("library", "split", "microwave", "10000000", code=U),
    case("library", "generate", code=U), case("library", "generate", "--out", "/proc/x", "--count", "1"),
    case("library", "generate", "--out", "{file}", "--count", "1"), case("library", "generate", "--out", "{file}/sub", "--count", "1"),
    case("library", "generate", "--out", "lib", "--count", "0", code=U), case("library", "generate", "--out", "lib", "--count", "-5", code=U),
    case("library", "generate", "--out", "lib", "--count", "abc", code=U), case("library", "generate", "--out", "lib", "--count", "10000000"),
    case("library", "generate", "--out", "lib", "--jobs", "-1", code=U), case("library", "generate", "--out", "lib", "--categories", "nosuch"),
    case("library", "generate", "--out", "lib", "--categories", ","), case("library", "generate", "--out", "lib", "--seed", "x", code=U),
    case("library", "generate", "--out", code=U), case("library", "nosuch", code=U),
    # ---- actions
    case("actions", "--bogus", code=U), case("actions", "extra", code=U), case("actions", "--schema=3", code=U),
    # ---- plan
    case("plan", code=U), case("plan", "{oven}", code=U), case("plan", "{empty}", "-g", "door=open"),
    case("plan", "nosuch.yaml", "-g", "door=open"), case("plan", "{bin}", "-g", "door=open"),
    case("plan", "{oven}", "-g", "nosuch=open"), case("plan", "{oven}", "-g", "door=nosuch"), case("plan", "{oven}", "-g", "noequals"),
    case("plan", "{oven}", "-g", "door=open", "--start", "nosuch=1"), case("plan", "{oven}", "-g", "door=open", "--max-expansions", "0", code=U),
    case("plan", "{oven}", "-g", "door=open", "--max-expansions", "-1", code=U),
    case("plan", "{oven}", "-g", "door=open", "--max-expansions", "abc", code=U),
    case("plan", "{emptyyaml}", "-g", "door=open"), case("plan", "{garbage}", "-g", "door=open"),
    case("plan", "{oven}", "-g", "door=open", "--json=1", code=U), case("plan", "{oven}", "-g", code=U),
    case("plan", "{txtdir}", "-g", "door=open"),
    # ---- sim
    case("sim", code=U), case("sim", "{oven}", "nosuch.txt"), case("sim", "{oven}", "{empty}"), case("sim", "{oven}", "{bin}"),
    case("sim", "{oven}", "{emptyplan}"), case("sim", "{oven}"), case("sim", "{oven}", stdin=None), case("sim", "{oven}", stdin="\n\n  \n"),
    case("sim", "{oven}", "{badplan}"), case("sim", "{oven}", "{unknownplan}"), case("sim", "{oven}", "{emptyplan}", "--start", "nosuch=1"),
    case("sim", "{bin}", "{emptyplan}"), case("sim", "{empty}", "{emptyplan}"), case("sim", "nosuch.yaml"),
    case("sim", "{oven}", "--bogus", code=U), case("sim", "{oven}", "{emptyplan}", "extra", code=U),
    # ---- synth-plans
    case("synth-plans"), case("synth-plans", stdin=None), case("synth-plans", "-"), case("synth-plans", "nosuch.yaml"),
    case("synth-plans", "{empty}"), case("synth-plans", "{txtdir}"), case("synth-plans", "{bin}"),
    case("synth-plans", "{oven}", "--tasks", "0", code=U), case("synth-plans", "{oven}", "-n", "-1", code=U),
    case("synth-plans", "{oven}", "--tasks", "abc", code=U), case("synth-plans", "{oven}", "--tasks", "10000000"),
    case("synth-plans", "{oven}", "--out", "/proc/x"), case("synth-plans", "{oven}", "--out", "{empty}"),
    case("synth-plans", "{oven}", "--out", "{file}/x.jsonl"), case("synth-plans", "{oven}", "--rewriter", "openai"),
    case("synth-plans", "{oven}", "--rewriter", "nosuch", "-n", "1"), case("synth-plans", "{oven}", "--seed", "abc", code=U),
    case("synth-plans", "{oven}", "--select", "nomatch*", "-n", "1"), case("synth-plans", "{oven}", "--templates", "{empty}", "-n", "1"),
    case("synth-plans", stdin="\n"), case("synth-plans", stdin="nosuch.yaml\n"),
    # ---- inject
    case("inject"), case("inject", stdin=None), case("inject", "nosuch.jsonl"), case("inject", "{empty}"), case("inject", "{bin}"),
    case("inject", "{notjson}"), case("inject", "{wrongschema}"), case("inject", "{tasks}", "--none-share", "-1", code=U),
    case("inject", "{tasks}", "--none-share", "5", code=U), case("inject", "{tasks}", "--none-share", "abc", code=U),
    case("inject", "{tasks}", "--out", "/proc/x"), case("inject", "{tasks}", "--out", "{empty}"),
    case("inject", "{tasks}", "--out", "{file}/x"), case("inject", "{tasks}", "--library", "nosuch"),
    case("inject", "{tasks}", "--library", "{file}"), case("inject", "{tasks}", "--seed", "abc", code=U), case("inject", "{nohag}"),
    case("inject", "{emptyplan}"), case("inject", "-", stdin="{\"a\": 1}\n"), case("inject", "-", stdin="not json\n"),
    # ---- dataset build
    case("dataset", "build", code=U), case("dataset", "build", "--out", "/proc/x"), case("dataset", "build", "--out", "{file}"),
    case("dataset", "build", "--out", "{file}/sub"),
    case("dataset", "build", "--out", "ds", "--count", "0", code=U), case("dataset", "build", "--out", "ds", "--count", "-1", code=U),
    case("dataset", "build", "--out", "ds", "--tasks", "0", code=U), case("dataset", "build", "--out", "ds", "--tasks", "-3", code=U),
    case("dataset", "build", "--out", "ds", "--jobs", "-1", code=U), case("dataset", "build", "--out", "ds", "--count", "10000000"),
    case("dataset", "build", "--out", "ds", "--tasks", "10000000"), case("dataset", "build", "--out", "ds", "--categories", "nosuch", "--count", "1"),
    case("dataset", "build", "--out", "ds", "--categories", ",", "--count", "1"),
    case("dataset", "build", "--out", "ds", "--count", "abc", code=U), case("dataset", "build", "--out", "ds", "--seed", "abc", code=U),
    # ---- dataset export
    case("dataset", "export", code=U), case("dataset", "export", "{empty}", code=U),
    case("dataset", "export", "{empty}", "--out", "x.json", "--split", "bogus"),
    case("dataset", "export", "nosuch", "--out", "x.json"), case("dataset", "export", "{file}", "--out", "x.json"),
    case("dataset", "export", "{empty}", "--out", "/proc/x"), case("dataset", "export", "{empty}", "--out", "{empty}"),
    case("dataset", "export", "{empty}", "--out", "{file}/x.json"),
    # ---- stats
    case("stats", code=U), case("stats", "nosuch"), case("stats", "{file}"), case("stats", "{empty}", "--plots", "/proc/x"),
    case("stats", "{empty}", "--plots", "{file}"), case("stats", "{empty}", "--plots", "{file}/sub"), case("stats", "{bindata}"),
    case("stats", "{empty}", "--json=1", code=U),
    # ---- bench
    case("bench", "build", "--out", "/proc/x"), case("bench", "build", "--out", "{file}"), case("bench", "build", "--out", "{file}/sub"),
    case("bench", "verify", code=U), case("bench", "verify", "nosuch"), case("bench", "verify", "{file}"),
    case("bench", "verify", "{empty}", fake_lock="bench_ok"),
    case("bench", "verify", "{bench_hag_bytes}", fake_lock="bench_ok"), case("bench", "verify", "{bench_hag_gone}", fake_lock="bench_ok"),
    case("bench", "verify", "{bench_tasks_edit}", fake_lock="bench_ok"), case("bench", "nosuch", code=U),
    case("bench", "build", "--bogus", code=U),
    # ---- eval
    case("eval", "--limit", "0", code=U), case("eval", "--limit", "-1", code=U), case("eval", "--limit", "abc", code=U),
    case("eval", "--jobs", "0", code=U), case("eval", "--jobs", "-2", code=U), case("eval", "--temperature", "-1", code=U),
    case("eval", "--temperature", "abc", code=U), case("eval", "--threads", "-1", code=U), case("eval", "--categories", "nosuch"),
    case("eval", "--categories", "electric_fan"), case("eval", "--planner", "openai"), case("eval", "--planner", "openai", "--model-name", "x"),
    case("eval", "--planner", "nosuch"), case("eval", "--track", "nosuch"), case("eval", "--bench", "nosuch"),
    case("eval", "--bench", "{file}"), case("eval", "--model", "nosuch"), case("eval", "--model", "{model}"), case("eval", "--model", "{model}", "--bench", "{empty}"),
    case("eval", "--model", "{file}"), case("eval", "--out", "/proc/x"), case("eval", "--out", "{file}"),
    case("eval", "--out", "{file}/sub"), case("eval", "--images", "{file}", "--bench", "{empty}"),
    case("eval", "--bench", "{empty}"), case("eval", "--bogus", code=U), case("eval", "--no-images=1", code=U),
    case("eval", "compare", code=U), case("eval", "compare", "{summary_bad}"), case("eval", "compare", "nosuch", "nosuch2"),
    case("eval", "compare", "{bin}", "{bin}"), case("eval", "compare", "{summary_bad}", "{summary_bad}"),
    case("eval", "compare", "{summary_notracks}", "{summary_notracks}"), case("eval", "compare", "{empty}", "{empty}"),
    case("eval", "compare", "{summary_bad}", "{summary_bad}", "--out", "/proc/x"),
    # ---- train
    case("train", code=U), case("train", "{empty}", code=U), case("train", "nosuch", "--out", "run"),
    case("train", "{file}", "--out", "run"), case("train", "{empty}", "--out", "/proc/x"), case("train", "{empty}", "--out", "{file}"),
    case("train", "{empty}", "--out", "{file}/sub"), case("train", "{empty}", "--out", "run", "--base", "nosuch"),
    case("train", "{empty}", "--out", "run", "--base", "{file}"), case("train", "{empty}", "--out", "run", "--steps", "0", code=U),
    case("train", "{empty}", "--out", "run", "--batch-size", "0", code=U), case("train", "{empty}", "--out", "run", "--lr", "0", code=U),
    case("train", "{empty}", "--out", "run", "--lr", "-1", code=U), case("train", "{empty}", "--out", "run", "--max-minutes", "0", code=U),
    case("train", "{empty}", "--out", "run", "--threads", "0", code=U), case("train", "{empty}", "--out", "run", "--lora", "-1", code=U),
    case("train", "{empty}", "--out", "run", "--grad-accum", "0", code=U), case("train", "{empty}", "--out", "run", "--warmup", "-1", code=U),
    case("train", "{empty}", "--out", "run", "--until-step", "0", code=U), case("train", "{empty}", "--out", "run", "--steps", "abc", code=U),
    case("train", "{empty}", "--out", "run", "--save-every", "0", code=U),
    case("train", "{empty}", "--out", "run", "--max-length", "0", code=U),
    case("train", "{empty}", "--out", "run", block=("torch",)),
    # ---- annotate
    case("annotate"), case("annotate", "{oven}", "--out", "/proc/x"), case("annotate", "{oven}", "--out", "{file}"),
    case("annotate", "{oven}", "--size", "0", code=U), case("annotate", "{oven}", "--size", "abc", code=U),
    case("annotate", "nosuch.yaml", "--out", "ann", block=("pybullet",)), case("annotate", "{oven}", "--out", "ann", block=("pybullet",)),
    # ---- view
    case("collect", stdin=None), case("collect", "{oven}", "--pages", "9:2"), case("collect", "{oven}", "--pages", "x"),
    case("collect", "{oven}", "--ocr", "sometimes"), case("collect", "{oven}", "--ocr-engine", "abbyy"),
    case("collect", "{oven}", "--typer", "embeding"), case("collect", "{oven}", "--typer", "openai"),
    case("collect", "{oven}", "--format", "xml"), case("collect", "--urls", "nosuch.txt"),
    case("collect", "--urls", "{file}"), case("collect", "{oven}", "--out", "{file}"), case("collect", "{oven}", "--dpi", "0", code=U),
    case("collect", "crawl", code=U), case("collect", "crawl", "ftp://example.com/"), case("collect", "crawl", "https://example.com/", "--policy", "openai"),
    case("collect", "crawl", "https://example.com/", "--policy", "keywrd"), case("collect", "crawl", "https://example.com/", "--depth", "-1", code=U),
    case("view", code=U), case("view", "nosuch.yaml", block=("pybullet",)), case("view", "{oven}", "--sheet", "/proc/x.png"),
    case("view", "{oven}", "--sheet", "{empty}"), case("view", "{oven}", "--size", "0", code=U),
    case("view", "{oven}", "--sheet", "{file}/x.png"), case("view", "{oven}", "--sheet", "v.png", block=("pybullet",)),
    # ---- observe
    case("observe", code=U), case("observe", "nosuch.jsonl"), case("observe", "{empty}"), case("observe", "{bin}"),
    case("observe", "{emptyplan}"), case("observe", "{tasks}", "--out", "/proc/x"), case("observe", "{tasks}", "--images", "{file}"),
    case("observe", "{tasks}", "--size", "0", code=U), case("observe", "{nohag}", "--images", "obs", block=("pybullet",)),
    case("observe", "-", stdin=""),
    # ---- robot
    case("robot", "run", code=U), case("robot", "run", "nosuch.yaml", "--out", "ep"), case("robot", "run", "{oven}", code=U),
    case("robot", "run", "{oven}", "--out", "ep", "--noise", "loud"), case("robot", "run", "{oven}", "--out", "ep", "--planner", "orcle"),
    case("robot", "run", "{oven}", "--out", "ep", "--planner", "hf"), case("robot", "run", "{oven}", "--out", "ep", "--task", "nosuch"),
    case("robot", "run", "{oven}", "--out", "/proc/x"), case("robot", "run", "{oven}", "--out", "ep", "--plan", "nosuch.txt"),
    case("robot", "run", "{oven}", "--out", "ep", "--goal", "nosuch=1"), case("robot", "run", "{oven}", "--out", "ep", "--max-steps", "0", code=U),
    case("robot", "reach", code=U), case("robot", "reach", "nosuch.yaml"), case("robot", "table", code=U),
    case("robot", "table", "--bench", "nosuch", "--out", "t"), case("robot", "table", "--bench", "{empty}", "--out", "t"),
    case("robot", "run", "{oven}", "--out", "ep", block=("pybullet",)), case("robot", "reach", "{oven}", block=("pybullet",)),
]


def _ids() -> list[str]:
    seen: Counter[str] = Counter()
    out = []
    for item in TABLE:
        name = " ".join(item.argv)[:60] or "(none)"
        seen[name] += 1
        out.append(name if seen[name] == 1 else f"{name} #{seen[name]}")
    return out


def _command(item: Case) -> str:
    """The command a case belongs to (for the count by command)."""
    words = [w for w in item.argv if not w.startswith("-") and not w.startswith("{")]
    if not words or words[0] not in COMMANDS:
        return "mage"
    if words[0] in ("library", "dataset", "bench") and len(words) > 1 and words[1] in SUBCOMMANDS:
        return f"{words[0]} {words[1]}"
    if words[0] == "eval" and len(words) > 1 and words[1] == "compare":
        return "eval compare"
    return words[0]


COMMANDS = ("validate", "library", "actions", "plan", "sim", "synth-plans", "inject", "dataset", "stats", "bench", "eval",
            "train", "annotate", "view", "observe", "collect", "robot")
SUBCOMMANDS = ("categories", "show", "split", "generate", "build", "export", "verify")


def test_the_table_holds_at_least_200_bad_invocations_across_all_commands() -> None:
    counts = Counter(_command(item) for item in TABLE)
    print("\nbad invocations by command:", dict(sorted(counts.items())), "total", len(TABLE))
    assert len(TABLE) >= 200
    for command in COMMANDS:
        assert any(key.split()[0] == command for key in counts), command


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _fake_bench(root: Path, oven_text: str) -> dict[str, Any]:
    """A small folder laid out like mage-bench, and the lock that matches it."""
    (root / "hags").mkdir(parents=True)
    (root / "hags" / "tiny_oven.yaml").write_text(oven_text, encoding="utf-8")
    (root / "tasks.jsonl").write_text("", encoding="utf-8")
    (root / "closed_loop.jsonl").write_text("", encoding="utf-8")
    (root / "grounding.jsonl").write_text("", encoding="utf-8")
    (root / "appliances.txt").write_text("tiny_oven\n", encoding="utf-8")
    (root / "manuals.sha256").write_text("", encoding="utf-8")
    (root / "hags.sha256").write_text(f"{_sha(root / 'hags' / 'tiny_oven.yaml')}  hags/tiny_oven.yaml\n", encoding="utf-8")
    names = ("tasks.jsonl", "closed_loop.jsonl", "grounding.jsonl", "appliances.txt", "manuals.sha256", "hags.sha256")
    return {"version": "fake", "files": {name: _sha(root / name) for name in names}}


@pytest.fixture(scope="session")
def world(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The shared inputs, built once."""
    root = tmp_path_factory.mktemp("bad-input")
    oven_text = (FIXTURES / "tiny_oven.yaml").read_text(encoding="utf-8")
    w: dict[str, Path] = {"root": root}

    def put(name: str, content: str | bytes) -> Path:
        path = root / name
        path.write_bytes(content if isinstance(content, bytes) else content.encode("utf-8"))
        w[name.split(".")[0]] = path
        return path

    put("oven.yaml", oven_text)
    put("bin.yaml", RANDOM_BYTES)
    w["binyml"] = put("binyml.yml", RANDOM_BYTES)
    put("file.txt", "an ordinary text file\n")
    put("garbage.yaml", "::: [\n  - {\n")
    put("listyaml.yaml", "- a\n- b\n")
    put("emptyyaml.yaml", "")
    put("emptyplan.txt", "")
    put("badplan.txt", "open door\n")
    put("unknownplan.txt", "fly(door)\n")
    put("notjson.jsonl", "this is not json\n")
    put("wrongschema.jsonl", json.dumps({"schema_version": 1, "id": "x"}) + "\n")
    put("summary_bad.json", "{not json")
    put("summary_notracks.json", json.dumps({"runs": []}))
    for name in ("empty", "txtdir", "model", "bindata"):
        (root / name).mkdir()
        w[name] = root / name
    (root / "txtdir" / "notes.txt").write_text("no HAG here\n", encoding="utf-8")
    (root / "model" / "config.json").write_bytes(RANDOM_BYTES)
    (root / "model" / "model.safetensors").write_bytes(RANDOM_BYTES * 4)
    (root / "model" / "trainer_state.json").write_bytes(RANDOM_BYTES)
    (root / "bindata" / "tasks.jsonl").write_bytes(RANDOM_BYTES)
    (root / "bindata" / "closed_loop.jsonl").write_bytes(RANDOM_BYTES)

    tasks = root / "tasks.jsonl"
    assert main(["synth-plans", str(w["oven"]), "-n", "2", "--out", str(tasks)]) == 0
    w["tasks"] = tasks
    lines = [json.loads(line) for line in tasks.read_text(encoding="utf-8").splitlines()]
    for record in lines:
        record["hag"] = str(root / "no-such-dir" / "hag.yaml")
    w["nohag"] = put("nohag.jsonl", "".join(json.dumps(r) + "\n" for r in lines))

    locks = root / "locks"
    locks.mkdir()
    for name in ("bench_ok", "bench_hag_bytes", "bench_hag_gone", "bench_tasks_edit"):
        lock = _fake_bench(root / name, oven_text)
        (locks / f"{name}.json").write_text(json.dumps(lock), encoding="utf-8")
        w[name] = root / name
    (root / "bench_hag_bytes" / "hags" / "tiny_oven.yaml").write_bytes(RANDOM_BYTES)
    (root / "bench_hag_gone" / "hags" / "tiny_oven.yaml").unlink()
    (root / "bench_tasks_edit" / "tasks.jsonl").write_text("{}\n", encoding="utf-8")
    w["locks"] = locks
    return w


def _snapshot(*folders: Path) -> dict[str, tuple[int, int]]:
    """Every path under the folders with its size and mtime: a file made, changed or removed shows."""
    out = {}
    for folder in folders:
        for dirpath, dirnames, filenames in os.walk(folder):
            for name in dirnames + filenames:
                path = Path(dirpath) / name
                stat = path.lstat()
                out[str(path)] = (stat.st_size if not path.is_dir() else 0, stat.st_mtime_ns if not path.is_dir() else 0)
    return out


def _block(monkeypatch: pytest.MonkeyPatch, names: tuple[str, ...]) -> None:
    """Make optional dependencies unimportable, dropping mage modules that already imported them."""
    for name in names:
        for loaded in [m for m in sys.modules if m == name or m.startswith(name + ".")]:
            monkeypatch.delitem(sys.modules, loaded)
        monkeypatch.setitem(sys.modules, name, None)
    for loaded in [m for m in sys.modules if m.startswith(("mage_cli.sim.bullet", "mage_cli.train", "mage_cli.eval.hf_planner",
                                                           "mage_cli.robot"))]:
        monkeypatch.delitem(sys.modules, loaded)


@pytest.mark.parametrize("item", TABLE, ids=_ids())
def test_bad_invocation(item: Case, world: dict[str, Path], tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                        capsys: pytest.CaptureFixture[str]) -> None:
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)
    monkeypatch.setattr(sys, "stdin", None if item.stdin is None else io.StringIO(item.stdin))
    if item.block:
        _block(monkeypatch, item.block)
    if item.fake_lock:
        import mage_cli.eval.bench as bench

        monkeypatch.setattr(bench, "LOCK", world["locks"] / f"{item.fake_lock}.json")
    names = {k: str(v) for k, v in world.items()}
    argv = [arg.format(**names) for arg in item.argv]
    before = _snapshot(world["root"], work)

    code = main(argv)

    captured = capsys.readouterr()
    assert code == item.code, (argv, code, captured.err)
    assert "Traceback" not in captured.err + captured.out
    lines = [line for line in captured.err.splitlines() if line.strip()]
    assert len(lines) == item.err_lines and captured.err.count("\n") <= item.err_lines, (argv, captured.err)
    if item.err_lines == 0:
        assert captured.out.strip(), argv  # the problem is said on stdout
    if not item.stdout_ok:
        assert captured.out == "", (argv, captured.out)
    assert _snapshot(world["root"], work) == before, f"{argv} left files behind or changed inputs"


def test_the_fake_bench_passes_verify(world: dict[str, Path], monkeypatch: pytest.MonkeyPatch) -> None:
    """The control of the bench cases: untouched, the same folder verifies, so the failures are the edits'."""
    import mage_cli.eval.bench as bench

    monkeypatch.setattr(bench, "LOCK", world["locks"] / "bench_ok.json")
    assert main(["bench", "verify", str(world["bench_ok"])]) == 0


def test_main_is_safe_to_call_repeatedly(capsys: pytest.CaptureFixture[str]) -> None:
    for _ in range(3):
        assert main(["--version"]) == 0
    assert capsys.readouterr().out.count("mage ") == 3


def test_atomic_writes_follow_the_umask(tmp_path: Path) -> None:
    from mage_cli.fileio import write_bytes_atomic, write_text_atomic

    old = os.umask(0o022)
    try:
        write_text_atomic(tmp_path / "a.txt", "x")
        write_bytes_atomic(tmp_path / "b.bin", b"x")
    finally:
        os.umask(old)
    assert (tmp_path / "a.txt").stat().st_mode & 0o777 == 0o644
    assert (tmp_path / "b.bin").stat().st_mode & 0o777 == 0o644


def test_random_planner_boxes_do_not_depend_on_the_bench_location() -> None:
    from mage_cli.eval.planners import GroundQuery, RandomPlanner
    from mage_cli.hag.io import load_hag

    hag = load_hag(FIXTURES / "tiny_oven.yaml")
    planner = RandomPlanner()
    here = planner.ground(GroundQuery(hag=hag, part="door", image="/a/bench/views/tiny_oven/front.png"))
    there = planner.ground(GroundQuery(hag=hag, part="door", image="/elsewhere/b/views/tiny_oven/front.png"))
    assert here == there


@pytest.mark.parametrize("shell", ["python -m mage_cli --bogus", "python -m mage_cli synth-plans <&-",
                                   "python -m mage_cli library show microwave --index abc", "python -m mage_cli validate",
                                   "python -m mage_cli sim tests/fixtures/tiny_oven.yaml < /dev/null"])
def test_a_real_process_gives_one_line_too(shell: str) -> None:
    """The same contract through the console entry point (sys.exit, real stdin, closed stdin)."""
    import subprocess

    root = Path(__file__).resolve().parents[2]
    command = shell.replace("python", f'"{sys.executable}"', 1)
    result = subprocess.run(["bash", "-c", command], cwd=root, capture_output=True, text=True, timeout=120)
    assert result.returncode in (1, 2) and "Traceback" not in result.stderr and result.stdout == ""
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
