"""Ego dynamics: a kinematic bicycle model driven by a CARLA-style Control.

Pure numpy/math, no libsumo.  State and outputs are in the world frame (box
centre, yaw rad CCW from east).  The model is integrated once per tick with a
fixed step; time never accumulates as a float.

Steering: CARLA's convention, steer +1 is full RIGHT, so the road-wheel angle is
``delta = -steer * max_steer_rad`` (positive delta turns left / counter-clockwise).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ctxdrive_sumo.control import Control


@dataclass(frozen=True)
class EgoVehicleSpec:
    """The ego's size and limits.  Defaults: the Leaderboard's Lincoln MKZ 2017.

    Size: CARLA's vehicle.lincoln.mkz2017 bounding box (extent 2.45 x 1.06 x 0.76 m).
    Wheelbase: the real MKZ's 2.85 m.  Max road-wheel angle 0.70 rad: a kinematic
    bicycle with this value turns about as much per unit of steer at town speeds as
    CARLA's MKZ does in the World-on-Rails fit of its dynamics (steer gain 0.368 on a
    1.42 m rear wheelbase), so steering gains tuned in CARLA carry over.
    Longitudinal: acceleration = max_accel * throttle - rolling - drag * v^2;
    full brake decelerates at max_brake.  With these numbers throttle 0.21 holds
    7 m/s, throttle 0.75 tops out near 15 m/s, and full throttle near 17 m/s.
    The ego never moves backwards unless the Control asks for reverse (then at most
    ``max_reverse_mps``).
    """

    length_m: float = 4.90
    width_m: float = 2.13
    height_m: float = 1.51
    wheelbase_m: float = 2.85
    max_steer_rad: float = 0.70
    max_accel_mps2: float = 3.5
    max_brake_mps2: float = 8.0
    rolling_mps2: float = 0.15
    drag_per_m: float = 0.012
    max_reverse_mps: float = 3.0

    def __post_init__(self):
        for name in ("length_m", "width_m", "height_m", "wheelbase_m", "max_steer_rad",
                     "max_accel_mps2", "max_brake_mps2"):
            if getattr(self, name) <= 0:
                raise ValueError(f"EgoVehicleSpec.{name} must be positive")
        if self.wheelbase_m >= self.length_m:
            raise ValueError("EgoVehicleSpec.wheelbase_m must be shorter than length_m")


@dataclass(frozen=True)
class EgoDynamicsState:
    """x, y (box centre, m), yaw (rad), speed (m/s, negative when reversing), steer (road-wheel rad), accel."""

    x: float
    y: float
    yaw: float
    speed_mps: float = 0.0
    steer_rad: float = 0.0
    accel_mps2: float = 0.0


def step_bicycle(state: EgoDynamicsState, control: Control, spec: EgoVehicleSpec, dt_s: float) -> EgoDynamicsState:
    """Advance the kinematic bicycle (reference point: the box centre, mid-wheelbase) by ``dt_s``."""
    delta = -control.steer * spec.max_steer_rad
    v = state.speed_mps
    reverse = control.reverse
    drive = spec.max_accel_mps2 * control.throttle * (-1.0 if reverse else 1.0)
    resist = spec.rolling_mps2 + spec.drag_per_m * v * v if abs(v) > 1e-6 else 0.0
    brake = spec.max_brake_mps2 * control.brake + resist
    # brake and resistance oppose the motion; they can stop the car but never reverse it
    direction = (1.0 if v > 0 else -1.0) if v != 0 else (1.0 if drive >= 0 else -1.0)
    v_new = v + (drive - direction * brake) * dt_s
    if v_new * direction < 0:
        v_new = 0.0
    if reverse:
        v_new = max(v_new, -spec.max_reverse_mps)
    elif v >= 0:
        v_new = max(v_new, 0.0)  # forward gear never starts rolling backwards
    beta = math.atan(0.5 * math.tan(delta))  # slip angle at the centre (lr = L / 2)
    v_mid = 0.5 * (v + v_new)
    yaw = state.yaw + v_mid / (0.5 * spec.wheelbase_m) * math.sin(beta) * dt_s
    yaw_mid = 0.5 * (state.yaw + yaw)
    x = state.x + v_mid * math.cos(yaw_mid + beta) * dt_s
    y = state.y + v_mid * math.sin(yaw_mid + beta) * dt_s
    yaw = math.atan2(math.sin(yaw), math.cos(yaw))
    return EgoDynamicsState(x=x, y=y, yaw=yaw, speed_mps=v_new, steer_rad=delta, accel_mps2=(v_new - v) / dt_s)
