"""Background traffic and the ego on real CARLA maps (../shared/carla): the car behind the ego sees
it as its leader through junctions, so it never drives into the ego from behind."""

from __future__ import annotations

from pathlib import Path

import libsumo
import numpy as np
import pytest
import sumolib

from ctxdrive_sumo.agents.expert import ExpertAgent
from ctxdrive_sumo.carla_import import convert_xodr, import_routes
from ctxdrive_sumo.frames import box_corners
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.monitor.events import EventType
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.routes.plan import RoadOption, RouteSpec
from ctxdrive_sumo.routes.synth import dense_routes, write_carla_routes
from ctxdrive_sumo.routes.xml import write_routes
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


@pytest.fixture(scope="module")
def empty_town06(tmp_path_factory):
    """Imported Town06 (a highway town: five-lane roads, lights) with no background traffic."""
    if not (CARLA / "Town06.xodr").exists():
        pytest.skip("../shared/carla is absent")
    folder = tmp_path_factory.mktemp("Town06")
    net = convert_xodr(CARLA / "Town06.xodr", folder / "Town06.net.xml")
    (folder / "none.rou.xml").write_text("<routes/>\n")
    (folder / "Town06.sumocfg").write_text(sumocfg_text(net.name, ("none.rou.xml",)))
    return folder, load_world(net)


def _drive_town06(folder, world, keypoints, callbacks):
    """The expert over a route through ``keypoints`` (SUMO frame) on the empty Town06: (record, plan)."""
    write_routes(folder / "Town06.routes.xml", [RouteSpec("0", "Town06", np.array(keypoints, float), "")])
    scenario = load_scenario(folder / "Town06.sumocfg")
    plan = plan_route(world, scenario.read_routes()[0])
    monitor = Monitor(world, plan, protocol_config("leaderboard-1.0"), scenario.step_length_s)
    run = RunInfo(scenario.name, scenario.cfg_path, Path("."), "expert", 0, "leaderboard-1.0", ("0",), 1)
    route = RouteStart(run, "0", 0, 0, plan, world, monitor.timeout_s)
    outcome = run_episode(scenario, world, route, ExpertAgent(), monitor, None, callbacks, EpisodeConfig(), 0)
    return outcome.record, plan


class _Closer(Callback):
    """At the first tick, a car on the lane to the ego's right, ``behind_m`` behind it at 13 m/s
    (SUMO sees the ego as its leader only once SUMO maps the ego to that lane); records the ticks
    at which the ego's front bumper is over that lane while the car is still behind it."""

    def __init__(self, behind_m: float):
        self.behind_m, self.early_ticks = behind_m, []

    def on_step(self, step) -> None:
        v, ego = libsumo.vehicle, step.snapshot.ego
        if step.snapshot.tick == 0:
            libsumo.route.add("closer_route", ["-50", "54"])
            v.add("closer", "closer_route", departLane="2", departPos=str(ego.lane_pos - self.behind_m),
                  departSpeed="13")
            return
        if "closer" in v.getIDList() and v.getRoadID("closer") == "-50" and ego.lane_id == "-50_2" \
                and v.getLanePosition("closer") < ego.lane_pos:
            self.early_ticks.append(step.snapshot.tick)


def test_the_expert_waits_to_change_lanes_for_a_car_closing_in_on_the_target_lane(empty_town06):
    """A change right at the route's start, into the lane of a car 35 m behind at 13 m/s: the
    expert waits in its own lane until the car has passed, then changes (no contact)."""
    folder, world = empty_town06
    keypoints = [(432.5, 423.0, 0.0), (420.5, 426.5, 0.0), (387.5, 426.4, 0.0)]  # -50_3 -> -50_2, westward
    closer = _Closer(35.0)
    record, plan = _drive_town06(folder, world, keypoints, (closer,))
    assert plan.lane_ids[0] == "-50_3" and plan.lane_ids[-1] == "-50_2"
    assert record.status == "Completed"
    assert not [e for e in record.events if e.type == EventType.COLLISION_VEHICLE]
    assert not closer.early_ticks  # it never moved over into the car's lane ahead of the car


