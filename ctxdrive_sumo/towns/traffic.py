"""Background traffic: vehicle types, seeded random trips routed by duarouter, pedestrians.

The population never starts at zero: an initial batch departs at t = 0 at random positions
on their first edge (``departPos="random_free"``), and a steady flow keeps the count level
for ``end_s`` seconds.  Motor vehicles use the vTypeDistribution ``traffic`` (cars of three
sizes, vans, trucks, buses, motorcycles; SUMO draws the type with the run's seed); bicycles
use ``bike``.  Everything is made by SUMO's randomTrips.py + duarouter with fixed seeds.
"""

from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from ctxdrive_sumo.errors import ScenarioError
from ctxdrive_sumo.towns import sumo_tools

_COMMON = 'accel="{a}" decel="{d}" sigma="0.5" maxSpeed="{v}" minGap="{g}"'
#: (id, vClass, guiShape, length, width, height, accel, decel, maxSpeed, minGap, probability)
MOTOR_TYPES = (
    ("car_compact", "passenger", "passenger/hatchback", 3.9, 1.70, 1.50, 2.6, 4.5, 45.0, 2.5, 0.30),
    ("car_sedan", "passenger", "passenger/sedan", 4.7, 1.85, 1.45, 2.6, 4.5, 50.0, 2.5, 0.28),
    ("car_suv", "passenger", "passenger/van", 5.0, 2.00, 1.80, 2.4, 4.5, 45.0, 2.5, 0.15),
    ("van", "delivery", "delivery", 5.6, 2.10, 2.40, 2.0, 4.5, 36.0, 2.5, 0.08),
    ("truck", "truck", "truck", 9.0, 2.50, 3.40, 1.3, 4.0, 25.0, 3.0, 0.05),
    ("bus", "bus", "bus", 12.0, 2.55, 3.20, 1.2, 4.0, 22.0, 3.0, 0.04),
    ("motorcycle", "motorcycle", "motorcycle", 2.2, 0.90, 1.50, 3.5, 6.0, 40.0, 2.0, 0.10),
)
BIKE_TYPE = ("bike", "bicycle", "bicycle", 1.7, 0.65, 1.70, 1.2, 3.0, 5.5, 1.0, 1.0)


@dataclass(frozen=True)
class TrafficParams:
    """Counts, periods (s) and trip lengths (m) of one town's background traffic."""

    initial_vehicles: int
    vehicle_period_s: float
    initial_bikes: int
    bike_period_s: float
    initial_persons: int
    person_period_s: float
    end_s: float = 3600.0
    min_trip_m: float = 300.0
    intermediate: int = 2
    initial_intermediate: int = 1
    seed: int = 1


def vtypes_xml() -> str:
    """The ``<vTypeDistribution id="traffic">`` and the ``bike`` vType as XML text."""
    def one(t) -> str:
        tid, vc, shape, ln, w, h, a, d, v, g, p = t
        common = _COMMON.format(a=a, d=d, v=v, g=g)
        prob = f' probability="{p:.2f}"' if tid != "bike" else ""
        return (f'<vType id="{tid}" vClass="{vc}" guiShape="{shape}" length="{ln}" width="{w}" '
                f'height="{h}" {common}{prob}/>')
    body = "\n".join("        " + one(t) for t in MOTOR_TYPES)
    return (f'    <vTypeDistribution id="traffic">\n{body}\n    </vTypeDistribution>\n'
            f"    {one(BIKE_TYPE)}\n")


def _random_trips(net: Path, work: Path, tag: str, begin: float, end: float, period: float,
                  seed: int, extra: list[str]) -> list[ET.Element]:
    trips, routes = work / f"{tag}.trips.xml", work / f"{tag}.rou.xml"
    sumo_tools.python_tool("randomTrips.py", [
        "-n", net.resolve(), "-o", trips, "-r", routes, "-b", f"{begin}", "-e", f"{end}",
        "-p", f"{period:.6f}", "--seed", str(seed), "--prefix", f"{tag}_",
        "--validate", "--remove-loops", *extra], cwd=work)
    root = ET.parse(routes).getroot()
    return [el for el in root if el.tag in ("vehicle", "person")]


def generate_vehicles(net: Path, out: Path, p: TrafficParams) -> int:
    """Write ``<town>.vehicles.rou.xml``; returns the number of vehicles."""
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        types = work / "vtypes.add.xml"
        types.write_text("<additional>\n" + vtypes_xml() + "</additional>\n", encoding="utf-8")
        def car(intermediate: int) -> list[str]:
            return ["--vclass", "passenger", "--fringe-factor", "1", "--min-distance",
                    f"{p.min_trip_m}", "--intermediate", str(intermediate),
                    "--additional-file", types.resolve(), "--trip-attributes",
                    'type="traffic" departLane="best" departSpeed="max"']
        bike = ["--vclass", "bicycle", "--min-distance", "200", "--max-distance", "1500",
                "--additional-file", types.resolve(), "--trip-attributes",
                'type="bike" departLane="best" departSpeed="max"']
        seed = p.seed
        # the initial batch makes single trips so it thins out while the flow builds up
        els = _initial(_random_trips(net, work, "init", 0, 1, 1.0 / p.initial_vehicles,
                                     seed, car(p.initial_intermediate)))
        els += _random_trips(net, work, "veh", 1, p.end_s, p.vehicle_period_s, seed + 1,
                             car(p.intermediate))
        if p.initial_bikes:
            els += _initial(_random_trips(net, work, "initbike", 0, 1, 1.0 / p.initial_bikes,
                                          seed + 2, bike))
        els += _random_trips(net, work, "bike", 1, p.end_s, p.bike_period_s, seed + 3, bike)
    _write_routes(out, els, vtypes_xml())
    return len(els)


