"""Path tracking for the expert: locate the ego on a dense path and steer along it.

``PathTracker`` holds a path sampled about every metre (world frame, m) with its
arc length and unwrapped direction.  ``steer`` is pure pursuit at the rear axle;
output is CARLA's steer (+1 = right).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ctxdrive_sumo.sim.dynamics import EgoVehicleSpec


@dataclass(frozen=True)
class PursuitConfig:
    """Look-ahead distance = clip(lookahead_s * speed, min, max), metres along the path."""

    lookahead_s: float = 0.5
    lookahead_min_m: float = 2.5
    lookahead_max_m: float = 10.0

    def __post_init__(self):
        if not 0 < self.lookahead_min_m <= self.lookahead_max_m or self.lookahead_s < 0:
            raise ValueError("bad PursuitConfig")


class PathTracker:
    """A dense path (N >= 2 points) and the ego's progress along it (the search only moves forward)."""

    def __init__(self, xy: np.ndarray, s_m: np.ndarray, spec: EgoVehicleSpec,
                 config: PursuitConfig = PursuitConfig()):
        self.xy = np.asarray(xy, dtype=np.float64)
        self.s = np.asarray(s_m, dtype=np.float64)
        d = np.diff(self.xy, axis=0)
        seg_yaw = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        self.yaw = np.concatenate([seg_yaw, seg_yaw[-1:]])  # direction of the segment starting at each point
        self.spec, self.config = spec, config
        self.index = 0

    @property
    def length_m(self) -> float:
        return float(self.s[-1])

    def locate(self, xy) -> float:
        """Arc length of the point ``xy`` (2,) on the path, searching a window ahead of the last index."""
        lo = max(0, self.index - 5)
        hi = min(len(self.xy), self.index + 60)
        d2 = np.sum((self.xy[lo:hi] - xy) ** 2, axis=1)
        j = lo + int(np.argmin(d2))
        best, best_d = float(self.s[j]), math.inf
        for a in (j - 1, j):  # project onto the two segments around the closest point
            if a < 0 or a + 1 >= len(self.xy):
                continue
            p, q = self.xy[a], self.xy[a + 1]
            dx, dy = q[0] - p[0], q[1] - p[1]
            seg2 = dx * dx + dy * dy
            t = 0.0 if seg2 <= 0 else min(1.0, max(0.0, ((xy[0] - p[0]) * dx + (xy[1] - p[1]) * dy) / seg2))
            ex, ey = p[0] + t * dx - xy[0], p[1] + t * dy - xy[1]
            if ex * ex + ey * ey < best_d:
                best_d, best = ex * ex + ey * ey, float(self.s[a] + t * (self.s[a + 1] - self.s[a]))
        self.index = int(np.searchsorted(self.s, best, side="right") - 1)
        return best

    def _pose_at(self, s: float) -> tuple[float, float, float]:
        """Point and direction of the path at arc length ``s`` (on the segment containing it)."""
        s = min(max(s, 0.0), self.length_m)
        a = min(int(np.searchsorted(self.s, s, side="right") - 1), len(self.s) - 2)
        t = (s - self.s[a]) / max(self.s[a + 1] - self.s[a], 1e-9)
        p = self.xy[a] + t * (self.xy[a + 1] - self.xy[a])
        return float(p[0]), float(p[1]), float(self.yaw[a])

    def steer(self, xy, yaw: float, speed_mps: float) -> float:
        """CARLA steer in [-1, 1] to follow the path from the pose (xy (2,), yaw rad) at ``speed_mps``.

        Pure pursuit at the rear axle, where the kinematic bicycle has no side slip, so a
        look-ahead point on a circular path is reached exactly on that circle.
        """
        cfg, spec = self.config, self.spec
        half = 0.5 * spec.wheelbase_m
        c, s = math.cos(yaw), math.sin(yaw)
        rx, ry = float(xy[0]) - half * c, float(xy[1]) - half * s
        s_rear = self._project((rx, ry))
        look = min(max(cfg.lookahead_min_m, cfg.lookahead_s * speed_mps), cfg.lookahead_max_m)
        px, py, _ = self._pose_at(s_rear + look)
        dx, dy = px - rx, py - ry
        x, y = dx * c + dy * s, -dx * s + dy * c  # look-ahead point in the rear-axle frame
        d2 = x * x + y * y
        if d2 < 0.25:
            return 0.0
        delta = math.atan(spec.wheelbase_m * 2.0 * y / d2)
        return float(np.clip(-delta / spec.max_steer_rad, -1.0, 1.0))

    def _project(self, xy) -> float:
        """Arc length of ``xy`` near the ego's index, without moving the index."""
        saved = self.index
        try:
            return self.locate(xy)
        finally:
            self.index = saved
