"""The page typer: accuracy on held-out generated manuals, determinism, the weights file's schema check,
evidence and confidence, empty pages, and the OpenAI typer's fallback (against a loopback server)."""

from __future__ import annotations

import json
import threading
from http.server import BaseHTTPRequestHandler, HTTPServer
from pathlib import Path

import pytest

from mage_cli.collect import pagetype as pt
from mage_cli.errors import CollectError
from mage_cli.llm import ChatClient

HELD_OUT = (("oven", 101), ("washing_machine", 101), ("kettle", 102), ("coffee_machine", 102))


def _manual(category: str, index: int) -> tuple[list[pt.PageInput], list[str]]:
    from mage_cli.library.manual import build_pages
    from mage_cli.library.manual.pdf import manual_pdf
    from mage_cli.library.variants import build_instance

    hag = build_instance(category, index, seed=0)
    return pt._pdf_page_inputs(manual_pdf(build_pages(hag), hag)), [p["type"] for p in hag["pages"]]


@pytest.fixture(scope="module")
def typer() -> pt.EmbeddingPageTyper:
    return pt.EmbeddingPageTyper.load()


@pytest.fixture(scope="module")
def manuals() -> list[tuple[list[pt.PageInput], list[str]]]:
    return [_manual(c, i) for c, i in HELD_OUT]


@pytest.fixture(scope="module")
def predicted(typer, manuals) -> list[list[pt.PageType]]:
    """The typer's answers for each held-out manual, made once for the tests that read them."""
    return [typer.predict(pages) for pages, _ in manuals]


def test_accuracy_on_held_out_generated_manuals(predicted, manuals):
    right = total = 0
    for out, (_, types) in zip(predicted, manuals):
        right += sum(o.type == t for o, t in zip(out, types))
        total += len(types)
    assert total > 30
    assert right / total >= 0.95, f"{right}/{total}"


def test_same_input_same_output(typer, manuals, predicted):
    assert typer.predict(list(manuals[0][0])) == predicted[0]


def test_evidence_and_confidence(predicted):
    for o in predicted[1]:
        assert o.type in pt.PAGE_TYPES
        assert 0.0 <= o.confidence <= 1.0
        assert o.evidence and "\n" not in o.evidence and o.evidence.startswith("classifier: ")


def test_empty_page_still_gets_a_type_with_low_confidence(typer, manuals):
    pages = list(manuals[0][0])
    blank = pt.PageInput("", pages[2].number, pages[2].page_count, image_area=0.9)
    pages[2] = blank
    out = typer.predict(pages)
    assert out[2].type in pt.PAGE_TYPES and out[2].confidence <= pt.EMPTY_CONFIDENCE_CAP
    assert "near-empty" in out[2].evidence
    alone = typer.predict([pt.PageInput("  \n ", 1, 1)])
    assert alone[0].type in pt.PAGE_TYPES and alone[0].confidence <= pt.EMPTY_CONFIDENCE_CAP
    assert typer.predict([]) == []


def test_load_is_cached_and_the_file_has_its_recipe(typer):
    assert pt.EmbeddingPageTyper.load() is typer
    data = json.loads(pt.WEIGHTS_PATH.read_text(encoding="utf-8"))
    assert data["schema_version"] == pt.SCHEMA_VERSION
    assert data["recipe"]["script"] == "scripts/train_page_typer.py" and len(data["recipe"]["data_sha256"]) == 64
    assert data["types"] == list(pt.PAGE_TYPES)


@pytest.mark.parametrize("version, fix", [(99, "upgrade mage"), (0, "rerun scripts/train_page_typer.py")])
def test_unknown_schema_version_is_refused_with_a_fix(tmp_path: Path, version, fix):
    data = json.loads(pt.WEIGHTS_PATH.read_text(encoding="utf-8"))
    data["schema_version"] = version
    path = tmp_path / "weights.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(CollectError) as info:
        pt.EmbeddingPageTyper.load(path)
    line = info.value.one_line()
    assert "schema_version" in line and fix in line and "\n" not in line
    assert info.value.reason == "pagetype_weights"


def test_registry_names_both_typers():
    assert pt.PAGE_TYPERS.get("embedding") is pt.EmbeddingPageTyper
    assert pt.PAGE_TYPERS.get("OpenAI") is pt.OpenAIPageTyper
    assert pt.PAGE_TYPERS.names()[0] == pt.DEFAULT_PAGE_TYPER == "embedding"


