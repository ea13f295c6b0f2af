"""Criterion base class, the per-route context the criteria share, and the name registry.

A criterion is one small class: ``update(snapshot)`` extracts a few arrays from
the snapshot and hands them to pure kernels (:mod:`ctxdrive_sumo.monitor.geometry`),
keeping only the bookkeeping state the Leaderboard criterion keeps.  It returns
the events raised at that tick; ``ends_route`` says whether it ends the route.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from functools import cached_property
from typing import ClassVar, Iterable

import numpy as np

from ctxdrive_sumo.monitor.config import ProtocolConfig
from ctxdrive_sumo.monitor.events import Event, EventType, penalty_factor
from ctxdrive_sumo.monitor.lane_index import LaneIndex
from ctxdrive_sumo.monitor.registry import Registry
from ctxdrive_sumo.routes import RoutePlan
from ctxdrive_sumo.sim.snapshot import WorldSnapshot
from ctxdrive_sumo.world.map import WorldMap

#: How far beyond the route's bounding box the map indexes reach (m).  The route
#: deviation criterion ends a route once the ego is 30 m from the route, so
#: nothing beyond 30 m + the 10 m lane reach is ever queried.
REGION_MARGIN_M = 60.0


@dataclass(frozen=True, eq=False)
class RouteContext:
    """What every criterion of one route may read; immutable.

    Attributes:
        world, plan, config: the map, the planned route, the protocol.
        step_length_s: seconds per tick.
        xy: (N, 2) dense route points, world frame, m.  xyz: (N, 3).
        forward: (N, 2) unit lane direction at each route point.
        s_m: (N,) cumulative 3-D arc length (plan.s_m).
    """

    world: WorldMap
    plan: RoutePlan
    config: ProtocolConfig
    step_length_s: float
    xy: np.ndarray
    xyz: np.ndarray
    forward: np.ndarray
    s_m: np.ndarray

    @classmethod
    def build(cls, world: WorldMap, plan: RoutePlan, config: ProtocolConfig, step_length_s: float):
        if not (math.isfinite(step_length_s) and step_length_s > 0):
            raise ValueError(f"step_length_s must be > 0, got {step_length_s!r}")
        if len(plan) < 2 or not plan.length_m > 0:
            raise ValueError(f"route {plan.route_id!r}: a plan needs >= 2 points and a positive length")
        xyz = np.asarray(plan.xyz, dtype=np.float64)
        yaw = np.asarray(plan.yaw, dtype=np.float64)
        forward = np.stack([np.cos(yaw), np.sin(yaw)], axis=-1)
        return cls(world, plan, config, float(step_length_s), xyz[:, :2].copy(), xyz, forward,
                   np.asarray(plan.s_m, dtype=np.float64))

    @cached_property
    def region(self) -> tuple[float, float, float, float]:
        """The route's bounding box grown by :data:`REGION_MARGIN_M`: (xmin, ymin, xmax, ymax)."""
        lo, hi = self.xy.min(axis=0) - REGION_MARGIN_M, self.xy.max(axis=0) + REGION_MARGIN_M
        return float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1])

    def in_region(self, xy: np.ndarray) -> np.ndarray:
        """(M, 2) points -> (M,) bool inside :attr:`region`."""
        xmin, ymin, xmax, ymax = self.region
        return (xy[:, 0] >= xmin) & (xy[:, 0] <= xmax) & (xy[:, 1] >= ymin) & (xy[:, 1] <= ymax)

    @cached_property
    def points(self) -> list[tuple[float, float]]:
        """Route points as Python (x, y) pairs, for the per-tick window kernels."""
        return [tuple(p) for p in self.xy.tolist()]

    @cached_property
    def forwards(self) -> list[tuple[float, float]]:
        """Route forward vectors as Python (x, y) pairs."""
        return [tuple(f) for f in self.forward.tolist()]

    @cached_property
    def xyz_list(self) -> list[tuple[float, float, float]]:
        return [tuple(p) for p in self.xyz.tolist()]

    @cached_property
    def yaw_list(self) -> list[float]:
        return np.asarray(self.plan.yaw, dtype=np.float64).tolist()

    @cached_property
    def route_lane_half_width(self) -> list[float]:
        """Half the width of the lane of each dense route point, m."""
        return [0.5 * self.world.lanes[lid].width_m for lid in self.plan.lane_ids]

    @cached_property
    def route_lane_internal(self) -> list[bool]:
        """Whether each dense route point lies on a junction-internal lane."""
        return [self.world.lanes[lid].is_internal for lid in self.plan.lane_ids]

    @cached_property
    def s_list(self) -> list[float]:
        return self.s_m.tolist()

    @cached_property
    def lanes(self) -> LaneIndex:
        return LaneIndex(self.world, self.region)

    def seconds(self, ticks: int) -> float:
        return ticks * self.step_length_s


class Criterion(ABC):
    """One infraction criterion of one route (see module docstring)."""

    name: ClassVar[str]

    def __init__(self, ctx: RouteContext):
        self.ctx = ctx

    @abstractmethod
    def update(self, snap: WorldSnapshot) -> list[Event]:
        """Judge one snapshot; return the events raised at this tick."""

    def finish(self, snap: WorldSnapshot | None) -> list[Event]:
        """Events raised when the route ends (``snap``: the last snapshot judged, or None)."""
        return []

    @property
    def ends_route(self) -> bool:
        """True once this criterion ends the route (success or failure)."""
        return False

    def event(self, event_type: EventType, snap: WorldSnapshot, x: float, y: float, z: float,
              outside_pct: float = 0.0, **fields) -> Event:
        """An :class:`Event` at ``snap``'s tick with the protocol's penalty for its type."""
        return Event(type=event_type, tick=snap.tick, sim_time_s=round(snap.time_s, 9),
                     penalty=penalty_factor(self.ctx.config, event_type, outside_pct),
                     x_m=float(x), y_m=float(y), z_m=float(z), value=float(outside_pct), **fields)


#: name -> criterion class.  Fill it only through :func:`register`.
CRITERIA: Registry = Registry("criterion", "criteria")
register = CRITERIA.register


def build_criteria(names: Iterable[str], ctx: RouteContext) -> tuple[Criterion, ...]:
    """Instantiate criteria by name, in the order given; unknown or repeated names are errors."""
    return tuple(cls(ctx) for cls in CRITERIA.classes(names))
