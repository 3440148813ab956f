"""`mage annotate HAG...`: fill part boxes from pybullet renders and write grounding samples; `mage annotate FOLDER`:
the draft of a collected manual (offline, or by a chat model with --llm)."""

from __future__ import annotations

import os
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Optional

import typer

from mage_cli.cli.console import check_output_dir, hag_inputs, log
from mage_cli.errors import HagError
from mage_cli.extras import requires_extra

if TYPE_CHECKING:  # typed names only: the CLI imports the annotator when a command runs
    from mage_cli.annotate.llm import Chat
    from mage_cli.annotate.source import CollectedManual

DEFAULT_KEY_ENV = "OPENAI_API_KEY"


def _read(path: Path) -> dict:
    from mage_cli.hag.io import load_hag

    if not path.is_file():
        raise HagError("no such file", where=str(path), fix="check the path")
    return dict(load_hag(path).raw)


def _collected_folders(items: list[str] | None) -> tuple[list[Path], list[str]]:
    """(the `mage collect` manual folders among the inputs, the other inputs). A collect output folder
    (with its manifest) stands for each manual folder in it."""
    folders: list[Path] = []
    rest: list[str] = []
    for item in items or []:
        path = Path(item)
        if _is_collected(path):
            folders.append(path)
        elif path.is_dir() and (path / "manifest.jsonl").is_file():
            folders.extend(sorted(p.parent for p in path.glob("*/hag.yaml") if _is_collected(p.parent)))
        else:
            rest.append(item)
    return folders, rest


