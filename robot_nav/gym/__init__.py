"""The Gymnasium environment over the step-wise episode (the optional extra ``gym``:
``pip install -e ".[gym]"``).

Importing this package registers ``robot_nav/Navigate-v0`` (:data:`ENV_ID`) with
Gymnasium::

    import gymnasium
    import robot_nav.gym  # noqa: F401  (registers the environment)

    env = gymnasium.make("robot_nav/Navigate-v0", scenario="scenarios/sweeps/office_random.yaml")
    # any sweep: over many worlds too, each task in its own world
    env = gymnasium.make(
        "robot_nav/Navigate-v0",
        scenario="scenarios/generated/apartment_suite.yaml",
        action_space="normalized",  # [-1, 1] scaled to the wheels' range
        dtype="float32",  # one dtype for the whole observation
        pose="start",  # the pose in the start's frame
        path_waypoints=8,  # the next 8 waypoints of the plan, in the robot's frame
    )

Gymnasium 1.x no longer loads environment plugins from entry points (its plugin system
was removed in 1.0), so where nothing has imported ``robot_nav.gym`` yet, Gymnasium's
module-prefixed id imports it on the way: ``gymnasium.make(FULL_ENV_ID, ...)`` with
:data:`FULL_ENV_ID` = ``"robot_nav.gym:robot_nav/Navigate-v0"``, in any process (vector
environments' workers included). See :class:`~robot_nav.gym.env.NavigationEnv`.
"""

from __future__ import annotations

from robot_nav.errors import RobotNavError

try:
    import gymnasium
except ImportError:  # the optional extra is not installed
    raise RobotNavError(
        "the Gymnasium environment needs gymnasium: pip install -e '.[gym]' (or pip install gymnasium)"
    ) from None

ENV_ID = "robot_nav/Navigate-v0"
"""The environment's id in Gymnasium's registry."""
FULL_ENV_ID = f"{__name__}:{ENV_ID}"
"""The id with the module that registers it, for ``gymnasium.make`` in a process that
has not imported robot_nav.gym."""


def register_envs() -> None:
    """Register :data:`ENV_ID` with Gymnasium (once; a second call changes nothing)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="robot_nav.gym.env:NavigationEnv")


register_envs()
