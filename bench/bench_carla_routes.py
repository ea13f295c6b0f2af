"""The expert on real CARLA maps: Leaderboard devtest routes and dense Leaderboard-style routes.

    python bench/bench_carla_routes.py [--work /tmp/bench_carla_routes] [--dense 5] [--length-m 1000]
        [--towns Town06] [--sets devtest] [--route-ids 3]

Imports CARLA's Town01, Town04 and Town06 from ../shared/carla with ``sumo-scenario
import-map`` (the Leaderboard's background traffic), imports the devtest routes of those
towns, makes ``--dense`` routes per town on Town01 and Town04 the way the Leaderboard's
public files are made (``routes/synth.py``: a key point every 20-30 m, points inside
junctions, pairs at one place; written in the CARLA frame and imported), drives the expert
over all of them with ``sumo-eval`` and prints every route's status, RC and DS, the cause
of every failure (its infractions), and the share of routes completed (target: >= 90 %).
``--towns``, ``--sets`` and ``--route-ids`` drive a part of it (one failing route alone). A town
already imported into ``--work`` is imported again when its sumocfg's gridlock rules differ from
the importer's.
"""

from __future__ import annotations

import argparse
import csv
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CARLA = REPO.parent / "shared" / "carla"


def _is_current(cfg: Path) -> bool:
    """Whether the imported town's sumocfg exists and has the importer's gridlock rules."""
    from ctxdrive_sumo.carla_import import (
        IMPORT_IGNORE_JUNCTION_BLOCKER_S,
        IMPORT_TIME_TO_TELEPORT_S,
    )

    if not cfg.exists():
        return False
    text = cfg.read_text(encoding="utf-8")
    return (f'<time-to-teleport value="{IMPORT_TIME_TO_TELEPORT_S}"/>' in text
            and f'<ignore-junction-blocker value="{IMPORT_IGNORE_JUNCTION_BLOCKER_S}"/>' in text)


def _prepare(work: Path, town: str, dense: int, length_m: float, seed: int) -> list[tuple[str, Path]]:
    """Import the town and its route files: [(set name, routes file)]."""
    from ctxdrive_sumo.carla_import import import_map, import_routes
    from ctxdrive_sumo.errors import ScenarioError
    from ctxdrive_sumo.routes.synth import dense_routes, write_carla_routes
    from ctxdrive_sumo.world.map import load_world

    folder = work / town
    if not _is_current(folder / f"{town}.sumocfg"):
        import_map(CARLA / f"{town}.xodr", folder)
    net = folder / f"{town}.net.xml"
    sets = []
    try:
        import_routes(CARLA / "routes_devtest.xml", net, folder / "devtest.routes.xml", town=town)
        sets.append(("devtest", folder / "devtest.routes.xml"))
    except ScenarioError:
        pass  # no devtest route on this town
    if dense:
        world = load_world(net)
        write_carla_routes(folder / "dense.carla.xml", world, dense_routes(world, town, dense, length_m, seed))
        import_routes(folder / "dense.carla.xml", net, folder / "dense.routes.xml")
        sets.append(("dense", folder / "dense.routes.xml"))
    return sets


def _drive(cfg: Path, routes: Path, out: Path, route_ids: str | None) -> tuple[list[dict], list[dict]]:
    import shutil

    from ctxdrive_sumo.cli.evaluate import main as sumo_eval

    shutil.rmtree(out, ignore_errors=True)  # a fresh run folder: sumo-eval refuses to overwrite one
    rc = sumo_eval([str(cfg), "--routes", str(routes), "--out", str(out), "-q",
                    *(["--route-ids", route_ids] if route_ids else [])])
    if rc not in (0, 1):
        raise SystemExit(f"sumo-eval failed on {cfg} {routes} (exit {rc})")
    with open(out / "routes.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    events = []
    if (out / "infractions.csv").exists():
        with open(out / "infractions.csv", newline="") as f:
            events = list(csv.DictReader(f))
    return rows, events


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--work", type=Path, default=Path("/tmp/bench_carla_routes"))
    p.add_argument("--dense", type=int, default=5, help="dense routes per town (Town01, Town04)")
    p.add_argument("--length-m", type=float, default=1000.0)
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--towns", default="Town01,Town04,Town06", help="comma list (default: all three)")
    p.add_argument("--sets", default="devtest,dense", help="comma list of route sets (default: both)")
    p.add_argument("--route-ids", help="sumo-eval's --route-ids within each set driven (default: all)")
    a = p.parse_args(argv)
    if not (CARLA / "Town01.xodr").exists():
        print(f"{CARLA} is absent", file=sys.stderr)
        return 2
    towns, sets = a.towns.split(","), a.sets.split(",")
    plan = {town: dense for town, dense in {"Town01": a.dense, "Town04": a.dense, "Town06": 0}.items()
            if town in towns}
    total = done = 0
    print(f"{'town':7} {'set':8} {'route':>5} {'status':32} {'RC':>6} {'DS':>6} {'km':>5}  cause")
    for town, dense in plan.items():
        for name, routes in _prepare(a.work, town, dense if "dense" in sets else 0, a.length_m, a.seed):
            if name not in sets:
                continue
            t0 = time.perf_counter()
            rows, events = _drive(a.work / town / f"{town}.sumocfg", routes, a.work / f"run_{town}_{name}",
                                  a.route_ids)
            for r in rows:
                total += 1
                done += r["status"] == "Completed"
                mine = [e for e in events if e["route_id"] == r["route_id"]]
                cause = "; ".join(f"{e['type']} t={float(e['sim_time_s']):.1f}s {e['other_actor_type']}".strip()
                                  for e in mine) or "-"
                print(f"{town:7} {name:8} {r['route_id']:>5} {r['status'][:32]:32} "
                      f"{float(r['route_completion']):6.1f} {float(r['driving_score']):6.1f} "
                      f"{float(r['dense_route_length_m']) / 1000:5.2f}  {cause}", flush=True)
            print(f"# {town} {name}: {len(rows)} routes in {time.perf_counter() - t0:.0f} s wall", flush=True)
    print(f"completed {done} of {total} routes ({100.0 * done / max(total, 1):.0f} %; target >= 90 %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
