"""Hazard events in closed loop on small real nets: each type triggers at its position and
creates its conflict (an agent that never brakes runs into the event's actor), the expert
avoids every one, and the same seed gives the same drive."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ctxdrive_sumo.agents.expert import ExpertAgent
from ctxdrive_sumo.control import Control
from ctxdrive_sumo.evaluation import finalize_record
from ctxdrive_sumo.events.spec import EventSpec, attach_events
from ctxdrive_sumo.hooks import Callback, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.monitor.events import EventType
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.runner import EpisodeConfig, run_routes
from ctxdrive_sumo.scenario import load_scenario
from ctxdrive_sumo.sensors.debug import step_text
from ctxdrive_sumo.sim.events import ACTOR_PREFIX
from ctxdrive_sumo.world.map import load_world
from tests import nets

COLLISIONS = (EventType.COLLISION_PEDESTRIAN, EventType.COLLISION_VEHICLE, EventType.COLLISION_LAYOUT)


class NeverBrakes(ExpertAgent):
    """Steers like the expert and holds 8 m/s whatever is ahead: it never brakes."""

    def run_step(self, obs):
        c = super().run_step(obs)
        return Control(steer=c.steer, throttle=float(np.clip((8.0 - obs.speed_mps) * 0.5 + 0.21, 0.0, 1.0)))


class Trace(Callback):
    """Per tick: time, ego pose and speed, the running event, the event actors (id, x, y, speed),
    and the light states."""

    def __init__(self):
        self.rows, self.overlay = [], []

    def on_step(self, step):
        s = step.snapshot
        actors = [(aid, b[0], b[1], b[8]) for aid, b in zip(s.actors.ids, s.actors.boxes)
                  if aid.startswith(ACTOR_PREFIX)]
        self.rows.append((s.time_s, s.ego.x, s.ego.y, s.ego.speed_mps, step.event, actors, dict(s.tls_states)))
        self.overlay.append(step_text(step, [])[1])  # the debug video's control line


@pytest.fixture(scope="module")
def places(tmp_path_factory):
    """Scenarios: a one-lane straight road (route along y = -1.6), a traffic-light cross and a
    priority cross (routes W -> E straight on the right lane, and W -> S turning right)."""
    d = tmp_path_factory.mktemp("events")
    straight = nets.build_straight(d, lanes=1, name="one", length_m=400.0)
    light = nets.build_cross(d, name="light")
    prio = nets.build_cross(d, junction_type="priority", name="prio")
    east, turn = [(-140, -4.8, 0), (140, -4.8, 0)], [(-140, -4.8, 0), (-1.6, -100, 0)]
    return {"straight": nets.write_scenario(d, "straight", straight, {"0": [(5, -1.6, 0), (390, -1.6, 0)]}),
            "light": nets.write_scenario(d, "light", light, {"0": east}),
            "prio": nets.write_scenario(d, "prio", prio, {"0": east}),
            "turn": nets.write_scenario(d, "turn", light, {"0": turn})}


CASES = {  # type -> (scenario, trigger x, y)
    "FollowLeadingVehicle": ("straight", 80.0, -1.6),
    "DynamicObjectCrossing": ("straight", 80.0, -1.6),
    "SignalJunctionCrossingRoute": ("light", -40.0, -4.8),
    "NoSignalJunctionCrossingRoute": ("prio", -40.0, -4.8),
    "VehicleTurningRoute": ("turn", -40.0, -4.8),
}


def drive(cfg: Path, agent, specs, seed: int = 0):
    scenario = load_scenario(cfg)
    world = load_world(scenario.net_path)
    plans = [plan_route(world, s) for s in scenario.read_routes()]
    events = {p.route_id: attach_events(p, world, specs) for p in plans}
    run = RunInfo(scenario.name, cfg, cfg.parent, "x", seed, "leaderboard-1.0", tuple(p.route_id for p in plans), 1)
    trace = Trace()
    (record,) = run_routes(run, scenario, world, plans, agent,
                           lambda w, p: Monitor(w, p, protocol_config("leaderboard-1.0"), 0.05), None, [trace],
                           EpisodeConfig(events=events), finalize=finalize_record)
    return record, trace, plans[0]


def collisions_with_event_actors(record):
    return [e for e in record.events if e.type in COLLISIONS and e.other_actor_id.startswith(ACTOR_PREFIX)]


@pytest.mark.parametrize("kind", list(CASES))
def test_event_triggers_at_its_position_and_a_never_braking_agent_runs_into_it(places, kind):
    name, x, y = CASES[kind]
    record, trace, plan = drive(places[name], NeverBrakes(), [EventSpec("e1", kind, x, y, 0.0, 0.0)])
    (outcome,) = record.extra["events"]
    assert outcome["triggered"] and outcome["type"] == kind
    start = next(r for r in trace.rows if r[4] == kind)
    assert abs(start[1] - x) < 1.5 + 8.0 * 0.05 + 2.0  # the ego is at the trigger (+ one tick, + the 2 m match)
    hits = collisions_with_event_actors(record)
    assert hits, f"{kind}: the never-braking agent met no event actor: {record.events}"
    assert all(e.tick > outcome["start_tick"] - 1 for e in hits)


@pytest.mark.parametrize("kind", list(CASES))
def test_the_expert_avoids_the_event(places, kind):
    name, x, y = CASES[kind]
    record, trace, _ = drive(places[name], ExpertAgent(), [EventSpec("e1", kind, x, y, 0.0, 0.0)])
    (outcome,) = record.extra["events"]
    assert outcome["triggered"] and outcome["completed"] and outcome["note"] == ""
    assert record.status == "Completed" and record.events == (), record.events
    assert any(r[5] for r in trace.rows)  # its actor was there
    assert sum(line.endswith(f"event: {kind}") for line in trace.overlay) == sum(r[4] == kind for r in trace.rows) > 0


def test_the_expert_waits_for_a_fast_red_light_runner(places):
    """A runner at 12 m/s is beyond the expert's 3 s forecast when the ego must start braking; the
    expert knows event cars ignore the lights and yields to them at the junction."""
    spec = EventSpec("e1", "SignalJunctionCrossingRoute", -40.0, -4.8, 0.0, 0.0, params=(("speed_mps", 12.0),))
    record, trace, _ = drive(places["light"], ExpertAgent(), [spec])
    assert record.status == "Completed" and record.events == ()
    crossing = [r for r in trace.rows if r[5] and abs(r[5][0][2]) < 6.0]  # the runner on the ego's road
    assert crossing and all(r[1] < -8.0 for r in crossing)  # the ego waits before the junction meanwhile


def test_red_light_runner_crosses_on_red_while_the_ego_has_green(places):
    record, trace, plan = drive(places["light"], NeverBrakes(),
                                [EventSpec("e1", "SignalJunctionCrossingRoute", -40.0, -4.8, 0.0, 0.0)])
    ev = attach_events(plan, load_world(load_scenario(places["light"]).net_path),
                       [EventSpec("e1", "SignalJunctionCrossingRoute", -40.0, -4.8, 0.0, 0.0)])[0]
    ego_link = plan.links[ev.link_index]
    inside = [r for r in trace.rows if r[5] and abs(r[5][0][1]) < 8 and abs(r[5][0][2]) < 8]  # foe in the junction
    assert inside
    for row in inside:
        state = row[6]["C"]
        assert state[ego_link.tls_index] == "G" and state[ev.foe.tls_index] == "r"
    assert not [e for e in record.events if e.type == EventType.RED_LIGHT]


def test_control_loss_moves_the_ego_off_its_line_same_seed_same_drive(places):
    spec = [EventSpec("e1", "ControlLoss", 80.0, -1.6, 0.0, 0.0, params=(("steer_std", 0.3),))]
    plain, trace0, _ = drive(places["straight"], ExpertAgent(), [])
    first, trace1, _ = drive(places["straight"], ExpertAgent(), spec, seed=0)
    again, trace2, _ = drive(places["straight"], ExpertAgent(), spec, seed=0)
    other, trace3, _ = drive(places["straight"], ExpertAgent(), spec, seed=1)
    lateral = [max(abs(r[2] + 1.6) for r in t.rows) for t in (trace0, trace1, trace3)]
    assert lateral[0] < 0.05 and lateral[1] > 0.3 and lateral[2] > 0.3
    assert [r[:4] for r in trace1.rows] == [r[:4] for r in trace2.rows]  # same seed, same drive
    assert [r[:4] for r in trace1.rows] != [r[:4] for r in trace3.rows]  # another seed, other noise
    assert first.extra["events"] == again.extra["events"]
    assert "events" not in plain.extra


def test_parked_car_stands_between_the_ego_and_the_pedestrian(places):
    record, trace, _ = drive(places["straight"], ExpertAgent(),
                             [EventSpec("e1", "DynamicObjectCrossing", 80.0, -1.6, 0.0, 0.0)])
    first = next(r for r in trace.rows if r[5])
    ids = {a[0]: a for a in first[5]}
    parked, walker = ids[ACTOR_PREFIX + "e1.parked"], ids[ACTOR_PREFIX + "e1.crosser"]
    assert first[1] < parked[1] < walker[1]  # between the ego and the pedestrian
    assert parked[2] < -1.6 - 1.6 and walker[2] < -1.6 - 1.6  # both beside the lane, on the right


def test_sumo_eval_and_collect_with_an_events_file(places, tmp_path):
    """The events file beside the routes is picked up: events.csv in the run folder, frames flagged
    while the event runs; --no-events leaves it out."""
    import csv
    import json
    import shutil

    from ctxdrive_sumo.cli.evaluate import main
    from ctxdrive_sumo.collect.log import FLAG_EVENT, read_log
    from ctxdrive_sumo.collect.run import CollectOptions, collect
    from ctxdrive_sumo.events.spec import events_text

    folder = tmp_path / "s"
    shutil.copytree(places["straight"].parent, folder, ignore=shutil.ignore_patterns("light*", "prio*", "turn*"))
    cfg = folder / "straight.sumocfg"
    (folder / "straight.events.json").write_text(
        events_text("straight", [EventSpec("e7", "FollowLeadingVehicle", 80.0, -1.6, 0.0, 0.0)]))
    assert main([str(cfg), "--out", str(tmp_path / "run"), "-q"]) == 0
    rows = list(csv.DictReader((tmp_path / "run" / "events.csv").open()))
    assert [(r["route_id"], r["event_id"], r["type"], r["triggered"], r["completed"]) for r in rows] == [
        ("0", "e7", "FollowLeadingVehicle", "1", "1")]
    assert 9.0 < float(rows[0]["start_time_s"]) < float(rows[0]["end_time_s"])
    assert main([str(cfg), "--out", str(tmp_path / "plain"), "--no-events", "-q"]) == 0
    assert not (tmp_path / "plain" / "events.csv").exists()

    (meta,) = collect(CollectOptions(scenarios=(cfg,), out=tmp_path / "data", quiet=True))
    folder = tmp_path / "data" / "straight" / "route0_rep0"
    log = read_log(folder / "log.npz")
    (event,) = json.loads((folder / "meta.json").read_text())["events"]
    flagged = (log.arrays["flags"] & FLAG_EVENT) != 0
    ticks = log.arrays["tick"]
    assert flagged.any() and not flagged.all()
    assert np.all(flagged == ((ticks >= event["start_tick"]) & (ticks < event["end_tick"])))
