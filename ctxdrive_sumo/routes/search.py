"""Key points -> a chain of lane positions and the lane-graph paths joining them.

Like CARLA's global route planner on the Leaderboard's dense key points, the search
never loops between key points that lie on the same lane at (almost) the same place:

- every key point has a few *candidate* positions (drivable lanes, normal or junction
  internal, within a couple of metres of the nearest one), each scored by its distance
  to the key point and by how well the lane's direction matches the route's heading there;
- consecutive candidates are joined by the shortest path on a graph of lanes (junction
  connections through their internal lanes, lane changes between neighbouring lanes of
  one edge); a candidate at most ``REACHED_BACK_M`` behind the previous one on the same
  lane counts as reached (no loop around the block);
- one Viterbi pass picks the chain of candidates with the least total cost, so a key point
  inside a junction takes the connection that continues toward the next key point.

All coordinates: world frame (SUMO network x/y/z, metres); ``s`` is 2-D arc length along
a lane's centre line from its start.
"""

from __future__ import annotations

import heapq
import itertools
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import shapely

from ctxdrive_sumo.errors import RouteError
from ctxdrive_sumo.routes.plan import RouteSpec
from ctxdrive_sumo.world.map import WorldMap

KEYPOINT_MAX_DIST_M = 10.0
CANDIDATE_SPREAD_M = 2.0  # candidates: lanes at most this much farther than the nearest one
REACHED_BACK_M = 5.0  # a key point this far behind on the same lane counts as reached
LANE_CHANGE_COST_M = 15.0  # a lane change costs like this many metres of driving
SHORT_LANE_M = 20.0  # a lane change on a lane shorter than this (CARLA's road pieces) ...
SHORT_LANE_CHANGE_COST_M = 100.0  # ... costs this much more, so it happens where there is room
OFFSET_COST = 4.0  # metres of path per metre of distance between a key point and its lane
HEADING_COST_M = 20.0  # cost of a lane at right angles to the route's heading
HEADING_NEIGHBOUR_M = 60.0  # heading from neighbouring key points closer than this
SEARCH_SLACK_M = 300.0  # search this much beyond the nearest goal (plus 3x the straight distance)

#: arc kinds of the lane graph: enter a junction connection, continue inside it, change lanes
LINK, VIA, LEFT, RIGHT = "link", "via", "left", "right"


@dataclass(frozen=True)
class Position:
    """A position on a drivable lane (normal or internal): lane id and 2-D arc length s (m)."""

    lane: str
    s_m: float


@dataclass(frozen=True)
class _Candidate:
    pos: Position
    cost: float  # offset and heading cost of resolving the key point here


# -- lane geometry ------------------------------------------------------------------------
@lru_cache(maxsize=4)
def lane_cums(world: WorldMap) -> dict[str, np.ndarray]:
    """lane id -> cumulative 2-D arc length of its centre line (computed once per map)."""
    return {lid: np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(lane.shape[:, :2], axis=0).T))])
            for lid, lane in world.lanes.items()}


@lru_cache(maxsize=4)
def _lines(world: WorldMap) -> dict[str, shapely.LineString]:
    return {lid: shapely.LineString(lane.shape[:, :2]) for lid, lane in world.lanes.items()}


def lane_len(world: WorldMap, lane_id: str) -> float:
    return float(lane_cums(world)[lane_id][-1])


def project(world: WorldMap, lane_id: str, xy) -> float:
    """2-D arc length on ``lane_id`` of the point of its centre line nearest ``xy`` (world frame)."""
    return float(_lines(world)[lane_id].project(shapely.Point(float(xy[0]), float(xy[1]))))


def sample(world: WorldMap, lane_id: str, s: np.ndarray) -> np.ndarray:
    """Points (M, 3) at 2-D arc lengths ``s`` along a lane's centre line."""
    shape = world.lanes[lane_id].shape
    cum = lane_cums(world)[lane_id]
    return np.stack([np.interp(s, cum, shape[:, k]) for k in range(3)], axis=-1)


def _lane_heading(world: WorldMap, lane_id: str, s: float) -> float:
    a, b = sample(world, lane_id, np.array([max(0.0, s - 1.0), s + 1.0]))
    return math.atan2(b[1] - a[1], b[0] - a[0])


