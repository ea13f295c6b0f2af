"""SensorSuite: name validation, only-what-is-asked, static raster cache on disk."""

from __future__ import annotations

import numpy as np
import pytest

from ctxdrive_sumo.sensors.classes import BevClass
from ctxdrive_sumo.sensors.config import RasterConfig, SensorConfig
from ctxdrive_sumo.sensors.static_raster import RENDERER_VERSION, cache_path, load_static_raster, rasterize
from ctxdrive_sumo.sensors.suite import SensorSuite, sensor_names
from ctxdrive_sumo.sim.snapshot import ActorKind
from tests.sensor_scenes import actor, ego, snapshot


def test_unknown_name_lists_the_valid_ones(world, tmp_path):
    with pytest.raises(ValueError) as err:
        SensorSuite(world, ["bev", "lidar"], SensorConfig(cache_dir=tmp_path))
    assert "lidar" in str(err.value) and "rgb_front" in str(err.value) and "depth_left" in str(err.value)
    assert sensor_names(SensorConfig())[:4] == ("bev", "rgb_left", "rgb_front", "rgb_right")


def test_renders_exactly_the_requested_sensors(world, tmp_path):
    snap = snapshot(ego(100.0, -4.8), [actor("c", ActorKind.CAR, 110.0, -4.8)])
    suite = SensorSuite(world, ["rgb_front", "bev"], SensorConfig(cache_dir=tmp_path))
    out = suite.render(snap)
    assert list(out) == ["rgb_front", "bev"]
    assert out["bev"][136, 128] == BevClass.CAR
    front = out["rgb_front"]
    assert front.shape == (256, 256, 3) and front.dtype == np.uint8
    road = front[250, 128].astype(int)
    assert abs(road[0] - road[2]) < 25 and road.mean() < 120  # grey asphalt under the camera


def test_nothing_requested_builds_nothing(world, tmp_path):
    suite = SensorSuite(world, [], SensorConfig(cache_dir=tmp_path))
    assert suite.raster is None and suite.render(snapshot(ego(0.0, 0.0))) == {}
    assert not any(tmp_path.iterdir())


def test_static_raster_cached_by_net_hash_and_version(world, tmp_path):
    cfg = RasterConfig()
    first = load_static_raster(world, cfg, tmp_path)
    path = cache_path(world, cfg, tmp_path)
    assert path.is_file() and world.net_sha256 in path.name and f"-v{RENDERER_VERSION}-" in path.name
    assert [p.name for p in path.parent.iterdir()] == [path.name]  # no temporary files left
    again = load_static_raster(world, cfg, tmp_path)
    assert np.array_equal(first.classes, again.classes) and again.x_min_m == first.x_min_m
    assert np.array_equal(first.classes, rasterize(world, cfg).classes)
    # Another resolution is another file.
    assert cache_path(world, RasterConfig(m_per_px=0.2), tmp_path) != path


def test_damaged_cache_file_is_rebuilt(world, tmp_path):
    cfg = RasterConfig()
    path = cache_path(world, cfg, tmp_path)
    path.parent.mkdir(parents=True)
    path.write_bytes(b"not a numpy file")
    raster = load_static_raster(world, cfg, tmp_path)
    assert raster.class_at(np.array([[150.0, -4.8]]))[0] == BevClass.ROAD
    assert np.array_equal(load_static_raster(world, cfg, tmp_path).classes, raster.classes)


def test_cache_dir_from_environment(world, tmp_path, monkeypatch):
    monkeypatch.setenv("CTXDRIVE_CACHE", str(tmp_path / "env-cache"))
    SensorSuite(world, ["bev"])
    assert cache_path(world, RasterConfig(), tmp_path / "env-cache").is_file()


def test_config_cross_checks():
    from ctxdrive_sumo.sensors.config import BevConfig
    with pytest.raises(ValueError, match="flicker"):
        SensorConfig(bev=BevConfig(m_per_px=0.5))
    with pytest.raises(ValueError, match="coarser"):
        SensorConfig(raster=RasterConfig(m_per_px=0.3, marking_width_m=0.5))
