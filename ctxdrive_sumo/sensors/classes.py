"""Semantic classes and palettes of the sensors.

:class:`BevClass` is the paper's Table 1 (the BEV semantic map).  The camera
semantic image uses :class:`CameraClass`, which keeps ids 0-8 of the BEV and adds
the classes only a perspective camera sees (buildings, poles, vegetation, sky,
walls, traffic-light housings).  Palettes follow the CARLA semantic palette where
CARLA has the class.
"""

from __future__ import annotations

from enum import IntEnum

import numpy as np


class BevClass(IntEnum):
    """BEV semantic classes (paper, Table 1)."""

    UNLABELED = 0
    PEDESTRIAN = 1
    ROAD_LINE = 2
    ROAD = 3
    SIDEWALK = 4
    CAR = 5  # every vehicle: cars, trucks, buses, motorcycles, bicycles
    RED_LIGHT = 6
    YELLOW_LIGHT = 7
    GREEN_LIGHT = 8


class CameraClass(IntEnum):
    """Classes of the camera semantic image: the BEV ids 0-8 plus camera-only ids.

    RED/YELLOW/GREEN_LIGHT label a *lit* lamp of a traffic-light head; the head's
    housing and its unlit lamps are TRAFFIC_LIGHT.  Ground that is neither road nor
    sidewalk is UNLABELED, as in the BEV.
    """

    UNLABELED = 0
    PEDESTRIAN = 1
    ROAD_LINE = 2
    ROAD = 3
    SIDEWALK = 4
    CAR = 5
    RED_LIGHT = 6
    YELLOW_LIGHT = 7
    GREEN_LIGHT = 8
    BUILDING = 9
    POLE = 10  # poles, traffic-light poles and mast arms
    VEGETATION = 11
    SKY = 12
    WALL = 13  # walls, guardrails
    TRAFFIC_LIGHT = 14  # housing and unlit lamps


NUM_BEV_CLASSES = len(BevClass)
NUM_CAMERA_CLASSES = len(CameraClass)

#: (9, 3) uint8 RGB colour of each BevClass (CARLA semantic palette; lights in their colour).
BEV_PALETTE = np.array([
    (0, 0, 0),  # unlabeled
    (220, 20, 60),  # pedestrian
    (157, 234, 50),  # road line
    (128, 64, 128),  # road
    (244, 35, 232),  # sidewalk
    (0, 0, 142),  # car
    (255, 0, 0),  # red light
    (255, 255, 0),  # yellow light
    (0, 255, 0),  # green light
], dtype=np.uint8)

#: (15, 3) uint8 RGB colour of each CameraClass.
CAMERA_PALETTE = np.concatenate([BEV_PALETTE, np.array([
    (70, 70, 70),  # building
    (153, 153, 153),  # pole
    (107, 142, 35),  # vegetation
    (70, 130, 180),  # sky
    (102, 102, 156),  # wall
    (250, 170, 30),  # traffic light housing
], dtype=np.uint8)])


def one_hot(class_map: np.ndarray, num_classes: int = NUM_BEV_CLASSES) -> np.ndarray:
    """(H, W) integer class map -> (C, H, W) uint8 one-hot planes (plane c is 1 where class == c)."""
    if class_map.ndim != 2:
        raise ValueError(f"class map must be (H, W), got shape {class_map.shape}")
    if class_map.size and int(class_map.max()) >= num_classes:
        raise ValueError(f"class id {int(class_map.max())} >= num_classes {num_classes}")
    return (class_map[None, :, :] == np.arange(num_classes, dtype=class_map.dtype)[:, None, None]).astype(np.uint8)


def colorize(class_map: np.ndarray, palette: np.ndarray = BEV_PALETTE) -> np.ndarray:
    """(H, W) integer class map -> (H, W, 3) uint8 RGB image through ``palette`` (K, 3)."""
    if class_map.size and int(class_map.max()) >= len(palette):
        raise ValueError(f"class id {int(class_map.max())} has no palette entry (palette has {len(palette)})")
    return np.take(palette, class_map, axis=0)
