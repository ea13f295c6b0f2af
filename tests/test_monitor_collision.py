"""Collisions: paired fixtures (must fire / near miss) on the real straight net, with real obstacles."""

from __future__ import annotations

import pytest

from ctxdrive_sumo.monitor import EventType
from ctxdrive_sumo.sim.snapshot import ActorKind
from ctxdrive_sumo.world.map import load_world
from tests.test_monitor_support import EGO_L, actor, drive, ego, make_plan, straight_poses
from tests.test_monitor_support import new_monitor as _new_monitor

LANE_Y = -4.8  # WE_1, the right lane of the eastbound edge


@pytest.fixture(scope="module")
def obstacles_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("obstacles") / "layout.add.xml"
    path.write_text("""<additional>
  <poly id="house" type="building" color="grey" fill="1" shape="150,-8 160,-8 160,-4 150,-4">
    <param key="z" value="0"/><param key="height" value="6"/>
  </poly>
  <poly id="bridge" type="bridge" color="grey" fill="1" shape="200,-10 204,-10 204,10 200,10">
    <param key="z" value="5"/><param key="height" value="1"/>
  </poly>
</additional>""")
    return path


@pytest.fixture(scope="module")
def world(straight_net, obstacles_file):
    return load_world(straight_net, (obstacles_file,))


@pytest.fixture(scope="module")
def plan(world):
    return make_plan(world, (10, LANE_Y, 0), (290, LANE_Y, 0))


def new_monitor(world, plan):
    """Only completion and collisions: the poses below jump along the road, which would end the
    route by deviation under the full set (the full set is exercised in test_monitor_route.py)."""
    return _new_monitor(world, plan, criteria=("route_completion", "collision"))


def collisions(events):
    return [e for e in events if e.type.value.startswith("collisions")]


def ram_and_hold(car_x, hold_ticks, start_x=40.0, speed=5.0):
    """Drive at ``speed`` until the front is 0.3 m into a car whose rear is at car_x - 2.25, then hold."""
    contact_x = car_x - 2.25 - EGO_L / 2 + 0.3
    poses = straight_poses(start_x, contact_x, LANE_Y, speed)
    return poses + [ego(contact_x, LANE_Y, speed=0.0)] * hold_ticks


def test_ramming_a_car_and_staying_in_contact_3s_is_one_collision(world, plan):
    m = new_monitor(world, plan)
    events, _, _ = drive(m, ram_and_hold(60.0, hold_ticks=60), actors=[actor("car1", 60.0, LANE_Y)])
    hits = collisions(events)
    assert [(e.type, e.other_actor_id) for e in hits] == [(EventType.COLLISION_VEHICLE, "car1")]
    assert hits[0].penalty == 0.6 and "type=DEFAULT_VEHTYPE and id=car1" in hits[0].message
    record = m.finish()
    assert record.infraction_penalty == pytest.approx(0.6)


def test_two_distinct_cars_are_two_collisions_ip_036(world, plan):
    m = new_monitor(world, plan)
    cars = [actor("a", 60.0, LANE_Y), actor("b", 70.0, LANE_Y)]
    events, _, _ = drive(m, straight_poses(40.0, 90.0, LANE_Y, 5.0), actors=cars)
    assert [e.other_actor_id for e in collisions(events)] == ["a", "b"]
    assert m.finish().infraction_penalty == pytest.approx(0.36)


def test_car_0_2m_beside_is_no_collision(world, plan):
    m = new_monitor(world, plan)
    gap_y = LANE_Y + 2.13 / 2 + 1.9 / 2 + 0.2
    events, _, _ = drive(m, straight_poses(40.0, 90.0, LANE_Y, 5.0), actors=[actor("side", 65.0, gap_y)])
    assert collisions(events) == []
    assert m.finish().infraction_penalty == 1.0


def test_same_car_again_after_5s_and_5m_counts_again(world, plan):
    # hit, hold 1 s, back off 6 m (location forgotten), wait until > 5 s since the hit, hit again
    m = new_monitor(world, plan)
    car = [actor("car1", 60.0, LANE_Y)]
    first = ram_and_hold(60.0, hold_ticks=20)
    contact_x = first[-1].xy[0]
    back = [ego(contact_x - 6.0, LANE_Y, speed=0.0)] * 100
    events, _, _ = drive(m, first + back + [first[-1]], actors=car)
    assert len(collisions(events)) == 2