def generate_persons(net: Path, out: Path, p: TrafficParams) -> int:
    """Write ``<town>.persons.rou.xml`` (walks on sidewalks and crossings)."""
    walk = ["--pedestrians", "--min-distance", "150", "--max-distance", "900"]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        els = _initial(_random_trips(net, work, "initped", 0, 1, 1.0 / p.initial_persons,
                                     p.seed + 4, walk), person=True)
        els += _random_trips(net, work, "ped", 1, p.end_s, p.person_period_s, p.seed + 5, walk)
    _write_routes(out, els, "")
    return len(els)


def _initial(els: list[ET.Element], person: bool = False) -> list[ET.Element]:
    """Move a batch to t = 0 at random positions so the town starts populated."""
    for el in els:
        el.set("depart", "0.00")
        el.set("departPos", "random" if person else "random_free")
    return els


def _write_routes(out: Path, els: list[ET.Element], types: str) -> None:
    els = sorted(els, key=lambda e: (float(e.get("depart")), e.get("id")))
    lines = ["<routes>"]
    if types:
        lines.append(types.rstrip("\n"))
    for el in els:
        el.set("depart", f"{float(el.get('depart')):.2f}")
        ET.indent(el, space="    ", level=1)
        lines.append("    " + ET.tostring(el, encoding="unicode").rstrip())
    lines.append("</routes>")
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")


# -- imported towns: a constant population, as the Leaderboard keeps --------------------
#: randomTrips settings tried in turn until one gives trips on the network: (what it changes, options)
_POPULATION_TRIES = (
    ("", ["--fringe-factor", "1", "--min-distance", "300"]),
    ("trips may start and end at the map's fringe", ["--allow-fringe", "--min-distance", "300"]),
    ("trips may start and end at the map's fringe, shortest trip 100 m", ["--allow-fringe", "--min-distance", "100"]),
    ("trips of any length from any edge", ["--allow-fringe"]),
)


@dataclass(frozen=True)
class Population:
    """Background traffic of an imported town: ``vehicles`` motor vehicles present from t = 0 on
    routes long enough to keep driving for ``duration_s`` (at ~8 m/s), ``persons`` pedestrians
    (0 when the map has no walkable lanes)."""

    vehicles: int
    persons: int
    duration_s: float = 3600.0
    seed: int = 1
    legs: int = 40  # trips joined into one route per vehicle (randomTrips --intermediate)


def generate_population(net: Path, out: Path, p: Population) -> tuple[int, str]:
    """Write ``p.vehicles`` vehicles departing at t = 0 on long multi-leg routes; returns
    (count, what had to change: '' or a phrase)."""
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        types = work / "vtypes.add.xml"
        types.write_text("<additional>\n" + vtypes_xml() + "</additional>\n", encoding="utf-8")
        last: Exception | None = None
        for note, extra in _POPULATION_TRIES:
            opts = ["--vclass", "passenger", *extra, "--intermediate", str(p.legs),
                    "--additional-file", types.resolve(), "--trip-attributes",
                    'type="traffic" departLane="best" departSpeed="max"']
            try:
                els = _random_trips(net, work, "pop", 0, 1, 1.0 / (2 * p.vehicles), p.seed, opts)
            except (ScenarioError, ET.ParseError, OSError) as exc:
                last = exc
                continue
            if len(els) >= p.vehicles:
                break
            last = ScenarioError(net, f"only {len(els)} of {p.vehicles} vehicles could be routed")
        else:
            raise ScenarioError(net, f"no background vehicles could be routed: {last}")
    els = _initial(els[: p.vehicles])
    _write_routes(out, els, vtypes_xml())
    return len(els), note


def has_walkable_lanes(net: Path, min_total_m: float = 200.0) -> bool:
    """True when the network's normal edges have at least ``min_total_m`` of lanes pedestrians may use."""
    import sumolib

    total = 0.0
    for edge in sumolib.net.readNet(str(net), withInternal=False).getEdges():
        total += sum(lane.getLength() for lane in edge.getLanes() if lane.allows("pedestrian"))
    return total >= min_total_m


def generate_walkers(net: Path, out: Path, p: Population) -> tuple[int, str]:
    """Pedestrians for an imported town (walks on its sidewalks), or none with the reason."""
    if p.persons <= 0:
        return 0, "no pedestrians asked for"
    if not has_walkable_lanes(net):
        _write_routes(out, [], "")
        return 0, "no pedestrians: the map has no walkable lanes"
    params = TrafficParams(initial_vehicles=0, vehicle_period_s=0.0, initial_bikes=0, bike_period_s=0.0,
                           initial_persons=p.persons, person_period_s=400.0 / p.persons,  # walks last ~400 s
                           end_s=p.duration_s, seed=p.seed)
    try:
        return generate_persons(net, out, params), ""
    except ScenarioError:
        _write_routes(out, [], "")
        return 0, "no pedestrians: randomTrips found no walks on the map's sidewalks"
