"""sumo-collect end to end on real libsumo: determinism, live == replayed frames, resume, noise, --render."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

from ctxdrive_sumo.collect import SceneLogDataset
from ctxdrive_sumo.collect.loader import render_frame
from ctxdrive_sumo.collect.log import FLAG_JUNCTION, FLAG_NOISE, read_log
from ctxdrive_sumo.collect.run import CollectOptions, collect
from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.hooks import Callback
from ctxdrive_sumo.sensors.suite import SensorSuite
from tests.conftest import REPO

TOWN01 = REPO / "scenarios" / "town01_train_tiny.sumocfg"
SENSORS = ("rgb_left", "rgb_front", "rgb_right", "bev", "semantic_front", "depth_front")


def _log_of(root, route: str) -> bytes:
    return (next(root.rglob(f"town01_train_tiny/route{route}_rep0")) / "log.npz").read_bytes()


class _LiveFrames(Callback):
    """Renders the sensors live in the closed loop at every saved tick."""

    def __init__(self, every: int):
        self.every, self.frames, self.suite = every, {}, None

    def on_step(self, step) -> None:
        if step.snapshot.tick % self.every == 0:
            self.suite = self.suite or SensorSuite(step.route.world, SENSORS)
            self.frames[step.snapshot.tick] = {k: v.copy() for k, v in self.suite.render(step.snapshot).items()}


class _KillAt(Callback):
    def __init__(self, route_id: str, tick: int):
        self.route_id, self.tick = route_id, tick

    def on_step(self, step) -> None:
        if step.route.route_id == self.route_id and step.snapshot.tick == self.tick:
            raise KeyboardInterrupt


def test_same_seed_gives_identical_logs_and_replayed_frames_equal_live_frames(small_dataset, tmp_path):
    live = _LiveFrames(every=10)
    collect(CollectOptions(scenarios=(TOWN01,), out=tmp_path / "again", route_ids=("1",), quiet=True), [live])
    assert _log_of(tmp_path / "again", "1") == _log_of(small_dataset, "1")  # byte for byte
    log = read_log(next((tmp_path / "again").rglob("log.npz")))
    assert sorted(live.frames) == log.tick.tolist() and len(log) > 20
    suite = SensorSuite(live.suite.world, SENSORS)
    for i, tick in enumerate(log.tick.tolist()):
        replayed, _ = render_frame(suite, log, i, 0.05)
        for name in SENSORS:
            np.testing.assert_array_equal(replayed[name], live.frames[tick][name], err_msg=f"{name} at tick {tick}")
    # the expert's junction flag marks the frames where SUMO has the ego on a junction lane
    lanes = [log.string_list[j] for j in log.ego_lane.tolist()]
    flagged = (log.flags & FLAG_JUNCTION) != 0
    internal = np.array([lane.startswith(":") for lane in lanes])
    assert flagged.any() and np.mean(flagged == internal) >= 0.85


def test_resume_after_a_kill_gives_the_uninterrupted_dataset(small_dataset, tmp_path):
    out = tmp_path / "data"
    opts = CollectOptions(scenarios=(TOWN01,), out=out, route_ids=("1", "4"), quiet=True)
    with pytest.raises(KeyboardInterrupt):
        collect(opts, [_KillAt("4", 120)])
    route4 = out / "town01_train_tiny" / "route4_rep0"
    assert (out / "town01_train_tiny" / "route1_rep0" / "meta.json").exists() and not (route4 / "meta.json").exists()
    assert len(SceneLogDataset([out], sensors=()).meta) == 1  # the loader never reads the interrupted route
    written = collect(opts)
    assert [m["route_id"] for m in written] == ["4"]  # route 1 kept, route 4 redone
    for route in ("1", "4"):
        assert _log_of(out, route) == _log_of(small_dataset, route)
    with pytest.raises(UserError, match="holds a different dataset.*horizon"):
        collect(CollectOptions(scenarios=(TOWN01,), out=out, route_ids=("1",), horizon=6, quiet=True))


def test_noise_bursts_are_flagged_left_out_and_rendered_folders_match_the_loader(tmp_path):
    out = tmp_path / "noisy"  # horizon 6 (3 s): the 1/2/3 s open-loop metric's labels
    collect(CollectOptions(scenarios=(TOWN01,), out=out, route_ids=("4",), noise=0.4, render=True, horizon=6,
                           quiet=True))
    folder = out / "town01_train_tiny" / "route4_rep0"
    log = read_log(folder / "log.npz")
    noisy = (log.flags & FLAG_NOISE) != 0
    assert noisy.any() and not noisy.all()
    assert np.any(np.abs(log.applied[noisy] - log.control[noisy]).max(axis=1) > 0)  # the burst changed the control
    np.testing.assert_array_equal(log.applied[~noisy], log.control[~noisy])  # clean frames drive the expert's
    clean = SceneLogDataset([out], sensors=("rgb_front", "bev"))
    every = SceneLogDataset([out], sensors=(), include_noisy=True)
    kept = {clean.route_and_frame(i)[1] for i in range(len(clean))}
    assert len(every) == len(log) - 6 and 0 < len(clean) < len(every) and clean.horizon == 6
    for k in kept:  # no kept label window (frames k .. k + 5) overlaps a burst
        assert not noisy[k:k + 6].any()
    # --render: TransFuser folders, one entry per frame, equal to what the loader renders
    for sub in ("rgb_left", "rgb_front", "rgb_right", "topdown", "measurements"):
        assert len(list((folder / sub).iterdir())) == len(log)
    i = 0
    k = clean.route_and_frame(i)[1]
    s = clean.sample(i)
    png = cv2.cvtColor(cv2.imread(str(folder / "rgb_front" / f"{k:04d}.png")), cv2.COLOR_BGR2RGB)
    np.testing.assert_array_equal(png, s["sensors"]["rgb_front"])
    np.testing.assert_array_equal(cv2.imread(str(folder / "topdown" / f"{k:04d}.png"), cv2.IMREAD_UNCHANGED),
                                  s["sensors"]["bev"])
    m = json.loads((folder / "measurements" / f"{k:04d}.json").read_text())
    assert s["waypoints"].shape == (6, 2)
    np.testing.assert_allclose(m["waypoints"], s["waypoints"], atol=1e-5)
    assert m["label_valid"] and m["command"] == s["command"] and abs(m["speed"] - s["speed_mps"]) < 1e-9
    last = json.loads((folder / "measurements" / f"{len(log) - 1:04d}.json").read_text())
    assert not last["label_valid"] and last["waypoints"] == []
