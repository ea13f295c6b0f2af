"""Key points -> lanes -> a dense ~1 m plan (the Leaderboard's ``interpolate_trajectory``).

Each key point is snapped to the nearest lane the ego may drive (within 10 m,
elevation-aware); consecutive key points are joined by the shortest path on a
lane graph whose arcs are SUMO connections (through their internal lanes) and
lane changes between neighbouring lanes of one edge.  The path is then sampled
every ~1 m along lane centre lines, lane changes are blended over a short
stretch, and every point gets a :class:`RoadOption`.

All coordinates: world frame (SUMO network x/y/z, metres).
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import shapely

from ctxdrive_sumo.errors import RouteError
from ctxdrive_sumo.routes.gps import world_to_gps
from ctxdrive_sumo.routes.plan import RoadOption, RoutePlan, RouteSpec, SparsePlan
from ctxdrive_sumo.world.map import Link, WorldMap

KEYPOINT_MAX_DIST_M = 10.0
HOP_M = 1.0
LANE_CHANGE_COST_M = 15.0  # a lane change costs like this many metres of driving
LANE_CHANGE_LENGTH_M = 12.0  # the stretch over which a lane change is blended
DOWNSAMPLE_M = 50.0  # Leaderboard downsample_route(route, 50)

_DIRECTION_OPTION = {"s": RoadOption.STRAIGHT, "l": RoadOption.LEFT, "L": RoadOption.LEFT,
                     "t": RoadOption.LEFT, "r": RoadOption.RIGHT, "R": RoadOption.RIGHT}


@dataclass(frozen=True)
class _Anchor:
    """A key point on the lane graph: lane (normal), 2-D arc position, and the link it must arrive by."""

    lane: str
    s_m: float
    via_link: Link | None = None


@dataclass(frozen=True)
class _Piece:
    """A stretch of one lane to sample: [s0, s1] in 2-D arc length; option for its points."""

    lane: str
    s0: float
    s1: float
    option: RoadOption
    link: Link | None = None


# -- geometry helpers ---------------------------------------------------------------------
@lru_cache(maxsize=4)
def _lane_cums(world: WorldMap) -> dict[str, np.ndarray]:
    """lane id -> cumulative 2-D arc length of its centre line (computed once per map)."""
    return {lid: np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(lane.shape[:, :2], axis=0).T))])
            for lid, lane in world.lanes.items()}


def _lane_cum(world: WorldMap, lane_id: str) -> np.ndarray:
    return _lane_cums(world)[lane_id]


def _lane_len(world: WorldMap, lane_id: str) -> float:
    return float(_lane_cum(world, lane_id)[-1])


def _sample(world: WorldMap, lane_id: str, s: np.ndarray) -> np.ndarray:
    """Points (M, 3) at 2-D arc lengths ``s`` along a lane's centre line."""
    shape = world.lanes[lane_id].shape
    cum = _lane_cum(world, lane_id)
    return np.stack([np.interp(s, cum, shape[:, k]) for k in range(3)], axis=-1)


# -- the lane graph -----------------------------------------------------------------------
@lru_cache(maxsize=4)
def _lane_graph(world: WorldMap) -> dict[str, list[tuple[float, str, object]]]:
    """lane -> [(cost_m, next_lane, Link | 'left' | 'right')] over drivable normal lanes."""
    graph: dict[str, list] = {lid: [] for lid, lane in world.lanes.items()
                              if lane.drivable and lane.function == "normal"}
    for link in world.links:
        if link.from_lane in graph and link.to_lane in graph and all(world.lanes[v].drivable
                                                                     for v in link.via_lanes):
            cost = sum(_lane_len(world, v) for v in link.via_lanes) + _lane_len(world, link.to_lane)
            graph[link.from_lane].append((cost, link.to_lane, link))
    by_edge: dict[str, dict[int, str]] = {}
    for lid in graph:
        lane = world.lanes[lid]
        by_edge.setdefault(lane.edge_id, {})[lane.index] = lid
    for lanes in by_edge.values():
        for idx, lid in lanes.items():
            for other, side in ((idx + 1, "left"), (idx - 1, "right")):
                if other in lanes:
                    graph[lid].append((LANE_CHANGE_COST_M, lanes[other], side))
    return graph


def _shortest(world: WorldMap, start: _Anchor, goal: _Anchor, route: RouteSpec, k: int) -> list:
    """Steps [(lane, arc)] from start to goal: arc is None (first), a Link, 'left' or 'right'.

    Dijkstra over the lane graph; a lane's cost is the distance to its end.  The goal is
    a virtual node so that a goal behind the start on the same lane is reached by a loop.
    """
    graph = _lane_graph(world)
    goal_lane = goal.via_link.from_lane if goal.via_link else goal.lane
    tail = [(goal.lane, goal.via_link)] if goal.via_link else []
    if start.lane == goal_lane and (goal.via_link or goal.s_m >= start.s_m - 1e-6):
        return [(start.lane, None)] + tail
    dist = {start.lane: _lane_len(world, start.lane) - start.s_m}
    prev: dict[str, tuple[str, object]] = {}
    heap = [(dist[start.lane], start.lane)]
    best, best_arc = math.inf, None
    while heap:
        d, lane = heapq.heappop(heap)
        if d > dist.get(lane, math.inf):
            continue
        if d >= best:
            break
        for cost, nxt, arc in graph.get(lane, ()):
            nd = d + cost
            if nxt == goal_lane and nd < best:
                best, best_arc = nd, (lane, arc)
            if nd < dist.get(nxt, math.inf) - 1e-9:
                dist[nxt] = nd
                prev[nxt] = (lane, arc)
                heapq.heappush(heap, (nd, nxt))
    if best_arc is None:
        raise RouteError(route.source, f"route {route.route_id}: no drivable path from key point {k - 1} "
                                       f"to key point {k}")
    steps = [(goal_lane, best_arc[1])]
    lane = best_arc[0]
    while lane != start.lane:
        p, arc = prev[lane]
        steps.append((lane, arc))
        lane = p
    steps.append((start.lane, None))
    steps.reverse()
    return steps + tail


