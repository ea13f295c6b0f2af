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
import numba
import numpy as np

from ctxdrive_sumo.sensors.classes import BevClass
from ctxdrive_sumo.sensors.config import BevConfig
from ctxdrive_sumo.sensors.polyfill import fill_convex_centres
from ctxdrive_sumo.sensors.signals import LightStrips, strip_classes
from ctxdrive_sumo.sensors.static_raster import StaticRaster
from ctxdrive_sumo.sim.snapshot import ActorKind, WorldSnapshot

_CAR, _PEDESTRIAN = int(ActorKind.CAR), int(ActorKind.PEDESTRIAN)
_CAR_CLASS, _PED_CLASS = int(BevClass.CAR), int(BevClass.PEDESTRIAN)  # plain ints for the compiled code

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


@numba.njit(cache=True, nogil=True)
def actor_boxes(b: np.ndarray, cos_yaw: np.ndarray, sin_yaw: np.ndarray, ego_xyz: np.ndarray,
                radius_m: float, max_dz_m: float, min_box_m: float):
    """The BEV boxes of the actors in reach, vehicles first, then pedestrians (each in row order).

    ``b``: (N, 10) rows of :attr:`Actors.boxes`; ``cos_yaw``, ``sin_yaw``: (N,) of their yaw.  An
    actor is drawn when its centre lies within ``radius_m`` plus its half diagonal of the ego and
    within ``max_dz_m`` of its elevation; boxes are at least ``min_box_m`` long and wide.  Returns
    ((K, 4, 2) corners, world frame, counter-clockwise from the front left, with the arithmetic of
    :func:`~ctxdrive_sumo.frames.box_corners` term for term; (K,) uint8 class)."""
    n = len(b)
    keep = np.zeros(n, np.bool_)
    count = 0
    for a in range(n):
        reach = radius_m + 0.5 * math.hypot(b[a, 3], b[a, 4])
        keep[a] = math.hypot(b[a, 0] - ego_xyz[0], b[a, 1] - ego_xyz[1]) <= reach and \
            abs(b[a, 5] - ego_xyz[2]) <= max_dz_m
        count += keep[a]
    polys = np.empty((count, 4, 2))
    values = np.empty(count, np.uint8)
    local = np.empty((4, 2))
    k = 0
    for pedestrians in (False, True):
        for a in range(n):
            if not keep[a] or (b[a, 9] == _PEDESTRIAN) != pedestrians:
                continue
            hl, hw = 0.5 * max(b[a, 3], min_box_m), 0.5 * max(b[a, 4], min_box_m)
            local[0, 0], local[0, 1], local[1, 0], local[1, 1] = hl, hw, -hl, hw
            local[2, 0], local[2, 1], local[3, 0], local[3, 1] = -hl, -hw, hl, -hw
            c, s = cos_yaw[a], sin_yaw[a]
            for i in range(4):
                polys[k, i, 0] = (local[i, 0] * c - local[i, 1] * s) + b[a, 0]
                polys[k, i, 1] = (local[i, 0] * s + local[i, 1] * c) + b[a, 1]
            values[k] = _PED_CLASS if pedestrians else _CAR_CLASS
            k += 1
    return polys, values


def draw_actors(image: np.ndarray, snapshot: WorldSnapshot, m: np.ndarray, cfg: BevConfig) -> None:
    """Draw vehicles (CAR) then pedestrians (PEDESTRIAN) as oriented boxes onto ``image`` in place
    (``m``: the frame's :func:`bev_from_world_matrix`).

    Reads ``Actors.boxes`` in one array, like the cameras, so a frame never builds the
    actors' per-column arrays; one compiled call picks and places the boxes."""
    actors, ego = snapshot.actors, snapshot.ego
    rows = actors.boxes
    if cfg.draw_ego:
        ex, ey = ego.x, ego.y
        rows = rows + [(ex, ey, ego.yaw, ego.length, ego.width, ego.z, ego.height,
                        0.5 * math.hypot(ego.length, ego.width), ego.speed_mps, _CAR)]  # an Actors.boxes row
    if not rows:
        return
    b = np.array(rows, dtype=np.float64)  # (N, 10): x, y, yaw, length, width, z, height, radius, speed, kind
    corners, values = actor_boxes(b, np.cos(b[:, 2]), np.sin(b[:, 2]), np.array((ego.x, ego.y, ego.z)),
                                  cfg.radius_m, cfg.max_dz_m, cfg.min_box_m)
    if len(values):
        fill_convex_centres(image, corners @ m[:2, :2].T + m[:2, 2], values)


def bev_ground(static: BevStatic, ego_xy, ego_yaw_rad: float, cfg: BevConfig) -> tuple[np.ndarray, np.ndarray]:
    """What a frame needs of the ego's pose alone: its :func:`bev_from_world_matrix` and the static
    classes seen from there (:func:`warp_static`), to draw the lights and actors on."""
    m = bev_from_world_matrix(ego_xy, ego_yaw_rad, cfg)
    return m, warp_static(static.raster, m, cfg)


def render_bev(static: BevStatic, snapshot: WorldSnapshot, cfg: BevConfig) -> np.ndarray:
    """The BEV semantic map (H, W) uint8 of :class:`BevClass` for ``snapshot``; a pure function."""
    m, image = bev_ground(static, snapshot.ego.xy, snapshot.ego.yaw, cfg)
    draw_lights(image, static, snapshot, m, cfg)
    draw_actors(image, snapshot, m, cfg)
    return image
