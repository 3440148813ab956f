"""`mage review DRAFT`: bad input is one line and exit 1; the server prints its URL, wants the token, stops on Ctrl-C."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from mage_cli.cli.app import main
from tests.review.drafts import write_tiny_draft

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def draft(tmp_path: Path) -> Path:
    return write_tiny_draft(tmp_path / "manual")


@pytest.mark.parametrize("breakage,words", [
    ("missing", ["no such file"]),
    ("not_yaml", ["YAML syntax error", "fix:"]),
    ("invalid", ["is not one of", "mage validate"]),
    ("no_image", ["page 2's image pages/page-02.png is missing", "fix:"]),
    ("out_folder", ["--out is a folder"]),
])
def test_bad_input_is_one_line_and_exit_1(draft: Path, breakage: str, words: list[str], capsys) -> None:
    argv = ["review", str(draft), "--no-browser"]
    if breakage == "missing":
        draft.unlink()
    elif breakage == "not_yaml":
        draft.write_text("parts: [unclosed\n")
    elif breakage == "invalid":
        draft.write_text(draft.read_text().replace("kind: door", "kind: portal"))
    elif breakage == "no_image":
        (draft.parent / "pages" / "page-02.png").unlink()
    else:
        argv += ["--out", str(draft.parent)]
    capsys.readouterr()
    assert main(argv) == 1
    captured = capsys.readouterr()
    lines = [line for line in captured.err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: ") and "Traceback" not in captured.err, captured.err
    assert all(w in lines[0] for w in words), lines[0]
    assert breakage == "out_folder" or str(draft) in lines[0]
    assert captured.out == ""


def test_without_flask_it_names_the_extra(draft: Path) -> None:
    code = ("import sys; sys.modules['flask'] = None\n"
            "from mage_cli.cli.app import main\n"
            f"sys.exit(main(['review', {str(draft)!r}, '--no-browser']))")
    env = dict(os.environ, PYTHONPATH=str(REPO))
    result = subprocess.run([sys.executable, "-c", code], cwd=REPO, env=env, capture_output=True, text=True, timeout=120)
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 1 and len(lines) == 1 and "Traceback" not in result.stderr
    assert 'pip install "mage-cli[review]"' in lines[0] and "mage review" in lines[0]


def test_the_server_prints_its_url_wants_the_token_and_stops_on_ctrl_c(draft: Path) -> None:
    env = dict(os.environ, PYTHONPATH=str(REPO), USER="ann")
    proc = subprocess.Popen([sys.executable, "-m", "mage_cli", "review", str(draft), "--no-browser", "--port", "0"],
                            cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        url = proc.stdout.readline().strip()
        assert url.startswith("http://127.0.0.1:") and "/?token=" in url
        with urllib.request.urlopen(url, timeout=30) as response:
            assert response.status == 200 and "mage review" in response.read().decode()
        with pytest.raises(urllib.error.HTTPError) as err:
            urllib.request.urlopen(url.split("?")[0], timeout=30)
        assert err.value.code == 403
    finally:
        proc.send_signal(signal.SIGINT)
        out, err_text = proc.communicate(timeout=30)
    assert proc.returncode == 0 and "Traceback" not in err_text
    assert "review page: " + url in err_text and err_text.strip().endswith("stopped")


def test_a_port_in_use_is_one_line(draft: Path, capsys) -> None:
    import socket

    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        capsys.readouterr()
        assert main(["review", str(draft), "--no-browser", "--port", str(port)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"error: --port: cannot listen on 127.0.0.1:{port} (Address already in use) "
                   "(fix: pass another --port, or --port 0 for a free one)"]
