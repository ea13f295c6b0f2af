"""Route data types: the route file's spec, the dense plan and the sparse plan the agent gets.

Coordinates are the world frame (SUMO network x/y/z, metres) unless a name says
``gps`` (latitude, longitude in degrees, altitude m).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from ctxdrive_sumo.world.map import Link


class RoadOption(IntEnum):
    """CARLA's navigation commands (agents/navigation/local_planner.py)."""

    VOID = -1
    LEFT = 1
    RIGHT = 2
    STRAIGHT = 3
    LANEFOLLOW = 4
    CHANGELANELEFT = 5
    CHANGELANERIGHT = 6


@dataclass(frozen=True, eq=False)
class SparsePlan:
    """The downsampled plan the agent receives (Leaderboard ``downsample_route(route, 50)``).

    Attributes:
        dense_index: (M,) int indices into the dense plan.
        xyz: (M, 3) world frame, m.
        gps: (M, 3) latitude deg, longitude deg, altitude m.
        options: (M,) int RoadOption of each point.
    """

    dense_index: np.ndarray
    xyz: np.ndarray
    gps: np.ndarray
    options: np.ndarray

    def __len__(self) -> int:
        return len(self.dense_index)


@dataclass(frozen=True, eq=False)
class RoutePlan:
    """A planned ego route.

    Attributes:
        route_id, town: from the route file.
        keypoints: (K, 3) the route file's waypoints, world frame, m.
        xyz: (N, 3) dense points ~1 m apart along lane centre lines (junction internal lanes included).
        yaw: (N,) lane direction at each dense point, rad CCW from east.
        lane_ids: (N,) the lane each dense point lies on.
        options: (N,) int8 RoadOption per dense point.
        s_m: (N,) cumulative 3-D arc length, s_m[0] = 0 (the Leaderboard's accumulation).
        edges: the SUMO route (normal edges, in order) given to the ego vehicle.
        links: the junction links crossed, in order.
        link_start_index: (len(links),) dense index where each link's first internal lane begins.
        sparse: the downsampled plan for the agent.
        keypoint_index: (K,) int dense index where each key point was resolved (non-decreasing).
    """

    route_id: str
    town: str
    keypoints: np.ndarray
    xyz: np.ndarray
    yaw: np.ndarray
    lane_ids: tuple[str, ...]
    options: np.ndarray
    s_m: np.ndarray
    edges: tuple[str, ...]
    links: tuple[Link, ...]
    link_start_index: np.ndarray
    sparse: SparsePlan
    keypoint_index: np.ndarray | None = None

    @property
    def length_m(self) -> float:
        return float(self.s_m[-1])

    def __len__(self) -> int:
        return len(self.xyz)


# -- Route specs (the Leaderboard route XML) ---------------------------------------------
@dataclass(frozen=True, eq=False)
class RouteSpec:
    """One <route> of a Leaderboard-schema route file: id, town, key points (K, 3) world frame, m."""

    route_id: str
    town: str
    keypoints: np.ndarray
    source: str = ""  # the file it came from, for error messages