class _LateCloser(Callback):
    """When the ego, driving west on ``lane`` (-50_3), is ``before_m`` short of ``change_x`` (where
    its plan starts to change into -50_2; negative: past it), a car appears on -50_2 ``behind_m`` behind it at 13 m/s;
    records how far the ego's box reaches over lane -50_3's edge toward -50_2 while that car is
    still behind it."""

    def __init__(self, lane, change_x: float, before_m: float, behind_m: float):
        shape = lane.shape[::-1]  # westward: x ascending for np.interp
        self.edge_y = lambda x: float(np.interp(x, shape[:, 0], shape[:, 1])) + 0.5 * lane.width_m
        self.change_x, self.before_m, self.behind_m = change_x, before_m, behind_m
        self.spawned, self.over_m = False, []

    def on_step(self, step) -> None:
        v, ego = libsumo.vehicle, step.snapshot.ego
        if not self.spawned and ego.lane_id == "-50_3" and ego.x <= self.change_x + self.before_m:
            libsumo.route.add("closer_route", ["-50", "54"])
            v.add("closer", "closer_route", departLane="2", departPos=str(ego.lane_pos - self.behind_m),
                  departSpeed="13")
            self.spawned = True
        elif self.spawned and "closer" in v.getIDList() and v.getPosition("closer")[0] > ego.x + 0.5 * ego.length:
            corners = box_corners((ego.x, ego.y), ego.yaw, ego.length, ego.width)[0]
            self.over_m.append(float(corners[:, 1].max()) - self.edge_y(ego.x))


def test_the_expert_waiting_to_change_lanes_keeps_to_its_own_lane(empty_town06):
    """Just past the start of a change, before its box has reached over its lane's edge, a car
    closes in on the target lane from behind: the expert brakes and waits inside its own lane (it used to go on steering along the plan's shift
    while braking and stand across the lane edge, where SUMO's car, passing, cut back into it:
    Town05 route 20), then changes behind the car."""
    folder, world = empty_town06
    keypoints = [(478.0, 423.1, 0.0), (420.5, 426.5, 0.0), (387.5, 426.4, 0.0)]  # -50_3 -> -50_2, westward
    write_routes(folder / "Town06.routes.xml", [RouteSpec("0", "Town06", np.array(keypoints, float), "")])
    plan = plan_route(world, load_scenario(folder / "Town06.sumocfg").read_routes()[0])
    start = int(np.flatnonzero(np.isin(plan.options, (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT)))[0])
    closer = _LateCloser(world.lanes["-50_3"], float(plan.xyz[start, 0]), before_m=-1.0, behind_m=12.0)
    record, _ = _drive_town06(folder, world, keypoints, (closer,))
    assert record.status == "Completed" and closer.spawned and len(closer.over_m) > 10
    assert not [e for e in record.events if e.type == EventType.COLLISION_VEHICLE]
    assert max(closer.over_m) < 0.0, max(closer.over_m)  # the box stayed inside -50_3 while the car was behind


class _RedLight(Callback):
    """Holds light 763 red for the first ``hold_s`` seconds, then green for the ego's link; records
    the ticks at which SUMO has the ego inside junction 763 while it is held red."""

    def __init__(self, hold_s: float):
        self.hold_s, self.entered_red = hold_s, []

    def on_step(self, step) -> None:
        t = step.snapshot.tick * step.snapshot.step_length_s
        if step.snapshot.tick == 0:
            libsumo.trafficlight.setRedYellowGreenState("763", "r" * 12)
        elif abs(t - self.hold_s) < 1e-9:
            libsumo.trafficlight.setRedYellowGreenState("763", "G" * 6 + "r" * 6)
        if t < self.hold_s and step.snapshot.ego.lane_id.startswith(":763_"):
            self.entered_red.append(step.snapshot.tick)


def test_the_expert_stops_for_a_light_just_beyond_a_junction_that_only_continues_the_lanes(empty_town06):
    """CARLA cuts roads into pieces joined by junctions without lights: on Town06 the stop line of
    light 763 lies 0.6 m beyond such a junction (69.59); the expert stops for it on red."""
    folder, world = empty_town06
    keypoints = [(205.6, 399.3, 0.0), (228.1, 357.9, 0.0), (250.0, 357.9, 0.0)]  # -59_2 .. left turn .. -13_4
    light = _RedLight(15.0)
    record, plan = _drive_town06(folder, world, keypoints, (light,))
    assert {"69.59", "763"} <= {lid[1:].rsplit("_", 2)[0] for lid in plan.lane_ids if lid.startswith(":")}
    assert record.status == "Completed"
    assert not [e for e in record.events if e.type == EventType.RED_LIGHT]
    assert not light.entered_red
