"""``--render``: image folders in TransFuser's layout, rendered from a route's scene log.

Per route folder, per frame ``NNNN`` (the frame index, 4 digits)::

    rgb_left/NNNN.png  rgb_front/NNNN.png  rgb_right/NNNN.png   camera images (RGB)
    topdown/NNNN.png                                           BEV class ids (8-bit, BevClass 0..8)
    measurements/NNNN.json                                     x, y, theta, speed, steer, throttle, brake,
                                                               command, target point, waypoints

The images come from the log through the loader's own path (:func:`render_frame`), so they
are what :class:`SceneLogDataset` returns for the default sensor config.  ``x``, ``y``:
box centre, world frame (SUMO network, m); ``theta``: yaw rad CCW from east;
``target_point`` and ``waypoints`` in the ego frame (x forward, y left, m), ``waypoints``
shorter than ``horizon`` (and ``label_valid`` false) for the route's last frames.
"""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np

from ctxdrive_sumo.collect.labels import waypoints
from ctxdrive_sumo.collect.loader import render_frame
from ctxdrive_sumo.collect.log import SceneLog
from ctxdrive_sumo.sensors.config import SensorConfig

def measurements(log: SceneLog, i: int, horizon: int) -> dict:
    """The measurements JSON of frame ``i`` (see module docstring)."""
    a = log.arrays
    e = a["ego"][i]
    steer, throttle, brake = a["control"][i].tolist()
    n = min(horizon, len(log) - 1 - i)
    wps = waypoints(a["ego"][:, :2], i, n, e[:2], float(e[3])).astype(np.float64)
    return {"x": float(e[0]), "y": float(e[1]), "theta": float(e[3]), "speed": float(e[4]), "steer": steer,
            "throttle": throttle, "brake": brake, "command": int(a["command"][i]),
            "target_point": a["target"][i, 2:].tolist(), "target_point_world": a["target"][i, :2].tolist(),
            "waypoints": wps.tolist(), "label_valid": n == horizon, "tick": int(a["tick"][i]),
            "flags": int(a["flags"][i])}


class RouteRenderer:
    """Writes a route's image folders (the recorder calls it with the route's log arrays)."""

    def __init__(self, world, step_length_s: float, horizon: int, config: SensorConfig | None = None):
        from ctxdrive_sumo.sensors.suite import SensorSuite
        cfg = config or SensorConfig()
        cams = [c.name for c in cfg.cameras]
        self.folders = {f"rgb_{c}": f"rgb_{c}" for c in cams}
        self.suite = SensorSuite(world, [*self.folders, "bev"], cfg)
        self.step_length_s, self.horizon = step_length_s, horizon

    def __call__(self, folder: Path, arrays: dict) -> None:
        log = SceneLog(folder, arrays)
        for name in [*self.folders.values(), "topdown", "measurements"]:
            (folder / name).mkdir(exist_ok=True)
        for i in range(len(log)):
            sensors, _ = render_frame(self.suite, log, i, self.step_length_s)
            for name, sub in self.folders.items():
                _write_png(folder / sub / f"{i:04d}.png", cv2.cvtColor(sensors[name], cv2.COLOR_RGB2BGR))
            _write_png(folder / "topdown" / f"{i:04d}.png", sensors["bev"])
            # plain writes: the folder is emptied when a route is redone, and meta.json comes last
            (folder / "measurements" / f"{i:04d}.json").write_text(json.dumps(measurements(log, i, self.horizon)))


def _write_png(path: Path, image: np.ndarray) -> None:
    ok, data = cv2.imencode(".png", image)
    if not ok:
        raise OSError(f"{path}: PNG encoding failed")
    path.write_bytes(data.tobytes())
