"""The SUMO session on real nets: snapshot conventions, and background traffic seeing the ego."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ctxdrive_sumo.control import Control
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.scenario import load_scenario
from ctxdrive_sumo.sim.dynamics import EgoVehicleSpec, step_bicycle
from ctxdrive_sumo.sim.session import SessionConfig, SumoSession
from ctxdrive_sumo.sim.snapshot import ActorKind
from ctxdrive_sumo.world.map import load_world
from tests import nets

FOLLOWER = """<vType id="car" vClass="passenger" length="4.5" lcStrategic="-1"/>
<vehicle id="follower" type="car" depart="0" departPos="5" departSpeed="13"><route edges="WE"/></vehicle>
<person id="walker" depart="0" departPos="120"><walk edges="WE" arrivalPos="300"/></person>"""


@pytest.fixture(scope="module")
def follow_scenario(lane_net, tmp_path_factory):
    folder = tmp_path_factory.mktemp("follow")
    cfg = nets.write_scenario(folder, "follow", lane_net, {"0": [(60, -1.6, 0), (480, -1.6, 0)]}, FOLLOWER)
    return load_scenario(cfg)


def test_background_car_follows_the_slow_ego(follow_scenario):
    world = load_world(follow_scenario.net_path)
    plan = plan_route(world, follow_scenario.read_routes()[0])
    spec = EgoVehicleSpec()
    with SumoSession(follow_scenario, SessionConfig(seed=0), spec) as session:
        session.step()
        ego = session.spawn_ego(plan)
        session.step()
        gaps, follower_speed = [], []
        for tick in range(int(40 / 0.05)):
            snap = session.snapshot(tick, ego, Control())
            assert snap.tick == tick and snap.time_s == pytest.approx(tick * 0.05)
            if "follower" in snap.actors.ids:
                i = snap.actors.ids.index("follower")
                assert snap.actors.kind[i] == ActorKind.CAR
                # centres: the gap between the follower's front and the ego's rear
                gaps.append(snap.ego.xy[0] - spec.length_m / 2 - (snap.actors.xy[i, 0] + 4.5 / 2))
                follower_speed.append(snap.actors.speed[i])
            # the ego crawls at about 2 m/s
            ctl = Control(throttle=0.25) if ego.speed_mps < 2.0 else Control(brake=0.05)
            ego = step_bicycle(ego, ctl, spec, 0.05)
            session.apply_ego(ego)
            session.step()
    assert len(gaps) > 200, "the follower should come close enough to be in the snapshot"
    assert min(gaps) > 0.5  # it never drove into or through the ego
    assert abs(np.mean(follower_speed[-40:]) - ego.speed_mps) < 0.5  # it settled behind at the ego's speed


def test_snapshot_conventions(follow_scenario):
    world = load_world(follow_scenario.net_path)
    plan = plan_route(world, follow_scenario.read_routes()[0])
    with SumoSession(follow_scenario, SessionConfig(seed=0), EgoVehicleSpec()) as session:
        session.step()
        ego = session.spawn_ego(plan)
        session.step()
        snap = None
        for tick in range(60):
            snap = session.snapshot(tick, ego, Control())
            session.step()
    assert snap.ego.lane_id == "WE_1" and snap.ego.xy == pytest.approx([60.0, -1.6])
    assert snap.ego.yaw == pytest.approx(0.0)  # heading east
    ped = np.flatnonzero(snap.actors.is_pedestrian)
    assert len(ped) == 1 and snap.actors.ids[ped[0]] == "walker"
    car = snap.actors.ids.index("follower")
    assert math.cos(snap.actors.yaw[car]) > 0.99  # eastbound
    assert not snap.actors.xy.flags.writeable  # frozen arrays
