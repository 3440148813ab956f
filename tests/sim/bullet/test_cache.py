"""The render cache: each distinct state drawn once, byte-identical PNGs, and a process pool."""

from __future__ import annotations

import random

from mage_cli.hag.io import load_hag_dict
from mage_cli.library.variants import build_instance
from mage_cli.sim.bullet import cache as cache_mod
from mage_cli.sim.bullet.cache import RenderCache, render_many, state_key
from mage_cli.sim.symbolic.engine import Simulator

RAW = build_instance("microwave", 3)


def states(raw, count, seed=0):
    sim = Simulator(load_hag_dict(raw))
    rng = random.Random(seed)
    return [sim.to_dict(sim.random_walk(rng, steps)) for steps in range(count)]


def test_repeated_state_is_drawn_once(tmp_path, monkeypatch):
    calls = []
    real = cache_mod.render
    monkeypatch.setattr(cache_mod, "render", lambda *a, **k: calls.append(a[1:]) or real(*a, **k))
    hag = load_hag_dict(RAW)
    sim = Simulator(hag)
    state = sim.to_dict(sim.initial_state())
    with RenderCache(tmp_path) as cache:
        first = cache.image(hag, state, "front", 64)
        again = cache.image(hag, dict(reversed(list(state.items()))), "front", 64)  # same state, other order
        other_view = cache.image(hag, state, "top", 64)
    assert first == again and first != other_view
    assert len(calls) == 2 and cache.renders == 2 and cache.hits == 1
    assert first.parent == tmp_path / hag.id and first.name.startswith("front-64-")
    assert first.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with RenderCache(tmp_path) as fresh:  # a new cache over the same root finds the file on disk
        assert fresh.image(hag, state, "front", 64) == first and fresh.renders == 0


def test_byte_identical_across_caches(tmp_path):
    hag = load_hag_dict(RAW)
    picks = states(RAW, 6)
    with RenderCache(tmp_path / "a") as a, RenderCache(tmp_path / "b") as b:
        paths_a = [a.image(hag, s, "oblique", 48) for s in picks]
        paths_b = [b.image(hag, s, "oblique", 48) for s in reversed(picks)][::-1]
    for pa, pb in zip(paths_a, paths_b):
        assert pa.name == pb.name and pa.read_bytes() == pb.read_bytes()


def test_state_key_is_order_independent():
    assert state_key({"a": 1, "b": "x"}) == state_key({"b": "x", "a": 1}) != state_key({"a": 2, "b": "x"})


def test_render_many_with_two_jobs(tmp_path):
    other = build_instance("kettle", 0)
    items = [(RAW, s) for s in states(RAW, 4)] + [(other, s) for s in states(other, 4, seed=1)]
    items.append(items[0])
    batch = render_many(items, tmp_path / "pool", view="front", size=32, jobs=2)
    paths = batch.paths
    assert batch.drawn == len(set(paths))
    assert len(paths) == len(items) and all(p.exists() for p in paths)
    assert paths[0] == paths[-1]
    assert {p.parent.name for p in paths} == {RAW["id"], other["id"]}
    serial = render_many(items, tmp_path / "serial", view="front", size=32, jobs=1).paths
    assert [p.read_bytes() for p in paths] == [p.read_bytes() for p in serial]


def _single_changes(sim, hag, state):
    """Every state that differs from `state` in one part node, variable value or object location."""
    for part in hag.parts:
        for node in part.nodes:
            yield {**state, part.id: node.id}
    for var in hag.variables:
        for value in sim.domain(var.id) or ():
            yield {**state, var.id: value}
    for obj in hag.objects:
        for loc in obj.locations:
            for value in (loc, f"held:{loc}"):
                yield {**state, obj.id: value}


def test_states_with_one_drawn_key_render_the_same_pixels():
    """The cache shares an image only between states that look alike: in every benchmark category,
    every one-component change the key calls invisible renders the same pixels in all canonical views."""
    from mage_cli.library.registry import BENCHMARK_CATEGORIES
    from mage_cli.sim.bullet.render import render
    from mage_cli.sim.bullet.scene import ApplianceScene

    merged = 0
    for category in BENCHMARK_CATEGORIES:
        hag = load_hag_dict(build_instance(category, 1))
        sim = Simulator(hag)
        rng = random.Random(category)
        with ApplianceScene(hag) as scene:
            drawn = set(scene.initial_state())
            for steps in (0, 4, 9):
                state = {k: v for k, v in sim.to_dict(sim.random_walk(rng, steps)).items() if k in drawn}
                key = state_key(scene.drawn_key(state))
                for other in _single_changes(sim, hag, state):
                    other = {k: v for k, v in other.items() if k in drawn}
                    if other == state or state_key(scene.drawn_key(other)) != key:
                        continue
                    merged += 1
                    for view in ("front", "oblique", "top"):
                        scene.set_state(state)
                        a = render(scene, view, 64).rgb
                        scene.set_state(other)
                        b = render(scene, view, 64).rgb
                        assert (a == b).all(), f"{category}: {state} and {other} share a key but differ in {view}"
    assert merged >= 5  # the key does merge states, so the check above is not vacuous
