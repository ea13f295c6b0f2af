"""Synthetic perspective cameras: a CPU rasteriser of a flat-ground, box-world scene.

Per camera and frame:
1. the ground is a plane at the ego's elevation, so its image is a homography of
   the world-aligned ground texture (``cv2.warpPerspective``, rows below the horizon
   only, each band of rows from the mip level that matches its ground footprint); the
   sky is a fixed gradient above the horizon; distant rows fade into haze (rows beyond
   ``far_m`` are the haze colour and are not warped).  The image is
   composed as RGBA (one 32-bit word per pixel, alpha unused) and converted to RGB at
   the end: OpenCV warps four channels faster than three, and the painter fills a span
   with one word store per pixel;
2. faces (extruded obstacles, traffic-light structures with lit lamps, actor boxes)
   are distance and back-face culled, sorted far to near by the distance of their
   centres (painter's algorithm), then clipped against the near plane (so nothing
   behind the camera is mirrored), projected and filled by one compiled call per
   camera (:mod:`ctxdrive_sumo.sensors.polyfill`).
The semantic image (:class:`CameraClass`) and the depth image (float32 metres along
the optical axis, exact per pixel for planar faces; ``max_depth_m`` for the sky) come
from the same pass and cost nothing unless requested.

Limitations: one ground plane (no slopes, bridge decks are not drawn), no shadows,
painter's-order artefacts for interpenetrating boxes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numba
import numpy as np

from ctxdrive_sumo.sensors.config import CameraConfig
from ctxdrive_sumo.sensors.scene import (ActorFaces, FaceBuffer, FaceSet, Lamps, light_structures,
                                         obstacle_faces)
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
    """(H, W, 4) uint8 RGBA ground texture (alpha 255) of a class raster: each class's colour
    plus deterministic world-fixed noise (one 256 x 256 tile, repeated), clipped to 0..255."""
    rng = np.random.default_rng(seed)
    white = np.pad(rng.normal(0.0, 1.0, (256, 256)).astype(np.float32), 16, mode="wrap")
    tile = cv2.GaussianBlur(white, (0, 0), 3.0)[16:-16, 16:-16]  # seamless: blurred with wrap-around
    tile = 6.0 * tile / max(float(np.abs(tile).max()), 1e-6) + rng.normal(0.0, 2.0, (256, 256))
    noise = tile.astype(np.int16)
    lo = int(noise.min())
    values = np.arange(lo, int(noise.max()) + 1, dtype=np.int16)  # every noise value that occurs
    rgba = np.full((len(GROUND_RGB), len(values), 4), 255, np.uint8)  # class, noise - lo -> RGBA
    rgba[..., :3] = np.clip(GROUND_RGB[:, None, :] + values[None, :, None], 0, 255)
    if raster.classes.size and int(raster.classes.max()) >= len(GROUND_RGB):  # the compiled lookup checks no index
        raise ValueError(f"class raster holds class {int(raster.classes.max())}, not a ground class")
    out = np.empty((*raster.classes.shape, 4), np.uint8)
    _paint_texture(raster.classes, rgba.view(np.uint32)[..., 0], (noise - lo).astype(np.intp),
                   out.view(np.uint32)[..., 0])
    return out


@numba.njit(cache=True, nogil=True)
def _paint_texture(classes: np.ndarray, words: np.ndarray, tile: np.ndarray, out: np.ndarray) -> None:
    """out[v, u] = words[classes[v, u], tile[v mod th, u mod tw]]: the texture as one table lookup a
    pixel (a town's texture has ~50 million pixels, for which numpy's temporaries cost seconds)."""
    th, tw = tile.shape
    for v in range(classes.shape[0]):
        row = tile[v % th]
        for u0 in range(0, classes.shape[1], tw):
            for du in range(min(tw, classes.shape[1] - u0)):
                out[v, u0 + du] = words[classes[v, u0 + du], row[du]]


#: coarsest mip level of the ground texture (level L has 2**L times the raster's metres per pixel).
#: The rows that would want coarser levels lie within a few rows of the horizon, under the haze,
#: and every band of rows costs one more warp call (~10 us, as much as 50 rows of pixels).
MAX_MIP_LEVEL = 1


def texture_pyramid(texture: np.ndarray, world_from_px: np.ndarray,
                    levels: int = MAX_MIP_LEVEL) -> tuple[tuple[np.ndarray, np.ndarray], ...]:
    """Mip levels 0..levels of the (H, W, 4) RGBA ground texture, each (RGBA image, (3, 3) its
    pixel (u, v, 1) -> world).

    Level L is the texture area-averaged by 2**L: far ground rows sample it instead of the
    full-resolution texture, which both removes the aliasing of a minified texture and keeps
    the warp's memory reads local (the full texture of a town is over 100 MB).  The area
    average treats every channel alike, so the alpha channel stays 255.
    """
    out = [(texture, world_from_px)]
    h0, w0 = texture.shape[:2]
    for level in range(1, levels + 1):
        prev = out[-1][0]
        img = cv2.resize(prev, ((prev.shape[1] + 1) // 2, (prev.shape[0] + 1) // 2), interpolation=cv2.INTER_AREA)
        sx, sy = w0 / img.shape[1], h0 / img.shape[0]  # level pixel centre (u + 0.5) s - 0.5 in level-0 pixels
        to_level0 = np.array([[sx, 0.0, 0.5 * sx - 0.5], [0.0, sy, 0.5 * sy - 0.5], [0.0, 0.0, 1.0]])
        out.append((img, world_from_px @ to_level0))
    return tuple(out)


def mip_bands(depth_per_row: np.ndarray, v0: int, focal_px: float, m_per_px: float,
              levels: int = MAX_MIP_LEVEL) -> tuple[tuple[int, int, int], ...]:
    """Runs of ground rows (first row, end row, mip level), image rows from ``v0``: the level
    whose texel matches the width one pixel of the row covers on the ground (depth / f)."""
    rows = np.arange(v0, len(depth_per_row))
    if not len(rows):
        return ()
    footprint = depth_per_row[rows] / focal_px
    with np.errstate(divide="ignore"):
        level = np.clip(np.floor(np.log2(np.maximum(footprint / m_per_px, 1e-9))), 0, levels).astype(int)
    cuts = np.flatnonzero(np.diff(level)) + 1
    starts = np.r_[0, cuts]
    ends = np.r_[cuts, len(rows)]
    return tuple((int(rows[a]), int(rows[b - 1]) + 1, int(level[a])) for a, b in zip(starts, ends))


@dataclass(frozen=True, eq=False)
class CameraView:
    """Per-camera constants derived once from a :class:`CameraConfig` (cropped image)."""

    cfg: CameraConfig
    horizon_v: float  # image row of the horizon (may be outside the image)
    ground_v0: int  # first image row that sees the ground
    texture_v0: int  # first ground row not wholly hazed (depth < far_m): the texture shows from here on
    ground_k: np.ndarray  # (3, 3) K shifted up by ground_v0 (the semantic warp's rows)
    xn: np.ndarray  # (W,) normalised x of each column
    yn: np.ndarray  # (H,) normalised y of each row
    ground_depth: np.ndarray  # (H,) float64 depth of the ground per row (inf where sky)
    background: np.ndarray  # (H, W, 4) uint8 RGBA sky gradient; haze at and below the horizon
    bands: tuple[tuple[int, int, int, np.ndarray], ...]  # (row0, row1, mip level, K shifted up by row0)
    # from texture_v0 on: the rows above are the haze colour whatever the ground (see make_view)
    frustum: np.ndarray  # (4, 3) unit inward normals of the side planes (through the camera centre)
    fog_rows: slice  # the ground rows (from texture_v0) with haze > 0
    fog_weights: tuple[np.ndarray, np.ndarray, np.ndarray]  # those rows' (1 - haze, haze) (R, W) float32,
    # and the haze colour (R, W, 4) uint8 RGBA, for cv2.blendLinear
    depth_image: np.ndarray  # (H, W) float32 depth of an empty scene (ground, else max_depth_m)


def make_view(cfg: CameraConfig, texture_m_per_px: float) -> CameraView:
    """Precompute the per-row/column constants of one camera (``texture_m_per_px``: the ground
    texture's resolution, which sets the rows that sample each mip level)."""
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
    background = np.repeat(np.c_[sky_rows, np.full(h, 255, np.uint8)][:, None, :], w, axis=1)
    # Rows at depth >= far_m are wholly hazed: blending with weights (0, 1) gives the haze colour
    # exactly, which is the background there (t = 0 below the horizon), so they are not warped.
    tv0 = v0 + int(np.count_nonzero(fog[v0:] >= 1.0))  # contiguous: the haze grows towards the horizon

    def shifted(a: int) -> np.ndarray:  # K with image row a as row 0 (for a warp into rows a, a + 1, ...)
        return np.array([[1.0, 0.0, 0.0], [0.0, 1.0, -a], [0.0, 0.0, 1.0]]) @ cfg.intrinsics

    bands = tuple((a, b, level, shifted(a)) for a, b, level in mip_bands(depth, tv0, f, texture_m_per_px))
    # pixel centres span [-0.5, W - 0.5]: u = f x / z + cx >= -0.5  <=>  f x + (cx + 0.5) z >= 0, etc.
    frustum = np.array([[f, 0.0, cx + 0.5], [-f, 0.0, w - 0.5 - cx], [0.0, f, cy + 0.5], [0.0, -f, h - 0.5 - cy]])
    frustum /= np.linalg.norm(frustum, axis=1, keepdims=True)
    hazy = np.flatnonzero(fog[tv0:] > 0)
    fog_rows = slice(int(hazy[0]), int(hazy[-1]) + 1) if len(hazy) else slice(0, 0)
    haze = np.repeat(fog[tv0:][fog_rows].astype(np.float32)[:, None], w, axis=1)
    fog_weights = (1.0 - haze, haze, np.full((len(haze), w, 4), (*HAZE, 255), np.uint8))
    depth_image = np.repeat(np.minimum(depth, cfg.max_depth_m).astype(np.float32)[:, None], w, axis=1)
    return CameraView(cfg, horizon_v, v0, tv0, shifted(v0), xn, yn, depth, background, bands, frustum, fog_rows,
                      fog_weights, depth_image)


@dataclass(frozen=True, eq=False)
class CameraStatic:
    """Per-network inputs of the cameras."""

    raster: StaticRaster
    textures: tuple[tuple[np.ndarray, np.ndarray], ...]  # RGBA ground texture mip levels (see
    # texture_pyramid); level 0 shares the raster's pixel grid
    strips: LightStrips
    quads: FaceSet  # obstacle sides and quadrilateral tops, traffic-light structures (convex), of the whole town
    caps: FaceSet  # the other obstacle tops (filled even-odd)
    lamps: Lamps
    actors: ActorFaces  # the actor boxes (memoised colours: results never depend on what is cached)
    buffer: FaceBuffer = field(default_factory=FaceBuffer)  # the renderer's reused face list
    canvases: dict = field(default_factory=dict)  # camera name -> its reused RGBA scratch image

    def canvas(self, name: str, height_px: int, width_px: int) -> np.ndarray:
        """Camera ``name``'s (H, W, 4) uint8 RGBA scratch image, reused from frame to frame (a fresh
        array would cost its page faults every frame); the renderer returns copies."""
        img = self.canvases.get(name)
        if img is None or img.shape[:2] != (height_px, width_px):
            img = self.canvases[name] = np.empty((height_px, width_px, 4), np.uint8)
        return img


def build_camera_static(world: WorldMap, raster: StaticRaster, strips: LightStrips) -> CameraStatic:
    sides, tops = obstacle_faces(world.obstacles)
    structures, lamps = light_structures(strips)
    return CameraStatic(raster, texture_pyramid(ground_texture(raster), raster.world_from_px_matrix()), strips,
                        FaceSet.concat([sides, structures]), tops, lamps, ActorFaces())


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
