"""Efficiency: the ego's mean speed over the surrounding traffic's, per route-completion checkpoint.

Bench2Drive's efficiency is LB2's ``MinimumSpeedRouteTest`` percentage: the route is cut
into equal shares of route completion; over the ticks of each share it sums the ego's speed
and the mean speed of the background vehicles, and the share's value is 100 x the ratio of
the two sums.  Here the traffic is the vehicles within ``efficiency_radius_m`` of the ego
(LB2 takes every background vehicle of the town), ticks with no such vehicle are not
sampled, and a share with no sample, or whose traffic never moved, is left out (LB2 scores
it 100).  The route's value is the mean over the shares that have one; NaN if none has.
"""

from __future__ import annotations

import math
from typing import Sequence

from ctxdrive_sumo.monitor.criteria.base import RouteContext
from ctxdrive_sumo.monitor.events import Event
from ctxdrive_sumo.monitor.metrics.base import Metric, MetricConfig, register
from ctxdrive_sumo.sim.snapshot import ActorKind, WorldSnapshot

_PEDESTRIAN = int(ActorKind.PEDESTRIAN)


@register
class Efficiency(Metric):
    """100 x ego speed / traffic speed, averaged over the route's checkpoints (see module docstring).

    Attributes:
        checkpoint_values: the values of the shares closed so far, % (the open one is added by
            :meth:`value` when the route ends above ``efficiency_last_checkpoint_pct``).
    """

    name = "efficiency_pct"
    unit = "% of traffic speed"

    def __init__(self, ctx: RouteContext, config: MetricConfig):
        super().__init__(ctx, config)
        n = config.efficiency_checkpoints
        self._bounds = [100.0 * (k + 1) / n for k in range(n)]
        self._radius2 = config.efficiency_radius_m ** 2
        self._next = 0  # index of the open share
        self._ego_sum = 0.0
        self._traffic_sum = 0.0
        self.checkpoint_values: list[float] = []

    def update(self, snap: WorldSnapshot, route_completion_pct: float) -> None:
        ego = snap.ego
        x, y, r2 = ego.x, ego.y, self._radius2
        total, count = 0.0, 0
        for ax, ay, _, _, _, _, _, _, speed, kind in snap.actors.boxes:
            dx, dy = ax - x, ay - y
            if dx * dx + dy * dy <= r2 and kind != _PEDESTRIAN:
                total += abs(speed)
                count += 1
        if count:
            self._ego_sum += abs(ego.speed_mps)
            self._traffic_sum += total / count
        bounds = self._bounds
        while self._next < len(bounds) and route_completion_pct >= bounds[self._next]:
            self._close()

    def _share_value(self) -> float | None:
        return 100.0 * self._ego_sum / self._traffic_sum if self._traffic_sum > 0 else None

    def _close(self) -> None:
        share = self._share_value()
        if share is not None:
            self.checkpoint_values.append(share)
        self._next += 1
        self._ego_sum = self._traffic_sum = 0.0

    def value(self, status: str, events: Sequence[Event], route_completion_pct: float) -> float:
        values = list(self.checkpoint_values)
        if self._next < len(self._bounds) and route_completion_pct > self.config.efficiency_last_checkpoint_pct:
            share = self._share_value()
            if share is not None:
                values.append(share)
        return math.fsum(values) / len(values) if values else float("nan")
