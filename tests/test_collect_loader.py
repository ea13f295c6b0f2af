"""SceneLogDataset on the session's small_dataset (real expert drives, see conftest.py)."""

from __future__ import annotations

import math
import pickle
import warnings

import numpy as np
import pytest

from ctxdrive_sumo.collect import DatasetError, Perturbation, SceneLogDataset
from ctxdrive_sumo.collect.log import read_log
from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.frames import world_to_ego
from ctxdrive_sumo.sensors.classes import BevClass
from ctxdrive_sumo.sensors.config import SensorConfig


@pytest.fixture(scope="module")
def ds(small_dataset):
    return SceneLogDataset([small_dataset])


def test_loader_shapes_dtypes_and_measurements(ds, small_dataset):
    assert len(ds) > 40 and set(ds.towns_of_frames) == {"town01", "town02"}
    assert ds.towns_of_frames.shape == (len(ds),) and len(ds.meta) == 3
    s = ds.sample(3)
    rgb, bev = s["sensors"]["rgb_front"], s["sensors"]["bev"]
    assert set(s["sensors"]) == {"rgb_left", "rgb_front", "rgb_right", "bev"}
    assert rgb.shape == (256, 256, 3) and rgb.dtype == np.uint8
    assert bev.shape == (256, 256) and bev.dtype == np.uint8 and bev.max() <= max(BevClass)
    assert s["waypoints"].shape == (4, 2) and s["waypoints"].dtype == np.float32
    assert s["target_point"].shape == (2,) and s["target_point"].dtype == np.float32
    assert s["control"].shape == (3,) and s["control"].dtype == np.float32
    assert isinstance(s["speed_mps"], float) and 1 <= s["command"] <= 6
    assert s["town"] == "town01" and s["route_id"] == "1" and s["tick"] == 10 * s["frame_index"]
    # the ego stands on its lane: road (or a lane marking) under the BEV's ego pixel
    cfg = SensorConfig().bev
    assert bev[int(cfg.ego_v_px), int(cfg.ego_u_px)] in (BevClass.ROAD, BevClass.ROAD_LINE)
    pickle.loads(pickle.dumps(ds)).sample(0)  # picklable before and after use (DataLoader workers)


def test_labels_are_the_logged_future_poses_in_the_ego_frame(ds, small_dataset):
    r, k = ds.route_and_frame(7)
    log = read_log(next(small_dataset.rglob("route1_rep0")) / "log.npz")
    ego = log.ego
    s = ds.sample(7)
    expect = world_to_ego(ego[k + 1:k + 5, :2], ego[k, :2], ego[k, 3])
    np.testing.assert_allclose(s["waypoints"], expect, atol=1e-5)
    np.testing.assert_allclose(s["target_point"], log.target[k, 2:], atol=1e-5)  # what the expert was given
    # the label of each frame at +0.5 s is the next frame's position: ticks 10 apart
    assert np.all(np.diff(log.tick) == 10)
    # the last frames of a route (horizon past the end) are never returned
    frames_r0 = [ds.route_and_frame(i)[1] for i in range(len(ds)) if ds.route_and_frame(i)[0] == r]
    assert max(frames_r0) == len(log) - 5
    # a shorter horizon is the prefix of the longer; a longer one than the data's is refused
    short = SceneLogDataset([small_dataset], sensors=(), horizon=2)
    j = next(i for i in range(len(short)) if short.route_and_frame(i) == (r, k))
    np.testing.assert_array_equal(short.sample(j)["waypoints"], s["waypoints"][:2])
    with pytest.raises(UserError, match=r"^horizon 6 must lie in 1\.\.4 \(the horizon of the data in .*small_dataset"):
        SceneLogDataset([small_dataset], sensors=(), horizon=6)
    with pytest.raises(UserError, match="unknown sensor name.s. rgb_top; valid names: bev, rgb_left"):
        SceneLogDataset([small_dataset], sensors=("bev", "rgb_top"))


def _rigid(points, p: Perturbation) -> np.ndarray:
    """Points of the unperturbed ego frame in the frame of the ego moved by ``p``."""
    return world_to_ego(points, (0.0, p.lateral_m), math.radians(p.yaw_deg))


def test_perturbation_is_an_exact_rigid_transform_and_zero_changes_nothing(ds):
    i = 12
    base = ds.sample(i)
    zero = ds.sample(i, Perturbation())
    for name in base["sensors"]:
        np.testing.assert_array_equal(zero["sensors"][name], base["sensors"][name])
    np.testing.assert_array_equal(zero["waypoints"], base["waypoints"])
    p = Perturbation(lateral_m=1.2, yaw_deg=-8.0)
    moved = ds.sample(i, p)
    np.testing.assert_allclose(moved["waypoints"], _rigid(base["waypoints"], p), atol=1e-4)
    np.testing.assert_allclose(moved["target_point"], _rigid(base["target_point"][None], p)[0], atol=1e-4)
    # the images are rendered at the moved pose: the BEV differs, the measurements do not
    assert not np.array_equal(moved["sensors"]["bev"], base["sensors"]["bev"])
    assert moved["speed_mps"] == base["speed_mps"] and moved["command"] == base["command"]


def test_other_outputs_other_resolution_and_town_filter(small_dataset):
    from dataclasses import replace
    cfg = SensorConfig()
    cfg = replace(cfg, cameras=tuple(replace(c, width_px=200, height_px=150, crop_width_px=128, crop_height_px=128)
                                     for c in cfg.cameras))
    only2 = SceneLogDataset([small_dataset], sensors=("semantic_front", "depth_front"), sensor_config=cfg,
                            towns=["town02"])
    assert set(only2.towns_of_frames) == {"town02"} and all(m["town"] == "town02" for m in only2.meta)
    s = only2.sample(0)
    sem, depth = s["sensors"]["semantic_front"], s["sensors"]["depth_front"]
    assert sem.dtype == np.uint8 and depth.dtype == np.float32 and sem.shape == depth.shape == (128, 128)
    assert depth.min() > 0


def test_truncated_log_is_skipped_with_a_warning_or_an_error(small_dataset, tmp_path):
    import shutil
    copy = tmp_path / "data"
    shutil.copytree(small_dataset, copy)
    log = next(copy.rglob("route4_rep0")) / "log.npz"
    log.write_bytes(log.read_bytes()[: log.stat().st_size // 2])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        kept = SceneLogDataset([copy], sensors=())
    assert len(kept.meta) == 2 and any(str(log) in str(w.message) for w in caught)
    with pytest.raises(DatasetError, match="route4_rep0"):
        SceneLogDataset([copy], sensors=(), strict=True)
    (tmp_path / "empty").mkdir()
    with pytest.raises(DatasetError, match="no finished route"):
        SceneLogDataset([tmp_path / "empty"], sensors=())
