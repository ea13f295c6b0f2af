"""Comfort: the share of fixed-length windows of the ego's drive within nuPlan's comfort bounds.

Per tick the metric keeps two plain floats, the ego's signed speed and its unwrapped yaw
(world frame, rad CCW from east).  When the route ends it derives, with one Savitzky-Golay
first-derivative filter D (``comfort_filter_s`` = 0.6 s, 13 ticks at 20 Hz, polynomial order
2; the first and last half-window are the derivative of the polynomial fitted to the first
and last full window):

    lon_accel = D(speed)            lon_jerk  = D(lon_accel)
    yaw_rate  = D(yaw)              yaw_accel = D(yaw_rate)
    lat_accel = speed x yaw_rate    jerk      = D(hypot(lon_accel, lat_accel))

(the kinematic relations of a car without side slip; ``jerk`` is the derivative of the
acceleration's magnitude, as nuPlan's ``ego_jerk``).  The drive is cut into non-overlapping
``comfort_window_s`` windows from its first tick (a shorter tail is dropped unless the drive
is shorter than one window, then it is the one window, as in Bench2Drive); a window is
comfortable when every tick in it lies within all six bounds.  ``comfort_pct`` = 100 x
comfortable windows / windows; NaN for a drive shorter than the filter.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Sequence

import numpy as np

from ctxdrive_sumo.monitor.criteria.base import RouteContext
from ctxdrive_sumo.monitor.events import Event
from ctxdrive_sumo.monitor.metrics.base import Metric, MetricConfig, register
from ctxdrive_sumo.sim.snapshot import WorldSnapshot

TAU = 2.0 * math.pi


@lru_cache(maxsize=8)
def savgol_weights(window: int, order: int, dt_s: float) -> np.ndarray:
    """(window, window) weights: row j applied to ``window`` consecutive samples gives the first
    derivative, at sample j, of the order-``order`` polynomial fitted to them by least squares."""
    pos = np.arange(window, dtype=np.float64) - window // 2
    fit = np.linalg.pinv(np.vander(pos, order + 1, increasing=True))  # samples -> polynomial coefficients
    slope = np.zeros((window, order + 1))
    for p in range(1, order + 1):
        slope[:, p] = p * pos ** (p - 1)
    weights = slope @ fit / dt_s
    weights.setflags(write=False)
    return weights


def savgol_derivative(y: np.ndarray, window: int, order: int, dt_s: float) -> np.ndarray:
    """First derivative of the (T,) series ``y`` sampled every ``dt_s`` (T >= window, window odd)."""
    y = np.asarray(y, dtype=np.float64)
    n, h = len(y), window // 2
    if n < window or window % 2 == 0:
        raise ValueError(f"need an odd window <= {n} samples, got {window}")
    w = savgol_weights(window, order, float(dt_s))
    out = np.empty(n)
    out[h:n - h] = np.correlate(y, w[h], mode="valid")
    out[:h] = w[:h] @ y[:window]
    out[n - h:] = w[h + 1:] @ y[n - window:]
    return out


@dataclass(frozen=True)
class ComfortSignals:
    """The derived quantities, (T,) float64 per tick, in the units of their names."""

    lon_accel_mps2: np.ndarray
    lat_accel_mps2: np.ndarray
    jerk_mps3: np.ndarray
    lon_jerk_mps3: np.ndarray
    yaw_rate_radps: np.ndarray
    yaw_accel_radps2: np.ndarray

    def broken(self, cfg: MetricConfig) -> dict[str, np.ndarray]:
        """Bound name -> (T,) bool, True where that bound is broken."""
        lon = self.lon_accel_mps2
        return {
            "lon_accel": (lon < cfg.lon_accel_min_mps2) | (lon > cfg.lon_accel_max_mps2),
            "lat_accel": np.abs(self.lat_accel_mps2) > cfg.lat_accel_max_mps2,
            "jerk": np.abs(self.jerk_mps3) > cfg.jerk_max_mps3,
            "lon_jerk": np.abs(self.lon_jerk_mps3) > cfg.lon_jerk_max_mps3,
            "yaw_rate": np.abs(self.yaw_rate_radps) > cfg.yaw_rate_max_radps,
            "yaw_accel": np.abs(self.yaw_accel_radps2) > cfg.yaw_accel_max_radps2,
        }


@dataclass(frozen=True)
class ComfortWindow:
    """One window: its first and last tick (inclusive) and the bounds broken in it (empty: comfortable)."""

    first_tick: int
    last_tick: int
    broken: tuple[str, ...]

    @property
    def ok(self) -> bool:
        return not self.broken


@register
class Comfort(Metric):
    """Share of the drive's windows within the comfort bounds (see module docstring)."""

    name = "comfort_pct"
    unit = "% of windows"

    def __init__(self, ctx: RouteContext, config: MetricConfig):
        super().__init__(ctx, config)
        self._speed: list[float] = []
        self._yaw: list[float] = []
        self._first_tick = 0
        self._raw_yaw = 0.0
        self._unwrapped = 0.0

    def update(self, snap: WorldSnapshot, route_completion_pct: float) -> None:
        yaw = snap.ego.yaw
        if self._yaw:
            self._unwrapped += math.remainder(yaw - self._raw_yaw, TAU)
        else:
            self._first_tick, self._unwrapped = snap.tick, yaw
        self._raw_yaw = yaw
        self._speed.append(snap.ego.speed_mps)
        self._yaw.append(self._unwrapped)

    def signals(self) -> ComfortSignals | None:
        """The derived quantities of the ticks seen so far; None while fewer than the filter's ticks."""
        dt, cfg = self.ctx.step_length_s, self.config
        window = cfg.filter_ticks(dt)
        if len(self._speed) < window:
            return None

        def d(y):
            return savgol_derivative(y, window, cfg.comfort_filter_order, dt)

        speed = np.asarray(self._speed)
        lon_accel, yaw_rate = d(speed), d(np.asarray(self._yaw))
        lat_accel = speed * yaw_rate
        return ComfortSignals(lon_accel_mps2=lon_accel, lat_accel_mps2=lat_accel,
                              jerk_mps3=d(np.hypot(lon_accel, lat_accel)), lon_jerk_mps3=d(lon_accel),
                              yaw_rate_radps=yaw_rate, yaw_accel_radps2=d(yaw_rate))

    def windows(self) -> list[ComfortWindow]:
        """The drive's windows with the bounds each breaks; empty while :meth:`signals` is None."""
        sig = self.signals()
        if sig is None:
            return []
        broken = sig.broken(self.config)
        n = len(self._speed)
        size = self.config.window_ticks(self.ctx.step_length_s)
        spans = [(i, i + size) for i in range(0, n - size + 1, size)] or [(0, n)]
        t0 = self._first_tick
        return [ComfortWindow(t0 + a, t0 + b - 1, tuple(name for name, bad in broken.items() if bad[a:b].any()))
                for a, b in spans]

    def value(self, status: str, events: Sequence[Event], route_completion_pct: float) -> float:
        windows = self.windows()
        return 100.0 * sum(w.ok for w in windows) / len(windows) if windows else float("nan")
