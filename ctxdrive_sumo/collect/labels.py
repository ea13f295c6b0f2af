"""Labels from a scene log: future waypoints, the target point, and exact pose perturbation.

A frame's waypoints are the ego's logged box-centre positions at the next ``horizon`` saved
frames (+0.5 s .. +horizon x 0.5 s at 2 Hz), expressed in the frame's ego frame (x forward,
y left, m), as TransFuser does.  Frames whose horizon runs past the end of the route have no
complete label; :func:`label_valid` marks them and the loader leaves them out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ctxdrive_sumo.frames import wrap_angle, world_to_ego


@dataclass(frozen=True)
class Perturbation:
    """A rigid move of the ego for augmentation.

    Attributes:
        lateral_m: shift of the ego box centre along the ego's left axis (+ = left), m.
        yaw_deg: rotation of the ego about its (shifted) box centre, counter-clockwise positive, deg.
    """

    lateral_m: float = 0.0
    yaw_deg: float = 0.0

    def __post_init__(self):
        if not (math.isfinite(self.lateral_m) and math.isfinite(self.yaw_deg)):
            raise ValueError(f"Perturbation values must be finite, got {self}")

    @property
    def is_zero(self) -> bool:
        return self.lateral_m == 0.0 and self.yaw_deg == 0.0

    def apply(self, x: float, y: float, yaw_rad: float) -> tuple[float, float, float]:
        """The perturbed box centre and yaw (world frame) of an ego at ``x``, ``y``, ``yaw_rad``."""
        if self.is_zero:
            return x, y, yaw_rad
        return (x - self.lateral_m * math.sin(yaw_rad), y + self.lateral_m * math.cos(yaw_rad),
                wrap_angle(yaw_rad + math.radians(self.yaw_deg)))


def label_valid(n_frames: int, horizon: int) -> np.ndarray:
    """(n_frames,) bool: frame i has ``horizon`` frames after it in the route."""
    return np.arange(n_frames) + horizon < n_frames


def noisy_labels(flags: np.ndarray, noise_bit: int, horizon: int) -> np.ndarray:
    """(F,) bool: frame i's label window (the ticks from frame i to frame i + horizon) overlaps a
    noise burst.  ``flags`` marks a frame whose own interval (up to the next frame) had one."""
    burst = (flags & noise_bit) != 0
    out = np.zeros(len(burst), dtype=bool)
    for k in range(horizon):  # frame i's window covers the intervals of frames i .. i + horizon - 1
        out[:len(burst) - k] |= burst[k:]
    return out


def waypoints(ego_xy: np.ndarray, i: int, horizon: int, origin_xy, origin_yaw_rad: float) -> np.ndarray:
    """(horizon, 2) float32: the logged box centres of frames i + 1 .. i + horizon (``ego_xy``:
    (F, 2) world frame) in the ego frame of an ego at ``origin_xy``, ``origin_yaw_rad``."""
    return world_to_ego(ego_xy[i + 1:i + 1 + horizon], origin_xy, origin_yaw_rad).astype(np.float32)


def target_point(target_world_xy, origin_xy, origin_yaw_rad: float) -> np.ndarray:
    """(2,) float32: the world-frame target point in the ego frame of an ego at the given pose."""
    return world_to_ego(np.asarray(target_world_xy, dtype=np.float64)[None], origin_xy,
                        origin_yaw_rad)[0].astype(np.float32)
