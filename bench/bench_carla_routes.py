"""The expert on real CARLA maps: Leaderboard devtest routes and dense Leaderboard-style routes.

    python bench/bench_carla_routes.py [--work /tmp/bench_carla_routes] [--dense 5] [--length-m 1000]

Imports CARLA's Town01, Town04 and Town06 from ../shared/carla with ``sumo-scenario
import-map`` (the Leaderboard's background traffic), imports the devtest routes of those
towns, makes ``--dense`` routes per town on Town01 and Town04 the way the Leaderboard's
public files are made (``routes/synth.py``: a key point every 20-30 m, points inside
junctions, pairs at one place; written in the CARLA frame and imported), drives the expert
over all of them with ``sumo-eval`` and prints every route's status, RC and DS, the cause
of every failure (its infractions), and the share of routes completed (target: >= 90 %).
"""

from __future__ import annotations

import argparse
import csv
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CARLA = REPO.parent / "shared" / "carla"


def _prepare(work: Path, town: str, dense: int, length_m: float, seed: int) -> list[tuple[str, Path]]:
    """Import the town and its route files: [(set name, routes file)]."""
    from ctxdrive_sumo.carla_import import import_map, import_routes
    from ctxdrive_sumo.errors import ScenarioError
    from ctxdrive_sumo.routes.synth import dense_routes, write_carla_routes
    from ctxdrive_sumo.world.map import load_world

    folder = work / town
    if not (folder / f"{town}.sumocfg").exists():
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


def _drive(cfg: Path, routes: Path, out: Path) -> tuple[list[dict], list[dict]]:
    from ctxdrive_sumo.cli.evaluate import main as sumo_eval

    rc = sumo_eval([str(cfg), "--routes", str(routes), "--out", str(out), "-q"])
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
    a = p.parse_args(argv)
    if not (CARLA / "Town01.xodr").exists():
        print(f"{CARLA} is absent", file=sys.stderr)
        return 2
    plan = {"Town01": a.dense, "Town04": a.dense, "Town06": 0}
    total = done = 0
    print(f"{'town':7} {'set':8} {'route':>5} {'status':32} {'RC':>6} {'DS':>6} {'km':>5}  cause")
    for town, dense in plan.items():
        for name, routes in _prepare(a.work, town, dense, a.length_m, a.seed):
            t0 = time.perf_counter()
            rows, events = _drive(a.work / town / f"{town}.sumocfg", routes, a.work / f"run_{town}_{name}")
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
