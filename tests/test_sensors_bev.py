"""BEV semantic map: content on the real fixture nets (straight road, traffic-light cross)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ctxdrive_sumo.sensors.bev import (BevStatic, bev_px_to_ego, bev_px_to_world, ego_to_bev_px, render_bev,
                                       world_to_bev_px)
from ctxdrive_sumo.sensors.classes import BEV_PALETTE, BevClass, colorize, one_hot
from ctxdrive_sumo.sensors.config import BevConfig, RasterConfig
from ctxdrive_sumo.sensors.signals import light_strips
from ctxdrive_sumo.sensors.static_raster import rasterize
from ctxdrive_sumo.sim.snapshot import ActorKind
from ctxdrive_sumo.world.map import load_world
from tests.sensor_scenes import actor, ego, snapshot

CFG = BevConfig()  # 0.25 m/px, ego at (128, 176)


@pytest.fixture(scope="module")
def straight(straight_net):
    world = load_world(straight_net)
    return world, BevStatic(rasterize(world, RasterConfig()), light_strips(world))


@pytest.fixture(scope="module")
def cross(cross_net):
    world = load_world(cross_net)
    return world, BevStatic(rasterize(world, RasterConfig()), light_strips(world))


def _px(lateral_left_m: float, ahead_m: float = 0.0) -> tuple[int, int]:
    """(row, col) of an ego-frame point under the default config."""
    u, v = ego_to_bev_px(np.array([ahead_m, lateral_left_m]), CFG)
    return int(round(v)), int(round(u))


def test_straight_road_under_ego_and_sidewalks_at_their_offsets(straight):
    _, static = straight
    # Ego on WE_1 (centre y = -4.8), driving east.  WE sidewalk centre y = -7.4, EW sidewalk y = +7.4.
    bev = render_bev(static, snapshot(ego(100.0, -4.8)), CFG)
    assert bev[_px(0.0)] == BevClass.ROAD
    assert bev[_px(-2.6)] == BevClass.SIDEWALK  # own sidewalk, 2.6 m to the right
    assert bev[_px(12.2)] == BevClass.SIDEWALK  # far sidewalk, 12.2 m to the left
    assert bev[_px(-5.0)] == BevClass.UNLABELED  # beyond the sidewalk (y = -9.8)
    assert bev[_px(15.0)] == BevClass.UNLABELED
    assert bev[_px(8.0, 20.0)] == BevClass.ROAD  # opposite lanes, 20 m ahead
    # Solid centre line at y = 0 (4.8 m left) and solid right edge line; dashes between WE_1 and WE_2.
    rows = slice(20, 240)
    assert np.all(bev[rows, _px(4.8)[1]] == BevClass.ROAD_LINE)
    assert np.all(bev[rows, _px(-1.45)[1]] == BevClass.ROAD_LINE)
    dashed = np.mean(bev[rows, _px(1.6)[1]] == BevClass.ROAD_LINE)
    assert 0.25 < dashed < 0.5  # 3 m dash, 5 m gap
    assert set(np.unique(bev)) <= {BevClass.UNLABELED, BevClass.ROAD, BevClass.ROAD_LINE, BevClass.SIDEWALK}


@pytest.mark.parametrize("yaw", [0.0, 0.7, -2.5])
def test_car_ten_metres_ahead_lands_where_the_geometry_says(straight, yaw):
    _, static = straight
    e = ego(100.0, -4.8, yaw)
    ahead = e.xy + 10.0 * np.array([math.cos(yaw), math.sin(yaw)])
    bev = render_bev(static, snapshot(e, [actor("c1", ActorKind.CAR, *ahead, yaw=yaw)]), CFG)
    # 4.6 x 1.9 m at 0.25 m/px -> rows 136 +- 9.2, cols 128 +- 3.8
    assert np.all(bev[128:145, 125:132] == BevClass.CAR)
    for r, c in ((124, 128), (148, 128), (136, 122), (136, 134)):
        assert bev[r, c] != BevClass.CAR
    assert np.count_nonzero(bev == BevClass.CAR) == pytest.approx(4.6 * 1.9 / 0.25 ** 2, rel=0.12)


def test_pedestrian_drawn_over_vehicle_and_actors_far_above_skipped(straight):
    _, static = straight
    e = ego(100.0, -4.8)
    rows = [actor("c1", ActorKind.CAR, 110.0, -4.8), actor("p1", ActorKind.PEDESTRIAN, 110.0, -4.8),
            actor("bridge", ActorKind.CAR, 100.0, -1.6, z=8.0)]
    bev = render_bev(static, snapshot(e, rows), CFG)
    assert bev[136, 128] == BevClass.PEDESTRIAN
    assert bev[_px(3.2)] == BevClass.ROAD  # the car 8 m above is not drawn


def _states(world, wanted: dict[str, str]) -> str:
    """A state string for light C: direction -> char for the links of WC_1, 'r' elsewhere."""
    chars = ["r"] * (max(k.tls_index for k in world.tls_links("C")) + 1)
    for link in world.links_from["WC_1"]:
        chars[link.tls_index] = wanted.get(link.direction, "r")
    return "".join(chars)


def test_red_light_on_the_approach_then_green(cross):
    world, static = cross
    stop = world.lanes["WC_1"].shape[-1, :2]  # WC_1 runs east and ends at the stop line
    e = ego(stop[0] - 22.8, stop[1])  # 22.8 m before the stop line
    left_half, right_half = _px(0.8, 21.8), _px(-0.8, 21.8)  # straight link | right-turn link, 1 m before
    red = render_bev(static, snapshot(e, tls_states={"C": "r" * 14}), CFG)
    assert red[left_half] == BevClass.RED_LIGHT and red[right_half] == BevClass.RED_LIGHT
    green = render_bev(static, snapshot(e, tls_states={"C": "G" * 14}), CFG)
    assert green[left_half] == BevClass.GREEN_LIGHT and green[right_half] == BevClass.GREEN_LIGHT
    yellow = render_bev(static, snapshot(e, tls_states={"C": "y" * 14}), CFG)
    assert yellow[left_half] == BevClass.YELLOW_LIGHT
    # Straight green, right turn red: each half of the strip shows its own link.
    mixed = render_bev(static, snapshot(e, tls_states={"C": _states(world, {"s": "G", "r": "r"})}), CFG)
    assert mixed[left_half] == BevClass.GREEN_LIGHT and mixed[right_half] == BevClass.RED_LIGHT
    # The strip covers the last 2 m before the stop line, not more.
    assert red[_px(0.8, 21.0)] == BevClass.RED_LIGHT and red[_px(0.8, 22.5)] == BevClass.RED_LIGHT
    assert red[_px(0.8, 20.5)] != BevClass.RED_LIGHT and red[_px(0.8, 23.5)] != BevClass.RED_LIGHT
    # Without a state for the light, nothing is drawn: road and the painted stop line remain.
    none = render_bev(static, snapshot(e), CFG)
    assert none[left_half] == BevClass.ROAD
    assert none[_px(0.8, 22.8 - 0.15)] == BevClass.ROAD_LINE


def test_light_strips_cover_every_controlled_lane(cross):
    world, _ = cross
    strips = light_strips(world)
    controlled = {k.from_lane for k in world.links if k.tls_id}
    assert set(strips.lane_ids) == controlled
    # WC_2 carries straight + left: the left strip is on the left half of the lane.
    wc2 = [i for i, lane in enumerate(strips.lane_ids) if lane == "WC_2"]
    by_dir = {world.links[[(k.tls_id, k.tls_index) for k in world.links].index(strips.links[i][0])].direction: i
              for i in wc2}
    assert strips.stop_xy[by_dir["l"], 1] > strips.stop_xy[by_dir["s"], 1]


def test_zebra_crossing_has_bars_and_gaps(cross):
    world, static = cross
    crossings = [lane for lane in world.lanes.values() if lane.function == "crossing"]
    assert len(crossings) == 4
    a, b = crossings[0].shape[0, :2], crossings[0].shape[-1, :2]
    classes = static.raster.class_at(a + np.linspace(0.0, 1.0, 200)[:, None] * (b - a))
    assert 0.3 < np.mean(classes == BevClass.ROAD_LINE) < 0.7
    assert np.all(np.isin(classes, [BevClass.ROAD_LINE, BevClass.ROAD, BevClass.SIDEWALK]))


def test_world_pixel_round_trips():
    rng = np.random.default_rng(1)
    pts = rng.uniform(-500, 500, (100, 2))
    for _ in range(5):
        ego_xy, yaw = rng.uniform(-200, 200, 2), rng.uniform(-math.pi, math.pi)
        uv = world_to_bev_px(pts, ego_xy, yaw, CFG)
        np.testing.assert_allclose(bev_px_to_world(uv, ego_xy, yaw, CFG), pts, atol=1e-9)
    np.testing.assert_allclose(bev_px_to_ego(ego_to_bev_px(pts, CFG), CFG), pts, atol=1e-9)
    np.testing.assert_allclose(ego_to_bev_px(np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 2.0]]), CFG),
                               [[128, 176], [128, 136], [120, 176]])


def test_static_raster_round_trip_and_class_lookup(straight):
    _, static = straight
    raster = static.raster
    pts = np.array([[12.3, -4.8], [250.0, 7.4], [0.05, 0.0]])
    np.testing.assert_allclose(raster.px_to_world(raster.world_to_px(pts)), pts, atol=1e-9)
    assert list(raster.class_at(np.array([[150.0, -4.8], [150.0, -7.4], [150.0, 30.0]]))) == [
        BevClass.ROAD, BevClass.SIDEWALK, BevClass.UNLABELED]


def test_render_is_deterministic_and_helpers_match(cross):
    _, static = cross
    snap = snapshot(ego(-30.0, -4.8, 0.1), [actor("c1", ActorKind.CAR, -18.0, -4.0, 0.1),
                                           actor("p", ActorKind.PEDESTRIAN, -25.0, -7.4)], {"C": "G" * 14})
    a, b = render_bev(static, snap, CFG), render_bev(static, snap, CFG)
    assert a.dtype == np.uint8 and a.shape == (256, 256) and np.array_equal(a, b)
    planes = one_hot(a)
    assert planes.shape == (9, 256, 256) and np.all(planes.sum(axis=0) == 1)
    for c in range(9):
        assert np.array_equal(planes[c] == 1, a == c)
    rgb = colorize(a)
    assert np.array_equal(rgb[a == BevClass.CAR][0], BEV_PALETTE[BevClass.CAR])


def test_other_resolution_and_ego_pixel(straight):
    _, static = straight
    cfg = BevConfig(width_px=128, height_px=200, m_per_px=0.5, ego_u_px=64.0, ego_v_px=150.0)
    bev = render_bev(static, snapshot(ego(100.0, -4.8), [actor("c", ActorKind.CAR, 120.0, -4.8)]), cfg)
    assert bev.shape == (200, 128)
    assert bev[150 - 40, 64] == BevClass.CAR  # 20 m ahead at 0.5 m/px
    assert bev[150, 64 + 5] == BevClass.SIDEWALK  # 2.6 m right -> 5.2 px


def test_config_rejects_bad_values():
    with pytest.raises(ValueError):
        BevConfig(ego_u_px=300.0)
    with pytest.raises(ValueError):
        BevConfig(m_per_px=0.0)


def _build_bridge(folder):
    """A W-E street at z = 0 crossed (no junction) by an S-N road on a bridge at z = 8, 1 lane each way."""
    from tests.nets import _netconvert, _write
    _write(folder / "bridge.nod.xml", """<nodes>
  <node id="W" x="-100" y="0" z="0" type="priority"/><node id="E" x="100" y="0" z="0" type="priority"/>
  <node id="S" x="0" y="-100" z="8" type="priority"/><node id="N" x="0" y="100" z="8" type="priority"/>
