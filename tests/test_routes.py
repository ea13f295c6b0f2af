"""Route planning on real nets: GPS, dense-plan continuity, RoadOptions, lane changes, downsampling."""

from __future__ import annotations

import numpy as np
import pytest

from ctxdrive_sumo.errors import RouteError
from ctxdrive_sumo.routes import RoadOption, RouteSpec, gps_to_world, plan_route, world_to_gps
from ctxdrive_sumo.routes.gps import carla_to_gps
from ctxdrive_sumo.routes.planner import DOWNSAMPLE_M
from ctxdrive_sumo.routes.summary import summarize
from ctxdrive_sumo.routes.target import TargetPointPlanner


def route(*pts, rid="r"):
    return RouteSpec(rid, "test", np.array(pts, dtype=np.float64), "test.routes.xml")


def test_gps_reference_point_and_round_trip(grid):
    # no projection in the net: the Leaderboard default reference (42.0, 2.0) at the CARLA origin
    assert grid.lat_lon_ref == (42.0, 2.0)
    lat, lon, alt = carla_to_gps([[0.0, 0.0, 3.0]], 42.0, 2.0)[0]
    assert lat == pytest.approx(42.0, abs=1e-12) and lon == pytest.approx(2.0, abs=1e-12) and alt == 3.0
    pts = np.array([[0.0, 0.0, 0.0], [150.0, 300.0, 1.5], [-20.0, 77.7, 8.0]])
    gps = world_to_gps(grid, pts)
    assert gps[1, 0] > gps[0, 0]  # north in SUMO is increasing latitude
    assert gps[1, 1] > gps[0, 1]  # east is increasing longitude
    assert np.allclose(gps_to_world(grid, gps), pts, atol=1e-6)


def test_dense_plan_right_then_straight_is_continuous(grid):
    # north on A0A1 (x=4.8), right at A1 onto A1B1 (eastbound, y=145.2), straight through B1
    plan = plan_route(grid, route((4.8, 40, 0), (60, 145.2, 0), (220, 145.2, 0)))
    gaps = np.linalg.norm(np.diff(plan.xyz, axis=0), axis=1)
    assert gaps.max() <= 1.5 and gaps.min() > 0.05
    assert plan.edges == ("A0A1", "A1B1", "B1C1")
    assert [link.direction for link in plan.links] == ["r", "s"]
    first, second = plan.link_start_index
    assert plan.options[first] == RoadOption.RIGHT and plan.options[second] == RoadOption.STRAIGHT
    assert plan.options[first - 3] == RoadOption.LANEFOLLOW
    assert plan.s_m[-1] == pytest.approx(np.sum(gaps))
    assert plan.xyz[0, :2] == pytest.approx([4.8, 40.0], abs=1e-6)
    assert plan.xyz[-1, :2] == pytest.approx([220.0, 145.2], abs=1e-6)


def test_left_turn_needs_lane_change(cross):
    # from the right lane of WC (y=-4.8) left into CN: the left turn leaves from WC_2
    plan = plan_route(cross, route((-120, -4.8, 0), (-30, -4.8, 0), (4.8, 60, 0)))
    assert [link.direction for link in plan.links] == ["l"]
    assert plan.links[0].from_lane == "WC_2"
    assert RoadOption.CHANGELANELEFT in plan.options
    assert plan.options[plan.link_start_index[0]] == RoadOption.LEFT
    change = np.flatnonzero(plan.options == RoadOption.CHANGELANELEFT)
    y = plan.xyz[change, 1]
    assert np.all(np.diff(y) >= -1e-9)  # moves steadily to the left lane
    assert np.linalg.norm(np.diff(plan.xyz, axis=0), axis=1).max() <= 1.5
    s = summarize(plan, cross)
    assert (s.junctions, s.signalized, s.left_turns, s.lane_changes) == (1, 1, 1, 1)


def test_downsample_keeps_option_changes_every_50m_and_the_end(grid):
    plan = plan_route(grid, route((4.8, 20, 0), (4.8, 280, 0)))
    sparse = plan.sparse
    assert sparse.dense_index[0] == 0 and sparse.dense_index[-1] == len(plan) - 1
    spacing = np.diff(plan.s_m[sparse.dense_index])
    assert spacing.max() <= DOWNSAMPLE_M + 1.5
    changes = np.flatnonzero(np.diff(plan.options) != 0) + 1
    assert set(changes) <= set(sparse.dense_index)


def test_target_point_planner_advances_and_keeps_two(grid):
    plan = plan_route(grid, route((4.8, 20, 0), (4.8, 280, 0)))
    planner = TargetPointPlanner(plan.sparse)
    target, command = planner.update(plan.xyz[0, :2])
    assert target[1] > plan.xyz[0, 1]
    for p in plan.xyz[::5]:
        target, command = planner.update(p[:2])
        assert target[1] >= p[1] - 7.5 - 1e-6  # never behind by more than min_distance
    assert planner.remaining == 2
    assert np.allclose(target, plan.xyz[-1])


def test_keypoint_off_the_road_names_route_and_point(grid):
    with pytest.raises(RouteError, match=r"route r7: key point 1 .* farther than 10 m"):
        plan_route(grid, route((4.8, 40, 0), (75, 75, 0), rid="r7"))


def test_no_path_between_keypoints(cross):
    # eastbound into the dead end E (no turnarounds) cannot come back westbound
    with pytest.raises(RouteError, match="no drivable path from key point 0 to key point 1"):
        plan_route(cross, route((-120, -4.8, 0), (-100, 4.8, 0)))


def test_scalar_gps_matches_vectorised(grid):
    from ctxdrive_sumo.routes.gps import world_point_to_gps
    for p in ([0.0, 0.0, 0.0], [123.4, -56.7, 8.0]):
        assert np.allclose(world_point_to_gps(grid, *p), world_to_gps(grid, [p])[0], rtol=0, atol=1e-12)
