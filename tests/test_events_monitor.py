"""The monitor's view of hazard-event actors: DynamicObjectCrossing's parked car is CARLA's static
prop, so hitting it is a layout collision (0.65); an event's driving car stays a vehicle (0.60)."""

from __future__ import annotations

import pytest

from ctxdrive_sumo.monitor import EventType
from ctxdrive_sumo.sim.events import ACTOR_PREFIX, PARKED_ROLE, is_static_prop
from tests.test_monitor_support import EGO_L, actor, drive, ego, make_plan, new_monitor, straight_poses

LANE_Y = -4.8  # WE_1 of the straight net, eastbound


def ram(world, other_id: str):
    """Drive into a standing car with id ``other_id`` 60 m ahead and stay against it for 3 s;
    returns the collision events and the record's IP."""
    plan = make_plan(world, (10, LANE_Y, 0), (290, LANE_Y, 0))
    m = new_monitor(world, plan, criteria=("route_completion", "collision"))
    contact_x = 60.0 - 2.25 - EGO_L / 2 + 0.3
    poses = straight_poses(40.0, contact_x, LANE_Y, 5.0) + [ego(contact_x, LANE_Y, speed=0.0)] * 60
    events, _, _ = drive(m, poses, actors=[actor(other_id, 60.0, LANE_Y)])
    return [e for e in events if e.type.value.startswith("collisions")], m.finish().infraction_penalty


def test_the_parked_car_of_a_crossing_event_is_a_layout_collision(world):
    hits, ip = ram(world, f"{ACTOR_PREFIX}e0003.{PARKED_ROLE}")
    assert [(e.type, e.penalty) for e in hits] == [(EventType.COLLISION_LAYOUT, 0.65)]
    assert ip == pytest.approx(0.65)


@pytest.mark.parametrize("other_id", [f"{ACTOR_PREFIX}e0002.leader", f"{ACTOR_PREFIX}e0003.crossing", "veh.parked"])
def test_other_event_cars_and_background_cars_stay_vehicles(world, other_id):
    hits, ip = ram(world, other_id)
    assert [(e.type, e.penalty) for e in hits] == [(EventType.COLLISION_VEHICLE, 0.6)]
    assert ip == pytest.approx(0.6)


def test_is_static_prop():
    assert is_static_prop("ctxdrive_event.e0010.parked")
    assert not is_static_prop("ctxdrive_event.e0010.crosser") and not is_static_prop("parked")
