"""The cameras' painter: clip, project and fill every visible face of one camera in one compiled call.

OpenCV fills one polygon per call, and a town frame has ~500 faces per three cameras:
the call overhead, not the pixels, would be most of the cost.  This kernel (numba, compiled
once and cached on disk) takes the faces already sorted far to near and, per face:

1. moves its vertices into the camera frame and clips them to ``z >= near``
   (Sutherland-Hodgman against one plane, so nothing behind the camera is mirrored);
2. projects them with the pinhole model and drops faces outside the image;
3. fills it scanline by scanline into the requested images (RGBA as one 32-bit word per
   pixel, class, depth).

Coverage rule (close to OpenCV's ``fillConvexPoly``): the rows from ``round(y_min)``
to ``round(y_max)``, each from ``round(x_left)`` to ``round(x_right)`` of the polygon
at that row (rows past the polygon's ends take its end row), so a face thinner than
a pixel still leaves a one-pixel trace instead of vanishing.  Convex faces take the
two outermost edge crossings of a row; non-convex ones (obstacle tops) fill between
pairs of crossings (even-odd, half-open rows).  Depth is exact per pixel for planar
faces: along the ray (xn, yn, 1), z = d / (n . (xn, yn, 1)).
"""

from __future__ import annotations

import math

import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def clip_near_into(poly: np.ndarray, count: int, near: float, out: np.ndarray) -> int:
    """Clip the polygon ``poly[:count]`` (camera frame, (K, 3)) to z >= near into ``out``; returns
    the new vertex count (0 when all of it is behind)."""
    n = 0
    for i in range(count):
        i1 = (i + 1) % count
        a_in, b_in = poly[i, 2] >= near, poly[i1, 2] >= near
        if a_in:
            out[n, 0], out[n, 1], out[n, 2] = poly[i, 0], poly[i, 1], poly[i, 2]
            n += 1
        if a_in != b_in:
            t = (near - poly[i, 2]) / (poly[i1, 2] - poly[i, 2])
            for r in range(3):
                out[n, r] = poly[i, r] + t * (poly[i1, r] - poly[i, r])
            n += 1
    return n


@numba.njit(cache=True, nogil=True)
def _round(v: float) -> int:
    return int(math.floor(v + 0.5))


@numba.njit(cache=True, nogil=True)
def _span(uv: np.ndarray, n: int, ys: float, convex: bool, xs: np.ndarray) -> int:
    """Crossings of the polygon ``uv[:n]`` with the row ``ys`` into ``xs`` (sorted); their count."""
    m = 0
    if convex:  # the two outermost crossings, edges taken as closed (a row through a vertex counts)
        lo, hi = np.inf, -np.inf
        for i in range(n):
            ax, ay, bx, by = uv[i, 0], uv[i, 1], uv[(i + 1) % n, 0], uv[(i + 1) % n, 1]
            if ay == by:
                if ay == ys:
                    lo, hi = min(lo, ax, bx), max(hi, ax, bx)
            elif min(ay, by) <= ys <= max(ay, by):
                x = ax + (ys - ay) / (by - ay) * (bx - ax)
                lo, hi = min(lo, x), max(hi, x)
        if lo <= hi:
            xs[0], xs[1] = lo, hi
            m = 2
        return m
    for i in range(n):  # even-odd: half-open edges, every crossing, sorted
        ax, ay, bx, by = uv[i, 0], uv[i, 1], uv[(i + 1) % n, 0], uv[(i + 1) % n, 1]
        if (ay <= ys) != (by <= ys):
            x = ax + (ys - ay) / (by - ay) * (bx - ax)
            j = m
            while j > 0 and xs[j - 1] > x:
                xs[j] = xs[j - 1]
                j -= 1
            xs[j] = x
            m += 1
    return m


