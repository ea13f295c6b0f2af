"""Background traffic and the ego on real CARLA maps (../shared/carla): the car behind the ego sees
it as its leader through junctions, so it never drives into the ego from behind."""

from __future__ import annotations

from pathlib import Path

import libsumo
import pytest
import sumolib

from ctxdrive_sumo.agents.expert import ExpertAgent
from ctxdrive_sumo.carla_import import convert_xodr, import_routes
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.monitor.events import EventType
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.routes.synth import dense_routes, write_carla_routes
from ctxdrive_sumo.runner import EpisodeConfig, run_episode
from ctxdrive_sumo.scenario import load_scenario, sumocfg_text
from ctxdrive_sumo.sim.session import EGO_ID, EGO_ROUTE
from ctxdrive_sumo.world.map import load_world
from tests.conftest import SHARED

CARLA = SHARED / "carla"
FOLLOWER = "follower"
#: (town, dense_routes seed, route id, junction kinds passed): ~400 m routes on which SUMO, left to
#: map the ego to the nearest lane, has it on another connection's internal lane for 90 (Town01)
#: and 57 (Town04) ticks
ROUTES = [("Town01", 2, "0", {"traffic_light"}), ("Town04", 3, "1", {"traffic_light", "priority"})]


class _Follower(Callback):
    """Inserts a car 2 m behind the ego on the ego's route at the first tick, and records each tick
    the ego's SUMO lane and whom the follower sees as its leader while it is close behind."""

    def __init__(self, ego_length_m: float):
        self.ego_length_m = ego_length_m
        self.ego_lanes: list[str] = []
        self.close_ticks = self.seen_ticks = 0

    def on_step(self, step) -> None:
        ego = step.snapshot.ego
        self.ego_lanes.append(ego.lane_id)
        v = libsumo.vehicle
        if step.snapshot.tick == 0:
            assert ego.lane_pos >= self.ego_length_m + 2.0  # room behind the ego on its first lane
            v.add(FOLLOWER, EGO_ROUTE, departLane=ego.lane_id.rsplit("_", 1)[1],
                  departPos=str(ego.lane_pos - self.ego_length_m - 2.0), departSpeed="0")
            v.setSpeedFactor(FOLLOWER, 1.2)  # keen to close up
            return
        if FOLLOWER not in v.getIDList():
            return
        if v.getLaneID(FOLLOWER) == ego.lane_id:  # same lane, normal or internal: the ego must be its leader
            self.close_ticks += 1
            leader = v.getLeader(FOLLOWER, 100.0)
            self.seen_ticks += bool(leader) and leader[0] == EGO_ID


@pytest.fixture(scope="module")
def empty_towns(tmp_path_factory):
    """Imported Town01 and Town04 with no background traffic (the follower is the only other car)."""
    if not (CARLA / "Town01.xodr").exists():
        pytest.skip("../shared/carla is absent")
    out = {}
    for town in sorted({r[0] for r in ROUTES}):
        folder = tmp_path_factory.mktemp(town)
        net = convert_xodr(CARLA / f"{town}.xodr", folder / f"{town}.net.xml")
        (folder / "none.rou.xml").write_text("<routes/>\n")
        (folder / f"{town}.sumocfg").write_text(sumocfg_text(net.name, ("none.rou.xml",)))
        out[town] = folder
    return out


@pytest.mark.parametrize(("town", "seed", "route_id", "junction_kinds"), ROUTES)
def test_the_car_behind_sees_the_ego_through_junctions_and_never_hits_it(empty_towns, town, seed, route_id,
                                                                          junction_kinds):
    folder = empty_towns[town]
    net = folder / f"{town}.net.xml"
    world = load_world(net)
    write_carla_routes(folder / "dense.xml", world, dense_routes(world, town, 2, 400.0, seed))
    import_routes(folder / "dense.xml", net, folder / f"{town}.routes.xml")
    scenario = load_scenario(folder / f"{town}.sumocfg")
    plan = plan_route(world, next(s for s in scenario.read_routes() if s.route_id == route_id))
    nodes = sumolib.net.readNet(str(net))
    junctions = {lane[1:].rsplit("_", 2)[0] for lane in plan.lane_ids if lane.startswith(":")}
    assert {nodes.getNode(j).getType() for j in junctions} >= junction_kinds  # signalised, unsignalised

    monitor = Monitor(world, plan, protocol_config("leaderboard-1.0"), scenario.step_length_s)
    run = RunInfo(scenario.name, scenario.cfg_path, Path("."), "expert", 0, "leaderboard-1.0", (route_id,), 1)
    route = RouteStart(run, route_id, 0, 0, plan, world, monitor.timeout_s)
    config = EpisodeConfig()
    follower = _Follower(config.ego.length_m)
    outcome = run_episode(scenario, world, route, ExpertAgent(), monitor, None, (follower,), config, 0)

    assert outcome.record.status == "Completed"
    hits = [e for e in outcome.record.events if e.type == EventType.COLLISION_VEHICLE]
    assert not hits, [(e.sim_time_s, e.other_actor_id) for e in hits]
    # inside junctions SUMO had the ego on the plan's own connection, not on an overlapping one, but
    # for single ticks where its front bumper lies in a gap between two of CARLA's lane pieces
    internal = [lane for lane in follower.ego_lanes if lane.startswith(":")]
    off = [i for i, lane in enumerate(follower.ego_lanes) if lane.startswith(":") and lane not in plan.lane_ids]
    print(f"{len(internal)} ticks on internal lanes, off the plan's: {off}")
    assert len(internal) > 100 and all(b - a > 1 for a, b in zip(off, off[1:])), off
    assert follower.close_ticks > 100 and follower.seen_ticks == follower.close_ticks
