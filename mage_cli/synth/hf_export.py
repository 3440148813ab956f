"""`mage dataset export --format hf`: a dataset folder as a Hugging Face `datasets` folder.

The folder is what the Hub shows and `datasets` reads: Parquet shards under
`data/<config>/<split>-NNNNN-of-NNNNN.parquet` (configs open_loop, closed_loop, grounding, aux; splits
train, validation, bench), images stored in the shards as `Image` features (PNG bytes, so the folder
stands alone), a dataset card (README.md) whose YAML header maps configs and splits to shards, and
`export.json` (counts, the build config, versions and each shard's sha256; schemas/hf_export.schema.json).
Every record keeps all its fields: scalars as columns of their type, nested values (states, plans,
goals) as JSON text. Load it with `datasets.load_dataset(DIR, "open_loop")` or
`load_dataset("parquet", data_files=...)`. The same dataset and library versions give the same bytes.
"""

from __future__ import annotations

import json
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

from mage_cli import __version__
from mage_cli.fileio import sha256_file, write_json, write_text_atomic
from mage_cli.synth.export import ExportError, _open_dataset

EXPORT_VERSION = 1
SHARD_ROWS = 2000  # rows per Parquet shard (224-pixel PNGs: about 50 MB a shard)
# config name, record file, schema of its records
CONFIGS = (("open_loop", "tasks.jsonl", "task"), ("closed_loop", "closed_loop.jsonl", "closed_loop"),
           ("grounding", "grounding.jsonl", "grounding"), ("aux", "aux.jsonl", "aux"))
IMAGE_COLUMNS = ("image",)


@dataclass(frozen=True)
class HFExportSummary:
    """What an export wrote: rows per config and split, and the shard files."""

    out: Path
    counts: dict[str, dict[str, int]]
    files: list[str]


def _image_path(config: str, record: dict[str, Any]) -> str | None:
    """The dataset-relative path of a record's image (grounding and alignment records name a view)."""
    from mage_cli.synth.aux import ALIGNMENT_KINDS

    image = record.get("image")
    if not image:
        return None
    if config == "grounding":
        return f"library/{record['appliance']}/views/{image}"
    if config == "aux" and record.get("kind") in ALIGNMENT_KINDS:
        return f"library/{record['appliance']}/views/{record['appliance']}/{image}.png"
    return str(image)


def _column_type(values: Iterable[Any]) -> str:
    """The Parquet type of a column: string, int64, float64, bool, lists of ints, floats or strings, or
    json (other nested values as JSON text)."""
    values = [v for v in values if v is not None]
    kinds = {type(v) for v in values}
    if kinds == {list}:
        inner = {type(x) for v in values for x in v}
        if inner and inner <= {int, float} and bool not in inner:
            return "ints" if inner == {int} else "floats"
        if inner == {str}:
            return "strings"
    if not kinds or kinds == {str}:
        return "string"
    if kinds == {bool}:
        return "bool"
    if kinds == {int}:
        return "int64"
    if kinds <= {int, float}:
        return "float64"
    return "json"


def _features(rows: list[dict[str, Any]]) -> tuple[Any, dict[str, str]]:
    """The `datasets.Features` of a config's rows (keys in first-seen order) and each column's type."""
    from datasets import Features, Image, Sequence, Value

    keys: dict[str, None] = {}
    for row in rows:
        keys.update(dict.fromkeys(row))
    types = {k: "image" if k in IMAGE_COLUMNS else _column_type(r.get(k) for r in rows) for k in keys}
    values = {"string": Value("string"), "json": Value("string"), "bool": Value("bool"),
              "int64": Value("int64"), "float64": Value("float64"), "image": Image(),
              "ints": Sequence(Value("int64")), "floats": Sequence(Value("float64")), "strings": Sequence(Value("string"))}
    return Features({k: values[t] for k, t in types.items()}), types


def _cell(value: Any, kind: str) -> Any:
    if value is None:
        return None
    if kind == "json":
        return json.dumps(value, sort_keys=True, ensure_ascii=False)
    if kind == "float64":
        return float(value)
    if kind == "floats":
        return [float(x) for x in value]
    return value


def _records(root: Path, config: str, name: str, schema: str, seed: int) -> list[dict[str, Any]]:
    """A config's records with the split the dataset gives them and their image as PNG bytes."""
    from mage_cli.synth.dataset import split_for
    from mage_cli.synth.jsonl import read_record_file

    out = []
    for record in read_record_file(str(root / name), schema):
        record = dict(record)
        if config == "grounding":  # as in the ShareGPT export: the dataset's split, not the library's
            record["split"] = split_for(record["appliance"], record["split"], seed)
        relative = _image_path(config, record)
        if relative is not None:
            file = root / relative
            if not file.is_file():
                raise ExportError(f"{relative} is missing from the dataset", where=record["id"],
                                  fix="rebuild the dataset with `mage dataset build` (it resumes)")
            record["image"] = {"bytes": file.read_bytes(), "path": relative}
        out.append(record)
    return out


