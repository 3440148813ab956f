"""collect.policy: keyword link scores and judgements, the chat-model policy against a loopback endpoint."""

from __future__ import annotations

import json

import pytest

from mage_cli.collect.html import Link
from mage_cli.collect.policy import (DEFAULT_POLICY, POLICIES, Candidate, Decision, KeywordPolicy, OpenAIPolicy,
                                     Policy, get_policy, model_tokens, names_model, normalise_model)
from mage_cli.errors import ResolveError
from mage_cli.llm import ChatClient

from .site import FixtureSite

KEYWORD = KeywordPolicy()
MANUAL_TEXT = ("Owner's manual\nKelvor dishwasher\nModel KX-2150\nPlease read these instructions carefully.\n"
               "Table of contents\nFor your safety\nInstallation\nCleaning and care\nTroubleshooting\n")


def link(text: str, url: str = "http://kelvor.example/x", context: str = "") -> Link:
    return Link(url=url, text=text, context=context)


def score(text: str, url: str = "http://kelvor.example/x", target: str | None = "KX-2150", context: str = "") -> float:
    return KEYWORD.score_link(link(text, url, context), "Kelvor KX-2150", target)


def test_model_numbers_are_compared_loosely_and_whole():
    assert normalise_model("KX-2150") == normalise_model("kx 2150") == "kx2150"
    assert names_model("the KX2150 dishwasher", "KX-2150") and names_model("kx-2150.pdf", "KX2150")
    assert not names_model("KX-21500", "KX-2150") and not names_model("AKX-2150", "KX-2150")
    assert model_tokens("Models KX-2150, KX-9000 and KX2150 (ISO-9001, 220-240 V, A4)") == ["KX-2150", "KX-9000"]


@pytest.mark.parametrize("text, url", [
    ("User manual (PDF)", "http://kelvor.example/docs/manual.pdf"),
    ("Instructions for use", "http://kelvor.example/a"),
    ("Owner's guide", "http://kelvor.example/a"),
    ("Support", "http://kelvor.example/support"),
    ("Downloads", "http://kelvor.example/downloads"),
    ("Documents", "http://kelvor.example/documents"),
    ("Operating instructions", "http://kelvor.example/a"),
    ("KX2150", "http://kelvor.example/p/kx-2150"),
])
def test_manual_words_and_the_target_score_up(text, url):
    assert score(text, url) > 0


@pytest.mark.parametrize("text, url", [
    ("Brochure (PDF)", "http://kelvor.example/brochure.pdf"),
    ("Product leaflet", "http://kelvor.example/a.pdf"),
    ("Catalogue 2024", "http://kelvor.example/c.pdf"),
    ("Spec sheet KX-2150", "http://kelvor.example/kx-2150-spec-sheet.pdf"),
    ("Datasheet", "http://kelvor.example/ds.pdf"),
    ("Energy label (PDF)", "http://kelvor.example/kx-2150/energy-label.pdf"),
    ("Warranty card", "http://kelvor.example/w.pdf"),
    ("Press", "http://kelvor.example/press"),
    ("Careers", "http://kelvor.example/careers"),
    ("Log in", "http://kelvor.example/login"),
    ("Cart", "http://kelvor.example/cart"),
    ("Deutsch", "http://kelvor.example/de/"),
    ("Manual", "http://kelvor.example/fr/manuel.pdf"),
    ("Home", "http://kelvor.example/"),
])
def test_decoys_site_chrome_and_other_languages_are_not_followed(text, url):
    assert score(text, url) <= 0


def test_link_scores_rank_the_real_manual_first_and_are_deterministic():
    ranked = sorted(["User manual KX-2150 (PDF)", "User manual KX-9000 (PDF)", "Quick start guide",
                     "Support", "Product photo"], key=lambda t: -score(t))
    assert ranked[0] == "User manual KX-2150 (PDF)" and ranked[-1] == "Product photo"
    assert score("User manual KX-9000 (PDF)") < score("User manual (PDF)")
    assert score("Downloads", context="Manuals for the KX-2150") > score("Downloads")
    assert [score("manual") for _ in range(3)] == [score("manual")] * 3
    value, hits = KEYWORD.explain_link(link("Brochure (PDF)"), "", None)
    assert value < 0 and "brochure" in hits


def candidate(text: str, pages: int, title: str = "", filename: str = "doc.pdf", target: str | None = "KX-2150",
              link_text: str = "") -> Candidate:
    return Candidate(url=f"http://kelvor.example/{filename}", filename=filename, title=title or text.split("\n")[0],
                     text=text, page_count=pages, target=target, link_text=link_text)


def test_judge_keeps_an_instruction_manual_for_the_target():
    decision = KEYWORD.judge(candidate(MANUAL_TEXT, 24))
    assert decision.keep and decision.reason.startswith("instruction manual (24 pages:")
    assert "names KX-2150" in decision.reason and 0 < decision.score <= 1
    assert KEYWORD.judge(candidate(MANUAL_TEXT, 24, target=None)).keep  # no target: any manual


def test_judge_keeps_a_quick_start_guide_for_the_target():
    text = ("Quick start guide KX-2150\nRead the safety instructions first.\n1. Load the racks.\n"
            "Cleaning the filter\nTroubleshooting")
    decision = KEYWORD.judge(candidate(text, 2))
    assert decision.keep and decision.reason.startswith("quick-start guide (2 pages")


