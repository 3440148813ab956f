"""`mage collect` from the command line: one line per manual, the summary on stderr, drafts that
`mage validate` passes, and a run killed with SIGKILL midway that a rerun finishes."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from mage_cli.cli.app import main
from tests.collect import docs_fixtures as fx

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def manuals(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("manuals")
    for category, index in (("kettle", 0), ("toaster", 1), ("blender", 2), ("oven", 3)):
        (folder / f"{category}-{index}.pdf").write_bytes(fx.library_manual_pdf(category, index))
    return folder


def test_one_line_per_manual_and_a_summary(manuals, tmp_path, capsys) -> None:
    out = tmp_path / "collected"
    code = main(["collect", str(manuals / "kettle-0.pdf"), str(manuals / "toaster-1.pdf"), str(tmp_path / "missing.pdf"),
                 "--out", str(out), "--dpi", "50"])
    captured = capsys.readouterr()
    lines = captured.out.splitlines()
    assert code == 0
    assert [line.split()[0] for line in lines] == ["kept", "kept", "dropped"]
    assert "types: " in lines[0] and "cover 1" in lines[0] and lines[0].endswith("kettle-0.pdf")
    assert lines[2].startswith("dropped  not_found")
    assert captured.err.strip().splitlines()[-1] == f"2 manual(s) kept, 1 dropped (not_found 1) -> {out}"
    drafts = sorted(out.glob("*/hag.yaml"))
    assert len(drafts) == 2
    assert main(["validate", *map(str, drafts)]) == 0


def test_jsonl_output_is_the_manifest(manuals, tmp_path, capsys) -> None:
    out = tmp_path / "collected"
    assert main(["collect", str(manuals / "blender-2.pdf"), "--out", str(out), "--format", "jsonl", "--dpi", "50"]) == 0
    [record] = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert record == json.loads((out / "manifest.jsonl").read_text().splitlines()[0])
    assert record["status"] == "kept" and record["schema_version"] == 1


def _run_until(argv: list[str], cwd: Path, env: dict, manifest: Path, lines: int, signum: int) -> tuple[int, str]:
    """Start `mage collect`, send it `signum` once the manifest has `lines` lines; its exit code and stderr's end."""
    log = cwd / f"stderr-{signum}.txt"
    with log.open("wb") as err:
        # SIGINT back to its default in the child: a test run started in the background by a shell without
        # job control inherits SIGINT ignored, and Python then installs no KeyboardInterrupt handler
        proc = subprocess.Popen(argv, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=err,
                                preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and proc.poll() is None:
            if manifest.exists() and manifest.read_text().count("\n") >= lines:
                break
            time.sleep(0.05)
        proc.send_signal(signum)
        code = proc.wait(timeout=120)
    return code, log.read_text(errors="replace")[-600:]


def test_runs_stopped_by_ctrl_c_then_kill_9_are_finished_by_a_rerun(manuals, tmp_path) -> None:
    out = tmp_path / "collected"
    argv = [sys.executable, "-m", "mage_cli", "collect", str(manuals), "--out", str(out), "--dpi", "50"]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    manifest = out / "manifest.jsonl"
    code, err = _run_until(argv, tmp_path, env, manifest, 1, signal.SIGINT)
    assert code == 130, err  # Ctrl-C: exit 130
    code, err = _run_until(argv, tmp_path, env, manifest, 2, signal.SIGKILL)
    assert code == -signal.SIGKILL, err
    done_before = manifest.read_text().count("\n")
    assert done_before < 4, "the runs finished before they could be stopped; the test proves nothing"
    rerun = subprocess.run(argv, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr[-500:]
    lines = rerun.stdout.splitlines()
    assert len(lines) == 4 and all(line.startswith("kept") for line in lines)
    assert sum("(already collected)" in line for line in lines) == done_before
    records = [json.loads(line) for line in manifest.read_text().splitlines()]
    assert sorted(r["source"] for r in records) == sorted(str(p) for p in manuals.glob("*.pdf"))
    assert not list(out.glob(".partial-*"))
    assert all((out / r["manual"] / "hag.yaml").exists() for r in records)


def test_a_url_list_downloads_each_once_and_records_failures(tmp_path, capsys) -> None:
    from tests.collect.site import FixtureSite

    with FixtureSite() as site:
        site.pdf("/manuals/kettle.pdf", fx.library_manual_pdf("kettle", 4))
        urls = tmp_path / "urls.txt"
        urls.write_text(f"# manuals to fetch\n{site.url('/manuals/kettle.pdf')}\n{site.url('/manuals/gone.pdf')}  # moved\n")
        out = tmp_path / "collected"
        argv = ["collect", "--urls", str(urls), "--out", str(out), "--dpi", "50", "--retries", "0", "--timeout", "2"]
        assert main(argv) == 0
        lines = capsys.readouterr().out.splitlines()
        assert [line.split()[:2] for line in lines] == [["kept", lines[0].split()[1]], ["dropped", "http_404"]]
        assert main(argv) == 0  # a rerun: nothing downloaded again
        again = capsys.readouterr().out.splitlines()
        assert again[0].endswith("(already collected)")
        assert site.paths().count("/manuals/kettle.pdf") == 1


def test_a_url_list_with_a_bad_line_names_it(tmp_path, capsys) -> None:
    urls = tmp_path / "urls.txt"
    urls.write_text("https://example.com/a.pdf\nftp://example.com/b.pdf\n")
    assert main(["collect", "--urls", str(urls), "--out", str(tmp_path / "out")]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"{urls}:2" in err[0] and "is not an http(s) URL" in err[0]
    assert not (tmp_path / "out").exists()


def test_paths_on_stdin(manuals, tmp_path, capsys, monkeypatch) -> None:
    import io

    monkeypatch.setattr("sys.stdin", io.StringIO(f"{manuals / 'oven-3.pdf'}\n\n"))
    out = tmp_path / "collected"
    assert main(["collect", "--out", str(out), "--dpi", "50"]) == 0
    [line] = capsys.readouterr().out.splitlines()
    assert line.startswith("kept") and line.endswith("oven-3.pdf")
