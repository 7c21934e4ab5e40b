"""robot_nav: a physics-simulated indoor robot navigation testbed.

MuJoCo picks its OpenGL backend once, when it is first imported, from ``MUJOCO_GL``.
Off-screen rendering uses EGL unless the user chose another backend, so the default is set
here, before any robot_nav module imports MuJoCo. A backend that cannot load (say
``MUJOCO_GL=osmesa`` without OSMesa) must not break a headless run that renders nothing:
MuJoCo is then imported with OpenGL switched off, and :data:`GL_PROBLEM` keeps the reason
for the one-line error a video run gives (:func:`robot_nav.render.video.make_renderer`).
"""

import os
import sys

from robot_nav.errors import first_line

os.environ.setdefault("MUJOCO_GL", "egl")

GL_PROBLEM: str | None = os.environ.get("ROBOT_NAV_GL_PROBLEM")
"""Why MuJoCo's OpenGL backend could not load (None when it did); handed on to worker
processes through the environment with the backend switched off."""


def _import_mujoco() -> None:
    """Import MuJoCo; when its OpenGL backend fails to load, import it again without one."""
    global GL_PROBLEM
    try:
        import mujoco
    except Exception as exc:  # a backend's libraries fail in many ways (ImportError, OSError, ...)
        backend = os.environ.get("MUJOCO_GL", "")
        reason = first_line(exc)
        GL_PROBLEM = f"MUJOCO_GL={backend!r} cannot load ({type(exc).__name__}: {reason})"
        for name in [m for m in sys.modules if m.split(".")[0] in ("mujoco", "OpenGL")]:
            del sys.modules[name]
        os.environ["MUJOCO_GL"] = "disable"
        os.environ["ROBOT_NAV_GL_PROBLEM"] = GL_PROBLEM
        import mujoco  # noqa: F401


_import_mujoco()

__version__ = "0.1.0"
