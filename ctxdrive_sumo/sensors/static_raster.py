"""The static layer: a world-aligned class raster of the network, built once and cached.

Pixel convention: integer pixel coordinates are pixel centres; column u grows east,
row v grows south.  Pixel (u, v) is centred on world point
``(x_min + (u + 0.5) * res, y_max - (v + 0.5) * res)`` (SUMO network frame, metres).

Paint order inside one elevation band: road (drivable lanes, junction areas),
sidewalks (pedestrian-only lanes, walking areas), crossings (road under zebra
bars of ROAD_LINE), lane markings (dashed between same-direction lanes, solid at the
outer edges of each edge's drivable lanes, i.e. at the road edge and between the
two directions), stop lines at traffic-light and stop-sign lane ends.  Bands are
painted lowest first, so a bridge covers the street under it (top-down view).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from ctxdrive_sumo.paths import atomic_write
from ctxdrive_sumo.sensors.classes import BevClass
from ctxdrive_sumo.sensors.config import RasterConfig
from ctxdrive_sumo.sensors.geometry import dash_pieces, end_frame, offset_polyline, strip_polygon
from ctxdrive_sumo.world.map import Lane, WorldMap

#: Bump when the rasteriser's output changes; part of the cache key.
RENDERER_VERSION = 2

#: Refuse rasters above this many pixels (memory); use a coarser m_per_px for big towns.
MAX_PIXELS = 120_000_000

_SHIFT = 4  # cv2 fixed-point bits for sub-pixel polygon vertices
_SKIP_JUNCTION_TYPES = ("dead_end", "district")


@dataclass(frozen=True, eq=False)
class StaticRaster:
    """A class raster (H, W) uint8 of :class:`BevClass` ids, world-aligned (north up)."""

    classes: np.ndarray
    x_min_m: float
    y_max_m: float
    m_per_px: float

    def world_to_px(self, xy) -> np.ndarray:
        """World points (N, 2) -> raster pixel coordinates (N, 2) float (u, v)."""
        xy = np.asarray(xy, dtype=np.float64)
        u = (xy[..., 0] - self.x_min_m) / self.m_per_px - 0.5
        v = (self.y_max_m - xy[..., 1]) / self.m_per_px - 0.5
        return np.stack([u, v], axis=-1)

    def px_to_world(self, uv) -> np.ndarray:
        """Raster pixel coordinates (N, 2) -> world points (N, 2); inverse of :meth:`world_to_px`."""
        uv = np.asarray(uv, dtype=np.float64)
        x = self.x_min_m + (uv[..., 0] + 0.5) * self.m_per_px
        y = self.y_max_m - (uv[..., 1] + 0.5) * self.m_per_px
        return np.stack([x, y], axis=-1)

    def world_from_px_matrix(self) -> np.ndarray:
        """(3, 3) homogeneous matrix taking raster pixel (u, v, 1) to world (x, y, 1)."""
        r = self.m_per_px
        return np.array([[r, 0.0, self.x_min_m + 0.5 * r], [0.0, -r, self.y_max_m - 0.5 * r], [0.0, 0.0, 1.0]])

    def class_at(self, xy) -> np.ndarray:
        """Class ids at world points (N, 2) (nearest pixel; 0 outside the raster)."""
        uv = np.rint(self.world_to_px(np.atleast_2d(xy))).astype(np.int64)
        h, w = self.classes.shape
        inside = (uv[:, 0] >= 0) & (uv[:, 0] < w) & (uv[:, 1] >= 0) & (uv[:, 1] < h)
        out = np.zeros(len(uv), dtype=np.uint8)
        out[inside] = self.classes[uv[inside, 1], uv[inside, 0]]
        return out


# ---------------------------------------------------------------------------------- extent
def _extent(world: WorldMap, margin_m: float) -> tuple[float, float, float, float]:
    pts = [lane.shape[:, :2] for lane in world.lanes.values() if len(lane.shape)]
    pts += [j.shape for j in world.junctions.values() if len(j.shape)]
    if not pts:
        raise ValueError(f"{world.net_path}: network has no lanes to rasterise")
    allp = np.concatenate(pts)
    pad = margin_m + max((lane.width_m for lane in world.lanes.values()), default=0.0)
    return (float(allp[:, 0].min() - pad), float(allp[:, 1].min() - pad),
            float(allp[:, 0].max() + pad), float(allp[:, 1].max() + pad))


class _Painter:
    """Fills world-frame polygons into a raster (sub-pixel vertices, no anti-aliasing)."""

    def __init__(self, raster: StaticRaster):
        self.raster = raster
        self.scale = float(1 << _SHIFT)

    def fill(self, poly_xy: np.ndarray, cls: int) -> None:
        if len(poly_xy) < 3:
            return
        px = np.rint(self.raster.world_to_px(poly_xy) * self.scale).astype(np.int32)
        cv2.fillPoly(self.raster.classes, [px], int(cls), lineType=cv2.LINE_8, shift=_SHIFT)

    def band(self, line_xy: np.ndarray, width_m: float, cls: int) -> None:
        if len(line_xy) >= 2:
            self.fill(strip_polygon(line_xy, width_m), cls)


# ---------------------------------------------------------------------------------- layers
_ROAD_CLASSES = frozenset({"passenger", "bus", "coach", "truck", "trailer", "delivery", "taxi", "bicycle",
                           "motorcycle", "moped", "emergency", "authority", "private", "evehicle", "tram"})


def _is_road(lane: Lane) -> bool:
    """Lanes painted as road: any lane for road vehicles (bike and bus lanes too), not only the ego's."""
    return lane.function in ("normal", "internal") and (lane.drivable or bool(lane.allowed & _ROAD_CLASSES))


