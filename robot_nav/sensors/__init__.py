"""Simulated sensors: a planar laser scanner."""

from robot_nav.sensors.lidar import Lidar, LidarParams, LidarScan

__all__ = ["Lidar", "LidarParams", "LidarScan"]
