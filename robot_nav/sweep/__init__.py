"""Sweeps: many random navigation tasks on one scene, their statistics and reports."""

BACKENDS = ("local", "ray")
"""Where sweep tasks can run (:mod:`robot_nav.sweep.backends`)."""
