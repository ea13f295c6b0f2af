"""Build a town's scenario files from its generator (deterministic, seeded).

Outputs in ``out_dir`` (normally ``scenarios/``):
``src/<town>/`` (plain XML + ``.netccfg``), ``<town>.net.xml``, ``<town>.obstacles.add.xml``,
``<town>.vehicles.rou.xml``, ``<town>.persons.rou.xml``, and per route set
``<stem>.sumocfg`` + ``<stem>.routes.xml`` + ``<stem>.events.json`` (hazard events, ``towns/events.py``),
and the town's part of the Longest6-style suite (``towns/longest6.py``: ``<town>_longest6.*`` with
its dense traffic).
"""

from __future__ import annotations

from pathlib import Path

from ctxdrive_sumo import scenario
from ctxdrive_sumo.towns import egoroutes, obstacles, sumo_tools, traffic
from ctxdrive_sumo.towns.config import TownConfig
from ctxdrive_sumo.towns.roadgraph import RoadGraph

PARTS = ("net", "obstacles", "traffic", "routes", "cfg", "events", "longest6")
TIME_TO_TELEPORT_S = 240
EVENTS_SEED = 18  # the hazard events' placement (towns/events.py)


def read_net(path: Path):
    """A sumolib net with internal lanes (imported lazily)."""
    import sumolib

    return sumolib.net.readNet(str(path), withInternal=True)


def build_town(cfg: TownConfig, out_dir: Path, parts: tuple[str, ...] = PARTS,
               log=print) -> dict[str, Path]:
    """Build the requested ``parts`` of ``cfg`` into ``out_dir``; returns the files written."""
    out_dir.mkdir(parents=True, exist_ok=True)
    name = cfg.name
    net_path = out_dir / f"{name}.net.xml"
    files: dict[str, Path] = {}
    if "net" in parts:
        netccfg = cfg.build_spec().write(out_dir / "src" / name)
        sumo_tools.netconvert(netccfg, net_path)
        files["net"] = net_path
        log(f"{name}: network -> {net_path}")
    net = None
    if "obstacles" in parts:
        net = net or read_net(net_path)
        obs = obstacles.generate(net, cfg.obstacles, cfg.seed)
        files["obstacles"] = out_dir / f"{name}.obstacles.add.xml"
        obstacles.write(obs, files["obstacles"])
        log(f"{name}: {len(obs)} obstacles")
    if "traffic" in parts:
        files["vehicles"] = out_dir / f"{name}.vehicles.rou.xml"
        files["persons"] = out_dir / f"{name}.persons.rou.xml"
        nv = traffic.generate_vehicles(net_path, files["vehicles"], cfg.traffic)
        npers = traffic.generate_persons(net_path, files["persons"], cfg.traffic)
        log(f"{name}: {nv} vehicles, {npers} persons")
    if "routes" in parts:
        net = net or read_net(net_path)
        graph = RoadGraph(net)
        elevated = {e for e, edge in graph.edges.items() if edge.getType() in cfg.elevated_types}
        for spec in cfg.route_sets:
            routes = egoroutes.generate(graph, spec, elevated)
            files[spec.stem] = out_dir / f"{spec.stem}.routes.xml"
            egoroutes.write(files[spec.stem], name, routes)
            km = sum(p.length_m for _, p, _ in routes) / 1000
            log(f"{spec.stem}: {len(routes)} routes, {km:.1f} km")
    if "cfg" in parts:
        for spec in cfg.route_sets:
            path = out_dir / f"{spec.stem}.sumocfg"
            path.write_text(sumocfg_text(name), encoding="utf-8")
            files[f"{spec.stem}.sumocfg"] = path
    if "events" in parts:
        from ctxdrive_sumo.towns.events import build_events
        from ctxdrive_sumo.world.map import load_world
        world = load_world(net_path)
        for spec in cfg.route_sets:
            path = files[f"{spec.stem}.events"] = out_dir / f"{spec.stem}.events.json"
            n = build_events(out_dir / f"{spec.stem}.routes.xml", world, name, EVENTS_SEED, path)
            log(f"{spec.stem}: {n} hazard events")
    if "longest6" in parts:
        from ctxdrive_sumo.towns import longest6
        from ctxdrive_sumo.world.map import load_world
        net = net or read_net(net_path)
        graph = RoadGraph(net)
        elevated = {e for e, edge in graph.edges.items() if edge.getType() in cfg.elevated_types}
        files.update(longest6.build(cfg, out_dir, graph, elevated, load_world(net_path), EVENTS_SEED,
                                    TIME_TO_TELEPORT_S, log))
    return files


def sumocfg_text(town: str) -> str:
    """The plain SUMO configuration of ``town`` (opens unchanged in sumo and sumo-gui)."""
    return scenario.sumocfg_text(f"{town}.net.xml", (f"{town}.vehicles.rou.xml", f"{town}.persons.rou.xml"),
                                 (f"{town}.obstacles.add.xml",), TIME_TO_TELEPORT_S)
