"""Importing CARLA's towns (../shared/carla): every map imports, checks, and its traffic keeps
a constant population that never freezes."""

from __future__ import annotations

import libsumo
import pytest

from ctxdrive_sumo.carla_import import IMPORT_TIME_TO_TELEPORT_S, LEADERBOARD_VEHICLES
from ctxdrive_sumo.cli.evaluate import main as sumo_eval
from ctxdrive_sumo.cli.scenario_tool import main as sumo_scenario
from ctxdrive_sumo.routes.synth import dense_routes, write_carla_routes
from ctxdrive_sumo.towns import sumo_tools
from ctxdrive_sumo.world.map import load_world
from tests.conftest import SHARED

CARLA = SHARED / "carla"
TOWNS = ("Town01", "Town02", "Town04", "Town06")
#: the population test drives the Leaderboard's counts; the others a smaller one, for speed
SMALL = {"Town02": ["--vehicles", "30", "--persons", "10"], "Town06": ["--vehicles", "40", "--persons", "10"]}


@pytest.fixture(scope="module")
def imported(tmp_path_factory):
    if not (CARLA / "Town01.xodr").exists():
        pytest.skip("../shared/carla is absent")
    root = tmp_path_factory.mktemp("carla_towns")
    out = {}
    for town in TOWNS:
        folder = root / town
        rc = sumo_scenario(["import-map", str(CARLA / f"{town}.xodr"), "--out", str(folder), *SMALL.get(town, [])])
        out[town] = (rc, folder)
    return out


@pytest.mark.parametrize("town", TOWNS)
def test_import_map_every_carla_town_and_sumo_eval_check_accepts_it(imported, town, tmp_path, capsys):
    towns = imported
    rc, folder = towns[town]
    assert rc == 0
    names = sorted(p.name for p in folder.iterdir())
    assert names == sorted(f"{town}{s}" for s in (".net.xml", ".persons.rou.xml", ".sumocfg",
                                                  ".vehicles.rou.xml"))  # no temp folder left
    net = folder / f"{town}.net.xml"
    routes = folder / f"{town}.routes.xml"
    if town == "Town02":  # no devtest route: a dense Leaderboard-style file made on the map
        carla = tmp_path / "dense.xml"
        write_carla_routes(carla, load_world(net), dense_routes(load_world(net), town, 2, 400.0, seed=1))
        args = [str(carla)]
    else:
        args = [str(CARLA / "routes_devtest.xml"), "--town", town]
    assert sumo_scenario(["import-routes", *args, "--net", str(net), "--out", str(routes)]) == 0
    capsys.readouterr()
    assert sumo_eval([str(folder / f"{town}.sumocfg"), "--check"]) == 0
    assert "detour" not in capsys.readouterr().out


def test_import_map_says_what_it_left_out_in_one_line(tmp_path, capsys):
    if not (CARLA / "Town06.xodr").exists():
        pytest.skip("../shared/carla is absent")
    assert sumo_scenario(["import-map", str(CARLA / "Town06.xodr"), "--out", str(tmp_path / "t6"),
                          "--vehicles", "20", "--persons", "5"]) == 0
    lines = capsys.readouterr().out.splitlines()
    (note,) = [ln for ln in lines if ln.startswith("traffic:")]
    assert "no pedestrians" in note and "walkable" in note  # CARLA's Town06 has no sidewalks


