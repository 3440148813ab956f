"""MAGE data synthesis: tasks and plans from templates, closed-loop disturbances, auxiliary data."""
