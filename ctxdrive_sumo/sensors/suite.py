"""The sensor suite the runner uses: builds only the requested sensors, renders them per snapshot.

Sensor names: ``"bev"`` ((H, W) uint8 :class:`BevClass`), and for each camera ``c`` of
the config (default ``left``, ``front``, ``right``): ``"rgb_c"`` ((H, W, 3) uint8 RGB),
``"semantic_c"`` ((H, W) uint8 :class:`CameraClass`), ``"depth_c"`` ((H, W) float32 m).

The static raster is built (or read from the cache) once, at construction; an
unrequested sensor costs nothing per frame.  Rendering is single-threaded Python +
OpenCV + numba; to measure one core, call ``cv2.setNumThreads(1)`` in the program (this
module never changes process-wide settings).  A suite reuses its face buffer, its cameras'
canvases and the last light-strip classes from frame to frame: use one suite per thread.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from ctxdrive_sumo.sensors.bev import BevStatic, render_bev
from ctxdrive_sumo.sensors.camera import CameraStatic, build_camera_static, make_view
from ctxdrive_sumo.sensors.camera_render import render_cameras
from ctxdrive_sumo.sensors.config import SensorConfig, default_cache_dir
from ctxdrive_sumo.sensors.signals import light_strips
from ctxdrive_sumo.sensors.static_raster import StaticRaster, load_static_raster
from ctxdrive_sumo.sim.snapshot import WorldSnapshot
from ctxdrive_sumo.world.map import WorldMap

CAMERA_OUTPUTS = ("rgb", "semantic", "depth")


def sensor_names(config: SensorConfig) -> tuple[str, ...]:
    """Every sensor name valid under ``config``."""
    return ("bev",) + tuple(f"{kind}_{cam.name}" for kind in CAMERA_OUTPUTS for cam in config.cameras)


class SensorSuite:
    """Renders the named sensors of one network.

    Args:
        world: the static map.
        names: sensor names (see module docstring); unknown names raise ValueError.
        config: sensor configuration (defaults: :class:`SensorConfig`).
    """

    def __init__(self, world: WorldMap, names: Sequence[str], config: SensorConfig | None = None):
        self.config = config or SensorConfig()
        valid = sensor_names(self.config)
        unknown = [n for n in names if n not in valid]
        if unknown:
            raise ValueError(f"unknown sensor name(s) {unknown}; valid names: {', '.join(valid)}")
        self.names = tuple(dict.fromkeys(names))
        self.world = world
        self._camera_outputs: dict[str, frozenset[str]] = {}
        for name in self.names:
            if name != "bev":
                kind, cam = name.split("_", 1)
                self._camera_outputs[cam] = self._camera_outputs.get(cam, frozenset()) | {kind}
        self._raster: StaticRaster | None = None
        self._bev: BevStatic | None = None
        self._camera: CameraStatic | None = None
        self._views = {}
        if self.names:
            cache = (self.config.cache_dir or default_cache_dir()) if self.config.use_cache else None
            self._raster = load_static_raster(world, self.config.raster, cache)
            strips = light_strips(world)
            if "bev" in self.names:
                self._bev = BevStatic(self._raster, strips)
            if self._camera_outputs:
                self._camera = build_camera_static(world, self._raster, strips)
                self._views = {c: make_view(self.config.camera(c), self._raster.m_per_px)
                               for c in self._camera_outputs}

    @property
    def raster(self) -> StaticRaster | None:
        """The static raster (None when no sensor was requested)."""
        return self._raster

    def render(self, snapshot: WorldSnapshot) -> dict[str, np.ndarray]:
        """Render every requested sensor for ``snapshot``: name -> array (see module docstring)."""
        out: dict[str, np.ndarray] = {}
        if self._bev is not None:
            out["bev"] = render_bev(self._bev, snapshot, self.config.bev)
        if self._camera is not None:
            images = render_cameras(self._camera, self._views, snapshot, self._camera_outputs)
            for cam, kinds in images.items():
                for kind, image in kinds.items():
                    out[f"{kind}_{cam}"] = image
        return {name: out[name] for name in self.names}
