"""``SceneLogDataset``: a numpy-only loader that renders training frames from scene logs.

It indexes the data folders written by ``sumo-collect``, and for frame i rebuilds the
:class:`~ctxdrive_sumo.sim.snapshot.WorldSnapshot` the sensors saw, optionally with the
ego moved by a :class:`Perturbation`, renders the requested sensors with any
:class:`~ctxdrive_sumo.sensors.config.SensorConfig`, and returns them with the labels
(waypoints and target point in the rendered ego's frame).  The contract with ``policy/`` is
/work/drafts/LOADER_API.md (the README's "Training data" section).

The logs are read whole and validated when the dataset is made (about 6 MB in memory per
hour of driving); the map, static raster and sensor suite of each
network are built on first use in each process, so a dataset can be pickled before use and
sent to DataLoader workers.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path
from typing import Sequence

import numpy as np

from ctxdrive_sumo.collect.labels import Perturbation, label_valid, noisy_labels, target_point, waypoints
from ctxdrive_sumo.collect.log import FLAG_NOISE, DatasetError, SceneLog, read_log
from ctxdrive_sumo.collect.recorder import META_NAME, log_matches_meta
from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.sensors.config import SensorConfig

DEFAULT_SENSORS = ("rgb_left", "rgb_front", "rgb_right", "bev")


def find_routes(roots: Sequence[str | Path]) -> list[Path]:
    """The meta.json files under the data folders, sorted (a folder without any is an error)."""
    found = []
    for root in roots:
        root = Path(root)
        if not root.is_dir():
            raise DatasetError(root, "data folder not found")
        metas = sorted(root.rglob(META_NAME))
        if not metas:
            raise DatasetError(root, "holds no finished route (no meta.json); is it a sumo-collect folder?")
        found += metas
    return found


def _network_paths(meta: dict, folder: Path) -> tuple[Path, tuple[Path, ...]]:
    """The network and additional files a route was driven on: the recorded path, else the path
    relative to the route's scenario folder (a data folder moved together with the repository)."""
    def locate(entry: dict) -> Path:
        for p in (Path(entry["path"]), folder.parent / entry["relpath"]):
            if p.is_file():
                return p
        raise DatasetError(folder / META_NAME, f"network file {entry['path']} not found")
    return locate(meta["network"]), tuple(locate(e) for e in meta.get("additional", ()))


def _pose(log: SceneLog, i: int, perturbation: Perturbation | None) -> tuple[float, float, float]:
    """Frame ``i``'s ego box centre and yaw (world frame), moved by ``perturbation``."""
    x, y, _, yaw = log.arrays["ego"][i, :4].tolist()
    return perturbation.apply(x, y, yaw) if perturbation is not None else (x, y, yaw)


def render_frame(suite, log: SceneLog, i: int, step_length_s: float,
                 perturbation: Perturbation | None = None) -> tuple[dict, tuple[float, float, float]]:
    """Sensors of frame ``i`` (the ego moved by ``perturbation``) and the rendered ego pose (x, y, yaw)."""
    x, y, yaw = _pose(log, i, perturbation)
    if perturbation is not None and not perturbation.is_zero:
        snap = log.snapshot(i, step_length_s, log.ego_state(i, x, y, yaw))
    else:
        snap = log.snapshot(i, step_length_s)
    return suite.render(snap), (x, y, yaw)


