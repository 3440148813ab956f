"""A robot episode: the closed loop (planner -> primitive -> joints read back -> planner) or a given plan
run open loop, and what it leaves in its folder.

Outputs (each written atomically): `steps.jsonl` (one record per action: the action, the primitive's
result, the registered HAG actions, the state, simulated seconds), `episode.json` (task, planner,
noise, seed, placement, outcome), `timings.json` (wall-clock seconds: the only file that differs between
two runs of the same seed), `observations/step_NNN.png` (what the planner was shown), `episode.gif` (the
episode camera, when frames are recorded) and `sheet.png` (the observations, captioned, as a contact
sheet).
"""

from __future__ import annotations

import io
import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from PIL import Image, ImageDraw

from mage_cli.eval.planners import PlanQuery, Planner, StepQuery
from mage_cli.eval.tracks import EpisodeGoal, first_action
from mage_cli.fileio import json_line, write_bytes_atomic, write_text_atomic
from mage_cli.hag.model import Hag
from mage_cli.plan.action import Action
from mage_cli.plan.text import format_plan
from mage_cli.robot.backend import ActionResult, PandaBackend
from mage_cli.robot.noise import Noise

SCHEMA_VERSION = 1
GIF_MS = 100
STUCK_AFTER = 3  # the same action failing this many times running, state unchanged, ends the episode


@dataclass(frozen=True)
class EpisodeConfig:
    """How an episode runs."""

    noise: Noise = field(default_factory=Noise)
    noise_name: str = "off"
    seed: int = 0
    max_steps: int | None = None  # default: twice the reference plan, plus 4 (as the sequential track)
    frame_every: int = 48  # simulation steps between GIF frames (5 per simulated second); 0: no GIF
    frame_size: int = 160
    image_size: int = 224
    gui: bool = False


@dataclass
class Episode:
    """What happened."""

    results: list[ActionResult]
    success: bool
    completion: float
    ended: str  # goal | budget | planner | stuck | plan
    reference_plan: str
    record: dict[str, Any]


def run_episode(hag: Hag, task: dict[str, Any], planner: Planner | None, config: EpisodeConfig,
                out: Path | None = None, plan: list[Action] | None = None) -> Episode:
    """Run one task with a planner (closed loop) or a given `plan` (open loop); write `out` if given."""
    backend = PandaBackend(hag, noise=config.noise, seed=config.seed, gui=config.gui,
                           frame_every=config.frame_every if out is not None else 0,
                           frame_size=config.frame_size, image_size=config.image_size)
    wall = time.perf_counter()
    try:
        return _run(backend, hag, task, planner, config, out, plan, wall)
    finally:
        backend.close()


def _run(backend: PandaBackend, hag: Hag, task: dict[str, Any], planner: Planner | None, config: EpisodeConfig,
         out: Path | None, plan: list[Action] | None, wall: float) -> Episode:
    goal = dict(task.get("goal_conditions") or task.get("goal") or {})
    initial = dict(task.get("initial") or {})
    state, image = backend.reset(initial)
    sim = backend.sim
    judge = EpisodeGoal(sim, goal, sim.from_dict(state))
    images = [image]
    frames_dir = (out / "observations") if out is not None else None
    if frames_dir is not None:
        frames_dir.mkdir(parents=True, exist_ok=True)
    paths = [_save(frames_dir, 0, image)]
    results: list[ActionResult] = []
    history: list[str] = []
    if plan is not None:
        reference = format_plan(plan)
    else:
        assert planner is not None
        reference = planner.plan(PlanQuery(hag=hag, instruction=task.get("instruction", ""), observation=paths[0],
                                           initial=initial, goal=goal))
    steps = len(task.get("plan") or []) or len(plan or []) or 5
    budget = config.max_steps or (len(plan) if plan is not None else 2 * steps + 4)
    ended = "budget"
    for turn in range(1, budget + 1):
        if plan is None and judge.met(backend.state):  # a given plan runs to its end (open loop)
            ended = "goal"
            break
        if plan is not None:
            if turn > len(plan):
                ended = "plan"
                break
            action: Action | None = plan[turn - 1]
        else:
            assert planner is not None
            answer = planner.next_action(StepQuery(hag=hag, instruction=task.get("instruction", ""),
                                                   reference_plan=reference, history=tuple(history),
                                                   observation=paths[-1], initial=initial, state=state, goal=goal))
            action, _why = first_action(answer)
            if action is None:
                ended = "planner"
                break
        before = backend.state
        result = backend.execute(action)
        judge.visit(before, action, backend.state, True)
        results.append(result)
        history.append(str(action))
        state = result.state
        images.append(result.image)
        paths.append(_save(frames_dir, turn, result.image))
        if plan is None and _stuck(results):
            ended = "stuck"
            break
    else:
        if plan is not None:
            ended = "plan"
        elif judge.met(backend.state):
            ended = "goal"
    success = bool(judge.met(backend.state))
    record = {
        "schema_version": SCHEMA_VERSION, "appliance": hag.id, "category": hag.category,
        "task": {"id": task.get("id"), "instruction": task.get("instruction", ""), "goal": goal, "initial": initial},
        "planner": None if planner is None else getattr(planner, "name", type(planner).__name__),
        "mode": "open_loop" if plan is not None else "closed_loop", "reference_plan": reference,
        "noise": {"level": config.noise_name, **config.noise.to_json()}, "seed": config.seed,
        "placement": backend.world.placement.to_json(), "robot": backend.name,
        "success": success, "completion": round(float(judge.progress(backend.state)), 4), "ended": ended,
        "steps": len(results), "sim_seconds": round(backend.world.time, 3),
        "primitives": _primitive_counts(results),
    }
    episode = Episode(results, success, record["completion"], ended, reference, record)
    if out is not None:
        _write(out, episode, backend, images, time.perf_counter() - wall)
    return episode


