"""Build glue that pyproject.toml cannot express: ship the top-level `schemas/` and `templates/`.

The design keeps both folders at the top of the repository (they are read and edited by people,
not only by mage). `package_dir` maps them into the wheel as the data packages
`mage_cli._shipped.schemas` and `mage_cli._shipped.templates`, so there is one committed copy and no
copy step; `mage_cli.schemas.shipped_folder` finds them in either layout. Everything else (metadata,
dependencies, package data patterns) is in pyproject.toml.
"""

from setuptools import find_packages, setup

SHIPPED = {"mage_cli._shipped.schemas": "schemas", "mage_cli._shipped.templates": "templates"}

setup(
    packages=find_packages(include=["mage_cli", "mage_cli.*"]) + list(SHIPPED),
    package_dir=SHIPPED,
)
