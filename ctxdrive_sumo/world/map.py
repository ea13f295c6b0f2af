"""Static map geometry of a SUMO network: lanes, links, junctions, obstacles.

Everything here is read once per network with sumolib (no libsumo) and is
immutable afterwards.  Coordinates are the SUMO network frame (x east, y north,
metres); see :mod:`ctxdrive_sumo.frames`.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import shapely
import sumolib

from ctxdrive_sumo.errors import ScenarioError
from ctxdrive_sumo.paths import file_sha256

#: The vehicle class of the ego; "drivable" means "allows this class".
EGO_VCLASS = "passenger"

#: Leaderboard default GPS reference when the network has none (LB1 route_manipulation.py).
DEFAULT_LAT_REF = 42.0
DEFAULT_LON_REF = 2.0


@dataclass(frozen=True, eq=False)
class Lane:
    """One SUMO lane.

    Attributes:
        id, edge_id, index: SUMO ids; index 0 is the rightmost lane.
        function: 'normal', 'internal' (inside a junction), 'crossing' or 'walkingarea'.
        shape: (N, 3) float64 centre line (for a walking area: its outline), m.
        width_m, length_m, speed_mps: SUMO lane attributes.
        drivable: allows the ego's vehicle class.
        pedestrian_only: allows pedestrians and nothing else (a sidewalk), or is a crossing/walking area.
        junction_id: the junction an internal/crossing/walking-area lane belongs to ('' otherwise).
        allowed: the SUMO vehicle classes allowed on the lane.
    """

    id: str
    edge_id: str
    index: int
    function: str
    shape: np.ndarray
    width_m: float
    length_m: float
    speed_mps: float
    drivable: bool
    pedestrian_only: bool
    junction_id: str
    allowed: frozenset[str] = frozenset()

    @property
    def is_internal(self) -> bool:
        return self.function == "internal"


@dataclass(frozen=True)
class Link:
    """A connection from one normal lane through a junction to another.

    Attributes:
        from_lane, to_lane: normal lane ids.
        via_lanes: the internal lanes driven in between, in order (may be empty).
        direction: SUMO link direction: 's' straight, 'l'/'L' left, 'r'/'R' right, 't' turn.
        tls_id, tls_index: the controlling traffic light and its link index ('' and -1 if none).
        state: the static link state from the net ('M' major, 'm' minor, '=' equal,
            's' stop, 'w' allway stop, 'O' uncontrolled, 'o' off, ...).
        junction_id: the junction crossed.
        junction_index: the link's index in the junction's right-of-way logic (-1 if none).
    """

    from_lane: str
    to_lane: str
    via_lanes: tuple[str, ...]
    direction: str
    tls_id: str
    tls_index: int
    state: str
    junction_id: str
    junction_index: int = -1

    @property
    def is_stop(self) -> bool:
        """A stop-sign controlled link (SUMO priority_stop 's' or allway_stop 'w')."""
        return self.state in ("s", "w")


@dataclass(frozen=True, eq=False)
class Junction:
    """A SUMO junction: id, type (e.g. 'traffic_light', 'priority', 'allway_stop'), outline (N, 2), z.

    ``foes[i][j] == '1'``: links i and j (junction indices) conflict; ``response[i][j] == '1'``:
    link i must yield to link j (SUMO's <request> logic, strings re-ordered so that
    character j is link j).
    """

    id: str
    type: str
    shape: np.ndarray
    z: float
    foes: tuple[str, ...] = ()
    response: tuple[str, ...] = ()

    def conflicts(self, i: int, j: int) -> bool:
        return 0 <= i < len(self.foes) and 0 <= j < len(self.foes[i]) and self.foes[i][j] == "1"

    def must_yield(self, i: int, j: int) -> bool:
        return 0 <= i < len(self.response) and 0 <= j < len(self.response[i]) and self.response[i][j] == "1"


@dataclass(frozen=True, eq=False)
class Obstacle:
    """A solid static object from a scenario's additional file (a SUMO <poly>).

    Attributes:
        id, type: e.g. 'building', 'pole', 'tree', 'guardrail', 'traffic_light_pole', 'wall'.
        polygon: (N, 2) float64 outline, world frame, m.
        z_m: base elevation, m.  height_m: height above the base, m.
    """

    id: str
    type: str
    polygon: np.ndarray
    z_m: float
    height_m: float


@dataclass(frozen=True, eq=False)
class WorldMap:
    """Immutable static geometry of one network plus its obstacles."""

    net_path: Path
    net_sha256: str
    lanes: dict[str, Lane]
    links: tuple[Link, ...]
    junctions: dict[str, Junction]
    obstacles: tuple[Obstacle, ...]
    net_offset: tuple[float, float]
    lat_lon_ref: tuple[float, float]
    boundary: tuple[float, float, float, float]  # xmin, ymin, xmax, ymax

    # -- lookups --------------------------------------------------------------------------
    @cached_property
    def links_from(self) -> dict[str, tuple[Link, ...]]:
        """from_lane id -> its outgoing links."""
        out: dict[str, list[Link]] = {}
        for link in self.links:
            out.setdefault(link.from_lane, []).append(link)
        return {k: tuple(v) for k, v in out.items()}

    @cached_property
    def link_of_via(self) -> dict[str, Link]:
        """internal lane id -> the link it belongs to."""
        return {via: link for link in self.links for via in link.via_lanes}

    @cached_property
    def drivable_lane_ids(self) -> tuple[str, ...]:
        return tuple(lid for lid, lane in self.lanes.items() if lane.drivable)

    @cached_property
    def _drivable_index(self):
        ids = self.drivable_lane_ids
        lines = [shapely.LineString(self.lanes[i].shape[:, :2]) for i in ids]
        return shapely.STRtree(lines), lines, ids

    def nearest_drivable_lane(self, xy, z: float | None = None, max_dist_m: float = 10.0,
                              max_dz_m: float = 3.0) -> tuple[str, float] | None:
        """Nearest lane allowing the ego class to point ``xy`` (2,), world frame.

        With ``z`` given, lanes whose elevation at the closest point differs by more
        than ``max_dz_m`` are skipped (bridges over streets).  Returns (lane_id,
        distance_m) or None when no such lane lies within ``max_dist_m``.
        """
        best = self.drivable_lanes_near(xy, z, max_dist_m, max_dz_m)
        return best[0] if best else None

    def drivable_lanes_near(self, xy, z: float | None = None, radius_m: float = 10.0,
                            max_dz_m: float = 3.0) -> list[tuple[str, float]]:
        """Drivable lanes within ``radius_m`` of ``xy``, sorted by distance: [(lane_id, distance_m)]."""
        tree, lines, ids = self._drivable_index
        point = shapely.Point(float(xy[0]), float(xy[1]))
        hits = tree.query(point, predicate="dwithin", distance=radius_m)
        found = []
        for i in hits:
            d = lines[i].distance(point)
            if z is not None:
                lane_z = self.lane_z_at(ids[i], lines[i].project(point))
                if abs(lane_z - z) > max_dz_m:
                    continue
            found.append((ids[i], float(d)))
        found.sort(key=lambda t: (t[1], t[0]))
        return found

    def lane_z_at(self, lane_id: str, s_m: float) -> float:
        """Elevation of a lane's centre line at 2-D arc length ``s_m`` from its start."""
        shape = self.lanes[lane_id].shape
        seg = np.hypot(*np.diff(shape[:, :2], axis=0).T)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        return float(np.interp(s_m, cum, shape[:, 2]))

    def stop_line(self, lane_id: str) -> np.ndarray:
        """The stop line at the end of a normal lane: (2, 2) segment across the lane, world frame.

        Runs from the lane's left edge to its right edge through the last centre-line point.
        """
        lane = self.lanes[lane_id]
        p1, p0 = lane.shape[-1, :2], lane.shape[-2, :2]
        heading = math.atan2(p1[1] - p0[1], p1[0] - p0[0])
        normal = np.array([-math.sin(heading), math.cos(heading)]) * (lane.width_m / 2.0)
        return np.stack([p1 + normal, p1 - normal])

    def tls_links(self, tls_id: str) -> tuple[Link, ...]:
        return tuple(link for link in self.links if link.tls_id == tls_id)

    @cached_property
    def tls_ids(self) -> tuple[str, ...]:
        return tuple(sorted({link.tls_id for link in self.links if link.tls_id}))

    # -- GPS (Leaderboard 1.0, route_manipulation._location_to_gps) -----------------------
    def to_carla_xy(self, xy) -> np.ndarray:
        """World (SUMO) points (N, 2) -> CARLA frame: x = x_sumo - offset_x, y = -(y_sumo - offset_y)."""
        p = np.asarray(xy, dtype=np.float64)
        return np.stack([p[..., 0] - self.net_offset[0], -(p[..., 1] - self.net_offset[1])], axis=-1)

    def from_carla_xy(self, xy) -> np.ndarray:
        """CARLA-frame points (N, 2) -> world (SUMO) frame; inverse of :meth:`to_carla_xy`."""
        p = np.asarray(xy, dtype=np.float64)
        return np.stack([p[..., 0] + self.net_offset[0], -p[..., 1] + self.net_offset[1]], axis=-1)


