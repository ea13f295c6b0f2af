"""The per-frame camera pass (see :mod:`ctxdrive_sumo.sensors.camera` for the model)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import cv2
import numpy as np

from ctxdrive_sumo.sensors.camera import HAZE, TERRAIN, CameraPose, CameraStatic, CameraView, camera_pose
from ctxdrive_sumo.sensors.classes import CameraClass
from ctxdrive_sumo.sensors.geometry import clip_near
from ctxdrive_sumo.sensors.scene import FaceSet, actor_faces, lamp_faces
from ctxdrive_sumo.sensors.signals import strip_classes
from ctxdrive_sumo.sim.snapshot import WorldSnapshot

_SHIFT = 4
_SCALE = float(1 << _SHIFT)
_LAMP_BIAS_M = -0.5  # lamps sort 0.5 m nearer than they are, so they are drawn over their housing


@dataclass(frozen=True, eq=False)
class _Draws:
    """Visible polygons of one face set for one camera, struct of arrays."""

    key: np.ndarray  # (D,) sort distance, m
    polys: list  # D int32 (M, 2) fixed-point pixel polygons
    rgb: np.ndarray  # (D, 3) uint8 (fogged)
    cls: np.ndarray  # (D,) uint8
    plane: np.ndarray  # (D, 4) camera-frame plane n . X = d as (nx, ny, nz, d)
    convex: bool


def _outside(pc: np.ndarray, view: CameraView) -> np.ndarray:
    """(F,) faces with every vertex (F, K, 3 camera frame) outside one frustum plane."""
    cfg = view.cfg
    f = cfg.focal_px
    cx, cy = cfg.principal_px
    w, h = cfg.crop_width_px, cfg.crop_height_px
    x, y, z = pc[..., 0], pc[..., 1], pc[..., 2]
    return ((z < cfg.near_m).all(1) | (f * x + (cx + 0.5) * z < 0).all(1) | (f * x + (cx - w + 0.5) * z > 0).all(1)
            | (f * y + (cy + 0.5) * z < 0).all(1) | (f * y + (cy - h + 0.5) * z > 0).all(1))


def _collect(fs: FaceSet, bias_m, pose: CameraPose, view: CameraView) -> _Draws | None:
    """Cull, clip and project one face set; None when nothing of it is visible.

    ``bias_m``: sort-distance bias, a scalar or one value per face (F,).
    """
    cfg = view.cfg
    if not len(fs):
        return None
    d = fs.centre - pose.pos
    dist = np.sqrt(np.einsum("ij,ij->i", d, d))
    idx = np.flatnonzero((dist - fs.radius < cfg.far_m) & (np.einsum("ij,ij->i", fs.normal, d) < 0))
    if not len(idx):
        return None
    pc = fs.verts[idx] @ pose.rot.T + pose.t
    keep = ~_outside(pc, view)
    idx, pc = idx[keep], pc[keep]
    if not len(idx):
        return None
    f = cfg.focal_px
    cxy = np.array(cfg.principal_px)
    front = (pc[..., 2] >= cfg.near_m).all(1)
    z = np.where(front[:, None, None], pc[..., 2:3], 1.0)  # faces crossing the near plane are redone below
    polys = list(np.rint((f * pc[..., :2] / z + cxy) * _SCALE).astype(np.int32))
    for i in np.flatnonzero(~front):
        clipped = clip_near(pc[i], cfg.near_m)
        polys[i] = np.rint((f * clipped[:, :2] / clipped[:, 2:3] + cxy) * _SCALE).astype(np.int32)
    n_c = fs.normal[idx] @ pose.rot.T
    c_c = fs.centre[idx] @ pose.rot.T + pose.t
    plane = np.c_[n_c, np.einsum("ij,ij->i", n_c, c_c)]
    fog = np.clip((dist[idx] - cfg.fog_start_m) / (cfg.far_m - cfg.fog_start_m), 0.0, 1.0)[:, None]
    rgb = (fs.rgb[idx] * (1.0 - fog) + HAZE * fog).astype(np.uint8)
    bias = bias_m[idx] if np.ndim(bias_m) else bias_m
    return _Draws(dist[idx] + bias, polys, rgb, fs.cls[idx], plane, fs.convex)


def _ground(static: CameraStatic, view: CameraView, pose: CameraPose, ground_z: float, outputs) -> dict:
    cfg = view.cfg
    w, h, v0 = cfg.crop_width_px, cfg.crop_height_px, view.ground_v0
    out = {}
    if "rgb" in outputs:
        out["rgb"] = view.background.copy()
    if "semantic" in outputs:
        out["semantic"] = np.full((h, w), CameraClass.SKY, dtype=np.uint8)
    if "depth" in outputs:
        depth = np.minimum(view.ground_depth, cfg.max_depth_m).astype(np.float32)
        out["depth"] = np.repeat(depth[:, None], w, axis=1)
    if v0 >= h:
        return out
    r, t = pose.rot, pose.t
    img_from_world = cfg.intrinsics @ np.c_[r[:, 0], r[:, 1], r[:, 2] * ground_z + t]
    roi = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, -v0], [0.0, 0.0, 1.0]]) @ img_from_world @ \
        static.raster.world_from_px_matrix()
    if "rgb" in outputs:
        ground = cv2.warpPerspective(static.texture, roi, (w, h - v0), flags=cv2.INTER_LINEAR,
                                     borderMode=cv2.BORDER_CONSTANT, borderValue=TERRAIN)
        rows = np.flatnonzero(view.fog[v0:] > 0)
        if len(rows):
            a = view.fog[v0:][rows][:, None, None]
            ground[rows] = (ground[rows] * (1.0 - a) + HAZE * a).astype(np.uint8)
        out["rgb"][v0:] = ground
    if "semantic" in outputs:
        out["semantic"][v0:] = cv2.warpPerspective(static.raster.classes, roi, (w, h - v0),
                                                   flags=cv2.INTER_NEAREST, borderMode=cv2.BORDER_CONSTANT,
                                                   borderValue=0)
    return out


def _paint(out: dict, draws: list[_Draws], view: CameraView) -> None:
    """Painter's algorithm: fill all visible polygons far to near into the requested images."""
    if not draws:
        return
    keys = np.concatenate([d.key for d in draws])
    polys = [p for d in draws for p in d.polys]
    convex = [d.convex for d in draws for _ in d.polys]
    rgb = np.concatenate([d.rgb for d in draws]).tolist()
    cls = np.concatenate([d.cls for d in draws]).tolist()
    ids = np.full(out["depth"].shape, -1, np.int32) if "depth" in out else None
    targets = [(out[k], v) for k, v in (("rgb", rgb), ("semantic", cls)) if k in out]
    for j in np.argsort(-keys, kind="stable").tolist():
        poly = polys[j]
        fill = cv2.fillConvexPoly if convex[j] else (lambda im, p, c, **kw: cv2.fillPoly(im, [p], c, **kw))
        for image, values in targets:
            fill(image, poly, values[j], lineType=cv2.LINE_8, shift=_SHIFT)
        if ids is not None:
            fill(ids, poly, j, lineType=cv2.LINE_8, shift=_SHIFT)
    if ids is not None:
        _face_depth(out["depth"], ids, np.concatenate([d.plane for d in draws]), view)


