"""Coordinate frames and unit conversions, in one place.

Frames (see DESIGN.md):

* SUMO network frame: x east, y north, metres.  SUMO reports a vehicle's
  position at its *front bumper* and its angle in degrees clockwise from north.
* World frame used everywhere in this package: the SUMO network frame, with the
  pose of an actor given at its *box centre* and a yaw in radians,
  counter-clockwise from east.  ``sim/`` converts once; nothing else sees SUMO
  angles.
* Ego frame: x forward, y left, metres (ISO 8855), origin at the ego box centre.
"""

from __future__ import annotations

import math

import numpy as np


def sumo_angle_to_yaw(angle_deg: float | np.ndarray) -> float | np.ndarray:
    """SUMO angle (degrees clockwise from north) -> yaw (radians CCW from east), in (-pi, pi]."""
    if isinstance(angle_deg, (float, int)):  # the per-actor hot path: plain math
        return wrap_angle(math.radians(90.0 - angle_deg))
    return wrap_angle(np.deg2rad(90.0 - np.asarray(angle_deg, dtype=np.float64)))


def yaw_to_sumo_angle(yaw_rad: float) -> float:
    """Yaw (radians CCW from east) -> SUMO angle (degrees clockwise from north), in [0, 360)."""
    return (90.0 - math.degrees(yaw_rad)) % 360.0


def wrap_angle(angle_rad):
    """Wrap an angle (scalar or array, radians) into (-pi, pi]."""
    if isinstance(angle_rad, (float, int)):  # the per-actor hot path: plain math, no array round trip
        wrapped = (angle_rad + math.pi) % (2.0 * math.pi) - math.pi
        return math.pi if wrapped == -math.pi else wrapped
    wrapped = np.mod(np.asarray(angle_rad, dtype=np.float64) + np.pi, 2.0 * np.pi) - np.pi
    wrapped = np.where(wrapped == -np.pi, np.pi, wrapped)
    return float(wrapped) if wrapped.ndim == 0 else wrapped


def front_to_centre(x: float, y: float, yaw_rad: float, length_m: float) -> tuple[float, float]:
    """A front-bumper position -> the box centre, world frame (plain floats: the per-actor hot path)."""
    half = 0.5 * length_m
    return x - half * math.cos(yaw_rad), y - half * math.sin(yaw_rad)


def centre_to_front(x: float, y: float, yaw_rad: float, length_m: float) -> tuple[float, float]:
    """A box centre -> the front-bumper position, world frame; inverse of :func:`front_to_centre`."""
    half = 0.5 * length_m
    return x + half * math.cos(yaw_rad), y + half * math.sin(yaw_rad)


def world_to_ego(points_xy, ego_xy, ego_yaw_rad: float) -> np.ndarray:
    """World points (N, 2) -> ego frame (x forward, y left), float64 (N, 2)."""
    d = np.asarray(points_xy, dtype=np.float64) - np.asarray(ego_xy, dtype=np.float64)
    c, s = math.cos(ego_yaw_rad), math.sin(ego_yaw_rad)
    x = d[..., 0] * c + d[..., 1] * s
    y = -d[..., 0] * s + d[..., 1] * c
    return np.stack([x, y], axis=-1)


def ego_to_world(points_ego, ego_xy, ego_yaw_rad: float) -> np.ndarray:
    """Ego-frame points (N, 2) -> world frame (N, 2); the inverse of :func:`world_to_ego`."""
    p = np.asarray(points_ego, dtype=np.float64)
    c, s = math.cos(ego_yaw_rad), math.sin(ego_yaw_rad)
    x = p[..., 0] * c - p[..., 1] * s
    y = p[..., 0] * s + p[..., 1] * c
    return np.stack([x, y], axis=-1) + np.asarray(ego_xy, dtype=np.float64)


def box_corners(centre_xy, yaw_rad, length_m, width_m) -> np.ndarray:
    """Corners of oriented boxes, world frame.

    Args broadcast: centre_xy (N, 2), yaw_rad/length_m/width_m (N,).
    Returns (N, 4, 2) float64, counter-clockwise from the front-left corner:
    front-left, rear-left, rear-right, front-right.
    """
    centre_xy = np.atleast_2d(np.asarray(centre_xy, dtype=np.float64))
    yaw = np.atleast_1d(np.asarray(yaw_rad, dtype=np.float64))
    hl = 0.5 * np.atleast_1d(np.asarray(length_m, dtype=np.float64))
    hw = 0.5 * np.atleast_1d(np.asarray(width_m, dtype=np.float64))
    local = np.stack(
        [np.stack([hl, hw], -1), np.stack([-hl, hw], -1), np.stack([-hl, -hw], -1), np.stack([hl, -hw], -1)],
        axis=1,
    )  # (N, 4, 2)
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    x = local[..., 0] * c - local[..., 1] * s
    y = local[..., 0] * s + local[..., 1] * c
    return np.stack([x, y], axis=-1) + centre_xy[:, None, :]
