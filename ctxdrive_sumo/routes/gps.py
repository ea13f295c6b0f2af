"""GPS conversion exactly as the Leaderboard 1.0 (leaderboard/utils/route_manipulation.py).

World points go through the CARLA frame (x = x_sumo - netOffset_x, y = -(y_sumo - netOffset_y),
the CARLA-SUMO bridge convention) and then the Leaderboard's Mercator formula with
the network's reference latitude/longitude (``WorldMap.lat_lon_ref``).
"""

from __future__ import annotations

import math

import numpy as np

from ctxdrive_sumo.world.map import WorldMap

#: Earth's equatorial radius used by the Leaderboard's GPS conversion (m).
EARTH_RADIUS_EQUA_M = 6378137.0


def carla_to_gps(xyz_carla, lat_ref: float, lon_ref: float) -> np.ndarray:
    """CARLA-frame points (N, 3) -> (N, 3) lat deg, lon deg, alt m (Mercator, as the Leaderboard)."""
    p = np.atleast_2d(np.asarray(xyz_carla, dtype=np.float64))
    r = EARTH_RADIUS_EQUA_M
    scale = math.cos(math.radians(lat_ref))
    mx = scale * lon_ref * math.pi * r / 180.0 + p[:, 0]
    my = scale * r * math.log(math.tan((90.0 + lat_ref) * math.pi / 360.0)) - p[:, 1]
    lon = mx * 180.0 / (math.pi * r * scale)
    lat = 360.0 * np.arctan(np.exp(my / (r * scale))) / math.pi - 90.0
    return np.stack([lat, lon, p[:, 2]], axis=-1)


def gps_to_carla(gps, lat_ref: float, lon_ref: float) -> np.ndarray:
    """(N, 3) lat deg, lon deg, alt m -> CARLA-frame points (N, 3); inverse of :func:`carla_to_gps`."""
    g = np.atleast_2d(np.asarray(gps, dtype=np.float64))
    r = EARTH_RADIUS_EQUA_M
    scale = math.cos(math.radians(lat_ref))
    mx = g[:, 1] * math.pi * r * scale / 180.0
    my = r * scale * np.log(np.tan((90.0 + g[:, 0]) * math.pi / 360.0))
    x = mx - scale * lon_ref * math.pi * r / 180.0
    y = scale * r * math.log(math.tan((90.0 + lat_ref) * math.pi / 360.0)) - my
    return np.stack([x, y, g[:, 2]], axis=-1)


def world_to_gps(world: WorldMap, xyz) -> np.ndarray:
    """World (SUMO) points (N, 3) -> GPS (N, 3), through the CARLA frame of :meth:`WorldMap.to_carla_xy`."""
    p = np.atleast_2d(np.asarray(xyz, dtype=np.float64))
    carla = np.concatenate([world.to_carla_xy(p[:, :2]), p[:, 2:3]], axis=-1)
    return carla_to_gps(carla, *world.lat_lon_ref)


def gps_to_world(world: WorldMap, gps) -> np.ndarray:
    """GPS (N, 3) -> world (SUMO) points (N, 3); inverse of :func:`world_to_gps`."""
    carla = gps_to_carla(gps, *world.lat_lon_ref)
    return np.concatenate([world.from_carla_xy(carla[:, :2]), carla[:, 2:3]], axis=-1)


def world_point_to_gps(world: WorldMap, x: float, y: float, z: float) -> tuple[float, float, float]:
    """One world point -> (lat, lon, alt): the per-tick GNSS reading, in plain floats (fast path)."""
    lat_ref, lon_ref = world.lat_lon_ref
    r = EARTH_RADIUS_EQUA_M
    scale = math.cos(math.radians(lat_ref))
    cx, cy = x - world.net_offset[0], -(y - world.net_offset[1])
    mx = scale * lon_ref * math.pi * r / 180.0 + cx
    my = scale * r * math.log(math.tan((90.0 + lat_ref) * math.pi / 360.0)) - cy
    return (360.0 * math.atan(math.exp(my / (r * scale))) / math.pi - 90.0, mx * 180.0 / (math.pi * r * scale), z)
