"""The Hierarchical Appliance Graph: format, loading, validation."""

from mage_cli.hag.io import load_hag, load_hag_dict, load_hag_text, problems_in_file, save_hag
from mage_cli.hag.model import PAGE_TYPES, Hag, Part

__all__ = ["Hag", "Part", "PAGE_TYPES", "load_hag", "load_hag_dict", "load_hag_text", "problems_in_file", "save_hag"]