# -- the lane graph -----------------------------------------------------------------------
@lru_cache(maxsize=4)
def lane_graph(world: WorldMap) -> dict[str, list[tuple[float, str, str]]]:
    """lane -> [(cost_m, next_lane, kind)] over drivable lanes; kind is LINK, VIA, LEFT or RIGHT.

    Costs are the length of the next lane (so a lane's distance is measured to its end);
    a lane change costs ``LANE_CHANGE_COST_M``, more on a lane too short to blend it.
    """
    drivable = {lid for lid, lane in world.lanes.items() if lane.drivable}
    graph: dict[str, list] = {lid: [] for lid in drivable if world.lanes[lid].function in ("normal", "internal")}
    for link in world.links:
        chain = (*link.via_lanes, link.to_lane)
        if link.from_lane not in graph or not all(v in graph for v in chain):
            continue
        graph[link.from_lane].append((lane_len(world, chain[0]), chain[0], LINK))
        for a, b in itertools.pairwise(chain):
            if all(nxt != b for _, nxt, _ in graph[a]):
                graph[a].append((lane_len(world, b), b, VIA))
    by_edge: dict[str, dict[int, str]] = {}
    for lid in graph:
        lane = world.lanes[lid]
        if lane.function == "normal":
            by_edge.setdefault(lane.edge_id, {})[lane.index] = lid
    for lanes in by_edge.values():
        for idx, lid in lanes.items():
            for other, side in ((idx + 1, LEFT), (idx - 1, RIGHT)):
                if other in lanes:
                    short = min(lane_len(world, lid), lane_len(world, lanes[other])) < SHORT_LANE_M
                    cost = LANE_CHANGE_COST_M + (SHORT_LANE_CHANGE_COST_M if short else 0.0)
                    graph[lid].append((cost, lanes[other], side))
    return graph


def shortest_paths(world: WorldMap, start: Position, goals: list[Position]) -> list[tuple[float, list] | None]:
    """Shortest path from ``start`` to each goal: (length_m, steps) or None when unreachable.

    ``steps`` is [(lane, kind)] from the start lane (kind None) to the goal lane.  A goal on the
    start lane not more than ``REACHED_BACK_M`` behind it is reached at once (length 0 or more);
    one farther behind needs a loop.  The search stops ``SEARCH_SLACK_M`` plus three straight
    distances beyond the nearest goal found.
    """
    graph = lane_graph(world)
    out: list = [None] * len(goals)
    by_lane: dict[str, list[int]] = {}
    for i, g in enumerate(goals):
        if g.lane == start.lane and g.s_m >= start.s_m - REACHED_BACK_M:
            out[i] = (max(0.0, g.s_m - start.s_m), [(start.lane, None)])
        else:
            by_lane.setdefault(g.lane, []).append(i)
    if not by_lane:
        return out
    p0 = sample(world, start.lane, np.array([start.s_m]))[0]
    straight = max(float(np.hypot(*(sample(world, g.lane, np.array([g.s_m]))[0] - p0)[:2])) for g in goals)
    dist = {start.lane: lane_len(world, start.lane) - start.s_m}
    entry = {start.lane: start.s_m}  # where each lane was entered (a lane change keeps the place)
    prev: dict[str, tuple[str, str]] = {}
    heap = [(dist[start.lane], start.lane)]
    found: dict[int, tuple[float, str, str]] = {}
    limit = math.inf
    while heap:
        d, lane = heapq.heappop(heap)
        if d > dist.get(lane, math.inf) or d > limit:
            continue
        for cost, nxt, kind in graph.get(lane, ()):
            nd = d + cost
            for i in by_lane.get(nxt, ()):
                if kind in (LEFT, RIGHT) and goals[i].s_m < entry[lane] - REACHED_BACK_M:
                    continue  # behind where a lane change can reach it: a loop, found otherwise
                total = nd - lane_len(world, nxt) + goals[i].s_m
                if i not in found or total < found[i][0]:
                    found[i] = (max(total, 0.0), lane, kind)
                    limit = min(limit, found[i][0] + 3.0 * straight + SEARCH_SLACK_M)
            if nd < dist.get(nxt, math.inf) - 1e-9:
                dist[nxt] = nd
                entry[nxt] = entry[lane] if kind in (LEFT, RIGHT) else 0.0
                prev[nxt] = (lane, kind)
                heapq.heappush(heap, (nd, nxt))
        if len(found) == sum(len(v) for v in by_lane.values()) and d > max(f[0] for f in found.values()):
            break
    for i, (total, lane, kind) in found.items():
        steps = [(goals[i].lane, kind)]
        while lane != start.lane:
            p, k = prev[lane]
            steps.append((lane, k))
            lane = p
        steps.append((start.lane, None))
        out[i] = (total, steps[::-1])
    return out


