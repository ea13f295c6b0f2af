"""Red lights and stop signs: paired fixtures on the real cross nets (traffic light / all-way stop)."""

from __future__ import annotations

import pytest

from ctxdrive_sumo.monitor import EventType
from ctxdrive_sumo.world.map import load_world
from tests.test_monitor_support import EGO_L, drive, ego, make_plan, new_monitor, straight_poses

LANE_Y = -4.8  # WC_1 -> CE_1, straight through C
STOP_X = -7.2  # end of WC_1: the stop line
STRAIGHT, RIGHT = 11, 10  # tls link indices of WC_1 -> CE_1 and WC_1 -> CS_1


def tls(**at) -> dict:
    """All 14 links of light C red, except ``{index: state}`` overrides given as i11='G'."""
    s = ["r"] * 14
    for key, value in at.items():
        s[int(key[1:])] = value
    return {"C": "".join(s)}


@pytest.fixture(scope="module")
def stopcross(stop_net):
    return load_world(stop_net)


@pytest.fixture(scope="module")
def plan(cross):
    return make_plan(cross, (-120, LANE_Y, 0), (120, LANE_Y, 0))


@pytest.fixture(scope="module")
def stop_plan(stopcross):
    return make_plan(stopcross, (-120, LANE_Y, 0), (120, LANE_Y, 0))


def of(events, event_type):
    return [e for e in events if e.type == event_type]


def through(y=LANE_Y, speed=5.0, lane_id=""):
    return straight_poses(-118.0, 30.0, y, speed, lane_id=lane_id)


# -- red light ----------------------------------------------------------------------------
def test_stopping_1m_before_red_stop_line_is_no_infraction(cross, plan):
    m = new_monitor(cross, plan)
    centre_x = STOP_X - 1.0 - EGO_L / 2
    poses = straight_poses(-118.0, centre_x, LANE_Y, 5.0) + [ego(centre_x, LANE_Y, speed=0.0)] * 40
    events, _, _ = drive(m, poses, tls=tls())
    assert of(events, EventType.RED_LIGHT) == []


def test_rear_crossing_on_red_is_one_infraction(cross, plan):
    m = new_monitor(cross, plan)
    events, _, _ = drive(m, through(), tls=tls())
    reds = of(events, EventType.RED_LIGHT)
    assert len(reds) == 1 and reds[0].other_actor_id == "C@WC" and reds[0].penalty == 0.7
    # it fired when the rear crossed the line: the centre is 0.8..1 half-length + 1 m past it
    assert reds[0].x_m == pytest.approx(STOP_X) and "Agent ran a red light C@WC" in reds[0].message
    assert m.finish().infraction_penalty == pytest.approx(0.7)


def test_front_over_the_line_but_rear_behind_is_no_infraction(cross, plan):
    m = new_monitor(cross, plan)
    centre_x = STOP_X + 0.5 - EGO_L / 2  # front bumper 0.5 m over the line, then it stops
    poses = straight_poses(-118.0, centre_x, LANE_Y, 5.0) + [ego(centre_x, LANE_Y, speed=0.0)] * 40
    events, _, _ = drive(m, poses, tls=tls())
    assert of(events, EventType.RED_LIGHT) == []


@pytest.mark.parametrize("state", ["y", "Y", "G", "g", "o", "O"])
def test_crossing_on_yellow_green_or_off_is_no_infraction(cross, plan, state):
    m = new_monitor(cross, plan)
    events, _, _ = drive(m, through(), tls=tls(**{f"i{STRAIGHT}": state}))
    assert of(events, EventType.RED_LIGHT) == []


def test_red_straight_counts_even_when_the_right_turn_is_green(cross, plan):
    m = new_monitor(cross, plan)
    events, _, _ = drive(m, through(), tls=tls(**{f"i{RIGHT}": "G"}))
    assert len(of(events, EventType.RED_LIGHT)) == 1


def test_turning_right_on_a_green_right_arrow_is_no_infraction(cross, plan):
    # the ego's SUMO lane is the right-turn internal lane: that link's state governs
    m = new_monitor(cross, plan)
    events, _, _ = drive(m, through(lane_id=":C_10_0"), tls=tls(**{f"i{RIGHT}": "G"}))
    assert of(events, EventType.RED_LIGHT) == []