def _is_collected(folder: Path) -> bool:
    """A manual folder `mage collect` wrote: its hag.yaml is a draft of stage collected (a library
    appliance's folder has a hag.yaml and pages too, but a finished HAG, which is rendered as before)."""
    draft_path = folder / "hag.yaml"
    if not (folder.is_dir() and draft_path.is_file() and (folder / "pages").is_dir()):
        return False
    import yaml

    try:
        data = yaml.safe_load(draft_path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return False
    draft = data.get("draft") if isinstance(data, dict) else None
    return isinstance(draft, dict) and draft.get("stage") == "collected"


def _kinds(kinds: list[str]) -> str:
    """` (button 3, door 1)`: the parts' kinds, most common first ('' for none)."""
    text = ", ".join(f"{k} {n}" for k, n in sorted(Counter(kinds).items(), key=lambda x: (-x[1], x[0])))
    return f" ({text})" if text else ""


def _annotate_manuals(folders: list[Path], llm: Optional[_Llm] = None) -> None:
    """Propose the draft of each collected manual (offline, or written by the model with --llm):
    FOLDER/annotated.yaml, beside collect's draft, written only once the draft passes."""
    from mage_cli.annotate.draft import annotate_collected, layers_summary
    from mage_cli.annotate.source import read_collected
    from mage_cli.hag.io import save_hag
    from mage_cli.hag.validate import check_hag

    for folder in folders:
        manual = read_collected(folder)
        if llm is not None:
            _annotate_with_llm(manual, llm)
            continue
        draft, parts = annotate_collected(manual)
        problems = check_hag(draft)
        if problems:
            raise HagError(f"the annotated draft fails validation: {problems[0].message}", where=str(folder),
                           fix="report this as a bug in mage annotate")
        save_hag(draft, folder / "annotated.yaml")
        typer.echo(f"annotated {folder}: {len(parts)} part(s) proposed{_kinds([p.kind for p in parts])}; "
                   f"{layers_summary(draft)} -> {folder / 'annotated.yaml'}")


@dataclass(frozen=True)
class _Llm:
    """--llm and its options, checked before any work."""

    backend: str
    client: Chat
    repair_rounds: int


def _llm_options(llm: str | None, endpoint: str | None, model: str | None, repair_rounds: int, timeout: float,
                 api_key_env: str) -> Optional[_Llm]:
    """The chat client --llm asks for (None without --llm); one-line errors for what cannot work."""
    from mage_cli.errors import MageError, ResolveError

    if llm is None:
        for option, value in (("--endpoint", endpoint), ("--model", model)):
            if value is not None:
                raise MageError(f"{option} is an option of --llm", where=option, fix=f"add --llm openai, or drop {option}")
        return None
    from mage_cli.annotate.llm import ANNOTATE_LLMS
    from mage_cli.cli.console import require_endpoint

    try:
        factory = ANNOTATE_LLMS.get(llm)
    except ResolveError as err:
        raise ResolveError(err.message, where="--llm", fix=err.fix) from None
    backend = llm.strip().lower()
    require_endpoint("--llm", backend, endpoint)
    key = os.environ.get(api_key_env, "")
    if not key and api_key_env != DEFAULT_KEY_ENV:  # naming a variable says a key is needed; a local server needs none
        raise MageError(f"the environment variable {api_key_env} is not set", where="--api-key-env",
                        fix=f"export {api_key_env}=<key>, or drop --api-key-env")
    return _Llm(backend, factory(endpoint, model or "gpt-4o-mini", key, timeout), repair_rounds)


def _annotate_with_llm(manual: CollectedManual, llm: _Llm) -> None:
    """One manual's draft written by the model, saved once it passes every check."""
    from mage_cli.annotate.llm import annotate_with_llm
    from mage_cli.hag.io import save_hag

    result = annotate_with_llm(manual, llm.client, backend=llm.backend, repair_rounds=llm.repair_rounds,
                               progress=log)
    out = manual.folder / "annotated.yaml"
    save_hag(result.draft, out)
    parts = result.draft["parts"]
    typer.echo(f"annotated {manual.folder}: {len(parts)} part(s) proposed{_kinds([p['kind'] for p in parts])} by "
               f"{llm.backend}:{llm.client.model} in {result.rounds} answer(s), quotes {result.quotes_kept} kept, "
               f"{result.quotes_dropped} dropped -> {out}")


def annotate(
    hags: Annotated[Optional[list[str]], typer.Argument(help="HAG files, folders or globs, or manual folders `mage collect` wrote; none or '-': read paths from stdin.")] = None,
    views: Annotated[str, typer.Option(help="Comma-separated views to render: front, oblique, top.")] = "front,oblique,top",
    size: Annotated[int, typer.Option(min=16, max=4096, help="Image side in pixels.")] = 224,
    out: Annotated[Path, typer.Option("--out", "-o", help="Folder for images, grounding.jsonl and annotated HAGs.")] = Path("annotated"),
    in_place: Annotated[bool, typer.Option("--in-place", help="Overwrite the input HAGs (atomically) instead of writing DIR/<id>.yaml.")] = False,
    llm: Annotated[Optional[str], typer.Option("--llm", help="Manual folders: a chat model writes the draft (openai: an OpenAI-compatible endpoint).")] = None,
    endpoint: Annotated[Optional[str], typer.Option(help="--llm: the endpoint's base URL (.../v1); default OPENAI_BASE_URL.")] = None,
    model: Annotated[Optional[str], typer.Option(help="--llm: the chat model's name (default gpt-4o-mini).")] = None,
    repair_rounds: Annotated[int, typer.Option("--repair-rounds", min=0, max=10, help="--llm: how often a rejected answer goes back to the model with its problems.")] = 2,
    llm_timeout: Annotated[float, typer.Option("--llm-timeout", min=0.1, help="--llm: seconds to wait for one answer.")] = 300.0,
    api_key_env: Annotated[str, typer.Option("--api-key-env", help="--llm: the environment variable that holds the API key (a local server needs none).")] = DEFAULT_KEY_ENV,
) -> None:
    """Render each appliance, write per-view part boxes into its HAG and grounding samples to DIR/grounding.jsonl.

    A manual folder from `mage collect` instead gets a HAG draft proposed from the manual: parts from its
    legends and control descriptions, each part's settings and moves, guards, what buttons do, interlocks,
    rules, the program and objects from its operating pages, each with the page, span and text it was read
    from: FOLDER/annotated.yaml. With --llm
    a chat model writes it (parts, states, variables, logic), checked and sent back with its problems."""
    chat = _llm_options(llm, endpoint, model, repair_rounds, llm_timeout, api_key_env)
    folders, hags = _collected_folders(hags)
    if chat is not None and not folders:
        raise HagError("--llm writes drafts of collected manuals, and no input is one", where="--llm",
                       fix="pass a manual folder `mage collect` wrote (or its --out folder), or drop --llm")
    if folders:
        _annotate_manuals(folders, chat)
        if not hags:
            return
    from mage_cli.hag.io import save_hag
    from mage_cli.hag.validate import check_hag
    from mage_cli.synth.jsonl import write_records

    with requires_extra("mage annotate"):
        from mage_cli.sim.bullet.annotate import annotate_hag, laid_out_parts, parse_views

    check_output_dir(out)
    paths = hag_inputs(hags, "mage annotate examples/hag/*.yaml --out out/")
    chosen = parse_views(views)
    samples = []
    for path in paths:
        raw = _read(path)
        drawn = set(laid_out_parts(raw))
        undrawn = [p["id"] for p in raw["parts"] if p["id"] not in drawn]
        try:
            data, found = annotate_hag(raw, views=chosen, size=size, out_dir=out)
        except HagError as err:
            raise HagError(err.message, where=str(path), fix=err.fix) from None
        if undrawn:
            log(f"warning: {path}: {len(undrawn)} part(s) without a layout get no rendered box and keep the boxes "
                f"they have: {', '.join(undrawn[:8])}{' ...' if len(undrawn) > 8 else ''}")
        problems = check_hag(data)
        if problems:
            raise HagError(f"annotated HAG fails validation: {problems[0]}", where=str(path),
                           fix="report this as a bug in mage annotate")
        save_hag(data, path if in_place else out / f"{data['id']}.yaml")
        samples.extend(found)
    count = write_records(samples, out / "grounding.jsonl")
    log(f"{count} grounding samples from {len(paths)} appliance(s) in {len(chosen)} view(s) -> {out}")


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("annotate")(annotate)
