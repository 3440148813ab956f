"""Regenerate examples/hag/<category>.yaml from the library (run after changing a category)."""

from pathlib import Path

from mage_cli.library.examples import write_examples

if __name__ == "__main__":
    for path in write_examples(Path(__file__).resolve().parents[1] / "examples" / "hag"):
        print(path)
