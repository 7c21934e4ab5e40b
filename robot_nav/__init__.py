"""robot_nav: a physics-simulated indoor robot navigation testbed.

Off-screen rendering uses MuJoCo's EGL backend unless the user chose one: the default is
set here, before any robot_nav module imports MuJoCo's renderer.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")

__version__ = "0.1.0"
