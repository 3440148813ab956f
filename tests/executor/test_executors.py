"""Executors: the local pool and Ray give the same bytes; Ray retries a lost worker; names and a missing
extra are refused in one line."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

from mage_cli.errors import MageError, ResolveError
from mage_cli.executor import ExecutorError, LocalExecutor, make_executor



def _tree(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def _square(x: int) -> int:
    return x * x


def test_local_executor_keeps_input_order() -> None:
    assert list(LocalExecutor(2).map(_square, range(7), chunksize=2)) == [x * x for x in range(7)]
    assert list(LocalExecutor(1).map(_square, [3])) == [9]


def test_unknown_executor_gets_a_suggestion() -> None:
    with pytest.raises(ResolveError) as info:
        make_executor("rya")
    assert "did you mean 'ray'" in info.value.one_line()


def test_ray_address_without_ray_is_refused() -> None:
    with pytest.raises(ExecutorError, match="only for --executor ray"):
        make_executor("local", address="auto")


def test_missing_ray_extra_is_one_line(monkeypatch: pytest.MonkeyPatch, tmp_path: Path,
                                       capsys: pytest.CaptureFixture[str]) -> None:
    from mage_cli.cli.app import main

    monkeypatch.setitem(sys.modules, "ray", None)  # as if the [ray] extra were not installed
    code = main(["library", "generate", "--out", str(tmp_path / "lib"), "--count", "1", "--no-manuals",
                 "--executor", "ray"])
    err = capsys.readouterr().err.strip()
    assert code == 1 and len(err.splitlines()) == 1
    assert "--executor ray needs the optional dependency 'ray'" in err and "mage-cli[ray]" in err


def test_library_and_dataset_on_ray_match_local_bytes(ray_runtime, tmp_path: Path) -> None:
    from mage_cli.cli.app import main

    for name, extra in (("local", ["--jobs", "2"]), ("ray", ["--executor", "ray"])):
        assert main(["library", "generate", "--out", str(tmp_path / f"lib-{name}"), "--count", "5", "--no-images",
                     "--categories", "kettle,microwave,oven", *extra]) == 0
        # boxes and observation images are rendered by the workers (pybullet scenes of their own)
        assert main(["dataset", "build", "--out", str(tmp_path / f"ds-{name}"), "--count", "2", "--tasks", "2",
                     "--no-manuals", "--categories", "kettle,toaster", "--boxes", "--observations", *extra]) == 0
    assert _tree(tmp_path / "lib-local") == _tree(tmp_path / "lib-ray")
    assert len(_tree(tmp_path / "lib-ray")) > 10
    assert _tree(tmp_path / "ds-local") == _tree(tmp_path / "ds-ray")
    assert any(p.suffix == ".png" for p in (tmp_path / "ds-ray" / "observations").rglob("*"))


def test_bench_part_on_ray_matches_local_bytes(ray_runtime, tmp_path: Path) -> None:
    from mage_cli.eval.bench import build_bench

    part = [("kettle", 0), ("microwave", 1), ("oven", 0)]
    local = build_bench(tmp_path / "local", LocalExecutor(1), instances=part)
    with make_executor("ray") as executor:
        remote = build_bench(tmp_path / "ray", executor, instances=part)
    assert local == remote
    assert _tree(tmp_path / "local") == _tree(tmp_path / "ray")
    assert len(list((tmp_path / "ray" / "hags").glob("*.yaml"))) == 3


def test_ray_retries_a_killed_worker(ray_runtime, tmp_path: Path) -> None:
    marker = tmp_path / "killed"

    def die_once(x: int) -> int:
        if x == 2 and not marker.exists():
            marker.write_text(str(os.getpid()))
            os._exit(1)  # the worker process dies mid-task, as a lost node's would
        return x + 100

    with make_executor("ray") as executor:
        assert list(executor.map(die_once, range(4))) == [100, 101, 102, 103]
    assert marker.exists()


def test_ray_gives_up_after_its_retries(ray_runtime) -> None:
    from mage_cli.executor.ray_backend import RayExecutor

    def always_die(x: int) -> int:
        os._exit(1)

    with RayExecutor(retries=0) as executor, pytest.raises(ExecutorError) as info:
        list(executor.map(always_die, [1]))
    assert "lost its Ray worker 1 times" in info.value.one_line() and "rerun" in info.value.one_line()


def test_mage_errors_come_back_as_themselves(ray_runtime) -> None:
    def refuse(x: int) -> int:
        raise MageError(f"item {x} is bad", where="worker", fix="fix it")

    with make_executor("ray") as executor, pytest.raises(MageError) as info:
        list(executor.map(refuse, [7]))
    assert info.value.one_line() == "worker: item 7 is bad (fix: fix it)"


def test_a_local_build_cut_short_resumes_on_ray(ray_runtime, tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    import shutil

    from mage_cli.cli.app import main

    args = ["library", "generate", "--count", "4", "--no-images", "--categories", "kettle,toaster"]
    assert main([*args, "--out", str(tmp_path / "whole"), "--jobs", "1"]) == 0
    assert main([*args, "--out", str(tmp_path / "cut"), "--jobs", "1"]) == 0
    for folder in sorted(p for p in (tmp_path / "cut").iterdir() if p.is_dir())[:2]:
        shutil.rmtree(folder)  # as if the run had been killed before these two were written
    (tmp_path / "cut" / "index.jsonl").unlink()
    capsys.readouterr()
    assert main([*args, "--out", str(tmp_path / "cut"), "--executor", "ray"]) == 0
    assert "(2 resumed)" in capsys.readouterr().err
    assert _tree(tmp_path / "cut") == _tree(tmp_path / "whole")
