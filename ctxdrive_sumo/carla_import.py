"""Importers for CARLA data: Leaderboard route files and OpenDRIVE town maps.

Frames: CARLA is left-handed; a CARLA point maps to the SUMO network frame by the
CARLA-SUMO bridge convention x_sumo = x_carla + netOffset_x,
y_sumo = -y_carla + netOffset_y (netOffset from the converted net's <location>).
"""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ctxdrive_sumo.errors import ScenarioError
from ctxdrive_sumo.routes.plan import RouteSpec
from ctxdrive_sumo.routes.xml import read_routes, write_routes
from ctxdrive_sumo.scenario import sumocfg_text
from ctxdrive_sumo.towns import sumo_tools

#: netconvert options for CARLA's OpenDRIVE maps: every lane type (so sidewalks come in),
#: crossings at junctions, traffic lights from the map's signals, no U-turns.
XODR_OPTIONS = (
    "--opendrive.import-all-lanes", "true",
    "--crossings.guess", "true",
    "--tls.guess-signals", "true",
    "--junctions.join", "false",
    "--no-turnarounds", "true",
    "--no-warnings", "true",
)


def read_net_offset(net_path: Path) -> tuple[float, float]:
    """The netOffset of a SUMO network's <location> element."""
    if not Path(net_path).is_file():
        raise ScenarioError(net_path, "network file not found")
    for _, elem in ET.iterparse(net_path, events=("start",)):
        if elem.tag == "location":
            try:
                x, y = (float(v) for v in elem.get("netOffset", "0,0").split(","))
            except ValueError:
                raise ScenarioError(net_path, "malformed netOffset in <location>") from None
            return x, y
    raise ScenarioError(net_path, "no <location> element: not a SUMO network")


def carla_to_sumo_xyz(points: np.ndarray, net_offset: tuple[float, float]) -> np.ndarray:
    """CARLA-frame points (N, 3) -> SUMO network frame (N, 3)."""
    p = np.asarray(points, dtype=np.float64)
    return np.stack([p[:, 0] + net_offset[0], -p[:, 1] + net_offset[1], p[:, 2]], axis=-1)


def import_routes(carla_routes: Path, net_path: Path, out_path: Path, town: str | None = None) -> list[RouteSpec]:
    """Convert a Leaderboard route file (CARLA frame) into a sidecar in the SUMO frame.

    Route ids and towns are kept; ``town`` keeps only the routes of that town.
    CARLA yaw (degrees, clockwise in SUMO's view) becomes -yaw.
    """
    offset = read_net_offset(net_path)
    specs = read_routes(carla_routes)
    if town is not None:
        specs = [s for s in specs if s.town == town]
        if not specs:
            raise ScenarioError(carla_routes, f"no route of town {town!r}")
    yaws = []
    root = ET.parse(carla_routes).getroot()
    yaw_by_id = {r.get("id"): [-float(w.get("yaw", 0.0)) for w in r.findall("waypoint")] for r in root.findall("route")}
    out = []
    for s in specs:
        out.append(RouteSpec(s.route_id, s.town, carla_to_sumo_xyz(s.keypoints, offset), str(out_path)))
        yaws.append(np.array(yaw_by_id[s.route_id]))
    write_routes(out_path, out, yaws)
    return out


@dataclass(frozen=True)
class ImportedMap:
    net: Path
    sumocfg: Path
    vehicles: Path
    persons: Path


def convert_xodr(xodr: Path, net_out: Path) -> Path:
    """OpenDRIVE -> SUMO network with netconvert; raises ScenarioError with netconvert's message."""
    if not Path(xodr).is_file():
        raise ScenarioError(xodr, "OpenDRIVE file not found")
    cmd = [str(sumo_tools.binary("netconvert")), "--opendrive-files", str(xodr), "-o", str(net_out), *XODR_OPTIONS]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0 or not Path(net_out).is_file():
        lines = [ln for ln in (proc.stderr + proc.stdout).splitlines() if ln.startswith("Error")]
        raise ScenarioError(xodr, "netconvert rejected it: " + (lines[0] if lines else "unknown error"))
    return Path(net_out)


def import_map(xodr: Path, out_dir: Path, name: str | None = None, vehicles: int = 120, persons: int = 60,
               seed: int = 1) -> ImportedMap:
    """A CARLA town (OpenDRIVE) -> ``<name>.net.xml``, background traffic and ``<name>.sumocfg``.

    The sumocfg has no ego routes yet: import a Leaderboard route file with
    :func:`import_routes` into ``<name>.routes.xml`` beside it.
    """
    from ctxdrive_sumo.towns.traffic import TrafficParams, generate_persons, generate_vehicles

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    name = name or Path(xodr).stem
    net = convert_xodr(xodr, out_dir / f"{name}.net.xml")
    params = TrafficParams(initial_vehicles=vehicles, vehicle_period_s=3.0, initial_bikes=5, bike_period_s=30.0,
                           initial_persons=persons, person_period_s=4.0, seed=seed)
    veh = out_dir / f"{name}.vehicles.rou.xml"
    per = out_dir / f"{name}.persons.rou.xml"
    generate_vehicles(net, veh, params)
    generate_persons(net, per, params)
    cfg = out_dir / f"{name}.sumocfg"
    cfg.write_text(sumocfg_text(net.name, (veh.name, per.name)), encoding="utf-8")
    return ImportedMap(net=net, sumocfg=cfg, vehicles=veh, persons=per)
