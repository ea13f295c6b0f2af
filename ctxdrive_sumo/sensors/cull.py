"""Per camera position: which faces a camera may see, in painter's order, with their haze.

A town's face list holds some 20,000 static faces (town05), of which a camera at one point
keeps a few hundred.  :class:`FaceGrid` buckets the static faces by the world-frame cell
of their centre once per face list, so :func:`cull_and_sort` tests only the faces of the
cells within reach (and every face after the static ones: the actors), in ascending face
order: the faces it keeps and their order are those of a test of every face.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

GRID_CELL_M = 32.0


@dataclass(frozen=True, eq=False)
class FaceGrid:
    """The first ``n_faces`` faces of a face list bucketed by the cell of their centre.

    Cell (ix, iy) covers world x in [x0 + ix cell_m, x0 + (ix + 1) cell_m) and likewise y;
    its faces are ``faces[start[c]:start[c + 1]]`` (ascending) with c = iy * n_x + ix.
    ``max_radius_m``: the largest bounding-sphere radius among them.
    """

    n_faces: int
    x0: float
    y0: float
    cell_m: float
    n_x: int
    n_y: int
    start: np.ndarray  # (n_x n_y + 1,) int64
    faces: np.ndarray  # (n_faces,) int64
    max_radius_m: float

    @classmethod
    def build(cls, centre: np.ndarray, radius: np.ndarray, cell_m: float = GRID_CELL_M) -> FaceGrid:
        """The grid of faces with centres ``centre`` (N, >= 2) world frame, radii ``radius`` (N,)."""
        n = len(radius)
        if not n:
            return cls(0, 0.0, 0.0, cell_m, 1, 1, np.zeros(2, np.int64), np.zeros(0, np.int64), 0.0)
        x0, y0 = float(centre[:, 0].min()), float(centre[:, 1].min())
        ix = np.floor((centre[:, 0] - x0) / cell_m).astype(np.int64)
        iy = np.floor((centre[:, 1] - y0) / cell_m).astype(np.int64)
        n_x, n_y = int(ix.max()) + 1, int(iy.max()) + 1
        cell = iy * n_x + ix
        faces = np.argsort(cell, kind="stable").astype(np.int64)  # ascending within each cell
        start = np.searchsorted(cell[faces], np.arange(n_x * n_y + 1)).astype(np.int64)
        return cls(n, x0, y0, cell_m, n_x, n_y, start, faces, float(radius.max()))


def cull_and_sort(grid: FaceGrid, centre: np.ndarray, radius: np.ndarray, normal: np.ndarray, bias: np.ndarray,
                  rgb: np.ndarray, pos: np.ndarray, far: float, fog_start: float, haze: np.ndarray):
    """The faces a camera at ``pos`` may see, in painter's order, with their colours in the haze.

    Keeps the faces whose bounding sphere reaches within ``far`` of ``pos`` and that face it;
    returns (their indices sorted far to near by the distance of their centre plus ``bias``,
    stable; (F, 4) uint8 RGBA colours faded towards ``haze`` from ``fog_start`` to ``far``, alpha
    255; (F,) plane offsets n . (centre - pos)).  Entries of culled faces are left unset.
    ``grid``: the static faces (the first ``grid.n_faces``) of the face list.
    """
    return _cull_and_sort(grid.start, grid.faces, grid.n_faces, grid.x0, grid.y0, grid.cell_m, grid.n_x, grid.n_y,
                          grid.max_radius_m, centre, radius, normal, bias, rgb, pos, far, fog_start, haze)


@numba.njit(cache=True, nogil=True)
def _candidates(start, faces, n_grid: int, x0: float, y0: float, cell_m: float, n_x: int, n_y: int, reach: float,
                n_face: int, pos: np.ndarray) -> np.ndarray:
    """(n_face,) bool: the static faces in the cells within ``reach`` of ``pos`` on both axes (one
    cell to spare against rounding), and every face from ``n_grid`` on."""
    mark = np.zeros(n_face, np.bool_)
    ix0 = max(math.floor((pos[0] - reach - x0) / cell_m) - 1, 0)
    ix1 = min(math.floor((pos[0] + reach - x0) / cell_m) + 1, n_x - 1)
    iy0 = max(math.floor((pos[1] - reach - y0) / cell_m) - 1, 0)
    iy1 = min(math.floor((pos[1] + reach - y0) / cell_m) + 1, n_y - 1)
    for iy in range(iy0, iy1 + 1):
        for ix in range(ix0, ix1 + 1):
            c = iy * n_x + ix
            for t in range(start[c], start[c + 1]):
                mark[faces[t]] = True
    mark[n_grid:] = True
    return mark


@numba.njit(cache=True, nogil=True)
def _cull_and_sort(start, faces, n_grid: int, x0: float, y0: float, cell_m: float, n_x: int, n_y: int,
                   max_radius: float, centre: np.ndarray, radius: np.ndarray, normal: np.ndarray, bias: np.ndarray,
                   rgb: np.ndarray, pos: np.ndarray, far: float, fog_start: float, haze: np.ndarray):
    n_face = len(radius)
    # a face within reach passes |d| <= far + radius + 1 on both axes, so its centre lies in a marked cell
    mark = _candidates(start, faces, n_grid, x0, y0, cell_m, n_x, n_y, far + max_radius + 1.0, n_face, pos)
    idx = np.empty(n_face, np.int64)
    key = np.empty(n_face)
    out_rgb = np.empty((n_face, 4), np.uint8)
    plane_d = np.empty(n_face)
    n = 0
    for j in range(n_face):
        if not mark[j]:
            continue
        dx, dy, dz = centre[j, 0] - pos[0], centre[j, 1] - pos[1], centre[j, 2] - pos[2]
        if abs(dx) > far + radius[j] + 1.0 or abs(dy) > far + radius[j] + 1.0:  # far on one axis: cheap early out
            continue
        facing = normal[j, 0] * dx + normal[j, 1] * dy + normal[j, 2] * dz
        if not facing < 0:
            continue
        dist = math.sqrt(dx * dx + dy * dy + dz * dz)
        if dist - radius[j] < far:
            idx[n], key[n] = j, -(dist + bias[j])
            n += 1
            fog = min(max((dist - fog_start) / (far - fog_start), 0.0), 1.0)
            for c in range(3):
                out_rgb[j, c] = np.uint8(rgb[j, c] * (1.0 - fog) + haze[c] * fog)
            out_rgb[j, 3] = 255
            plane_d[j] = facing
    return idx[:n][np.argsort(key[:n], kind="mergesort")], out_rgb, plane_d
