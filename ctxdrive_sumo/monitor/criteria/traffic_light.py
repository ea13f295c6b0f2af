"""RunningRedLightTest (LB1 §2.2), on SUMO stop lines and link states.

SUMO-isation:

* A "light" is one traffic-light-controlled approach: (tls id, incoming edge),
  named ``"<tls>@<edge>"``, the analogue of one CARLA traffic-light actor that
  governs one approach road.  One light counts once until another light is
  recorded (LB1 ``_last_red_light_id``).
* The stop line of a lane is a segment across its end (where SUMO stops its
  vehicles), 0.4 x lane width to each side of the centre line (LB1's 0.4).
* Checked: stop lines within 15 m of the ego centre, of lanes whose direction at
  the line has a positive dot product with the ego heading.
* The ego "tail" runs along the heading from 0.8 x half-length behind the centre
  to half-length + 1 m behind it; an infraction is the tail crossing the stop line
  while the lane's link is red (SUMO states in ``ProtocolConfig.red_states``;
  yellow is not red).
* Which link: the one the ego is driving (its SUMO lane is an internal lane of
  that link), else the route's link from that lane, else the links from that lane
  to an edge of the route, else all links from the lane; with several candidates
  it is red only when all of them are red.
"""

from __future__ import annotations

import math

import numpy as np

from ctxdrive_sumo.monitor.criteria.base import Criterion, RouteContext, register
from ctxdrive_sumo.monitor.events import Event, EventType, red_light_message
from ctxdrive_sumo.monitor.geometry import segment_crosses
from ctxdrive_sumo.monitor.lane_index import point_grid
from ctxdrive_sumo.sim.snapshot import WorldSnapshot
from ctxdrive_sumo.world.map import Link


