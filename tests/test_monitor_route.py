"""Route criteria (completion, outside lanes, deviation, blocked, timeout), statuses and the registry."""

from __future__ import annotations

import numpy as np
import pytest

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.monitor import CRITERIA, EventType, Monitor, ProtocolConfig, protocol_config, register
from ctxdrive_sumo.monitor.criteria import Criterion
from ctxdrive_sumo.monitor.events import Event
from ctxdrive_sumo.monitor.scoring import route_status
from ctxdrive_sumo.world.map import load_world
from tests.test_monitor_support import DT, drive, ego, make_plan, new_monitor, snap, straight_poses

LANE_Y = -4.8  # WE_1, eastbound right lane of the straight net


@pytest.fixture(scope="module")
def plan(world):
    return make_plan(world, (10, LANE_Y, 0), (290, LANE_Y, 0))


def of(events, event_type):
    return [e for e in events if e.type == event_type]


# -- completion ---------------------------------------------------------------------------
def test_driving_the_whole_route_completes(world, plan):
    m = new_monitor(world, plan)
    events, verdict, last = drive(m, straight_poses(10.0, 295.0, LANE_Y, 10.0))
    assert verdict.done and verdict.status == "Completed" and verdict.route_completion_pct == 100.0
    assert last.ego.xy[0] < 295.0  # it ended as soon as the target was reached
    record = m.finish()
    assert (record.status, record.route_completion_pct, record.driving_score) == ("Completed", 100.0, 100.0)
    assert events == [] and record.events == ()


def test_stopping_11m_short_is_partial_completion(world, plan):
    m = new_monitor(world, plan)
    _, verdict, _ = drive(m, straight_poses(10.0, 279.0, LANE_Y, 10.0))
    assert not verdict.done
    record = m.finish(status_override="Failed")
    assert record.status == "Failed"
    expected = 100.0 * (279.0 - 10.0) / 280.0  # points passed up to x = 279 on a 280 m route
    assert record.route_completion_pct == pytest.approx(expected, abs=0.5)
    assert record.driving_score == pytest.approx(record.route_completion_pct)


def test_all_points_passed_but_10_5m_from_the_end_is_not_completed(world, plan):
    m = new_monitor(world, plan, criteria=("route_completion",))
    _, verdict, _ = drive(m, [ego(x, LANE_Y + 10.5) for x in np.arange(10.0, 292.0, 1.0)])
    assert verdict.route_completion_pct == 100.0 and not verdict.done  # every point passed, 10.5 m away
    _, verdict, _ = drive(m, [ego(291.0, LANE_Y + 9.5)], start_tick=300)
    assert verdict.done and verdict.status == "Completed"


# -- outside route lanes ------------------------------------------------------------------
def test_driving_against_traffic_is_outside_lanes_with_factor(world, plan):
    # 100 m of 280 in the opposite (westbound) lane EW_1 at y = 4.8, heading east
    m = new_monitor(world, plan)
    poses = (straight_poses(10.0, 100.0, LANE_Y, 10.0) + straight_poses(100.0, 200.0, 4.8, 10.0)
             + straight_poses(200.0, 295.0, LANE_Y, 10.0))
    events, verdict, _ = drive(m, poses)
    assert verdict.status == "Completed" and events == []  # the event comes at the end
    record = m.finish()
    (out,) = of(record.events, EventType.OUTSIDE_ROUTE_LANES)
    assert out.value == pytest.approx(100.0 * 100.0 / 280.0, abs=1.0)
    assert out.penalty == pytest.approx(1.0 - out.value / 100.0)
    assert record.infraction_penalty == pytest.approx(out.penalty)
    assert record.driving_score == pytest.approx(100.0 * out.penalty)
    assert "outside its route lanes for about" in out.message and out.distance_m == pytest.approx(100.0, abs=2.5)


def test_sidewalk_is_off_road_but_two_wheels_on_the_kerb_is_not(world, plan):
    on_sidewalk = straight_poses(10.0, 150.0, -8.0, 10.0)  # 3.2 m from WE_1's centre > 1.6 + 1.3
    kerb = straight_poses(10.0, 150.0, -7.4, 10.0)  # 2.6 m: within the 1.3 m allowance
    for poses, expect in ((on_sidewalk, True), (kerb, False)):
        m = new_monitor(world, plan)
        drive(m, poses)
        record = m.finish()
        assert bool(of(record.events, EventType.OUTSIDE_ROUTE_LANES)) == expect
        assert of(record.events, EventType.COLLISION_LAYOUT) == []


def test_changing_to_the_other_eastbound_lane_is_not_outside_lanes(world, plan):
    m = new_monitor(world, plan)
    drive(m, straight_poses(10.0, 295.0, -1.6, 10.0))  # WE_2, same direction, not the planned lane
    assert of(m.finish().events, EventType.OUTSIDE_ROUTE_LANES) == []


