"""The compiled schema check (mage_cli/schemas.py): it only ever answers "valid" where jsonschema would, so the
messages users see stay jsonschema's; checked on the shipped HAGs and random mutations of them."""

from __future__ import annotations

import copy
import random
from pathlib import Path
from typing import Any

import yaml

from mage_cli.schemas import _as_draft7, _fast_check, iter_errors, validator

ROOT = Path(__file__).parent.parent
VALUES: list[Any] = [1, "x", None, [], {}, True, -3.5, "Bad Id!", 0, "1", "a,b", {"a": 1}, [1], "", "press", "1s",
                     {"inc": "x"}]


def _docs() -> list[dict[str, Any]]:
    paths = sorted((ROOT / "examples").rglob("*.yaml")) + sorted((ROOT / "tests" / "fixtures").rglob("*.yaml"))
    docs = [yaml.safe_load(p.read_text(encoding="utf-8")) for p in paths]
    return [d for d in docs if isinstance(d, dict) and "parts" in d]


def _mutate(doc: dict[str, Any], rng: random.Random) -> dict[str, Any]:
    doc = copy.deepcopy(doc)
    for _ in range(rng.randint(1, 3)):
        node: Any = doc
        for _ in range(rng.randint(0, 6)):
            if isinstance(node, dict) and node:
                node = node[rng.choice(sorted(node))]
            elif isinstance(node, list) and node:
                node = rng.choice(node)
        if isinstance(node, dict) and node:
            key, roll = rng.choice(sorted(node)), rng.random()
            if roll < 0.3:
                del node[key]
            elif roll < 0.7:
                node[key] = copy.deepcopy(rng.choice(VALUES))
            else:
                node[rng.choice(["extra", "repeat", "timers", "chords", "events", "delay", "when"])] = copy.deepcopy(rng.choice(VALUES))
        elif isinstance(node, list):
            node.append(copy.deepcopy(rng.choice(VALUES)))
    return doc


def _refused_by_both(schema: str, docs: list[dict[str, Any]], mutations: int, seed: int) -> int:
    """Check the fast check against jsonschema on `docs` and `mutations` random mutations of each; how
    many candidates jsonschema refused."""
    fast = _fast_check(schema)
    assert fast is not None  # fastjsonschema is a base dependency; shared schemas are inlined
    rng = random.Random(seed)
    refused = 0
    for doc in docs:
        for candidate in [doc] + [_mutate(doc, rng) for _ in range(mutations)]:
            slow = validator(schema).is_valid(candidate)
            refused += not slow
            assert fast(candidate) == slow
            assert (list(iter_errors(schema, candidate)) == []) == slow
    return refused


def test_the_fast_check_never_passes_what_jsonschema_refuses() -> None:
    docs = _docs()
    assert len(docs) >= 20
    assert _refused_by_both("hag", docs, 3, 0) > 30  # the mutations do break documents (51 of 152 at seed 0)


def test_schemas_draft07_cannot_say_get_no_fast_check() -> None:
    assert _as_draft7({"type": "array", "prefixItems": [{"type": "string"}]}) is None
    assert _as_draft7({"properties": {"a": {"$ref": "other.schema.json#/x"}}}) is None
    converted = _as_draft7({"$schema": "https://json-schema.org/draft/2020-12/schema",
                            "dependentSchemas": {"a": {"required": ["b"]}}, "enum": [{"prefixItems": 1}]})
    assert converted == {"$schema": "http://json-schema.org/draft-07/schema#",
                         "dependencies": {"a": {"required": ["b"]}}, "enum": [{"prefixItems": 1}]}


def test_record_schemas_with_a_shared_action_schema_get_a_fast_check_that_agrees() -> None:
    from mage_cli.synth.plans import SynthConfig, synthesize_files

    records = list(synthesize_files([ROOT / "examples" / "hag" / "microwave.yaml"], SynthConfig(tasks_per_appliance=4)))
    assert records
    assert _refused_by_both("task", records, 40, 1) > 20
    bad_action = copy.deepcopy(records[0])
    bad_action["plan"][0] = {"name": "press", "args": {"part": "door", "count": 0}}
    assert not _fast_check("task")(bad_action) and not validator("task").is_valid(bad_action)


def test_the_compiled_check_is_cached_on_disk_and_a_bad_cache_file_is_rebuilt(tmp_path, monkeypatch) -> None:
    import fastjsonschema

    from mage_cli.schemas import _compiled_check, _inline_refs, load_schema

    monkeypatch.setenv("MAGE_CACHE_DIR", str(tmp_path))
    schema = _as_draft7(_inline_refs(load_schema("hag")))
    fresh = fastjsonschema.compile(schema)
    first = _compiled_check(schema)
    [cached] = list((tmp_path / "schemas").iterdir())
    second = _compiled_check(schema)  # from the file
    rng = random.Random(3)
    for doc in _docs():
        for candidate in [doc, *(_mutate(doc, rng) for _ in range(20))]:
            answers = []
            for check in (fresh, first, second):
                try:
                    check(candidate)
                    answers.append(True)
                except fastjsonschema.JsonSchemaException:
                    answers.append(False)
            assert answers[0] == answers[1] == answers[2]
    cached.write_bytes(b"not a code object")
    rebuilt = _compiled_check(schema)
    valid = next(doc for doc in _docs() if not list(iter_errors("hag", doc)))
    assert rebuilt(valid) == fresh(valid)  # both hand back the checked data
    with_bad_id = {**valid, "parts": [{**valid["parts"][0], "id": "Bad Id!"}]}
    raised = []
    for check in (fresh, rebuilt):
        try:
            check(with_bad_id)
        except fastjsonschema.JsonSchemaException:
            raised.append(True)
    assert raised == [True, True]
    assert cached.read_bytes() != b"not a code object"
