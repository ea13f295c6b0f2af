"""The cameras' compiled painter on hand-made faces: coverage, thin faces, holes, order, depth.

The camera frame is the world frame here (rotation identity, centre at the origin): it
looks along +z with x right and y down, so a face at z = 10 projects by u = f x / 10 + cx.
"""

from __future__ import annotations

import numpy as np
import pytest

from ctxdrive_sumo.sensors.polyfill import fill_convex_centres, paint_faces

F, C, H, W = 100.0, 32.0, 64, 64  # focal, principal point (both axes), image size


def paint(faces: list[tuple[list, bool, int]], rgb_img: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Paint faces (vertices (K, 3), convex, class) in the order given; (class image, depth image),
    and ``rgb_img`` ((H, W) uint32 pixel words) too when given."""
    verts = np.concatenate([np.asarray(v, dtype=np.float64) for v, _, _ in faces])
    start = np.r_[0, np.cumsum([len(v) for v, _, _ in faces])].astype(np.int64)
    centre = np.array([np.mean(v, axis=0) for v, _, _ in faces])
    radius = np.array([np.max(np.linalg.norm(np.asarray(v) - c, axis=1)) for (v, _, _), c in zip(faces, centre)])
    normal = np.tile([0.0, 0.0, -1.0], (len(faces), 1))  # facing the camera
    plane_d = np.einsum("ij,ij->i", normal, centre)
    frustum = np.array([[F, 0.0, C + 0.5], [-F, 0.0, W - 0.5 - C], [0.0, F, C + 0.5], [0.0, -F, H - 0.5 - C]])
    frustum /= np.linalg.norm(frustum, axis=1, keepdims=True)
    cls_img, depth = np.zeros((H, W), np.uint8), np.full((H, W), 1000.0, np.float32)
    paint_faces(verts, start, np.array([c for _, c, _ in faces]), np.arange(len(faces), dtype=np.int64),
                np.zeros(len(faces), np.uint32), np.array([k for _, _, k in faces], np.uint8), normal, plane_d,
                centre, radius, frustum, np.eye(3), np.zeros(3), F, C, C, 0.1, 1000.0,
                np.zeros((1, 1), np.uint32) if rgb_img is None else rgb_img, cls_img, depth, rgb_img is not None,
                True, True)
    return cls_img, depth


def rect(x0: float, x1: float, y0: float, y1: float, z: float = 10.0) -> list:
    return [[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]]


def test_a_square_covers_the_rows_and_columns_of_its_rounded_corners_at_its_depth():
    cls_img, depth = paint([(rect(-1.0, 1.0, -1.0, 1.0), True, 5)])  # projects to [22, 42] x [22, 42]
    expected = np.zeros((H, W), bool)
    expected[22:43, 22:43] = True
    assert np.array_equal(cls_img == 5, expected)
    assert np.allclose(depth[expected], 10.0) and np.all(depth[~expected] == 1000.0)


def test_a_face_thinner_than_a_pixel_leaves_one_pixel_per_row():
    cls_img, _ = paint([(rect(0.101, 0.121, -1.0, 1.0), True, 10)])  # 0.2 px wide at u = 33.1 .. 33.3
    rows = cls_img == 10
    assert np.array_equal(rows.sum(axis=1)[22:43], np.ones(21)) and rows[:22].sum() == rows[43:].sum() == 0
    assert np.all(rows[22:43, 33])


def test_a_non_convex_top_leaves_its_notch_empty():
    ell = [[-1.0, -1.0, 10.0], [0.0, -1.0, 10.0], [0.0, 0.0, 10.0], [1.0, 0.0, 10.0], [1.0, 1.0, 10.0],
           [-1.0, 1.0, 10.0]]  # a square without its upper-right quarter (image y grows downwards)
    cls_img, _ = paint([(ell, False, 9)])
    assert cls_img[25, 25] == 9 and cls_img[38, 38] == 9 and cls_img[38, 25] == 9
    assert cls_img[25, 38] == 0  # the notch


def test_later_faces_are_painted_over_earlier_ones():
    cls_img, depth = paint([(rect(-1.0, 1.0, -1.0, 1.0, 20.0), True, 9), (rect(-1.0, 1.0, -1.0, 1.0), True, 5)])
    assert cls_img[32, 32] == 5 and np.isclose(depth[32, 32], 10.0)  # the near square over the far one
    assert np.all(cls_img[22:43, 22:43] == 5)


def test_requested_images_of_different_sizes_are_refused():
    with pytest.raises(ValueError, match="differ in size"):
        paint([(rect(-1.0, 1.0, -1.0, 1.0), True, 5)], rgb_img=np.zeros((1, 1), np.uint32))
    cls_img, _ = paint([(rect(-1.0, 1.0, -1.0, 1.0), True, 5)], rgb_img=np.zeros((H, W), np.uint32))
    assert cls_img[32, 32] == 5  # the same size: painted


def test_bev_boxes_fill_the_pixels_whose_centres_they_contain():
    image = np.zeros((16, 16), np.uint8)
    box = np.array([[[2.5, 2.5], [6.5, 2.5], [6.5, 4.5], [2.5, 4.5]]])  # 4 x 2 px, corners between centres
    fill_convex_centres(image, box, np.array([5], np.uint8))
    filled = np.argwhere(image == 5)
    assert len(filled) == 4 * 2  # its area in pixels
    assert filled.min(0).tolist() == [3, 3] and filled.max(0).tolist() == [4, 6]  # (row, column)
