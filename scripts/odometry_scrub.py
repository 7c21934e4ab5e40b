"""How wheel odometry's heading drifts: the default robot in an empty hall spins in place,
drives an arc and drives straight, each from the start; for each, the turn the body truly
made beside the turn the wheels' encoders count, and the position error at the end.

    python scripts/odometry_scrub.py
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
from pathlib import Path

from _results import first_sentence

from robot_nav.control.base import VelocityCommand
from robot_nav.scenario import load_scenario
from robot_nav.sim.episode import Episode
from robot_nav.sim.world import build_world

HALL = """
<mujoco model="hall">
  <option timestep="0.002" integrator="implicitfast"/>
  <worldbody><geom name="floor" type="plane" size="6 4 0.1"/></worldbody>
</mujoco>
"""
MOTIONS = (("spin in place", VelocityCommand(0.0, 1.0), 126), ("arc", VelocityCommand(0.3, 0.5), 100),
           ("straight", VelocityCommand(0.5, 0.0), 100))  # fmt: skip
"""(name, command, control ticks at 20 Hz)."""


def main() -> int:
    argparse.ArgumentParser(description=first_sentence(__doc__)).parse_args()
    with tempfile.TemporaryDirectory() as folder:
        (Path(folder) / "hall.xml").write_text(HALL)
        task = Path(folder) / "task.yaml"
        task.write_text(
            "scene: hall.xml\nstart: [-3.0, 0.0, 0.0]\ngoal: [3.0, 0.0]\nlocalization: {mode: odometry}\n"
        )
        scenario = load_scenario(task)
        world = build_world(scenario.world)
        for name, command, ticks in MOTIONS:
            episode = Episode(world, reference=False)
            observation = episode.reset(scenario)
            true_turn = counted_turn = 0.0
            for _ in range(ticks):
                last = observation
                observation = episode.step(command).observation
                true_turn += math.remainder(observation.pose.yaw_rad - last.pose.yaw_rad, 2 * math.pi)
                step = observation.estimated_pose.yaw_rad - last.estimated_pose.yaw_rad
                counted_turn += math.remainder(step, 2 * math.pi)
            estimate, pose = observation.estimated_pose, observation.pose
            error_m = math.hypot(estimate.x_m - pose.x_m, estimate.y_m - pose.y_m)
            share = f" ({(counted_turn / true_turn - 1) * 100:+.1f} %)" if abs(true_turn) > 0.1 else ""
            print(
                f"{name}: true turn {true_turn:.3f} rad, counted {counted_turn:.3f} rad{share}, "
                f"position error {error_m:.3f} m"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
