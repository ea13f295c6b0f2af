"""The collection driver: the expert, optionally with DART-like noise bursts on its control.

With ``--noise P`` a burst starts with probability P per simulated second (per tick
``1 - (1 - P) ** dt``) while none is running; it lasts ``burst_s`` and adds one constant
steering offset and one throttle/brake change drawn at its start.  The expert keeps
computing its clean control from the true state, so the frames after a burst show it
recovering (as in DART, Laskey et al. 2017); the log stores the clean control as the label
and the applied one beside it.  The random stream is seeded from (seed, route id,
repetition), so the same run gives the same bursts.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass

import numpy as np

from ctxdrive_sumo.agents.api import Agent, AgentRoute, Observation
from ctxdrive_sumo.agents.expert import ExpertAgent, ExpertFlags
from ctxdrive_sumo.control import Control


@dataclass(frozen=True)
class NoiseConfig:
    """Noise bursts: ``probability_per_s`` of starting one per second; each lasts ``burst_s`` with a
    steering offset uniform in +-``steer`` and a throttle offset uniform in +-``throttle``
    (a negative throttle offset becomes brake)."""

    probability_per_s: float = 0.0
    burst_s: float = 1.0
    steer: float = 0.25
    throttle: float = 0.5

    def __post_init__(self):
        if not 0.0 <= self.probability_per_s <= 1.0:
            raise ValueError(f"--noise must lie in [0, 1] (a probability per second), got {self.probability_per_s}")
        if self.burst_s <= 0:
            raise ValueError("NoiseConfig.burst_s must be positive")


def noise_seed(seed: int, route_id: str, repetition: int) -> list[int]:
    """The seed sequence of a route's noise stream (crc32 of the id: stable across processes,
    unlike ``hash``)."""
    return [int(seed) & 0xFFFFFFFF, zlib.crc32(route_id.encode()), int(repetition)]


class CollectionDriver(Agent):
    """Wraps the expert; exposes per tick what the recorder logs.

    Attributes (of the last ``run_step``):
        expert_control: the expert's clean Control.
        flags: the expert's :class:`ExpertFlags`.
        in_burst: whether a noise burst altered the applied control.
    """

    privileged = True

    def __init__(self, expert: ExpertAgent | None = None, noise: NoiseConfig | None = None):
        self.expert = expert or ExpertAgent()
        self.noise = noise or NoiseConfig()
        self.expert_control = Control()
        self.flags = ExpertFlags()
        self.in_burst = False
        self._rng = np.random.default_rng(0)
        self._burst_left = 0
        self._offset = (0.0, 0.0)

    def start_route(self, seed: int, route_id: str, repetition: int) -> None:
        """Reset the noise stream for one route (called before ``set_route``)."""
        self._rng = np.random.default_rng(noise_seed(seed, route_id, repetition))
        self._burst_left = 0

    def set_route(self, route: AgentRoute) -> None:
        self.expert.set_route(route)

    def run_step(self, obs: Observation) -> Control:
        clean = self.expert.run_step(obs)
        self.expert_control, self.flags = clean, self.expert.flags
        self.in_burst = False
        if self.noise.probability_per_s <= 0.0:
            return clean
        dt = obs.privileged.step_length_s
        if self._burst_left == 0:
            p_tick = 1.0 - (1.0 - self.noise.probability_per_s) ** dt
            if self._rng.random() < p_tick:
                self._burst_left = max(1, int(round(self.noise.burst_s / dt)))
                u = self._rng.uniform(-1.0, 1.0, size=2)
                self._offset = (float(u[0]) * self.noise.steer, float(u[1]) * self.noise.throttle)
        if self._burst_left == 0:
            return clean
        self._burst_left -= 1
        self.in_burst = True
        steer_off, pedal_off = self._offset
        pedal = clean.throttle - clean.brake + pedal_off  # one signed pedal: + throttle, - brake
        return Control.clipped(steer=clean.steer + steer_off, throttle=max(pedal, 0.0), brake=max(-pedal, 0.0))
