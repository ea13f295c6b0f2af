"""The stuck detector of TransFuser-style agents: creep forward after a long standstill.

A network trained by imitation learns "standing still -> keep standing" from the many frames
in which the expert waits (the inertia problem of Codevilla et al., 2019), and after a stop it
may never predict moving again although the way is free.  TransFuser's agents therefore count
the frames below a small speed and, past a threshold, force a short creep forward unless a
safety check sees an obstacle ahead (a LiDAR box there).  :class:`Unblocker` is that rule; the
safety check reads the agent's own BEV input when the network has one (vehicles, pedestrians
or a red-light stop strip in a box ahead) and is skipped when it has none, so a cameras-only
network creeps on time alone.  Ticks are integers (0.05 s each); nothing accumulates floats.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ctxdrive_sumo.scenario import STEP_LENGTH_S
from ctxdrive_sumo.sensors.classes import BevClass
from ctxdrive_sumo.sensors.config import BevConfig

_BLOCKING = np.array([BevClass.CAR, BevClass.PEDESTRIAN, BevClass.RED_LIGHT], dtype=np.uint8)


@dataclass(frozen=True)
class UnblockConfig:
    """stuck_s: standstill (speed < stopped_mps) before a creep; creep_s: its length; creep_speed_mps:
    the desired speed handed to the PID law meanwhile; box_ahead_m / box_half_width_m: the BEV
    safety box, ego frame, from the ego centre (x forward, |y| <= half width). stuck_s 0 turns the
    rule off. The Leaderboard ends a route as blocked after 180 s, so 55 s leaves room for three
    creeps."""

    stuck_s: float = 55.0
    creep_s: float = 1.5
    creep_speed_mps: float = 1.5
    stopped_mps: float = 0.1
    box_ahead_m: tuple[float, float] = (1.0, 8.0)
    box_half_width_m: float = 1.5

    def __post_init__(self):
        if self.stuck_s < 0 or self.creep_s <= 0 or self.creep_speed_mps <= 0:
            raise ValueError("UnblockConfig: stuck_s >= 0, creep_s > 0 and creep_speed_mps > 0 required")


def bev_clear_ahead(bev: np.ndarray, bev_config: BevConfig, cfg: UnblockConfig) -> bool:
    """True when the safety box ahead holds no vehicle, pedestrian or red-light pixel.

    ``bev`` is the (H, W) class map, heading up: ego x forward is image up (row v falls),
    ego y left is image left (column u falls)."""
    m = bev_config.m_per_px
    v0 = math.floor(bev_config.ego_v_px - cfg.box_ahead_m[1] / m)
    v1 = math.ceil(bev_config.ego_v_px - cfg.box_ahead_m[0] / m) + 1
    u0 = math.floor(bev_config.ego_u_px - cfg.box_half_width_m / m)
    u1 = math.ceil(bev_config.ego_u_px + cfg.box_half_width_m / m) + 1
    box = bev[max(0, v0):max(0, v1), max(0, u0):max(0, u1)]
    return not np.isin(box, _BLOCKING).any()


class Unblocker:
    """Per-route state of the rule: call :meth:`step` once per tick."""

    def __init__(self, cfg: UnblockConfig = UnblockConfig()):
        self.cfg = cfg
        self.stuck_ticks = round(cfg.stuck_s / STEP_LENGTH_S)
        self.creep_ticks = round(cfg.creep_s / STEP_LENGTH_S)
        self.reset()

    def reset(self) -> None:
        self._stopped = 0  # consecutive ticks below stopped_mps
        self._creep_left = 0
        self.creeps = 0  # creeps started on this route

    def step(self, speed_mps: float, clear_ahead: bool | None) -> float | None:
        """The desired speed to force this tick (m/s), or None to follow the network.

        ``clear_ahead`` is the safety check's verdict, None when the agent has no BEV."""
        if self.stuck_ticks == 0:
            return None
        if self._creep_left > 0:
            self._creep_left -= 1
            if clear_ahead is False:  # something appeared: stop creeping, wait again
                self._creep_left = 0
                return None
            return self.cfg.creep_speed_mps
        self._stopped = self._stopped + 1 if speed_mps < self.cfg.stopped_mps else 0
        if self._stopped >= self.stuck_ticks and clear_ahead is not False:
            self._stopped = 0
            self._creep_left = self.creep_ticks - 1
            self.creeps += 1
            return self.cfg.creep_speed_mps
        return None
