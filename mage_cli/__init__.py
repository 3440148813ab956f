"""mage: manual-grounded appliance manipulation — HAGs, data synthesis, planning, evaluation."""

__version__ = "0.1.0"