def test_failed_import_leaves_the_folder_as_it_was(tmp_path, capsys):
    out = tmp_path / "o"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    bad = tmp_path / "bad.xodr"
    bad.write_text("<OpenDRIVE><road></OpenDRIVE>")
    assert sumo_scenario(["import-map", str(bad), "--out", str(out)]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
    assert [p.name for p in out.iterdir()] == ["keep.txt"] and (out / "keep.txt").read_text() == "mine"


def _drive_traffic(cfg, minutes: float) -> tuple[list[int], float]:
    """Vehicle counts once a minute and the longest time (s) any lane held only standing vehicles."""
    libsumo.start([str(sumo_tools.binary("sumo")), "-c", str(cfg), "--step-length", "0.5", "--no-step-log",
                   "--no-warnings"])
    counts, still, worst = [], {}, 0.0
    try:
        while libsumo.simulation.getTime() < minutes * 60.0:
            libsumo.simulationStep()
            t = libsumo.simulation.getTime()
            if t % 1.0:
                continue
            ids = libsumo.vehicle.getIDList()
            if t % 60.0 == 0:
                counts.append(len(ids))
            occupied, moving = set(), set()
            for v in ids:
                lane = libsumo.vehicle.getLaneID(v)
                occupied.add(lane)
                if libsumo.vehicle.getSpeed(v) > 0.1:
                    moving.add(lane)
            for lane in [la for la in still if la in moving or la not in occupied]:
                del still[lane]
            for lane in occupied - moving:
                worst = max(worst, t - still.setdefault(lane, t))
    finally:
        libsumo.close()
    return counts, worst


@pytest.mark.parametrize("town", ["Town01", "Town04"])
def test_imported_traffic_keeps_its_population_and_never_freezes(imported, town):
    towns = imported
    rc, folder = towns[town]
    assert rc == 0
    counts, worst_still_s = _drive_traffic(folder / f"{town}.sumocfg", minutes=20.0)
    target = LEADERBOARD_VEHICLES[town]
    assert len(counts) == 20
    assert all(abs(c - target) <= 0.1 * target for c in counts), counts
    # no lane holds a standstill queue for more than 120 s (SUMO teleports a vehicle that has stood
    # IMPORT_TIME_TO_TELEPORT_S at the front of its lane, never the ego)
    assert IMPORT_TIME_TO_TELEPORT_S < 120.0 and worst_still_s <= 120.0, worst_still_s


def test_no_background_vehicle_touches_the_ego_at_its_start(imported):
    """The ego's start area is cleared of the vehicles around it and of those SUMO would insert in
    the ego's own step (imported Town01 had one inserted into the ego at t = 0, and one behind it
    at full speed, on one of these routes)."""
    from ctxdrive_sumo.agents.expert import ExpertAgent
    from ctxdrive_sumo.carla_import import import_routes
    from ctxdrive_sumo.hooks import RouteStart, RunInfo
    from ctxdrive_sumo.monitor import Monitor, protocol_config
    from ctxdrive_sumo.monitor.events import EventType
    from ctxdrive_sumo.routes import plan_route
    from ctxdrive_sumo.runner import EpisodeConfig, run_episode
    from ctxdrive_sumo.scenario import load_scenario

    rc, folder = imported["Town01"]
    assert rc == 0
    net = folder / "Town01.net.xml"
    world = load_world(net)
    write_carla_routes(folder / "starts.xml", world, dense_routes(world, "Town01", 5, 1000.0, seed=7))
    import_routes(folder / "starts.xml", net, folder / "starts.routes.xml")
    scenario = load_scenario(folder / "Town01.sumocfg", folder / "starts.routes.xml")
    for spec in scenario.read_routes():
        plan = plan_route(world, spec)
        monitor = Monitor(world, plan, protocol_config("leaderboard-1.0"), scenario.step_length_s)
        run = RunInfo(scenario.name, scenario.cfg_path, folder, "expert", 0, "leaderboard-1.0", (spec.route_id,), 1)
        route = RouteStart(run, spec.route_id, 0, 0, plan, world, monitor.timeout_s)
        outcome = run_episode(scenario, world, route, ExpertAgent(), monitor, None, (), EpisodeConfig(max_ticks=60),
                              scenario.seed)
        hits = [e for e in outcome.record.events if e.type == EventType.COLLISION_VEHICLE]
        assert not hits, (spec.route_id, [(e.sim_time_s, e.other_actor_id) for e in hits])
