"""Every `mage` command the README shows is checked against the real CLI, driven by README.md itself.

What is checked, and how (nothing here names today's lines; a new README command is picked up):

1. **Commands in fenced code blocks** (```bash ... ```, indented ones inside list items too). Lines
   joined at trailing backslashes and `#` comments dropped; a line may chain several commands with
   `|`, `&&`, `;` and redirections.
   - *Executed*: a line whose every `mage` command is one of the QUICK subcommands below is run with
     bash, in README order, in one scratch folder that holds a link to the checkout's `examples/`
     (later lines may read what earlier ones wrote, as a reader's would), with `mage` meaning this
     checkout's `python -m mage_cli`. The line must exit 0.
   - *Parsed only*: a line with any other `mage` command (paper-scale work: the 2,120-manual library,
     the full dataset, the bench build, training, evaluation on its outputs) is parsed by the real
     click tree: every subcommand and option must exist and every value must convert, exactly as
     `mage` would before running. `accelerate launch ... -m mage_cli ARGS` is parsed as `mage ARGS`,
     and its `--config_file` must exist in the checkout.
   - Other programs (`pip install`, `python -m pytest -q`, `bash examples/...`) are not mage
     commands; `.ci/run` runs the install and the test command itself.
2. **Inline synopses** in backticks, e.g. `mage eval --track ... --planner ... [--model DIR]` or a
   table cell `mage bench build \\| verify`: every subcommand path must exist and every `--option`
   named must be an option of that command. Placeholders (HAG, FILE..., [PLAN]) are not checked.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"

# Subcommands fast enough on the shipped examples to run for real (seconds each); everything else is
# parsed only. The scale of a parsed command is in its arguments (--count 2120, 7B bases), not here.
QUICK = {("validate",), ("plan",), ("sim",), ("synth-plans",), ("inject",), ("actions",),
         ("library", "show"), ("library", "categories")}
RUN_TIMEOUT_S = 300

FENCE = re.compile(r"^\s*(```|~~~)")
INLINE = re.compile(r"`(mage [^`]+)`")
SEPARATORS = {"|", "||", "&&", ";", "&"}
REDIRECTS = {">", ">>", "<", "2>", "2>>", "&>"}


@dataclass(frozen=True)
class Line:
    """One logical shell line of a README code block."""

    number: int  # README line it starts on
    text: str
    commands: tuple[tuple[str, ...], ...]  # each `mage` command's argv after `mage`

    @property
    def id(self) -> str:
        return f"README:{self.number}"


def _block_lines(text: str) -> list[tuple[int, str]]:
    """(README line number, logical line) of every fenced code block, continuations joined."""
    out: list[tuple[int, str]] = []
    inside = False
    pending: tuple[int, str] | None = None
    for number, raw in enumerate(text.splitlines(), 1):
        if FENCE.match(raw):
            inside = not inside
            continue
        if not inside:
            continue
        start, sofar = pending if pending else (number, "")
        body = raw.strip()
        if body.endswith("\\"):
            pending = (start, sofar + body[:-1] + " ")
            continue
        pending = None
        joined = (sofar + body).strip()
        if joined:
            out.append((start, joined))
    return out


def _mage_commands(line: str) -> tuple[tuple[str, ...], ...]:
    """The argv (after `mage`) of each mage command in a shell line, `accelerate launch -m mage_cli` included."""
    lexer = shlex.shlex(line, posix=True, punctuation_chars=";&|<>")
    lexer.whitespace_split = True
    lexer.commenters = "#"
    words = list(lexer)
    commands: list[list[str]] = [[]]
    skip_next = False
    for word in words:
        if skip_next:
            skip_next = False
            continue
        if word in SEPARATORS:
            commands.append([])
        elif word in REDIRECTS:
            skip_next = True  # the redirection target is not an argument
        else:
            commands[-1].append(word)
    found = []
    for argv in commands:
        if argv[:1] == ["mage"]:
            found.append(tuple(argv[1:]))
        elif argv[:2] == ["accelerate", "launch"] and "mage_cli" in argv:
            at = argv.index("mage_cli")
            if argv[at - 1] == "-m":
                found.append(tuple(argv[at + 1:]))
    return tuple(found)


def readme_lines() -> list[Line]:
    """Every code-block line of README.md that contains at least one mage command."""
    lines = []
    for number, text in _block_lines(README.read_text(encoding="utf-8")):
        commands = _mage_commands(text)
        if commands:
            lines.append(Line(number, text, commands))
    return lines


def inline_synopses() -> list[tuple[int, str]]:
    """(line, text) of every inline `mage ...` code span outside fenced blocks."""
    found = []
    inside = False
    for number, raw in enumerate(README.read_text(encoding="utf-8").splitlines(), 1):
        if FENCE.match(raw):
            inside = not inside
            continue
        if not inside:
            found.extend((number, m.group(1)) for m in INLINE.finditer(raw))
    return found


# --- the real CLI -------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def root() -> Any:
    import typer.main

    from mage_cli.cli.app import app

    return typer.main.get_command(app)


def _is_group(cmd: Any) -> bool:
    return hasattr(cmd, "commands") and hasattr(cmd, "resolve_command")


def _subcommand_path(root: Any, argv: tuple[str, ...]) -> tuple[str, ...]:
    """The leading words of argv that name (nested) subcommands."""
    path: list[str] = []
    cmd = root
    for word in argv:
        if not _is_group(cmd) or word not in cmd.commands:
            break
        path.append(word)
        cmd = cmd.commands[word]
    return tuple(path)


def parse_with_cli(root: Any, argv: tuple[str, ...]) -> None:
    """Parse argv as `mage` would, without running anything: unknown subcommands or options, missing
    arguments and values that do not convert raise the CLI's own usage errors."""
    cmd, name, args = root, "mage", list(argv)
    while True:
        ctx = cmd.make_context(name, args, resilient_parsing=False)
        if not _is_group(cmd):
            return
        rest = list(getattr(ctx, "_protected_args", None) or getattr(ctx, "protected_args", [])) + list(ctx.args)
        if not rest:
            if getattr(cmd, "invoke_without_command", False):  # `mage eval` runs itself; `compare` is its subcommand
                return
            raise AssertionError(f"`mage {' '.join(argv)}` stops at a command group ({name})")
        name, cmd, args = cmd.resolve_command(ctx, rest)
        assert cmd is not None, f"no subcommand {rest[0]!r}"


