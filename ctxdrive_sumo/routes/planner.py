"""Key points -> lanes -> a dense ~1 m plan (the Leaderboard's ``interpolate_trajectory``).

``routes.search`` resolves each key point to a lane position (elevation-aware, within
10 m, the lane direction matching the route's heading) and joins consecutive ones by
shortest paths on the lane graph (SUMO connections through their internal lanes, lane
changes between neighbouring lanes of one edge).  This module samples the result every
~1 m along lane centre lines, blends lane changes over a short stretch placed by position
(the next lane starts at the projection of where the blend ends), keeps only points that
move forward, and gives every point a :class:`RoadOption`.

All coordinates: world frame (SUMO network x/y/z, metres).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ctxdrive_sumo.errors import RouteError
from ctxdrive_sumo.routes import search
from ctxdrive_sumo.routes.gps import world_to_gps
from ctxdrive_sumo.routes.plan import RoadOption, RoutePlan, RouteSpec, SparsePlan
from ctxdrive_sumo.world.map import Link, WorldMap

HOP_M = 1.0
LANE_CHANGE_LENGTH_M = 12.0  # the stretch over which a lane change is blended
MIN_LANE_CHANGE_M = 4.0  # the shortest blend when key points leave less room
DOWNSAMPLE_M = 50.0  # Leaderboard downsample_route(route, 50)
KEYPOINT_MAX_DIST_M = search.KEYPOINT_MAX_DIST_M

_DIRECTION_OPTION = {"s": RoadOption.STRAIGHT, "l": RoadOption.LEFT, "L": RoadOption.LEFT,
                     "t": RoadOption.LEFT, "r": RoadOption.RIGHT, "R": RoadOption.RIGHT}
_CHANGE = (search.LEFT, search.RIGHT)


@dataclass
class _Visit:
    """One stay on a lane: from s0 to s1 (2-D arc length, m), the key points met there, how it is left.

    ``change`` is (start s on this lane, blend length m) when it is left by a lane change.
    """

    lane: str
    s0: float | None
    s1: float | None = None
    anchors: list[float] = field(default_factory=list)
    exit: str | None = None
    change: tuple[float, float] | None = None


def _visits(world: WorldMap, route: RouteSpec) -> list[_Visit]:
    """The lanes the route stays on, in order, with the key points resolved on each."""
    positions, steps = search.resolve(world, route)
    visit = _Visit(positions[0].lane, positions[0].s_m, anchors=[positions[0].s_m])
    visits = []
    for k, st in enumerate(steps):
        for lane, kind in st[1:]:
            visit.exit = kind
            if kind not in _CHANGE:
                visit.s1 = search.lane_len(world, visit.lane)
            visits.append(visit)
            visit = _Visit(lane, None if kind in _CHANGE else 0.0)
        visit.anchors.append(positions[k + 1].s_m)
    visit.s1 = max(visit.anchors)
    visits.append(visit)
    return visits


def _room_ahead(world: WorldMap, visits: list[_Visit], i: int, j: int, lo: float) -> float:
    """Route distance (m) from ``lo`` on visit i to the first key point after the lane changes
    of visits i..j-1 or to the end of lane j, whichever comes first; when that leaves less than
    ``MIN_LANE_CHANGE_M`` per change (CARLA's short road pieces), the distance to the next key
    point along the lanes that follow (lanes side by side count once)."""
    a, last = visits[i], visits[j]
    if last.anchors:
        target = search.sample(world, last.lane, np.array([min(last.anchors)]))[0]
        return max(0.0, search.project(world, a.lane, target) - lo)
    room = search.lane_len(world, a.lane) - lo
    if room >= (j - i) * MIN_LANE_CHANGE_M:
        return room
    for v in visits[j + 1:]:
        if v.anchors:
            return room + min(v.anchors)
        if v.exit not in _CHANGE:
            room += search.lane_len(world, v.lane)
    return room


def _place_lane_changes(world: WorldMap, visits: list[_Visit]) -> None:
    """Place lane changes by position: consecutive changes (a chain) share the route distance
    between the last key point before them and the first one after, one blend after the other,
    centred in it; each starts past the key points met on its lane and the next lane starts
    at the projection of that point (neighbouring lanes differ in length and shape)."""
    chain_start: float | None = None
    for i, a in enumerate(visits):
        if a.exit not in _CHANGE:
            if a.s1 is not None:
                a.s1 = max(a.s1, a.s0)
            chain_start = None
            continue
        length_a = search.lane_len(world, a.lane)
        if chain_start is None:  # the first change of a chain
            j = i + 1
            while visits[j].exit in _CHANGE:
                j += 1
            lo = max([a.s0, *a.anchors])
            room = _room_ahead(world, visits, i, j, lo)
            blend = max(MIN_LANE_CHANGE_M, min(LANE_CHANGE_LENGTH_M, room / (j - i)))
            start = lo + 0.5 * max(0.0, room - (j - i) * blend)
        else:
            start = max([a.s0 + blend, *a.anchors])
        start = max(a.s0, min(start, length_a))
        chain_start = start
        a.s1, a.change = start, (start, blend)
        visits[i + 1].s0 = search.project(world, visits[i + 1].lane,
                                          search.sample(world, a.lane, np.array([start]))[0])


def _visit_label(world: WorldMap, lane_id: str) -> tuple[int, Link | None]:
    if world.lanes[lane_id].function != "internal":
        return int(RoadOption.LANEFOLLOW), None
    link = world.link_of_via[lane_id]
    return int(_DIRECTION_OPTION.get(link.direction, RoadOption.STRAIGHT)), link


def _densify(world: WorldMap, visits: list[_Visit]):
    """Dense points (N, 3) ~``HOP_M`` apart, with each point's lane, option and link.

    Every visit is sampled on its lane's centre line; a lane change then shifts the points
    that follow it by the offset from the new lane back to the old one, fading (smoothstep)
    to zero over its blend length, across lane and edge ends if the road pieces are short.
    """
    pts, lanes, opts, links, changes, at_key = [], [], [], [], [], []
    for i, v in enumerate(visits):
        option, link = _visit_label(world, v.lane)
        n = max(2, math.ceil((v.s1 - v.s0) / HOP_M) + 1) if v.s1 - v.s0 > 1e-6 else 1
        pts.append(search.sample(world, v.lane, np.linspace(v.s0, v.s1, n)))
        span = max(v.s1 - v.s0, 1e-9)
        at_key += [len(lanes) + round(min(max((s - v.s0) / span, 0.0), 1.0) * (n - 1)) for s in v.anchors]
        if i > 0 and visits[i - 1].change is not None:
            prev = visits[i - 1]
            offset = search.sample(world, prev.lane, np.array([prev.change[0]]))[0] - pts[-1][0]
            changes.append((len(lanes), offset, prev.change[1], prev.exit))
        lanes += [v.lane] * n
        opts += [option] * n
        links += [link] * n
    xyz = np.concatenate(pts)
    opts = np.array(opts, np.int8)
    step = np.concatenate([[0.0], np.linalg.norm(np.diff(xyz[:, :2], axis=0), axis=1)])
    step[[j for j, *_ in changes]] = 0.0  # the shift makes the old and the new lane's points meet
    along = np.cumsum(step)
    for j, offset, blend, side in changes:
        t = (along[j:] - along[j]) / max(blend, 1e-6)
        inside = np.flatnonzero(t < 1.0) + j
        t = t[: len(inside)]
        xyz[inside] += offset[None, :] * (1.0 - (3 - 2 * t) * t ** 2)[:, None]
        follow = inside[opts[inside] == RoadOption.LANEFOLLOW]
        opts[follow] = RoadOption.CHANGELANELEFT if side == search.LEFT else RoadOption.CHANGELANERIGHT
    idx = _forward_indices(xyz)
    at_key = np.minimum(np.searchsorted(idx, np.array(at_key), side="left"), len(idx) - 1)
    return xyz[idx], tuple(lanes[j] for j in idx), opts[idx], [links[j] for j in idx], at_key


def _forward_indices(xyz: np.ndarray, min_gap_m: float = 0.05, overlap_m: float = 1.5) -> np.ndarray:
    """Indices of the points kept so that every step moves on: more than ``min_gap_m`` from the
    last kept point, and a point less than ``overlap_m`` away that steps back against the
    previous step is dropped (joins of lanes whose ends overlap)."""
    if not len(xyz):
        return np.zeros(0, dtype=np.int64)
    keep = [0]
    for i in range(1, len(xyz)):
        step = xyz[i, :2] - xyz[keep[-1], :2]
        if math.hypot(*step) <= min_gap_m:
            continue
        if len(keep) > 1 and math.hypot(*step) < overlap_m and \
                float(np.dot(step, xyz[keep[-1], :2] - xyz[keep[-2], :2])) <= 0.0:
            continue
        keep.append(i)
    return np.array(keep, dtype=np.int64)


def downsample(xyz: np.ndarray, options: np.ndarray, every_m: float = DOWNSAMPLE_M) -> np.ndarray:
    """Indices kept by the Leaderboard's ``downsample_route``: every lane-change point, every point
    where the option changes, a point once more than ``every_m`` accumulated, and the last point."""
    keep, acc, prev = [], 0.0, None
    change = (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT)
    for i, opt in enumerate(options):
        if i > 0:
            acc += float(np.linalg.norm(xyz[i] - xyz[i - 1]))
        if opt in change or (opt != prev and prev not in change) or acc > every_m or i == len(options) - 1:
            keep.append(i)
            acc = 0.0
        prev = opt
    return np.array(keep, dtype=np.int64)


def plan_route(world: WorldMap, route: RouteSpec) -> RoutePlan:
    """Plan a route file's key points into a dense plan; raises RouteError naming the route and point."""
    if len(route.keypoints) < 2:
        raise RouteError(route.source, f"route {route.route_id}: needs at least 2 waypoints")
    visits = _visits(world, route)
    _place_lane_changes(world, visits)
    xyz, lane_ids, options, point_links, keypoint_index = _densify(world, visits)
    if len(xyz) < 2:
        raise RouteError(route.source, f"route {route.route_id}: key points give an empty route")
    d = np.diff(xyz, axis=0)
    s_m = np.concatenate([[0.0], np.cumsum(np.linalg.norm(d, axis=1))])
    heading = np.vstack([d, d[-1:]])
    back = np.vstack([d[:1], d])
    mean = heading[:, :2] + back[:, :2]
    yaw = np.arctan2(mean[:, 1], mean[:, 0])
    links, starts = [], []
    for i, link in enumerate(point_links):
        if link is not None and (i == 0 or point_links[i - 1] is not link):
            links.append(link)
            starts.append(i)
    edges = []
    for lid in lane_ids:
        lane = world.lanes[lid]
        if lane.function == "normal" and (not edges or edges[-1] != lane.edge_id):
            edges.append(lane.edge_id)
    keep = downsample(xyz, options)
    sparse = SparsePlan(dense_index=keep, xyz=xyz[keep], gps=world_to_gps(world, xyz[keep]), options=options[keep])
    return RoutePlan(route_id=route.route_id, town=route.town, keypoints=np.asarray(route.keypoints, np.float64),
                     xyz=xyz, yaw=yaw, lane_ids=lane_ids, options=options, s_m=s_m, edges=tuple(edges),
                     links=tuple(links), link_start_index=np.array(starts, dtype=np.int64), sparse=sparse,
                     keypoint_index=keypoint_index.astype(np.int64))
