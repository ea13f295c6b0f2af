"""Route-progress criteria: completion, deviation, blocked, timeout (LB1 §2.5-2.8).

Each keeps its own route index and window, as the Leaderboard criteria do.
Positions are the ego box centre, world frame (CARLA uses the actor origin).
"""

from __future__ import annotations

import math

import numpy as np

from ctxdrive_sumo.monitor.criteria.base import Criterion, RouteContext, register
from ctxdrive_sumo.monitor.events import (
    TIMEOUT_MESSAGE, Event, EventType, blocked_message, deviation_message,
)
from ctxdrive_sumo.monitor.geometry import last_passed_index, nearest_in_window
from ctxdrive_sumo.sim.snapshot import WorldSnapshot


@register
class RouteCompletion(Criterion):
    """RouteCompletionTest: share of the dense route's arc length passed.

    A route point i is passed when (ego - p_i) . forward_i > 0, tested over the
    window [index, index + 2].  RC = 100 * s[index] / s[-1].  Success (ends the
    route, RC := 100) when RC > 99 % and the ego is within 10 m (3-D) of the last point.
    """

    name = "route_completion"

    def __init__(self, ctx: RouteContext):
        super().__init__(ctx)
        self.index = 0
        self.pct = 0.0
        self.completed = False

    def update(self, snap: WorldSnapshot) -> list[Event]:
        if self.completed:
            return []
        ctx, cfg = self.ctx, self.ctx.config
        j = last_passed_index((snap.ego.x, snap.ego.y), ctx.points, ctx.forwards, self.index,
                              min(self.index + cfg.completion_window + 1, len(ctx.points)))
        if j >= 0:
            self.index = j
            self.pct = 100.0 * ctx.s_list[j] / ctx.s_list[-1]
        dist = math.dist((snap.ego.x, snap.ego.y, snap.ego.z), ctx.xyz_list[-1])
        if self.pct > cfg.completion_pct and dist < cfg.completion_distance_m:
            self.completed = True
            self.pct = 100.0
        return []

    @property
    def ends_route(self) -> bool:
        return self.completed


@register
class RouteDeviation(Criterion):
    """InRouteTest: the route ends when the ego is >= 30 m from the route, or when the
    arc length advanced while >= 15 m away exceeds 30 % of the route.

    The nearest route point is searched in [index, index + 5] (2-D distance, ties to
    the later point); advancing the index adds the arc length between the old and the
    new index to the "unsafe" distance if the ego was not within 15 m.
    """

    name = "route_deviation"

    def __init__(self, ctx: RouteContext):
        super().__init__(ctx)
        self.index = 0
        self.in_safe_route = True
        self.out_route_m = 0.0
        self.failed = False

    def update(self, snap: WorldSnapshot) -> list[Event]:
        if self.failed:
            return []
        ctx, cfg = self.ctx, self.ctx.config
        closest, dist = nearest_in_window((snap.ego.x, snap.ego.y), ctx.points, self.index,
                                          min(self.index + cfg.deviation_window + 1, len(ctx.points)))
        off_route = dist >= cfg.deviation_max_m
        if not off_route:
            self.in_safe_route = dist < cfg.deviation_min_m
        if closest != self.index:
            if not self.in_safe_route:
                self.out_route_m += ctx.s_list[closest] - ctx.s_list[self.index]
                if 100.0 * self.out_route_m / ctx.s_list[-1] > cfg.deviation_max_route_pct:
                    off_route = True
            self.index = closest
        if not off_route:
            return []
        self.failed = True
        x, y, z = snap.ego.x, snap.ego.y, snap.ego.z
        return [self.event(EventType.ROUTE_DEVIATION, snap, x, y, z, message=deviation_message(x, y, z))]

    @property
    def ends_route(self) -> bool:
        return self.failed


@register
class AgentBlocked(Criterion):
    """AgentBlockedTest: |speed| below 0.1 m/s for more than 180 s of simulation time ends the route.

    The clock runs from the route's first snapshot; LB1's quirk of restarting it
    at the first tick with game time > 0 is not reproduced (see README-notes).
    """

    name = "agent_blocked"

    def __init__(self, ctx: RouteContext):
        super().__init__(ctx)
        self.last_moving_tick: int | None = None
        self.failed = False

    def update(self, snap: WorldSnapshot) -> list[Event]:
        if self.failed:
            return []
        cfg = self.ctx.config
        if self.last_moving_tick is None or abs(snap.ego.speed_mps) >= cfg.blocked_speed_mps:
            self.last_moving_tick = snap.tick
            if abs(snap.ego.speed_mps) >= cfg.blocked_speed_mps:
                return []
        if self.ctx.seconds(snap.tick - self.last_moving_tick) <= cfg.blocked_time_s:
            return []
        self.failed = True
        x, y, z = snap.ego.x, snap.ego.y, snap.ego.z
        return [self.event(EventType.AGENT_BLOCKED, snap, x, y, z, message=blocked_message(x, y, z))]

    @property
    def ends_route(self) -> bool:
        return self.failed


@register
class RouteTimeout(Criterion):
    """The route's time budget: int(0.8 s/m x dense length + 5 s) of simulation time (LB1 route_scenario.py).

    Fires at the first snapshot whose time is >= the budget (SR1 ``TimeOut``), ends the route.
    """

    name = "route_timeout"

    def __init__(self, ctx: RouteContext):
        super().__init__(ctx)
        self.timeout_s = ctx.config.route_timeout_s(ctx.plan.length_m)
        # the first tick at or past the budget, in integers (no float accumulation)
        self.timeout_tick = int(np.ceil(self.timeout_s / ctx.step_length_s - 1e-9))
        self.fired = False

    def update(self, snap: WorldSnapshot) -> list[Event]:
        if self.fired or snap.tick < self.timeout_tick:
            return []
        self.fired = True
        x, y, z = snap.ego.x, snap.ego.y, snap.ego.z
        return [self.event(EventType.ROUTE_TIMEOUT, snap, x, y, z, message=TIMEOUT_MESSAGE)]

    @property
    def ends_route(self) -> bool:
        return self.fired
