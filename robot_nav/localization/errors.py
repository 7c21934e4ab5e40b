"""How far the robot's belief was from the truth over an episode: the result's
``localization`` section."""

from __future__ import annotations

import math

from robot_nav.geometry import Pose2D


class LocalizationLog:
    """The position and heading errors of the estimate at every control tick, and the
    distance the robot truly drove."""

    def __init__(self, mode: str) -> None:
        self.mode = mode
        self._squared_m2 = 0.0
        self._squared_yaw = 0.0
        self._count = 0
        self._max_m = 0.0
        self._final_m = 0.0
        self._driven_m = 0.0
        self._last_true: Pose2D | None = None

    def record(self, true_pose: Pose2D, estimate: Pose2D) -> None:
        """Note the estimate at one tick beside the true pose."""
        error_m = math.hypot(estimate.x_m - true_pose.x_m, estimate.y_m - true_pose.y_m)
        yaw_error = math.remainder(estimate.yaw_rad - true_pose.yaw_rad, 2.0 * math.pi)
        self._squared_m2 += error_m * error_m
        self._squared_yaw += yaw_error * yaw_error
        self._count += 1
        self._max_m = max(self._max_m, error_m)
        self._final_m = error_m
        if self._last_true is not None:
            self._driven_m += math.hypot(
                true_pose.x_m - self._last_true.x_m, true_pose.y_m - self._last_true.y_m
            )
        self._last_true = true_pose

    def summary(self) -> dict[str, object]:
        """The result's ``localization``: the mode, the RMS, largest and final position
        errors (m), the RMS heading error (rad) and the final error per metre driven."""
        count = max(1, self._count)
        return {
            "mode": self.mode,
            "rmse_m": math.sqrt(self._squared_m2 / count),
            "max_error_m": self._max_m,
            "final_error_m": self._final_m,
            "yaw_rmse_rad": math.sqrt(self._squared_yaw / count),
            "drift_per_m": self._final_m / self._driven_m if self._driven_m > 0.0 else None,
        }
