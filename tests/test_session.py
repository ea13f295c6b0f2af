"""The SUMO session on real nets: snapshot conventions, and background traffic seeing the ego."""

from __future__ import annotations

import contextlib
import math

import numpy as np
import pytest

from ctxdrive_sumo.control import Control
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.scenario import load_scenario
from ctxdrive_sumo.sim.dynamics import EgoDynamicsState, EgoVehicleSpec, step_bicycle
from ctxdrive_sumo.sim.session import LIGHT_MARGIN_M, SessionConfig, SumoSession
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


@contextlib.contextmanager
def ego_on_route(scenario, spec: EgoVehicleSpec = EgoVehicleSpec()):
    """A started session with the ego inserted at its first route's start, as the runner does it:
    yields (session, the ego's dynamics state)."""
    plan = plan_route(load_world(scenario.net_path), scenario.read_routes()[0])
    with SumoSession(scenario, SessionConfig(seed=0), spec) as session:
        session.step()
        ego = session.spawn_ego(plan)
        session.step()
        yield session, ego


def test_background_car_follows_the_slow_ego(follow_scenario):
    spec = EgoVehicleSpec()
    with ego_on_route(follow_scenario, spec) as (session, ego):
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
    with ego_on_route(follow_scenario) as (session, ego):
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


def test_snapshot_has_every_light_near_the_ego_and_drops_far_ones(grid_net, tmp_path):
    """Lights are subscribed by distance: every light with a stop line within light_radius_m of
    the ego is in each snapshot, lights far beyond it are not."""
    cfg = nets.write_scenario(tmp_path, "lights", grid_net, {"r": [(4.8, 40, 0), (60, 145.2, 0), (220, 145.2, 0)]})
    scenario = load_scenario(cfg)
    world = load_world(scenario.net_path)
    stops: dict[str, list] = {}
    for link in world.links:
        if link.tls_id:
            stops.setdefault(link.tls_id, []).append(world.lanes[link.from_lane].shape[-1, :2])
    assert len(stops) >= 2
    radius = 40.0
    plan = plan_route(world, scenario.read_routes()[0])
    with SumoSession(scenario, SessionConfig(seed=0, light_radius_m=radius), EgoVehicleSpec()) as session:
        session.step()
        ego = session.spawn_ego(plan)
        session.step()
        dropped = 0
        for tick, i in enumerate(range(0, len(plan), 5)):  # teleport along the route, 5 m a tick
            snap = session.snapshot(tick, ego, Control())
            dist = {tls: min(np.hypot(*(np.array(pts) - snap.ego.xy).T)) for tls, pts in stops.items()}
            assert {t for t, d in dist.items() if d <= radius} <= snap.tls_states.keys()
            assert all(dist[t] <= radius + 2 * LIGHT_MARGIN_M for t in snap.tls_states)
            dropped += len(stops) - len(snap.tls_states)
            x, y, _ = plan.xyz[i]
            ego = EgoDynamicsState(x=float(x), y=float(y), yaw=float(plan.yaw[i]))
            session.apply_ego(ego)
            session.step()
    assert dropped > 0  # far lights were left out


def test_snapshot_of_an_ego_off_the_network(follow_scenario):
    """Off the road SUMO maps the ego to no lane and leaves it out of its own context results:
    the snapshot then reads its z and lane directly, and still sees the actors around it."""
    with ego_on_route(follow_scenario) as (session, ego):
        on_road = session.snapshot(0, ego, Control())
        ego = EgoDynamicsState(x=100.0, y=-30.0, yaw=0.0)  # 28 m south of the road's edge
        session.apply_ego(ego)
        session.step()
        off_road = session.snapshot(1, ego, Control())
    assert on_road.ego.lane_id == "WE_1"
    assert off_road.ego.lane_id == "" and off_road.ego.xy == pytest.approx([100.0, -30.0])
    assert isinstance(off_road.ego.z, float) and isinstance(off_road.ego.lane_pos, float)
    assert off_road.actors.ids == ("walker",)  # 34 m away; the follower is still far behind


def test_sumo_never_teleports_the_ego_standing_longer_than_the_teleport_time(lane_net, tmp_path):
    """The scenario teleports a vehicle that stands 2 s at the front of its lane; the ego stands
    10 s there (it is moved by the evaluator, and a teleport would take it off its route)."""
    cfg = nets.write_scenario(tmp_path, "stand", lane_net, {"0": [(60, -1.6, 0), (480, -1.6, 0)]})
    cfg.write_text(cfg.read_text().replace("</configuration>", "  <processing>\n    <time-to-teleport value=\"2\"/>\n"
                                                             "  </processing>\n</configuration>"))
    with ego_on_route(load_scenario(cfg)) as (session, ego):
        for tick in range(int(10 / 0.05)):
            session.apply_ego(ego)
            session.step()
        snap = session.snapshot(tick, ego, Control())  # raises once the ego has left the simulation
    assert snap.ego.lane_id == "WE_1" and snap.ego.xy == pytest.approx([ego.x, ego.y])


MINOR = """<vType id="car" vClass="passenger" length="4.5"/>
<vehicle id="minor" type="car" depart="0" departPos="20" departSpeed="8"><route edges="SC CN"/></vehicle>"""


def test_a_car_on_the_minor_road_waits_for_the_ego_after_sumo_replaced_its_route(net_dir, tmp_path):
    """moveToXY replaces the ego's SUMO route with the two edges of any connection it maps the ego
    onto; with no edge ahead the ego approaches no junction link, and cars on minor roads pull out
    in front of it. The session gives the ego its plan back, so the minor road yields again."""
    net = nets.build_cross(net_dir, junction_type="priority", name="priocross")  # W-E has priority
    cfg = nets.write_scenario(tmp_path, "minor", net, {"0": [(-120, -4.8, 0), (120, -4.8, 0)]}, MINOR)
    spec = EgoVehicleSpec()
    with ego_on_route(load_scenario(cfg), spec) as (session, ego):
        session.api.vehicle.setRoute("ego", ["WC"])  # what moveToXY leaves: no edge past the junction
        minor_y_as_ego_crosses = None
        for tick in range(int(20 / 0.05)):
            snap = session.snapshot(tick, ego, Control())
            if abs(snap.ego.x) < 2.0 and minor_y_as_ego_crosses is None:
                minor_y_as_ego_crosses = snap.actors.xy[snap.actors.ids.index("minor"), 1]
            ctl = Control(throttle=0.6) if ego.speed_mps < 10.0 else Control(throttle=0.2)
            ego = step_bicycle(ego, ctl, spec, 0.05)
            session.apply_ego(ego)
            session.step()
        assert session.api.vehicle.getRoute("ego")[-1] == "CE"
    # the junction's box spans about y = -8 .. 8: the minor car still stands before it
    assert minor_y_as_ego_crosses is not None and minor_y_as_ego_crosses < -9.0
