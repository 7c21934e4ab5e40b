"""Geometry shared by every stage: planar poses and angles (:mod:`.pose`, imported here)
and path geometry on polylines (:mod:`.path`: projection, the lookahead point, arc and
turn lengths), which the navigator and both controllers use, and body velocities
(:mod:`.velocity`: the velocity command and the wheel speeds that realise it)."""

from robot_nav.geometry.pose import Pose2D, to_robot_frame, wrap_angle, yaw_of

__all__ = ["Pose2D", "to_robot_frame", "wrap_angle", "yaw_of"]
