"""Reading and writing route files in the CARLA Leaderboard route XML schema.

``<routes><route id=".." town=".."><waypoint x=".." y=".." z=".." .../>...</route></routes>``;
only x, y, z of each waypoint are read (as the Leaderboard 1.0 parser does).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from ctxdrive_sumo.errors import ScenarioError
from ctxdrive_sumo.paths import atomic_write
from ctxdrive_sumo.routes.plan import RouteSpec


def parse_xml(path: Path, shown: str | Path, missing: str, malformed: str) -> ET.Element:
    """The root element of the XML file ``path``; a ScenarioError naming ``shown`` ("<missing>",
    or "<malformed>: <parser message>") when it is not a file or not well-formed XML."""
    if not path.is_file():
        raise ScenarioError(shown, missing)
    try:
        return ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise ScenarioError(shown, f"{malformed}: {exc}") from None


def read_routes(path: str | Path) -> list[RouteSpec]:
    """All routes of a route file, in file order; raises ScenarioError on any problem."""
    path = Path(path)
    root = parse_xml(path, path, "route file not found", "malformed XML")
    if root.tag != "routes":
        raise ScenarioError(path, f"expected a <routes> root element, found <{root.tag}>")
    routes, seen = [], set()
    for elem in root.findall("route"):
        rid = elem.get("id")
        if rid is None:
            raise ScenarioError(path, "a <route> has no id")
        if rid in seen:
            raise ScenarioError(path, f"route id {rid} appears twice")
        seen.add(rid)
        try:
            pts = [(float(w.get("x")), float(w.get("y")), float(w.get("z", 0.0))) for w in elem.findall("waypoint")]
        except (TypeError, ValueError):
            raise ScenarioError(path, f"route {rid}: a waypoint lacks numeric x/y") from None
        if len(pts) < 2:
            raise ScenarioError(path, f"route {rid}: needs at least 2 waypoints, has {len(pts)}")
        routes.append(RouteSpec(rid, elem.get("town", ""), np.array(pts, dtype=np.float64), str(path)))
    if not routes:
        raise ScenarioError(path, "no <route> elements")
    return routes


def write_routes(path: str | Path, routes: list[RouteSpec], yaws_deg: list[np.ndarray] | None = None) -> None:
    """Write routes atomically in the Leaderboard schema (pitch/roll 0; yaw if given, CARLA degrees)."""
    path = Path(path)
    root = ET.Element("routes")
    for r_i, route in enumerate(routes):
        elem = ET.SubElement(root, "route", id=str(route.route_id), town=route.town)
        for k, (x, y, z) in enumerate(route.keypoints):
            yaw = 0.0 if yaws_deg is None else float(yaws_deg[r_i][k])
            ET.SubElement(elem, "waypoint", x=f"{x:.3f}", y=f"{y:.3f}", z=f"{z:.3f}",
                          pitch="0.0", roll="0.0", yaw=f"{yaw:.3f}")
    ET.indent(root, space="   ")
    atomic_write(path, lambda f: ET.ElementTree(root).write(f, encoding="UTF-8", xml_declaration=True))
