"""The cameras' cull: the grid of static faces keeps the faces, order and colours of a test of every face."""

from __future__ import annotations

import numpy as np
import pytest

from ctxdrive_sumo.sensors.cull import FaceGrid, cull_and_sort

HAZE = np.array([200.0, 210.0, 222.0])


def _faces(n: int, seed: int = 3):
    """n faces scattered over 600 m x 400 m (world frame), radii 0.2..20 m, random normals and colours;
    some share a centre, so ties in the painter's sort occur."""
    rng = np.random.default_rng(seed)
    centre = np.c_[rng.uniform(-300.0, 300.0, (n, 2)), rng.uniform(0.0, 20.0, n)]
    centre[n // 2:n // 2 + 20] = centre[0]  # equal distances: the stable order must hold
    normal = rng.normal(size=(n, 3))
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    radius = rng.uniform(0.2, 20.0, n)
    bias = np.where(rng.random(n) < 0.05, -0.5, 0.0)
    rgb = rng.integers(0, 256, (n, 3)).astype(np.uint8)
    return centre, radius, normal, bias, rgb


@pytest.mark.parametrize("pos", [(0.0, 0.0, 2.0), (250.0, -180.0, 5.0), (-299.0, 199.0, 1.0), (900.0, 0.0, 2.0)])
def test_grid_cull_equals_the_cull_of_every_face(pos):
    centre, radius, normal, bias, rgb = _faces(4000)
    n_static = 3500  # the rest stand for the actors: tested whatever the grid holds
    grid = FaceGrid.build(centre[:n_static], radius[:n_static])
    one_cell = FaceGrid.build(centre[:n_static], radius[:n_static], cell_m=1e9)  # every static face tested
    assert grid.n_x * grid.n_y > 100 and one_cell.n_x * one_cell.n_y == 1
    pos = np.array(pos)
    order, rgba, plane_d = cull_and_sort(grid, centre, radius, normal, bias, rgb, pos, 100.0, 60.0, HAZE)
    ref_order, ref_rgba, ref_plane_d = cull_and_sort(one_cell, centre, radius, normal, bias, rgb, pos, 100.0, 60.0,
                                                     HAZE)
    assert np.array_equal(order, ref_order)
    assert np.array_equal(rgba[order], ref_rgba[order]) and np.array_equal(plane_d[order], ref_plane_d[order])
    d = np.linalg.norm(centre - pos, axis=1)
    facing = np.einsum("ij,ij->i", normal, centre - pos) < 0
    assert set(order.tolist()) == set(np.flatnonzero(facing & (d - radius < 100.0)).tolist())
    assert np.all(np.diff(-(d[order] + bias[order])) >= 0)  # far to near
