"""`python -m mage_cli ...` runs the `mage` command."""

from mage_cli.cli.app import run

run()
