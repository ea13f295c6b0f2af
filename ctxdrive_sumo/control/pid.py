"""PID controllers and the TransFuser waypoint -> control law.

Both follow the paper's code base (TransFuser 2021, ``pid_controller.py`` and
``model.control_pid``): output = KP·e + KI·mean(window) + KD·(e_t − e_{t−1}) over
a window of the last n errors, pre-filled with zeros.

Waypoints are in the ego frame (x forward, y left, metres), spaced 0.5 s apart.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from ctxdrive_sumo.control.command import Control


@dataclass(frozen=True)
class PIDGains:
    kp: float
    ki: float
    kd: float
    window: int

    def __post_init__(self):
        if self.window < 1:
            raise ValueError("PIDGains.window must be >= 1")


class PIDController:
    """A PID over a sliding window of errors (the TransFuser PIDController)."""

    def __init__(self, gains: PIDGains):
        self.gains = gains
        self._errors: deque[float] = deque([0.0] * gains.window, maxlen=gains.window)
        self._sum = 0.0

    def step(self, error: float) -> float:
        oldest = self._errors[0]
        prev = self._errors[-1]
        self._errors.append(float(error))
        self._sum += float(error) - oldest
        g = self.gains
        integral = self._sum / g.window
        derivative = float(error) - prev
        return g.kp * error + g.ki * integral + g.kd * derivative

    def reset(self) -> None:
        self._errors = deque([0.0] * self.gains.window, maxlen=self.gains.window)
        self._sum = 0.0


@dataclass(frozen=True)
class WaypointControlConfig:
    """The paper's controller constants (TransFuser 2021 ``config.py``; brake_speed as TF 2022)."""

    turn: PIDGains = PIDGains(1.25, 0.75, 0.3, 40)
    speed: PIDGains = PIDGains(5.0, 0.5, 1.0, 40)
    waypoint_dt_s: float = 0.5  # time between predicted waypoints
    brake_speed_mps: float = 0.4  # brake below this desired speed
    brake_ratio: float = 1.1  # brake when speed / desired exceeds this
    clip_delta_mps: float = 0.25  # speed error clip
    max_throttle: float = 0.75

    def __post_init__(self):
        if not (0 < self.max_throttle <= 1 and self.brake_ratio > 1 and self.waypoint_dt_s > 0):
            raise ValueError("bad WaypointControlConfig")


class WaypointController:
    """Waypoints (ego frame) + current speed -> Control, the TransFuser ``control_pid`` law.

    desired speed = |wp0 − wp1| / waypoint_dt (2·|Δ| for 0.5 s spacing); brake when the
    desired speed is below ``brake_speed_mps`` or speed/desired > ``brake_ratio``;
    throttle = clip(PID_speed(clip(desired − speed, 0, clip_delta)), 0, max_throttle);
    steer toward the midpoint of the first two waypoints:
    angle = atan2(aim_y, aim_x) in degrees / 90, steer = clip(PID_turn(angle), −1, 1),
    with the sign flipped to CARLA's convention (+1 = right); the angle is zero when
    nearly stopped (speed < 0.01 m/s).
    """

    def __init__(self, config: WaypointControlConfig = WaypointControlConfig()):
        self.config = config
        self.turn_pid = PIDController(config.turn)
        self.speed_pid = PIDController(config.speed)

    def reset(self) -> None:
        self.turn_pid.reset()
        self.speed_pid.reset()

    def desired_speed(self, waypoints: np.ndarray) -> float:
        wp = np.asarray(waypoints, dtype=np.float64)
        return float(np.linalg.norm(wp[0] - wp[1])) / self.config.waypoint_dt_s

    def step(self, waypoints: np.ndarray, speed_mps: float, desired_speed_mps: float | None = None) -> Control:
        """``waypoints`` (K >= 2, 2) ego frame; ``desired_speed_mps`` overrides the waypoint spacing."""
        cfg = self.config
        wp = np.asarray(waypoints, dtype=np.float64)
        desired = self.desired_speed(wp) if desired_speed_mps is None else float(desired_speed_mps)
        brake = desired < cfg.brake_speed_mps or (speed_mps / max(desired, 1e-6)) > cfg.brake_ratio
        delta = float(np.clip(desired - speed_mps, 0.0, cfg.clip_delta_mps))
        throttle = float(np.clip(self.speed_pid.step(delta), 0.0, cfg.max_throttle))
        if brake:
            throttle = 0.0
        aim = 0.5 * (wp[0] + wp[1])
        angle = math.degrees(math.atan2(aim[1], aim[0])) / 90.0  # left positive
        if speed_mps < 0.01:
            angle = 0.0
        steer = float(np.clip(self.turn_pid.step(angle), -1.0, 1.0))
        return Control.clipped(steer=-steer, throttle=throttle, brake=1.0 if brake else 0.0)
