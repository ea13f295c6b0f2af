"""Builders for monitor tests (real nets, real plans, hand-built snapshots) and the geometry kernel tests.

Snapshots are plain frozen dataclasses: building one by hand is real data, not a mock.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from ctxdrive_sumo.frames import box_corners
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.monitor.geometry import (
    Polyline, box_polygon_overlap, boxes_overlap, last_passed_index, nearest_in_window, points_in_polygon,
    segments_cross,
)
from ctxdrive_sumo.routes import RouteSpec, plan_route
from ctxdrive_sumo.sim.snapshot import ActorKind, Actors, EgoState, WorldSnapshot

DT = 0.05
#: The Leaderboard ego (Lincoln MKZ 2017) box, m.
EGO_L, EGO_W, EGO_H = 4.90, 2.13, 1.51


def make_plan(world, *points, rid="r", town="test"):
    """A real dense plan through key points (x, y, z), world frame."""
    return plan_route(world, RouteSpec(rid, town, np.array(points, dtype=np.float64), "test.routes.xml"))


def ego(x, y, yaw=0.0, speed=5.0, z=0.0, lane_id=""):
    return EgoState(x=float(x), y=float(y), z=z, yaw=yaw, speed_mps=speed, accel_mps2=0.0,
                    steer_rad=0.0, length=EGO_L, width=EGO_W, height=EGO_H, lane_id=lane_id, lane_pos=0.0)


def actor(aid, x, y, yaw=0.0, kind=ActorKind.CAR, length=4.5, width=1.9, height=1.5, z=0.0, speed=0.0,
          type_id=None):
    type_id = type_id or {ActorKind.PEDESTRIAN: "DEFAULT_PEDTYPE"}.get(kind, "DEFAULT_VEHTYPE")
    return (aid, type_id, int(kind), x, y, z, yaw, speed, length, width, height, "", 0.0, 0)


def snap(tick, e, actors=(), tls=None):
    return WorldSnapshot(tick=tick, step_length_s=DT, ego=e, actors=Actors.from_rows(list(actors)),
                         tls_states=dict(tls or {}))


def drive(monitor, poses, start_tick=0, actors=(), tls=None, stop_when_done=True):
    """Feed ``poses`` (EgoState list) as consecutive ticks; returns (all events, last verdict, last snapshot).

    ``actors`` / ``tls`` may be callables tick -> rows / states, or constants.
    """
    events, verdict, s = [], None, None
    for i, e in enumerate(poses):
        t = start_tick + i
        rows = actors(t) if callable(actors) else actors
        states = tls(t) if callable(tls) else tls
        s = snap(t, e, rows, states)
        verdict = monitor.update(s)
        events.extend(verdict.events)
        if verdict.done and stop_when_done:
            break
    return events, verdict, s


def straight_poses(x0, x1, y, speed_mps, yaw=0.0, lane_id=""):
    """Poses along y = const from x0 to x1 at ``speed_mps`` (one per tick)."""
    step = speed_mps * DT * (1 if x1 >= x0 else -1)
    n = int(abs(x1 - x0) / abs(step)) + 1 if step else 1
    return [ego(x0 + i * step, y, yaw, speed_mps, lane_id=lane_id) for i in range(n)]


def new_monitor(world, plan, protocol="leaderboard-1.0", **kw):
    return Monitor(world, plan, protocol_config(protocol), DT, **kw)


# -- geometry kernels ---------------------------------------------------------------------
def test_boxes_overlap_matches_shapely_on_random_boxes():
    rng = np.random.default_rng(0)
    ego_c = box_corners([0.0, 0.0], 0.3, EGO_L, EGO_W)[0]
    n = 2000
    xy = rng.uniform(-6, 6, size=(n, 2))
    yaw, length, width = rng.uniform(-np.pi, np.pi, n), rng.uniform(0.5, 6, n), rng.uniform(0.5, 3, n)
    others = box_corners(xy, yaw, length, width)
    got = np.array([boxes_overlap((0.0, 0.0, 0.3, EGO_L, EGO_W), (*xy[i], yaw[i], length[i], width[i]))
                    for i in range(n)])
    ego_poly = shapely.Polygon(ego_c)
    want = np.array([ego_poly.intersection(shapely.Polygon(c)).area > 1e-9 for c in others])
    assert got.sum() > 100 and (~got).sum() > 100  # both outcomes are exercised
    assert np.array_equal(got, want)


def test_polyline_projection_matches_shapely_and_its_lower_bound_holds():
    rng = np.random.default_rng(1)
    xy = np.cumsum(rng.uniform(-3, 3, size=(12, 2)), axis=0)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])  # 2-D arc length
    line, ref = Polyline(xy[:, 0], xy[:, 1], s), shapely.LineString(xy)
    for p in rng.uniform(xy.min(axis=0) - 5, xy.max(axis=0) + 5, size=(300, 2)):
        s_p, dist, k = line.project(*p)
        assert dist == pytest.approx(ref.distance(shapely.Point(p)), abs=1e-9)
        assert s[k] - 1e-9 <= s_p <= s[k + 1] + 1e-9
        foot = ref.interpolate(s_p)  # the foot at that arc length is at that distance
        assert math.hypot(foot.x - p[0], foot.y - p[1]) == pytest.approx(dist, abs=1e-6)
        assert line.distance_lower_bound(*p) <= dist + 1e-12
    assert line.heading(0) == pytest.approx(math.atan2(*(xy[1] - xy[0])[::-1]))
    # a point equally near two segments goes to the first
    corner = Polyline([0.0, 10.0, 10.0], [0.0, 0.0, 10.0], [0.0, 10.0, 20.0])
    assert corner.project(11.0, -1.0)[2] == 0
    with pytest.raises(ValueError):
        Polyline([0.0], [0.0], [0.0])


def test_obb_touching_and_gap():
    a = (0.0, 0.0, 0.0, 4.0, 2.0)
    got = [boxes_overlap(a, (0.0, y, 0.0, 4.0, 2.0)) for y in (2.2, 2.0, 1.9)]
    assert got == [False, False, True]  # 0.2 m gap, touching, 0.1 m overlap
    assert boxes_overlap(a, (2.5, 0.0, 0.785, 1.0, 1.0))  # a rotated box poking into the front


def test_box_polygon_overlap_matches_shapely_for_concave_polygon():
    # an L-shaped building; boxes of every orientation around it
    poly = np.array([[0, 0], [10, 0], [10, 3], [3, 3], [3, 10], [0, 10]], dtype=np.float64)
    rng = np.random.default_rng(1)
    shp = shapely.Polygon(poly)
    agree = 0
    for _ in range(600):
        c = box_corners(rng.uniform(-3, 13, 2), rng.uniform(-np.pi, np.pi), 4.9, 2.1)[0]
        want = shp.intersection(shapely.Polygon(c)).area > 1e-9
        assert box_polygon_overlap(c, poly) == want
        agree += want
    assert 50 < agree < 550
    inner = box_corners([1.5, 1.5], 0.0, 1.0, 1.0)[0]  # box wholly inside the polygon
    assert box_polygon_overlap(inner, poly)
    big = box_corners([5.0, 5.0], 0.0, 30.0, 30.0)[0]  # polygon wholly inside the box
    assert box_polygon_overlap(big, poly)


def test_segments_cross_and_point_in_polygon():
    assert segments_cross([0, -1], [0, 1], [-1, 0], [1, 0])
    assert not segments_cross([0, 0.1], [0, 1], [-1, 0], [1, 0])  # stops short
    assert not segments_cross([0, 0], [0, 1], [-1, 0], [1, 0])  # touching only
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64)
    assert points_in_polygon(np.array([[0.5, 0.5], [1.5, 0.5]]), square).tolist() == [True, False]


def test_route_window_kernels():
    pts = np.stack([np.arange(10.0), np.zeros(10)], axis=-1)
    fwd = np.tile([1.0, 0.0], (10, 1))
    assert last_passed_index(np.array([3.5, 0.0]), pts, fwd, 0, 3) == 2  # window clips the answer
    assert last_passed_index(np.array([3.5, 0.0]), pts, fwd, 2, 6) == 3
    assert last_passed_index(np.array([-1.0, 0.0]), pts, fwd, 0, 3) == -1
    assert nearest_in_window(np.array([4.5, 0.0]), pts, 0, 10) == (5, 0.5)  # ties go to the later point


def test_plan_builder_gives_a_real_plan(cross):
    plan = make_plan(cross, (-120, -4.8, 0), (120, -4.8, 0))
    assert plan.edges == ("WC", "CE") and len(plan.links) == 1 and plan.links[0].tls_id == "C"
    assert plan.length_m == pytest.approx(240.0, abs=1.0)
    assert math.isclose(plan.yaw[0], 0.0, abs_tol=1e-9)


def test_lane_index_agrees_with_the_world_maps_shapely_lookup(cross):
    from ctxdrive_sumo.monitor.lane_index import LaneIndex
    index = LaneIndex(cross)
    rng = np.random.default_rng(2)
    found = 0
    for xy in rng.uniform(-60, 60, size=(400, 2)):
        hit = index.nearest(xy)
        want = cross.nearest_drivable_lane(xy, max_dist_m=10.0)
        if want is None:
            assert hit is None
            continue
        found += 1
        assert hit is not None and hit.distance_m == pytest.approx(want[1], abs=1e-9)
    assert found > 50


def test_lane_index_prepared_cells_answer_as_lazy_ones(cross):
    """Cells built ahead with prepare() give the same hits as cells built on first query."""
    from ctxdrive_sumo.monitor.lane_index import LaneIndex
    lazy, prepared = LaneIndex(cross), LaneIndex(cross)
    rng = np.random.default_rng(3)
    points = rng.uniform(-60, 60, size=(300, 2))
    prepared.prepare(points[::3].tolist())
    for xy in points:
        assert prepared.nearest(xy, z=0.0) == lazy.nearest(xy, z=0.0)


def test_box_grid_finds_every_box_within_its_margin():
    from ctxdrive_sumo.monitor.lane_index import BoxGrid
    rng = np.random.default_rng(4)
    lo = rng.uniform(-100, 100, size=(200, 2))
    hi = lo + rng.uniform(0, 15, size=(200, 2))
    grid = BoxGrid(lo, hi, margin_m=8.0)
    for p in rng.uniform(-110, 120, size=(500, 2)):
        gap = np.maximum(np.maximum(lo - p, p - hi), 0.0)
        within = set(np.flatnonzero(np.hypot(gap[:, 0], gap[:, 1]) <= 8.0).tolist())
        assert within <= set(grid.query(p))