class SceneLogDataset:
    """Frames of scene logs (see module docstring and LOADER_API.md).

    Args:
        roots: data folders written by ``sumo-collect``.
        sensors: SensorSuite names to render (``rgb_*`` (H, W, 3) uint8, ``bev`` (H, W) uint8,
            ``semantic_*`` (H, W) uint8, ``depth_*`` (H, W) float32); an unknown name is a UserError.
        sensor_config: the rig and resolutions (default ``SensorConfig()``).
        horizon: waypoints per label (default and maximum: the data's horizon; outside 1..that
            a UserError).
        include_failed: keep routes the expert failed.
        include_noisy: keep frames whose label window overlaps a noise burst.
        towns: keep only these towns (None: all).
        strict: a truncated or corrupt log raises DatasetError instead of a warning and a skip.
    """

    def __init__(self, roots: Sequence[str | Path], sensors: Sequence[str] = DEFAULT_SENSORS,
                 sensor_config: SensorConfig | None = None, horizon: int | None = None,
                 include_failed: bool = False, include_noisy: bool = False, towns: Sequence[str] | None = None,
                 strict: bool = False):
        if isinstance(roots, (str, Path)):
            roots = [roots]
        if isinstance(towns, str):
            towns = [towns]
        self.sensor_names = tuple(sensors)
        self.sensor_config = sensor_config or SensorConfig()
        from ctxdrive_sumo.sensors.suite import sensor_names
        unknown = [n for n in self.sensor_names if n not in sensor_names(self.sensor_config)]
        if unknown:
            raise UserError(f"unknown sensor name(s) {', '.join(unknown)}; valid names: "
                            f"{', '.join(sensor_names(self.sensor_config))}")
        self.meta: list[dict] = []
        self._logs: list[SceneLog] = []
        self._folders: list[Path] = []
        for meta_path in find_routes(roots):
            loaded = self._load(meta_path, strict)
            if loaded is None:
                continue
            meta, log = loaded
            if (towns is not None and meta["town"] not in towns) or (meta["failed"] and not include_failed):
                continue
            self.meta.append(meta)
            self._logs.append(log)
            self._folders.append(meta_path.parent)
        data_h = {int(m["horizon"]) for m in self.meta}
        self.horizon = int(horizon) if horizon is not None else min(data_h, default=4)
        if self.horizon < 1 or (data_h and self.horizon > min(data_h)):
            raise UserError(f"horizon {self.horizon} must lie in 1..{min(data_h, default=max(self.horizon, 1))} "
                            f"(the horizon of the data in {', '.join(str(r) for r in roots)})")
        self._index = self._build_index(include_noisy)
        self.towns_of_frames = np.array([self.meta[r]["town"] for r in self._index[:, 0]], dtype=str) \
            if len(self._index) else np.zeros(0, dtype=str)
        self._suites: dict = {}

    @staticmethod
    def _load(meta_path: Path, strict: bool):
        try:
            try:
                meta = json.loads(meta_path.read_text(encoding="utf-8"))
                log_path = meta_path.parent / meta["log"]
                _ = (meta["town"], meta["failed"], meta["horizon"], meta["step_length_s"], meta["network"])
            except (ValueError, KeyError, TypeError) as exc:
                raise DatasetError(meta_path, f"not a scene-log meta.json ({type(exc).__name__}: {exc})") from None
            log = read_log(log_path)
            if not log_matches_meta(log_path, meta):
                raise DatasetError(log_path, "scene log does not match its meta.json (size or sha256)")
            if len(log) != meta.get("frames"):
                raise DatasetError(log_path, f"scene log has {len(log)} frames, meta.json says {meta.get('frames')}")
        except DatasetError as exc:
            if strict:
                raise
            warnings.warn(f"skipped: {exc}", stacklevel=3)
            return None
        return meta, log

    def _build_index(self, include_noisy: bool) -> np.ndarray:
        rows = []
        for r, log in enumerate(self._logs):
            keep = label_valid(len(log), self.horizon)
            if not include_noisy:
                keep &= ~noisy_labels(log.arrays["flags"], FLAG_NOISE, self.horizon)
            frames = np.flatnonzero(keep)
            rows.append(np.stack([np.full(len(frames), r), frames], axis=1))
        return np.concatenate(rows).astype(np.int64) if rows else np.zeros((0, 2), np.int64)

    def __len__(self) -> int:
        return len(self._index)

    def __getstate__(self):
        state = dict(self.__dict__)
        state["_suites"] = {}  # maps and renderers are rebuilt in each process
        return state

    def suite(self, r: int):
        """The SensorSuite of route ``r``'s network, built on first use in this process."""
        meta = self.meta[r]
        key = (meta["network"]["sha256"], tuple(e["sha256"] for e in meta.get("additional", ())))
        suite = self._suites.get(key)
        if suite is None:
            from ctxdrive_sumo.sensors.suite import SensorSuite
            from ctxdrive_sumo.world.map import load_world
            net, additional = _network_paths(meta, self._folders[r])
            suite = self._suites[key] = SensorSuite(load_world(net, additional), self.sensor_names,
                                                    self.sensor_config)
        return suite

    def route_and_frame(self, i: int) -> tuple[int, int]:
        """(route index into ``meta``, frame index in its log) of sample ``i``."""
        r, k = self._index[i]
        return int(r), int(k)

    def sample(self, i: int, perturbation: Perturbation | None = None) -> dict:
        """Sample ``i`` (see LOADER_API.md): sensors, labels and measurements, numpy arrays."""
        if not -len(self) <= i < len(self):
            raise IndexError(f"sample {i} out of range for {len(self)} samples")
        r, k = self.route_and_frame(i % len(self))
        meta, log = self.meta[r], self._logs[r]
        if self.sensor_names:
            sensors, (x, y, yaw) = render_frame(self.suite(r), log, k, float(meta["step_length_s"]), perturbation)
        else:  # labels only
            sensors, (x, y, yaw) = {}, _pose(log, k, perturbation)
        a = log.arrays
        origin = (x, y)
        return {"sensors": sensors,
                "waypoints": waypoints(a["ego"][:, :2], k, self.horizon, origin, yaw),
                "target_point": target_point(a["target"][k, :2], origin, yaw),
                "speed_mps": float(a["ego"][k, 4]), "command": int(a["command"][k]),
                "control": a["control"][k].astype(np.float32),
                "town": str(meta["town"]), "route_id": str(meta["route_id"]), "tick": int(a["tick"][k]),
                "frame_index": k}

    def __getitem__(self, i: int) -> dict:
        return self.sample(i)
