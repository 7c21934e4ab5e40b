"""Navigation: the global path, the navigator (static or replanning) and recovery
behaviours."""

from robot_nav.navigation.params import MODES, NavigationParams

__all__ = ["MODES", "NavigationParams"]
