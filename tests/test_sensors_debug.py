"""Debug frame composition, PNG writing and the per-route MP4 callback."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from ctxdrive_sumo.agents.api import Observation
from ctxdrive_sumo.control import Control
from ctxdrive_sumo.hooks import RouteStart, RunInfo, StepInfo
from ctxdrive_sumo.sensors.classes import colorize
from ctxdrive_sumo.sensors.config import SensorConfig
from ctxdrive_sumo.sensors.debug import VideoWriterCallback, compose_debug_frame, write_png
from ctxdrive_sumo.sensors.suite import SensorSuite
from ctxdrive_sumo.sim.snapshot import ActorKind
from tests.sensor_scenes import actor, ego, snapshot

NAMES = ["bev", "rgb_left", "rgb_front", "rgb_right"]


@pytest.fixture(scope="module")
def suite(world):
    return SensorSuite(world, NAMES, SensorConfig(use_cache=False))


def _snap(tick: int = 0):
    return snapshot(ego(100.0 + 0.5 * tick, -4.8), [actor("c", ActorKind.CAR, 112.0, -4.8)], tick=tick)


def test_debug_frame_lays_out_bev_and_cameras(suite):
    snap = _snap()
    out = suite.render(snap)
    frame = compose_debug_frame(out, snap, ["speed 18.0 km/h", "command LANEFOLLOW"])
    assert frame.shape[1] == 4 * 256 and frame.shape[0] > 256 and frame.dtype == np.uint8
    bev_tile = frame[:256, :256]
    differs = np.any(bev_tile != colorize(out["bev"]), axis=2)
    assert 0 < np.count_nonzero(differs) < 100  # only the ego outline is added
    assert np.array_equal(frame[:256, 512:768], out["rgb_front"])
    assert np.array_equal(frame[:256, 768:1024], out["rgb_right"])
    assert frame[256:].max() > 200  # the text is drawn


def test_missing_sensor_is_a_grey_tile(suite):
    snap = _snap()
    out = suite.render(snap)
    del out["rgb_left"]
    frame = compose_debug_frame(out, snap, [])
    tile = frame[:256, 256:512]
    assert np.median(tile) == 90


def test_png_round_trip(tmp_path, suite):
    image = suite.render(_snap())["rgb_front"]
    path = write_png(tmp_path / "sub" / "front.png", image)
    back = cv2.imread(str(path), cv2.IMREAD_COLOR)[..., ::-1]
    assert np.array_equal(back, image)
    assert [p.name for p in path.parent.iterdir()] == ["front.png"]


def test_video_callback_writes_one_mp4_per_route(tmp_path, world, suite):
    run = RunInfo("straight", tmp_path / "s.sumocfg", tmp_path, "test", 0, "leaderboard-1.0", ("r0",), 1)
    cb = VideoWriterCallback(tmp_path / "video", sensor_config=SensorConfig(use_cache=False))
    for rep in (0, 1):
        route = RouteStart(run, "r0", rep, rep, None, world, 60.0)
        cb.on_route_start(route)
        for tick in range(6):
            snap = _snap(tick)
            sensors = suite.render(snap) if rep == 0 else {}  # rep 1: the callback renders them itself
            obs = Observation(tick, tick * 0.05, 5.0, np.zeros(3), 0.0, np.zeros(2), np.zeros(3), 4, sensors)
            cb.on_step(StepInfo(route, snap, obs, Control(0.1, 0.5, 0.0), [], 10.0, 0.0))
        cb.on_route_end(route, None)
    assert [p.name for p in cb.written] == ["r0_rep0.mp4", "r0_rep1.mp4"]
    for path in cb.written:
        cap = cv2.VideoCapture(str(path))
        frames = []
        while True:
            ok, f = cap.read()
            if not ok:
                break
            frames.append(f[..., ::-1])
        cap.release()
        assert len(frames) == 6
        expect = suite.render(_snap(5))["rgb_front"].astype(int)
        assert np.abs(frames[-1][:256, 512:768].astype(int) - expect).mean() < 12  # lossy codec
