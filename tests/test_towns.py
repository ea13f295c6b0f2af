"""Scenario assets: real sumo/libsumo/sumolib on the committed files under scenarios/."""

from __future__ import annotations

import collections
import math
import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import shapely
import sumolib
from shapely.geometry import LineString, Polygon

SCEN = Path(__file__).resolve().parents[1] / "scenarios"
TOWNS = ("town01", "town02", "town03", "town04", "town05", "town06")
CFGS = sorted(SCEN.glob("*.sumocfg"))
ROUTE_FILES = sorted(SCEN.glob("*.routes.xml"))
OBSTACLE_TYPES = {"building", "pole", "tree", "guardrail", "traffic_light_pole", "wall"}
KIND_LENGTHS = {"tiny": (50, 150), "short": (100, 500), "long": (1000, 2000)}


def _sumo_bin(name: str) -> str:
    import sumo

    return str(Path(sumo.SUMO_HOME) / "bin" / name)


_NETS: dict[str, object] = {}


def _net(town: str):
    if town not in _NETS:
        _NETS[town] = sumolib.net.readNet(str(SCEN / f"{town}.net.xml"), withInternal=True)
    return _NETS[town]


def test_every_town_has_its_files():
    for town in TOWNS:
        for suffix in (".net.xml", ".obstacles.add.xml", ".vehicles.rou.xml", ".persons.rou.xml"):
            assert (SCEN / f"{town}{suffix}").is_file(), f"{town}{suffix}"
        assert list(SCEN.glob(f"{town}_*.sumocfg")), town
    for cfg in CFGS:
        assert cfg.with_suffix("").with_suffix(".routes.xml").is_file(), cfg.name
    assert not list(SCEN.glob("*.rou.routes.xml"))