class _ChatServer:
    """A real HTTP server on 127.0.0.1 answering every chat completion with `content`."""

    def __init__(self, content: str) -> None:
        answer = json.dumps({"choices": [{"message": {"role": "assistant", "content": content}}]}).encode()
        self.requests: list[dict] = []
        requests = self.requests

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802
                length = int(self.headers.get("Content-Length", 0))
                requests.append(json.loads(self.rfile.read(length)))
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(answer)))
                self.end_headers()
                self.wfile.write(answer)

            def log_message(self, *args) -> None:
                pass

        self.server = HTTPServer(("127.0.0.1", 0), Handler)
        self.thread = threading.Thread(target=self.server.serve_forever, daemon=True)

    def __enter__(self) -> str:
        self.thread.start()
        return f"http://127.0.0.1:{self.server.server_address[1]}/v1"

    def __exit__(self, *exc) -> None:
        self.server.shutdown()
        self.server.server_close()


def test_openai_typer_falls_back_on_a_malformed_answer(typer, manuals):
    pages = manuals[0][0][:3]
    with _ChatServer("Sure! This page is probably about safety.") as endpoint:
        client = ChatClient(endpoint=endpoint, api_key="", retries=0, timeout=5, label="page typer")
        out = pt.OpenAIPageTyper(client, fallback=typer).predict(pages)
    expected = typer.predict(pages)
    assert [o.type for o in out] == [e.type for e in expected]
    for o in out:
        assert o.evidence.startswith("openai answer unusable (") and "embedding fallback: classifier:" in o.evidence


def test_openai_typer_uses_a_good_answer(typer, manuals):
    pages = manuals[0][0][:2]
    good = '```json\n{"type": "troubleshooting", "confidence": 0.7, "evidence": "a problem/cause/remedy table"}\n```'
    with _ChatServer(good) as endpoint:
        server_client = ChatClient(endpoint=endpoint, api_key="", retries=0, timeout=5)
        out = pt.OpenAIPageTyper(server_client, fallback=typer).predict(pages)
    assert [o.type for o in out] == ["troubleshooting", "troubleshooting"]
    assert out[0].confidence == 0.7 and out[0].evidence == "openai: a problem/cause/remedy table"


def test_handwritten_training_pages_cover_every_type():
    import importlib.util

    path = Path(__file__).resolve().parents[2] / "scripts" / "train_page_typer.py"
    spec = importlib.util.spec_from_file_location("train_page_typer", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    pages = module.handwritten_pages()
    counts = {t: sum(k == t for k, _ in pages) for t in pt.PAGE_TYPES}
    assert all(n >= 9 for n in counts.values()), counts
    assert all(text.strip() for _, text in pages)


def test_keyword_cues_leave_out_words_common_to_several_sections():
    cues = {w for words in pt.KEYWORDS.values() for w in words}
    assert not cues & {"press", "button", "turn", "start", "check", "solution*", "children", "never"}


def test_heading_lines_are_the_short_capitalised_lines_that_end_no_sentence():
    text = ("12_ setting up your washer\nCLEANING THE FILTER\nClean the filter net often to keep the washer clean.\n"
            "1. Push the upper part of the filter and pull it out.\nWhat to do if\nSee page 4: it lasts longer than "
            "a heading ever would, so it is body text\n 3 \nTroubleshooting\n")
    assert pt.heading_lines(text) == ["CLEANING THE FILTER", "What to do if", "Troubleshooting"]


def test_a_heading_cue_counts_again_in_its_own_features():
    body = "Clean the tank with a soft cloth and rinse it under the tap."
    plain = pt._keyword_counts("Notes\n" + body)
    headed = pt._keyword_counts("Cleaning and care\n" + body)
    kind = pt.PAGE_TYPES.index("cleaning_maintenance") * pt.KEYWORD_FEATURES
    assert plain[kind + 2] == 0.0 and headed[kind + 2] > 0.0
    assert len(headed) == pt.KEYWORD_FEATURES * len(pt.PAGE_TYPES)


@pytest.mark.parametrize(("tokens", "picked"), [
    (0, [[]]),
    (5, [[0, 1, 2, 3, 4]]),
    (25, [list(range(10)), list(range(10, 20)), list(range(20, 25))]),  # three windows: all of them
    (45, [list(range(10)), list(range(20, 30)), list(range(40, 45))]),  # five: first, middle, last
    (60, [list(range(10)), list(range(20, 30)), list(range(50, 60))]),  # six: the middle rounds half to even
])
def test_spread_windows_take_the_first_middle_and_last_window(tokens, picked):
    assert pt.spread_windows(list(range(tokens)), size=10, count=3) == picked


def test_the_end_of_a_long_page_reaches_its_embedding():
    start = "Wash the drum with warm water. " * 60  # several windows of one text
    ends = ["Descale the water tank monthly with citric acid.", "Error E4: the door is not shut; close it."]
    emb = pt._Embedder.get().embed([start + ends[0], start + ends[1], start + ends[0]])
    assert emb[0] @ emb[2] > 0.9999 and emb[0] @ emb[1] < 0.999
