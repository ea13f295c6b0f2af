"""Sensors rendered from SUMO state: the BEV semantic map and synthetic perspective cameras.

Everything here is a pure function of (static map, snapshot, config); see
:class:`~ctxdrive_sumo.sensors.suite.SensorSuite` for the entry point the runner uses.
"""

from ctxdrive_sumo.sensors.classes import (BEV_PALETTE, CAMERA_PALETTE, BevClass, CameraClass, colorize,
                                           one_hot)
from ctxdrive_sumo.sensors.config import BevConfig, CameraConfig, RasterConfig, SensorConfig, default_cameras
from ctxdrive_sumo.sensors.suite import SensorSuite, sensor_names

__all__ = ["BEV_PALETTE", "CAMERA_PALETTE", "BevClass", "CameraClass", "colorize", "one_hot", "BevConfig",
           "CameraConfig", "RasterConfig", "SensorConfig", "default_cameras", "SensorSuite", "sensor_names"]
