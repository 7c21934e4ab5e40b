"""Benchmarks robot_nav runs as they are defined elsewhere: BARN's 300 worlds, its rules
and its score (:mod:`robot_nav.benchmarks.barn`), its worlds as MJCF scenes
(:mod:`~robot_nav.benchmarks.barn_scene`), read from a checkout of the-barn-challenge
(:mod:`~robot_nav.benchmarks.barn_import`) and run as a sweep
(:mod:`~robot_nav.benchmarks.barn_worlds`, :mod:`~robot_nav.sweep.barn`)."""

from robot_nav.benchmarks.barn import BarnRules, BarnWorld, lattice_path_m, load_worlds, save_worlds

__all__ = ["BarnRules", "BarnWorld", "lattice_path_m", "load_worlds", "save_worlds"]
