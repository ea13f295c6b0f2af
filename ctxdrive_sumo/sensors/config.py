"""Frozen sensor configuration: BEV grid, static raster, cameras.

Defaults and why (see the sensors section of the README):

* BEV 256 x 256 px at 0.25 m/px (64 m x 64 m), ego centre at pixel (u=128, v=176):
  44 m ahead, 20 m behind, 32 m to each side.  At 50 km/h the stopping distance
  with 1 s reaction and 4.5 m/s^2 braking is ~35 m, so a red light or a stopped
  car enters the map before the last comfortable braking point.
* Cameras as in TransFuser (2021): 1.3 m ahead of the ego centre, 2.3 m high,
  yaw +60 / 0 / -60 deg in the ego frame (left / front / right; CARLA writes the
  left camera as yaw -60 because its frame is left-handed), 400 x 300 px, FOV 100 deg,
  centre-cropped to 256 x 256 (rendered directly at the crop, same focal length).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class BevConfig:
    """The ego-centred BEV grid (heading up: ego x forward = image up, ego y left = image left).

    Attributes:
        width_px, height_px: raster size.
        m_per_px: metres per pixel (square pixels).
        ego_u_px, ego_v_px: pixel (column, row) of the ego box centre; integer pixel
            coordinates are pixel centres.
        draw_ego: draw the ego's own box as CAR (off: the map shows what is under the ego).
        max_dz_m: actors more than this above/below the ego's elevation are not drawn
            (traffic on a bridge above or a street below).
        min_box_m: boxes are drawn at least this long and wide, so pedestrians stay visible.
        light_strip_m: length of the traffic-light stop-line strip, back from the stop line.
    """

    width_px: int = 256
    height_px: int = 256
    m_per_px: float = 0.25
    ego_u_px: float = 128.0
    ego_v_px: float = 176.0
    draw_ego: bool = False
    max_dz_m: float = 4.0
    min_box_m: float = 0.5
    light_strip_m: float = 2.0

    def __post_init__(self):
        if self.width_px <= 0 or self.height_px <= 0:
            raise ValueError(f"BEV size must be positive, got {self.width_px}x{self.height_px}")
        if not self.m_per_px > 0:
            raise ValueError(f"BEV m_per_px must be > 0, got {self.m_per_px}")
        if not (0 <= self.ego_u_px < self.width_px and 0 <= self.ego_v_px < self.height_px):
            raise ValueError(f"ego pixel ({self.ego_u_px}, {self.ego_v_px}) outside the "
                             f"{self.width_px}x{self.height_px} BEV")
        if self.light_strip_m <= 0 or self.min_box_m < 0 or self.max_dz_m <= 0:
            raise ValueError("light_strip_m and max_dz_m must be > 0, min_box_m >= 0")

    @property
    def radius_m(self) -> float:
        """Distance from the ego to the farthest BEV corner (for culling)."""
        du = max(self.ego_u_px, self.width_px - self.ego_u_px)
        dv = max(self.ego_v_px, self.height_px - self.ego_v_px)
        return math.hypot(du, dv) * self.m_per_px


@dataclass(frozen=True)
class RasterConfig:
    """The world-aligned static raster (rasterised once per network, cached on disk).

    Attributes:
        m_per_px: texture resolution.
        margin_m: border added around the network's extent.
        marking_width_m: width of lane markings, stop lines and zebra bars.  Must be at
            least the BEV's m_per_px, or nearest-neighbour warping makes lines flicker.
        dash_m, gap_m: dashed-line pattern between lanes of the same direction.
        zebra_bar_m: width of a zebra bar along the crossing (gaps are as wide).
        stop_line_m: width of the painted stop line at controlled lane ends.
        level_step_m: lanes are painted in elevation bands of this height, lowest first,
            so a bridge covers the street below (the raster is a top-down view).
    """

    m_per_px: float = 0.1
    margin_m: float = 20.0
    marking_width_m: float = 0.3
    dash_m: float = 3.0
    gap_m: float = 5.0
    zebra_bar_m: float = 0.5
    stop_line_m: float = 0.4
    level_step_m: float = 3.0

    def __post_init__(self):
        for name in ("m_per_px", "marking_width_m", "dash_m", "gap_m", "zebra_bar_m", "stop_line_m",
                     "level_step_m"):
            if not getattr(self, name) > 0:
                raise ValueError(f"RasterConfig.{name} must be > 0, got {getattr(self, name)!r}")
        if self.margin_m < 0:
            raise ValueError(f"RasterConfig.margin_m must be >= 0, got {self.margin_m}")

    def key(self) -> str:
        """A short string that identifies these parameters in a cache file name."""
        vals = (self.m_per_px, self.margin_m, self.marking_width_m, self.dash_m, self.gap_m,
                self.zebra_bar_m, self.stop_line_m, self.level_step_m)
        return "-".join(f"{v:g}" for v in vals)


@dataclass(frozen=True)
class CameraConfig:
    """A pinhole camera rigidly mounted on the ego.

    Mount (ego frame: x forward, y left, z up from the ego's ground contact, metres):
    ``x_m, y_m, z_m``; ``yaw_deg`` counter-clockwise seen from above (+60 looks left);
    ``pitch_deg`` positive looks up.  Image: x right, y down; integer pixel coordinates
    are pixel centres.  The sensor is ``width_px x height_px`` with horizontal field of
    view ``fov_deg`` (CARLA's intrinsics: f = W / (2 tan(fov/2)), principal point at the
    image centre), centre-cropped to ``crop_width_px x crop_height_px``; the renderer
    draws the crop directly (same focal length, principal point at the crop centre).

    ``near_m``: near clipping plane.  ``far_m``: objects farther than this are not drawn.
    ``fog_start_m``: colours fade towards the horizon haze from this distance to ``far_m``.
    ``max_depth_m``: depth written for the sky.
    """

    name: str
    yaw_deg: float
    x_m: float = 1.3
    y_m: float = 0.0
    z_m: float = 2.3
    pitch_deg: float = 0.0
    width_px: int = 400
    height_px: int = 300
    fov_deg: float = 100.0
    crop_width_px: int = 256
    crop_height_px: int = 256
    near_m: float = 0.1
    far_m: float = 100.0
    fog_start_m: float = 60.0
    max_depth_m: float = 1000.0

    def __post_init__(self):
        if not 0.0 < self.fov_deg < 179.0:
            raise ValueError(f"camera {self.name}: fov_deg must be in (0, 179), got {self.fov_deg}")
        if not (0 < self.crop_width_px <= self.width_px and 0 < self.crop_height_px <= self.height_px):
            raise ValueError(f"camera {self.name}: crop {self.crop_width_px}x{self.crop_height_px} must fit "
                             f"in {self.width_px}x{self.height_px}")
        if self.z_m <= 0:
            raise ValueError(f"camera {self.name}: z_m must be above the ground, got {self.z_m}")
        if not 0 < self.near_m < self.fog_start_m <= self.far_m <= self.max_depth_m:
            raise ValueError(f"camera {self.name}: need 0 < near_m < fog_start_m <= far_m <= max_depth_m")
        if abs(self.pitch_deg) >= 80.0:
            raise ValueError(f"camera {self.name}: |pitch_deg| must be < 80, got {self.pitch_deg}")

    @cached_property
    def focal_px(self) -> float:
        return self.width_px / (2.0 * math.tan(math.radians(self.fov_deg) / 2.0))

    @property
    def principal_px(self) -> tuple[float, float]:
        """(cx, cy) of the cropped image."""
        return self.crop_width_px / 2.0, self.crop_height_px / 2.0

    @cached_property
    def intrinsics(self) -> np.ndarray:
        """(3, 3) K of the cropped image."""
        f = self.focal_px
        cx, cy = self.principal_px
        return np.array([[f, 0.0, cx], [0.0, f, cy], [0.0, 0.0, 1.0]])

    @cached_property
    def rotation_cam_from_ego(self) -> np.ndarray:
        """(3, 3) R with rows (right, down, forward) in ego axes: p_cam = R @ (p_ego - mount)."""
        yaw, pitch = math.radians(self.yaw_deg), math.radians(self.pitch_deg)
        fwd = np.array([math.cos(yaw) * math.cos(pitch), math.sin(yaw) * math.cos(pitch), math.sin(pitch)])
        right = np.array([math.sin(yaw), -math.cos(yaw), 0.0])
        down = np.cross(fwd, right)
        return np.stack([right, down, fwd])

    @cached_property
    def mount_m(self) -> np.ndarray:
        return np.array([self.x_m, self.y_m, self.z_m])


def default_cameras() -> tuple[CameraConfig, ...]:
    """TransFuser (2021) rig: left (+60 deg), front, right (-60 deg)."""
    return (CameraConfig("left", 60.0), CameraConfig("front", 0.0), CameraConfig("right", -60.0))


def default_cache_dir() -> Path:
    """$CTXDRIVE_CACHE, else ~/.cache/ctxdrive-sumo (read when called, never at import)."""
    env = os.environ.get("CTXDRIVE_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "ctxdrive-sumo"


@dataclass(frozen=True)
class SensorConfig:
    """Everything the sensors need besides the map and the snapshot.

    ``cache_dir`` None means :func:`default_cache_dir`; ``use_cache`` False rasterises
    in memory and touches no disk.
    """

    bev: BevConfig = field(default_factory=BevConfig)
    raster: RasterConfig = field(default_factory=RasterConfig)
    cameras: tuple[CameraConfig, ...] = field(default_factory=default_cameras)
    cache_dir: Path | None = None
    use_cache: bool = True

    def __post_init__(self):
        if self.raster.m_per_px > self.bev.m_per_px:
            raise ValueError(f"raster m_per_px {self.raster.m_per_px} is coarser than the BEV's "
                             f"{self.bev.m_per_px}")
        if self.raster.marking_width_m < self.bev.m_per_px:
            raise ValueError(f"marking_width_m {self.raster.marking_width_m} < BEV m_per_px "
                             f"{self.bev.m_per_px}: lines would flicker in the BEV")
        names = [c.name for c in self.cameras]
        if len(set(names)) != len(names):
            raise ValueError(f"duplicate camera names: {names}")

    def camera(self, name: str) -> CameraConfig:
        for cam in self.cameras:
            if cam.name == name:
                return cam
        raise KeyError(f"no camera named {name!r}; cameras: {[c.name for c in self.cameras]}")