# -- route deviation ----------------------------------------------------------------------
def test_30m_from_the_route_is_a_deviation_29m_is_not(world, plan):
    m = new_monitor(world, plan)
    base = straight_poses(10.0, 60.0, LANE_Y, 10.0)
    events, verdict, _ = drive(m, base + [ego(60.0, LANE_Y + 29.0)])
    assert not verdict.done and of(events, EventType.ROUTE_DEVIATION) == []
    events, verdict, _ = drive(m, [ego(60.0, LANE_Y + 30.0)], start_tick=len(base) + 1)
    assert verdict.done and verdict.status == "Failed - Agent deviated from the route"
    record = m.finish()
    assert record.status == verdict.status and record.infraction_penalty == 1.0
    assert len(of(record.events, EventType.ROUTE_DEVIATION)) == 1


def test_more_than_30pct_of_the_route_beyond_15m_is_a_deviation(world, plan):
    far = straight_poses(10.0, 150.0, LANE_Y + 20.0, 10.0)  # 20 m beside the route
    near = straight_poses(10.0, 150.0, LANE_Y + 14.0, 10.0)  # 14 m: "safe"
    m = new_monitor(world, plan)
    _, verdict, last = drive(m, far)
    assert verdict.status == "Failed - Agent deviated from the route"
    assert last.ego.xy[0] == pytest.approx(10.0 + 0.3 * 280.0, abs=2.0)
    m = new_monitor(world, plan)
    _, verdict, _ = drive(m, near)
    assert not verdict.done


# -- agent blocked / timeout --------------------------------------------------------------
def test_standing_still_180s_is_blocked_179s_twice_is_not(world, plan):
    ticks_179 = int(179.0 / DT)
    m = new_monitor(world, plan, criteria=("route_completion", "agent_blocked"))  # 358 s > the route's timeout
    poses = [ego(12.0, LANE_Y, speed=0.0)] * ticks_179 + [ego(12.0, LANE_Y, speed=0.5)] \
        + [ego(12.0, LANE_Y, speed=0.05)] * ticks_179
    _, verdict, _ = drive(m, poses)
    assert not verdict.done
    m = new_monitor(world, plan)
    _, verdict, last = drive(m, [ego(12.0, LANE_Y, speed=0.0)] * (int(180.0 / DT) + 5))
    assert verdict.status == "Failed - Agent got blocked"
    assert last.tick == int(180.0 / DT) + 1  # more than 180 s after the clock started at tick 0
    assert m.finish().infraction_penalty == 1.0


def test_route_timeout(world, plan):
    m = new_monitor(world, plan)
    assert m.timeout_s == int(0.8 * plan.length_m + 5.0) == 229
    creep = [ego(12.0 + 0.0075 * i, LANE_Y, speed=0.15) for i in range(int(229 / DT) + 10)]
    _, verdict, last = drive(m, creep)
    assert verdict.status == "Failed - Agent timed out" and last.tick == int(229 / DT)
    record = m.finish()
    assert record.status == "Failed - Agent timed out" and record.infraction_penalty == 1.0
    assert of(record.events, EventType.ROUTE_TIMEOUT)[0].message == "Route timeout."


# -- statuses -----------------------------------------------------------------------------
def _ev(t):
    return Event(type=t, tick=0, sim_time_s=0.0, penalty=1.0, x_m=0.0, y_m=0.0)


def test_status_precedence_is_lb1s():
    timeout, dev, blocked = (_ev(t) for t in (EventType.ROUTE_TIMEOUT, EventType.ROUTE_DEVIATION,
                                               EventType.AGENT_BLOCKED))
    assert route_status(False, [timeout, dev]) == "Failed - Agent deviated from the route"
    assert route_status(False, [blocked, dev, timeout]) == "Failed - Agent got blocked"
    assert route_status(True, [blocked]) == "Completed"
    assert route_status(False, [], "Failed - Agent crashed") == "Failed - Agent crashed"
    assert route_status(False, [timeout], "Failed - Agent crashed") == "Failed - Agent timed out"
    assert route_status(False, []) == "Failed"
    with pytest.raises(ValueError):
        route_status(False, [], "Completed")
    with pytest.raises(ValueError):
        route_status(False, [], "crashed")


def test_agent_crash_override_scores_the_route_as_reached(world, plan):
    m = new_monitor(world, plan)
    _, _, last = drive(m, straight_poses(10.0, 150.0, LANE_Y, 10.0))
    record = m.finish(last, status_override="Failed - Agent crashed")
    assert record.status == "Failed - Agent crashed"
    assert record.route_completion_pct == pytest.approx(50.0, abs=0.5) and record.driving_score > 49.0
    with pytest.raises(RuntimeError):
        m.finish()


def test_update_after_done_is_an_error(world, plan):
    m = new_monitor(world, plan)
    drive(m, straight_poses(10.0, 295.0, LANE_Y, 10.0))
    with pytest.raises(RuntimeError):
        m.update(snap(9999, ego(290.0, LANE_Y)))


