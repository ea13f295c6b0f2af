"""The per-frame camera pass (see :mod:`ctxdrive_sumo.sensors.camera` for the model).

Work is shared as far as the geometry allows, because the three cameras of the rig
sit at one point and differ only in yaw:

1. per frame: the face sets near the ego (static faces memoised while the ego stays
   within a few metres, lamps lit by the lights' states, actor boxes);
2. per camera position: distance and back-face culling (:func:`_precull`), once for
   every camera mounted there;
3. per camera: a bounding-sphere frustum test, then the exact per-vertex work
   (transform, frustum test, near-plane clipping, projection) on what is left, and
   painting far to near.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import cv2
import numpy as np

from ctxdrive_sumo.sensors.camera import HAZE, TERRAIN, CameraPose, CameraStatic, CameraView, camera_pose
from ctxdrive_sumo.sensors.classes import CameraClass
from ctxdrive_sumo.sensors.config import CameraConfig
from ctxdrive_sumo.sensors.geometry import clip_near
from ctxdrive_sumo.sensors.scene import FaceSet, lamp_faces
from ctxdrive_sumo.sensors.signals import strip_classes
from ctxdrive_sumo.sim.snapshot import WorldSnapshot

_SHIFT = 4
_SCALE = float(1 << _SHIFT)
_LAMP_BIAS_M = -0.5  # lamps sort 0.5 m nearer than they are, so they are drawn over their housing


@dataclass(frozen=True, eq=False)
class _Candidates:
    """Faces that survive the distance and back-face culls from one camera position."""

    verts: np.ndarray  # (F, K, 3) world
    normal: np.ndarray  # (F, 3)
    centre: np.ndarray  # (F, 3)
    radius: np.ndarray  # (F,)
    rgb: np.ndarray  # (F, 3) uint8, fogged by the distance from the camera position
    cls: np.ndarray  # (F,) uint8
    key: np.ndarray  # (F,) sort distance (distance of the centre + bias), m
    convex: bool

    def __len__(self) -> int:
        return len(self.dist)


@dataclass(frozen=True, eq=False)
class _Draws:
    """Visible polygons of one candidate set for one camera, struct of arrays."""

    key: np.ndarray  # (D,) sort distance, m
    polys: list  # D int32 (M, 2) fixed-point pixel polygons
    rgb: np.ndarray  # (D, 3) uint8 (fogged)
    cls: np.ndarray  # (D,) uint8
    plane: np.ndarray | None  # (D, 4) camera-frame plane n . X = d as (nx, ny, nz, d); only for depth
    convex: bool


def _precull(sets: Sequence[tuple[FaceSet, object]], pos: np.ndarray, cfg: CameraConfig) -> _Candidates | None:
    """Faces of ``sets`` ((face set, sort bias: scalar or per face), all convex or all not) that lie
    within ``cfg.far_m`` of ``pos`` and face it, fogged by their distance (as the colours of every
    camera at ``pos``); concatenated in the order given."""
    parts = []
    for fs, bias in sets:
        if not len(fs):
            continue
        d = fs.centre - pos
        dist = np.sqrt(np.einsum("ij,ij->i", d, d))
        idx = np.flatnonzero((dist - fs.radius < cfg.far_m) & (np.einsum("ij,ij->i", fs.normal, d) < 0))
        if len(idx):
            dist = dist[idx]
            key = dist + (bias[idx] if np.ndim(bias) else bias)
            parts.append((fs.verts[idx], fs.normal[idx], fs.centre[idx], fs.radius[idx], fs.rgb[idx], fs.cls[idx],
                          key, dist))
    if not parts:
        return None
    cols = parts[0] if len(parts) == 1 else [np.concatenate(col) for col in zip(*parts)]
    fog = np.clip((cols[7] - cfg.fog_start_m) / (cfg.far_m - cfg.fog_start_m), 0.0, 1.0)[:, None]
    rgb = (cols[4] * (1.0 - fog) + HAZE * fog).astype(np.uint8)
    return _Candidates(*cols[:4], rgb, *cols[5:7], sets[0][0].convex)


def _collect(c: _Candidates, pose: CameraPose, view: CameraView, with_planes: bool) -> _Draws | None:
    """Frustum-cull, clip and project one candidate set for one camera; None when nothing is visible.

    Counted in numpy calls, not in faces: a set holds a few hundred faces at most, so the
    cost is the number of array operations, and the side planes are tested in one product.
    """
    cfg = view.cfg
    rot_t = pose.rot.T
    cc = c.centre @ rot_t + pose.t  # centres, camera frame
    sphere_in = (cc @ view.frustum.T > -c.radius[:, None]).all(1) & (cc[:, 2] + c.radius >= cfg.near_m)
    idx = np.flatnonzero(sphere_in)  # a conservative test on the bounding spheres first ...
    if not len(idx):
        return None
    pc = c.verts[idx] @ rot_t + pose.t
    behind = pc[..., 2] < cfg.near_m  # (F, K)
    # ... then the exact one on the vertices of what is left: all behind the near plane or all outside a side
    keep = np.flatnonzero(~(behind.all(1) | (pc @ view.frustum.T < 0).all(1).any(1)))
    if not len(keep):
        return None
    idx, pc, behind = idx[keep], pc[keep], behind[keep]
    f, cxy = cfg.focal_px, np.array(cfg.principal_px)
    crossing = np.flatnonzero(behind.any(1)).tolist()  # redone below, clipped at the near plane
    z = pc[..., 2:3]
    if crossing:
        z = z.copy()
        z[crossing] = 1.0
    polys = list(np.rint((f * pc[..., :2] / z + cxy) * _SCALE).astype(np.int32))
    for i in crossing:
        clipped = clip_near(pc[i], cfg.near_m)
        polys[i] = np.rint((f * clipped[:, :2] / clipped[:, 2:3] + cxy) * _SCALE).astype(np.int32)
    plane = None
    if with_planes:
        n_c = c.normal[idx] @ rot_t
        plane = np.c_[n_c, np.einsum("ij,ij->i", n_c, cc[idx])]
    return _Draws(c.key[idx], polys, c.rgb[idx], c.cls[idx], plane, c.convex)


def _ground(static: CameraStatic, view: CameraView, pose: CameraPose, ground_z: float, outputs) -> dict:
    """The empty scene: sky, and the ground texture (or classes) warped onto the rows below the horizon."""
    cfg = view.cfg
    w, h, v0 = cfg.crop_width_px, cfg.crop_height_px, view.ground_v0
    out = {}
    if "rgb" in outputs:
        out["rgb"] = view.background.copy()
    if "semantic" in outputs:
        out["semantic"] = np.full((h, w), CameraClass.SKY, dtype=np.uint8)
    if "depth" in outputs:
        out["depth"] = view.depth_image.copy()
    if v0 >= h:
        return out
    plane = pose.rot.copy()  # world ground plane (x, y, 1) -> camera frame: columns r0, r1, r2 z + t
    plane[:, 2] = pose.rot[:, 2] * ground_z + pose.t
    if "rgb" in outputs:  # each band of rows warped straight into the image from its mip level
        for row0, row1, level, k in view.bands:
            texture, world_from_px = static.textures[level]
            cv2.warpPerspective(texture, k @ plane @ world_from_px, (w, row1 - row0), dst=out["rgb"][row0:row1],
                                flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=TERRAIN)
        hazy = out["rgb"][v0:][view.fog_rows]
        if len(hazy):
            a = view.fog_alpha
            hazy[:] = (hazy * (1.0 - a) + HAZE * a).astype(np.uint8)
    if "semantic" in outputs:
        k = view.bands[0][3]  # the first band starts at ground_v0; level 0 is on the raster's pixel grid
        cv2.warpPerspective(static.raster.classes, k @ plane @ static.textures[0][1], (w, h - v0),
                            dst=out["semantic"][v0:],
                            flags=cv2.INTER_NEAREST, borderMode=cv2.BORDER_CONSTANT, borderValue=0)
    return out


def _paint(out: dict, draws: list[_Draws], view: CameraView) -> None:
    """Painter's algorithm: fill all visible polygons far to near into the requested images."""
    if not draws:
        return
    keys = np.concatenate([d.key for d in draws]) if len(draws) > 1 else draws[0].key
    polys = [p for d in draws for p in d.polys]
    convex = [d.convex for d in draws for _ in d.polys]
    order = np.argsort(-keys, kind="stable").tolist()
    targets = []
    if "rgb" in out:
        targets.append((out["rgb"], np.concatenate([d.rgb for d in draws]).tolist()))
    if "semantic" in out:
        targets.append((out["semantic"], np.concatenate([d.cls for d in draws]).tolist()))
    ids = None
    if "depth" in out:
        ids = np.full(out["depth"].shape, -1, np.int32)
        targets.append((ids, list(range(len(polys)))))
    fill_convex, fill_poly, line = cv2.fillConvexPoly, cv2.fillPoly, cv2.LINE_8
    for image, values in targets:
        for j in order:
            if convex[j]:
                fill_convex(image, polys[j], values[j], line, _SHIFT)
            else:
                fill_poly(image, [polys[j]], values[j], line, _SHIFT)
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


