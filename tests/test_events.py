"""Hazard events: the events file, its attachment to route plans, and the generator."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from ctxdrive_sumo.errors import ScenarioError
from ctxdrive_sumo.events.spec import EventSpec, attach_events, events_path_for, events_text, read_events
from ctxdrive_sumo.routes import RouteSpec, plan_route
from ctxdrive_sumo.towns.events import generate

REPO = Path(__file__).resolve().parents[1]


def _plan(world, points, route_id="0"):
    return plan_route(world, RouteSpec(route_id, "t", np.array(points, dtype=float)))


def test_events_file_round_trip_and_sidecar_name(tmp_path):
    events = [EventSpec("e1", "FollowLeadingVehicle", 80.0, -4.8, 0.0, 0.0),
              EventSpec("e2", "ControlLoss", 150.0, -4.8, 0.0, 0.0, params=(("steer_std", 0.3),))]
    path = tmp_path / "x.events.json"
    path.write_text(events_text("t", events))
    assert read_events(path) == tuple(events)
    assert events_path_for(Path("/a/town05_long.routes.xml")) == Path("/a/town05_long.events.json")


@pytest.mark.parametrize("doc, problem", [
    ("{", "malformed events file"),
    ('{"events": []}', "not an events file"),
    ('{"format": "ctxdrive-events/1", "events": [{"type": "Meteor", "x": 0, "y": 0, "yaw_deg": 0}]}',
     "unknown type 'Meteor'"),
    ('{"format": "ctxdrive-events/1", "events": [{"type": "ControlLoss", "x": "a", "y": 0, "yaw_deg": 0}]}',
     "event 0 x: expected a number"),
    ('{"format": "ctxdrive-events/1", "events": [{"type": "ControlLoss", "x": 0, "y": 0, "yaw_deg": 0, '
     '"when": 3}]}', "unknown field(s) when"),
])
def test_bad_events_file_names_the_file_and_the_problem(tmp_path, doc, problem):
    path = tmp_path / "bad.events.json"
    path.write_text(doc)
    with pytest.raises(ScenarioError) as err:
        read_events(path)
    assert str(path) in str(err.value) and problem in str(err.value)


def test_trigger_on_the_plan_is_attached_one_off_it_or_against_it_is_not(world):
    plan = _plan(world, [(10, -4.8, 0), (290, -4.8, 0)])  # eastbound, right lane of the straight net
    on = EventSpec("on", "FollowLeadingVehicle", 100.0, -4.8 + 1.5, 0.0, 5.0)  # 1.5 m, 5 deg off: matches
    off = EventSpec("off", "FollowLeadingVehicle", 200.0, -4.8 + 2.5, 0.0, 0.0)  # 2.5 m to the side
    against = EventSpec("against", "ControlLoss", 250.0, -4.8, 0.0, 180.0)  # the other direction
    skew = EventSpec("skew", "ControlLoss", 170.0, -4.8, 0.0, 15.0)  # 15 deg
    attached = attach_events(plan, world, [on, off, against, skew])
    assert [e.spec.event_id for e in attached] == ["on"]
    assert abs(attached[0].s_m - (100.0 - 10.0)) < 2.0


def test_junction_events_need_their_junction(cross):
    east = _plan(cross, [(-140, -4.8, 0), (140, -4.8, 0)])
    right = _plan(cross, [(-140, -4.8, 0), (-1.6, -100, 0)], "r")
    signal = EventSpec("s", "SignalJunctionCrossingRoute", -40.0, -4.8, 0.0, 0.0)
    turning = EventSpec("t", "VehicleTurningRoute", -40.0, -4.8, 0.0, 0.0)
    far = EventSpec("far", "SignalJunctionCrossingRoute", -100.0, -4.8, 0.0, 0.0)  # junction > 45 m ahead
    nosignal = EventSpec("n", "NoSignalJunctionCrossingRoute", -40.0, -4.8, 0.0, 0.0)  # the junction has lights
    assert [e.spec.event_id for e in attach_events(east, cross, [signal, far, nosignal])] == ["s"]
    ev = attach_events(east, cross, [signal])[0]
    assert ev.foe is not None and ev.foe.junction_id == "C" and ev.foe.tls_id == "C"
    assert cross.lanes[ev.foe.from_lane].edge_id in ("NC", "SC")  # it crosses W-E from a side road
    assert attach_events(east, cross, [turning]) == ()  # straight through: no turn
    assert [e.spec.event_id for e in attach_events(right, cross, [turning])] == ["t"]


@pytest.fixture(scope="module")
def town05():
    from ctxdrive_sumo.scenario import load_scenario
    from ctxdrive_sumo.world.map import load_world
    scenario = load_scenario(REPO / "scenarios" / "town05_short.sumocfg")
    world = load_world(scenario.net_path)
    return world, [plan_route(world, s) for s in scenario.read_routes()[:8]]


def test_generator_same_seed_same_events_other_seed_other_events(town05):
    world, plans = town05
    first, again, other = generate(world, plans, 18), generate(world, plans, 18), generate(world, plans, 19)
    assert first and first == again and first != other
    assert len({e.type for e in first}) >= 3
    for e in first:  # every event generated attaches to some route it was placed on
        assert any(attach_events(plan, world, [e]) for plan in plans)


@pytest.mark.parametrize("stem", ["town05_long", "town05_short"])
def test_committed_events_files_are_the_generators(stem, tmp_path):
    from ctxdrive_sumo.scenario import load_scenario
    from ctxdrive_sumo.towns.build import EVENTS_SEED
    from ctxdrive_sumo.towns.events import build_events
    from ctxdrive_sumo.world.map import load_world
    scenario = load_scenario(REPO / "scenarios" / f"{stem}.sumocfg")
    world = load_world(scenario.net_path, scenario.additional_files)
    build_events(scenario.routes_path, world, "town05", EVENTS_SEED, tmp_path / "x.events.json")
    committed = events_path_for(scenario.routes_path)
    assert (tmp_path / "x.events.json").read_bytes() == committed.read_bytes()
    assert len(json.loads(committed.read_text())["events"]) >= 10


@pytest.mark.parametrize("cfg", ["town05_long", "town05_short", "town01_longest6", "town05_longest6",
                                 "town06_longest6"])
def test_no_leading_vehicle_where_the_route_changes_lanes(cfg):
    """A FollowLeadingVehicle's leader keeps its lane: no route meets one on a stretch (10 m
    behind to 75 m ahead of its trigger) where the route's plan changes lanes."""
    from ctxdrive_sumo.events.spec import route_events
    from ctxdrive_sumo.scenario import load_scenario
    from ctxdrive_sumo.towns.events import EventPlacement, changes_lane
    from ctxdrive_sumo.world.map import load_world
    scenario = load_scenario(REPO / "scenarios" / f"{cfg}.sumocfg")
    world = load_world(scenario.net_path)
    plans = [plan_route(world, s) for s in scenario.read_routes()]
    place, leaders = EventPlacement(), 0
    for plan in plans:
        for e in route_events(scenario.routes_path, world, [plan]).get(plan.route_id, ()):
            if e.spec.type == "FollowLeadingVehicle":
                leaders += 1
                assert not changes_lane(world, plan, e.s_m - place.clear_behind_m, e.s_m + place.clear_ahead_m), \
                    (plan.route_id, e.spec.event_id)
    assert leaders >= 1
    if cfg == "town05_long":  # the stretch of route 19 where a leader once braked across the lane change
        route19 = next(p for p in plans if p.route_id == "19")
        assert changes_lane(world, route19, 259.0 - place.clear_behind_m, 259.0 + place.clear_ahead_m)
        assert not changes_lane(world, route19, 0.0, 50.0)  # and a stretch where it keeps its lane
