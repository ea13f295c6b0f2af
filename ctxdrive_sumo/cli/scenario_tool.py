"""``sumo-scenario``: build and maintain the scenario assets under ``scenarios/``.

Subcommands (one function each, so others can be added beside them):

- ``build [TOWN ...]``: regenerate networks, obstacle files, background traffic, ego route
  sets and sumocfg files from the committed generators (deterministic, seeded).
- ``make-routes [TOWN ...]``: only the ego route sets (and their sumocfg files).
- ``import-map TownXX.xodr --out DIR``: a CARLA OpenDRIVE map -> SUMO network, background
  traffic and a sumocfg (see ``ctxdrive_sumo/carla_import.py``).
- ``import-routes routes.xml --net X.net.xml --out X.routes.xml``: a Leaderboard route file
  in the CARLA frame -> our sidecar in the SUMO frame.
- ``check SCENARIO``: plan and describe every route of a sumocfg or a suite without driving
  it (``sumo-eval SCENARIO --check``).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ctxdrive_sumo.errors import UserError, run_command
from ctxdrive_sumo.paths import writable_dir, writable_file_parent


def _towns(names: list[str]) -> list:
    from ctxdrive_sumo import towns

    try:
        return [towns.load(n) for n in (names or towns.TOWN_NAMES)]
    except KeyError as exc:
        raise UserError(str(exc.args[0])) from exc


def cmd_build(args: argparse.Namespace) -> int:
    """Rebuild every part of the named towns (all towns when none is named)."""
    from ctxdrive_sumo.towns.build import PARTS, build_town

    parts = tuple(args.parts.split(",")) if args.parts else PARTS
    unknown = set(parts) - set(PARTS)
    if unknown:
        raise UserError(f"unknown parts {sorted(unknown)}; known: {','.join(PARTS)}")
    towns = _towns(args.towns)
    out = writable_dir(Path(args.out), "--out")
    for cfg in towns:
        build_town(cfg, out, parts)
    return 0


def cmd_make_routes(args: argparse.Namespace) -> int:
    """Regenerate only the ego route sets and sumocfg files (network must exist)."""
    from ctxdrive_sumo.towns.build import build_town

    towns = _towns(args.towns)
    out = writable_dir(Path(args.out), "--out")
    for cfg in towns:
        build_town(cfg, out, ("routes", "cfg"))
    return 0


def cmd_import_map(args: argparse.Namespace) -> int:
    """CARLA OpenDRIVE map -> <name>.net.xml, traffic, <name>.sumocfg in --out."""
    from ctxdrive_sumo.carla_import import import_map

    out = writable_dir(Path(args.out), "--out")
    m = import_map(Path(args.xodr), out, args.name, vehicles=args.vehicles, persons=args.persons,
                   seed=args.seed)
    print(f"wrote {m.net}, {m.vehicles.name}, {m.persons.name}, {m.sumocfg.name} "
          f"({m.vehicle_count} vehicles driving from t = 0, {m.person_count} pedestrian walks)")
    if m.notes:
        print("traffic: " + "; ".join(m.notes))
    print(f"next: sumo-scenario import-routes ROUTES.xml --net {m.net} --out {m.sumocfg.with_suffix('')}.routes.xml")
    return 0


def cmd_import_routes(args: argparse.Namespace) -> int:
    """Leaderboard route file (CARLA frame) -> sidecar (SUMO frame), ids and towns kept."""
    from ctxdrive_sumo.carla_import import import_routes

    routes = import_routes(Path(args.routes), Path(args.net), writable_file_parent(Path(args.out), "--out"),
                           town=args.town)
    print(f"wrote {len(routes)} route(s) to {args.out}")
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    """``sumo-eval SCENARIO --check``: plan and describe every route of a sumocfg or a suite."""
    from ctxdrive_sumo.cli.evaluate import parse_options, run
    return run(parse_options([args.scenario, "--check", *(["--routes", args.routes] if args.routes else [])]))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="sumo-scenario", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("build", help="regenerate towns, traffic and route sets")
    p.add_argument("towns", nargs="*", metavar="TOWN", help="town names (default: all)")
    p.add_argument("--out", default="scenarios", help="output folder (default: scenarios)")
    p.add_argument("--parts", default="", help="comma list of net,obstacles,traffic,routes,cfg,events")
    p.set_defaults(func=cmd_build)
    p = sub.add_parser("make-routes", help="regenerate only the ego route sets")
    p.add_argument("towns", nargs="*", metavar="TOWN")
    p.add_argument("--out", default="scenarios")
    p.set_defaults(func=cmd_make_routes)
    p = sub.add_parser("import-map", help="CARLA OpenDRIVE map -> SUMO network, traffic and sumocfg")
    p.add_argument("xodr", help="TownXX.xodr")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--name", help="file stem (default: the .xodr stem)")
    p.add_argument("--vehicles", type=int, help="background vehicles, kept driving (default: the Leaderboard's "
                                                "count for the town, e.g. Town01 120, Town04 200, Town06 150; else 120)")
    p.add_argument("--persons", type=int, default=60, help="pedestrians at t = 0")
    p.add_argument("--seed", type=int, default=1, help="seed of the traffic generation")
    p.set_defaults(func=cmd_import_map)
    p = sub.add_parser("import-routes", help="Leaderboard route file (CARLA frame) -> sidecar (SUMO frame)")
    p.add_argument("routes", help="e.g. routes_devtest.xml")
    p.add_argument("--net", required=True, help="the SUMO network the routes are for (its netOffset is used)")
    p.add_argument("--out", required=True, help="the sidecar to write, <stem>.routes.xml beside <stem>.sumocfg")
    p.add_argument("--town", help="keep only the routes of this town (e.g. Town01)")
    p.set_defaults(func=cmd_import_routes)
    p = sub.add_parser("check", help="plan and describe a scenario's routes without driving them")
    p.add_argument("scenario", help="a sumocfg or a .suite")
    p.add_argument("--routes", help="ego route file instead of the sidecar")
    p.set_defaults(func=cmd_check)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return run_command("sumo-scenario", lambda: args.func(args))