def frame_faces(static: CameraStatic, snapshot: WorldSnapshot, far_m: float) -> list[list[tuple[FaceSet, object]]]:
    """The per-frame face sets shared by all cameras, as groups of (face set, sort bias m: scalar or
    per face): the convex faces (static quads, actor boxes, lamps) and the non-convex obstacle tops."""
    ego = snapshot.ego
    strips = static.strips
    if len(strips) and snapshot.tls_states:
        near = np.flatnonzero(np.hypot(*(strips.stop_xy - ego.xy).T) <= far_m)
        cls = np.zeros(len(strips), np.uint8)
        cls[near] = strip_classes(strips, snapshot.tls_states, near)
        lamps = lamp_faces(static.lamps, cls)
    else:
        lamps = static.lamps.faces
    convex = [(static.quads.near_cached(ego.xy, far_m), 0.0), (static.actors.faces(snapshot.actors), 0.0),
              (lamps, _LAMP_BIAS_M)]
    return [convex, [(static.caps.near_cached(ego.xy, far_m), 0.0)]]


def render_view(static: CameraStatic, view: CameraView, pose: CameraPose, ground_z: float,
                candidates: Sequence[_Candidates], outputs: frozenset[str]) -> dict[str, np.ndarray]:
    """Render one camera at ``pose``: {'rgb': (H, W, 3) uint8, 'semantic': (H, W) uint8, 'depth': (H, W)
    float32 m}, only the requested keys; ``candidates`` come from :func:`_precull` at the pose's position."""
    out = _ground(static, view, pose, ground_z, outputs)
    with_planes = "depth" in outputs
    draws = [d for c in candidates if (d := _collect(c, pose, view, with_planes)) is not None]
    _paint(out, draws, view)
    return out


def render_cameras(static: CameraStatic, views: Mapping[str, CameraView], snapshot: WorldSnapshot,
                   outputs: Mapping[str, frozenset[str]]) -> dict[str, dict[str, np.ndarray]]:
    """Render the cameras named in ``outputs`` (camera name -> requested outputs); a pure function
    of its arguments (the static near-face memo changes no result)."""
    if not outputs:
        return {}
    far = max(views[name].cfg.far_m for name in outputs)
    groups = frame_faces(static, snapshot, far + 5.0)
    ego = snapshot.ego
    shared: dict[tuple[float, ...], list[_Candidates]] = {}
    images = {}
    for name, kinds in outputs.items():
        cfg = views[name].cfg
        pose = camera_pose(cfg, ego.xy, ego.z, ego.yaw)
        key = (*cfg.mount_m.tolist(), cfg.far_m, cfg.fog_start_m)
        if key not in shared:  # cameras mounted at one point share the distance and back-face culls, and fog
            shared[key] = [c for g in groups if (c := _precull(g, pose.pos, cfg)) is not None]
        images[name] = render_view(static, views[name], pose, ego.z, shared[key], frozenset(kinds))
    return images
