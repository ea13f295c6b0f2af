"""Importers for CARLA data: Leaderboard route files and OpenDRIVE town maps.

Frames: CARLA is left-handed; a CARLA point maps to the SUMO network frame by the
CARLA-SUMO bridge convention x_sumo = x_carla + netOffset_x,
y_sumo = -y_carla + netOffset_y (netOffset from the converted net's <location>).
"""

from __future__ import annotations

import os
import re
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


#: background vehicles per town, as the Leaderboard 1.0 spawns them (route_scenario.py)
LEADERBOARD_VEHICLES = {"Town01": 120, "Town02": 100, "Town03": 120, "Town04": 200, "Town05": 120,
                        "Town06": 150, "Town07": 110, "Town08": 180, "Town09": 300, "Town10HD": 120}
DEFAULT_VEHICLES = 120
#: SUMO's gridlock rules for imported towns.  A vehicle standing this long at the front of a lane
#: is moved on along its route, so no jam holds a lane for long (the ego's vehicle type is never
#: teleported: sim/session.py) ...
IMPORT_TIME_TO_TELEPORT_S = 60
#: ... and a vehicle that has stood this long behind one blocking a junction drives on.
IMPORT_IGNORE_JUNCTION_BLOCKER_S = 20


@dataclass(frozen=True)
class ImportedMap:
    net: Path
    sumocfg: Path
    vehicles: Path
    persons: Path
    vehicle_count: int = 0
    person_count: int = 0
    notes: tuple[str, ...] = ()  # what the traffic generation had to change or leave out


def convert_xodr(xodr: Path, net_out: Path) -> Path:
    """OpenDRIVE -> SUMO network with netconvert; raises ScenarioError with netconvert's message."""
    if not Path(xodr).is_file():
        raise ScenarioError(xodr, "OpenDRIVE file not found")
    cmd = [str(sumo_tools.binary("netconvert")), "--opendrive-files", str(xodr), "-o", str(net_out), *XODR_OPTIONS]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if proc.returncode != 0 or not Path(net_out).is_file():
        lines = [ln for ln in (proc.stderr + proc.stdout).splitlines() if ln.startswith("Error")]
        raise ScenarioError(xodr, "netconvert rejected it: " + (lines[0] if lines else "unknown error"))
    _sidewalks_for_pedestrians(Path(net_out))
    return Path(net_out)


_OPEN_SIDEWALK = re.compile(r'(<lane id="[^"]*" index="\d+") (?![^>]*allow=)([^>]*type="sidewalk")')


def _sidewalks_for_pedestrians(net: Path) -> int:
    """Make every sidewalk lane pedestrian-only; returns how many were open to all.

    netconvert leaves some of CARLA's sidewalk pieces (the short ones at road ends) without
    permissions, so cars could be routed, and the ego planned, onto them.  The lane line is
    edited in place, so the geometry stays exactly as netconvert made it.
    """
    text = net.read_text(encoding="utf-8")
    fixed, n = _OPEN_SIDEWALK.subn(r'\1 allow="pedestrian" \2', text)
    if n:
        net.write_text(fixed, encoding="utf-8")
    return n


def import_map(xodr: Path, out_dir: Path, name: str | None = None, vehicles: int | None = None,
               persons: int = 60, seed: int = 1) -> ImportedMap:
    """A CARLA town (OpenDRIVE) -> ``<name>.net.xml``, background traffic and ``<name>.sumocfg``.

    The traffic is the Leaderboard's: a constant population (``vehicles``, default the
    Leaderboard's count for the town) present from t = 0 on routes that keep them driving for
    an hour, pedestrians where the map has sidewalks, and SUMO's gridlock rules (a vehicle
    behind a junction blocker drives on after 20 s; one standing 60 s is teleported).
    Everything is built in a temporary folder inside ``out_dir`` and moved into place only
    when complete; on failure nothing is left behind.  The sumocfg has no ego routes yet:
    import a Leaderboard route file with :func:`import_routes` into ``<name>.routes.xml``.
    """
    import shutil
    import tempfile

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    name = name or Path(xodr).stem
    count = LEADERBOARD_VEHICLES.get(name, DEFAULT_VEHICLES) if vehicles is None else vehicles
    if count <= 0 or persons < 0:
        raise ScenarioError(xodr, f"need a positive vehicle count and no negative pedestrian count "
                                  f"(got {count}, {persons})")
    work = Path(tempfile.mkdtemp(dir=out_dir, prefix=f".{name}.import-"))
    try:
        files, counts, notes = _build_imported(Path(xodr), work, name, count, persons, seed)
        for f in files:
            os.replace(f, out_dir / f.name)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    net, veh, per, cfg = (out_dir / f.name for f in files)
    return ImportedMap(net=net, sumocfg=cfg, vehicles=veh, persons=per, vehicle_count=counts[0],
                       person_count=counts[1], notes=notes)


def _build_imported(xodr: Path, work: Path, name: str, vehicles: int, persons: int, seed: int):
    """Every file of an imported town, built in ``work``: (files, (vehicles, persons), notes)."""
    from ctxdrive_sumo.towns.traffic import (
        Population,
        generate_population,
        generate_walkers,
    )

    net = convert_xodr(xodr, work / f"{name}.net.xml")
    pop = Population(vehicles=vehicles, persons=persons, seed=seed)
    veh, per = work / f"{name}.vehicles.rou.xml", work / f"{name}.persons.rou.xml"
    n_veh, note_veh = generate_population(net, veh, pop)
    n_per, note_per = generate_walkers(net, per, pop)
    cfg = work / f"{name}.sumocfg"
    text = sumocfg_text(net.name, (veh.name, per.name), time_to_teleport_s=IMPORT_TIME_TO_TELEPORT_S)
    teleport = f'<time-to-teleport value="{IMPORT_TIME_TO_TELEPORT_S}"/>'
    text = text.replace(teleport, f'{teleport}\n        <ignore-junction-blocker value="{IMPORT_IGNORE_JUNCTION_BLOCKER_S}"/>')
    cfg.write_text(text, encoding="utf-8")
    return (net, veh, per, cfg), (n_veh, n_per), tuple(n for n in (note_veh, note_per) if n)