@numba.njit(cache=True, nogil=True)
def paint_faces(verts: np.ndarray, start: np.ndarray, convex: np.ndarray, order: np.ndarray,
                colour: np.ndarray, cls: np.ndarray, normal: np.ndarray, plane_d: np.ndarray,
                centre: np.ndarray, radius: np.ndarray, frustum: np.ndarray, rot: np.ndarray, pos: np.ndarray,
                focal: float, cx: float, cy: float, near: float, max_depth: float, rgb_img: np.ndarray,
                cls_img: np.ndarray, depth_img: np.ndarray, want_rgb: bool, want_cls: bool,
                want_depth: bool) -> None:
    """Paint the faces ``order`` (far to near) into one camera's images.

    Faces: vertices ``verts[start[j]:start[j + 1]]`` (world, (V, 3)), ``convex[j]``,
    ``colour[j]`` uint32 (the pixel word written to ``rgb_img``, (H, W) uint32: e.g. an RGBA
    image viewed as words), ``cls[j]``, world ``normal[j]`` and plane offset ``plane_d[j]``
    (n . (X - pos)), bounding sphere ``centre[j]``, ``radius[j]``.  Camera: unit inward
    normals of its 4 side planes ``frustum`` (camera frame), ``rot`` cam-from-world, centre ``pos``, pinhole
    (``focal``, ``cx``, ``cy``).  Only the ``want_*`` images are written (the others may be any
    arrays of their type); the wanted ones must have one size (ValueError otherwise: the
    compiled code does not check its indices).
    """
    h, w = -1, -1
    for wanted, shape in ((want_rgb, rgb_img.shape), (want_cls, cls_img.shape), (want_depth, depth_img.shape)):
        if wanted:
            if h >= 0 and (shape[0] != h or shape[1] != w):
                raise ValueError("paint_faces: the requested images differ in size")
            h, w = shape[0], shape[1]
    if h < 0:
        return
    nx = ny = nz = 0.0
    k_max = 0
    for j in order:  # the faces painted: the list may hold a whole town
        k_max = max(k_max, start[j + 1] - start[j])
    cam = np.empty((k_max, 3))
    clipped = np.empty((2 * k_max + 2, 3))
    uv = np.empty((2 * k_max + 2, 2))
    xs = np.empty(2 * k_max + 2)
    lo, hi = np.empty(h), np.empty(h)  # per row: the span of the convex face being filled
    words = rgb_img.reshape(-1)  # flat; with unsigned offsets the span fill compiles to plain stores
    for j in order:
        sx, sy, sz = centre[j, 0] - pos[0], centre[j, 1] - pos[1], centre[j, 2] - pos[2]
        cz = rot[2, 0] * sx + rot[2, 1] * sy + rot[2, 2] * sz
        if cz + radius[j] < near:
            continue
        cxc = rot[0, 0] * sx + rot[0, 1] * sy + rot[0, 2] * sz
        cyc = rot[1, 0] * sx + rot[1, 1] * sy + rot[1, 2] * sz
        out = False
        for p in range(4):  # the bounding sphere wholly outside a side plane
            out |= frustum[p, 0] * cxc + frustum[p, 1] * cyc + frustum[p, 2] * cz < -radius[j]
        if out:
            continue
        k = start[j + 1] - start[j]
        for i in range(k):
            v = start[j] + i
            dx, dy, dz = verts[v, 0] - pos[0], verts[v, 1] - pos[1], verts[v, 2] - pos[2]
            for r in range(3):
                cam[i, r] = rot[r, 0] * dx + rot[r, 1] * dy + rot[r, 2] * dz
        n = clip_near_into(cam, k, near, clipped)
        if n < 2:
            continue
        x0, x1, y0, y1 = np.inf, -np.inf, np.inf, -np.inf
        for i in range(n):
            u = focal * clipped[i, 0] / clipped[i, 2] + cx
            v = focal * clipped[i, 1] / clipped[i, 2] + cy
            uv[i, 0], uv[i, 1] = u, v
            x0, x1, y0, y1 = min(x0, u), max(x1, u), min(y0, v), max(y1, v)
        if x1 < -0.5 or y1 < -0.5 or x0 >= w - 0.5 or y0 >= h - 0.5:
            continue
        row0, row1 = max(_round(y0), 0), min(_round(y1), h - 1)
        is_convex = convex[j]
        if is_convex:  # walk the edges once, then fill the rows
            for y in range(row0, row1 + 1):
                lo[y], hi[y] = np.inf, -np.inf
            for i in range(n):
                i1 = i + 1 if i + 1 < n else 0
                ax, ay, bx, by = uv[i, 0], uv[i, 1], uv[i1, 0], uv[i1, 1]
                if ay == by:
                    continue
                slope = (bx - ax) / (by - ay)
                for y in range(max(int(math.ceil(min(ay, by))), row0), min(int(math.floor(max(ay, by))), row1) + 1):
                    x = ax + (y - ay) * slope
                    lo[y], hi[y] = min(lo[y], x), max(hi[y], x)
            for y in (row0, row1):  # end rows past the face's top or bottom sample the face there
                if (y < y0 or y > y1 or y0 == y1) and _span(uv, n, min(max(float(y), y0), y1), True, xs) == 2:
                    lo[y], hi[y] = min(lo[y], xs[0]), max(hi[y], xs[1])
        if want_depth:  # the face plane in the camera frame: n_c . X = d
            nx = rot[0, 0] * normal[j, 0] + rot[0, 1] * normal[j, 1] + rot[0, 2] * normal[j, 2]
            ny = rot[1, 0] * normal[j, 0] + rot[1, 1] * normal[j, 1] + rot[1, 2] * normal[j, 2]
            nz = rot[2, 0] * normal[j, 0] + rot[2, 1] * normal[j, 1] + rot[2, 2] * normal[j, 2]
        for y in range(row0, row1 + 1):
            if is_convex:
                m = 2
                xs[0], xs[1] = lo[y], hi[y]
            else:
                m = _span(uv, n, float(y), False, xs)
            for p in range(0, m - 1, 2):
                if not xs[p] <= xs[p + 1]:
                    continue
                a, b = max(_round(xs[p]), 0), min(_round(xs[p + 1]), w - 1)
                if want_rgb and a <= b:
                    word, o = colour[j], np.uint64(y) * np.uint64(w) + np.uint64(a)
                    for i in range(np.uint64(b - a + 1)):
                        words[o + i] = word
                if want_cls:
                    c = cls[j]
                    for x in range(a, b + 1):
                        cls_img[y, x] = c
                if want_depth:
                    base = ny * (y - cy) / focal + nz
                    for x in range(a, b + 1):
                        den = nx * (x - cx) / focal + base
                        z = plane_d[j] / den if abs(den) > 1e-12 else max_depth
                        depth_img[y, x] = min(max(z, near), max_depth)


@numba.njit(cache=True, nogil=True)
def fill_convex_centres(image: np.ndarray, polys: np.ndarray, values: np.ndarray) -> None:
    """Fill convex polygons ``polys`` (K, M, 2) (pixel coordinates, integers at pixel centres) with
    ``values`` (K,), in order, into ``image`` (H, W): a pixel is filled when its centre lies inside
    (closed edges), so a polygon's area in pixels matches its area in the plane."""
    h, w = image.shape
    xs = np.empty(2)
    for j in range(len(polys)):
        p, n = polys[j], polys.shape[1]
        y0, y1 = np.inf, -np.inf
        for i in range(n):
            y0, y1 = min(y0, p[i, 1]), max(y1, p[i, 1])
        for y in range(max(int(math.ceil(y0)), 0), min(int(math.floor(y1)), h - 1) + 1):
            if _span(p, n, float(y), True, xs) == 2:
                for x in range(max(int(math.ceil(xs[0])), 0), min(int(math.floor(xs[1])), w - 1) + 1):
                    image[y, x] = values[j]
