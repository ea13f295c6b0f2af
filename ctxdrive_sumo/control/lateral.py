"""Path tracking for the expert: locate the ego on a dense path and steer along it.

``PathTracker`` holds a path sampled about every metre (world frame, m) with its
arc length and unwrapped direction.  ``steer`` is pure pursuit at the rear axle;
output is CARLA's steer (+1 = right).
"""

from __future__ import annotations

import bisect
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
    """A dense path (N >= 2 points) and the ego's progress along it.

    Called twice a tick on a path of a few thousand points, so the search is a local
    descent from the last index in plain Python (the ego moves well under a point per
    tick); only when that ends far from the path (the ego was pushed or cut a corner)
    does it fall back to a vectorised search of a window around the last index.
    """

    #: beyond this distance from the path (m) the local descent is not trusted
    LOCAL_SEARCH_M = 2.0

    def __init__(self, xy: np.ndarray, s_m: np.ndarray, spec: EgoVehicleSpec,
                 config: PursuitConfig = PursuitConfig()):
        self.xy = np.asarray(xy, dtype=np.float64)  # for the vectorised fallback search
        d = np.diff(self.xy, axis=0)
        seg_yaw = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        yaw = np.concatenate([seg_yaw, seg_yaw[-1:]])  # direction of the segment starting at each point
        self._x, self._y = self.xy[:, 0].tolist(), self.xy[:, 1].tolist()
        self._sl, self._yawl = np.asarray(s_m, dtype=np.float64).tolist(), yaw.tolist()
        self.spec, self.config = spec, config
        self.index = 0

    @property
    def length_m(self) -> float:
        return self._sl[-1]

    def locate(self, xy) -> float:
        """Arc length of the point ``xy`` (2,) on the path, near the last index (which it updates)."""
        s, self.index = self._nearest(float(xy[0]), float(xy[1]), self.index)
        return s

    def _nearest(self, px: float, py: float, start: int) -> tuple[float, int]:
        """(arc length, index of the segment start) of the path point nearest (px, py), searched from ``start``."""
        X, Y, n = self._x, self._y, len(self._x)
        j = start
        d = (X[j] - px) ** 2 + (Y[j] - py) ** 2
        for step in (1, -1):  # descend forward, then backward
            while 0 <= j + step < n:
                dn = (X[j + step] - px) ** 2 + (Y[j + step] - py) ** 2
                if dn >= d:
                    break
                j, d = j + step, dn
        if d > self.LOCAL_SEARCH_M ** 2:
            lo, hi = max(0, start - 5), min(n, start + 60)
            j = lo + int(np.argmin(np.sum((self.xy[lo:hi] - (px, py)) ** 2, axis=1)))
        best, best_d, seg = self._sl[j], math.inf, min(j, n - 2)
        for a in (j - 1, j):  # project onto the two segments around the closest point
            if a < 0 or a + 1 >= n:
                continue
            dx, dy = X[a + 1] - X[a], Y[a + 1] - Y[a]
            seg2 = dx * dx + dy * dy
            t = 0.0 if seg2 <= 0 else min(1.0, max(0.0, ((px - X[a]) * dx + (py - Y[a]) * dy) / seg2))
            ex, ey = X[a] + t * dx - px, Y[a] + t * dy - py
            if ex * ex + ey * ey < best_d:
                best_d = ex * ex + ey * ey
                best, seg = self._sl[a] + t * (self._sl[a + 1] - self._sl[a]), (a + 1 if t >= 1.0 else a)
        return best, min(seg, n - 1)

    def _pose_at(self, s: float) -> tuple[float, float, float]:
        """Point and direction of the path at arc length ``s`` (on the segment containing it)."""
        S = self._sl
        s = min(max(s, 0.0), S[-1])
        a = min(bisect.bisect_right(S, s) - 1, len(S) - 2)
        t = (s - S[a]) / max(S[a + 1] - S[a], 1e-9)
        return (self._x[a] + t * (self._x[a + 1] - self._x[a]), self._y[a] + t * (self._y[a + 1] - self._y[a]),
                self._yawl[a])

    def steer(self, xy, yaw: float, speed_mps: float) -> float:
        """CARLA steer in [-1, 1] to follow the path from the pose (xy (2,), yaw rad) at ``speed_mps``.

        Pure pursuit at the rear axle, where the kinematic bicycle has no side slip, so a
        look-ahead point on a circular path is reached exactly on that circle.
        """
        rx, ry, c, s = self._rear_axle(xy, yaw)
        s_rear, _ = self._nearest(rx, ry, self.index)
        px, py, _ = self._pose_at(s_rear + self._lookahead_m(speed_mps))
        return self._pursue(rx, ry, c, s, px, py)

    def steer_along_line(self, xy, yaw: float, speed_mps: float, x0: float, y0: float, cx: float,
                         cy: float) -> float:
        """CARLA steer to follow the straight line through (x0, y0) along the unit vector (cx, cy)
        instead of the path (the pursuit law of :meth:`steer`): e.g. to keep to a lane the path
        leaves."""
        rx, ry, c, s = self._rear_axle(xy, yaw)
        t = (rx - x0) * cx + (ry - y0) * cy + self._lookahead_m(speed_mps)
        return self._pursue(rx, ry, c, s, x0 + t * cx, y0 + t * cy)

    def _rear_axle(self, xy, yaw: float) -> tuple[float, float, float, float]:
        half = 0.5 * self.spec.wheelbase_m
        c, s = math.cos(yaw), math.sin(yaw)
        return float(xy[0]) - half * c, float(xy[1]) - half * s, c, s

    def _lookahead_m(self, speed_mps: float) -> float:
        cfg = self.config
        return min(max(cfg.lookahead_min_m, cfg.lookahead_s * speed_mps), cfg.lookahead_max_m)

    def _pursue(self, rx: float, ry: float, c: float, s: float, px: float, py: float) -> float:
        """Pure-pursuit steer from the rear axle (rx, ry), heading (c, s), to the point (px, py)."""
        spec = self.spec
        dx, dy = px - rx, py - ry
        x, y = dx * c + dy * s, -dx * s + dy * c  # look-ahead point in the rear-axle frame
        d2 = x * x + y * y
        if d2 < 0.25:
            return 0.0
        delta = math.atan(spec.wheelbase_m * 2.0 * y / d2)
        return min(1.0, max(-1.0, -delta / spec.max_steer_rad))
