"""A small builder for SUMO plain-XML networks (nodes, edges, connections, types).

Coordinates are in the SUMO network frame: x east, y north, z up, metres.  The builder is
pure: it collects nodes and roads in memory and writes ``<town>.nod.xml``, ``.edg.xml``,
``.con.xml``, ``.typ.xml`` and a ``.netccfg`` that pins every netconvert option that matters.
Running netconvert lives in :mod:`ctxdrive_sumo.towns.sumo_tools`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

from ctxdrive_sumo.errors import ScenarioError

#: Junction types we emit (SUMO node types).
SIGNAL = "traffic_light"
PRIORITY = "priority"
PRIORITY_STOP = "priority_stop"
ALLWAY_STOP = "allway_stop"

#: netconvert options pinned for every town (written into each ``.netccfg``).
NETCONVERT_OPTIONS: dict[str, str] = {
    "offset.disable-normalization": "true",
    "default.lanewidth": "3.2",
    "default.sidewalk-width": "2.0",
    "default.crossing-width": "4.0",
    "default.junctions.radius": "7",
    "junctions.corner-detail": "5",
    "junctions.limit-turn-speed": "5.5",
    "no-turnarounds": "true",
    "crossings.guess": "true",
    "crossings.guess.speed-threshold": "13.9",
    "walkingareas": "true",
    "sidewalks.guess": "false",
    "roundabouts.guess": "true",
    "geometry.remove": "false",
    "junctions.join": "false",
    "tls.guess": "false",
    "tls.default-type": "static",
    "tls.layout": "opposites",
    "tls.cycle.time": "80",
    "tls.yellow.time": "3",
    "tls.allred.time": "1",
    "tls.left-green.time": "8",
    "tls.minor-left.max-speed": "19.44",
    "tls.crossing-min.time": "4",
    "tls.crossing-clearance.time": "5",
    "ramps.guess": "false",
    "lefthand": "false",
    "output.street-names": "true",
}


@dataclass(frozen=True)
class RoadType:
    """An edge type: lanes per direction, speed (m/s), sidewalk width (m, 0 = none)."""

    name: str
    num_lanes: int
    speed_mps: float
    priority: int
    sidewalk_width_m: float = 0.0
    disallow: str = ""
    bay_lanes: int = 0  # dedicated left-turn lanes added before signalised junctions

    def xml(self) -> str:
        attrs = [f'id="{self.name}"', f'numLanes="{self.num_lanes}"',
                 f'speed="{self.speed_mps:.2f}"', f'priority="{self.priority}"', 'width="3.20"']
        if self.disallow:
            attrs.append(f'disallow="{self.disallow}"')
        return f"    <type {' '.join(attrs)}/>"


@dataclass
class Node:
    """A network node; ``kind`` is a SUMO node type."""

    id: str
    x: float
    y: float
    z: float = 0.0
    kind: str = PRIORITY

    def xml(self) -> str:
        z = f' z="{self.z:.2f}"' if self.z else ""
        return (f'    <node id="{self.id}" x="{self.x:.2f}" y="{self.y:.2f}"{z} '
                f'type="{self.kind}"/>')


@dataclass
class Edge:
    """A one-way edge.  ``shape`` holds interior points only (x, y, z), from -> to."""

    id: str
    frm: str
    to: str
    rtype: RoadType
    num_lanes: int
    shape: list[tuple[float, float, float]] = field(default_factory=list)
    name: str = ""
    is_bay: bool = False

    def xml(self, nodes: dict[str, Node]) -> str:
        attrs = [f'id="{self.id}"', f'from="{self.frm}"', f'to="{self.to}"',
                 f'type="{self.rtype.name}"', f'numLanes="{self.num_lanes + self.has_sidewalk}"']
        if self.name:
            attrs.append(f"name={quoteattr(self.name)}")
        if self.shape:
            a, b = nodes[self.frm], nodes[self.to]
            pts = [(a.x, a.y, a.z)] + self.shape + [(b.x, b.y, b.z)]
            attrs.append('shape="' + " ".join(f"{x:.2f},{y:.2f},{z:.2f}" for x, y, z in pts) + '"')
        if not self.has_sidewalk:
            return f"    <edge {' '.join(attrs)}/>"
        width = self.rtype.sidewalk_width_m
        lanes = [f'        <lane index="0" allow="pedestrian" width="{width:.2f}"/>']
        for i in range(1, self.num_lanes + 1):
            lanes.append(f'        <lane index="{i}" disallow="pedestrian"/>')
        return f"    <edge {' '.join(attrs)}>\n" + "\n".join(lanes) + "\n    </edge>"

    @property
    def has_sidewalk(self) -> int:
        return 1 if self.rtype.sidewalk_width_m > 0 else 0


@dataclass(frozen=True)
class Connection:
    """A lane-to-lane connection; lane indices count road lanes only (sidewalk excluded)."""

    frm: str
    to: str
    from_lane: int
    to_lane: int


class NetSpec:
    """Collects nodes, one-way edges and explicit connections of one town."""

    def __init__(self, name: str, bay_length_m: float = 40.0):
        self.name = name
        self.bay_length_m = bay_length_m
        self.nodes: dict[str, Node] = {}
        self.edges: dict[str, Edge] = {}
        self.types: dict[str, RoadType] = {}
        self.connections: list[Connection] = []

    # -- building ------------------------------------------------------------------------
    def node(self, node_id: str, x: float, y: float, z: float = 0.0, kind: str = PRIORITY) -> Node:
        if node_id in self.nodes:
            raise ScenarioError(self.name, f"duplicate node {node_id}")
        self.nodes[node_id] = Node(node_id, x, y, z, kind)
        return self.nodes[node_id]

    def oneway(self, frm: str, to: str, rtype: RoadType, shape=None, name: str = "",
               num_lanes: int | None = None, edge_id: str | None = None) -> Edge:
        """Add a one-way edge ``frm -> to``; ``shape`` are interior (x, y, z) points."""
        eid = edge_id or f"{frm}_{to}"
        if eid in self.edges:
            raise ScenarioError(self.name, f"duplicate edge {eid}")
        self.types[rtype.name] = rtype
        pts = [(p[0], p[1], p[2] if len(p) > 2 else 0.0) for p in (shape or [])]
        self.edges[eid] = Edge(eid, frm, to, rtype, num_lanes or rtype.num_lanes, pts, name)
        return self.edges[eid]

    def road(self, a: str, b: str, rtype: RoadType, shape=None, name: str = "") -> None:
        """Add a two-way road between nodes ``a`` and ``b`` (right-hand traffic)."""
        pts = list(shape or [])
        self.oneway(a, b, rtype, pts, name)
        self.oneway(b, a, rtype, pts[::-1], name)

    # -- left-turn bays -------------------------------------------------------------------
    def add_left_turn_bays(self) -> None:
        """Split approaches of bay-carrying types into signalised nodes and add a left lane.

        Only straight approaches get a bay, and only where the node offers a left turn.
        """
        for edge in list(self.edges.values()):
            node = self.nodes[edge.to]
            if edge.rtype.bay_lanes == 0 or node.kind != SIGNAL or edge.shape:
                continue
            if not any(self.turn_of(edge, out) == "l" for out in self.outgoing(edge.to)):
                continue
            self._split_for_bay(edge)

    def _split_for_bay(self, edge: Edge) -> None:
        a, b = self.nodes[edge.frm], self.nodes[edge.to]
        length = math.dist((a.x, a.y), (b.x, b.y))
        if length < self.bay_length_m + 14.0:
            raise ScenarioError(self.name, f"edge {edge.id} too short ({length:.0f} m) for a bay")
        f = 1.0 - self.bay_length_m / length
        tid = f"{edge.id}_bay"
        self.node(tid, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.z + f * (b.z - a.z))
        bay = Edge(f"{edge.id}.L", tid, edge.to, edge.rtype,
                   edge.num_lanes + edge.rtype.bay_lanes, [], edge.name, True)
        edge.to = tid
        self.edges[bay.id] = bay
        for out in self.outgoing(bay.to):
            self._bay_connections(bay, out, edge.num_lanes)

    def _bay_connections(self, bay: Edge, out: Edge, through: int) -> None:
        turn = self.turn_of(bay, out)
        if turn == "r":
            self.connections.append(Connection(bay.id, out.id, 0, 0))
        elif turn == "s":
            for i in range(through):
                self.connections.append(Connection(bay.id, out.id, i, min(i, out.num_lanes - 1)))
        elif turn == "l":
            targets = list(range(out.num_lanes))[-max(1, out.num_lanes - 1):]
            lanes = [through + k for k in range(bay.rtype.bay_lanes)]
            for k, target in enumerate(targets):
                lane = lanes[min(len(lanes) - 1, k * len(lanes) // len(targets))]
                self.connections.append(Connection(bay.id, out.id, lane, target))

    # -- geometry helpers -----------------------------------------------------------------
    def outgoing(self, node_id: str) -> list[Edge]:
        return [e for e in self.edges.values() if e.frm == node_id]

    def _end_dir(self, edge: Edge, at_end: bool) -> tuple[float, float]:
        a, b = self.nodes[edge.frm], self.nodes[edge.to]
        pts = [(a.x, a.y)] + [(p[0], p[1]) for p in edge.shape] + [(b.x, b.y)]
        p, q = (pts[-2], pts[-1]) if at_end else (pts[0], pts[1])
        return q[0] - p[0], q[1] - p[1]

    def turn_of(self, inc: Edge, out: Edge) -> str:
        """'l', 'r', 's' or 't' (turnaround) for going from ``inc`` onto ``out``."""
        dx1, dy1 = self._end_dir(inc, True)
        dx2, dy2 = self._end_dir(out, False)
        ang = math.degrees(math.atan2(dx1 * dy2 - dy1 * dx2, dx1 * dx2 + dy1 * dy2))
        if abs(ang) > 150 or out.to == inc.frm:
            return "t"
        if ang > 40:
            return "l"
        if ang < -40:
            return "r"
        return "s"

    # -- output ---------------------------------------------------------------------------
    def write(self, src_dir: Path) -> Path:
        """Write the plain XML files and the ``.netccfg``; returns the ``.netccfg`` path."""
        src_dir.mkdir(parents=True, exist_ok=True)
        n = self.name
        _write(src_dir / f"{n}.nod.xml", "nodes",
               [self.nodes[k].xml() for k in sorted(self.nodes)])
        _write(src_dir / f"{n}.edg.xml", "edges",
               [self.edges[k].xml(self.nodes) for k in sorted(self.edges)])
        _write(src_dir / f"{n}.typ.xml", "types",
               [self.types[k].xml() for k in sorted(self.types)])
        _write(src_dir / f"{n}.con.xml", "connections", [self._con_xml(c) for c in
                                                         sorted(self.connections, key=_con_key)])
        cfg = src_dir / f"{n}.netccfg"
        opts = "\n".join(f'        <{k} value="{v}"/>' for k, v in NETCONVERT_OPTIONS.items())
        cfg.write_text(
            "<configuration>\n    <input>\n"
            f'        <node-files value="{n}.nod.xml"/>\n'
            f'        <edge-files value="{n}.edg.xml"/>\n'
            f'        <connection-files value="{n}.con.xml"/>\n'
            f'        <type-files value="{n}.typ.xml"/>\n'
            "    </input>\n    <processing>\n" + opts + "\n    </processing>\n"
            "    <report>\n        <no-warnings value=\"true\"/>\n    </report>\n"
            "</configuration>\n", encoding="utf-8")
        return cfg

    def _con_xml(self, c: Connection) -> str:
        off_f = self.edges[c.frm].has_sidewalk
        off_t = self.edges[c.to].has_sidewalk
        return (f'    <connection from="{c.frm}" to="{c.to}" fromLane="{c.from_lane + off_f}" '
                f'toLane="{c.to_lane + off_t}"/>')


def _con_key(c: Connection):
    return (c.frm, c.to, c.from_lane, c.to_lane)


def _write(path: Path, root: str, lines: list[str]) -> None:
    body = "\n".join(lines)
    path.write_text(f"<{root}>\n{body}\n</{root}>\n", encoding="utf-8")