def _paint_roads(p: _Painter, lanes: list[Lane], junctions) -> None:
    for j in junctions:
        p.fill(j.shape, BevClass.ROAD)
    for lane in lanes:
        if _is_road(lane):
            p.band(lane.shape[:, :2], lane.width_m, BevClass.ROAD)


def _paint_sidewalks(p: _Painter, lanes: list[Lane]) -> None:
    for lane in lanes:
        if lane.function == "normal" and lane.pedestrian_only:
            p.band(lane.shape[:, :2], lane.width_m, BevClass.SIDEWALK)
        elif lane.function == "walkingarea":
            p.fill(lane.shape[:, :2], BevClass.SIDEWALK)


def _paint_crossings(p: _Painter, lanes: list[Lane], cfg: RasterConfig) -> None:
    for lane in lanes:
        if lane.function != "crossing":
            continue
        line = lane.shape[:, :2]
        p.band(line, lane.width_m, BevClass.ROAD)
        for bar in dash_pieces(line, cfg.zebra_bar_m, cfg.zebra_bar_m):
            p.band(bar, 0.9 * lane.width_m, BevClass.ROAD_LINE)


def _paint_markings(p: _Painter, lanes: list[Lane], cfg: RasterConfig) -> None:
    by_edge: dict[str, list[Lane]] = {}
    for lane in lanes:
        if lane.function == "normal" and _is_road(lane):
            by_edge.setdefault(lane.edge_id, []).append(lane)
    mw = cfg.marking_width_m
    for edge_lanes in by_edge.values():
        edge_lanes.sort(key=lambda ln: ln.index)
        for i, lane in enumerate(edge_lanes):
            line = lane.shape[:, :2]
            if i == 0 or edge_lanes[i - 1].index != lane.index - 1:  # right road edge
                p.band(offset_polyline(line, -(lane.width_m - mw) / 2.0), mw, BevClass.ROAD_LINE)
            last = i == len(edge_lanes) - 1
            if last or edge_lanes[i + 1].index != lane.index + 1:  # left edge / centre line
                p.band(offset_polyline(line, (lane.width_m - mw) / 2.0), mw, BevClass.ROAD_LINE)
            else:  # dashed between lanes of the same direction
                for dash in dash_pieces(offset_polyline(line, lane.width_m / 2.0), cfg.dash_m, cfg.gap_m):
                    p.band(dash, mw, BevClass.ROAD_LINE)


