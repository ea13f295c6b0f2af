"""Pure geometry kernels of the criteria (no state, no shapely objects per tick).

All coordinates are the world frame of :mod:`ctxdrive_sumo.frames` (SUMO network
x east, y north, metres); boxes are given by their corners as
:func:`ctxdrive_sumo.frames.box_corners` returns them (front-left, rear-left,
rear-right, front-right).  "Overlap" means a positive-area intersection:
boxes that only touch do not overlap.
"""

from __future__ import annotations

import math

import numpy as np


def box_axes(corners: np.ndarray) -> np.ndarray:
    """Unit edge normals of boxes: corners (K, 4, 2) -> (K, 2, 2) [length axis, width axis]."""
    a = corners[:, 0] - corners[:, 1]  # rear-left -> front-left: the heading
    b = corners[:, 0] - corners[:, 3]  # front-right -> front-left: the left normal
    axes = np.stack([a, b], axis=1)
    return axes / np.linalg.norm(axes, axis=-1, keepdims=True)


def boxes_overlap(a: tuple[float, float, float, float, float], b: tuple[float, float, float, float, float]) -> bool:
    """Separating-axis test of two oriented boxes, each (x, y, yaw_rad, length_m, width_m) -> overlap.

    Plain Python floats: after the vectorised distance prefilter only a handful of
    boxes remain, and scalar math beats numpy's per-call overhead on them.
    A box pair that only touches is separated.
    """
    ax, ay, ayaw, al, aw = a
    bx, by, byaw, bl, bw = b
    dx, dy = bx - ax, by - ay
    ca, sa, cb, sb = math.cos(ayaw), math.sin(ayaw), math.cos(byaw), math.sin(byaw)
    hal, haw, hbl, hbw = 0.5 * al, 0.5 * aw, 0.5 * bl, 0.5 * bw
    cos_ab = ca * cb + sa * sb  # u_a . u_b (= v_a . v_b)
    sin_ab = ca * sb - sa * cb  # u_a . v_b' components: |u_a . v_b| = |v_a . u_b| = |sin|
    c, s = abs(cos_ab), abs(sin_ab)
    # axes of a: u_a = (ca, sa), v_a = (-sa, ca)
    if abs(dx * ca + dy * sa) >= hal + hbl * c + hbw * s:
        return False
    if abs(-dx * sa + dy * ca) >= haw + hbl * s + hbw * c:
        return False
    # axes of b
    if abs(dx * cb + dy * sb) >= hbl + hal * c + haw * s:
        return False
    if abs(-dx * sb + dy * cb) >= hbw + hal * s + haw * c:
        return False
    return True


