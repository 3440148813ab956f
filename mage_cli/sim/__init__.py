"""Simulators: the symbolic reference simulator (and, later, the pybullet renderer)."""
