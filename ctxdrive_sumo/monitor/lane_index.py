"""A uniform-grid index over drivable lane centre lines, for per-tick "nearest lane" queries.

Built once per route from :class:`~ctxdrive_sumo.world.map.WorldMap` lanes
(``drivable``: allows the ego's class; normal and junction-internal lanes).
A query costs one dict lookup and a loop in plain floats over the few segments
registered in the point's cell, instead of a shapely STRtree query (which builds
Python objects per call).  World frame, metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ctxdrive_sumo.world.map import WorldMap


@dataclass(frozen=True)
class LaneHit:
    """The nearest drivable lane to a point.

    Attributes:
        lane_id: SUMO lane id.
        distance_m: 2-D distance from the point to the lane centre line.
        width_m: the lane width.
        yaw_rad: direction of the lane at the closest point, rad CCW from east.
        internal: the lane lies inside a junction.
    """

    lane_id: str
    distance_m: float
    width_m: float
    yaw_rad: float
    internal: bool


class LaneIndex:
    """Drivable lane segments bucketed on a grid of ``cell_m`` cells.

    Every segment within ``reach_m`` of any point of a cell is registered in that
    cell, so a query finds the true nearest lane whenever one lies within
    ``reach_m``.  ``region`` (xmin, ymin, xmax, ymax) restricts the index to the
    area a route can reach; points outside have no lanes.
    """

    def __init__(self, world: WorldMap, region: tuple[float, float, float, float] | None = None,
                 cell_m: float = 10.0, reach_m: float = 10.0):
        if cell_m <= 0 or reach_m <= 0:
            raise ValueError("cell_m and reach_m must be > 0")
        self.cell_m, self.reach_m = float(cell_m), float(reach_m)
        self._collect_segments(world, region)
        self._build_grid()

    def _collect_segments(self, world: WorldMap, region) -> None:
        a, b, za, zb, lane_of = [], [], [], [], []
        self.lane_ids: list[str] = []
        widths, internal = [], []
        for lane_id in world.drivable_lane_ids:
            lane = world.lanes[lane_id]
            if len(lane.shape) < 2:
                continue
            li = len(self.lane_ids)
            self.lane_ids.append(lane_id)
            widths.append(lane.width_m)
            internal.append(lane.is_internal)
            sh = lane.shape
            a.append(sh[:-1, :2]), b.append(sh[1:, :2]), za.append(sh[:-1, 2]), zb.append(sh[1:, 2])
            lane_of.append(np.full(len(sh) - 1, li, dtype=np.int32))
        if not a:
            raise ValueError(f"{world.net_path}: the network has no drivable lanes")
        self.a, self.b = np.concatenate(a), np.concatenate(b)
        self.za, self.zb = np.concatenate(za), np.concatenate(zb)
        self.lane_of = np.concatenate(lane_of)
        if region is not None:
            xmin, ymin, xmax, ymax = region
            lo, hi = np.minimum(self.a, self.b), np.maximum(self.a, self.b)
            keep = (hi[:, 0] >= xmin) & (lo[:, 0] <= xmax) & (hi[:, 1] >= ymin) & (lo[:, 1] <= ymax)
            self.a, self.b, self.za, self.zb, self.lane_of = (
                v[keep] for v in (self.a, self.b, self.za, self.zb, self.lane_of))
        d = self.b - self.a
        self.seg_yaw = np.arctan2(d[:, 1], d[:, 0])
        self.lane_width = np.asarray(widths, dtype=np.float64)
        self.lane_internal = np.asarray(internal, dtype=bool)

    def _build_grid(self) -> None:
        c, r = self.cell_m, self.reach_m
        self.origin = np.minimum(self.a, self.b).min(axis=0) - r if len(self.a) else np.zeros(2)
        lo = np.floor((np.minimum(self.a, self.b) - r - self.origin) / c).astype(int)
        hi = np.floor((np.maximum(self.a, self.b) + r - self.origin) / c).astype(int)
        grow = r + c * math.sqrt(0.5)  # reach + half the cell diagonal
        cells: dict[tuple[int, int], list[int]] = {}
        for s in range(len(self.a)):
            ix, iy = np.meshgrid(np.arange(lo[s, 0], hi[s, 0] + 1), np.arange(lo[s, 1], hi[s, 1] + 1))
            ix, iy = ix.ravel(), iy.ravel()
            centres = self.origin + (np.stack([ix, iy], axis=-1) + 0.5) * c
            ab = self.b[s] - self.a[s]
            t = np.clip(((centres - self.a[s]) @ ab) / max(float(ab @ ab), 1e-12), 0.0, 1.0)
            dist = np.hypot(*(centres - (self.a[s] + t[:, None] * ab)).T)
            for i, j in zip(ix[dist <= grow], iy[dist <= grow]):
                cells.setdefault((int(i), int(j)), []).append(s)
        self._cells = {k: np.asarray(v, dtype=np.int64) for k, v in cells.items()}  # segment ids
        self._rows: dict[tuple[int, int], tuple[list[tuple], float, float]] = {}  # cells queried so far
        self._ox, self._oy = (float(v) for v in self.origin)

    def _key(self, x: float, y: float) -> tuple[int, int]:
        return math.floor((x - self._ox) / self.cell_m), math.floor((y - self._oy) / self.cell_m)

    def _make_rows(self, key: tuple[int, int]) -> tuple[list[tuple], float, float] | None:
        """The rows of cell ``key`` (None for a cell without segments), memoised."""
        seg = self._cells.get(key)
        if seg is None:
            return None
        rows = self._rows[key] = self._cell_rows(seg)
        return rows

    def prepare(self, points, margin_m: float = 3.0) -> None:
        """Build now the rows of the cells within ``margin_m`` of ``points`` ((x, y) pairs), which
        queries would otherwise build on first use, inside the closed loop."""
        for x, y in points:
            for dx, dy in ((-margin_m, -margin_m), (-margin_m, margin_m), (margin_m, -margin_m), (margin_m, margin_m)):
                key = self._key(x + dx, y + dy)
                if key not in self._rows:
                    self._make_rows(key)

    def _cell_rows(self, seg: np.ndarray) -> tuple[list[tuple], float, float]:
        """One cell: per segment a row of plain Python values (ax, ay, abx, aby, 1/|ab|^2, za, dz,
        lane id, lane width, segment yaw, internal), and the cell's lowest and highest elevation.
        A query loops over its cell's few dozen rows, where numpy's per-call cost would dominate;
        rows are built only for the cells a route needs, by :meth:`prepare` or on first query
        (all of them would take twice the index's memory)."""
        ab = self.b[seg] - self.a[seg]
        len2 = np.einsum("sd,sd->s", ab, ab)
        inv = np.where(len2 > 0, 1.0 / np.where(len2 > 0, len2, 1.0), 0.0)
        za, dz = self.za[seg], self.zb[seg] - self.za[seg]
        lane = self.lane_of[seg]
        zs = np.concatenate([self.za[seg], self.zb[seg]])
        rows = list(zip(self.a[seg, 0].tolist(), self.a[seg, 1].tolist(), ab[:, 0].tolist(), ab[:, 1].tolist(),
                        inv.tolist(), za.tolist(), dz.tolist(), [self.lane_ids[i] for i in lane.tolist()],
                        self.lane_width[lane].tolist(), self.seg_yaw[seg].tolist(), self.lane_internal[lane].tolist()))
        return rows, float(zs.min()), float(zs.max())

    def nearest(self, xy, z: float | None = None, max_dz_m: float = 3.0) -> LaneHit | None:
        """Nearest drivable lane to ``xy`` (2,), world frame; None when no lane is within reach.

        With ``z``, segments whose elevation at the closest point differs by more
        than ``max_dz_m`` are skipped (a street under a bridge).
        """
        px, py = float(xy[0]), float(xy[1])
        key = self._key(px, py)
        cell = self._rows.get(key) or self._make_rows(key)
        if cell is None:
            return None
        rows, zmin, zmax = cell
        check_z = z is not None and not (zmax - max_dz_m <= z <= zmin + max_dz_m)  # some segment may be too far in z
        best_d2, best = math.inf, None
        for row in rows:  # the first nearest wins ties
            ax, ay, abx, aby, inv, za, dz = row[:7]
            t = ((px - ax) * abx + (py - ay) * aby) * inv
            t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
            if check_z and abs(za + t * dz - z) > max_dz_m:
                continue
            fx, fy = ax + t * abx - px, ay + t * aby - py
            d2 = fx * fx + fy * fy
            if d2 < best_d2:
                best_d2, best = d2, row
        dist = math.sqrt(best_d2)
        if best is None or not dist <= self.reach_m:
            return None
        return LaneHit(best[7], dist, best[8], best[9], best[10])


class BoxGrid:
    """Axis-aligned boxes bucketed on a grid: a query returns every box that may lie within
    ``margin_m`` of the query point, with one dict lookup, as a tuple of Python ints (the
    callers loop over a few candidates in plain Python).

    Args:
        lo, hi: (M, 2) box corners (min, max), world frame, m.  A point is a box with lo == hi.
        margin_m: how far from a box a query point may be and still find it.
    """

    def __init__(self, lo: np.ndarray, hi: np.ndarray, margin_m: float, cell_m: float = 10.0):
        self.cell_m = float(cell_m)
        lo = np.asarray(lo, dtype=np.float64).reshape(-1, 2)
        hi = np.asarray(hi, dtype=np.float64).reshape(-1, 2)
        self.origin = lo.min(axis=0) - margin_m if len(lo) else np.zeros(2)
        first = np.floor((lo - margin_m - self.origin) / self.cell_m).astype(int)
        last = np.floor((hi + margin_m - self.origin) / self.cell_m).astype(int)
        cells: dict[tuple[int, int], list[int]] = {}
        for m in range(len(lo)):
            for i in range(first[m, 0], last[m, 0] + 1):
                for j in range(first[m, 1], last[m, 1] + 1):
                    cells.setdefault((i, j), []).append(m)
        self._cells = {k: tuple(v) for k, v in cells.items()}
        self._ox, self._oy = (float(v) for v in self.origin)

    def query(self, xy) -> tuple[int, ...]:
        """Indices of the boxes that may lie within the margin of ``xy`` (2,) (a superset)."""
        key = (math.floor((float(xy[0]) - self._ox) / self.cell_m), math.floor((float(xy[1]) - self._oy) / self.cell_m))
        return self._cells.get(key, ())


def point_grid(points: np.ndarray, radius_m: float, cell_m: float = 10.0) -> BoxGrid:
    """A :class:`BoxGrid` of points: a query finds every point within ``radius_m``."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    return BoxGrid(pts, pts, radius_m, cell_m)