def _cross2(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def segments_cross(p1, p2, q1, q2) -> np.ndarray:
    """Proper crossing of segments p1-p2 and q1-q2 (broadcasting (..., 2) arrays) -> bool (...).

    Each segment's end points lie strictly on opposite sides of the other's line;
    collinear or merely touching segments do not cross.
    """
    p1, p2, q1, q2 = (np.asarray(v, dtype=np.float64) for v in (p1, p2, q1, q2))
    dp, dq = p2 - p1, q2 - q1
    d1 = _cross2(dq, p1 - q1)
    d2 = _cross2(dq, p2 - q1)
    d3 = _cross2(dp, q1 - p1)
    d4 = _cross2(dp, q2 - p1)
    return (d1 * d2 < 0) & (d3 * d4 < 0)


def segment_crosses(p1, p2, q1, q2) -> bool:
    """Scalar :func:`segments_cross` for (x, y) pairs: a proper crossing of p1-p2 and q1-q2."""
    dpx, dpy, dqx, dqy = p2[0] - p1[0], p2[1] - p1[1], q2[0] - q1[0], q2[1] - q1[1]
    d1 = dqx * (p1[1] - q1[1]) - dqy * (p1[0] - q1[0])
    d2 = dqx * (p2[1] - q1[1]) - dqy * (p2[0] - q1[0])
    d3 = dpx * (q1[1] - p1[1]) - dpy * (q1[0] - p1[0])
    d4 = dpx * (q2[1] - p1[1]) - dpy * (q2[0] - p1[0])
    return d1 * d2 < 0 and d3 * d4 < 0


def points_in_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Even-odd ray casting: points (P, 2) inside a simple polygon (N, 2) -> (P,) bool."""
    x, y = points[:, 0:1], points[:, 1:2]  # (P, 1)
    a, b = polygon, np.roll(polygon, -1, axis=0)  # (N, 2)
    straddle = (a[:, 1] > y) != (b[:, 1] > y)  # (P, N)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    hits = straddle & (x < x_cross)
    return (hits.sum(axis=1) % 2) == 1


def box_polygon_overlap(corners: np.ndarray, polygon: np.ndarray) -> bool:
    """Positive-area overlap of one oriented box (4, 2) with a simple polygon (N, 2), convex or not."""
    box_a, box_b = corners, np.roll(corners, -1, axis=0)
    poly_a, poly_b = polygon, np.roll(polygon, -1, axis=0)
    if segments_cross(box_a[:, None], box_b[:, None], poly_a[None], poly_b[None]).any():
        return True
    if points_in_polygon(corners, polygon).any():
        return True
    # polygon vertices strictly inside the box (box frame: |u| < half length, |v| < half width)
    centre = corners.mean(axis=0)
    axes = box_axes(corners[None])[0]
    half = 0.5 * np.array([np.linalg.norm(corners[0] - corners[1]), np.linalg.norm(corners[0] - corners[3])])
    local = (polygon - centre) @ axes.T
    return bool((np.abs(local) < half).all(axis=1).any())


class Polyline:
    """A polyline (>= 2 vertices) with the arc length at each vertex, in plain floats: the
    per-tick kernels project a handful of points on a few dozen segments, where numpy's
    per-call overhead would cost more than the arithmetic.

    Args:
        xs, ys: vertex coordinates, m.  s: arc length at each vertex (any monotone measure,
            e.g. the 3-D length of a route); a projection interpolates it along the segment.
    """

    __slots__ = ("xs", "ys", "s", "segments", "max_segment_m")

    def __init__(self, xs, ys, s):
        self.xs, self.ys, self.s = list(xs), list(ys), list(s)
        if not len(self.xs) == len(self.ys) == len(self.s) >= 2:
            raise ValueError("a Polyline needs >= 2 vertices with one arc length each")
        self.segments = []  # (ax, ay, abx, aby, |ab|^2 (>= 1e-12), s at a, s at b - s at a)
        for k in range(len(self.xs) - 1):
            abx, aby = self.xs[k + 1] - self.xs[k], self.ys[k + 1] - self.ys[k]
            self.segments.append((self.xs[k], self.ys[k], abx, aby, max(abx * abx + aby * aby, 1e-12),
                                  self.s[k], self.s[k + 1] - self.s[k]))
        self.max_segment_m = math.sqrt(max(seg[4] for seg in self.segments))

    def project(self, px: float, py: float) -> tuple[float, float, int]:
        """(arc length, distance, segment index) of the polyline point nearest (px, py); ties go
        to the first segment."""
        best_d2, best_k, best_t = math.inf, 0, 0.0
        for k, (ax, ay, abx, aby, len2, _, _) in enumerate(self.segments):
            t = ((px - ax) * abx + (py - ay) * aby) / len2
            t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)  # clip, without two builtin calls per segment
            dx, dy = px - (ax + t * abx), py - (ay + t * aby)
            d2 = dx * dx + dy * dy
            if d2 < best_d2:
                best_d2, best_k, best_t = d2, k, t
        seg = self.segments[best_k]
        return seg[5] + best_t * seg[6], math.sqrt(best_d2), best_k

    def heading(self, k: int) -> float:
        """Direction of segment ``k``, rad CCW from east."""
        seg = self.segments[k]
        return math.atan2(seg[3], seg[2])

    def distance_lower_bound(self, px: float, py: float) -> float:
        """A lower bound on the distance from (px, py) to the polyline: to the nearest vertex,
        less half the longest segment (cheaper than :meth:`project`)."""
        d2 = min((x - px) ** 2 + (y - py) ** 2 for x, y in zip(self.xs, self.ys))
        return math.sqrt(d2) - 0.5 * self.max_segment_m


def last_passed_index(ego_xy, points_xy, forward, start: int, stop: int) -> int:
    """The last index i in [start, stop) with (ego - point_i) . forward_i > 0, or -1 if none.

    This is the Leaderboard's "route point passed" test (SR1 RouteCompletionTest,
    OutsideRouteLanesTest) over a window of route points.  ``points_xy`` and
    ``forward`` are sequences of (x, y) pairs; plain Python floats are fastest for
    the 3-6 points of a window.
    """
    ex, ey = float(ego_xy[0]), float(ego_xy[1])
    found = -1
    for i in range(start, stop):
        (px, py), (fx, fy) = points_xy[i], forward[i]
        if (ex - px) * fx + (ey - py) * fy > 0.0:
            found = i
    return found


def passed_indices(ego_xy, points_xy, forward, start: int, stop: int) -> list[int]:
    """Every index in [start, stop) passed by the ego (see :func:`last_passed_index`), ascending."""
    ex, ey = float(ego_xy[0]), float(ego_xy[1])
    return [i for i in range(start, stop)
            if (ex - points_xy[i][0]) * forward[i][0] + (ey - points_xy[i][1]) * forward[i][1] > 0.0]


def nearest_in_window(ego_xy, points_xy, start: int, stop: int) -> tuple[int, float]:
    """The nearest route point to the ego in [start, stop), ties to the later one (SR1 InRouteTest)."""
    ex, ey = float(ego_xy[0]), float(ego_xy[1])
    best, best_d = -1, math.inf
    for i in range(start, stop):
        d = math.hypot(ex - points_xy[i][0], ey - points_xy[i][1])
        if d <= best_d:
            best, best_d = i, d
    return best, best_d


def box_corners_one(x: float, y: float, yaw_rad: float, length_m: float, width_m: float) -> np.ndarray:
    """Corners (4, 2) of one oriented box, as :func:`ctxdrive_sumo.frames.box_corners` orders them."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    hl, hw = 0.5 * length_m, 0.5 * width_m
    fx, fy, lx, ly = c * hl, s * hl, -s * hw, c * hw
    return np.array([[x + fx + lx, y + fy + ly], [x - fx + lx, y - fy + ly],
                     [x - fx - lx, y - fy - ly], [x + fx - lx, y + fy - ly]])
