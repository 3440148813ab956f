"""The ground floor for records and files: atomic writes, JSONL in and out, sha256, YAML.

Every module that writes a file or reads a record file goes through here, so there is one place that
decides how a file is replaced (temporary file in the same folder, fsync, rename, the mode a plain
``open()`` would give), how a record is serialised (the bytes the committed checksums were made from)
and how a bad line is reported (one typed error naming ``file:line``).

This module imports only the standard library and `mage_cli.errors`; PyYAML is imported when a YAML
function is first called, so a command that never touches YAML never pays for it.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import stat
import tempfile
import threading
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable, Iterator

from mage_cli.errors import HagError, RecordError

if TYPE_CHECKING:  # only for annotations; never imported at run time
    import yaml

__all__ = [
    "write_text_atomic", "write_bytes_atomic", "write_json",
    "json_line", "jsonl_text", "write_jsonl", "iter_jsonl", "read_jsonl",
    "sha256_hex", "sha256_file",
    "parse_yaml_with_lines", "read_yaml_with_lines", "read_yaml", "line_of", "dump_yaml",
]

_BLOCK = 1 << 20  # read size for hashing: large files are never held in memory whole
_UMASK_LOCK = threading.Lock()


# ----- atomic writes

def _umask() -> int:
    """The process umask, read without changing it where the OS allows."""
    try:  # Linux >= 4.7 reports it; reading it cannot race with other threads creating files
        with open("/proc/self/status", encoding="ascii") as handle:
            for line in handle:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    with _UMASK_LOCK:  # elsewhere the only way to read it is to set it; set a restrictive value meanwhile
        mask = os.umask(0o077)
        os.umask(mask)
    return mask


def _mode_for(path: Path) -> int:
    """The permission bits `open(path, "w")` would leave: an existing file keeps its own, a new one gets
    0666 less the umask. mkstemp creates 0600 files, which is not what a user expects of an output."""
    try:
        return stat.S_IMODE(os.stat(path).st_mode)
    except FileNotFoundError:
        return 0o666 & ~_umask()


def write_bytes_atomic(path: Path | str, data: bytes) -> None:
    """Replace `path` with `data` atomically: readers see the old file or the new one, never a part.

    The parent folder is created. The bytes are written to a temporary file in the same folder (a
    rename is atomic only within one file system), flushed to disk, given the mode a plain open() would
    give, then renamed over the target. On any failure the temporary file is removed.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fchmod(handle.fileno(), _mode_for(path))
            os.fsync(handle.fileno())  # the rename must not reach the disk before the data does
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_text_atomic(path: Path | str, text: str) -> None:
    """Replace `path` with UTF-8 `text` atomically (see `write_bytes_atomic`). Newlines are written as
    given, on every platform, so the bytes (and their checksums) do not depend on the OS."""
    write_bytes_atomic(path, text.encode("utf-8"))


def write_json(path: Path | str, data: Any, *, indent: int = 2, ensure_ascii: bool = True) -> None:
    """Write one JSON document (a manifest, a summary) atomically, with a final newline."""
    write_text_atomic(path, json.dumps(data, indent=indent, ensure_ascii=ensure_ascii) + "\n")


# ----- JSONL

def json_line(record: Any, *, sort_keys: bool = False, ensure_ascii: bool = False) -> str:
    """One record as one JSON line, without the newline.

    The default is the canonical record line: keys in the order the record was built, text kept as
    UTF-8. The options exist for the files whose committed bytes were made with other settings
    (the library index sorts its keys and escapes non-ASCII); they must not change for existing files.
    """
    return json.dumps(record, ensure_ascii=ensure_ascii, sort_keys=sort_keys, separators=(", ", ": "))


def jsonl_text(records: Iterable[Any], *, sort_keys: bool = False, ensure_ascii: bool = False) -> str:
    """The JSONL text of `records`: one `json_line` each, each ending in a newline."""
    return "".join(json_line(r, sort_keys=sort_keys, ensure_ascii=ensure_ascii) + "\n" for r in records)