# --- 1. code blocks -----------------------------------------------------------------------------

LINES = readme_lines()


def _quick(root: Any, line: Line) -> bool:
    return all(_subcommand_path(root, argv) in QUICK for argv in line.commands) and "accelerate" not in line.text


@pytest.fixture(scope="module")
def executed(root: Any, tmp_path_factory: pytest.TempPathFactory) -> dict[int, subprocess.CompletedProcess]:
    """Run every quick line in README order in one scratch folder; results by README line."""
    work = tmp_path_factory.mktemp("readme")
    (work / "examples").symlink_to(REPO / "examples", target_is_directory=True)
    bin_dir = work / ".bin"
    bin_dir.mkdir()
    shim = bin_dir / "mage"
    shim.write_text(f'#!/usr/bin/env bash\nexec {shlex.quote(sys.executable)} -m mage_cli "$@"\n', encoding="utf-8")
    shim.chmod(0o755)
    env = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}",
               PYTHONPATH=os.pathsep.join(p for p in (str(REPO), os.environ.get("PYTHONPATH", "")) if p))
    results = {}
    for line in LINES:
        if _quick(root, line):
            results[line.number] = subprocess.run(["bash", "-o", "pipefail", "-c", line.text], cwd=work, env=env,
                                                  capture_output=True, text=True, timeout=RUN_TIMEOUT_S,
                                                  stdin=subprocess.DEVNULL)
    return results


def test_readme_has_commands():
    assert LINES, "no mage command found in README.md code blocks: has the extractor lost track of the README?"


@pytest.mark.parametrize("line", LINES, ids=[line.id for line in LINES])
def test_readme_command(line: Line, root: Any, executed: dict[int, subprocess.CompletedProcess]):
    if _quick(root, line):
        result = executed[line.number]
        assert result.returncode == 0, (f"README line {line.number} fails when run:\n  {line.text}\n"
                                        f"exit {result.returncode}; stderr: {result.stderr.strip()[-800:]}")
        return
    # Paper-scale: parse only (every subcommand, option and value must be accepted by the CLI).
    for argv in line.commands:
        try:
            parse_with_cli(root, argv)
        except Exception as err:  # the CLI's usage errors; their classes live in typer's bundled click
            pytest.fail(f"README line {line.number} does not parse: mage {shlex.join(argv)}\n  {type(err).__name__}: "
                        f"{getattr(err, 'format_message', lambda: str(err))()}")
    if "accelerate" in line.text:
        words = shlex.split(line.text, comments=True)
        if "--config_file" in words:
            config = words[words.index("--config_file") + 1]
            assert (REPO / config).is_file(), f"README line {line.number}: {config} is not in the repository"


