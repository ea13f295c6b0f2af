"""Drivable topology of a built network for ego-route generation (SUMO network frame, m).

Wraps a sumolib net: the edges and lanes that allow vClass ``passenger``, the connections
between them (with the internal-lane length a connection adds to the dense plan), which
nodes are decisions (an approach with two or more successors), fringe nodes, and a
nearest-lane index used to check that a key point snaps to the lane it was meant for.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import shapely
from shapely.geometry import LineString, Point

VCLASS = "passenger"


@dataclass(frozen=True)
class Conn:
    """A passenger connection: lane indices are SUMO lane indices (sidewalk = 0 if any)."""

    frm: str
    to: str
    from_lane: int
    to_lane: int
    direction: str  # SUMO: s, l, r, t, L, R
    via_length_m: float


class RoadGraph:
    """Passenger topology of one net (read with ``withInternal=True``)."""

    def __init__(self, net):
        self.net = net
        self.edges = {e.getID(): e for e in net.getEdges(withInternal=False)
                      if any(ln.allows(VCLASS) for ln in e.getLanes())}
        self.succ: dict[str, dict[str, list[Conn]]] = {eid: {} for eid in self.edges}
        for eid, edge in self.edges.items():
            for to_edge, conns in edge.getOutgoing().items():
                tid = to_edge.getID()
                if tid not in self.edges:
                    continue
                for c in conns:
                    fl, tl = c.getFromLane(), c.getToLane()
                    if not (fl.allows(VCLASS) and tl.allows(VCLASS)):
                        continue
                    self.succ[eid].setdefault(tid, []).append(Conn(
                        eid, tid, fl.getIndex(), tl.getIndex(), c.getDirection(),
                        self._via_length(c, to_edge)))
        self._lanes = [ln for e in net.getEdges(withInternal=True) for ln in e.getLanes()
                       if ln.allows(VCLASS) and e.getFunction() in ("", "internal")]
        self._lines = [LineString([(p[0], p[1]) for p in ln.getShape()]) for ln in self._lanes]
        self._tree = shapely.STRtree(self._lines)
        self._all = [ln for e in net.getEdges(withInternal=True) for ln in e.getLanes()]
        self._all_lines = [LineString([(p[0], p[1]) for p in ln.getShape()]) for ln in self._all]
        self._all_tree = shapely.STRtree(self._all_lines)

    def _via_length(self, conn, to_edge) -> float:
        total, via = 0.0, conn.getViaLaneID()
        seen = set()
        while via and via not in seen:
            seen.add(via)
            lane = self.net.getLane(via)
            total += lane.getLength()
            nxt = [c for c in lane.getOutgoing() if c.getTo() == to_edge]
            via = nxt[0].getViaLaneID() if nxt else ""
        return total

    # -- topology -------------------------------------------------------------------------
    def length(self, edge_id: str) -> float:
        return self.edges[edge_id].getLength()

    def passenger_lanes(self, edge_id: str) -> list[int]:
        return [ln.getIndex() for ln in self.edges[edge_id].getLanes() if ln.allows(VCLASS)]

    def lanes_to(self, edge_id: str, nxt: str) -> list[int]:
        return sorted({c.from_lane for c in self.succ[edge_id].get(nxt, [])})

    def conns(self, edge_id: str, nxt: str, from_lane: int) -> list[Conn]:
        return [c for c in self.succ[edge_id].get(nxt, []) if c.from_lane == from_lane]

    def direction(self, edge_id: str, nxt: str) -> str:
        dirs = {c.direction for c in self.succ[edge_id][nxt]}
        return sorted(dirs)[0].lower() if dirs else "s"

    def is_decision(self, edge_id: str) -> bool:
        """True when the node at the end of ``edge_id`` offers two or more successors."""
        return len(self.succ[edge_id]) >= 2

    def node_type(self, edge_id: str) -> str:
        return self.edges[edge_id].getToNode().getType()

    def fringe_points(self) -> list[tuple[float, float]]:
        """Nodes where passenger traffic can only enter or only leave (dead ends, borders)."""
        ins: dict[str, int] = {}
        outs: dict[str, int] = {}
        for e in self.edges.values():
            outs[e.getFromNode().getID()] = outs.get(e.getFromNode().getID(), 0) + 1
            ins[e.getToNode().getID()] = ins.get(e.getToNode().getID(), 0) + 1
        pts = []
        for node in self.net.getNodes():
            nid = node.getID()
            if not (ins.get(nid) or outs.get(nid)):
                continue
            dead = any(not self.succ[e.getID()] for e in node.getIncoming()
                       if e.getID() in self.edges)
            if not ins.get(nid) or not outs.get(nid) or dead:
                pts.append(tuple(node.getCoord()[:2]))
        return pts

    # -- geometry -------------------------------------------------------------------------
    def point(self, edge_id: str, lane: int, pos: float) -> tuple[float, float, float, float]:
        """(x, y, z, heading_rad) at SUMO lane position ``pos`` (m; SUMO scales positions
        to the lane's ``length``, which on curves differs from the 2-D shape length)."""
        ln = self.edges[edge_id].getLane(lane)
        shape = ln.getShape3D()
        geo = sum(math.dist(a[:2], b[:2]) for a, b in zip(shape, shape[1:]))
        pos = pos * geo / ln.getLength() if ln.getLength() > 0 else pos
        acc = 0.0
        for a, b in zip(shape, shape[1:]):
            seg = math.dist(a[:2], b[:2])
            if seg > 0 and acc + seg >= pos:
                f = (pos - acc) / seg
                return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]),
                        a[2] + f * (b[2] - a[2]), math.atan2(b[1] - a[1], b[0] - a[0]))
            acc += seg
        a, b = shape[-2], shape[-1]
        return b[0], b[1], b[2], math.atan2(b[1] - a[1], b[0] - a[0])

    def lane_length(self, edge_id: str, lane: int) -> float:
        return self.edges[edge_id].getLane(lane).getLength()

    def snaps_to(self, x: float, y: float, z: float, edge_id: str, lane: int) -> bool:
        """True if (x, y) snaps unambiguously (1 m margin) to the intended lane within 10 m,
        and no lane within 10 m lies more than 2 m above or below ``z``."""
        p = Point(x, y)
        best: list[tuple[float, str]] = []
        for i in self._tree.query(p.buffer(10.0), predicate="intersects"):
            best.append((self._lines[i].distance(p), self._lanes[i].getID()))
        best.sort()
        want = self.edges[edge_id].getLane(lane).getID()
        if not best or best[0][1] != want or (len(best) > 1 and best[1][0] - best[0][0] < 1.0):
            return False
        for i in self._all_tree.query(p.buffer(10.0), predicate="intersects"):
            if abs(_z_at(self._all[i].getShape3D(), self._all_lines[i].project(p)) - z) > 2.0:
                return False
        return True

    def shortest_path(self, a: str, b: str) -> list[str]:
        """Edge ids of sumolib's shortest passenger path from ``a`` to ``b`` (internal costs)."""
        path, _ = self.net.getShortestPath(self.edges[a], self.edges[b], vClass=VCLASS,
                                           withInternal=True)
        return [e.getID() for e in path if not e.getID().startswith(":")] if path else []


def _z_at(shape3d, s: float) -> float:
    """Elevation of a 3-D polyline ``s`` metres (2-D arc length) from its start."""
    acc = 0.0
    for a, b in zip(shape3d, shape3d[1:]):
        seg = math.dist(a[:2], b[:2])
        if seg > 0 and acc + seg >= s:
            return a[2] + (s - acc) / seg * (b[2] - a[2])
        acc += seg
    return shape3d[-1][2]
