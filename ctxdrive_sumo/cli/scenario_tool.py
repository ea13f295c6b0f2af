"""``sumo-scenario``: build and maintain the scenario assets under ``scenarios/``.

Subcommands (one function each, so others can be added beside them):

- ``build [TOWN ...]``: regenerate networks, obstacle files, background traffic, ego route
  sets and sumocfg files from the committed generators (deterministic, seeded).
- ``make-routes [TOWN ...]``: only the ego route sets (and their sumocfg files).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ctxdrive_sumo.errors import UserError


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
    for cfg in _towns(args.towns):
        build_town(cfg, Path(args.out), parts)
    return 0


def cmd_make_routes(args: argparse.Namespace) -> int:
    """Regenerate only the ego route sets and sumocfg files (network must exist)."""
    from ctxdrive_sumo.towns.build import build_town

    for cfg in _towns(args.towns):
        build_town(cfg, Path(args.out), ("routes", "cfg"))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="sumo-scenario", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("build", help="regenerate towns, traffic and route sets")
    p.add_argument("towns", nargs="*", metavar="TOWN", help="town names (default: all)")
    p.add_argument("--out", default="scenarios", help="output folder (default: scenarios)")
    p.add_argument("--parts", default="", help="comma list of net,obstacles,traffic,routes,cfg")
    p.set_defaults(func=cmd_build)
    p = sub.add_parser("make-routes", help="regenerate only the ego route sets")
    p.add_argument("towns", nargs="*", metavar="TOWN")
    p.add_argument("--out", default="scenarios")
    p.set_defaults(func=cmd_make_routes)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except UserError as exc:
        print(f"sumo-scenario: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