def lane_end_frame(shape: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """End point (2,) and unit direction (2,) of a lane's last centre-line segment."""
    p1, p0 = shape[-1, :2], shape[-2, :2]
    d = p1 - p0
    return p1.copy(), d / max(float(np.hypot(*d)), 1e-9)


def stop_line_across(end: np.ndarray, direction: np.ndarray, half_width_m: float) -> tuple[np.ndarray, np.ndarray]:
    """The stop-line segment (left point, right point) through ``end``, across ``direction``."""
    normal = np.array([-direction[1], direction[0]]) * half_width_m
    return end + normal, end - normal


def ego_tail(xy, yaw_rad: float, length_m: float, near_frac: float, far_m: float):
    """LB1's tail segment: (near point, far point, heading), (x, y) pairs behind the ego centre."""
    hx, hy = math.cos(yaw_rad), math.sin(yaw_rad)
    half, x, y = 0.5 * length_m, float(xy[0]), float(xy[1])
    near, far = near_frac * half, half + far_m
    return (x - near * hx, y - near * hy), (x - far * hx, y - far * hy), (hx, hy)


class StopLines:
    """Stop lines of all traffic-light-controlled approach lanes near the route, as arrays."""

    def __init__(self, ctx: RouteContext):
        world, frac = ctx.world, ctx.config.red_light_line_half_width_frac
        lanes, lights, ends, dirs, a, b, z = [], [], [], [], [], [], []
        for lane_id, links in world.links_from.items():
            tls = [lk for lk in links if lk.tls_id]
            lane = world.lanes.get(lane_id)
            if not tls or lane is None or len(lane.shape) < 2:
                continue
            end, direction = lane_end_frame(lane.shape)
            left, right = stop_line_across(end, direction, frac * lane.width_m)
            lights.append(f"{tls[0].tls_id}@{lane.edge_id}")
            lanes.append(lane_id), ends.append(end), dirs.append(direction), a.append(left), b.append(right)
            z.append(float(lane.shape[-1, 2]))
        ends_arr = np.array(ends, dtype=np.float64).reshape(-1, 2)
        keep = np.flatnonzero(ctx.in_region(ends_arr)) if len(ends) else np.zeros(0, dtype=np.int64)
        self.lane_ids = [lanes[i] for i in keep]
        self.light_ids = [lights[i] for i in keep]
        self.ends, self.z = ends_arr[keep], np.array(z, dtype=np.float64)[keep] if len(z) else np.zeros(0)
        self.dirs = np.array(dirs, dtype=np.float64).reshape(-1, 2)[keep]
        self.a = np.array(a, dtype=np.float64).reshape(-1, 2)[keep]
        self.b = np.array(b, dtype=np.float64).reshape(-1, 2)[keep]
        self.grid = point_grid(self.ends, ctx.config.red_light_distance_m)
        self._rows = [(tuple(e), tuple(d), tuple(p), tuple(q)) for e, d, p, q in
                      zip(self.ends.tolist(), self.dirs.tolist(), self.a.tolist(), self.b.tolist())]

    def crossed(self, near, far, heading, centre, max_dist_m: float) -> list[int]:
        """Stop lines within ``max_dist_m`` of ``centre``, aligned with ``heading``, crossed by the tail.

        Scalar math over the grid's few candidates (points are (x, y) pairs).
        """
        out = []
        cx, cy = centre
        for m in self.grid.query(centre):
            (ex, ey), (dx, dy), p, q = self._rows[m]
            if (ex - cx) ** 2 + (ey - cy) ** 2 <= max_dist_m ** 2 and dx * heading[0] + dy * heading[1] > 0.0 \
                    and segment_crosses(near, far, p, q):
                out.append(m)
        return out


def links_in_force(lane_id: str, ego_lane_id: str, ctx: RouteContext) -> tuple[Link, ...]:
    """The link(s) of ``lane_id`` that govern the ego (see module docstring)."""
    world, plan = ctx.world, ctx.plan
    via = world.link_of_via.get(ego_lane_id)
    if via is not None and via.from_lane == lane_id:
        return (via,)
    planned = tuple(lk for lk in plan.links if lk.from_lane == lane_id)
    if planned:
        return planned
    links = world.links_from.get(lane_id, ())
    route_edges = set(plan.edges)
    onto_route = tuple(lk for lk in links if world.lanes[lk.to_lane].edge_id in route_edges)
    return onto_route or links


def all_red(links: tuple[Link, ...], tls_states, red_states: str) -> bool:
    """True when every link is signal-controlled and its current SUMO state is a red state."""
    if not links:
        return False
    for lk in links:
        state = tls_states.get(lk.tls_id, "") if lk.tls_id else ""
        if not (0 <= lk.tls_index < len(state)) or state[lk.tls_index] not in red_states:
            return False
    return True


@register
class RedLight(Criterion):
    """Running a red light (see module docstring)."""

    name = "red_light"

    def __init__(self, ctx: RouteContext):
        super().__init__(ctx)
        self.lines = StopLines(ctx)
        self.last_light_id: str | None = None

    def update(self, snap: WorldSnapshot) -> list[Event]:
        cfg, ego = self.ctx.config, snap.ego
        xy = (ego.x, ego.y)
        if not self.lines.grid.query(xy):  # no stop line near: the common case
            return []
        near, far, heading = ego_tail(xy, ego.yaw, ego.length, cfg.red_light_tail_near_frac,
                                      cfg.red_light_tail_far_m)
        for m in self.lines.crossed(near, far, heading, xy, cfg.red_light_distance_m):
            light = self.lines.light_ids[m]
            if light == self.last_light_id:
                continue
            links = links_in_force(self.lines.lane_ids[m], ego.lane_id, self.ctx)
            if not all_red(links, snap.tls_states, cfg.red_states):
                continue
            self.last_light_id = light
            x, y = self.lines.ends[m]
            z = float(self.lines.z[m])
            return [self.event(EventType.RED_LIGHT, snap, x, y, z, other_actor_id=light,
                               other_actor_type="traffic_light", message=red_light_message(light, x, y, z))]
        return []