# ------------------------------------------------------------------------------------------
def _parse_lat_lon_ref(proj: str) -> tuple[float, float]:
    """+lat_0= / +lon_0= from a proj string, as the Leaderboard reads the OpenDRIVE geoReference."""
    lat, lon = DEFAULT_LAT_REF, DEFAULT_LON_REF
    for token in proj.split():
        if token.startswith("+lat_0="):
            lat = float(token.split("=", 1)[1])
        elif token.startswith("+lon_0="):
            lon = float(token.split("=", 1)[1])
    return lat, lon


def _lane_record(lane, edge) -> Lane:
    perms = lane.getPermissions()
    function = edge.getFunction() or "normal"
    shape = np.array(lane.getShape3D(), dtype=np.float64).reshape(-1, 3)
    junction = ""
    if function != "normal":
        node = edge.getFromNode() or edge.getToNode()
        junction = node.getID() if node is not None else edge.getID()[1:].rsplit("_", 1)[0]
    return Lane(
        id=lane.getID(), edge_id=edge.getID(), index=lane.getIndex(), function=function, shape=shape,
        width_m=float(lane.getWidth()), length_m=float(lane.getLength()), speed_mps=float(lane.getSpeed()),
        drivable=EGO_VCLASS in perms and function in ("normal", "internal"),
        pedestrian_only=(perms == {"pedestrian"}) or function in ("crossing", "walkingarea"),
        junction_id=junction, allowed=frozenset(perms),
    )


