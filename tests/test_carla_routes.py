"""Leaderboard-style routes on real CARLA maps (../shared/carla) and the committed route sets.

Dense route files like the Leaderboard's (a key point every 20-30 m, points inside junctions,
pairs at the same place, lane changes on multi-lane roads) are made on the imported Town01
and Town04, written in the CARLA frame and imported: the plan must follow its key points
(no loops around blocks) and its points must move forward about 1 m apart.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from ctxdrive_sumo.carla_import import convert_xodr, import_routes
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.routes.synth import dense_routes, write_carla_routes
from ctxdrive_sumo.scenario import load_scenario
from ctxdrive_sumo.world.map import load_world
from tests.conftest import REPO, SHARED

CARLA = SHARED / "carla"
needs_carla = pytest.mark.skipif(not (CARLA / "Town01.xodr").exists(), reason="../shared/carla is absent")


def assert_moves_forward(plan, what: str) -> None:
    """Every step 0.05-1.5 m long and never against the step before it (2-D)."""
    d = np.diff(plan.xyz[:, :2], axis=0)
    gaps = np.hypot(d[:, 0], d[:, 1])
    assert gaps.min() > 0.05 and gaps.max() <= 1.5, (what, gaps.min(), gaps.max(), int(np.argmax(gaps)))
    back = np.flatnonzero(np.sum(d[1:] * d[:-1], axis=1) <= 0.0)
    assert not len(back), (what, "steps back at", back[:5])


def keypoint_length(keypoints: np.ndarray) -> float:
    return float(np.hypot(*np.diff(keypoints[:, :2], axis=0).T).sum())


@pytest.fixture(scope="module")
def carla_nets(tmp_path_factory):
    if not (CARLA / "Town01.xodr").exists():
        pytest.skip("../shared/carla is absent")
    out = tmp_path_factory.mktemp("carla_nets")
    return {town: convert_xodr(CARLA / f"{town}.xodr", out / f"{town}.net.xml") for town in ("Town01", "Town04")}


@needs_carla
@pytest.mark.parametrize("town", ["Town01", "Town04"])
def test_dense_leaderboard_routes_follow_their_key_points(carla_nets, tmp_path, town):
    net = carla_nets[town]
    world = load_world(net)
    made = dense_routes(world, town, n_routes=6, length_m=1000.0, seed=3)
    assert any(len(np.unique(r.keypoints, axis=0)) < len(r.keypoints) for r in made)  # pairs at one place
    write_carla_routes(tmp_path / "dense.xml", world, made)
    routes = import_routes(tmp_path / "dense.xml", net, tmp_path / "dense.routes.xml")
    assert np.allclose(routes[0].keypoints, made[0].keypoints, atol=1e-3)  # CARLA frame and back
    changes = 0
    for spec in routes:
        plan = plan_route(world, spec)
        what = f"{town} route {spec.route_id}"
        ratio = plan.length_m / keypoint_length(spec.keypoints)
        assert 0.85 <= ratio <= 1.15, (what, ratio)
        line = shapely.LineString(plan.xyz[:, :2])
        far = max(line.distance(shapely.Point(p[0], p[1])) for p in spec.keypoints)
        assert far <= 2.0, (what, far)
        assert_moves_forward(plan, what)
        changes += int(np.isin(plan.options, (5, 6)).any())
    if town == "Town04":
        assert changes >= 2  # the multi-lane town's routes change lanes on CARLA geometry


@needs_carla
def test_devtest_routes_plan_close_to_their_key_points(carla_nets, tmp_path):
    for town in ("Town01", "Town04"):
        world = load_world(carla_nets[town])
        (spec,) = import_routes(CARLA / "routes_devtest.xml", carla_nets[town], tmp_path / f"{town}.routes.xml",
                                town=town)
        plan = plan_route(world, spec)
        assert plan.length_m <= 1.1 * keypoint_length(spec.keypoints)
        assert_moves_forward(plan, town)


# Planning all ~2,300 committed routes takes about a minute on the 2-core machine; the test
# plans every route of the long and Town05 sets and every 10th route of the others.
COMMITTED = sorted(p.name for p in (REPO / "scenarios").glob("*.sumocfg"))


@pytest.mark.parametrize("cfg", COMMITTED)
def test_committed_route_sets_move_forward_about_1m_apart(cfg):
    scenario = load_scenario(REPO / "scenarios" / cfg)
    world = load_world(scenario.net_path, scenario.additional_files)
    specs = scenario.read_routes()
    if "_long" not in cfg and not cfg.startswith("town05"):
        specs = specs[::10]
    for spec in specs:
        plan = plan_route(world, spec)
        assert_moves_forward(plan, f"{cfg} route {spec.route_id}")
        assert plan.length_m <= 1.15 * keypoint_length(spec.keypoints) + 50.0, (cfg, spec.route_id)


def test_summary_flags_a_detour_between_key_points(grid):
    from ctxdrive_sumo.routes import RouteSpec
    from ctxdrive_sumo.routes.summary import summarize

    fine = plan_route(grid, RouteSpec("ok", "t", np.array([(4.8, 20, 0), (4.8, 60, 0), (4.8, 61, 0), (4.8, 120, 0)])))
    s = summarize(fine, grid)
    assert s.detours == () and s.length_ratio == pytest.approx(1.0, abs=0.01)
    assert list(fine.keypoint_index) == sorted(fine.keypoint_index)
    # the third key point 30 m behind the second on the same lane: once around a block
    back = plan_route(grid, RouteSpec("loop", "t", np.array([(4.8, 20, 0), (4.8, 90, 0), (4.8, 60, 0)])))
    s = summarize(back, grid)
    assert s.detours == (1,) and s.length_ratio > 3.0
    # 3 m behind counts as reached: no loop
    near = plan_route(grid, RouteSpec("near", "t", np.array([(4.8, 20, 0), (4.8, 90, 0), (4.8, 87, 0)])))
    assert summarize(near, grid).detours == () and near.length_m == pytest.approx(70.0, abs=0.5)