# --- 2. inline synopses -------------------------------------------------------------------------

SYNOPSES = inline_synopses()


def _synopsis_problems(root: Any, text: str) -> list[str]:
    parts = [p.strip() for p in text.replace("\\|", "|").split("|")]
    words = parts[0].split()[1:]  # drop `mage`
    path = _subcommand_path(root, tuple(words))
    problems = []
    if words and words[0].startswith("-"):  # a root option (`mage --version`): checked against the root's own
        known = {opt for param in root.params for opt in (*param.opts, *param.secondary_opts)}
        return [f"`mage` has no option {w}" for w in words if w.startswith("--") and w not in known | {"--help"}]
    if not path:
        return [f"no subcommand {words[0] if words else ''!r}"]
    if len(words) > len(path) and re.fullmatch(r"[a-z][a-z0-9-]*", words[len(path)]) and \
            _is_group(_command(root, path)):
        problems.append(f"`mage {' '.join(path)}` has no subcommand {words[len(path)]!r}")
    # `mage library categories | show | generate`: the alternatives are siblings of the last word.
    parent = path[:-1] if len(path) > 1 else path
    for alternative in parts[1:]:
        name = alternative.split()[0] if alternative.split() else ""
        group = _command(root, parent)
        if not (_is_group(group) and name in group.commands):
            problems.append(f"`mage {' '.join(parent)}` has no subcommand {name!r}")
    cmd = _command(root, path)
    known = {opt for param in getattr(cmd, "params", []) for opt in (*param.opts, *param.secondary_opts)}
    for option in re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*)", parts[0]):
        if option != "--help" and option not in known:
            problems.append(f"`mage {' '.join(path)}` has no option {option}")
    return problems


def _command(root: Any, path: tuple[str, ...]) -> Any:
    cmd = root
    for word in path:
        cmd = cmd.commands[word]
    return cmd


@pytest.mark.parametrize("number,text", SYNOPSES, ids=[f"README:{n}:{t}" for n, t in SYNOPSES])
def test_readme_inline_synopsis(number: int, text: str, root: Any):
    problems = _synopsis_problems(root, text)
    assert not problems, f"README line {number}, `{text}`: " + "; ".join(problems)


# --- the extractor itself ------------------------------------------------------------------------

def test_extractor_splits_chains_and_launchers():
    assert _mage_commands('mage plan h.yaml --goal "a=b" | mage sim h.yaml') == \
        (("plan", "h.yaml", "--goal", "a=b"), ("sim", "h.yaml"))
    assert _mage_commands("mage synth-plans x/*.yaml --tasks 2 > p.jsonl && mage inject p.jsonl > c.jsonl  # note") == \
        (("synth-plans", "x/*.yaml", "--tasks", "2"), ("inject", "p.jsonl"))
    assert _mage_commands("accelerate launch --config_file c.yaml -m mage_cli train d --out r") == \
        (("train", "d", "--out", "r"),)
    assert _mage_commands("python -m pytest -q") == ()


def test_parse_with_cli_rejects_what_mage_rejects(root: Any):
    parse_with_cli(root, ("library", "generate", "--count", "2120", "--out", "build/library"))
    for bad in (("library", "generat"), ("train", "d", "--out", "r", "--steps", "many"),
                ("eval", "--no-such-option"), ("plan",)):
        with pytest.raises(Exception):  # typer's bundled click.UsageError subclasses
            parse_with_cli(root, bad)


def test_synopsis_check_flags_unknown_names(root: Any):
    assert _synopsis_problems(root, "mage eval --track ... [--model DIR]") == []
    assert _synopsis_problems(root, "mage eval --no-such-option")
    assert _synopsis_problems(root, "mage library categories \\| show \\| no-such-subcommand")
    assert _synopsis_problems(root, "mage no-such-command FILE")