@pytest.mark.parametrize("cfg", CFGS, ids=[c.stem for c in CFGS])
def test_cfg_loads_in_sumo(cfg):
    text = cfg.read_text()
    assert '<step-length value="0.05"/>' in text and '<seed value="0"/>' in text
    assert '<begin value="0"/>' in text and "time-to-teleport" in text
    proc = subprocess.run([_sumo_bin("sumo"), "-c", cfg.name, "--end", "5", "--no-step-log"],
                          cwd=SCEN, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "Error" not in proc.stderr


def _footprints(net) -> list[Polygon]:
    """Every lane (sidewalks, internal lanes, crossings) widened by width/2; walking areas."""
    out = []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            pts = [(p[0], p[1]) for p in lane.getShape()]
            if edge.getFunction() == "walkingarea":
                if len(pts) >= 3:
                    out.append(Polygon(pts).buffer(0))
            elif len(pts) >= 2 and LineString(pts).length > 0:
                out.append(LineString(pts).buffer(lane.getWidth() / 2, cap_style="flat"))
    return out


@pytest.mark.parametrize("town", TOWNS)
def test_obstacles_are_valid_and_off_the_roads(town):
    net = _net(town)
    roads = _footprints(net)
    tree = shapely.STRtree(roads)
    kinds = collections.Counter()
    for poly in ET.parse(SCEN / f"{town}.obstacles.add.xml").getroot():
        assert poly.tag == "poly"
        kind = poly.get("type")
        assert kind in OBSTACLE_TYPES, kind
        kinds[kind] += 1
        params = {p.get("key"): float(p.get("value")) for p in poly.findall("param")}
        assert set(params) == {"z", "height"} and params["height"] > 0
        coords = [tuple(map(float, c.split(","))) for c in poly.get("shape").split()]
        assert coords[0] == coords[-1] and len(coords) >= 4, poly.get("id")
        shape = Polygon(coords)
        assert shape.is_valid and shape.area > 0, poly.get("id")
        for i in tree.query(shape, predicate="intersects"):
            assert shape.intersection(roads[i]).area < 1e-3, (poly.get("id"), i)
    assert kinds["building"] > 50 and kinds["tree"] > 50 and kinds["pole"] > 20
    if any(n.getType() == "traffic_light" for n in net.getNodes()):
        assert kinds["traffic_light_pole"] > 0


def _incoming_roads(node) -> int:
    return len({e.getFromNode().getID() for e in node.getIncoming()
                if not e.getFunction() and any(ln.allows("passenger") for ln in e.getLanes())})


def test_town05_layout():
    net = _net("town05")
    nodes = net.getNodes()
    signal4 = [n for n in nodes if n.getType() == "traffic_light" and _incoming_roads(n) >= 4]
    assert len(signal4) >= 16
    t_junctions = [n for n in nodes if _incoming_roads(n) == 3]
    assert len(t_junctions) >= 4
    assert any(n.getType() in ("allway_stop", "priority_stop") for n in nodes)
    states = {c.getState() for e in net.getEdges(withInternal=False) for cs in
              e.getOutgoing().values() for c in cs}
    assert "s" in states
    (x0, y0), (x1, y1) = net.getBBoxXY()
    assert 500 <= x1 - x0 <= 750 and 500 <= y1 - y0 <= 750
    speeds = {round(e.getSpeed() * 3.6) for e in net.getEdges(withInternal=False)
              if any(ln.allows("passenger") for ln in e.getLanes())}
    assert {30, 50, 65} <= speeds
    assert max(sum(ln.allows("passenger") for ln in e.getLanes())
               for e in net.getEdges(withInternal=False)) >= 3
    assert sum(e.getFunction() == "crossing" for e in net.getEdges(withInternal=True)) > 40


def test_town05_elevated_road_crosses_streets_without_junction():
    net = _net("town05")
    normal = [e for e in net.getEdges(withInternal=False)]
    high = [e for e in normal if min(p[2] for p in e.getLane(0).getShape3D()) >= 6.0]
    assert high and all(p[2] <= 8.0 for e in high for p in e.getLane(0).getShape3D())
    assert all(not any(ln.allows("pedestrian") for ln in e.getLanes()) for e in high)
    ground = [e for e in normal if max(p[2] for p in e.getLane(0).getShape3D()) < 0.5]
    crossings = 0
    for h in high:
        line = LineString([p[:2] for p in h.getLane(0).getShape()])
        for g in ground:
            if line.intersects(LineString([p[:2] for p in g.getLane(0).getShape()])):
                crossings += 1
                assert {h.getFromNode(), h.getToNode()}.isdisjoint({g.getFromNode(), g.getToNode()})
    assert crossings >= 4


def test_town05_has_protected_left_phases():
    root = ET.parse(SCEN / "town05.net.xml").getroot()
    dirs = collections.defaultdict(dict)
    for c in root.iter("connection"):
        if c.get("tl") and c.get("linkIndex"):
            dirs[c.get("tl")][int(c.get("linkIndex"))] = c.get("dir")
    protected = 0
    for tl in root.iter("tlLogic"):
        cycle = sum(float(p.get("duration")) for p in tl.findall("phase"))
        assert 60 <= cycle <= 90, tl.get("id")
        for p in tl.findall("phase"):
            st = p.get("state")
            if "y" in st:
                assert float(p.get("duration")) == 3.0
            if any(st[i] == "G" and d == "l" for i, d in dirs[tl.get("id")].items()):
                protected += 1
                break
    assert protected >= 10


def _snap(net, x: float, y: float):
    lanes = [(d, ln) for ln, d in net.getNeighboringLanes(x, y, 10.0, includeJunctions=False)
             if ln.allows("passenger") and not ln.getEdge().getFunction()]
    assert lanes, (x, y)
    return min(lanes, key=lambda t: t[0])[1]


def _via_length(net, conn) -> float:
    total, via = 0.0, conn.getViaLaneID()
    while via:
        lane = net.getLane(via)
        total += lane.getLength()
        nxt = [c for c in lane.getOutgoing() if c.getTo() == conn.getTo()]
        via = nxt[0].getViaLaneID() if nxt else ""
    return total


def _replan(net, waypoints):
    """Snap key points, chain sumolib shortest paths; (edges, dense length m, lane changes)."""
    snaps = []
    for w in waypoints:
        lane = _snap(net, float(w.get("x")), float(w.get("y")))
        # sumolib scales the offset to the lane's length attribute (SUMO lane position)
        pos = lane.getClosestLanePosAndDist((float(w.get("x")), float(w.get("y"))))[0]
        assert 4.9 <= pos <= lane.getLength() - 4.9, (lane.getID(), pos)
        snaps.append((lane, pos))
    edges = [snaps[0][0].getEdge()]
    changes = 0
    for (a, _), (b, _) in zip(snaps, snaps[1:]):
        if a.getEdge() == b.getEdge():
            changes += a != b
            continue
        path, _ = net.getShortestPath(a.getEdge(), b.getEdge(), vClass="passenger",
                                      withInternal=True)
        assert path, (a.getID(), b.getID())
        segment = [e for e in path if not e.getFunction()]
        edges += segment[1:]
        changes += b not in _reachable(a, set(segment))
    length = sum(e.getLength() for e in edges) - snaps[0][1]
    length -= edges[-1].getLength() - snaps[-1][1]
    for e1, e2 in zip(edges, edges[1:]):
        length += _via_length(net, e1.getConnections(e2)[0])
    return edges, length, changes


def _reachable(start, allowed: set) -> set:
    """Lanes reachable from ``start`` along connections only (no lane change), on ``allowed``."""
    reach, frontier = {start}, [start]
    while frontier:
        for c in frontier.pop().getOutgoing():
            lane = c.getToLane()
            if lane.getEdge() in allowed and lane not in reach:
                reach.add(lane)
                frontier.append(lane)
    return reach


def _routes(path: Path):
    return list(ET.parse(path).getroot().iter("route"))


def test_town05_long_routes():
    net = _net("town05")
    routes = _routes(SCEN / "town05_long.routes.xml")
    assert [int(r.get("id")) for r in routes] == list(range(16, 26))
    elevated = 0
    changes = 0
    for r in routes:
        assert r.get("town") == "town05"
        wps = r.findall("waypoint")
        edges, length, lc = _replan(net, wps)
        assert 1000 <= length <= 2000, (r.get("id"), length)
        assert abs(length - float(r.get("length"))) < 0.02 * length
        signals = sum(e.getToNode().getType() == "traffic_light" for e in edges[:-1])
        assert signals >= 3, r.get("id")
        elevated += any(float(w.get("z")) > 5.0 for w in wps)
        changes += lc > 0
    assert elevated >= 3 and changes >= 5


@pytest.mark.parametrize("path", ROUTE_FILES, ids=[p.stem for p in ROUTE_FILES])
def test_route_sets_replan_to_their_lengths(path):
    town = path.name.split("_")[0]
    net = _net(town)
    routes = _routes(path)
    kind = next((k for k in KIND_LENGTHS if f"_{k}." in path.name), None)
    lo, hi = KIND_LENGTHS[kind] if kind else (100, 500) if "short" in path.name else (1000, 2000)
    assert len({r.get("id") for r in routes}) == len(routes)
    for r in routes[:: max(1, len(routes) // 25)]:  # a sample keeps the test fast
        assert r.get("town") == town
        _, length, _ = _replan(net, r.findall("waypoint"))
        assert lo - 1 <= length <= hi + 1, (r.get("id"), length)
    for r in routes:
        assert len(r.findall("waypoint")) >= 2
        assert lo <= float(r.get("length")) <= hi


def test_training_sets_cover_tens_of_hours():
    total_m = sum(float(r.get("length")) for p in ROUTE_FILES if "_train_" in p.name
                  for r in _routes(p))
    assert total_m / 6.0 / 3600 >= 20  # hours at 6 m/s
    towns = {p.name.split("_")[0] for p in ROUTE_FILES if "_train_" in p.name}
    assert len(towns) >= 4 and "town05" not in towns


def test_background_traffic_types():
    root = ET.parse(SCEN / "town05.vehicles.rou.xml").getroot()
    dist = root.find("vTypeDistribution")
    assert dist is not None and dist.get("id") == "traffic"
    classes = {t.get("vClass") for t in root.iter("vType")}
    assert {"passenger", "truck", "bus", "motorcycle", "bicycle"} <= classes
    assert all(t.get("guiShape") for t in root.iter("vType"))
    departs = [float(v.get("depart")) for v in root.iter("vehicle")]
    assert sum(d == 0 for d in departs) >= 100 and max(departs) >= 2500


def test_town05_population_alive_throughout():
    """About 120 vehicles from t = 10 s to t = 1500 s, tens of pedestrians, no mass teleports.

    Run with 0.5 s steps to stay fast; at the configured 0.05 s the counts agree within ~5%.
    """
    import libsumo

    libsumo.start([_sumo_bin("sumo"), "-c", str(SCEN / "town05_long.sumocfg"),
                   "--step-length", "0.5", "--no-step-log", "--no-warnings"])
    try:
        counts, teleports = {}, 0
        while libsumo.simulation.getTime() < 1500:
            libsumo.simulationStep()
            teleports += libsumo.simulation.getStartingTeleportNumber()
            t = libsumo.simulation.getTime()
            if t in (10.0, 1500.0):
                counts[t] = (libsumo.vehicle.getIDCount(), libsumo.person.getIDCount())
    finally:
        libsumo.close()
    for t, (veh, ped) in counts.items():
        assert 80 <= veh <= 160, (t, veh)
        assert 20 <= ped <= 150, (t, ped)
    assert teleports <= 5


def _strip_header(text: str) -> str:
    return re.sub(r"^(<\?xml[^>]*>\s*)?<!--.*?-->\s*", "", text, count=1, flags=re.S)


def test_rebuild_equals_committed(tmp_path):
    from ctxdrive_sumo.towns import load
    from ctxdrive_sumo.towns.build import build_town

    files = build_town(load("town02"), tmp_path, log=lambda *_: None)
    assert len(files) >= 10
    for key, path in files.items():
        committed = SCEN / path.relative_to(tmp_path)
        assert _strip_header(path.read_text()) == _strip_header(committed.read_text()), key
    for src in (tmp_path / "src" / "town02").iterdir():
        assert src.read_text() == (SCEN / "src" / "town02" / src.name).read_text(), src.name


def test_cli_rejects_unknown_town(capsys):
    from ctxdrive_sumo.cli.scenario_tool import main

    assert main(["build", "town99", "--out", "/nonexistent"]) == 2
    assert "unknown town" in capsys.readouterr().err


def test_key_points_are_spaced_like_leaderboard_routes():
    for path in (SCEN / "town05_long.routes.xml", SCEN / "town01_train_long.routes.xml"):
        for r in _routes(path):
            pts = [(float(w.get("x")), float(w.get("y"))) for w in r.findall("waypoint")]
            gaps = [math.dist(a, b) for a, b in zip(pts, pts[1:])]
            assert max(gaps) <= 120.0, (path.name, r.get("id"), max(gaps))


@pytest.mark.skipif(__import__("shutil").which("xvfb-run") is None, reason="needs xvfb-run for sumo-gui")
def test_every_cfg_opens_in_sumo_gui():
    """sumo-gui opens each sumocfg unchanged (on a virtual display) and runs its first 2 s."""
    for cfg in CFGS:
        cmd = ["xvfb-run", "-a", _sumo_bin("sumo-gui"), "-c", str(cfg), "--start", "--quit-on-end", "--end", "2"]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0, (cfg.name, proc.stderr[-500:])
