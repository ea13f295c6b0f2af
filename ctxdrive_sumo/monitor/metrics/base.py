"""Route metric base class, its configuration, and the name registry.

A metric observes a route without judging it: it never raises an event and never
changes the score.  ``update(snapshot, route_completion_pct)`` runs every tick after
the criteria (so RC is that tick's), keeping plain floats or appending to Python
lists; ``value(status, events, route_completion_pct)`` gives the route's number once
the route has ended, NaN where the metric is undefined for this route.  The metric's
``name`` is its column in routes.csv.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass, fields
from typing import ClassVar, Iterable, Sequence

from ctxdrive_sumo.monitor.criteria.base import RouteContext
from ctxdrive_sumo.monitor.events import Event
from ctxdrive_sumo.monitor.registry import Registry
from ctxdrive_sumo.sim.snapshot import WorldSnapshot


@dataclass(frozen=True)
class MetricConfig:
    """Constants of the success / efficiency / comfort metrics.

    Efficiency (Bench2Drive's speed ratio, sampled as LB2's ``MinimumSpeedRouteTest``):
        efficiency_radius_m: traffic = vehicles (not pedestrians) whose box centre is within
            this of the ego's box centre.  It must not exceed the runner's context radius (60 m),
            since only actors within that radius are in the snapshot.
        efficiency_checkpoints: the route is cut into this many equal shares of route completion.
        efficiency_last_checkpoint_pct: a share left open when the route ends counts if RC is
            above this (LB2: routes end near 99 %, the last checkpoint must still count).

    Comfort (nuPlan's bounds, Bench2Drive's windows):
        comfort_window_s: length of the non-overlapping windows that are each within bounds or not.
        comfort_filter_s: time span of the Savitzky-Golay derivative filter (odd number of ticks).
        comfort_filter_order: its polynomial order.
        bounds: m/s^2, m/s^3, rad/s, rad/s^2; a window is comfortable when every tick in it lies
            within all of them (inclusive).
    """

    efficiency_radius_m: float = 50.0
    efficiency_checkpoints: int = 4
    efficiency_last_checkpoint_pct: float = 95.0
    comfort_window_s: float = 2.0
    comfort_filter_s: float = 0.6
    comfort_filter_order: int = 2
    lon_accel_min_mps2: float = -4.05
    lon_accel_max_mps2: float = 2.40
    lat_accel_max_mps2: float = 4.89
    jerk_max_mps3: float = 8.37
    lon_jerk_max_mps3: float = 4.13
    yaw_rate_max_radps: float = 0.95
    yaw_accel_max_radps2: float = 1.93

    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            if not math.isfinite(value):
                raise ValueError(f"MetricConfig.{f.name} must be finite, got {value!r}")
        positive = ("efficiency_radius_m", "efficiency_checkpoints", "comfort_window_s", "comfort_filter_s",
                    "lon_accel_max_mps2", "lat_accel_max_mps2", "jerk_max_mps3", "lon_jerk_max_mps3",
                    "yaw_rate_max_radps", "yaw_accel_max_radps2")
        bad = [name for name in positive if not getattr(self, name) > 0]
        if bad or not self.lon_accel_min_mps2 < 0:
            raise ValueError(f"MetricConfig: {', '.join(bad) or 'lon_accel_min_mps2'} has the wrong sign")
        if not 0 <= self.efficiency_last_checkpoint_pct <= 100 or self.comfort_filter_order < 1:
            raise ValueError("MetricConfig: efficiency_last_checkpoint_pct must lie in [0, 100] and "
                             "comfort_filter_order be >= 1")

    def filter_ticks(self, step_length_s: float) -> int:
        """Ticks in the derivative filter: an odd number spanning ``comfort_filter_s`` (13 at 0.05 s)."""
        n = max(int(round(self.comfort_filter_s / step_length_s)) + 1, self.comfort_filter_order + 1)
        return n if n % 2 else n + 1

    def window_ticks(self, step_length_s: float) -> int:
        """Ticks per comfort window (40 at 0.05 s)."""
        return max(int(round(self.comfort_window_s / step_length_s)), 1)


class Metric(ABC):
    """One route metric (see module docstring)."""

    name: ClassVar[str]
    unit: ClassVar[str]

    def __init__(self, ctx: RouteContext, config: MetricConfig):
        self.ctx = ctx
        self.config = config

    def update(self, snap: WorldSnapshot, route_completion_pct: float) -> None:
        """Observe the snapshot of one tick (after the criteria judged it)."""

    @abstractmethod
    def value(self, status: str, events: Sequence[Event], route_completion_pct: float) -> float:
        """The route's value once it ended; NaN where undefined."""


#: name -> metric class.  Fill it only through :func:`register`.
METRICS: Registry = Registry("metric", "metrics")
register = METRICS.register


def build_metrics(names: Iterable[str], ctx: RouteContext, config: MetricConfig) -> tuple[Metric, ...]:
    """Instantiate metrics by name, in the order given; unknown or repeated names are errors."""
    return tuple(cls(ctx, config) for cls in METRICS.classes(names))
