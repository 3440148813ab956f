"""`mage train` and the `hf` planner: a tiny model trains, its loss falls, it resumes exactly, and a
reloaded checkpoint writes parseable (and, constrained, executable) actions."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mage_cli.cli.app import main
from mage_cli.train.planner import HFPlanner
from mage_cli.eval.planners import GroundQuery, PlanQuery, StepQuery, get_planner
from mage_cli.eval.tracks import parse_box
from mage_cli.hag.io import load_hag
from mage_cli.plan.text import parse_plan
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.train.decode import BoxConstraint, TokenTrie, reachable_actions
from mage_cli.train.loop import TrainConfig, TrainError, Trainer
from mage_cli.train.tokenizer import encode_lines, train_tokenizer


@pytest.fixture(scope="module")
def dataset(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("train") / "ds"
    assert main(["dataset", "build", "--out", str(out), "--count", "6", "--tasks", "8", "--jobs", "1",
                 "--categories", "microwave,toaster,dishwasher", "--no-observations"]) == 0
    return out


def _config(dataset: Path, out: Path, steps: int, **extra) -> TrainConfig:
    settings = dict(size="micro", batch_size=8, lr=3e-3, warmup=3, save_every=1000, vocab_size=1024)
    return TrainConfig(dataset=str(dataset), out=str(out), steps=steps, **{**settings, **extra})


@pytest.fixture(scope="module")
def trained(dataset: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    out = tmp_path_factory.mktemp("run") / "run"
    trainer = Trainer(_config(dataset, out, 40))
    trainer.setup()
    return out, trainer.train()


def test_loss_falls_and_checkpoint_is_complete(trained: tuple[Path, dict]) -> None:
    out, state = trained
    losses = state["losses"]
    assert len(losses) == 40
    assert sum(losses[-5:]) / 5 < 0.7 * sum(losses[:5]) / 5
    files = {p.name for p in (out / "last").iterdir()}
    assert {"config.json", "model.safetensors", "tokenizer.json", "trainer_state.json",
            "training_state.safetensors"} <= files
    assert not any(name.endswith((".bin", ".pt", ".pkl")) for name in files)
    saved = json.loads((out / "last" / "trainer_state.json").read_text())
    assert saved["step"] == 40 and saved["data"]["files"] and saved["config"]["size"] == "micro"


def test_resume_continues_exactly(dataset: Path, tmp_path: Path) -> None:
    straight = Trainer(_config(dataset, tmp_path / "a", 6))
    straight.setup()
    straight.train()
    first = Trainer(_config(dataset, tmp_path / "b", 6))
    first.setup()
    first.train(max_seconds=0.0)  # stops after one step, as an interrupted run would
    again = Trainer(_config(dataset, tmp_path / "b", 6))
    again.setup()
    assert again.resumed and again.state["step"] == 1
    again.train()
    assert (tmp_path / "a" / "last" / "model.safetensors").read_bytes() == \
        (tmp_path / "b" / "last" / "model.safetensors").read_bytes()


def test_resume_refuses_other_settings(dataset: Path, tmp_path: Path) -> None:
    trainer = Trainer(_config(dataset, tmp_path / "r", 2))
    trainer.setup()
    trainer.train()
    with pytest.raises(TrainError, match="other settings"):
        Trainer(_config(dataset, tmp_path / "r", 2, lr=1e-4)).setup()


def test_no_aux_drops_objectives(dataset: Path, tmp_path: Path) -> None:
    trainer = Trainer(_config(dataset, tmp_path / "n", 1, no_aux=("alignment", "part_state")))
    trainer.setup()
    assert set(trainer.counts) == {"grounding", "open_loop", "closed_loop", "key_steps"}
    with pytest.raises(TrainError, match="not an auxiliary objective"):
        _config(dataset, tmp_path / "x", 1, no_aux=("grounding",)).check()


def test_cli_bad_no_aux_is_one_line(dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["train", str(dataset), "--out", str(tmp_path / "c"), "--no-aux", "alignmnt"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "alignmnt" in err[0] and "fix:" in err[0]


@pytest.mark.parametrize("spec", ["grounding", "groundng=2", "grounding=-1"])
def test_cli_bad_weight_is_one_line(dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], spec: str) -> None:
    assert main(["train", str(dataset), "--out", str(tmp_path / "w"), "--weight", spec]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and spec in err[0] and "fix:" in err[0]


def test_stage_two_on_own_checkpoint_keeps_image_size_and_weights(trained: tuple[Path, dict], dataset: Path,
                                                                 tmp_path: Path) -> None:
    out, _ = trained
    config = _config(dataset, tmp_path / "s2", 2, base=str(out / "last"), freeze_vision=False,
                     weights={"grounding": 5.0, "open_loop": 1.0})
    trainer = Trainer(config)
    trainer.setup()
    assert trainer.encoder.images.image_size == 56  # the micro checkpoint's, not 224
    assert {s.objective for s in trainer.order} <= {"grounding", "open_loop"}
    assert any(p.requires_grad for n, p in trainer.model.named_parameters() if ".visual." in f".{n}")
    trainer.train()
    saved = json.loads((tmp_path / "s2" / "last" / "trainer_state.json").read_text())
    assert saved["image_size"] == 56 and saved["config"]["weights"]["grounding"] == 5.0


def _hag(dataset: Path):
    return load_hag(next((dataset / "library").glob("*/hag.yaml")))


@pytest.mark.parametrize("constrain", ["state", "grammar"])
def test_reloaded_checkpoint_writes_valid_actions(trained: tuple[Path, dict], dataset: Path, constrain: str) -> None:
    out, _ = trained
    planner = get_planner("hf", path=str(out), constrain=constrain, temperature=0.1, max_new_tokens=120)
    hag = _hag(dataset)
    sim = Simulator(hag)
    initial = sim.to_dict(sim.initial_state())
    text = planner.plan(PlanQuery(hag=hag, instruction="Start the appliance.", initial=initial))
    actions = parse_plan(text)  # raises on any malformed line
    assert actions
    if constrain == "state":
        _, done, refusal = sim.run(sim.initial_state(), actions)
        assert refusal is None and done == len(actions)
    else:
        allowed = set(reachable_actions(sim, sim.initial_state()))
        assert all(str(a) in allowed for a in actions)
    step = planner.next_action(StepQuery(hag=hag, instruction="Start the appliance.", reference_plan=text,
                                         history=(), state=initial, initial=initial))
    assert len(parse_plan(step)) == 1


def test_ground_answers_a_box(trained: tuple[Path, dict], dataset: Path) -> None:
    out, _ = trained
    planner = HFPlanner(str(out))
    hag = _hag(dataset)
    image = next((dataset / "library" / hag.id / "views").rglob("front.png"))
    box = parse_box(planner.ground(GroundQuery(hag=hag, part=hag.parts[0].name, image=str(image))))
    assert box is not None and len(box) == 4


def test_unconstrained_output_never_crashes_the_planner(trained: tuple[Path, dict], dataset: Path) -> None:
    out, _ = trained
    planner = HFPlanner(str(out), constrain="none", temperature=0, max_new_tokens=30)
    hag = _hag(dataset)
    assert isinstance(planner.plan(PlanQuery(hag=hag, instruction="Do it.")), str)


def test_tokenizer_spells_digits_one_by_one_and_lines_alone() -> None:
    tok = train_tokenizer(["rotate(timer knob, 10min, clockwise 120°)\npress(start button, 12)"] * 20, 300)
    pieces = tok.convert_ids_to_tokens(tok.encode("press(start button, 123)", add_special_tokens=False))
    assert [p for p in pieces if any(c.isdigit() for c in p)] == ["1", "2", "3"]
    two = "open(door)\nclose(door)"
    assert encode_lines(tok, two) == tok.encode("open(door)", add_special_tokens=False) + \
        tok.encode("\n", add_special_tokens=False) + tok.encode("close(door)", add_special_tokens=False)
    assert tok.decode(encode_lines(tok, two)) == two


def test_token_trie_and_box_form() -> None:
    trie = TokenTrie()
    trie.add([1, 2, 3])
    trie.add([1, 2])
    assert trie.step([1]) == ([2], False)
    assert trie.step([1, 2]) == ([3], True)
    assert trie.step([4]) is None
    box = BoxConstraint.__new__(BoxConstraint)  # the form check needs no tokenizer
    box.limit = 224
    for text, ok in [("", True), ("[12, 3", True), ("[12, 3, 14, 5]", True), ("[1234", False),
                     ("[12,3", False), ("[1, 2, 3, 4]]", False),
                     ("[12, 30, 4", True),        # 4 may still grow to 40..49 > 12
                     ("[12, 30, 4,", False),      # x2 = 4 is not right of x1 = 12
                     ("[12, 30, 40, 30]", False),  # y2 must exceed y1
                     ("[12, 30, 225", False),      # outside a 224-pixel image
                     ("[224, ", False),            # no room for x2 > x1
                     ("[12, 30, 40, 31]", True)]:
        assert box._prefix_ok(text) is ok, text


def test_hf_planner_without_checkpoint_is_a_clear_error(tmp_path: Path) -> None:
    from mage_cli.eval.planners import PlannerError

    with pytest.raises(PlannerError, match="needs a checkpoint"):
        HFPlanner(None)
    with pytest.raises(PlannerError, match="not a model directory"):
        HFPlanner(str(tmp_path))


def test_base_checkpoint_with_lora_and_frozen_vision(trained: tuple[Path, dict], dataset: Path, tmp_path: Path) -> None:
    base, _ = trained
    config = _config(dataset, tmp_path / "lora", 3, base=str(base / "last"), lora=4, freeze_vision=True)
    trainer = Trainer(config)
    trainer.setup()
    trainable = {n for n, p in trainer.model.named_parameters() if p.requires_grad}
    assert trainable and all("lora_" in n for n in trainable)
    trainer.train()
    assert (tmp_path / "lora" / "last" / "adapter").is_dir()
    planner = HFPlanner(str(tmp_path / "lora"), max_new_tokens=40)
    hag = _hag(dataset)
    assert isinstance(planner.plan(PlanQuery(hag=hag, instruction="Start it.")), str)


def test_manual_page_images_and_observation_images_as_inputs(dataset: Path, tmp_path: Path) -> None:
    config = _config(dataset, tmp_path / "pages", 2, manual="digest,pages", max_pages=2)
    trainer = Trainer(config)
    trainer.setup()
    sample = trainer.order[0]
    assert sample.prompt.count("<|image|>") == len(sample.images) and all(Path(p).exists() for p in sample.images)
    trainer.train()
    planner = HFPlanner(str(tmp_path / "pages"), max_new_tokens=20)
    hag = _hag(dataset)
    pages = tuple(str(p) for p in sorted((dataset / "library" / hag.id / "pages").glob("page-*.png")))
    assert isinstance(planner.plan(PlanQuery(hag=hag, instruction="Start it.", manual_images=pages)), str)
    with pytest.raises(Exception, match="page images"):
        HFPlanner(str(tmp_path / "pages")).plan(PlanQuery(hag=hag, instruction="Start it."))


def test_follow_samples_teach_the_next_plan_step_at_undisturbed_states(dataset: Path) -> None:
    from mage_cli.train.samples import DatasetReader, build_samples

    reader = DatasetReader(dataset)
    samples = build_samples(reader, ("closed_loop",), images=False)["closed_loop"]
    follow = [s for s in samples if s.id.rsplit("-", 1)[-1][:1] == "f" and s.id.rsplit("-f", 1)[-1].isdigit()]
    assert follow, "no follow samples"
    tasks = {json.loads(line)["id"]: json.loads(line) for line in (dataset / "tasks.jsonl").read_text().splitlines()}
    for sample in follow:
        task_id, done = sample.id.rsplit("-f", 1)
        lines = tasks[task_id]["plan_text"].splitlines()
        assert sample.answer == lines[int(done)]
        assert sample.prompt.count("[x]") == int(done)  # the ticks stop right before the answer


def test_plan_ticks_skip_corrections_between_plan_steps() -> None:
    from mage_cli.train.prompts import plan_progress, step_prompt

    plan = ["open(door)", "press(start button, 1)", "close(door)"]
    assert plan_progress(plan, ["open(door)", "close(door)", "open(door)", "press(start button, 1)"]) == 2
    prompt = step_prompt("", "Observation: x", "go", "\n".join(plan), ["open(door)", "close(door)", "open(door)"])
    assert "[x] open(door)\n[ ] press(start button, 1)\n[ ] close(door)" in prompt


def test_monitoring_follows_the_plan_until_the_state_deviates(trained: tuple[Path, dict], dataset: Path) -> None:
    out, _ = trained
    hag = _hag(dataset)
    sim = Simulator(hag)
    start = sim.initial_state()
    plan = next(str(a) for a in reachable_actions(sim, start) if sim.apply(start, a).state != start)
    after = sim.apply(start, plan).state
    initial, moved = sim.to_dict(start), sim.to_dict(after)
    monitored = get_planner("hf", path=str(out), constrain="state", temperature=0.0)
    plain = get_planner("hf", path=str(out), constrain="state", temperature=0.0, monitor=False)

    def ask(planner, state, history=()):
        return planner.next_action(StepQuery(hag=hag, instruction="Do it.", reference_plan=f"{plan}\n{plan}",
                                             history=history, state=state, initial=initial))

    # the state is as the plan predicts: its next step, verbatim
    assert ask(monitored, initial) == plan and ask(monitored, moved, (plan,)) == plan
    # after the first step the plan predicts `moved`; the initial state deviates, so the model answers
    assert ask(monitored, initial, (plan,)) == ask(plain, initial, (plan,))


def test_manual_text_comes_from_the_library_files(dataset: Path, tmp_path: Path) -> None:
    import shutil

    from mage_cli.library.manual import page_texts
    from mage_cli.synth.stats import DatasetError
    from mage_cli.train.samples import DatasetReader, InputConfig

    hag = _hag(dataset)
    block, _ = DatasetReader(dataset, InputConfig(manual="text", max_manual_chars=1 << 20)).manual(hag.id)
    assert block == "Manual text:\n" + "\n".join(page_texts(dict(hag.raw)))  # the files hold what the writer writes
    copy = tmp_path / "ds"
    shutil.copytree(dataset, copy)
    text_file = copy / "library" / hag.id / hag.raw["pages"][0]["text_file"]
    text_file.write_text("A page edited on disk.\n", encoding="utf-8")
    block, _ = DatasetReader(copy, InputConfig(manual="text")).manual(hag.id)
    assert block.startswith("Manual text:\nA page edited on disk.\n")
    text_file.unlink()
    with pytest.raises(DatasetError, match="--manual text reads the page text files") as err:
        DatasetReader(copy, InputConfig(manual="text")).manual(hag.id)
    assert err.value.where == str(text_file) and "--no-manuals" in err.value.fix


def test_hf_planner_loads_lazily_from_the_registry() -> None:
    from mage_cli.eval.planners import planners

    assert planners.get("hf") is HFPlanner and HFPlanner.__module__ == "mage_cli.train.planner"
