"""Pictures of plans (PNG) and, in the simulator, off-screen videos of runs."""
