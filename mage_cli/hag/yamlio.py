"""YAML reading that remembers the line of every value, and deterministic YAML writing.

The implementation lives in `mage_cli.fileio` (the one module for records and files); these names stay
importable from here so code written against `mage_cli.hag.yamlio` keeps working. New code imports
`mage_cli.fileio`.
"""

from __future__ import annotations

from mage_cli.fileio import dump_yaml, line_of, parse_yaml_with_lines, read_yaml, read_yaml_with_lines

__all__ = ["dump_yaml", "line_of", "parse_yaml_with_lines", "read_yaml", "read_yaml_with_lines"]
