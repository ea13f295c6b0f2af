"""The target-point planner the agent sees (TransFuser's RoutePlanner over the sparse plan).

Each tick: walk the remaining sparse points from the second one while the
accumulated arc length is at most ``max_distance_m``; of those, the farthest one
within ``min_distance_m`` of the ego becomes the new second point (all points
before it are dropped, at least two always remain).  The target is then the
second remaining point and the command its RoadOption.  World frame, metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ctxdrive_sumo.routes.plan import SparsePlan


@dataclass(frozen=True)
class TargetPlannerConfig:
    min_distance_m: float = 7.5  # TF 2022 route_planner_min_distance
    max_distance_m: float = 50.0  # TF route_planner_max_distance

    def __post_init__(self):
        if not 0.0 < self.min_distance_m <= self.max_distance_m:
            raise ValueError("need 0 < min_distance_m <= max_distance_m")


class TargetPointPlanner:
    """Stateful per route; ``update(ego_xy)`` returns (target (x, y, z) floats, command int)."""

    def __init__(self, sparse: SparsePlan, config: TargetPlannerConfig = TargetPlannerConfig()):
        xyz = np.asarray(sparse.xyz, dtype=np.float64)
        # plain floats: the loop below runs every tick, where numpy calls cost more than the arithmetic
        self._rows = [tuple(p) for p in xyz.tolist()]
        self._options = [int(o) for o in sparse.options]
        self._x, self._y = xyz[:, 0].tolist(), xyz[:, 1].tolist()
        self._step_m = [0.0] + np.hypot(np.diff(xyz[:, 0]), np.diff(xyz[:, 1])).tolist()  # into each point
        self._first = 0  # index of the first remaining point
        self._config = config

    @property
    def remaining(self) -> int:
        return len(self._rows) - self._first

    def update(self, ego_xy) -> tuple[tuple[float, float, float], int]:
        if self.remaining == 1:
            return self._rows[self._first], self._options[self._first]
        ex, ey = float(ego_xy[0]), float(ego_xy[1])
        X, Y, step, cfg = self._x, self._y, self._step_m, self._config
        pop_to, farthest, acc = 0, -math.inf, 0.0
        for k in range(self._first + 1, len(X)):
            if acc > cfg.max_distance_m:
                break
            acc += step[k]
            d = math.hypot(X[k] - ex, Y[k] - ey)
            if d <= cfg.min_distance_m and d > farthest:
                farthest, pop_to = d, k - self._first
        self._first = min(self._first + pop_to, len(X) - 2)
        nxt = self._first + 1
        return self._rows[nxt], self._options[nxt]