def _face_depth(depth: np.ndarray, ids: np.ndarray, plane: np.ndarray, view: CameraView) -> None:
    """Exact depth of planar faces: along the ray (xn, yn, 1), z = d / (n . (xn, yn, 1))."""
    rows, cols = np.nonzero(ids >= 0)
    if not len(rows):
        return
    p = plane[ids[rows, cols]]
    denom = p[:, 0] * view.xn[cols] + p[:, 1] * view.yn[rows] + p[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        z = np.where(np.abs(denom) > 1e-12, p[:, 3] / denom, view.cfg.max_depth_m)
    depth[rows, cols] = np.clip(z, view.cfg.near_m, view.cfg.max_depth_m)


def frame_faces(static: CameraStatic, snapshot: WorldSnapshot, far_m: float) -> list[tuple[FaceSet, object]]:
    """The per-frame face sets shared by all cameras: (face set, sort bias m: scalar or per face).

    Everything convex goes into one set (fewer, larger array passes per camera); the
    non-convex obstacle tops are the second.
    """
    ego = snapshot.ego
    strips = static.strips
    if len(strips) and snapshot.tls_states:
        near = np.flatnonzero(np.hypot(*(strips.stop_xy - ego.xy).T) <= far_m)
        cls = np.zeros(len(strips), np.uint8)
        cls[near] = strip_classes(strips, snapshot.tls_states, near)
        lamps = lamp_faces(static.lamps, cls)
    else:
        lamps = static.lamps.faces
    convex = [static.quads.near(ego.xy, far_m), actor_faces(snapshot.actors), lamps]
    bias = np.concatenate([np.zeros(len(convex[0]) + len(convex[1])), np.full(len(lamps), _LAMP_BIAS_M)])
    return [(FaceSet.concat(convex), bias), (static.caps.near(ego.xy, far_m), 0.0)]


def render_view(static: CameraStatic, view: CameraView, snapshot: WorldSnapshot,
                faces: Sequence[tuple[FaceSet, float]], outputs: frozenset[str]) -> dict[str, np.ndarray]:
    """Render one camera: {'rgb': (H, W, 3) uint8, 'semantic': (H, W) uint8, 'depth': (H, W) float32 m},
    only the requested keys."""
    ego = snapshot.ego
    pose = camera_pose(view.cfg, ego.xy, ego.z, ego.yaw)
    out = _ground(static, view, pose, ego.z, outputs)
    draws = [d for fs, bias in faces if (d := _collect(fs, bias, pose, view)) is not None]
    _paint(out, draws, view)
    return out


def render_cameras(static: CameraStatic, views: Mapping[str, CameraView], snapshot: WorldSnapshot,
                   outputs: Mapping[str, frozenset[str]]) -> dict[str, dict[str, np.ndarray]]:
    """Render the cameras named in ``outputs`` (camera name -> requested outputs); a pure function."""
    if not outputs:
        return {}
    far = max(views[name].cfg.far_m for name in outputs) + 5.0
    faces = frame_faces(static, snapshot, far)
    return {name: render_view(static, views[name], snapshot, faces, frozenset(kinds))
            for name, kinds in outputs.items()}