def test_red_in_the_adjacent_lane_off_the_route_counts(cross, plan):
    m = new_monitor(cross, plan)
    events, _, _ = drive(m, through(y=-1.6), tls=tls(**{f"i{STRAIGHT}": "G"}))  # WC_2's light (12) is red
    assert len(of(events, EventType.RED_LIGHT)) == 1


def test_same_light_counts_once_when_crossed_twice(cross, plan):
    m = new_monitor(cross, plan)
    fwd = straight_poses(-118.0, 0.0, LANE_Y, 5.0)
    back = [ego(x, LANE_Y, speed=-2.0) for x in (0.0 - 0.1 * i for i in range(120))]  # reverse to -12 m
    again = straight_poses(-12.0, 10.0, LANE_Y, 5.0)
    events, _, _ = drive(m, fwd + back + again, tls=tls())
    assert len(of(events, EventType.RED_LIGHT)) == 1


# -- stop signs ---------------------------------------------------------------------------
def test_passing_a_stop_without_stopping_is_one_infraction(stopcross, stop_plan):
    m = new_monitor(stopcross, stop_plan)
    events, _, _ = drive(m, through())
    stops = of(events, EventType.STOP_SIGN)
    assert len(stops) == 1 and stops[0].other_actor_id == "C@WC" and stops[0].penalty == 0.8
    assert m.finish().infraction_penalty == pytest.approx(0.8)


def test_stopping_in_the_zone_then_going_is_no_infraction(stopcross, stop_plan):
    m = new_monitor(stopcross, stop_plan)
    centre_x = STOP_X - 2.0 - EGO_L / 2
    poses = (straight_poses(-118.0, centre_x, LANE_Y, 5.0) + [ego(centre_x, LANE_Y, speed=0.05)]
             + straight_poses(centre_x, 30.0, LANE_Y, 5.0))
    events, _, _ = drive(m, poses)
    assert of(events, EventType.STOP_SIGN) == []


def test_stopping_before_the_zone_does_not_count(stopcross, stop_plan):
    m = new_monitor(stopcross, stop_plan)
    centre_x = STOP_X - 30.0
    poses = (straight_poses(-118.0, centre_x, LANE_Y, 5.0) + [ego(centre_x, LANE_Y, speed=0.0)] * 10
             + straight_poses(centre_x, 30.0, LANE_Y, 5.0))
    events, _, _ = drive(m, poses)
    assert len(of(events, EventType.STOP_SIGN)) == 1


def test_rolling_at_0_2_mps_is_not_a_stop(stopcross, stop_plan):
    m = new_monitor(stopcross, stop_plan)
    slow = straight_poses(-118.0, -20.0, LANE_Y, 5.0) + straight_poses(-20.0, 0.0, LANE_Y, 0.2)
    events, _, _ = drive(m, slow)
    assert len(of(events, EventType.STOP_SIGN)) == 1


def test_longest6_records_the_stop_with_factor_1(stopcross, stop_plan):
    m = new_monitor(stopcross, stop_plan, protocol="longest6")
    events, _, _ = drive(m, through())
    assert [e.penalty for e in of(events, EventType.STOP_SIGN)] == [1.0]
    assert m.finish().infraction_penalty == 1.0


def test_a_traffic_light_junction_has_no_stop_infractions(cross, plan):
    m = new_monitor(cross, plan)
    events, _, _ = drive(m, through(), tls=tls(**{f"i{STRAIGHT}": "G"}))
    assert of(events, EventType.STOP_SIGN) == []


def test_cutting_the_corner_of_a_stop_still_counts(stopcross):
    # right turn W -> S: the ego leaves its lane sideways 1.5 m before the line, then turns
    plan = make_plan(stopcross, (-120, LANE_Y, 0), (-1.6, -60, 0))
    m = new_monitor(stopcross, plan, criteria=("route_completion", "stop_sign"))
    poses = straight_poses(-118.0, -12.0, LANE_Y, 5.0)
    poses += [ego(-12.0 + 0.25 * i, LANE_Y - 0.1 * i, -0.4, 5.0) for i in range(1, 30)]
    events, _, _ = drive(m, poses)
    assert len(of(events, EventType.STOP_SIGN)) == 1
