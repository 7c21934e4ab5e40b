"""Path-following controllers: a controller turns a pose into a velocity command."""

from robot_nav.control.base import Controller, VelocityCommand, wheel_speeds
from robot_nav.control.pure_pursuit import PurePursuitController, PurePursuitParams
from robot_nav.control.registry import ControllerConfig, controller_names, make_controller
from robot_nav.control.regulated_pure_pursuit import (
    RegulatedPurePursuitController,
    RegulatedPurePursuitParams,
)

__all__ = [
    "Controller",
    "ControllerConfig",
    "PurePursuitController",
    "PurePursuitParams",
    "RegulatedPurePursuitController",
    "RegulatedPurePursuitParams",
    "VelocityCommand",
    "controller_names",
    "make_controller",
    "wheel_speeds",
]
