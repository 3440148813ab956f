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
    paths = render_many(items, tmp_path / "pool", view="front", size=32, jobs=2)
    assert len(paths) == len(items) and all(p.exists() for p in paths)
    assert paths[0] == paths[-1]
    assert {p.parent.name for p in paths} == {RAW["id"], other["id"]}
    serial = render_many(items, tmp_path / "serial", view="front", size=32, jobs=1)
    assert [p.read_bytes() for p in paths] == [p.read_bytes() for p in serial]
