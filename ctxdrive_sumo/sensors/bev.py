"""The BEV semantic map: an ego-centred, heading-up (H, W) uint8 raster of :class:`BevClass`.

Per frame: one nearest-neighbour ``cv2.warpAffine`` of the cached world-aligned
static raster into the ego frame, then the dynamic layer: traffic-light stop-line
strips coloured by link state (see :mod:`ctxdrive_sumo.sensors.signals`), vehicle
boxes (CAR) and pedestrian boxes (PEDESTRIAN), in that order.

BEV pixel frame: column u grows to the ego's right, row v grows backwards; the ego
box centre sits at (cfg.ego_u_px, cfg.ego_v_px); integer pixel coordinates are pixel
centres.  u = ego_u - y_ego / m_per_px, v = ego_v - x_ego / m_per_px.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from ctxdrive_sumo.frames import box_corners
from ctxdrive_sumo.sensors.classes import BevClass
from ctxdrive_sumo.sensors.config import BevConfig
from ctxdrive_sumo.sensors.polyfill import fill_convex_centres
from ctxdrive_sumo.sensors.signals import LightStrips, strip_classes
from ctxdrive_sumo.sensors.static_raster import StaticRaster
from ctxdrive_sumo.sim.snapshot import ActorKind, WorldSnapshot

_CAR, _PEDESTRIAN = int(ActorKind.CAR), int(ActorKind.PEDESTRIAN)

# ---------------------------------------------------------------------------------- frames
def ego_to_bev_px(points_ego, cfg: BevConfig) -> np.ndarray:
    """Ego-frame points (N, 2) (x forward, y left, m) -> BEV pixel coordinates (N, 2) (u, v)."""
    p = np.asarray(points_ego, dtype=np.float64)
    return np.stack([cfg.ego_u_px - p[..., 1] / cfg.m_per_px, cfg.ego_v_px - p[..., 0] / cfg.m_per_px], axis=-1)


def bev_px_to_ego(uv, cfg: BevConfig) -> np.ndarray:
    """BEV pixel coordinates (N, 2) -> ego-frame points (N, 2), m; inverse of :func:`ego_to_bev_px`."""
    uv = np.asarray(uv, dtype=np.float64)
    return np.stack([(cfg.ego_v_px - uv[..., 1]) * cfg.m_per_px, (cfg.ego_u_px - uv[..., 0]) * cfg.m_per_px],
                    axis=-1)


def bev_from_world_matrix(ego_xy, ego_yaw_rad: float, cfg: BevConfig) -> np.ndarray:
    """(3, 3) homogeneous matrix taking world (x, y, 1) to BEV pixel (u, v, 1)."""
    c, s, m = math.cos(ego_yaw_rad), math.sin(ego_yaw_rad), cfg.m_per_px
    a = np.array([[s / m, -c / m], [-c / m, -s / m]])
    b = np.array([cfg.ego_u_px, cfg.ego_v_px]) - a @ np.asarray(ego_xy, dtype=np.float64)
    out = np.eye(3)
    out[:2, :2], out[:2, 2] = a, b
    return out


def world_to_bev_px(xy, ego_xy, ego_yaw_rad: float, cfg: BevConfig) -> np.ndarray:
    """World points (N, 2) -> BEV pixel coordinates (N, 2) for an ego at ``ego_xy``/``ego_yaw_rad``."""
    m = bev_from_world_matrix(ego_xy, ego_yaw_rad, cfg)
    return np.asarray(xy, dtype=np.float64) @ m[:2, :2].T + m[:2, 2]


def bev_px_to_world(uv, ego_xy, ego_yaw_rad: float, cfg: BevConfig) -> np.ndarray:
    """BEV pixel coordinates (N, 2) -> world points (N, 2); inverse of :func:`world_to_bev_px`."""
    m = np.linalg.inv(bev_from_world_matrix(ego_xy, ego_yaw_rad, cfg))
    return np.asarray(uv, dtype=np.float64) @ m[:2, :2].T + m[:2, 2]


# ---------------------------------------------------------------------------------- layers
@dataclass(frozen=True, eq=False)
class BevStatic:
    """Per-network inputs of the BEV: the static raster and the traffic-light strips."""

    raster: StaticRaster
    strips: LightStrips
    _strip_polys: dict = field(default_factory=dict, repr=False)  # strip length m -> (K, 4, 2) rectangles

    def strip_polygons(self, length_m: float) -> np.ndarray:
        polys = self._strip_polys.get(length_m)
        if polys is None:
            polys = self._strip_polys[length_m] = self.strips.polygons(length_m)
        return polys


def warp_static(raster: StaticRaster, bev_from_world: np.ndarray, cfg: BevConfig) -> np.ndarray:
    """The static classes seen from the ego (``bev_from_world``: see :func:`bev_from_world_matrix`):
    (H, W) uint8, nearest neighbour, 0 outside the map."""
    bev_from_tex = bev_from_world @ raster.world_from_px_matrix()
    tex_from_bev = np.linalg.inv(bev_from_tex)[:2]
    return cv2.warpAffine(raster.classes, tex_from_bev, (cfg.width_px, cfg.height_px),
                          flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP, borderMode=cv2.BORDER_CONSTANT,
                          borderValue=0)


def draw_lights(image: np.ndarray, static: BevStatic, snapshot: WorldSnapshot, m: np.ndarray,
                cfg: BevConfig) -> None:
    """Draw the stop-line strips of lights in ``snapshot.tls_states`` onto ``image`` in place
    (``m``: the frame's :func:`bev_from_world_matrix`)."""
    strips = static.strips
    if not len(strips) or not snapshot.tls_states:
        return
    ego = snapshot.ego
    near = (np.hypot(*(strips.stop_xy - ego.xy).T) <= cfg.radius_m + cfg.light_strip_m) & \
           (np.abs(strips.z_m - ego.z) <= cfg.max_dz_m)
    which = np.flatnonzero(near)
    if not len(which):
        return
    classes = strip_classes(strips, snapshot.tls_states, which)
    lit = classes > 0
    polys = static.strip_polygons(cfg.light_strip_m)[which[lit]]
    fill_convex_centres(image, polys @ m[:2, :2].T + m[:2, 2], classes[lit])


def draw_actors(image: np.ndarray, snapshot: WorldSnapshot, m: np.ndarray, cfg: BevConfig) -> None:
    """Draw vehicles (CAR) then pedestrians (PEDESTRIAN) as oriented boxes onto ``image`` in place
    (``m``: the frame's :func:`bev_from_world_matrix`).

    Reads ``Actors.boxes`` in one array, like the cameras, so a frame never builds the
    actors' per-column arrays."""
    actors, ego = snapshot.actors, snapshot.ego
    rows = actors.boxes
    if cfg.draw_ego:
        ex, ey = ego.x, ego.y
        rows = rows + [(ex, ey, ego.yaw, ego.length, ego.width, ego.z, ego.height,
                        0.5 * math.hypot(ego.length, ego.width), ego.speed_mps, _CAR)]  # an Actors.boxes row
    if not rows:
        return
    b = np.array(rows, dtype=np.float64)  # (N, 10): x, y, yaw, length, width, z, height, radius, speed, kind
    length, width = b[:, 3], b[:, 4]
    reach = cfg.radius_m + 0.5 * np.hypot(length, width)
    keep = (np.hypot(b[:, 0] - ego.x, b[:, 1] - ego.y) <= reach) & (np.abs(b[:, 5] - ego.z) <= cfg.max_dz_m)
    if not keep.any():
        return
    peds = b[keep, 9] == _PEDESTRIAN
    order = np.argsort(peds, kind="stable")  # vehicles first, pedestrians on top
    corners = box_corners(b[keep, :2], b[keep, 2], np.maximum(length[keep], cfg.min_box_m),
                          np.maximum(width[keep], cfg.min_box_m))[order]
    values = np.where(peds[order], BevClass.PEDESTRIAN, BevClass.CAR).astype(np.uint8)
    fill_convex_centres(image, corners @ m[:2, :2].T + m[:2, 2], values)


def bev_ground(static: BevStatic, ego_xy, ego_yaw_rad: float, cfg: BevConfig) -> tuple[np.ndarray, np.ndarray]:
    """What a frame needs of the ego's pose alone: its :func:`bev_from_world_matrix` and the static
    classes seen from there (:func:`warp_static`), to draw the lights and actors on."""
    m = bev_from_world_matrix(ego_xy, ego_yaw_rad, cfg)
    return m, warp_static(static.raster, m, cfg)


def render_bev(static: BevStatic, snapshot: WorldSnapshot, cfg: BevConfig,
               ground: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
    """The BEV semantic map (H, W) uint8 of :class:`BevClass` for ``snapshot``; a pure function.
    ``ground``: :func:`bev_ground` for the snapshot's ego, made beforehand (it is drawn on)."""
    m, image = ground or bev_ground(static, snapshot.ego.xy, snapshot.ego.yaw, cfg)
    draw_lights(image, static, snapshot, m, cfg)
    draw_actors(image, snapshot, m, cfg)
    return image
