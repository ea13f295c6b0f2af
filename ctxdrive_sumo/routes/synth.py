"""Dense Leaderboard-style route files made from a network (for tests and benchmarks).

The Leaderboard's public route files (Town05 Long, Longest6) place a key point every
20-30 m along the driven lanes, many of them inside junctions, some pairs at the same
place.  :func:`dense_routes` makes such routes on any network: a seeded walk over the
lane graph (junction links chosen at random, no U-turns, now and then a lane change on a
long multi-lane road), sampled every 20-30 m, with a key point in the middle of every junction crossed and a duplicate key point now and then.

All coordinates: world frame (SUMO network x/y/z, metres); :func:`write_carla_routes`
writes them in the CARLA frame, as the Leaderboard's files are.
"""

from __future__ import annotations

import numpy as np

from ctxdrive_sumo.routes.plan import RouteSpec
from ctxdrive_sumo.routes.search import (
    LEFT,
    LINK,
    RIGHT,
    VIA,
    lane_graph,
    lane_len,
    project,
    sample,
)
from ctxdrive_sumo.routes.xml import write_routes
from ctxdrive_sumo.world.map import WorldMap


def _walk(world: WorldMap, rng: np.random.Generator, length_m: float,
          change_p: float) -> list[tuple[str, float, float]] | None:
    """Stretches (lane, s0, s1) of a random walk of about ``length_m`` (normal and internal lanes,
    in driving order); on a long lane with a neighbour, a lane change halfway with ``change_p``."""
    graph = lane_graph(world)
    starts = [lid for lid, lane in world.lanes.items()
              if lid in graph and lane.function == "normal" and lane.length_m > 30.0]
    lane = starts[int(rng.integers(len(starts)))]
    out, total = [], 0.0
    while True:
        ln = lane_len(world, lane)
        sides = [nxt for _, nxt, kind in graph[lane] if kind in (LEFT, RIGHT)]
        if sides and ln > 80.0 and rng.random() < change_p:
            other = sides[int(rng.integers(len(sides)))]
            out.append((lane, 0.0, 0.4 * ln))
            mid = sample(world, lane, np.array([0.6 * ln]))[0]
            lane, s0 = other, project(world, other, mid)
        else:
            s0 = 0.0
        out.append((lane, s0, lane_len(world, lane)))
        total += ln
        links = [nxt for _, nxt, kind in graph[lane] if kind == LINK
                 and world.link_of_via.get(nxt) is not None and world.link_of_via[nxt].direction not in ("t", "T")]
        if total >= length_m or not links:
            return out if total >= 0.5 * length_m else None
        lane = links[int(rng.integers(len(links)))]
        while world.lanes[lane].function == "internal":
            out.append((lane, 0.0, lane_len(world, lane)))
            lane = next(nxt for _, nxt, kind in graph[lane] if kind == VIA)


def _keypoints(world: WorldMap, stretches, rng: np.random.Generator, length_m: float) -> np.ndarray:
    """Key points every 20-30 m along the walk, one inside every junction, some duplicated."""
    pieces, mids, pos = [], [], 0.0
    for lane, s0, s1 in stretches:
        pts = sample(world, lane, np.linspace(s0, s1, max(2, int((s1 - s0) / 0.5) + 1)))
        if world.lanes[lane].function == "internal":
            mids.append(pos + 0.5 * (s1 - s0))
        pieces.append(pts)
        pos += s1 - s0
    shape = np.concatenate(pieces)
    step = np.linalg.norm(np.diff(shape[:, :2], axis=0), axis=1)
    shape = shape[np.concatenate([[True], step > 1e-6])]
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(shape[:, :2], axis=0), axis=1))])
    end = min(length_m, cum[-1] - 5.0)
    s, ss = 5.0, []
    while s < end:
        ss.append(s)
        s += float(rng.uniform(20.0, 30.0))
    ss = sorted(ss + [m for m in mids if ss[0] < m < ss[-1]])
    ss = sorted(ss + [s for s in ss if rng.random() < 0.08])
    return np.stack([np.interp(ss, cum, shape[:, k]) for k in range(3)], axis=-1)


def dense_routes(world: WorldMap, town: str, n_routes: int, length_m: float = 1000.0,
                 seed: int = 0, change_p: float = 0.3) -> list[RouteSpec]:
    """``n_routes`` dense routes of about ``length_m`` each (key points in the world frame)."""
    rng = np.random.default_rng(seed)
    out: list[RouteSpec] = []
    while len(out) < n_routes:
        stretches = _walk(world, rng, length_m, change_p)
        if stretches is None:
            continue
        out.append(RouteSpec(str(len(out)), town, _keypoints(world, stretches, rng, length_m)))
    return out


def write_carla_routes(path, world: WorldMap, routes: list[RouteSpec]) -> None:
    """Write ``routes`` (world frame) as a Leaderboard route file in the CARLA frame."""
    carla = [RouteSpec(r.route_id, r.town, np.column_stack([world.to_carla_xy(r.keypoints[:, :2]),
                                                            r.keypoints[:, 2]]), str(path)) for r in routes]
    write_routes(path, carla)