def test_same_car_again_within_5s_is_not_counted(world, plan):
    m = new_monitor(world, plan)
    car = [actor("car1", 60.0, LANE_Y)]
    first = ram_and_hold(60.0, hold_ticks=5)
    contact_x = first[-1].xy[0]
    back = [ego(contact_x - 6.0, LANE_Y, speed=0.0)] * 20  # 1 s away, then back into contact
    events, _, _ = drive(m, first + back + [first[-1]] * 5, actors=car)
    assert len(collisions(events)) == 1


def test_second_actor_within_3m_of_a_stored_collision_is_not_counted(world, plan):
    # LB1's location rule: a pedestrian touched 1 m after the car crash is ignored
    m = new_monitor(world, plan)
    actors = [actor("car1", 60.0, LANE_Y), actor("ped", 57.2, LANE_Y - 1.3, kind=ActorKind.PEDESTRIAN,
                                                     length=0.5, width=0.5, height=1.8)]
    events, _, _ = drive(m, ram_and_hold(60.0, hold_ticks=10), actors=actors[:1])
    events2, _, _ = drive(m, [ego(events[0].x_m + 1.0, LANE_Y, speed=0.0)] * 5, start_tick=100, actors=actors)
    assert len(collisions(events)) == 1 and collisions(events2) == []


def test_pedestrian_and_bicycle_classification(world, plan):
    m = new_monitor(world, plan)
    ped = actor("p1", 60.0, LANE_Y, kind=ActorKind.PEDESTRIAN, length=0.5, width=0.5, height=1.8)
    bike = actor("b1", 80.0, LANE_Y, kind=ActorKind.BICYCLE, length=1.6, width=0.65, height=1.7)
    events, _, _ = drive(m, straight_poses(40.0, 100.0, LANE_Y, 5.0), actors=[ped, bike])
    assert [(e.type, e.penalty) for e in collisions(events)] == [
        (EventType.COLLISION_PEDESTRIAN, 0.5), (EventType.COLLISION_VEHICLE, 0.6)]
    assert m.finish().infraction_penalty == pytest.approx(0.3)


def test_actor_far_above_is_no_collision(world, plan):
    m = new_monitor(world, plan)
    overhead = actor("up", 60.0, LANE_Y, z=8.0)  # e.g. on a bridge
    events, _, _ = drive(m, straight_poses(40.0, 80.0, LANE_Y, 5.0), actors=[overhead])
    assert collisions(events) == []


def test_building_overlap_is_a_layout_collision(world, plan):
    m = new_monitor(world, plan)
    # the house spans x 150-160, y -8..-4: the ego (y -4.8) drives into it and is held there
    contact_x = 150.0 - EGO_L / 2 + 0.4
    poses = straight_poses(130.0, contact_x, LANE_Y, 5.0) + [ego(contact_x, LANE_Y, speed=0.0)] * 60
    events, _, _ = drive(m, poses)
    hits = collisions(events)
    assert [(e.type, e.other_actor_id, e.other_actor_type) for e in hits] == [
        (EventType.COLLISION_LAYOUT, "house", "building")]
    assert m.finish().infraction_penalty == pytest.approx(0.65)


def test_stopping_0_2m_before_a_building_and_passing_under_a_bridge_are_no_collision(world, plan):
    m = new_monitor(world, plan)
    stop_x = 150.0 - EGO_L / 2 - 0.2
    poses = straight_poses(130.0, stop_x, LANE_Y, 5.0) + [ego(stop_x, LANE_Y, speed=0.0)] * 20
    events, _, _ = drive(m, poses)
    # the bridge deck is 5-6 m up; the lane's left lane (y -1.6) passes under it
    events2, _, _ = drive(m, straight_poses(190.0, 215.0, -1.6, 5.0), start_tick=1000)
    assert collisions(events) + collisions(events2) == []


def test_sidewalk_is_not_a_collision(world, plan):
    m = new_monitor(world, plan)
    events, _, _ = drive(m, straight_poses(20.0, 120.0, -8.0, 5.0))  # centre on the sidewalk (y -8.4..-6.4)
    assert collisions(events) == []
