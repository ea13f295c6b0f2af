"""OutsideRouteLanesTest (LB1 §2.4), on SUMO lanes.

Per tick the ego centre is classified as

* off-road: farther than lane_width / 2 + 1.3 m from the centre line of the
  nearest drivable lane (normal or junction-internal, within 3 m in z), or no
  drivable lane within 10 m.  Sidewalks are not drivable lanes, so a car on a
  sidewalk is off-road (and not in collision);
* wrong lane: outside junctions (the nearest lane is not internal), the nearest
  lane's direction differs from the ego heading by >= 120 degrees.  This is a
  stateless SUMO version of LB1's lane-change toggle (see README-notes).

Route points passed (window index+1 .. index+3, the Leaderboard's dot-product
test) add the distance between consecutive passed points to the driven total,
and to the off-lane total when the ego is off-road or in a wrong lane at that tick.
At the end, one event with pct = 100 * off / total; its factor is (1 - pct/100).
"""

from __future__ import annotations

import math

from ctxdrive_sumo.monitor.criteria.base import Criterion, RouteContext, register
from ctxdrive_sumo.monitor.events import Event, EventType, outside_lanes_message
from ctxdrive_sumo.monitor.geometry import passed_indices
from ctxdrive_sumo.monitor.lane_index import LaneHit
from ctxdrive_sumo.sim.snapshot import WorldSnapshot


def classify_lane_position(hit: LaneHit | None, ego_yaw_rad: float, allowed_out_m: float,
                           wrong_angle_deg: float) -> tuple[bool, bool]:
    """(off_road, wrong_lane) of an ego whose nearest drivable lane is ``hit`` (None: no lane near)."""
    if hit is None:
        return True, False
    off_road = hit.distance_m > hit.width_m / 2.0 + allowed_out_m
    diff = abs((hit.yaw_rad - ego_yaw_rad + math.pi) % (2.0 * math.pi) - math.pi)
    wrong = (not hit.internal) and math.degrees(diff) >= wrong_angle_deg
    return off_road, wrong


#: The fast path needs the ego heading this close to the dense route's direction.  The route's
#: direction differs from its lanes' only at planned lane changes (about 20 degrees), so any
#: heading accepted here is far from the 120-degree wrong-lane angle.
FAST_PATH_MAX_ANGLE_DEG = 60.0


def inside_route_lane(ego_xy, ego_yaw_rad: float, ego_z: float, ctx: RouteContext, index: int,
                      allowed_out_m: float, max_dz_m: float) -> bool:
    """Fast path: the ego centre lies inside the planned (normal) lane near route index ``index``.

    True when the ego is within min(half the lane width, ``allowed_out_m``) of the dense
    route's centre line around ``index``, at the route's elevation (``max_dz_m``), and
    heading within :data:`FAST_PATH_MAX_ANGLE_DEG` of the route.  Normal SUMO lanes do not
    overlap, so the nearest drivable lane is then the route's lane (or, at a planned
    lane change, a neighbour in the same direction): the ego is neither off-road nor in
    a wrong lane, and the grid query can be skipped.  False means "ask the lane index".
    """
    pts, n = ctx.points, len(ctx.points)
    ex, ey = float(ego_xy[0]), float(ego_xy[1])
    best, best_i = math.inf, -1
    for i in range(max(index - 1, 0), min(index + 2, n - 1)):
        (ax, ay), (bx, by) = pts[i], pts[i + 1]
        abx, aby = bx - ax, by - ay
        len2 = abx * abx + aby * aby
        t = min(1.0, max(0.0, ((ex - ax) * abx + (ey - ay) * aby) / len2)) if len2 > 0 else 0.0
        d = math.hypot(ax + t * abx - ex, ay + t * aby - ey)
        if d < best:
            best, best_i = d, i
    if best_i < 0 or ctx.route_lane_internal[best_i]:
        return False
    if best > min(ctx.route_lane_half_width[best_i], allowed_out_m) or abs(ego_z - ctx.xyz_list[best_i][2]) > max_dz_m:
        return False
    diff = abs((ctx.yaw_list[best_i] - ego_yaw_rad + math.pi) % (2.0 * math.pi) - math.pi)
    return math.degrees(diff) < FAST_PATH_MAX_ANGLE_DEG


def passed_chain_length(ego_xy, ctx: RouteContext, index: int, window: int) -> tuple[int, float]:
    """Advance over passed points in [index + 1, index + window]; return (new index, distance added m).

    The distance is summed point to point over the passed points in order (3-D),
    as OutsideRouteLanesTest adds ``distance(current, passed)`` per passed point.
    """
    passed = passed_indices(ego_xy, ctx.points, ctx.forwards, index + 1, min(index + window + 1, len(ctx.points)))
    added = 0.0
    for j in passed:
        added += math.dist(ctx.xyz_list[index], ctx.xyz_list[j])
        index = j
    return index, added


@register
class OutsideRouteLanes(Criterion):
    """Share of the driven route spent off-road or in a wrong-direction lane (see module docstring)."""

    name = "outside_route_lanes"

    def __init__(self, ctx: RouteContext):
        super().__init__(ctx)
        self.index = 0
        self.total_m = 0.0
        self.wrong_m = 0.0
        self.off_road = False
        self.wrong_lane = False
        self._lanes = ctx.lanes
        # inside junctions the fast path gives way to the lane index: its cells there are made now
        self._lanes.prepare(p for p, internal in zip(ctx.points, ctx.route_lane_internal) if internal)

    def update(self, snap: WorldSnapshot) -> list[Event]:
        cfg, ego = self.ctx.config, snap.ego
        xy = (ego.x, ego.y)
        if inside_route_lane(xy, ego.yaw, ego.z, self.ctx, self.index, cfg.outside_allowed_m,
                             cfg.lane_dz_max_m):
            self.off_road, self.wrong_lane = False, False
        else:
            hit = self._lanes.nearest(xy, ego.z, cfg.lane_dz_max_m)
            self.off_road, self.wrong_lane = classify_lane_position(hit, ego.yaw, cfg.outside_allowed_m,
                                                                    cfg.wrong_lane_angle_deg)
        self.index, added = passed_chain_length(xy, self.ctx, self.index, cfg.outside_window)
        self.total_m += added
        if self.off_road or self.wrong_lane:
            self.wrong_m += added
        return []

    @property
    def pct(self) -> float:
        return 100.0 * self.wrong_m / self.total_m if self.total_m > 0 else 0.0

    def finish(self, snap: WorldSnapshot | None) -> list[Event]:
        if self.wrong_m <= 0 or snap is None:
            return []
        pct = self.pct
        x, y, z = snap.ego.x, snap.ego.y, snap.ego.z
        return [self.event(EventType.OUTSIDE_ROUTE_LANES, snap, x, y, z, outside_pct=pct,
                           distance_m=self.wrong_m, message=outside_lanes_message(self.wrong_m, pct))]