def _card(manifest: dict[str, Any], counts: dict[str, dict[str, int]], sums: dict[str, str]) -> str:
    """README.md: the YAML header `datasets` and the Hub read, then counts, config and checksums."""
    lines = ["---", "configs:"]
    for config, splits in counts.items():
        lines += [f"- config_name: {config}", "  data_files:"]
        for split in splits:
            lines += [f"  - split: {split}", f"    path: data/{config}/{split}-*.parquet"]
    lines += ["tags:", "- robotics", "- appliances", "- planning", "pretty_name: mage appliance dataset", "---", "",
              "# mage appliance dataset", "",
              "Written by `mage dataset export --format hf` from a `mage dataset build` folder: tasks with plans "
              "(open_loop), disturbed steps with their corrective action (closed_loop), part boxes on rendered "
              "views (grounding) and auxiliary questions (aux). Nested fields (states, plans, goals) are JSON text.",
              "", "## Counts", ""]
    splits = sorted({s for c in counts.values() for s in c})
    lines += ["| config | " + " | ".join(splits) + " |", "|---|" + "---|" * len(splits)]
    for config, by_split in counts.items():
        lines.append(f"| {config} | " + " | ".join(str(by_split.get(s, 0)) for s in splits) + " |")
    lines += ["", "## Build config", "", "```json", json.dumps(manifest.get("config", {}), indent=1, sort_keys=True),
              "```", "", f"mage {__version__}; dataset versions: "
              f"{json.dumps(manifest.get('versions', {}), sort_keys=True)}", "", "## Checksums (sha256)", ""]
    lines += [f"- `{path}`: `{digest}`" for path, digest in sums.items()]
    return "\n".join(lines) + "\n"


def export_hf(root: Path, out: Path, *, shard_rows: int = SHARD_ROWS) -> HFExportSummary:
    """Write the Hugging Face folder of dataset `root` at `out` (built beside it, then moved in place)."""
    import datasets

    datasets.disable_progress_bars()  # the CLI reports what was written; datasets' bars would only add noise
    try:
        return _export(root, out, shard_rows)
    finally:
        datasets.enable_progress_bars()


def _export(root: Path, out: Path, shard_rows: int) -> HFExportSummary:
    from datasets import Dataset

    root, out = Path(root), Path(out)
    manifest = _open_dataset(root)
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise ExportError("already exists", where=str(out), fix="pass a new --out folder, or remove this one")
    if out.resolve() == root.resolve() or root.resolve() in out.resolve().parents:
        raise ExportError("is inside the dataset folder", where=str(out), fix="pass an --out folder outside it")
    seed = int(manifest.get("config", {}).get("seed", 0))
    partial = out.with_name(out.name + ".partial")
    shutil.rmtree(partial, ignore_errors=True)
    counts: dict[str, dict[str, int]] = {}
    sums: dict[str, str] = {}
    for config, name, schema in CONFIGS:
        rows = _records(root, config, name, schema, seed)
        if not rows:
            continue
        features, types = _features(rows)
        by_split: dict[str, list[dict[str, Any]]] = {}
        for row in rows:
            by_split.setdefault(row["split"], []).append({k: _cell(row.get(k), types[k]) for k in types})
        counts[config] = {split: len(part) for split, part in sorted(by_split.items())}
        for split, part in sorted(by_split.items()):
            shards = max(1, -(-len(part) // max(1, shard_rows)))
            for k in range(shards):
                rel = f"data/{config}/{split}-{k:05d}-of-{shards:05d}.parquet"
                (partial / rel).parent.mkdir(parents=True, exist_ok=True)
                chunk = part[k * shard_rows:(k + 1) * shard_rows]
                Dataset.from_list(chunk, features=features).to_parquet(str(partial / rel))
                sums[rel] = sha256_file(partial / rel)
    write_text_atomic(partial / "README.md", _card(manifest, counts, sums))
    write_json(partial / "export.json", {"schema_version": EXPORT_VERSION, "format": "hf", "mage": __version__,
                                         "dataset": {"config": manifest.get("config", {}),
                                                     "versions": manifest.get("versions", {})},
                                         "counts": counts, "files": sums})
    if out.exists():
        out.rmdir()
    partial.rename(out)
    return HFExportSummary(out, counts, list(sums))