def _paint_stop_lines(p: _Painter, lanes: list[Lane], world: WorldMap, cfg: RasterConfig) -> None:
    for lane in lanes:
        links = world.links_from.get(lane.id, ())
        if lane.function != "normal" or not any(k.tls_id or k.is_stop for k in links) or len(lane.shape) < 2:
            continue
        end, heading, _ = end_frame(lane.shape[:, :2])
        p.band(np.stack([end - heading * cfg.stop_line_m, end]), lane.width_m, BevClass.ROAD_LINE)


def _level(z: float, step_m: float) -> int:
    return int(math.floor(z / step_m + 0.5))


def rasterize(world: WorldMap, cfg: RasterConfig) -> StaticRaster:
    """Paint the static layers of ``world`` into a new :class:`StaticRaster` (no caching)."""
    x0, y0, x1, y1 = _extent(world, cfg.margin_m)
    w, h = int(math.ceil((x1 - x0) / cfg.m_per_px)), int(math.ceil((y1 - y0) / cfg.m_per_px))
    if w * h > MAX_PIXELS:
        raise ValueError(f"{world.net_path}: static raster would be {w}x{h} px at {cfg.m_per_px} m/px; "
                         f"use a coarser RasterConfig.m_per_px")
    raster = StaticRaster(np.zeros((h, w), dtype=np.uint8), x0, y1, cfg.m_per_px)
    painter = _Painter(raster)
    levels: dict[int, tuple[list, list]] = {}
    for lane in world.lanes.values():
        if len(lane.shape) >= 2:
            levels.setdefault(_level(float(lane.shape[:, 2].mean()), cfg.level_step_m), ([], []))[0].append(lane)
    for j in world.junctions.values():
        if j.type not in _SKIP_JUNCTION_TYPES and len(j.shape) >= 3:
            levels.setdefault(_level(j.z, cfg.level_step_m), ([], []))[1].append(j)
    for level in sorted(levels):
        lanes, junctions = levels[level]
        lanes.sort(key=lambda ln: ln.id)
        _paint_roads(painter, lanes, junctions)
        _paint_sidewalks(painter, lanes)
        _paint_crossings(painter, lanes, cfg)
        _paint_markings(painter, lanes, cfg)
        _paint_stop_lines(painter, lanes, world, cfg)
    raster.classes.setflags(write=False)
    return raster


# ---------------------------------------------------------------------------------- cache
def cache_path(world: WorldMap, cfg: RasterConfig, cache_dir: Path) -> Path:
    """Where the raster of ``world`` under ``cfg`` is cached: keyed by net sha256 + renderer version."""
    return Path(cache_dir) / "static-raster" / f"{world.net_sha256}-v{RENDERER_VERSION}-{cfg.key()}.npz"


def _write_atomic(path: Path, raster: StaticRaster) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, lambda f: np.savez_compressed(
        f, classes=raster.classes, frame=np.array([raster.x_min_m, raster.y_max_m, raster.m_per_px])))


class _StaleCache(Exception):
    """A cache file that cannot be used (partial, damaged or of other parameters)."""


def _read(path: Path, cfg: RasterConfig) -> StaticRaster:
    try:
        with np.load(path) as data:
            classes, frame = data["classes"], data["frame"]
    except (OSError, ValueError, KeyError, EOFError) as exc:
        raise _StaleCache(str(exc)) from None
    if classes.dtype != np.uint8 or classes.ndim != 2 or frame.shape != (3,) or frame[2] != cfg.m_per_px:
        raise _StaleCache(f"{path}: unexpected contents")
    classes.setflags(write=False)
    return StaticRaster(classes, float(frame[0]), float(frame[1]), float(frame[2]))


def load_static_raster(world: WorldMap, cfg: RasterConfig, cache_dir: Path | None) -> StaticRaster:
    """The static raster of ``world``: read from ``cache_dir`` or rasterised and written there.

    ``cache_dir`` None rasterises in memory only.  A damaged cache file is rebuilt.
    """
    if cache_dir is None:
        return rasterize(world, cfg)
    path = cache_path(world, cfg, cache_dir)
    if path.is_file():
        try:
            return _read(path, cfg)
        except _StaleCache:
            pass  # rebuilt and overwritten below
    raster = rasterize(world, cfg)
    _write_atomic(path, raster)
    return raster
