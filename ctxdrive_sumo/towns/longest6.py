"""The Longest6-style suite: six 1-2 km routes per town, dense traffic, hazard events.

TransFuser's Longest6 (36 routes, six in each of Town01-06, numbered 0-35 town by town) runs
with dense background traffic and the Leaderboard's scenarios.  Here each town gets a route set
``<town>_longest6`` with ids ``6 k .. 6 k + 5`` (``k`` the town's position in ``TOWN_NAMES``), so
the ids are unique over the whole suite, and its own dense traffic files beside the town's
normal ones.  ``scenarios/longest6.suite`` (hand-written, ``ctxdrive_sumo.suite``) lists the six
sumocfgs.  Files per town, all made with the same generators and fixed seeds as the other
route sets (``sumo-scenario build`` reproduces them byte for byte):

``<town>_longest6.routes.xml``, ``<town>_longest6.vehicles.rou.xml``,
``<town>_longest6.persons.rou.xml``, ``<town>_longest6.sumocfg``, ``<town>_longest6.events.json``.

Dense traffic aims at twice town05_long's vehicles per km of passenger lane
(``TARGET_VEHICLES_PER_LANE_KM``): each town's own population and flows (vehicles, bikes and
pedestrians alike) are scaled by ``target / own density``, kept within 1-2.  town05 gets 2.0,
town03 1.45, town04 1.79, town06 1.6; town01 and town02, whose own traffic is already 2.6-2.8
times town05's density, keep it (1.0: at 2.0 their one-lane grids lock up within 10 minutes).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from ctxdrive_sumo import scenario
from ctxdrive_sumo.towns import TOWN_NAMES
from ctxdrive_sumo.towns.config import TownConfig
from ctxdrive_sumo.towns.egoroutes import RouteSetSpec
from ctxdrive_sumo.towns.traffic import TrafficParams

ROUTES_PER_TOWN = 6
#: town05's 120 initial vehicles on its 24.37 km of passenger lanes, doubled (tests check the 4.92)
REFERENCE_VEHICLES_PER_LANE_KM = 4.92
TARGET_VEHICLES_PER_LANE_KM = 2.0 * REFERENCE_VEHICLES_PER_LANE_KM
MAX_DENSITY_FACTOR = 2.0
SUITE_NAME = "longest6"


def stem(town: str) -> str:
    return f"{town}_{SUITE_NAME}"


def route_set(cfg: TownConfig) -> RouteSetSpec:
    """The town's six routes: 1-2 km (dense-plan length), at least four junctions, a left and a
    right turn each, ids unique over the suite."""
    k = TOWN_NAMES.index(cfg.name)
    return RouteSetSpec(stem(cfg.name), cfg.name, ROUTES_PER_TOWN, 1000.0, 2000.0,
                        first_id=ROUTES_PER_TOWN * k, min_junctions=4, need_turns=True, seed=cfg.seed)


def passenger_lane_km(net) -> float:
    """Length of the passenger lanes of a sumolib ``net`` outside junctions, km."""
    return sum(lane.getLength() for edge in net.getEdges(withInternal=False) for lane in edge.getLanes()
               if lane.allows("passenger")) / 1000.0


def density_factor(p: TrafficParams, lane_km: float) -> float:
    """How much denser the suite's traffic is than the town's own (see the module docstring)."""
    own = p.initial_vehicles / lane_km
    return round(min(MAX_DENSITY_FACTOR, max(1.0, TARGET_VEHICLES_PER_LANE_KM / own)), 2)


def dense_traffic(p: TrafficParams, f: float) -> TrafficParams:
    """``p`` at ``f`` times the population and the flow (same seeds and trip lengths)."""
    return replace(p, initial_vehicles=round(p.initial_vehicles * f), vehicle_period_s=p.vehicle_period_s / f,
                   initial_bikes=round(p.initial_bikes * f), bike_period_s=p.bike_period_s / f,
                   initial_persons=round(p.initial_persons * f), person_period_s=p.person_period_s / f)


def sumocfg_text(town: str, time_to_teleport_s: int) -> str:
    """The town's net and obstacles with the suite's dense traffic files."""
    s = stem(town)
    return scenario.sumocfg_text(f"{town}.net.xml", (f"{s}.vehicles.rou.xml", f"{s}.persons.rou.xml"),
                                 (f"{town}.obstacles.add.xml",), time_to_teleport_s)


def build(cfg: TownConfig, out_dir: Path, graph, elevated: set[str], world, events_seed: int,
          time_to_teleport_s: int, log=print) -> dict[str, Path]:
    """Write the five Longest6 files of ``cfg`` into ``out_dir`` (the town's net is built);
    ``graph`` is the town's RoadGraph and ``world`` its WorldMap.  Returns the files written."""
    from ctxdrive_sumo.towns import egoroutes, traffic
    from ctxdrive_sumo.towns.events import build_events

    s, name = stem(cfg.name), cfg.name
    net_path = out_dir / f"{name}.net.xml"
    files = {f"{s}.{part}": out_dir / f"{s}.{part}" for part in
             ("vehicles.rou.xml", "persons.rou.xml", "routes.xml", "sumocfg", "events.json")}
    factor = density_factor(cfg.traffic, passenger_lane_km(graph.net))
    dense = dense_traffic(cfg.traffic, factor)
    nv = traffic.generate_vehicles(net_path, files[f"{s}.vehicles.rou.xml"], dense)
    npers = traffic.generate_persons(net_path, files[f"{s}.persons.rou.xml"], dense)
    spec = route_set(cfg)
    routes = egoroutes.generate(graph, spec, elevated)
    egoroutes.write(files[f"{s}.routes.xml"], name, routes)
    files[f"{s}.sumocfg"].write_text(sumocfg_text(name, time_to_teleport_s), encoding="utf-8")
    n = build_events(files[f"{s}.routes.xml"], world, name, events_seed, files[f"{s}.events.json"])
    km = sum(p.length_m for _, p, _ in routes) / 1000
    log(f"{s}: {len(routes)} routes, {km:.1f} km, {nv} vehicles, {npers} persons "
        f"(traffic x {factor}), {n} hazard events")
    return files
