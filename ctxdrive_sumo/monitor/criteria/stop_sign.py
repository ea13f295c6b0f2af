"""RunningStopTest (LB1 §2.3), on SUMO stop-controlled links.

SUMO has no stop-sign actors or trigger boxes; a stop is a normal lane with a
link whose static state is a stop ('s' priority stop, 'w' all-way stop:
``Link.is_stop``).  The stop is identified by (junction, incoming edge),
``"<junction>@<edge>"``.

* Approach zone (the analogue of LB1's trigger box + 20 waypoints of 1 m ahead):
  the ego centre lies on a stop-controlled lane (within half its width of the
  centre line), at most ``stop_approach_m`` = 20 m before its stop line (the
  lane end), heading along the lane (LB1 scans only then).  The stop is then
  targeted.
* While targeted, a tick with |speed| < 0.1 m/s completes the stop.
* The ego centre passing the stop line (beyond the lane end along the lane's
  final direction) without a completed stop is one infraction; then the state
  resets.  Leaving the approach otherwise (reversing out more than 5 m, moving
  more than 2 m sideways out of the lane, changing to a lane of another approach)
  resets it without an infraction, as LB1 needs "inside".
"""

from __future__ import annotations

import math

import numpy as np

from ctxdrive_sumo.monitor.criteria.base import Criterion, RouteContext, register
from ctxdrive_sumo.monitor.criteria.traffic_light import lane_end_frame
from ctxdrive_sumo.monitor.events import Event, EventType, stop_message
from ctxdrive_sumo.monitor.geometry import Polyline
from ctxdrive_sumo.monitor.lane_index import point_grid
from ctxdrive_sumo.sim.snapshot import WorldSnapshot

#: A targeted approach is left only beyond these margins (m): along the lane (backwards) and
#: sideways beyond half the lane width, so an ego cutting a corner still crosses "its" line.
LEAVE_MARGIN_M = 5.0
LEAVE_LATERAL_M = 2.0


class StopApproaches:
    """The stop-controlled lanes near a route: polylines, ends, widths, stop ids."""

    def __init__(self, ctx: RouteContext):
        world = ctx.world
        self.lane_ids, self.stop_ids, self.lines = [], [], []
        ends, dirs, widths = [], [], []
        for lane_id, links in world.links_from.items():
            stops = [lk for lk in links if lk.is_stop]
            lane = world.lanes.get(lane_id)
            if not stops or lane is None or not lane.drivable or len(lane.shape) < 2:
                continue
            end, direction = lane_end_frame(lane.shape)
            if not ctx.in_region(end[None])[0]:
                continue
            pts = lane.shape[:, :2]
            self.lane_ids.append(lane_id)
            self.stop_ids.append(f"{stops[0].junction_id}@{lane.edge_id}")
            cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
            self.lines.append(Polyline(pts[:, 0].tolist(), pts[:, 1].tolist(), cum.tolist()))
            ends.append(end), dirs.append(direction), widths.append(lane.width_m)
        self.ends = np.array(ends, dtype=np.float64).reshape(-1, 2)
        self.dirs = np.array(dirs, dtype=np.float64).reshape(-1, 2)
        self.widths = np.array(widths, dtype=np.float64)
        self.grid = point_grid(self.ends, ctx.config.stop_approach_m + LEAVE_MARGIN_M + 10.0)
        self._ends = [tuple(e) for e in self.ends.tolist()]
        self._dirs = [tuple(d) for d in self.dirs.tolist()]

    def near(self, xy: np.ndarray, radius_m: float) -> list[int]:
        """Stop lanes whose end lies within ``radius_m`` of ``xy`` (radius <= the grid's)."""
        x, y = float(xy[0]), float(xy[1])
        return [m for m in self.grid.query(xy)
                if (self._ends[m][0] - x) ** 2 + (self._ends[m][1] - y) ** 2 <= radius_m ** 2]

    def locate(self, m: int, xy: np.ndarray) -> tuple[float, float, float]:
        """(distance to the stop line along the lane, distance to the centre line, lane direction rad)."""
        line = self.lines[m]
        s, lateral, k = line.project(float(xy[0]), float(xy[1]))
        return line.s[-1] - s, lateral, line.heading(k)

    def past_line(self, m: int, xy: np.ndarray) -> bool:
        """The point lies beyond the lane end, along the lane's final direction."""
        (ex, ey), (dx, dy) = self._ends[m], self._dirs[m]
        return (float(xy[0]) - ex) * dx + (float(xy[1]) - ey) * dy > 0.0


@register
class StopSign(Criterion):
    """Passing a stop line without having stopped in its approach zone (see module docstring)."""

    name = "stop_sign"

    def __init__(self, ctx: RouteContext):
        super().__init__(ctx)
        self.stops = StopApproaches(ctx)
        self.target: int | None = None  # index into self.stops of the lane being approached
        self.completed = False

    def _on_approach(self, m: int, xy: np.ndarray, yaw: float, zone_m: float, lateral_m: float) -> bool:
        to_line, lateral, lane_yaw = self.stops.locate(m, xy)
        aligned = math.cos(yaw - lane_yaw) > 0.0
        return (lateral <= self.stops.widths[m] / 2.0 + lateral_m and 0.0 <= to_line <= zone_m and aligned
                and not self.stops.past_line(m, xy))

    def _scan(self, xy: np.ndarray, yaw: float, stop_id: str | None) -> int | None:
        """A stop-controlled lane whose approach zone holds the ego (of ``stop_id`` if given)."""
        zone = self.ctx.config.stop_approach_m + (LEAVE_MARGIN_M if stop_id else 0.0)
        lateral = LEAVE_LATERAL_M if stop_id else 0.0
        for m in self.stops.near(xy, zone + 10.0):
            if (stop_id is None or self.stops.stop_ids[m] == stop_id) and self._on_approach(m, xy, yaw, zone, lateral):
                return int(m)
        return None

    def update(self, snap: WorldSnapshot) -> list[Event]:
        ego, cfg = snap.ego, self.ctx.config
        xy = (ego.x, ego.y)
        if self.target is None:
            self.target = self._scan(xy, ego.yaw, None)
            self.completed = False
            if self.target is None:
                return []
        if abs(ego.speed_mps) < cfg.stop_speed_mps:
            self.completed = True
        m = self.target
        if self.stops.past_line(m, xy):
            ran = not self.completed
            self.target, self.completed = None, False
            if not ran:
                return []
            stop_id = self.stops.stop_ids[m]
            x, y = self.stops.ends[m]
            z = float(self.ctx.world.lanes[self.stops.lane_ids[m]].shape[-1, 2])
            return [self.event(EventType.STOP_SIGN, snap, x, y, z, other_actor_id=stop_id,
                               other_actor_type="stop", message=stop_message(stop_id, x, y, z))]
        again = self._scan(xy, ego.yaw, self.stops.stop_ids[m])
        if again is None:
            self.target, self.completed = None, False
        else:
            self.target = again
        return []
