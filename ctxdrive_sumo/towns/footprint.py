"""Road footprints of a built network as shapely geometry (SUMO network frame, metres).

A lane's footprint is its centre line buffered by width / 2 with flat caps; walking areas
are their outline polygons; junctions their shape polygons.  Used by the obstacle
generator to keep everything solid off the roads.
"""

from __future__ import annotations

from dataclasses import dataclass

import shapely
from shapely.geometry import LineString, Polygon


@dataclass(frozen=True)
class LaneGeom:
    """One lane: id, its 2-D footprint, centre line, width (m), z range (m), edge function."""

    lane_id: str
    edge_id: str
    function: str  # "" (normal), "internal", "crossing", "walkingarea"
    footprint: Polygon
    centre: LineString
    width_m: float
    z_min_m: float
    z_max_m: float
    pedestrian_only: bool


def lane_geoms(net) -> list[LaneGeom]:
    """All lanes of a sumolib net read with ``withInternal=True`` (sidewalks included)."""
    out: list[LaneGeom] = []
    for edge in net.getEdges(withInternal=True):
        func = edge.getFunction() or ""
        for lane in edge.getLanes():
            pts3 = lane.getShape3D()
            pts = [(p[0], p[1]) for p in pts3]
            zs = [p[2] for p in pts3]
            width = lane.getWidth()
            if func == "walkingarea":
                poly = Polygon(pts) if len(pts) >= 3 else LineString(pts).buffer(0.5)
                poly = poly.buffer(0) if not poly.is_valid else poly
                centre = LineString(pts + [pts[0]]) if len(pts) >= 2 else LineString(pts * 2)
            else:
                if len(pts) < 2 or LineString(pts).length < 1e-6:
                    continue
                centre = LineString(pts)
                poly = centre.buffer(width / 2.0, cap_style="flat", join_style="mitre",
                                     mitre_limit=3.0)
            allowed = lane.allows("pedestrian") and not lane.allows("passenger")
            out.append(LaneGeom(lane.getID(), edge.getID(), func, poly, centre, width,
                                min(zs), max(zs), allowed))
    return out


def junction_polygons(net) -> list[Polygon]:
    """The shape polygon of every junction that has one."""
    polys = []
    for node in net.getNodes():
        shape = node.getShape()
        if shape and len(shape) >= 3:
            poly = Polygon([(p[0], p[1]) for p in shape])
            polys.append(poly if poly.is_valid else poly.buffer(0))
    return polys


def road_union(net, geoms: list[LaneGeom] | None = None):
    """Union of every lane, crossing, walking area and junction footprint."""
    geoms = geoms if geoms is not None else lane_geoms(net)
    parts = [g.footprint for g in geoms] + junction_polygons(net)
    return shapely.union_all(parts)
