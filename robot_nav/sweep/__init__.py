"""Sweeps: many random navigation tasks on one scene, their statistics and reports."""