# -- key points ---------------------------------------------------------------------------
def _anchor(world: WorldMap, route: RouteSpec, k: int) -> _Anchor:
    p = route.keypoints[k]
    near = world.drivable_lanes_near(p[:2], float(p[2]), KEYPOINT_MAX_DIST_M) or \
        world.drivable_lanes_near(p[:2], None, KEYPOINT_MAX_DIST_M)
    if not near:
        raise RouteError(route.source, f"route {route.route_id}: key point {k} ({p[0]:.1f}, {p[1]:.1f}) "
                                       f"is farther than {KEYPOINT_MAX_DIST_M:g} m from any drivable lane")
    lane_id = near[0][0]
    s = float(shapely.LineString(world.lanes[lane_id].shape[:, :2]).project(shapely.Point(p[0], p[1])))
    if world.lanes[lane_id].function == "internal":
        link = world.link_of_via[lane_id]
        return _Anchor(link.to_lane, 0.0, link)
    return _Anchor(lane_id, s)


def _pieces(world: WorldMap, route: RouteSpec) -> list[_Piece]:
    anchors = [_anchor(world, route, k) for k in range(len(route.keypoints))]
    pieces: list[_Piece] = []
    pos = anchors[0].s_m
    for k in range(1, len(anchors)):
        steps = _shortest(world, _Anchor(anchors[k - 1].lane, pos), anchors[k], route, k)
        for i, (lane, arc) in enumerate(steps):
            if isinstance(arc, Link):
                option = _DIRECTION_OPTION.get(arc.direction, RoadOption.STRAIGHT)
                for via in arc.via_lanes:
                    pieces.append(_Piece(via, 0.0, _lane_len(world, via), option, arc))
                pos = 0.0
            elif arc in ("left", "right"):
                pieces.append(_Piece(lane, pos, pos, RoadOption.CHANGELANELEFT if arc == "left"
                                     else RoadOption.CHANGELANERIGHT))
            end = anchors[k].s_m if i == len(steps) - 1 else _lane_len(world, lane)
            if i + 1 < len(steps) and steps[i + 1][1] in ("left", "right"):
                end = _lane_change_at(world, lane, pos, steps, i, anchors[k])
            pieces.append(_Piece(lane, pos, max(pos, end), RoadOption.LANEFOLLOW))
            pos = max(pos, end)
    return pieces


def _lane_change_at(world: WorldMap, lane: str, pos: float, steps, i: int, goal: _Anchor) -> float:
    """Where to start a lane change on ``lane``: halfway through the usable stretch of the edge."""
    end = goal.s_m if i + 2 >= len(steps) else _lane_len(world, lane)
    usable = max(0.0, end - pos - LANE_CHANGE_LENGTH_M)
    return pos + 0.5 * usable


# -- densification ------------------------------------------------------------------------
def _densify(world: WorldMap, pieces: list[_Piece]):
    pts, lanes, opts, links = [], [], [], []
    i = 0
    while i < len(pieces):
        pc = pieces[i]
        if pc.option in (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT):
            nxt = pieces[i + 1]
            seg_len = min(LANE_CHANGE_LENGTH_M, max(0.0, nxt.s1 - nxt.s0))
            n = max(2, int(round(seg_len / HOP_M)) + 1)
            s = np.linspace(nxt.s0, nxt.s0 + seg_len, n)
            a, b = _sample(world, pieces[i - 1].lane, s), _sample(world, nxt.lane, s)
            w = (3 - 2 * np.linspace(0, 1, n)) * np.linspace(0, 1, n) ** 2  # smoothstep
            pts.append(a + (b - a) * w[:, None])
            lanes += [nxt.lane] * n
            opts += [int(pc.option)] * n
            links += [None] * n
            pieces = pieces[:i + 1] + [_Piece(nxt.lane, nxt.s0 + seg_len, nxt.s1, nxt.option)] + pieces[i + 2:]
            i += 1
            continue
        length = pc.s1 - pc.s0
        if length > 1e-6:
            n = max(2, int(math.ceil(length / HOP_M)) + 1)
            pts.append(_sample(world, pc.lane, np.linspace(pc.s0, pc.s1, n)))
            lanes += [pc.lane] * n
            opts += [int(pc.option)] * n
            links += [pc.link] * n
        i += 1
    xyz = np.concatenate(pts) if pts else np.zeros((0, 3))
    keep = np.concatenate([[True], np.linalg.norm(np.diff(xyz, axis=0), axis=1) > 0.05]) if len(xyz) else []
    idx = np.flatnonzero(keep)
    return xyz[idx], tuple(lanes[j] for j in idx), np.array([opts[j] for j in idx], np.int8), \
        [links[j] for j in idx]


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
    xyz, lane_ids, options, point_links = _densify(world, _pieces(world, route))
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
                     links=tuple(links), link_start_index=np.array(starts, dtype=np.int64), sparse=sparse)
