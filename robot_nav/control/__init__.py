"""Path-following controllers: a controller turns a pose into a velocity command."""

from robot_nav.control.base import Controller, VelocityCommand, make_controller, wheel_speeds
from robot_nav.control.pure_pursuit import PurePursuitController, PurePursuitParams

__all__ = [
    "Controller",
    "PurePursuitController",
    "PurePursuitParams",
    "VelocityCommand",
    "make_controller",
    "wheel_speeds",
]