def _stuck(results: list[ActionResult]) -> bool:
    """The same action failed STUCK_AFTER times running, leaving the state as it was: the loop is not getting
    anywhere (a real robot's operator would stop it)."""
    last = results[-STUCK_AFTER:]
    return (len(last) == STUCK_AFTER and all(not r.ok for r in last) and len({r.action for r in last}) == 1
            and all(r.state == last[0].state for r in last))


def _primitive_counts(results: list[ActionResult]) -> dict[str, dict[str, int]]:
    counts: dict[str, dict[str, int]] = {}
    for r in results:
        c = counts.setdefault(r.kind, {"attempts": 0, "ok": 0})
        c["attempts"] += 1
        c["ok"] += int(r.ok)
    return dict(sorted(counts.items()))


def _save(folder: Path | None, turn: int, image: np.ndarray | None) -> str | None:
    if folder is None or image is None:
        return None
    path = folder / f"step_{turn:03d}.png"
    buf = io.BytesIO()
    Image.fromarray(image).save(buf, format="PNG")
    write_bytes_atomic(path, buf.getvalue())
    return str(path)


def _write(out: Path, episode: Episode, backend: PandaBackend, images: list[np.ndarray | None], wall: float) -> None:
    out.mkdir(parents=True, exist_ok=True)
    write_text_atomic(out / "steps.jsonl", "".join(json_line({"step": k + 1, **r.to_json(timings=False)}) + "\n"
                                                   for k, r in enumerate(episode.results)))
    write_text_atomic(out / "episode.json", json.dumps(episode.record, indent=2, sort_keys=True) + "\n")
    timings = {"wall_seconds": round(wall, 3), "sim_seconds": episode.record["sim_seconds"],
               "real_time_factor": round(episode.record["sim_seconds"] / wall, 2) if wall > 0 else None,
               "per_step_wall_seconds": [round(r.wall_seconds, 3) for r in episode.results]}
    write_text_atomic(out / "timings.json", json.dumps(timings, indent=2) + "\n")
    frames = backend.world.recorder.frames
    if frames:
        buf = io.BytesIO()
        gif = [Image.fromarray(f).convert("P", palette=Image.ADAPTIVE, colors=128) for f in frames]
        gif[0].save(buf, format="GIF", save_all=True, append_images=gif[1:], duration=GIF_MS, loop=0, optimize=False)
        write_bytes_atomic(out / "episode.gif", buf.getvalue())
    shown = [img for img in images if img is not None]
    if shown:
        captions = ["start"] + [f"{k}. {r.action} -> {'ok' if r.ok else r.failure}"
                                for k, r in enumerate(episode.results, 1)]
        buf = io.BytesIO()
        contact_sheet(shown, captions[:len(shown)]).save(buf, format="PNG")
        write_bytes_atomic(out / "sheet.png", buf.getvalue())


def contact_sheet(images: list[np.ndarray], captions: list[str], columns: int = 4, tile: int = 192) -> Image.Image:
    """The images in a grid, each with its caption under it."""
    rows = (len(images) + columns - 1) // columns
    cap = 28
    sheet = Image.new("RGB", (columns * tile, rows * (tile + cap)), (255, 255, 255))
    draw = ImageDraw.Draw(sheet)
    for k, (img, text) in enumerate(zip(images, captions)):
        x, y = (k % columns) * tile, (k // columns) * (tile + cap)
        sheet.paste(Image.fromarray(img).resize((tile, tile)), (x, y))
        draw.text((x + 3, y + tile + 2), text[:34], fill=(0, 0, 0))
        if len(text) > 34:
            draw.text((x + 3, y + tile + 14), text[34:68], fill=(0, 0, 0))
    return sheet