# -- registry and config ------------------------------------------------------------------
def test_registry_rejects_unknown_and_duplicate_names(world, plan):
    with pytest.raises(UserError, match="unknown criteria 'nope'"):
        new_monitor(world, plan, criteria=("route_completion", "nope"))
    with pytest.raises(UserError, match="listed twice"):
        new_monitor(world, plan, criteria=("route_completion", "collision", "collision"))
    with pytest.raises(ValueError, match="route_completion"):
        new_monitor(world, plan, criteria=("collision",))
    with pytest.raises(ValueError, match="already registered"):
        @register
        class Again(Criterion):  # noqa: F811 - the point is the clash
            name = "collision"

            def update(self, snap):
                return []
    assert set(CRITERIA) >= {"route_completion", "outside_route_lanes", "collision", "red_light", "stop_sign",
                             "route_deviation", "agent_blocked", "route_timeout"}


def test_protocol_presets_and_checks():
    lb, l6 = protocol_config("leaderboard-1.0"), protocol_config("longest6")
    assert (lb.penalty_pedestrian, lb.penalty_vehicle, lb.penalty_layout, lb.penalty_red_light, lb.penalty_stop) \
        == (0.5, 0.6, 0.65, 0.7, 0.8)
    assert l6.penalty_stop == 1.0 and l6.penalty_vehicle == 0.6
    assert lb.route_timeout_s(1500.0) == 1205
    with pytest.raises(UserError, match="unknown protocol"):
        protocol_config("leaderboard-2.0")
    with pytest.raises(ValueError):
        ProtocolConfig(penalty_vehicle=1.5)
    with pytest.raises(ValueError):
        ProtocolConfig(collision_min_area_m=6.0)



def test_monitor_checks_its_step_length(world, plan):
    with pytest.raises(ValueError, match="step_length_s"):
        Monitor(world, plan, protocol_config("leaderboard-1.0"), 0.0)
    m = new_monitor(world, plan)
    with pytest.raises(ValueError, match="step"):
        m.update(snap(0, ego(12.0, LANE_Y)).__class__(0, 0.1, ego(12.0, LANE_Y), snap(0, ego(0, 0)).actors, {}))


def test_inside_route_lane_fast_path_agrees_with_the_lane_index(cross_net):
    from ctxdrive_sumo.monitor.criteria import RouteContext
    from ctxdrive_sumo.monitor.criteria.outside_lanes import classify_lane_position, inside_route_lane
    cross = load_world(cross_net)
    cfg = protocol_config("leaderboard-1.0")
    plan = make_plan(cross, (-120, -4.8, 0), (-30, -4.8, 0), (1.6, 60, 0))  # lane change, then a left turn
    ctx = RouteContext.build(cross, plan, cfg, DT)
    rng = np.random.default_rng(3)
    fast = 0
    for _ in range(3000):
        i = int(rng.integers(0, len(plan.xyz) - 1))
        normal = np.array([-np.sin(plan.yaw[i]), np.cos(plan.yaw[i])])
        xy = plan.xyz[i, :2] + normal * rng.uniform(-3.0, 3.0) + rng.uniform(-0.5, 0.5, 2)
        yaw = plan.yaw[i] + rng.choice([0.0, np.pi]) + rng.uniform(-1.5, 1.5)
        if inside_route_lane(xy, yaw, 0.0, ctx, i, cfg.outside_allowed_m, 3.0):
            fast += 1
            hit = ctx.lanes.nearest(xy, 0.0, 3.0)
            assert classify_lane_position(hit, yaw, cfg.outside_allowed_m, cfg.wrong_lane_angle_deg) == (False, False)
    assert fast > 300


def test_a_clean_left_turn_through_a_junction_has_no_infraction(cross_net):
    # on the plan's own points and headings: internal lanes cover the junction, so no off-road
    cross = load_world(cross_net)
    plan = make_plan(cross, (-120, -4.8, 0), (-30, -4.8, 0), (1.6, 60, 0))
    m = new_monitor(cross, plan)
    poses = [ego(p[0], p[1], y, 10.0) for p, y in zip(plan.xyz, plan.yaw)]
    green = {"C": "G" * 14}
    events, verdict, _ = drive(m, poses, tls=green)
    record = m.finish()
    assert verdict.status == "Completed" and record.events == () and record.driving_score == 100.0


def test_driving_the_junction_the_wrong_way_round_is_not_flagged_inside_it(cross_net):
    # reversing heading only while inside the junction (internal lanes): LB1 never flags wrong lane there
    cross = load_world(cross_net)
    plan = make_plan(cross, (-120, -4.8, 0), (120, -4.8, 0))
    m = new_monitor(cross, plan, criteria=("route_completion", "outside_route_lanes"))
    inside = lambda x: -7.0 < x < 7.0  # noqa: E731
    poses = [ego(x, -4.8, np.pi if inside(x) else 0.0, 10.0) for x in np.arange(-118.0, 121.0, 0.5)]
    drive(m, poses)
    assert m.finish().events == ()
