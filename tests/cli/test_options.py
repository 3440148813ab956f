"""Options derived from config dataclasses: defaults, help, ranges, choices, the constructed config,
the shared --categories parser, and the real configs' declarations."""

from __future__ import annotations

import dataclasses
import inspect
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Optional

import pytest
import typer
from typer.testing import CliRunner

from mage_cli.cli.options import derive, leaves
from mage_cli.config import field_default, setting
from mage_cli.errors import MageError, ResolveError
from mage_cli.eval.config import EvalConfig, HFOptions, OpenAIOptions
from mage_cli.library.config import BuildConfig, parse_categories
from mage_cli.library.registry import ALL_CATEGORIES
from mage_cli.synth.config import DatasetConfig
from mage_cli.train.config import DEFAULT_WEIGHTS, TrainConfig, TrainError


@dataclass(frozen=True)
class Inner:
    depth: int = setting(3, min=1, max=9, help="How deep.")
    hidden: str = setting("kept", cli=False)


@dataclass(frozen=True)
class Sample:
    name: str = setting(argument=True, help="The sample's name.")
    count: int = setting(2, min=1, help="How many of them.")
    ratio: float = setting(0.5, min=0.0, max=1.0, help="A share.")
    mode: str = setting("fast", choices=("fast", "slow"), help="Which mode.")
    verbose: bool = setting(False, help="Say more.")
    tags: tuple[str, ...] = setting((), names=("--tag",), cli_type=Optional[list[str]], cli_default=None,
                                    parse=lambda v: tuple(v or ()), help="A tag (repeatable).")
    inner: Inner = setting(default_factory=lambda: Inner(depth=4))
    secret: int = setting(7, cli=False)


def _app(seen: list) -> typer.Typer:
    app = typer.Typer(pretty_exceptions_enable=False, rich_markup_mode=None)

    @app.command("go")
    @derive
    def go(config: Sample, extra: Annotated[int, typer.Option(help="Not a config field.")] = 1) -> None:
        """Go somewhere."""
        seen.append((config, extra))

    @app.command("other")
    def other() -> None:
        """A second command, so that `go` is a subcommand."""

    return app


def _run(args: list[str]) -> tuple[int, str, list]:
    seen: list = []
    result = CliRunner().invoke(_app(seen), args)
    return result.exit_code, result.output, seen


def test_defaults_equal_the_dataclass_defaults():
    code, _, seen = _run(["go", "x"])
    assert code == 0
    config, extra = seen[0]
    assert config == Sample(name="x", inner=Inner(depth=4)) and extra == 1
    assert config.inner.hidden == "kept" and config.secret == 7


def test_values_construct_the_config_through_parse():
    code, _, seen = _run(["go", "y", "--count", "5", "--ratio", "1", "--mode", "slow", "--verbose",
                          "--tag", "a", "--tag", "b", "--depth", "9", "--extra", "3"])
    assert code == 0
    assert seen[0] == (Sample(name="y", count=5, ratio=1.0, mode="slow", verbose=True, tags=("a", "b"),
                              inner=Inner(depth=9)), 3)


def test_help_shows_every_offered_field_with_its_text():
    code, text, _ = _run(["go", "--help"])
    assert code == 0
    for phrase in ("The sample's name.", "How many of them.", "--verbose / --no-verbose", "--tag", "How deep.",
                   "Not a config field.", "Go somewhere."):
        assert phrase in " ".join(text.split()), phrase
    assert "--secret" not in text and "--hidden" not in text


@pytest.mark.parametrize("args", [["--count", "0"], ["--ratio", "1.5"], ["--depth", "10"], ["--mode", "medium"],
                                  ["--count", "abc"]])
def test_a_range_or_choice_violation_is_a_usage_error(args):
    code, text, seen = _run(["go", "x", *args])
    assert code == 2 and not seen
    assert "Invalid value" in text


def test_a_missing_argument_is_a_usage_error():
    code, text, seen = _run(["go"])
    assert code == 2 and not seen and "Missing argument" in text


@dataclass(frozen=True)
class Clash:
    count: int = setting(1, help="Offered by Sample too.")


