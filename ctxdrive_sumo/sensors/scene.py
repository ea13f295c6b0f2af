"""3-D faces of the camera world: extruded obstacles, traffic-light structures, actor boxes.

A :class:`FaceSet` holds F planar polygons with K vertices each (world frame,
absolute z, metres; shorter polygons repeat their last vertex), with an outward
normal, a flat-shaded RGB colour and a :class:`CameraClass` id per face.  Bottoms
are never built (the camera is above the ground).  Colours are deterministic:
per-object variation comes from ``zlib.crc32`` of the object's id, never from
Python's salted ``hash``.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass

import cv2
import numba
import numpy as np

from ctxdrive_sumo.sensors.classes import CameraClass
from ctxdrive_sumo.sensors.cull import FaceGrid
from ctxdrive_sumo.sensors.signals import LightStrips
from ctxdrive_sumo.sim.snapshot import ActorKind, Actors
from ctxdrive_sumo.world.map import Obstacle

SUN_DIR = np.array([0.35, 0.25, 0.9]) / np.linalg.norm([0.35, 0.25, 0.9])  # world frame, towards the sun
AMBIENT = 0.55
MAX_FACE_M = 8.0  # longest side face of an extruded footprint

CAR_COLOURS = np.array([(200, 30, 30), (30, 60, 160), (230, 230, 230), (25, 25, 25), (150, 150, 155),
                        (20, 110, 60), (230, 180, 30), (110, 20, 30), (70, 120, 190), (240, 120, 20),
                        (90, 70, 50), (180, 200, 210)], dtype=np.float64)
CLOTHES = np.array([(40, 40, 90), (150, 30, 30), (30, 100, 50), (200, 190, 160), (60, 60, 60),
                    (180, 120, 40), (90, 40, 110)], dtype=np.float64)
FACADES = np.array([(150, 120, 100), (180, 170, 150), (120, 110, 110), (190, 160, 120), (100, 90, 80),
                    (160, 150, 160)], dtype=np.float64)
GLASS = (45, 55, 70)
LAMP_OFF = (40, 40, 35)
LAMP_ON = {CameraClass.RED_LIGHT: (255, 40, 30), CameraClass.YELLOW_LIGHT: (255, 200, 20),
           CameraClass.GREEN_LIGHT: (40, 255, 90)}

# Traffic-light structure (mast arm over each controlled approach), metres.
HEAD_BOTTOM_M, HEAD_TOP_M, HEAD_WIDTH_M, HEAD_DEPTH_M = 4.8, 5.8, 0.35, 0.3
LAMP_SIZE_M = 0.22
LAMP_Z_M = (5.63, 5.30, 4.97)  # red, yellow, green
ARM_TOP_M, POLE_SIDE_M, POLE_OUT_M = 5.95, 0.25, 1.0


@dataclass(frozen=True, eq=False)
class FaceSet:
    """F planar faces: verts (F, K, 3), normal (F, 3), centre (F, 3), radius (F,), rgb (F, 3) uint8, cls (F,)."""

    verts: np.ndarray
    normal: np.ndarray
    centre: np.ndarray
    radius: np.ndarray
    rgb: np.ndarray
    cls: np.ndarray
    convex: bool = True

    def __len__(self) -> int:
        return len(self.verts)

    @classmethod
    def build(cls, verts, normal, rgb, classes, convex: bool = True) -> "FaceSet":
        verts = np.asarray(verts, dtype=np.float64)
        if not verts.size:
            return empty_faces(convex=convex)
        centre = verts.mean(axis=1)
        radius = np.linalg.norm(verts - centre[:, None], axis=2).max(axis=1)
        return cls(verts, np.asarray(normal, dtype=np.float64).reshape(-1, 3), centre, radius,
                   np.asarray(rgb).reshape(-1, 3).astype(np.uint8), np.asarray(classes, dtype=np.uint8).ravel(),
                   convex)

    @classmethod
    def concat(cls, sets: list["FaceSet"]) -> "FaceSet":
        sets = [s for s in sets if len(s)]
        if not sets:
            return empty_faces()
        return cls(*(np.concatenate([getattr(s, f) for s in sets]) for f in
                     ("verts", "normal", "centre", "radius", "rgb", "cls")), sets[0].convex)


def empty_faces(k: int = 4, convex: bool = True) -> FaceSet:
    return FaceSet(np.zeros((0, k, 3)), np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0),
                   np.zeros((0, 3), np.uint8), np.zeros(0, np.uint8), convex)


def shade(rgb: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """Flat Lambert shading of base colours (F, 3) by face normals (F, 3) -> (F, 3) uint8."""
    light = AMBIENT + (1.0 - AMBIENT) * np.clip(normal @ SUN_DIR, 0.0, 1.0)
    return np.clip(np.asarray(rgb, dtype=np.float64) * light[:, None], 0, 255).astype(np.uint8)


def id_colour(ident: str, palette: np.ndarray) -> np.ndarray:
    """A deterministic colour (3,) for an object id: a palette entry plus a small jitter."""
    return id_colours([ident], palette)[0]


def id_colours(idents, palette: np.ndarray) -> np.ndarray:
    """(N, 3) float deterministic colours of N ids (crc32: the same in every process)."""
    h = np.array([zlib.crc32(i.encode("utf-8")) for i in idents], dtype=np.int64)
    jitter = ((h >> 8) % 21) - 10
    return np.clip(palette[h % len(palette)] + jitter[:, None], 0, 255)


# ---------------------------------------------------------------------------------- prisms
def _ccw(footprint: np.ndarray) -> np.ndarray:
    """The footprint's ring (n, 2), counter-clockwise, without a closing vertex that repeats the first."""
    fp = np.asarray(footprint, dtype=np.float64)[:, :2]
    if len(fp) > 3 and all(abs(a - b) <= 1e-8 + 1e-5 * abs(b) for a, b in zip(fp[0].tolist(), fp[-1].tolist())):
        fp = fp[:-1]  # closed ring (the test of np.allclose, on two floats)
    nxt = np.concatenate([fp[1:], fp[:1]])
    area2 = np.sum(fp[:, 0] * nxt[:, 1] - nxt[:, 0] * fp[:, 1])
    return fp[::-1].copy() if area2 < 0 else fp


