"""The per-frame camera pass (see :mod:`ctxdrive_sumo.sensors.camera` for the model).

Work is shared as far as the geometry allows, because the three cameras of the rig
sit at one point and differ only in yaw:

1. per frame: one flat face list (:class:`~ctxdrive_sumo.sensors.scene.FaceBuffer`):
   the static faces of the whole town (copied in once), the lamps lit by the lights'
   states, the actor boxes;
2. per camera position: distance and back-face culling (one compiled pass over the
   faces of the grid cells within reach, out of some 20,000 static faces in the largest
   town, and over the actor boxes; the same cost wherever the previous frame was), haze
   on the face colours and the painter's sort
   (:func:`~ctxdrive_sumo.sensors.cull.cull_and_sort`), once for every camera mounted
   there;
3. per camera: the ground warp, then one compiled call that tests each face's bounding
   sphere against the frustum, clips, projects and fills it
   (:func:`~ctxdrive_sumo.sensors.polyfill.paint_faces`).
"""

from __future__ import annotations

from typing import Mapping

import cv2
import numpy as np

from ctxdrive_sumo.sensors.camera import HAZE, TERRAIN, CameraPose, CameraStatic, CameraView, camera_pose
from ctxdrive_sumo.sensors.classes import CameraClass
from ctxdrive_sumo.sensors.cull import cull_and_sort
from ctxdrive_sumo.sensors.polyfill import paint_faces
from ctxdrive_sumo.sensors.scene import Faces, lamp_faces
from ctxdrive_sumo.sensors.signals import strip_classes
from ctxdrive_sumo.sim.snapshot import WorldSnapshot

_LAMP_BIAS_M = -0.5  # lamps sort 0.5 m nearer than they are, so they are drawn over their housing


def _ground(static: CameraStatic, view: CameraView, pose: CameraPose, ground_z: float, outputs) -> dict:
    """The empty scene: sky, and the ground texture (or classes) warped onto the rows below the horizon.
    ``rgb`` is (H, W, 4) RGBA here, for the painter (see :func:`render_cameras`)."""
    cfg = view.cfg
    w, h, v0 = cfg.crop_width_px, cfg.crop_height_px, view.ground_v0
    out = {}
    if "rgb" in outputs:  # the sky and the wholly hazed ground; the warps below write every other pixel
        out["rgb"] = static.canvas(cfg.name, h, w)
        out["rgb"][:view.texture_v0] = view.background[:view.texture_v0]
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
                                flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=_TERRAIN_RGBA)
        hazy = out["rgb"][view.texture_v0:][view.fog_rows]
        if len(hazy):
            keep, haze, colour = view.fog_weights
            cv2.blendLinear(hazy, colour, keep, haze, dst=hazy)
    if "semantic" in outputs:
        # level 0 of the texture is on the raster's pixel grid
        cv2.warpPerspective(static.raster.classes, view.ground_k @ plane @ static.textures[0][1], (w, h - v0),
                            dst=out["semantic"][v0:],
                            flags=cv2.INTER_NEAREST, borderMode=cv2.BORDER_CONSTANT, borderValue=0)
    return out


_TERRAIN_RGBA = (*TERRAIN, 255)
_NO_RGBA, _NO_CLS, _NO_DEPTH = np.zeros((1, 1), np.uint32), np.zeros((1, 1), np.uint8), np.zeros((1, 1), np.float32)


def frame_faces(static: CameraStatic, snapshot: WorldSnapshot, far_m: float) -> Faces:
    """The faces of one frame, shared by all cameras: the static faces (obstacle sides and tops,
    traffic-light structures, lamps), the lamps of the lights within ``far_m`` lit by their
    states, and the actor boxes."""
    ego = snapshot.ego
    lamps = static.lamps
    lit = lamps.faces
    strips = static.strips
    if len(strips) and snapshot.tls_states:
        near = np.flatnonzero(np.hypot(*(strips.stop_xy - ego.xy).T) <= far_m)
        cls = np.zeros(len(strips), np.uint8)
        cls[near] = strip_classes(strips, snapshot.tls_states, near)
        lit = lamp_faces(lamps, cls)
    return static.buffer.frame(static.quads, static.caps, lamps.faces, lit, _LAMP_BIAS_M, snapshot.actors, static.actors)


def camera_grounds(static: CameraStatic, views: Mapping[str, CameraView], outputs: Mapping[str, frozenset[str]],
                   ego_xy, ego_z: float, ego_yaw_rad: float) -> dict[str, tuple[CameraPose, dict[str, np.ndarray]]]:
    """What a frame needs of the ego's pose alone: per camera named in ``outputs``, its pose and its
    empty scene (sky and ground, the requested outputs; ``rgb`` in the camera's reused (H, W, 4)
    RGBA canvas), for the faces to be painted on."""
    grounds = {}
    for name, kinds in outputs.items():
        view = views[name]
        pose = camera_pose(view.cfg, ego_xy, ego_z, ego_yaw_rad)
        grounds[name] = pose, _ground(static, view, pose, ego_z, frozenset(kinds))
    return grounds


def render_cameras(static: CameraStatic, views: Mapping[str, CameraView], snapshot: WorldSnapshot,
                   outputs: Mapping[str, frozenset[str]]) -> dict[str, dict[str, np.ndarray]]:
    """Render the cameras named in ``outputs`` (camera name -> requested outputs): name -> {'rgb':
    (H, W, 3) uint8, 'semantic': (H, W) uint8, 'depth': (H, W) float32 m}, only the requested keys.
    The images depend on the arguments alone; the face list and the RGBA canvases in ``static`` are
    scratch reused from call to call, so one caller at a time."""
    if not outputs:
        return {}
    far = max(views[name].cfg.far_m for name in outputs)
    faces = frame_faces(static, snapshot, far + 5.0)
    ego = snapshot.ego
    grounds = camera_grounds(static, views, outputs, ego.xy, ego.z, ego.yaw)
    rigs: dict[tuple[float, ...], list[str]] = {}  # cameras mounted at one point share culls, fog and projection
    for name in outputs:
        cfg = views[name].cfg
        rigs.setdefault((*cfg.mount_m.tolist(), cfg.far_m, cfg.fog_start_m), []).append(name)
    images = {}
    for names in rigs.values():
        rig = [views[n] for n in names]
        pos = grounds[names[0]][0].pos
        order, rgba, plane_d = cull_and_sort(static.buffer.grid, faces.centre, faces.radius, faces.normal,
                                             faces.bias, faces.rgb, pos, rig[0].cfg.far_m, rig[0].cfg.fog_start_m,
                                             HAZE)
        words = rgba.view(np.uint32)[:, 0]  # each face's RGBA bytes as one pixel word
        for name, view in zip(names, rig):
            pose, out = grounds[name]
            images[name] = out
            cfg = view.cfg
            cx, cy = cfg.principal_px
            canvas = out.get("rgb")
            paint_faces(faces.verts, faces.start, faces.convex, order, words, faces.cls, faces.normal, plane_d,
                        faces.centre, faces.radius, view.frustum, pose.rot, pose.pos, cfg.focal_px, cx, cy,
                        cfg.near_m, cfg.max_depth_m,
                        _NO_RGBA if canvas is None else canvas.view(np.uint32)[..., 0], out.get("semantic", _NO_CLS),
                        out.get("depth", _NO_DEPTH), canvas is not None, "semantic" in out, "depth" in out)
            if canvas is not None:
                out["rgb"] = cv2.cvtColor(canvas, cv2.COLOR_RGBA2RGB)
    return images