def test_a_name_offered_twice_is_refused():
    def twice(a: Sample, b: Clash) -> None: ...

    with pytest.raises(TypeError, match="count"):
        derive(twice)


def test_derived_signature_is_what_typer_reads():
    def go(config: Sample) -> None: ...

    params = inspect.signature(derive(go)).parameters
    assert list(params) == ["name", "count", "ratio", "mode", "verbose", "tags", "depth"]


# --- the shared --categories parser -------------------------------------------------------------

def test_categories_default_normalise_and_refuse():
    assert parse_categories(None) == ALL_CATEGORIES
    assert parse_categories(None, default=()) == ()
    assert parse_categories("microwave, Washing-Machine,") == ("microwave", "washing_machine")
    with pytest.raises(ResolveError) as err:
        parse_categories("microwav")
    assert "did you mean 'microwave'" in err.value.one_line()
    with pytest.raises(ResolveError, match="names no category"):
        parse_categories(" , ")
    with pytest.raises(MageError, match="no mage-bench items"):
        parse_categories("dishwasher", bench_only=True)
    assert parse_categories("oven", bench_only=True) == ("oven",)


# --- the real configs ---------------------------------------------------------------------------

def _defaults(cls: type) -> dict:
    """CLI default of every offered field, by parameter name."""
    return {leaf.name: leaf.default for leaf in leaves(cls)}


def test_train_options_keep_their_defaults_and_build_the_same_config():
    defaults = _defaults(TrainConfig)
    for field in dataclasses.fields(TrainConfig):
        if field.name in ("dataset", "out", "weight_decay"):
            continue
        if field.name in ("no_aux", "weights", "freeze_vision"):  # None: decided by parse/from_cli
            assert defaults[field.name] is None
        else:
            assert defaults[field.name] == field_default(field), field.name
    seen: list = []
    app = typer.Typer()

    @app.command("train")
    @derive
    def train(config: TrainConfig) -> None:
        seen.append(config)

    app.command("x")(lambda: None)
    assert CliRunner().invoke(app, ["train", "d", "-o", "o"]).exit_code == 0
    assert seen[-1] == TrainConfig(dataset="d", out="o")
    assert CliRunner().invoke(app, ["train", "d", "-o", "o", "--base", "b", "--weight", "grounding=8"]).exit_code == 0
    assert seen[-1] == TrainConfig(dataset="d", out="o", base="b", freeze_vision=True,
                                   weights={**DEFAULT_WEIGHTS, "grounding": 8.0})
    with pytest.raises(TrainError, match="is not NAME=W"):
        TrainConfig.__dataclass_fields__["weights"].metadata["mage.setting"].parse(["nosuch=1"])


def test_dataset_config_composes_the_library_config():
    config = DatasetConfig(out=Path("d"), library=BuildConfig(out=Path("elsewhere"), count=3))
    assert config.library.out == Path("d") / "library" and config.library.count == 3
    assert DatasetConfig(out=Path("d")).library.boxes is True and BuildConfig(out=Path("l")).boxes is False
    # the manifest keeps its keys and their order
    assert list(config.identity()) == ["count", "tasks_per_appliance", "seed", "categories", "manuals", "images",
                                       "none_share", "boxes", "observations", "observation_view", "observation_size",
                                       "split"]
    names = [leaf.name for leaf in leaves(DatasetConfig)]
    assert names == ["out", "count", "seed", "categories", "manuals", "images", "jobs", "executor", "ray_address",
                     "boxes", "split", "tasks_per_appliance", "observations"]


def test_eval_config_gives_each_planner_its_declared_options():
    hf = HFOptions(path=Path("ckpt"), threads=3)
    assert EvalConfig.from_cli({"planner": "oracle", "hf": hf}).planner == "hf"
    assert EvalConfig.from_cli({"planner": "random", "hf": hf}).planner == "random"
    assert EvalConfig(planner="hf", hf=hf).planner_options() == {
        "path": "ckpt", "constrain": "state", "temperature": 0.1, "threads": 3, "monitor": True}
    assert EvalConfig(planner="openai", openai=OpenAIOptions(endpoint="http://x")).planner_options() == {
        "endpoint": "http://x"}
    assert EvalConfig(planner="random").planner_options() == {}
    assert [leaf.name for leaf in leaves(EvalConfig)][-7:] == ["endpoint", "model", "path", "constrain",
                                                               "temperature", "threads", "monitor"]


