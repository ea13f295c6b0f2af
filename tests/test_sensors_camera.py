"""Synthetic cameras: pinhole geometry, horizon, buildings, near-plane clipping, lights, determinism."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from ctxdrive_sumo.frames import ego_to_world
from ctxdrive_sumo.sensors.camera import HAZE, camera_pose, project_world
from ctxdrive_sumo.sensors.classes import CameraClass
from ctxdrive_sumo.sensors.config import CameraConfig, SensorConfig, default_cameras
from ctxdrive_sumo.sensors.polyfill import clip_near_into
from ctxdrive_sumo.sensors.signals import light_strips
from ctxdrive_sumo.sensors.suite import SensorSuite
from ctxdrive_sumo.sim.snapshot import ActorKind
from ctxdrive_sumo.world.map import load_world
from tests.sensor_scenes import actor, ego, snapshot, write_obstacles

FRONT = default_cameras()[1]
F = FRONT.focal_px  # 167.8 px
ALL = [f"{k}_{c}" for k in ("rgb", "semantic", "depth") for c in ("left", "front", "right")]
NO_CACHE = SensorConfig(use_cache=False)
EGO = ego(100.0, -4.8)  # straight net, lane WE_1, driving east; the front camera sits at (101.3, -4.8, 2.3)


@pytest.fixture(scope="module")
def straight_world(straight_net, tmp_path_factory):
    obstacles = write_obstacles(tmp_path_factory.mktemp("obst") / "straight.obstacles.xml", [
        ("b1", "building", [(130, 12), (140, 12), (140, 22), (130, 22)], 0.0, 12.0),
        ("w1", "wall", [(0, -12.3), (300, -12.3), (300, -12), (0, -12)], 0.0, 3.0),
        ("behind", "building", [(60, -25), (70, -25), (70, -15), (60, -15)], 0.0, 30.0),
    ])
    return load_world(straight_net, (obstacles,))


@pytest.fixture(scope="module")
def straight_suite(straight_world):
    return SensorSuite(straight_world, ALL, NO_CACHE)


@pytest.fixture(scope="module")
def empty_world(straight_net):
    return load_world(straight_net)


def _bbox(mask: np.ndarray) -> tuple[int, int, int, int]:
    rows, cols = np.nonzero(mask)
    return rows.min(), rows.max(), cols.min(), cols.max()


@pytest.mark.parametrize("distance_m", [10.0, 20.0])
def test_box_ahead_is_centred_and_scales_as_a_pinhole(empty_world, distance_m):
    suite = SensorSuite(empty_world, ["semantic_front", "depth_front"], NO_CACHE)
    # A truck (8 x 2.5 x 3.2 m, taller than the camera) with its rear face distance_m ahead of the camera.
    cx = 101.3 + distance_m + 4.0
    out = suite.render(snapshot(EGO, [actor("t1", ActorKind.TRUCK, cx, -4.8)]))
    r0, r1, c0, c1 = _bbox(out["semantic_front"] == CameraClass.CAR)
    assert (c0 + c1) / 2.0 == pytest.approx(128.0, abs=1.0)  # image centre column
    assert c1 - c0 == pytest.approx(F * 2.5 / distance_m, abs=1.5)
    assert r1 - r0 == pytest.approx(F * 3.2 / distance_m, abs=1.5)  # height ~ 1 / distance
    assert r0 == pytest.approx(128.0 - F * 0.9 / distance_m, abs=1.0)
    assert r1 == pytest.approx(128.0 + F * 2.3 / distance_m, abs=1.0)
    # The rear face is a plane at exactly distance_m: depth is exact per pixel.
    assert out["depth_front"][130, 128] == pytest.approx(distance_m, abs=0.01)


def test_box_height_halves_from_ten_to_twenty_metres(empty_world):
    suite = SensorSuite(empty_world, ["semantic_front"], NO_CACHE)
    heights = []
    for d in (10.0, 20.0):
        sem = suite.render(snapshot(EGO, [actor("t1", ActorKind.TRUCK, 101.3 + d + 4.0, -4.8)]))["semantic_front"]
        r0, r1, _, _ = _bbox(sem == CameraClass.CAR)
        heights.append(r1 - r0 + 1)
    assert heights[0] / heights[1] == pytest.approx(2.0, rel=0.06)


@pytest.mark.parametrize("pitch_deg", [0.0, 10.0, -5.0])
def test_horizon_row_follows_the_pitch(empty_world, pitch_deg):
    cams = (CameraConfig("front", 0.0, pitch_deg=pitch_deg),)
    suite = SensorSuite(empty_world, ["semantic_front", "rgb_front", "depth_front"],
                        SensorConfig(cameras=cams, use_cache=False))
    out = suite.render(snapshot(EGO))
    horizon = 128.0 - F * math.tan(math.radians(pitch_deg))  # pitch 0: the principal point row
    sem = out["semantic_front"]
    above, below = int(math.floor(horizon)) - 1, int(math.ceil(horizon)) + 1
    assert np.all(sem[: above + 1] == CameraClass.SKY)
    assert not np.any(sem[below:] == CameraClass.SKY)
    sky = out["rgb_front"][0, 128].astype(int)
    assert sky[2] > sky[0] + 40  # blue sky
    assert out["depth_front"][0, 0] == FRONT.max_depth_m
    row = 220
    expect = FRONT.z_m / (math.cos(math.radians(pitch_deg)) * (row - 128) / F - math.sin(math.radians(pitch_deg)))
    assert out["depth_front"][row, 10] == pytest.approx(expect, rel=1e-4)  # ground plane depth


def test_ground_under_the_camera_is_road_then_sidewalk(empty_world):
    suite = SensorSuite(empty_world, ["semantic_front", "semantic_right"], NO_CACHE)
    out = suite.render(snapshot(EGO))
    assert out["semantic_front"][250, 128] == CameraClass.ROAD
    # Ground point seen by the front camera at row 250, column 250: project and look up the raster.
    z = F * FRONT.z_m / (250 - 128)
    lateral = -(250 - 128) * z / F
    assert suite.raster.class_at(np.array([[101.3 + z, -4.8 + lateral]]))[0] == out["semantic_front"][250, 250]
    assert np.any(out["semantic_right"][200:] == CameraClass.SIDEWALK)


def _hull_mask(points_uv: np.ndarray, shape=(256, 256)) -> np.ndarray:
    mask = np.zeros(shape, np.uint8)
    hull = cv2.convexHull(np.rint(points_uv * 16).astype(np.int32))
    cv2.fillConvexPoly(mask, hull, 1, lineType=cv2.LINE_8, shift=4)
    return mask.astype(bool)


def test_building_appears_where_its_corners_project(straight_world, straight_suite):
    out = straight_suite.render(snapshot(EGO))
    pose = camera_pose(FRONT, EGO.xy, EGO.z, EGO.yaw)
    corners = np.array([(x, y, z) for x in (130, 140) for y in (12, 22) for z in (0, 12)], dtype=float)
    uv, depth = project_world(FRONT, pose, corners)
    assert np.all(depth > 0)
    expected = _hull_mask(uv)
    got = out["semantic_front"] == CameraClass.BUILDING
    assert np.count_nonzero(got & expected) / np.count_nonzero(got | expected) > 0.93
    west_face = np.array([[130.0, 17.0, 6.0]])
    uv_face, d_face = project_world(FRONT, pose, west_face)
    (u, v), d = uv_face[0], d_face[0]
    assert out["depth_front"][int(round(v)), int(round(u))] == pytest.approx(d, rel=0.02)
    assert not np.any(out["semantic_front"][: int(uv[:, 1].min()) - 2] == CameraClass.BUILDING)


def test_wall_crossing_the_near_plane_is_clipped_not_mirrored(straight_suite):
    out = straight_suite.render(snapshot(EGO))
    sem = out["semantic_front"]
    # The wall face y = -12 runs from behind the camera to far ahead, 7.2 m to its right.
    z = 7.2 / (127.0 / F)  # forward distance where column 255's ray meets the wall
    top, bottom = 128.0 - F * 0.7 / z, 128.0 + F * 2.3 / z
    assert np.all(sem[int(top) + 2: int(bottom) - 1, 255] == CameraClass.WALL)
    assert np.all(sem[: int(top) - 1, 255] == CameraClass.SKY)
    assert not np.any(sem[int(bottom) + 2:, 255] == CameraClass.WALL)
    assert not np.any(sem[:, :127] == CameraClass.WALL)  # nothing of it left of the centre
    assert np.any(out["semantic_right"] == CameraClass.WALL)
    assert not np.any(out["semantic_left"] == CameraClass.WALL)
    # The 30 m building behind the ego (x 60-70, right side) is in no camera.
    assert not np.any(out["semantic_right"] == CameraClass.BUILDING)


def test_clip_near_keeps_the_front_part():
    square = np.array([[-1.0, 0.0, -1.0], [1.0, 0.0, -1.0], [1.0, 0.0, 3.0], [-1.0, 0.0, 3.0]])
    out = np.zeros((10, 3))
    n = clip_near_into(square, 4, 0.5, out)
    clipped = out[:n]
    assert np.all(clipped[:, 2] >= 0.5 - 1e-12)
    assert sorted(map(tuple, clipped.round(9))) == [(-1, 0, 0.5), (-1, 0, 3), (1, 0, 0.5), (1, 0, 3)]
    assert clip_near_into(square - [0, 0, 10], 4, 0.5, out) == 0


def test_left_camera_looks_left(empty_world):
    suite = SensorSuite(empty_world, ["semantic_left", "semantic_front", "semantic_right"], NO_CACHE)
    yaw_cam = math.radians(60.0)
    p_ego = np.array([1.3 + 12.0 * math.cos(yaw_cam), 12.0 * math.sin(yaw_cam)])  # on the left camera's axis
    p = ego_to_world(p_ego, EGO.xy, EGO.yaw)
    out = suite.render(snapshot(EGO, [actor("c", ActorKind.CAR, p[0], p[1], yaw=EGO.yaw + yaw_cam)]))
    _, _, c0, c1 = _bbox(out["semantic_left"] == CameraClass.CAR)
    assert (c0 + c1) / 2.0 == pytest.approx(128.0, abs=1.5)
    assert not np.any(out["semantic_front"] == CameraClass.CAR)
    assert not np.any(out["semantic_right"] == CameraClass.CAR)


def test_pedestrian_is_labelled(empty_world):
    suite = SensorSuite(empty_world, ["semantic_front"], NO_CACHE)
    sem = suite.render(snapshot(EGO, [actor("p", ActorKind.PEDESTRIAN, 110.0, -7.4)]))["semantic_front"]
    r0, r1, _, _ = _bbox(sem == CameraClass.PEDESTRIAN)
    d = 110.0 - 101.3
    assert r1 - r0 == pytest.approx(F * 1.7 / d, abs=2.5)


@pytest.fixture(scope="module")
def cross_world(cross_net):
    return load_world(cross_net)


@pytest.mark.parametrize("state,lit,dark", [("r", CameraClass.RED_LIGHT, CameraClass.GREEN_LIGHT),
                                            ("G", CameraClass.GREEN_LIGHT, CameraClass.RED_LIGHT),
                                            ("y", CameraClass.YELLOW_LIGHT, CameraClass.RED_LIGHT)])
def test_traffic_light_lamp_lit_in_the_state_colour(cross_world, state, lit, dark):
    suite = SensorSuite(cross_world, ["semantic_front", "rgb_front"], NO_CACHE)
    stop = cross_world.lanes["WC_1"].shape[-1, :2]
    e = ego(stop[0] - 22.8, stop[1])
    out = suite.render(snapshot(e, tls_states={"C": state * 14}))
    sem = out["semantic_front"]
    assert np.count_nonzero(sem == lit) >= 4 and not np.any(sem == dark)
    assert np.any(sem == CameraClass.TRAFFIC_LIGHT) and np.any(sem == CameraClass.POLE)
    # The lit lamp of the head over WC_1 is where it projects.
    strips = light_strips(cross_world)
    i = next(k for k, lane in enumerate(strips.lane_ids) if lane == "WC_1")
    z = {"r": 5.63, "y": 5.30, "G": 4.97}[state]
    lamp = np.r_[strips.stop_xy[i] - strips.heading[i] * 0.17, z][None]
    u, v = project_world(FRONT, camera_pose(FRONT, e.xy, e.z, e.yaw), lamp)[0][0]
    assert sem[int(round(v)), int(round(u))] == lit
    assert np.all(out["rgb_front"][sem == lit].mean(axis=0) > 0)


def test_lamps_lit_after_the_ego_came_from_far_away(cross_world):
    """The lamps are picked near the ego and memoised like the other static faces: a suite that
    first rendered from 200 m away (no light in reach) lights them as a fresh suite does."""
    stop = cross_world.lanes["WC_1"].shape[-1, :2]
    snap = snapshot(ego(stop[0] - 22.8, stop[1]), tls_states={"C": "r" * 14})
    used = SensorSuite(cross_world, ["semantic_front", "rgb_front"], NO_CACHE)
    far = used.render(snapshot(ego(stop[0] - 200.0, stop[1]), tls_states={"C": "G" * 14}))
    assert not np.any(far["semantic_front"] == CameraClass.GREEN_LIGHT)
    fresh, again = SensorSuite(cross_world, ["semantic_front", "rgb_front"], NO_CACHE).render(snap), used.render(snap)
    assert np.any(again["semantic_front"] == CameraClass.RED_LIGHT)
    for name in fresh:
        assert np.array_equal(fresh[name], again[name]), name


def test_renders_are_deterministic_and_outputs_independent(straight_world, straight_suite):
    rows = [actor(f"c{i}", ActorKind.CAR, 110.0 + 7 * i, -4.8 + 3.2 * (i % 2)) for i in range(6)]
    rows.append(actor("p", ActorKind.PEDESTRIAN, 108.0, -7.4))
    snap = snapshot(ego(100.0, -4.8, 0.05), rows)
    a, b = straight_suite.render(snap), straight_suite.render(snap)
    for name in ALL:
        assert np.array_equal(a[name], b[name]), name
    rgb_only = SensorSuite(straight_world, ["rgb_front"], NO_CACHE).render(snap)
    assert np.array_equal(rgb_only["rgb_front"], a["rgb_front"])
    assert a["rgb_front"].dtype == np.uint8 and a["rgb_front"].shape == (256, 256, 3)
    assert a["depth_front"].dtype == np.float32
    # Two vehicles with different ids get their own (deterministic) body colours.
    assert len({tuple(c) for c in a["rgb_front"][a["semantic_front"] == CameraClass.CAR][:, :]}) > 2


def test_render_does_not_depend_on_what_was_rendered_before(straight_world):
    """The static near-face memo, the reused face buffer and the actor colour cache change no
    pixel: a suite that first rendered other frames (the ego 8 m back, other actors, a crowd that
    outgrows the buffer) matches a fresh one."""
    rows = [actor("c1", ActorKind.CAR, 115.0, -4.8, 0.3), actor("p", ActorKind.PEDESTRIAN, 108.0, -7.4)]
    snap = snapshot(ego(100.0, -4.8, 0.05), rows)
    used = SensorSuite(straight_world, ALL, NO_CACHE)
    used.render(snapshot(ego(92.0, -4.8), [actor("c1", ActorKind.CAR, 130.0, -1.6, 3.1)]))
    crowd = [actor(f"q{i}", ActorKind.PEDESTRIAN, 105.0 + 0.8 * i, -8.0) for i in range(80)]
    used.render(snapshot(ego(96.0, -4.8), crowd))
    used.render(snapshot(ego(96.0, -4.8), rows[1:]))
    fresh, again = SensorSuite(straight_world, ALL, NO_CACHE).render(snap), used.render(snap)
    for name in ALL:
        assert np.array_equal(fresh[name], again[name]), name


def test_far_ground_rows_sample_coarser_mip_levels():
    from ctxdrive_sumo.sensors.camera import MAX_MIP_LEVEL, make_view

    view = make_view(FRONT, texture_m_per_px=0.1)
    bands = [(a, b, level) for a, b, level, _ in view.bands]
    assert bands[0][0] == view.texture_v0 and bands[-1][1] == FRONT.crop_height_px  # every textured row, once
    # the rows left out are the ground beyond far_m, wholly hazed (the background's haze colour there)
    assert view.texture_v0 > view.ground_v0 and np.all(view.ground_depth[view.ground_v0:view.texture_v0] >= FRONT.far_m)
    assert view.ground_depth[view.texture_v0] < FRONT.far_m
    assert np.all(view.background[view.ground_v0:view.texture_v0, :, :3] == np.array(HAZE, np.uint8))
    assert all(b0 == a1 for (_, b0, _), (a1, _, _) in zip(bands, bands[1:]))
    levels = [level for _, _, level in bands]
    assert levels == sorted(levels, reverse=True) and levels[0] == MAX_MIP_LEVEL and levels[-1] == 0
    # a row samples level L where one pixel covers at least 2**L texels across: depth / f >= 0.1 * 2**L
    for a, b, level in bands:
        footprint = view.ground_depth[a:b] / F
        assert level == 0 or np.all(footprint >= 0.1 * 2 ** level - 1e-9)
        assert level == MAX_MIP_LEVEL or np.all(footprint < 0.1 * 2 ** (level + 1))


def test_ground_fades_into_haze_between_fog_start_and_far(empty_world):
    """Ground rows beyond far_m are the haze colour, rows between fog_start_m and far_m blend
    towards it, nearer rows are the ground texture (the road: darker than the haze)."""
    img = SensorSuite(empty_world, ["rgb_front"], NO_CACHE).render(snapshot(EGO, []))["rgb_front"].astype(int)
    depth = FRONT.z_m * F / (np.arange(256) - 128.0 + 1e-9)  # ground depth of each row (pitch 0)
    haze = np.array(HAZE)
    beyond = np.flatnonzero((depth >= FRONT.far_m) & (depth > 0))
    assert len(beyond) and np.all(img[beyond] == haze)
    gap = np.abs(img - haze).sum(axis=-1).mean(axis=1)  # per row: mean distance from the haze colour
    fading = np.flatnonzero((depth > FRONT.fog_start_m) & (depth < FRONT.far_m))
    near = np.flatnonzero((depth > 0) & (depth < 0.5 * FRONT.fog_start_m))
    assert len(fading) and np.all(gap[fading] > 0) and np.all(np.diff(gap[fading]) > 0)  # thinning
    assert gap[fading[0]] < 0.25 * np.median(gap[near])  # the farthest of them is mostly haze


def test_camera_config_checks():
    with pytest.raises(ValueError):
        CameraConfig("x", 0.0, fov_deg=180.0)
    with pytest.raises(ValueError):
        CameraConfig("x", 0.0, crop_width_px=500)
    cam = CameraConfig("x", 0.0)
    assert cam.focal_px == pytest.approx(400 / (2 * math.tan(math.radians(50))))
    assert cam.principal_px == (128.0, 128.0)
    r = CameraConfig("left", 60.0).rotation_cam_from_ego
    np.testing.assert_allclose(r[2], [0.5, math.sqrt(3) / 2, 0.0], atol=1e-12)  # looks forward-left


def test_extruded_walls_tile_the_outline_in_pieces_facing_out():
    from ctxdrive_sumo.sensors.scene import MAX_FACE_M, obstacle_faces
    from ctxdrive_sumo.world.map import Obstacle

    square = [(0.0, 0.0), (20.0, 0.0), (20.0, 5.0), (0.0, 5.0)]  # 20 m x 5 m, counter-clockwise
    cw_closed = np.array([*square[::-1], square[-1]])  # the same, clockwise and closed
    sides = [obstacle_faces((Obstacle("b", "building", np.array(fp), 1.0, 10.0),))[0] for fp in (square, cw_closed)]
    for a in sides[1:]:  # orientation and a closing vertex change nothing
        assert np.array_equal(a.verts, sides[0].verts) and np.array_equal(a.normal, sides[0].normal)
    walls = sides[0]
    walls = type(walls)(*(getattr(walls, f)[:-1] for f in ("verts", "normal", "centre", "radius", "rgb", "cls")))
    assert len(walls) == 3 + 1 + 3 + 1  # 20 m sides in three pieces, 5 m sides in one; the top follows
    bottom = walls.verts[:, :2, :2]
    length = np.linalg.norm(bottom[:, 1] - bottom[:, 0], axis=1)
    assert np.all(length <= MAX_FACE_M) and length.sum() == pytest.approx(50.0)
    assert np.allclose(bottom[1:, 0], bottom[:-1, 1]) and np.allclose(bottom[0, 0], bottom[-1, 1])  # one loop
    assert np.all(walls.verts[:, :2, 2] == 1.0) and np.all(walls.verts[:, 2:, 2] == 11.0)
    outward = walls.centre[:, :2] - (10.0, 2.5)
    assert np.all(np.einsum("ij,ij->i", walls.normal[:, :2], outward) > 0)


def test_ground_texture_is_the_class_colour_plus_a_tiled_noise(empty_world):
    from ctxdrive_sumo.sensors.camera import GROUND_RGB, ground_texture

    raster = SensorSuite(empty_world, ["bev"], NO_CACHE).raster
    tex = ground_texture(raster)
    assert tex.shape == (*raster.classes.shape, 4) and tex.dtype == np.uint8 and np.all(tex[..., 3] == 255)
    noise = tex[..., :3].astype(int) - GROUND_RGB[raster.classes]
    assert np.all(noise == noise[..., :1]) and 0 < np.abs(noise).max() <= 20  # one grey noise per pixel
    assert np.array_equal(noise[256:512, 256:512], noise[:256, :256])  # world-fixed, in 256-pixel tiles
    assert np.array_equal(ground_texture(raster), tex)