# -- key points ---------------------------------------------------------------------------
def _route_heading(points: np.ndarray, k: int) -> float | None:
    """The route's heading at key point k from its nearest distinct neighbours (None if far)."""
    p = points[k, :2]
    before = [q for q in points[:k, :2][::-1] if 1.0 < np.hypot(*(q - p)) < HEADING_NEIGHBOUR_M][:1]
    after = [q for q in points[k + 1:, :2] if 1.0 < np.hypot(*(q - p)) < HEADING_NEIGHBOUR_M][:1]
    if not before and not after:
        return None
    a = before[0] if before else p
    b = after[0] if after else p
    return math.atan2(b[1] - a[1], b[0] - a[0])


def candidates(world: WorldMap, route: RouteSpec, k: int) -> list[_Candidate]:
    """Where key point k may lie: the nearest lanes, scored by offset and heading mismatch."""
    p = route.keypoints[k]
    near = world.drivable_lanes_near(p[:2], float(p[2]), KEYPOINT_MAX_DIST_M) or \
        world.drivable_lanes_near(p[:2], None, KEYPOINT_MAX_DIST_M)
    if not near:
        raise RouteError(route.source, f"route {route.route_id}: key point {k} ({p[0]:.1f}, {p[1]:.1f}) "
                                       f"is farther than {KEYPOINT_MAX_DIST_M:g} m from any drivable lane")
    heading = _route_heading(route.keypoints, k)
    graph = lane_graph(world)
    out = []
    for lane_id, d in near:
        if d > near[0][1] + CANDIDATE_SPREAD_M or lane_id not in graph:
            continue
        s = project(world, lane_id, p)
        cost = OFFSET_COST * d
        if heading is not None:
            cos = math.cos(_lane_heading(world, lane_id, s) - heading)
            if cos < -0.2:
                continue  # the opposite direction
            cost += HEADING_COST_M * (1.0 - cos)
        out.append(_Candidate(Position(lane_id, s), cost))
    return out or [_Candidate(Position(near[0][0], project(world, near[0][0], p)), 0.0)]


def resolve(world: WorldMap, route: RouteSpec) -> tuple[list[Position], list[list]]:
    """The chosen position of every key point and the steps joining each to the next.

    Returns (positions (K,), steps (K - 1,)); raises RouteError naming the key point that
    cannot be reached from the one before it.
    """
    cands = [candidates(world, route, k) for k in range(len(route.keypoints))]
    cands[0] = [_exit_if_internal(world, c) for c in cands[0]]
    cands[-1] = [_exit_if_internal(world, c) for c in cands[-1]]
    cost = [c.cost for c in cands[0]]
    back: list[list[tuple[int, list]]] = []
    for k in range(1, len(cands)):
        best = [(math.inf, -1, None)] * len(cands[k])
        for i, c in enumerate(cands[k - 1]):
            if math.isinf(cost[i]):
                continue
            for j, res in enumerate(shortest_paths(world, c.pos, [g.pos for g in cands[k]])):
                if res is not None and cost[i] + res[0] < best[j][0]:
                    best[j] = (cost[i] + res[0], i, res[1])
        if all(b[1] < 0 for b in best):
            raise RouteError(route.source, f"route {route.route_id}: no drivable path from key point {k - 1} "
                                           f"to key point {k}")
        cost = [b[0] + c.cost for b, c in zip(best, cands[k])]
        back.append([(b[1], b[2]) for b in best])
    j = int(np.argmin(cost))
    positions, steps = [cands[-1][j].pos], []
    for k in range(len(cands) - 1, 0, -1):
        i, st = back[k - 1][j]
        steps.append(st)
        j = i
        positions.append(cands[k - 1][j].pos)
    return positions[::-1], steps[::-1]


def _exit_if_internal(world: WorldMap, c: _Candidate) -> _Candidate:
    """A route's first or last key point inside a junction lies at the start of the exit lane."""
    if world.lanes[c.pos.lane].function != "internal":
        return c
    return _Candidate(Position(world.link_of_via[c.pos.lane].to_lane, 0.0), c.cost)