def write_jsonl(path: Path | str, records: Iterable[Any], *, sort_keys: bool = False,
                ensure_ascii: bool = False) -> int:
    """Write `records` as a JSONL file atomically; return how many were written."""
    text = jsonl_text(records, sort_keys=sort_keys, ensure_ascii=ensure_ascii)
    write_text_atomic(path, text)
    return text.count("\n")


def iter_jsonl(lines: Iterable[str | bytes], source: str) -> Iterator[tuple[int, dict[str, Any]]]:
    """(line number, record) for every non-blank line of a JSONL stream; blank lines are skipped.

    `lines` may be bytes (a file opened "rb", stdin's buffer: each line is decoded on its own, so a non-UTF-8
    line is reported by its number) or text (a StringIO, a text file: its decoder reads ahead, so a bad
    byte is reported at the line being read). Raises RecordError naming
    `source:line` for a line that is not UTF-8, not JSON, or not a JSON object.
    """
    iterator = iter(lines)
    number = 0
    while True:
        try:
            line = next(iterator)
        except StopIteration:
            return
        except UnicodeDecodeError:  # a text stream decodes ahead in blocks: the bad byte is here or later
            raise RecordError("not UTF-8 text (on this line or a later one)", where=f"{source}:{number + 1}",
                              fix="give a UTF-8 JSONL file, one JSON object per line") from None
        number += 1
        if isinstance(line, bytes):
            try:
                line = line.decode("utf-8")
            except UnicodeDecodeError:
                raise RecordError("not UTF-8 text", where=f"{source}:{number}",
                                  fix="give a UTF-8 JSONL file, one JSON object per line") from None
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as err:
            raise RecordError(f"not JSON ({err.msg})", where=f"{source}:{number}",
                              fix="give one JSON object per line; regenerate the file if a run was cut off") from None
        if not isinstance(record, dict):
            raise RecordError(f"a record must be a JSON object, not {type(record).__name__}",
                              where=f"{source}:{number}", fix="give one JSON object per line")
        yield number, record


def read_jsonl(path: Path | str) -> Iterator[dict[str, Any]]:
    """The records of a JSONL file, in order (see `iter_jsonl` for the errors). The file is read line by
    line, so a large file is never held in memory whole."""
    path = Path(path)
    try:
        handle = path.open("rb")
    except FileNotFoundError:
        raise RecordError("no such file", where=str(path), fix="check the path") from None
    except IsADirectoryError:
        raise RecordError("is a folder, not a JSONL file", where=str(path), fix="give the path of a .jsonl file") from None
    with handle:
        for _, record in iter_jsonl(handle, str(path)):
            yield record


# ----- checksums

def sha256_hex(data: str | bytes) -> str:
    """Hex sha256 of bytes, or of text encoded as UTF-8."""
    return hashlib.sha256(data.encode("utf-8") if isinstance(data, str) else data).hexdigest()


def sha256_file(path: Path | str) -> str:
    """Hex sha256 of a file's bytes, read in blocks."""
    digest = hashlib.sha256()
    with Path(path).open("rb") as handle:
        for block in iter(lambda: handle.read(_BLOCK), b""):
            digest.update(block)
    return digest.hexdigest()


# ----- YAML (PyYAML imported on first use)

@functools.lru_cache(maxsize=None)
def _yaml() -> Any:
    import yaml

    return yaml


def _fast_loader() -> Any:
    """libyaml's loader when PyYAML was built with it, else the pure-Python one."""
    yaml = _yaml()
    return getattr(yaml, "CSafeLoader", None)


def _scalar(node: "yaml.Node") -> Any:
    """The value of a scalar node, as safe_load reads it (the composer already resolved its tag)."""
    return _yaml().constructor.SafeConstructor().construct_object(node, deep=True)


def _compose(text: str) -> "yaml.Node | None":
    """The YAML node tree; libyaml when available, the pure parser for its error messages."""
    yaml = _yaml()
    fast = _fast_loader()
    if fast is not None:
        try:
            return yaml.compose(text, Loader=fast)
        except yaml.YAMLError:
            pass  # parse again below, so errors read the same with or without libyaml
    return yaml.compose(text, Loader=yaml.SafeLoader)


