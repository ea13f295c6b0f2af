"""Road classes shared by the towns and a helper that lays out (partial) street grids.

Speeds are in m/s: side streets 30 km/h, town streets 40 km/h, arterials and boulevards
50 km/h, ramps 50 km/h, the elevated road 65 km/h, highways 80 km/h.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

from ctxdrive_sumo.towns.netspec import (ALLWAY_STOP, PRIORITY, PRIORITY_STOP, SIGNAL,
                                         NetSpec, RoadType)

NO_WALK = "pedestrian bicycle"
SIDE = RoadType("side", 1, 30 / 3.6, 2, sidewalk_width_m=2.0)
STREET = RoadType("street", 1, 40 / 3.6, 2, sidewalk_width_m=2.0)
ARTERIAL = RoadType("arterial", 2, 50 / 3.6, 4, sidewalk_width_m=2.5, bay_lanes=1)
BOULEVARD = RoadType("boulevard", 3, 50 / 3.6, 5, sidewalk_width_m=3.0, bay_lanes=1)
RING = RoadType("roundabout", 1, 30 / 3.6, 6, sidewalk_width_m=2.0)
RAMP = RoadType("ramp", 2, 50 / 3.6, 3, disallow=NO_WALK)
ELEVATED = RoadType("elevated", 2, 65 / 3.6, 3, disallow=NO_WALK)
HIGHWAY = RoadType("highway", 2, 80 / 3.6, 7, disallow=NO_WALK)
HW_RAMP = RoadType("highway_ramp", 1, 50 / 3.6, 2, disallow=NO_WALK)
OVERPASS = RoadType("overpass", 2, 50 / 3.6, 3, disallow=NO_WALK)

MAJOR_PRIORITY = 4  # types at or above this priority are "major" roads


def grid(spec: NetSpec, xs: list[float], ys: list[float],
         col_type: Callable[[int], RoadType | None], row_type: Callable[[int], RoadType | None],
         skip: Iterable[tuple[tuple[int, int], tuple[int, int]]] = (), prefix: str = "J",
         ) -> dict[tuple[int, int], str]:
    """Add nodes at (xs[i], ys[j]) and two-way roads along grid lines.

    ``col_type(i)`` is the road type along x = xs[i] (None: no road), ``row_type(j)`` along
    y = ys[j].  ``skip`` lists grid segments ((i, j), (i2, j2)) to leave out (for T-junctions).
    Returns the node id of every grid point that has a road.
    """
    skipped = {frozenset(s) for s in skip}
    segs: list[tuple[tuple[int, int], tuple[int, int], RoadType]] = []
    for i, x in enumerate(xs):
        t = col_type(i)
        if t is not None:
            segs += [((i, j), (i, j + 1), t) for j in range(len(ys) - 1)]
    for j, y in enumerate(ys):
        t = row_type(j)
        if t is not None:
            segs += [((i, j), (i + 1, j), t) for i in range(len(xs) - 1)]
    segs = [s for s in segs if frozenset(s[:2]) not in skipped]
    ids: dict[tuple[int, int], str] = {}
    for a, b, _ in segs:
        for ij in (a, b):
            if ij not in ids:
                ids[ij] = f"{prefix}{ij[0]}_{ij[1]}"
                spec.node(ids[ij], xs[ij[0]], ys[ij[1]])
    for a, b, t in segs:
        spec.road(ids[a], ids[b], t)
    return ids


def assign_junction_types(spec: NetSpec, overrides: dict[str, str] | None = None) -> None:
    """Default control: major roads signalised, minor 4-ways all-way stop, minor stems stop.

    A node with <= 2 neighbours is ``priority``.  A 4-way of minor roads gets ``allway_stop``;
    a T whose stem is minor and whose through road is major gets ``priority_stop``; anything
    else with a major road gets ``traffic_light``.  ``overrides`` maps node id -> type.
    """
    overrides = overrides or {}
    for node in spec.nodes.values():
        if node.id in overrides:
            node.kind = overrides[node.id]
            continue
        incident = [e for e in spec.edges.values() if e.to == node.id]
        neighbours = {e.frm for e in incident}
        if len(neighbours) <= 2:
            node.kind = PRIORITY
            continue
        majors = sum(e.rtype.priority >= MAJOR_PRIORITY for e in incident)
        if majors == 0:
            node.kind = ALLWAY_STOP if len(neighbours) >= 4 else PRIORITY_STOP
        elif len(neighbours) == 3 and majors == 2:
            node.kind = PRIORITY_STOP
        else:
            node.kind = SIGNAL


def arc(cx: float, cy: float, r: float, a0_deg: float, a1_deg: float, step_deg: float = 10.0,
        z0: float = 0.0, z1: float = 0.0) -> list[tuple[float, float, float]]:
    """Interior points of a circular arc from angle a0 to a1 (degrees, counter-clockwise
    from east when a1 > a0), with z interpolated linearly from z0 to z1."""
    n = max(2, int(abs(a1_deg - a0_deg) / step_deg) + 1)
    pts = []
    for k in range(1, n):
        f = k / n
        a = math.radians(a0_deg + f * (a1_deg - a0_deg))
        pts.append((cx + r * math.cos(a), cy + r * math.sin(a), z0 + f * (z1 - z0)))
    return pts


def set_shape(spec: NetSpec, a: str, b: str, interior: list[tuple[float, float, float]]) -> None:
    """Give the two-way road a-b a curved shape (interior points from a to b)."""
    spec.edges[f"{a}_{b}"].shape = list(interior)
    spec.edges[f"{b}_{a}"].shape = list(interior[::-1])
