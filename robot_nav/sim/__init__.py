"""Simulation: composing scene and robot, headless runs, monitors and results."""