def _build(node: "yaml.Node", path: tuple, lines: dict[tuple, int]) -> Any:
    yaml = _yaml()
    lines[path] = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        out: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = _scalar(key_node) if isinstance(key_node, yaml.ScalarNode) else yaml.safe_load(yaml.serialize(key_node))
            if key in out:
                raise HagError(f"duplicate key {key!r}", where=f"line {key_node.start_mark.line + 1}",
                               fix="remove one of the two entries")
            lines[path + (key,)] = key_node.start_mark.line + 1
            out[key] = _build(value_node, path + (key,), lines)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_build(child, path + (i,), lines) for i, child in enumerate(node.value)]
    return _scalar(node) if isinstance(node, yaml.ScalarNode) else yaml.safe_load(yaml.serialize(node))


def _syntax_error(err: Exception, source: str) -> HagError:
    mark = getattr(err, "problem_mark", None)
    line = mark.line + 1 if mark else 1
    problem = getattr(err, "problem", None) or str(err).splitlines()[0]
    return HagError(f"YAML syntax error: {problem}", where=f"{source}:{line}",
                    fix="fix the indentation or quoting on that line")


def parse_yaml_with_lines(text: str, source: str) -> tuple[Any, dict[tuple, int]]:
    """Parse YAML text; return the data and a map from JSON path to 1-based line."""
    yaml = _yaml()
    try:
        root = _compose(text)
    except yaml.YAMLError as err:
        raise _syntax_error(err, source) from None
    if root is None:
        raise HagError("the file is empty", where=f"{source}:1", fix="write a HAG (see docs/hag-format.md)")
    lines: dict[tuple, int] = {}
    try:
        data = _build(root, (), lines)
    except HagError as err:
        raise HagError(err.message, where=f"{source}:{(err.where or 'line 1').split()[-1]}", fix=err.fix) from None
    return data, lines


def line_of(lines: dict[tuple, int], path: tuple) -> int:
    """Line of the deepest known prefix of `path`."""
    path = tuple(path)
    while path and path not in lines:
        path = path[:-1]
    return lines.get(path, 1)


def _read_yaml_text(path: Path | str) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise HagError("no such file", where=str(path), fix="check the path") from None
    except UnicodeDecodeError:
        raise HagError("not UTF-8 text", where=str(path), fix="save the file as UTF-8 YAML") from None
    except IsADirectoryError:
        raise HagError("is a folder; a HAG file is expected", where=str(path), fix="pass a HAG YAML file") from None
    except OSError as err:
        raise HagError(f"cannot be read ({err.strerror})", where=str(path), fix="check the path") from None


def read_yaml_with_lines(path: Path | str) -> tuple[Any, dict[tuple, int]]:
    """Read a YAML file with its line map; errors name the file."""
    return parse_yaml_with_lines(_read_yaml_text(path), str(path))


def read_yaml(path: Path | str) -> Any:
    """Read a YAML file without a line map (faster: libyaml builds the data directly); errors name the file."""
    yaml = _yaml()
    text = _read_yaml_text(path)
    try:
        return yaml.load(text, Loader=_fast_loader() or yaml.SafeLoader)
    except yaml.YAMLError as err:
        raise _syntax_error(err, str(path)) from None


@functools.lru_cache(maxsize=None)
def _dumper() -> type:
    """A SafeDumper writing multi-line strings as literal blocks (readable manuals and notes)."""
    yaml = _yaml()

    class _Dumper(yaml.SafeDumper):
        pass

    def _str_presenter(dumper: Any, value: str) -> Any:
        style = "|" if "\n" in value else None
        return dumper.represent_scalar("tag:yaml.org,2002:str", value, style=style)

    _Dumper.add_representer(str, _str_presenter)
    return _Dumper


def dump_yaml(data: Any) -> str:
    """Deterministic YAML text (key order kept, unicode kept)."""
    return _yaml().dump(data, Dumper=_dumper(), sort_keys=False, allow_unicode=True, width=110,
                        default_flow_style=None)