@pytest.mark.parametrize("text, pages, reason", [
    ("Kelvor KX-2150 - Product specification sheet\nDimensions 850 x 600 mm\nEnergy class D", 1,
     "decoy: spec sheet (1 page, no instructions)"),
    ("Kelvor dishwashers - brochure 2024\nMeet the KX-2150.\nVisit your dealer.", 2,
     "decoy: brochure (2 pages, no instructions)"),
    ("Energy label\nKelvor KX-2150\nClass D", 1, "decoy: energy label (1 page, no instructions)"),
    ("Kelvor KX-2150\nThank you for choosing Kelvor.\nSee you soon.", 2, "decoy: short document (2 pages, no instructions)"),
    (MANUAL_TEXT.replace("KX-2150", "KX-9000"), 20, "another product: names KX-9000, not KX-2150"),
    (MANUAL_TEXT.replace("Model KX-2150", "Dishwasher"), 20, "unconfirmed: does not name KX-2150 in its first pages"),
    ("Kelvor KX-2150 price list and terms of sale\n" + "Item and price\n" * 30, 8,
     "decoy: price list (8 pages, no instructions)"),
])
def test_judge_drops_decoys_and_other_products_with_reasons(text, pages, reason):
    decision = KEYWORD.judge(candidate(text, pages))
    assert not decision.keep and decision.reason == reason


def test_judge_by_name_when_the_text_was_not_read():
    unread = Candidate(url="http://k.example/kx-2150-user-manual.pdf", filename="kx-2150-user-manual.pdf",
                       title="User manual", text="", page_count=0, target="KX-2150", link_text="User manual")
    decision = KEYWORD.judge(unread)
    assert decision.keep and "text not read" in decision.reason
    spec = Candidate(url="http://k.example/s.pdf", filename="spec-sheet.pdf", title="", text="", page_count=0,
                     target="KX-2150", link_text="Spec sheet")
    assert KEYWORD.judge(spec).reason == "decoy: spec sheet (by its name; text not read)"
    other = Candidate(url="http://k.example/m.pdf", filename="m.pdf", title="", text="", page_count=30,
                      target="KX-2150", link_text="User manual KX-9000")
    assert KEYWORD.judge(other).reason == "another product: names KX-9000, not KX-2150 (by its name)"


def test_registry_holds_keyword_default_and_openai():
    assert DEFAULT_POLICY == "keyword" and POLICIES.names()[:2] == ["keyword", "openai"]
    assert isinstance(get_policy(), KeywordPolicy) and isinstance(get_policy("keyword"), Policy)
    with pytest.raises(ResolveError) as info:
        POLICIES.get("keywrd")
    assert "did you mean 'keyword'" in info.value.one_line()


# ---------------------------------------------------------------------------------------------------------------------
# The chat-model policy against a loopback OpenAI-compatible endpoint


def chat_answer(site: FixtureSite, content: str) -> None:
    site.add("/v1/chat/completions", 200, {"Content-Type": "application/json"},
             json.dumps({"choices": [{"message": {"role": "assistant", "content": content}}]}))


@pytest.fixture
def chat():
    with FixtureSite() as site:
        client = ChatClient(site.url("/v1"), model="test-model", api_key="k", timeout=2.0, retries=0)
        yield site, OpenAIPolicy(client)


def test_openai_policy_asks_the_model_for_a_link_score(chat):
    site, policy = chat
    chat_answer(site, 'Sure! ```json\n{"follow": 7.5}\n```')
    assert policy.score_link(link("User manual", "http://k.example/m.pdf"), "Kelvor KX-2150", "KX-2150") == 7.5
    sent = json.loads(site.requests[-1].body)
    assert sent["model"] == "test-model" and sent["temperature"] == 0
    assert "User manual" in sent["messages"][1]["content"] and "KX-2150" in sent["messages"][1]["content"]
    chat_answer(site, '{"follow": 0}')
    assert policy.score_link(link("Careers"), "", "KX-2150") == 0.0


def test_openai_policy_judges_with_the_model(chat):
    site, policy = chat
    chat_answer(site, '{"keep": false, "reason": "a brochure,\\n not a manual"}')
    decision = policy.judge(candidate(MANUAL_TEXT, 24))
    assert decision == Decision(False, "model: a brochure, not a manual", 0.8)
    assert "Owner's manual" in json.loads(site.requests[-1].body)["messages"][1]["content"]


def test_openai_policy_falls_back_to_keywords_on_an_unreadable_answer(chat):
    site, policy = chat
    chat_answer(site, "I think you should keep it.")
    decision = policy.judge(candidate(MANUAL_TEXT, 24))
    assert decision.keep and decision.reason.startswith("keyword fallback (answer not JSON: ")
    assert decision.reason.endswith(KEYWORD.judge(candidate(MANUAL_TEXT, 24)).reason)
    chat_answer(site, '{"keep": "yes"}')
    assert policy.judge(candidate(MANUAL_TEXT, 24)).reason.startswith("keyword fallback (answer has no boolean keep")
    chat_answer(site, '{"follow": "high"}')
    assert policy.score_link(link("Brochure"), "", None) == KEYWORD.score_link(link("Brochure"), "", None)


def test_openai_policy_falls_back_once_the_endpoint_fails(chat):
    site, policy = chat
    site.add("/v1/chat/completions", 401, {"Content-Type": "application/json"}, '{"error": "bad key"}')
    first = policy.judge(candidate(MANUAL_TEXT, 24))
    assert first.keep and first.reason.startswith("keyword fallback (endpoint failed: ") and "401" in first.reason
    asked = len(site.requests)
    second = policy.judge(candidate(MANUAL_TEXT, 24))
    assert "endpoint failed earlier" in second.reason and len(site.requests) == asked  # not asked again
    assert isinstance(get_policy("openai", client=policy.client), OpenAIPolicy)
