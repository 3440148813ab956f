"""Evaluation: metrics (the paper's string scoring and simulator-state scoring), planners, tracks."""
