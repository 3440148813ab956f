"""Locating and applying the JSON Schemas shipped in `schemas/`, with schema_version checks.

`schemas/` and `templates/` live at the top level of the repository (one copy, the source of truth).
The wheel build maps them into the package as `mage_cli/_shipped/schemas` and
`mage_cli/_shipped/templates` (see `setup.py`), so `shipped_folder` looks there first and falls back
to the checkout's top level for a plain clone or an editable install.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from typing import Any, Iterator

import jsonschema

from mage_cli.errors import InstallError, SchemaVersionError

SHIPPED_FOLDERS = ("schemas", "templates")


def shipped_folder(name: str) -> Path:
    """The folder of shipped data `name` (`schemas` or `templates`), installed or in the checkout.

    Never raises: when neither place exists the packaged path is returned, and readers raise an
    `InstallError` naming it (see `require_shipped`).
    """
    if name not in SHIPPED_FOLDERS:
        raise ValueError(f"no shipped folder {name!r}")
    package = Path(__file__).resolve().parent
    packaged = package / "_shipped" / name  # an installed wheel
    checkout = package.parent / name  # a clone or an editable install: the top-level folder itself
    # The packaged copy wins so that an unrelated `schemas/` beside site-packages is never picked up.
    for candidate in (packaged, checkout):
        if candidate.is_dir():
            return candidate
    return packaged


def require_shipped(path: Path) -> Path:
    """`path` if it exists, else an `InstallError` saying that this mage installation is incomplete."""
    if not path.exists():
        raise InstallError(f"{path.name} is missing from this mage installation (looked for {path})",
                           fix='reinstall mage-cli (pip install --force-reinstall mage-cli), or run from a full '
                               'clone of the repository')
    return path


SCHEMA_DIR = shipped_folder("schemas")

# The schema_version each file kind of this release reads and writes.
SUPPORTED_VERSIONS: dict[str, int] = {"hag": 2, "templates": 1, "task": 1, "closed_loop": 1, "aux": 1, "grounding": 1,
                                      "collect_manifest": 1}
# Older versions a kind still reads (HAG v1 files are read as they are: v1 is a subset of v2).
READABLE_VERSIONS: dict[str, tuple[int, ...]] = {"hag": (1, 2)}


@lru_cache(maxsize=None)
def load_schema(name: str) -> dict[str, Any]:
    """The schema `schemas/<name>.schema.json`."""
    return json.loads(require_shipped(SCHEMA_DIR / f"{name}.schema.json").read_text(encoding="utf-8"))


@lru_cache(maxsize=None)
def _registry() -> Any:
    from referencing import Registry, Resource

    resources = []
    for path in sorted(require_shipped(SCHEMA_DIR).glob("*.schema.json")):
        schema = json.loads(path.read_text(encoding="utf-8"))
        resources.append((path.name, Resource.from_contents(schema)))
        if "$id" in schema:
            resources.append((schema["$id"], Resource.from_contents(schema)))
    return Registry().with_resources(resources)


@lru_cache(maxsize=None)
def validator(name: str) -> jsonschema.protocols.Validator:
    """A cached validator for schema `name` (references to sibling schemas resolve)."""
    schema = load_schema(name)
    cls = jsonschema.validators.validator_for(schema)
    return cls(schema, registry=_registry())


def check_version(kind: str, data: Any, where: str) -> None:
    """Refuse a record whose schema_version this release does not read."""
    expected = SUPPORTED_VERSIONS[kind]
    readable = READABLE_VERSIONS.get(kind, (expected,))
    if not isinstance(data, dict):
        raise SchemaVersionError(f"a {kind} file must be a YAML mapping, not a {type(data).__name__}", where=where,
                                 fix=f"start the file with `schema_version: {expected}` and the top-level keys")
    found = data.get("schema_version")
    if found is None:
        raise SchemaVersionError(f"no schema_version in this {kind} file", where=where,
                                 fix=f"add `schema_version: {expected}` at the top")
    if isinstance(found, bool) or found not in readable:
        versions = " and ".join(map(str, readable))
        raise SchemaVersionError(
            f"schema_version {found!r} is not supported (this mage reads {kind} version{'s' if len(readable) > 1 else ''} "
            f"{versions})",
            where=where,
            fix="upgrade mage, or convert the file to version "
                f"{expected} (see docs/{kind}-format.md)" if isinstance(found, int) and found > expected
            else f"set schema_version: {expected} (see docs/{kind}-format.md)",
        )


# keywords of JSON Schema 2019-09/2020-12 with no draft-07 form: a schema using one gets no fast check
_NEWER_KEYWORDS = frozenset({"prefixItems", "unevaluatedProperties", "unevaluatedItems", "dependentRequired",
                             "$dynamicRef", "$dynamicAnchor", "$recursiveRef", "$recursiveAnchor", "$anchor",
                             "minContains", "maxContains"})


def _as_draft7(node: Any) -> Any:
    """A schema in draft-07 terms (`dependentSchemas` is draft-07's `dependencies`), or None when it uses a
    keyword draft-07 cannot say or a reference outside itself."""
    if isinstance(node, dict):
        out: dict[str, Any] = {}
        for key, value in node.items():
            if key in _NEWER_KEYWORDS or (key == "$ref" and not str(value).startswith("#")):
                return None
            if key == "$schema":
                out[key] = "http://json-schema.org/draft-07/schema#"
                continue
            converted = _as_draft7(value) if key not in ("const", "enum", "default", "examples") else value
            if converted is None and value is not None:
                return None
            out["dependencies" if key == "dependentSchemas" else key] = converted
        return out
    if isinstance(node, list):
        items = [_as_draft7(v) for v in node]
        return None if any(i is None and v is not None for i, v in zip(items, node)) else items
    return node


def _has_local_ref(node: Any) -> bool:
    if isinstance(node, dict):
        return any((k == "$ref" and str(v).startswith("#")) or _has_local_ref(v) for k, v in node.items())
    return isinstance(node, list) and any(_has_local_ref(v) for v in node)


def _inline_refs(node: Any, depth: int = 0) -> Any:
    """`node` with each `$ref` to another shipped schema file replaced by that schema, where the file has no
    references of its own into itself (which would point elsewhere once inlined); the rest stays as it is."""
    if isinstance(node, list):
        return [_inline_refs(v, depth) for v in node]
    if not isinstance(node, dict):
        return node
    ref = node.get("$ref")
    if isinstance(ref, str) and ref.endswith(".schema.json") and "/" not in ref and depth < 8:
        target = load_schema(ref[: -len(".schema.json")])
        if not _has_local_ref(target):
            inlined = {k: v for k, v in target.items() if k not in ("$schema", "$id")}
            siblings = {k: v for k, v in node.items() if k != "$ref"}
            return {"allOf": [_inline_refs(inlined, depth + 1)], **siblings} if siblings else _inline_refs(inlined, depth + 1)
    return {k: (v if k in ("const", "enum", "default", "examples") else _inline_refs(v, depth)) for k, v in node.items()}


def cache_dir() -> Path:
    """Where mage keeps what it can rebuild (compiled schema checks): $MAGE_CACHE_DIR, else
    $XDG_CACHE_HOME/mage, else ~/.cache/mage. Deleting it only costs time."""
    import os

    if os.environ.get("MAGE_CACHE_DIR"):
        return Path(os.environ["MAGE_CACHE_DIR"])
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "mage"


def _compiled_check(schema: dict) -> Any:
    """fastjsonschema's check of `schema`, its generated code compiled once per machine: generating and
    compiling the HAG check takes about 0.35 s, loading the cached code object about a millisecond. The
    cache key holds the schema, fastjsonschema's and Python's versions; a cache that cannot be read or
    written is skipped."""
    import hashlib
    import marshal
    import os
    import re
    import sys

    import fastjsonschema

    text = json.dumps(schema, sort_keys=True)
    key = hashlib.sha256(f"{fastjsonschema.VERSION}\n{sys.version}\n{text}".encode()).hexdigest()[:32]
    path = cache_dir() / "schemas" / f"{key}.marshal"
    try:
        name, code = marshal.loads(path.read_bytes())
    except (OSError, ValueError, EOFError, TypeError):
        source = fastjsonschema.compile_to_code(schema)
        first = re.search(r"^def (\w+)\(", source, re.MULTILINE)  # the generated module's root validator
        if first is None:
            return fastjsonschema.compile(schema)
        name, code = first.group(1), compile(source, f"<fastjsonschema check {key}>", "exec")
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            partial = path.with_name(f".{path.name}.{os.getpid()}")
            partial.write_bytes(marshal.dumps((name, code)))
            os.replace(partial, path)
        except OSError:
            pass
    namespace: dict[str, Any] = {}
    exec(code, namespace)  # noqa: S102 - code fastjsonschema generated from a shipped schema
    return namespace[name]


@lru_cache(maxsize=None)
def _fast_check(name: str) -> Any:
    """A compiled check of schema `name` (fastjsonschema: the HAG schema in about a tenth of jsonschema's
    time), or None when the schema or the package does not allow one. It only ever says "valid": any
    failure goes to jsonschema, whose messages mage reports."""
    try:
        import fastjsonschema
    except ImportError:
        return None
    schema = _as_draft7(_inline_refs(load_schema(name)))
    if schema is None:
        return None
    check = _compiled_check(schema)

    def valid(data: Any) -> bool:
        try:
            check(data)
        except fastjsonschema.JsonSchemaException:
            return False
        return True

    return valid


def iter_errors(name: str, data: Any) -> Iterator[tuple[tuple, str]]:
    """Schema errors as (json path, message), in a stable order."""
    fast = _fast_check(name)
    if fast is not None and fast(data):
        return
    errors = sorted(validator(name).iter_errors(data), key=lambda e: (list(map(str, e.absolute_path)), e.message))
    for error in errors:
        yield tuple(error.absolute_path), _describe(error)


V2_ONLY_KEYS = ("chords", "events", "repeat")  # HAG keys the schema forbids in schema_version 1 files (`then`)
_PATTERN_RULES = {
    "^[a-z0-9_]+$": "an id of lowercase letters, digits and _",
    "^[^,()\\n]+$": "a name without commas, parentheses or line breaks",
    "^[^\\n]+$": "a name on one line",
}


def _describe(error: jsonschema.ValidationError) -> str:
    where = ".".join(str(p) for p in error.absolute_path) or "top level"
    if error.validator == "required":
        if error.validator_value == ["split"] and isinstance(error.instance, dict) and "pages" in error.instance:
            return f"{where}: 'split' is a required property (train or bench), unless the file is a draft (`draft:`)"
        return f"{where}: {error.message}"
    if error.validator == "minItems" and where == "parts":
        return "parts: a HAG needs at least one part; only a draft (`draft: {stage: collected, by: WHO}`) may have none"
    if error.validator == "additionalProperties":
        return f"{where}: {error.message}"
    if error.validator == "enum":
        return f"{where}: {error.instance!r} is not one of {error.validator_value}"
    if error.validator == "pattern":
        rule = _PATTERN_RULES.get(error.validator_value, f"the form {error.validator_value}")
        return f"{where}: {error.instance!r} must be {rule}"
    if error.validator is None and "dependentSchemas" in error.schema_path:  # HAG v2 programs and timers in a v1 file
        return (f"{where}: {error.instance!r} is schema_version 2 only (timers, stages, delay, keep_warm, remaining, "
                f"computed durations); set schema_version: 2")
    if error.validator is None or error.validator == "false":  # a `false` subschema: the field is forbidden here
        if error.schema_path and error.schema_path[0] == "then":  # the HAG schema's block of v1-only limits
            return f"{where}: {', '.join(V2_ONLY_KEYS)} need schema_version: 2 (set schema_version: 2 to use them)"
        return f"{where}: not allowed on this part (only display parts have it)"
    if error.validator == "oneOf" and isinstance(error.instance, dict) and any(
            k in ("when", "requires", "lit", "access") for k in error.absolute_path):
        return (f"{where}: {error.instance!r} is not a condition spec (a value, a list, {{not: ...}}, or for "
                f"numeric variables comparisons ge, gt, le, lt)")
    if error.validator == "not":
        return f"{where}: {error.instance!r} is not allowed here (only display parts use it)"
    return f"{where}: {error.message}"