def _subdivide(rings: list[np.ndarray], max_edge_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Closed rings (n_i, 2) with extra vertices so that no edge is longer than ``max_edge_m``: edge
    a -> b in k = ceil(|b - a| / max_edge_m) pieces, at a + (j / k) (b - a), j = 0 .. k - 1.
    Returns (all rings' vertices, concatenated, (M, 2); each vertex's ring index (M,))."""
    pts = np.concatenate(rings)
    ring_of = np.repeat(np.arange(len(rings)), [len(r) for r in rings])
    edge = np.concatenate([np.concatenate([r[1:], r[:1]]) for r in rings]) - pts
    k = np.maximum(1, np.ceil(np.hypot(edge[:, 0], edge[:, 1]) / max_edge_m)).astype(np.int64)
    first = np.repeat(np.cumsum(k) - k, k)
    t = (np.arange(len(first)) - first) * np.repeat(1.0 / k, k)  # as np.linspace(0, 1, k, endpoint=False)
    return np.repeat(pts, k, axis=0) + t[:, None] * np.repeat(edge, k, axis=0), np.repeat(ring_of, k)


def prism_sides(rings: list[np.ndarray], z0: list[float], z1: list[float], rgb: list, cls: list[int]) -> FaceSet:
    """The side quads of counter-clockwise footprint rings (n_i, 2) (see :func:`_ccw`), ring i
    extruded from z0[i] to z1[i], with outward normals, ring by ring.

    Walls are cut into pieces of at most MAX_FACE_M, so that sorting faces by the
    distance of their centres (painter's algorithm) stays right next to long walls.
    """
    if not rings:
        return empty_faces()
    a, ring_of = _subdivide(rings, MAX_FACE_M)
    last = np.r_[np.flatnonzero(np.diff(ring_of)), len(a) - 1]  # each ring's last vertex
    b = np.roll(a, -1, axis=0)
    b[last] = a[np.r_[0, last[:-1] + 1]]  # ... is followed by its ring's first
    verts = np.empty((len(a), 4, 3))
    verts[:, 0, :2], verts[:, 1, :2], verts[:, 2, :2], verts[:, 3, :2] = a, b, b, a
    verts[:, :2, 2] = np.asarray(z0, float)[ring_of, None]
    verts[:, 2:, 2] = np.asarray(z1, float)[ring_of, None]
    edge = b - a
    normals = np.c_[edge[:, 1], -edge[:, 0], np.zeros(len(a))]
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-9)
    colours = np.asarray(rgb, float).reshape(-1, 3)[ring_of]
    return FaceSet.build(verts, normals, shade(colours, normals), np.asarray(cls)[ring_of])


def caps(rings: list[np.ndarray], z1: list[float], rgb: list, classes: list[int], convex: bool) -> FaceSet:
    """Top faces of extruded counter-clockwise footprint rings (see :func:`_ccw`), padded to one
    vertex count (repeating the last vertex)."""
    if not rings:
        return empty_faces(convex=convex)
    k = max(len(r) for r in rings)
    verts = np.empty((len(rings), k, 3))
    for face, r, z in zip(verts, rings, z1):
        face[:len(r), :2], face[len(r):, :2], face[:, 2] = r, r[-1], z
    up = np.tile([0.0, 0.0, 1.0], (len(rings), 1))
    return FaceSet.build(verts, up, shade(np.asarray(rgb, float), up), classes, convex=convex)


def _convex_quad(ring: np.ndarray) -> bool:
    """Whether a counter-clockwise ring (see :func:`_ccw`) is a convex quadrilateral."""
    if len(ring) != 4:
        return False
    pts = ring.tolist()
    edge = [(bx - ax, by - ay) for (ax, ay), (bx, by) in zip(pts, pts[1:] + pts[:1])]
    return all(ex * fy - ey * fx > 0 for (ex, ey), (fx, fy) in zip(edge, edge[1:] + edge[:1]))


# ---------------------------------------------------------------------------------- obstacles
def _rectangle(footprint: np.ndarray) -> np.ndarray:
    """The minimum-area rectangle (4, 2) around a footprint (n, 2)."""
    return cv2.boxPoints(cv2.minAreaRect(np.asarray(footprint, dtype=np.float32)[:, :2])).astype(np.float64)


_OBSTACLE_STYLE = {  # type -> (class, base colour or None for a per-id facade colour)
    "building": (CameraClass.BUILDING, None),
    "pole": (CameraClass.POLE, (130, 130, 130)),
    "traffic_light_pole": (CameraClass.POLE, (90, 90, 90)),
    "guardrail": (CameraClass.WALL, (170, 170, 175)),
    "wall": (CameraClass.WALL, (150, 140, 130)),
}


def obstacle_faces(obstacles: tuple[Obstacle, ...]) -> tuple[FaceSet, FaceSet]:
    """(convex quads: the sides and the tops that are convex quadrilaterals; the other tops) of
    every obstacle.  Unknown types are drawn as buildings.

    Poles are drawn as boxes (the footprint's minimum-area rectangle): a round pole
    would cost twice the faces for a few pixels.  A tree is a trunk (0.3 m square at
    the footprint's centroid, lower 35 %) under a canopy (the footprint's rectangle,
    upper 70 %), both VEGETATION.
    """
    tops, top_z0, top_z, top_rgb, top_cls = [], [], [], [], []

    def add(fp, z0, z1, rgb, cls):
        tops.append(_ccw(fp)), top_z0.append(z0), top_z.append(z1), top_rgb.append(rgb), top_cls.append(int(cls))

    for ob in obstacles:
        z0, z1 = ob.z_m, ob.z_m + ob.height_m
        if ob.type == "tree":
            c = ob.polygon.mean(axis=0)
            trunk = c + np.array([[0.15, 0.15], [-0.15, 0.15], [-0.15, -0.15], [0.15, -0.15]])
            add(trunk, z0, z0 + 0.35 * ob.height_m, (95, 70, 45), CameraClass.VEGETATION)
            green = id_colour(ob.id, np.array([(60, 110, 40), (80, 120, 50), (50, 95, 45)], float))
            add(_rectangle(ob.polygon), z0 + 0.3 * ob.height_m, z1, green, CameraClass.VEGETATION)
            continue
        cls, rgb = _OBSTACLE_STYLE.get(ob.type, (CameraClass.BUILDING, None))
        fp = _rectangle(ob.polygon) if ob.type == "pole" else ob.polygon
        add(fp, z0, z1, id_colour(ob.id, FACADES) if rgb is None else rgb, cls)
    quad = [_convex_quad(fp) for fp in tops]  # filled as convex faces, by the rule of the sides
    pick = [[i for i, q in enumerate(quad) if q == want] for want in (True, False)]
    quad_tops, other_tops = (caps([tops[i] for i in idx], [top_z[i] for i in idx], [top_rgb[i] for i in idx],
                                  [top_cls[i] for i in idx], convex=want) for idx, want in zip(pick, (True, False)))
    return FaceSet.concat([prism_sides(tops, top_z0, top_z, top_rgb, top_cls), quad_tops]), other_tops


# ---------------------------------------------------------------------------------- traffic lights
@dataclass(frozen=True, eq=False)
class Lamps:
    """Three lamp quads per light strip (red, yellow, green from the top), facing oncoming traffic.

    faces: unlit FaceSet of 3K quads; strip: (3K,) index into the LightStrips; slot: (3K,) 0/1/2.
    """

    faces: FaceSet
    strip: np.ndarray
    slot: np.ndarray


def light_structures(strips: LightStrips) -> tuple[FaceSet, Lamps]:
    """Mast-arm structures for the light strips: (static quads, lamps).

    Each approach (edge) gets a pole 1 m outside its rightmost controlled lane and an
    arm over the stop line; one head hangs over each strip (lane, direction group).
    """
    if not len(strips):
        return empty_faces(), Lamps(empty_faces(), np.zeros(0, int), np.zeros(0, int))
    rings, z0, z1, rgb, cls = [], [], [], [], []  # the heads, then per approach a pole and an arm
    lamp_verts, lamp_strip, lamp_slot = [], [], []
    hw, hd = HEAD_WIDTH_M / 2.0, HEAD_DEPTH_M / 2.0
    for i in range(len(strips)):
        c, h, left = strips.stop_xy[i], strips.heading[i], strips.left[i]
        z = strips.z_m[i]
        corners = np.array([c + h * hd + left * hw, c - h * hd + left * hw, c - h * hd - left * hw,
                            c + h * hd - left * hw])
        rings.append(_ccw(corners)), z0.append(z + HEAD_BOTTOM_M), z1.append(z + HEAD_TOP_M)
        rgb.append((30, 30, 30)), cls.append(CameraClass.TRAFFIC_LIGHT)
        face = c - h * (hd + 0.02)
        for slot, lz in enumerate(LAMP_Z_M):
            s = LAMP_SIZE_M / 2.0
            lamp_verts.append([[*(face - left * s), z + lz - s], [*(face + left * s), z + lz - s],
                               [*(face + left * s), z + lz + s], [*(face - left * s), z + lz + s]])
            lamp_strip.append(i), lamp_slot.append(slot)
    for edge in sorted(set(strips.edge_ids)):
        for ring, bottom, top in _mast(strips, [i for i, e in enumerate(strips.edge_ids) if e == edge]):
            rings.append(_ccw(ring)), z0.append(bottom), z1.append(top)
            rgb.append((90, 90, 90)), cls.append(CameraClass.POLE)
    normals = -np.repeat(strips.heading, 3, axis=0)
    normals = np.c_[normals, np.zeros(len(normals))]
    lamps = FaceSet.build(lamp_verts, normals, np.tile(LAMP_OFF, (len(normals), 1)),
                          np.full(len(normals), CameraClass.TRAFFIC_LIGHT))
    return prism_sides(rings, z0, z1, rgb, cls), Lamps(lamps, np.array(lamp_strip), np.array(lamp_slot))


def _mast(strips: LightStrips, idx: list[int]) -> list[tuple[np.ndarray, float, float]]:
    """The pole and the arm of one approach's lights (strips ``idx``): (footprint, z0, z1) each."""
    left = strips.left[idx[0]]
    lateral = [(strips.stop_xy[i] @ left, i) for i in idx]
    right_i, left_i = min(lateral)[1], max(lateral)[1]
    z = float(strips.z_m[right_i])
    base = strips.stop_xy[right_i] - left * (strips.half_width_m[right_i] + POLE_OUT_M)
    h = strips.heading[right_i]
    s = POLE_SIDE_M / 2.0
    pole = np.array([base + h * s + left * s, base - h * s + left * s,
                     base - h * s - left * s, base + h * s - left * s])
    tip = strips.stop_xy[left_i] + left * strips.half_width_m[left_i]
    a = 0.08
    arm = np.array([tip + h * a, base + h * a, base - h * a, tip - h * a])
    return [(pole, z, z + ARM_TOP_M), (arm, z + HEAD_TOP_M, z + ARM_TOP_M)]


_SLOT_CLASS = np.array([CameraClass.RED_LIGHT, CameraClass.YELLOW_LIGHT, CameraClass.GREEN_LIGHT], np.uint8)
_SLOT_RGB = np.array([LAMP_ON[CameraClass(c)] for c in _SLOT_CLASS], np.uint8)


def lamp_faces(lamps: Lamps, strip_cls: np.ndarray) -> FaceSet:
    """The lamps with the lit ones coloured: ``strip_cls`` (K,) BevClass per strip (0 = dark)."""
    f = lamps.faces
    want = _SLOT_CLASS[lamps.slot]
    on = strip_cls[lamps.strip] == want
    cls = np.where(on, want, f.cls).astype(np.uint8)
    rgb = np.where(on[:, None], _SLOT_RGB[lamps.slot], f.rgb).astype(np.uint8)
    return FaceSet(f.verts, f.normal, f.centre, f.radius, rgb, cls, True)


# ---------------------------------------------------------------------------------- actors
_CAR, _PED = int(ActorKind.CAR), int(ActorKind.PEDESTRIAN)  # plain ints for the compiled code
_CAR_CLASS, _PED_CLASS = int(CameraClass.CAR), int(CameraClass.PEDESTRIAN)


@numba.njit(cache=True, nogil=True)
def _actor_boxes(boxes: np.ndarray, colour: np.ndarray, glass: np.ndarray, sun: np.ndarray, ambient: float,
                 f: int, verts: np.ndarray, start: np.ndarray, normal: np.ndarray, centre: np.ndarray,
                 radius: np.ndarray, rgb: np.ndarray, cls: np.ndarray, convex: np.ndarray, bias: np.ndarray) -> int:
    """Write the faces of all actors into the flat face arrays (see :class:`Faces`) from face ``f``
    on: ``boxes`` (N, 10) rows of :attr:`Actors.boxes`, ``colour`` (N, 3) their base colours.
    Returns the face count after them."""
    local = np.empty((4, 2))
    for a in range(len(boxes)):
        x, y, yaw, length, width, z, height = boxes[a, 0], boxes[a, 1], boxes[a, 2], boxes[a, 3], boxes[a, 4], \
            boxes[a, 5], boxes[a, 6]
        kind = int(boxes[a, 9])
        c, s = math.cos(yaw), math.sin(yaw)
        if kind == _PED:
            length, width = max(length, 0.3), max(width, 0.4)
        label = _PED_CLASS if kind == _PED else _CAR_CLASS
        body_top = (0.55 if kind == _CAR else 1.0) * height
        for part in range(2 if kind == _CAR else 1):
            if part == 0:  # the body
                mx, hl, hw, z0, z1 = 0.0, 0.5 * length, 0.5 * width, 0.0, body_top
            else:  # a car's glass cabin
                mx, hl, hw, z0, z1 = -0.1 * length, 0.25 * length, 0.45 * width, body_top, height
            # corners counter-clockwise from the front left, as frames.box_corners
            local[0, 0], local[0, 1], local[1, 0], local[1, 1] = mx + hl, hw, mx - hl, hw
            local[2, 0], local[2, 1], local[3, 0], local[3, 1] = mx - hl, -hw, mx + hl, -hw
            for k in range(5):
                if k < 4:  # side k: corners k, k + 1 from z0 up to z1
                    ax, ay, bx, by = local[k, 0], local[k, 1], local[(k + 1) % 4, 0], local[(k + 1) % 4, 1]
                    quad = ((ax, ay, z0), (bx, by, z0), (bx, by, z1), (ax, ay, z1))
                    ex, ey = bx - ax, by - ay
                    norm = max(math.sqrt(ex * ex + ey * ey), 1e-9)
                    nx, ny, nz = ey / norm, -ex / norm, 0.0
                    base = glass if part == 1 else colour[a]
                else:  # the top
                    quad = ((local[0, 0], local[0, 1], z1), (local[1, 0], local[1, 1], z1),
                            (local[2, 0], local[2, 1], z1), (local[3, 0], local[3, 1], z1))
                    nx, ny, nz = 0.0, 0.0, 1.0
                    base = colour[a]
                mxl = myl = mzl = 0.0
                for i in range(4):
                    mxl += 0.25 * quad[i][0]
                    myl += 0.25 * quad[i][1]
                    mzl += 0.25 * quad[i][2]
                r = 0.0
                for i in range(4):
                    px, py, pz = quad[i]
                    r = max(r, math.sqrt((px - mxl) ** 2 + (py - myl) ** 2 + (pz - mzl) ** 2))
                    v = start[f] + i
                    verts[v, 0], verts[v, 1], verts[v, 2] = px * c - py * s + x, px * s + py * c + y, pz + z
                centre[f, 0], centre[f, 1], centre[f, 2] = mxl * c - myl * s + x, mxl * s + myl * c + y, mzl + z
                radius[f] = r
                wnx, wny = nx * c - ny * s, nx * s + ny * c
                normal[f, 0], normal[f, 1], normal[f, 2] = wnx, wny, nz
                light = ambient + (1.0 - ambient) * min(max(wnx * sun[0] + wny * sun[1] + nz * sun[2], 0.0), 1.0)
                for ch in range(3):
                    rgb[f, ch] = np.uint8(min(max(base[ch] * light, 0.0), 255.0))
                cls[f], convex[f], bias[f] = label, True, 0.0
                start[f + 1] = start[f] + 4
                f += 1
    return f


class ActorFaces:
    """Actor faces for the cameras: cars are a body and a glass cabin, other vehicles one box,
    pedestrians an upright box of at least 0.3 x 0.4 m (classes CAR / PEDESTRIAN), built for all
    actors in one compiled call.  Body colours come from the ids (memoised; results never
    depend on what is cached)."""

    MAX_CACHED = 4096

    def __init__(self):
        self._colours: dict[tuple[str, bool], np.ndarray] = {}

    def _colour(self, actor_id: str, pedestrian: bool) -> np.ndarray:
        key = (actor_id, pedestrian)
        rgb = self._colours.get(key)
        if rgb is None:
            if len(self._colours) >= self.MAX_CACHED:
                self._colours.clear()
            rgb = self._colours[key] = id_colour(actor_id, CLOTHES if pedestrian else CAR_COLOURS)
        return rgb

    @staticmethod
    def count(actors: Actors) -> int:
        """How many faces :meth:`write` adds for ``actors``."""
        return sum(10 if b[9] == _CAR else 5 for b in actors.boxes)

    def write(self, actors: Actors, out: "Faces", first: int) -> int:
        """Write the faces of ``actors`` into ``out`` from face ``first`` on (``out.start[first]``
        set, room for :meth:`count` more faces); returns the face count after them."""
        if not len(actors):
            return first
        boxes = np.array(actors.boxes, dtype=np.float64)
        colour = np.array([self._colour(i, b[9] == _PED) for i, b in zip(actors.ids, actors.boxes)])
        return _actor_boxes(boxes, colour, _GLASS, SUN_DIR, AMBIENT, first, out.verts, out.start, out.normal,
                            out.centre, out.radius, out.rgb, out.cls, out.convex, out.bias)


_GLASS = np.array(GLASS, dtype=np.float64)


# ---------------------------------------------------------------------------------- per frame
@dataclass(frozen=True, eq=False)
class Faces:
    """Faces as one flat list, the compiled kernels' input: face j has the vertices
    ``verts[start[j]:start[j + 1]]`` (world, m) and ``normal``, ``centre``, ``radius`` (bounding
    sphere), ``rgb`` (uint8), ``cls``, ``convex`` and ``bias`` (m added to its sort distance)."""

    verts: np.ndarray  # (V, 3)
    start: np.ndarray  # (F + 1,) int64
    normal: np.ndarray  # (F, 3)
    centre: np.ndarray  # (F, 3)
    radius: np.ndarray  # (F,)
    rgb: np.ndarray  # (F, 3) uint8
    cls: np.ndarray  # (F,) uint8
    convex: np.ndarray  # (F,) bool
    bias: np.ndarray  # (F,)

    def __len__(self) -> int:
        return len(self.radius)

    @classmethod
    def of(cls, sets: list[tuple[FaceSet, float]], spare_faces: int = 0) -> "Faces":
        """Face sets (each with its sort bias) as one list, in the order given, with room for
        ``spare_faces`` more quads after them (their entries unset)."""
        sets = [(fs, b) for fs, b in sets if len(fs)]
        n, v = sum(len(fs) for fs, _ in sets), sum(fs.verts.shape[0] * fs.verts.shape[1] for fs, _ in sets)
        out = cls(np.empty((v + 4 * spare_faces, 3)), np.zeros(n + spare_faces + 1, np.int64),
                  np.empty((n + spare_faces, 3)), np.empty((n + spare_faces, 3)), np.empty(n + spare_faces),
                  np.empty((n + spare_faces, 3), np.uint8), np.empty(n + spare_faces, np.uint8),
                  np.empty(n + spare_faces, bool), np.empty(n + spare_faces))
        f = 0
        for fs, b in sets:
            k, g = fs.verts.shape[1], f + len(fs)
            out.verts[out.start[f]:out.start[f] + len(fs) * k] = fs.verts.reshape(-1, 3)
            out.start[f + 1:g + 1] = out.start[f] + k * np.arange(1, len(fs) + 1)
            for name in ("normal", "centre", "radius", "rgb", "cls"):
                getattr(out, name)[f:g] = getattr(fs, name)
            out.convex[f:g], out.bias[f:g] = fs.convex, b
            f = g
        return out

    def head(self, n: int) -> "Faces":
        """The first ``n`` faces (views)."""
        return Faces(self.verts[:self.start[n]], self.start[:n + 1], self.normal[:n], self.centre[:n],
                     self.radius[:n], self.rgb[:n], self.cls[:n], self.convex[:n], self.bias[:n])


class FaceBuffer:
    """The renderer's face list, reused from frame to frame: the static faces and the lamps
    (copied in when other face sets are given, or the actors outgrow the spare room), then
    each frame's actor boxes, written in place.  What a frame gets back is overwritten by the
    next frame's call.  ``grid`` buckets the static faces for the cull."""

    def __init__(self):
        self._static: tuple | None = None  # (quads, caps, lamps) the buffer holds
        self._faces: Faces | None = None
        self._n = 0  # static faces, lamps last
        self.grid: FaceGrid | None = None

    def frame(self, quads: FaceSet, caps: FaceSet, lamps: FaceSet, lit: FaceSet, lamp_bias: float, actors: Actors,
              builder: ActorFaces) -> Faces:
        """This frame's faces: ``quads``, ``caps``, the ``lamps`` coloured as ``lit`` (the same faces,
        lit this frame), then the actors."""
        extra = builder.count(actors)
        held = self._static
        if held is None or held[0] is not quads or held[1] is not caps or held[2] is not lamps \
                or len(self._faces) < self._n + extra:
            spare = max(2 * extra, 256)
            self._faces = Faces.of([(quads, 0.0), (caps, 0.0), (lamps, lamp_bias)], spare_faces=spare)
            self._static, self._n = (quads, caps, lamps), len(self._faces) - spare
            self.grid = FaceGrid.build(self._faces.centre[:self._n], self._faces.radius[:self._n])
        faces, n = self._faces, self._n
        faces.rgb[n - len(lit):n], faces.cls[n - len(lit):n] = lit.rgb, lit.cls
        return faces.head(builder.write(actors, faces, n))