def test_planner_options_name_constructor_parameters():
    from mage_cli.train.planner import HFPlanner
    from mage_cli.eval.openai_planner import OpenAIPlanner

    for planner in (HFPlanner, OpenAIPlanner):
        accepted = inspect.signature(planner.__init__).parameters
        assert planner.Options is not None
        assert {f.name for f in dataclasses.fields(planner.Options)} <= set(accepted), planner


# --- the real commands keep every option ---------------------------------------------------------

# every option of these commands before they were derived from their configs (name, default, required,
# range, repeatable), as the hand-written signatures declared them
BEFORE = {
    'dataset build': [
        '--boxes/--no-boxes True',
        '--categories None',
        '--count 2120 range 1,None',
        "--executor 'local'",  # added with the executors (issue 17): local or ray
        '--ray-address None',
        '--images/--no-images True',
        '--jobs 0 range 0,None',
        '--manuals/--no-manuals True',
        '--observations/--no-observations None',
        '--out/-o None required',
        '--seed 0',
        "--split 'all'",
        '--tasks 26 range 1,None',
        '--yes False',
    ],
    'eval': [
        "--bench PosixPath('build/mage-bench')",
        '--bench-version None',  # added with mage-bench-3 (issue 12): score against an older version's lock
        '--categories None',
        '--concurrency 1 range 1,256',  # added with issue 17: openai queries in flight at once
        "--constrain 'state'",
        '--endpoint None',
        "--executor 'local'",  # added with the executors (issue 17): local or ray
        '--ray-address None',
        '--fresh False',
        '--images None',
        '--jobs 1 range 1,None',
        '--limit None range 1,None',
        '--model None',
        '--model-name None',
        '--monitor/--no-monitor True',
        '--no-images False',
        '--out None',
        "--planner 'oracle'",
        '--temperature 0.1 range 0.0,10.0',
        '--threads 0 range 0,None',
        "--track 'all'",
    ],
    'library generate': [
        '--boxes/--no-boxes False',
        '--categories None',
        '--count 2120 range 1,None',
        "--executor 'local'",  # added with the executors (issue 17): local or ray
        '--ray-address None',
        '--force/--no-force False',
        '--images/--no-images True',
        '--jobs 0 range 0,None',
        '--manuals/--no-manuals True',
        '--out/-o None required',
        '--seed 0',
        "--split 'all'",
        '--yes False',
    ],
    'train': [
        '--base None',
        '--batch-size 16 range 1,None',
        '--bf16/--no-bf16 False',
        '--freeze-vision/--train-vision None',
        '--grad-accum 1 range 1,None',
        '--lora 0 range 0,None',
        '--lr 0.001 range 0.0,None',
        "--manual 'digest'",
        '--max-length 768 range 16,None',
        '--max-minutes None range 0.0,None',
        '--max-pages 4 range 1,None',
        '--no-aux None multiple',
        "--observation 'text'",
        '--out/-o None required',
        '--save-every 200 range 1,None',
        '--seed 0',
        "--size 'tiny'",
        '--steps 1000 range 1,None',
        '--threads 2 range 1,None',
        '--until-step None range 1,None',
        '--vocab-size 4096 range 256,None',
        '--warmup 50 range 0,None',
        '--weight None multiple',
        'DATASET None required',
    ],
}


def _option_rows(command: Any) -> list[str]:
    rows = []
    for p in command.params:
        name = p.name.upper() if p.param_type_name == "argument" else "/".join(p.opts + p.secondary_opts)
        rows.append(f"{name} {p.default!r}" + (" required" if p.required else "")
                    + ("" if (p.min, p.max) == (None, None) else f" range {p.min},{p.max}")
                    + (" multiple" if p.multiple else ""))
    return sorted(rows)


@pytest.mark.parametrize("path", sorted(BEFORE))
def test_derived_commands_keep_their_options(path: str):
    from mage_cli.cli.app import app

    command = typer.main.get_command(app)
    for word in path.split():
        command = command.commands[word]
    assert _option_rows(command) == sorted(BEFORE[path])