def _via_chain(net, first_via: str) -> tuple[str, ...]:
    """The internal lanes of a connection, following split internal lanes (via -> via)."""
    chain = []
    lane_id = first_via
    while lane_id and lane_id not in chain:
        lane = net.getLane(lane_id)
        if lane.getEdge().getFunction() != "internal":
            break
        chain.append(lane_id)
        outs = lane.getOutgoing()
        lane_id = outs[0].getViaLaneID() if outs else ""
    return tuple(chain)


def read_obstacles(path: Path) -> list[Obstacle]:
    """Read <poly> obstacles (with 'z' and 'height' params) from a SUMO additional file."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ScenarioError(path, f"cannot read additional file: {exc}") from None
    obstacles = []
    for poly in root.iter("poly"):
        params = {p.get("key"): p.get("value") for p in poly.iter("param")}
        try:
            pts = [tuple(map(float, pair.split(",")[:2])) for pair in poly.get("shape", "").split()]
            if len(pts) < 3:
                continue
            obstacles.append(Obstacle(
                id=poly.get("id", ""), type=poly.get("type", ""), polygon=np.array(pts, dtype=np.float64),
                z_m=float(params.get("z", 0.0)), height_m=float(params.get("height", 2.0)),
            ))
        except ValueError as exc:
            raise ScenarioError(path, f"poly {poly.get('id')!r}: {exc}") from None
    return obstacles


def load_world(net_path: str | Path, additional_paths: tuple[Path, ...] = ()) -> WorldMap:
    """Read a SUMO network (and obstacle polygons from additional files) into a WorldMap."""
    net_path = Path(net_path)
    if not net_path.is_file():
        raise ScenarioError(net_path, "network file not found")
    try:
        net = sumolib.net.readNet(str(net_path), withInternal=True, withPedestrianConnections=True)
    except Exception as exc:  # sumolib raises bare exceptions on malformed XML
        raise ScenarioError(net_path, f"cannot read network: {exc}") from None

    lanes: dict[str, Lane] = {}
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            lanes[lane.getID()] = _lane_record(lane, edge)

    links = []
    for edge in net.getEdges(withInternal=False):
        for conns in edge.getOutgoing().values():
            for c in conns:
                from_lane, to_lane = c.getFromLane(), c.getToLane()
                if from_lane.getEdge().getFunction() or to_lane.getEdge().getFunction():
                    continue
                links.append(Link(
                    from_lane=from_lane.getID(), to_lane=to_lane.getID(),
                    via_lanes=_via_chain(net, c.getViaLaneID()), direction=c.getDirection(),
                    tls_id=c.getTLSID() or "", tls_index=int(c.getTLLinkIndex()), state=c.getState(),
                    junction_id=edge.getToNode().getID(), junction_index=int(c.getJunctionIndex()),
                ))

    junctions = {}
    for node in net.getNodes():
        shape = np.array(node.getShape(), dtype=np.float64).reshape(-1, 2)
        n = max(node._foes) + 1 if node._foes else 0  # sumolib keeps <request> bits here, bit j last-first
        foes = tuple(node._foes.get(i, "")[::-1] for i in range(n))
        response = tuple(node._prohibits.get(i, "")[::-1] for i in range(n))
        junctions[node.getID()] = Junction(node.getID(), node.getType(), shape, float(node.getCoord3D()[2]),
                                           foes, response)

    obstacles: list[Obstacle] = []
    for add in additional_paths:
        obstacles.extend(read_obstacles(Path(add)))

    loc = net._location  # sumolib keeps the <location> attributes here
    offset = tuple(float(v) for v in loc.get("netOffset", "0,0").split(","))
    bbox = net.getBoundary()
    return WorldMap(
        net_path=net_path, net_sha256=file_sha256(net_path), lanes=lanes, links=tuple(links),
        junctions=junctions, obstacles=tuple(obstacles), net_offset=(offset[0], offset[1]),
        lat_lon_ref=_parse_lat_lon_ref(loc.get("projParameter", "")),
        boundary=(float(bbox[0]), float(bbox[1]), float(bbox[2]), float(bbox[3])),
    )
