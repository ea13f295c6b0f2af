"""Small real SUMO networks for tests, built with netconvert/netgenerate from eclipse-sumo.

Each builder writes plain XML into a folder and runs netconvert; the result is a
real .net.xml that libsumo and sumolib load.  Builders are deterministic.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import sumo

SUMO_BIN = Path(sumo.SUMO_HOME) / "bin"

NETCONVERT_OPTS = [
    "--no-turnarounds", "true",
    "--sidewalks.guess", "true",
    "--crossings.guess", "true",
    "--default.lanewidth", "3.2",
    "--junctions.corner-detail", "5",
    "--no-warnings", "true",
    "--offset.disable-normalization", "true",  # keep the coordinates as written
]


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def _netconvert(folder: Path, name: str, extra: list[str] = ()) -> Path:
    out = folder / f"{name}.net.xml"
    cmd = [str(SUMO_BIN / "netconvert"), "-n", str(folder / f"{name}.nod.xml"),
           "-e", str(folder / f"{name}.edg.xml"), "-o", str(out), *NETCONVERT_OPTS, *extra]
    subprocess.run(cmd, check=True, capture_output=True)
    return out


def build_straight(folder: Path, lanes: int = 2, name: str = "straight", length_m: float = 300.0) -> Path:
    """A two-way road along +x (W(0,0) -> E(length,0)), ``lanes`` lanes each way, 50 km/h, sidewalks."""
    _write(folder / f"{name}.nod.xml", f"""<nodes>
  <node id="W" x="0" y="0" type="priority"/>
  <node id="E" x="{length_m}" y="0" type="priority"/>
</nodes>""")
    _write(folder / f"{name}.edg.xml", f"""<edges>
  <edge id="WE" from="W" to="E" numLanes="{lanes}" speed="13.89" sidewalkWidth="2.0"/>
  <edge id="EW" from="E" to="W" numLanes="{lanes}" speed="13.89" sidewalkWidth="2.0"/>
</edges>""")
    return _netconvert(folder, name)


def build_cross(folder: Path, junction_type: str = "traffic_light", name: str = "cross") -> Path:
    """A four-arm junction C at (0, 0) with 150 m arms to W, E, S, N.

    W-E: 2 lanes each way, 50 km/h; S-N: 1 lane each way, 30 km/h; sidewalks and crossings.
    ``junction_type``: 'traffic_light', 'allway_stop' or 'priority_stop' (W-E has priority).
    """
    _write(folder / f"{name}.nod.xml", f"""<nodes>
  <node id="C" x="0" y="0" type="{junction_type}"/>
  <node id="W" x="-150" y="0" type="priority"/>
  <node id="E" x="150" y="0" type="priority"/>
  <node id="S" x="0" y="-150" type="priority"/>
  <node id="N" x="0" y="150" type="priority"/>
</nodes>""")
    edges = []
    for a, b, lanes, speed, prio in (("W", "C", 2, 13.89, 3), ("C", "E", 2, 13.89, 3), ("E", "C", 2, 13.89, 3),
                                     ("C", "W", 2, 13.89, 3), ("S", "C", 1, 8.33, 1), ("C", "N", 1, 8.33, 1),
                                     ("N", "C", 1, 8.33, 1), ("C", "S", 1, 8.33, 1)):
        edges.append(f'  <edge id="{a}{b}" from="{a}" to="{b}" numLanes="{lanes}" speed="{speed}" '
                     f'priority="{prio}" sidewalkWidth="2.0"/>')
    _write(folder / f"{name}.edg.xml", "<edges>\n" + "\n".join(edges) + "\n</edges>")
    return _netconvert(folder, name, ["--tls.default-type", "static", "--tls.cycle.time", "60"])


def build_grid(folder: Path) -> Path:
    """A 3 x 3 grid of 150 m blocks with traffic lights, 2 lanes per direction, sidewalks."""
    out = folder / "grid.net.xml"
    subprocess.run([str(SUMO_BIN / "netgenerate"), "--grid", "--grid.number", "3", "--grid.length", "150",
                    "--default.lanenumber", "2", "--default.speed", "13.89", "--tls.guess", "true",
                    "-o", str(out), *NETCONVERT_OPTS], check=True, capture_output=True)
    return out


def write_scenario(folder: Path, name: str, net: Path, routes: dict[str, list[tuple[float, float, float]]],
                   traffic: str | None = None, additional: str | None = None, seed: int = 0) -> Path:
    """Write ``<name>.sumocfg`` (+ optional traffic/additional files) and the ``<name>.routes.xml`` sidecar.

    ``routes``: route id -> key points (x, y, z) in the network frame.
    ``traffic``: the body of a SUMO route file (vTypes, vehicles, persons), or None.
    ``additional``: the body of a SUMO additional file (obstacle polys), or None.
    """
    inputs = [f'    <net-file value="{net.resolve()}"/>']
    if traffic is not None:
        _write(folder / f"{name}.traffic.rou.xml", f"<routes>\n{traffic}\n</routes>\n")
        inputs.append(f'    <route-files value="{name}.traffic.rou.xml"/>')
    if additional is not None:
        _write(folder / f"{name}.obstacles.add.xml", f"<additional>\n{additional}\n</additional>\n")
        inputs.append(f'    <additional-files value="{name}.obstacles.add.xml"/>')
    _write(folder / f"{name}.sumocfg", "<configuration>\n  <input>\n" + "\n".join(inputs) + "\n  </input>\n"
           '  <time>\n    <begin value="0"/>\n    <step-length value="0.05"/>\n  </time>\n'
           f'  <random_number>\n    <seed value="{seed}"/>\n  </random_number>\n</configuration>\n')
    body = []
    for rid, pts in routes.items():
        wps = "\n".join(f'    <waypoint x="{x}" y="{y}" z="{z}" pitch="0" roll="0" yaw="0"/>' for x, y, z in pts)
        body.append(f'  <route id="{rid}" town="{name}">\n{wps}\n  </route>')
    _write(folder / f"{name}.routes.xml", "<routes>\n" + "\n".join(body) + "\n</routes>\n")
    return folder / f"{name}.sumocfg"