</nodes>""")
    _write(folder / "bridge.edg.xml", """<edges>
  <edge id="WE" from="W" to="E" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
  <edge id="EW" from="E" to="W" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
  <edge id="SN" from="S" to="N" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
  <edge id="NS" from="N" to="S" numLanes="1" speed="13.89" sidewalkWidth="2.0"/>
</edges>""")
    return _netconvert(folder, "bridge")


def test_bridge_is_painted_over_the_street_below(tmp_path):
    world = load_world(_build_bridge(tmp_path))
    assert {round(float(ln.shape[:, 2].mean())) for ln in world.lanes.values() if ln.function == "normal"} == {0, 8}
    raster = rasterize(world, RasterConfig())
    # Street: lanes |y| < 3.2, centre line at y = 0, sidewalks 3.2 < |y| < 5.2; the bridge likewise in x.
    assert raster.class_at(np.array([[40.0, 0.0]]))[0] == BevClass.ROAD_LINE  # away from the bridge
    # Where they overlap the bridge wins: its lane over the street's centre line, its sidewalk over the
    # street's centre line, its centre line over the street's sidewalk.
    got = raster.class_at(np.array([[1.6, 0.0], [4.2, 0.0], [0.0, 4.2]]))
    assert list(got) == [BevClass.ROAD, BevClass.SIDEWALK, BevClass.ROAD_LINE]
