"""`mage annotate FOLDER --llm openai`: the draft a model writes is saved only once it passes; a model that
never gets it right, a slow endpoint and bad options are one line each, and nothing is written."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Iterator

import pytest

from mage_cli.cli.app import main
from mage_cli.fileio import read_yaml
from mage_cli.hag.validate import check_hag
from tests.annotate.llm_stub import MODEL, RecordedChat, collected_kettle


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return collected_kettle(tmp_path_factory.mktemp("annotate_llm") / "kettle")


@pytest.fixture
def folder(built: Path, tmp_path: Path) -> Path:
    return Path(shutil.copytree(built, tmp_path / built.name))


@pytest.fixture
def chat(request: pytest.FixtureRequest) -> Iterator[RecordedChat]:
    server = RecordedChat(request.param)
    yield server
    server.close()


def _run(folder: Path, chat: RecordedChat, *extra: str) -> int:
    return main(["annotate", str(folder), "--llm", "openai", "--endpoint", chat.url, "--model", MODEL, *extra])


@pytest.mark.parametrize("chat", ["unknown_initial_then_fixed"], indirect=True)
def test_the_models_draft_is_saved_once_it_passes(folder: Path, chat: RecordedChat, capsys) -> None:
    assert _run(folder, chat) == 0
    out, err = capsys.readouterr()
    assert out.strip() == (f"annotated {folder}: 6 part(s) proposed (button 3, display 1, lid 1, other 1) by "
                           f"openai:{MODEL} in 2 answer(s), quotes 8 kept, 1 dropped -> {folder / 'annotated.yaml'}")
    assert "answer 1 rejected: your answer fails validation" in err and "'on_the_base'" in err
    draft = read_yaml(folder / "annotated.yaml")
    assert check_hag(draft) == []
    assert draft["draft"] == {"stage": "annotated", "by": f"mage-annotate --llm openai:{MODEL}", "rounds": 2,
                              "lacks": ["boxes"]}
    assert read_yaml(folder / "hag.yaml")["draft"]["stage"] == "collected"  # collect's draft is left as it was
    assert "Authorization" not in chat.requests[0]["headers"]  # no key set: a local server needs none


@pytest.mark.parametrize("chat", ["broken_every_round"], indirect=True)
def test_broken_every_round_writes_nothing_and_says_so_in_one_line(folder: Path, chat: RecordedChat, capsys) -> None:
    assert _run(folder, chat, "--repair-rounds", "2") == 1
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert out == "" and len(chat.requests) == 3 and not (folder / "annotated.yaml").exists()
    assert [line.split(": answer ")[1][:10] for line in lines[:3]] == ["1 rejected", "2 rejected", "3 rejected"]
    assert lines[3].startswith(f"error: {folder}: the model's draft still fails after 2 repair round(s)")
    assert lines[3].endswith("(fix: use the offline draft: drop --llm, or raise --repair-rounds)") and len(lines) == 4


@pytest.mark.parametrize("chat", ["slow"], indirect=True)
def test_a_slow_endpoint_is_one_line_naming_the_url(folder: Path, chat: RecordedChat, capsys) -> None:
    assert _run(folder, chat, "--llm-timeout", "0.3") == 1
    [line] = capsys.readouterr().err.strip().splitlines()
    assert line.startswith(f"error: {folder}: annotate endpoint {chat.url}/chat/completions failed after 2 attempt(s)")
    assert "timed out" in line and "fix: raise --llm-timeout" in line and not (folder / "annotated.yaml").exists()


@pytest.mark.parametrize("chat", ["good_first_time"], indirect=True)
def test_the_key_comes_from_the_named_variable(folder: Path, chat: RecordedChat, monkeypatch, capsys) -> None:
    monkeypatch.setenv("KETTLE_LLM_KEY", "sk-test-123")
    assert _run(folder, chat, "--api-key-env", "KETTLE_LLM_KEY") == 0
    assert chat.requests[0]["headers"]["Authorization"] == "Bearer sk-test-123"


@pytest.mark.parametrize(("args", "said"), [
    (["--llm", "opnai", "--endpoint", "http://127.0.0.1:9/v1"], "error: --llm: unknown annotate LLM 'opnai' (fix: did you mean 'openai'?)"),
    (["--llm", "openai"], "error: --llm: --llm openai needs an endpoint (fix: pass --endpoint URL"),
    (["--endpoint", "http://127.0.0.1:9/v1"], "error: --endpoint: --endpoint is an option of --llm (fix: add --llm openai, or drop --endpoint)"),
    (["--llm", "openai", "--endpoint", "http://127.0.0.1:9/v1", "--api-key-env", "NO_SUCH_KEY_VAR"],
     "error: --api-key-env: the environment variable NO_SUCH_KEY_VAR is not set (fix: export NO_SUCH_KEY_VAR=<key>"),
])
def test_bad_options_are_one_line_before_any_work(folder: Path, args: list[str], said: str, monkeypatch, capsys) -> None:
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)
    monkeypatch.delenv("NO_SUCH_KEY_VAR", raising=False)
    assert main(["annotate", str(folder), *args]) == 1
    [line] = capsys.readouterr().err.strip().splitlines()
    assert line.startswith(said) and not (folder / "annotated.yaml").exists()


def test_llm_needs_a_collected_manual(tmp_path: Path, capsys) -> None:
    hag = Path(__file__).resolve().parents[1] / "fixtures" / "tiny_oven.yaml"
    assert main(["annotate", str(hag), "--llm", "openai", "--endpoint", "http://127.0.0.1:9/v1",
                 "--out", str(tmp_path / "out")]) == 1
    [line] = capsys.readouterr().err.strip().splitlines()
    assert "--llm writes drafts of collected manuals" in line and not (tmp_path / "out").exists()
