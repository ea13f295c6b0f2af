"""Small pure geometry helpers: polyline offsets, arc-length cuts, dashes.

All 2-D inputs are (N, 2) float arrays in one metric frame (the world frame when
called from the rasteriser); nothing here knows about images.
"""

from __future__ import annotations

import numpy as np

_MITER_MIN_COS = 0.25  # joints sharper than ~75 deg are bevelled to 4x the offset at most


def dedupe(xy: np.ndarray, eps_m: float = 1e-6) -> np.ndarray:
    """Drop consecutive duplicate points of a polyline (N, 2) -> (M, 2)."""
    xy = np.asarray(xy, dtype=np.float64)[:, :2]
    if len(xy) < 2:
        return xy
    keep = np.concatenate([[True], np.hypot(*np.diff(xy, axis=0).T) > eps_m])
    return xy[keep]


def offset_polyline(xy: np.ndarray, offset_m: float) -> np.ndarray:
    """The polyline (N, 2) shifted sideways by ``offset_m`` (positive = to its left), miter joins."""
    xy = dedupe(xy)
    if len(xy) < 2:
        return xy.copy()
    seg = np.diff(xy, axis=0)
    seg /= np.hypot(seg[:, 0], seg[:, 1])[:, None]
    normals = np.stack([-seg[:, 1], seg[:, 0]], axis=1)  # (N-1, 2) left normals
    vert = np.empty_like(xy)
    vert[0], vert[-1] = normals[0], normals[-1]
    if len(xy) > 2:
        mid = normals[:-1] + normals[1:]
        norm = np.hypot(mid[:, 0], mid[:, 1])
        mid = np.where(norm[:, None] > 1e-9, mid / np.maximum(norm, 1e-9)[:, None], normals[1:])
        cos = np.maximum(np.einsum("ij,ij->i", mid, normals[1:]), _MITER_MIN_COS)
        vert[1:-1] = mid / cos[:, None]
    return xy + offset_m * vert


def strip_polygon(xy: np.ndarray, width_m: float) -> np.ndarray:
    """Outline (2N, 2) of a band of ``width_m`` centred on the polyline, flat ends."""
    left = offset_polyline(xy, width_m / 2.0)
    right = offset_polyline(xy, -width_m / 2.0)
    return np.concatenate([left, right[::-1]])


def arc_lengths(xy: np.ndarray) -> np.ndarray:
    """Cumulative 2-D arc length (N,) of a polyline, starting at 0."""
    xy = np.asarray(xy, dtype=np.float64)
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy[:, :2], axis=0).T))])


def cut_polyline(xy: np.ndarray, s0_m: float, s1_m: float) -> np.ndarray:
    """The piece of a polyline between arc lengths s0 < s1 (clamped to the line), (M, 2)."""
    xy = dedupe(xy)
    cum = arc_lengths(xy)
    s0, s1 = max(0.0, s0_m), min(cum[-1], s1_m)
    if s1 <= s0:
        return np.zeros((0, 2))
    inner = (cum > s0) & (cum < s1)
    p0 = np.array([np.interp(s0, cum, xy[:, 0]), np.interp(s0, cum, xy[:, 1])])
    p1 = np.array([np.interp(s1, cum, xy[:, 0]), np.interp(s1, cum, xy[:, 1])])
    return np.vstack([p0, xy[inner], p1])


def dash_pieces(xy: np.ndarray, dash_m: float, gap_m: float) -> list[np.ndarray]:
    """The dashes of a dashed line along the polyline: dash, gap, dash, ... from its start."""
    total = arc_lengths(dedupe(xy))[-1]
    pieces = []
    s = 0.0
    while s < total - 1e-6:
        piece = cut_polyline(xy, s, s + dash_m)
        if len(piece) >= 2:
            pieces.append(piece)
        s += dash_m + gap_m
    return pieces


def end_frame(xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(end point, unit direction of the last segment, unit left normal) of a polyline."""
    xy = dedupe(xy)
    d = xy[-1] - xy[-2]
    d = d / np.hypot(*d)
    return xy[-1].copy(), d, np.array([-d[1], d[0]])
