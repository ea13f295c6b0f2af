"""Static layout (solid obstacles) of a town as a SUMO additional file of ``<poly>`` elements.

Every polygon is closed, in the SUMO network frame (metres), has a ``type`` in
:data:`OBSTACLE_TYPES` and two params: ``z`` (base elevation, m) and ``height`` (m).
Buildings fill the blocks behind a setback from the road footprint; trees and street lamps
(``pole``) stand along the outer edge of the sidewalks; ``traffic_light_pole`` at the
right-hand corner of each signalised approach; ``guardrail`` along elevated roads at the
deck height; ``wall`` as a median barrier on highways.  Nothing overlaps any lane,
sidewalk, crossing, walking area or junction in 2-D (guardrails leave a gap where a deck
passes over a street, so a 2-D collision check on the ground never hits them).
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from pathlib import Path

import shapely
import shapely.ops
from shapely.geometry import LineString, Point, Polygon, box

from ctxdrive_sumo.towns.footprint import LaneGeom, lane_geoms, road_union

OBSTACLE_TYPES = ("building", "pole", "tree", "guardrail", "traffic_light_pole", "wall")
_STYLE = {  # type: (layer, colour)
    "building": (1, "176,164,148"), "wall": (2, "150,150,150"), "tree": (3, "46,125,50"),
    "pole": (4, "90,90,100"), "guardrail": (5, "210,210,215"),
    "traffic_light_pole": (6, "50,50,50"),
}


@dataclass(frozen=True)
class ObstacleStyle:
    """Per-town look: lot size and building heights (m), spacing of trees and lamps (m)."""

    lot_m: float = 24.0
    height_min_m: float = 8.0
    height_max_m: float = 30.0
    setback_m: float = 4.0
    tree_spacing_m: float = 14.0
    lamp_spacing_m: float = 32.0
    elevated_types: tuple[str, ...] = ("elevated", "ramp", "overpass")
    wall_edge_prefix: str = ""  # edges (leftmost lane) that carry a median wall


@dataclass(frozen=True)
class Obstacle:
    kind: str
    polygon: Polygon
    z_m: float
    height_m: float


def generate(net, style: ObstacleStyle, seed: int) -> list[Obstacle]:
    """All obstacles of the town; ``net`` is a sumolib net read with ``withInternal=True``."""
    rng = random.Random(seed)
    geoms = lane_geoms(net)
    roads = road_union(net, geoms)
    shapely.prepare(roads)
    (xmin, ymin), (xmax, ymax) = net.getBBoxXY()
    out = _buildings(roads, box(xmin - 35, ymin - 35, xmax + 35, ymax + 35), style, rng)
    solid = [o.polygon for o in out]
    out += _guardrails(net, geoms, roads, style)
    out += _median_walls(geoms, roads, style)
    out += _tl_poles(net, roads, solid)
    out += _furniture(geoms, roads, solid + [o.polygon for o in out], style)
    return out


def _buildings(roads, outer: Polygon, style: ObstacleStyle, rng: random.Random) -> list[Obstacle]:
    free = outer.difference(roads.buffer(style.setback_m, join_style="mitre"))
    free = free.buffer(-2.0).buffer(2.0, join_style="mitre")
    blocks = sorted(getattr(free, "geoms", [free]),
                    key=lambda g: (round(g.bounds[0]), round(g.bounds[1])))
    out = []
    lot = style.lot_m
    for block in blocks:
        if block.area < 150:
            continue
        bx0, by0, bx1, by1 = block.bounds
        for i in range(int(math.ceil((bx1 - bx0) / lot))):
            for j in range(int(math.ceil((by1 - by0) / lot))):
                cell = box(bx0 + i * lot, by0 + j * lot, bx0 + (i + 1) * lot, by0 + (j + 1) * lot)
                if block.exterior.distance(cell.centroid) > 1.3 * lot and block.contains(cell):
                    continue  # courtyard
                part = cell.intersection(block)
                if part.area < 0.45 * lot * lot:
                    continue
                shape = part.buffer(-1.0, join_style="mitre").simplify(0.3)
                if shape.geom_type != "Polygon" or shape.area < 60 or not shape.is_valid:
                    continue
                height = round(rng.uniform(style.height_min_m, style.height_max_m) * 2) / 2
                out.append(Obstacle("building", shape, 0.0, height))
    return out


def _z_at(line3d: list[tuple[float, float, float]], pt: Point) -> float:
    """Elevation of the 3-D polyline at the point nearest to ``pt``."""
    line = LineString([(p[0], p[1]) for p in line3d])
    s = line.project(pt)
    acc = 0.0
    for a, b in zip(line3d, line3d[1:]):
        seg = math.dist(a[:2], b[:2])
        if acc + seg >= s and seg > 0:
            f = (s - acc) / seg
            return a[2] + f * (b[2] - a[2])
        acc += seg
    return line3d[-1][2]


def _rail_pieces(line: LineString, lane3d, roads, kind: str, height: float,
                 thickness: float, min_z: float) -> list[Obstacle]:
    out = []
    n = max(1, int(math.ceil(line.length / 8.0)))
    for k in range(n):
        seg = shapely.ops.substring(line, k * line.length / n, (k + 1) * line.length / n)
        if seg.length < 0.5:
            continue
        z = min(_z_at(lane3d, Point(seg.coords[0])), _z_at(lane3d, Point(seg.coords[-1])))
        if z < min_z:
            continue
        piece = seg.buffer(thickness / 2, cap_style="flat").difference(roads.buffer(0.25))
        for part in getattr(piece, "geoms", [piece]):
            if part.geom_type == "Polygon" and part.area > 0.25:
                out.append(Obstacle(kind, part.simplify(0.05), round(z, 2), height))
    return out


def _guardrails(net, geoms: list[LaneGeom], roads, style: ObstacleStyle) -> list[Obstacle]:
    out = []
    for edge in sorted(net.getEdges(withInternal=False), key=lambda e: e.getID()):
        if edge.getType() not in style.elevated_types:
            continue
        has_opposite = any(o.getToNode() == edge.getFromNode()
                           for o in edge.getToNode().getOutgoing()
                           if o.getType() == edge.getType())
        sides = [(edge.getLane(0), -1.0)]
        if not has_opposite:
            sides.append((edge.getLanes()[-1], 1.0))
        for lane, sign in sides:
            shape3d = lane.getShape3D()
            centre = LineString([(p[0], p[1]) for p in shape3d])
            rail = centre.offset_curve(sign * (lane.getWidth() / 2 + 0.45))
            out += _rail_pieces(rail, shape3d, roads, "guardrail", 0.9, 0.3, 1.0)
    return out


def _median_walls(geoms: list[LaneGeom], roads, style: ObstacleStyle) -> list[Obstacle]:
    if not style.wall_edge_prefix:
        return []
    by_edge: dict[str, LaneGeom] = {}
    for g in geoms:
        if g.function == "" and g.edge_id.startswith(style.wall_edge_prefix):
            if g.edge_id not in by_edge or g.lane_id > by_edge[g.edge_id].lane_id:
                by_edge[g.edge_id] = g  # leftmost lane has the highest index
    out = []
    for edge_id in sorted(by_edge):
        g = by_edge[edge_id]
        line = g.centre.offset_curve(g.width_m / 2 + 1.0)
        pseudo3d = [(x, y, 0.0) for x, y in line.coords]
        out += _rail_pieces(line, pseudo3d, roads, "wall", 1.0, 0.5, -1.0)
    return out


def _tl_poles(net, roads, solid: list[Polygon]) -> list[Obstacle]:
    out = []
    tree = shapely.STRtree(solid) if solid else None
    for node in sorted(net.getNodes(), key=lambda n: n.getID()):
        if node.getType() != "traffic_light":
            continue
        for edge in sorted(node.getIncoming(), key=lambda e: e.getID()):
            if edge.getFunction():
                continue
            lane = edge.getLane(0)
            spot = _free_spot(lane, roads, tree, 0.35)
            if spot is not None:
                out.append(Obstacle("traffic_light_pole", spot, 0.0, 5.5))
    return out


def _free_spot(lane, roads, tree, size: float) -> Polygon | None:
    centre = LineString([(p[0], p[1]) for p in lane.getShape()])
    for back in (0.5, 1.0, 2.0, 3.0, 4.5, 6.0, 8.0, 10.0):
        if back >= centre.length:
            break
        for extra in (0.5, 1.0, 1.8, 2.8):
            edge_line = centre.offset_curve(-(lane.getWidth() / 2 + extra + size / 2))
            if edge_line.is_empty or edge_line.geom_type != "LineString":
                continue
            p = edge_line.interpolate(max(0.0, edge_line.length - back))
            cand = box(p.x - size / 2, p.y - size / 2, p.x + size / 2, p.y + size / 2)
            if roads.intersects(cand.buffer(0.2)):
                continue
            if tree is not None and len(tree.query(cand.buffer(0.3), predicate="intersects")):
                continue
            return cand
    return None


def _furniture(geoms: list[LaneGeom], roads, solid: list[Polygon],
               style: ObstacleStyle) -> list[Obstacle]:
    """Trees and street lamps along the outer edge of every sidewalk."""
    static = shapely.STRtree(solid) if solid else None
    cells: dict[tuple[int, int], list[Point]] = {}
    out: list[Obstacle] = []
    walks = sorted((g for g in geoms if g.function == "" and g.pedestrian_only),
                   key=lambda g: g.lane_id)
    for g in walks:
        for kind, spacing, radius, offset, height in (
                ("tree", style.tree_spacing_m, 0.3, 1.0, 7.0),
                ("pole", style.lamp_spacing_m, 0.12, 0.5, 8.0)):
            line = g.centre.offset_curve(-(g.width_m / 2 + offset))
            if line.is_empty or line.geom_type != "LineString" or line.length < spacing:
                continue
            s = spacing / 2 if kind == "tree" else spacing / 3
            while s < line.length - 3.0:
                p = line.interpolate(s)
                s += spacing
                cand = p.buffer(radius, quad_segs=2)
                if roads.intersects(cand.buffer(0.2)) or _near(cells, p, 2.0):
                    continue
                hits = static.query(cand.buffer(0.3), predicate="intersects") if static else []
                if len(hits):
                    continue
                out.append(Obstacle(kind, cand, 0.0, height))
                cells.setdefault((int(p.x // 5), int(p.y // 5)), []).append(p)
    return out


def _near(cells: dict[tuple[int, int], list[Point]], p: Point, dist: float) -> bool:
    cx, cy = int(p.x // 5), int(p.y // 5)
    return any(p.distance(q) < dist for i in (-1, 0, 1) for j in (-1, 0, 1)
               for q in cells.get((cx + i, cy + j), ()))


def write(obstacles: list[Obstacle], path: Path) -> None:
    """Write ``<additional>`` with one ``<poly>`` per obstacle (closed shapes, 2 decimals)."""
    lines = ["<additional>"]
    counters: dict[str, int] = {}
    for ob in obstacles:
        n = counters.get(ob.kind, 0)
        counters[ob.kind] = n + 1
        layer, colour = _STYLE[ob.kind]
        coords = list(shapely.geometry.polygon.orient(ob.polygon, 1.0).exterior.coords)
        shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in coords)
        lines.append(f'    <poly id="{ob.kind}_{n:04d}" type="{ob.kind}" color="{colour}" '
                     f'fill="1" layer="{layer}" shape="{shape}">')
        lines.append(f'        <param key="z" value="{ob.z_m:.2f}"/>')
        lines.append(f'        <param key="height" value="{ob.height_m:.2f}"/>')
        lines.append("    </poly>")
    lines.append("</additional>")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
