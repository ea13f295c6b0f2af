"""Synthetic perspective cameras: a CPU rasteriser of a flat-ground, box-world scene.

Per camera and frame:
1. the ground is a plane at the ego's elevation, so its image is a homography of
   the world-aligned ground texture (``cv2.warpPerspective``, rows below the horizon
   only); the sky is a fixed gradient above the horizon; distant rows fade into haze;
2. faces (extruded obstacles, traffic-light structures with lit lamps, actor boxes)
   are back-face culled, frustum culled, clipped against the near plane
   (Sutherland-Hodgman, so nothing behind the camera is mirrored), sorted far to near
   by the distance of their centres (painter's algorithm) and filled with
   ``cv2.fillConvexPoly`` / ``cv2.fillPoly``.
The semantic image (:class:`CameraClass`) and the depth image (float32 metres along
the optical axis, exact per pixel for planar faces; ``max_depth_m`` for the sky) come
from the same pass and cost nothing unless requested.

Limitations: one ground plane (no slopes, bridge decks are not drawn), no shadows,
painter's-order artefacts for interpenetrating boxes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from ctxdrive_sumo.sensors.config import CameraConfig
from ctxdrive_sumo.sensors.scene import FaceGrid, FaceSet, Lamps, light_structures, obstacle_faces
from ctxdrive_sumo.sensors.signals import LightStrips
from ctxdrive_sumo.sensors.static_raster import StaticRaster
from ctxdrive_sumo.world.map import WorldMap

OUTPUTS = ("rgb", "semantic", "depth")
HAZE = np.array([200, 210, 222], dtype=np.float64)
SKY_TOP = np.array([90, 145, 215], dtype=np.float64)
TERRAIN = (96, 112, 72)

#: RGB of each BevClass on the ground texture (only the static classes occur there).
GROUND_RGB = np.array([TERRAIN, (0, 0, 0), (225, 225, 215), (78, 78, 82), (160, 152, 142), (0, 0, 0),
                       (0, 0, 0), (0, 0, 0), (0, 0, 0)], dtype=np.int16)


def ground_texture(raster: StaticRaster, seed: int = 7) -> np.ndarray:
    """(H, W, 3) uint8 RGB ground texture of a class raster, with deterministic world-fixed noise."""
    rng = np.random.default_rng(seed)
    white = np.pad(rng.normal(0.0, 1.0, (256, 256)).astype(np.float32), 16, mode="wrap")
    tile = cv2.GaussianBlur(white, (0, 0), 3.0)[16:-16, 16:-16]  # seamless: blurred with wrap-around
    tile = 6.0 * tile / max(float(np.abs(tile).max()), 1e-6) + rng.normal(0.0, 2.0, (256, 256))
    h, w = raster.classes.shape
    noise = np.tile(tile.astype(np.int16), (h // 256 + 1, w // 256 + 1))[:h, :w]
    tex = GROUND_RGB[raster.classes] + noise[..., None]
    return np.clip(tex, 0, 255).astype(np.uint8)


@dataclass(frozen=True, eq=False)
class CameraView:
    """Per-camera constants derived once from a :class:`CameraConfig` (cropped image)."""

    cfg: CameraConfig
    horizon_v: float  # image row of the horizon (may be outside the image)
    ground_v0: int  # first image row that sees the ground
    xn: np.ndarray  # (W,) normalised x of each column
    yn: np.ndarray  # (H,) normalised y of each row
    ground_depth: np.ndarray  # (H,) float64 depth of the ground per row (inf where sky)
    fog: np.ndarray  # (H,) float64 ground haze factor per row in [0, 1]
    background: np.ndarray  # (H, W, 3) uint8 sky gradient; haze at and below the horizon


def make_view(cfg: CameraConfig) -> CameraView:
    """Precompute the per-row/column constants of one camera."""
    w, h = cfg.crop_width_px, cfg.crop_height_px
    f = cfg.focal_px
    cx, cy = cfg.principal_px
    xn = (np.arange(w) - cx) / f
    yn = (np.arange(h) - cy) / f
    r = cfg.rotation_cam_from_ego
    down_z = r[1, 2] * yn + r[2, 2]  # ego-frame z of the ray (xn, yn, 1), independent of xn (no roll)
    with np.errstate(divide="ignore"):
        depth = np.where(down_z < -1e-12, cfg.z_m / -down_z, np.inf)
    horizon_v = cy - f * math.tan(math.radians(cfg.pitch_deg))
    v0 = int(min(max(math.floor(horizon_v) + 1, 0), h))
    fog = np.clip((depth - cfg.fog_start_m) / (cfg.far_m - cfg.fog_start_m), 0.0, 1.0)
    t = np.clip((np.arange(h) - horizon_v) / -max(horizon_v, 1.0), 0.0, 1.0)[:, None] ** 0.7  # 0 at horizon
    sky_rows = (HAZE * (1 - t) + SKY_TOP * t).astype(np.uint8)
    background = np.repeat(sky_rows[:, None, :], w, axis=1)
    return CameraView(cfg, horizon_v, v0, xn, yn, depth, fog, background)


@dataclass(frozen=True, eq=False)
class CameraStatic:
    """Per-network inputs of the cameras."""

    raster: StaticRaster
    texture: np.ndarray
    strips: LightStrips
    quads: FaceGrid  # obstacle sides, traffic-light structures
    caps: FaceGrid  # obstacle tops (non-convex polygons)
    lamps: Lamps


def build_camera_static(world: WorldMap, raster: StaticRaster, strips: LightStrips) -> CameraStatic:
    sides, tops = obstacle_faces(world.obstacles)
    structures, lamps = light_structures(strips)
    return CameraStatic(raster, ground_texture(raster), strips, FaceGrid(FaceSet.concat([sides, structures])),
                        FaceGrid(tops), lamps)


@dataclass(frozen=True, eq=False)
class CameraPose:
    """A camera's pose for one frame: world position (3,), R cam-from-world (3, 3), t (3,)."""

    pos: np.ndarray
    rot: np.ndarray
    t: np.ndarray


def camera_pose(cfg: CameraConfig, ego_xy, ego_z: float, ego_yaw_rad: float) -> CameraPose:
    c, s = math.cos(ego_yaw_rad), math.sin(ego_yaw_rad)
    rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])  # ego -> world
    pos = np.array([ego_xy[0], ego_xy[1], ego_z]) + rz @ cfg.mount_m
    rot = cfg.rotation_cam_from_ego @ rz.T
    return CameraPose(pos, rot, -rot @ pos)


def project_world(cfg: CameraConfig, pose: CameraPose, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World points (N, 3) -> (image pixel coordinates (N, 2), depth along the optical axis (N,))."""
    pc = np.asarray(points, dtype=np.float64) @ pose.rot.T + pose.t
    k = cfg.intrinsics
    uv = pc[:, :2] / pc[:, 2:3] * k[0, 0] + k[:2, 2]
    return uv, pc[:, 2]
