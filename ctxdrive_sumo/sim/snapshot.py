"""The frozen world snapshot: everything downstream of ``sim/`` reads only this.

All poses are in the world frame of :mod:`ctxdrive_sumo.frames`: SUMO network
x/y in metres, the *box centre* of each actor, yaw in radians counter-clockwise
from east.  Time is the integer ``tick``; seconds are derived.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import IntEnum
from functools import cached_property
from typing import Mapping

import numpy as np

from ctxdrive_sumo.control import Control


class ActorKind(IntEnum):
    """Coarse actor class, from the SUMO vehicle class of the actor's type."""

    CAR = 0  # passenger, taxi, private, emergency, ...
    TRUCK = 1  # truck, trailer, bus, coach, delivery
    MOTORCYCLE = 2  # motorcycle, moped
    BICYCLE = 3
    PEDESTRIAN = 4


def frozen_array(a, dtype) -> np.ndarray:
    """A read-only copy of ``a`` as ``dtype``: snapshot arrays are never mutated downstream."""
    arr = np.array(a, dtype=dtype)
    arr.setflags(write=False)
    return arr


def _columns(rows) -> tuple[tuple, ...]:
    """The 14 columns of the actors' rows (see :class:`Actors`)."""
    return tuple(zip(*rows)) if rows else ((),) * 14


class Actors:
    """N actors other than the ego, struct of arrays (row i is actor ``ids[i]``); immutable.

    Attributes:
        ids: SUMO vehicle or person ids.
        type_ids: SUMO vType ids.
        kind: (N,) int8, :class:`ActorKind` values.
        xy: (N, 2) float64 box centre, world frame, m.
        z: (N,) float64 elevation of the ground contact, m.
        yaw: (N,) float64 rad, CCW from east.
        speed: (N,) float64 m/s along the heading.
        length, width, height: (N,) float64 box size, m.
        lane_ids: SUMO lane id each actor is on ('' when off the network).
        lane_pos: (N,) float64 m, SUMO lane position (front bumper for vehicles).
        signals: (N,) int32 SUMO signal bits (bit 3 = brake light); 0 for persons.
        boxes: per actor (x, y, yaw, length, width, z, height, half diagonal, speed, kind) as
            Python numbers, for the per-tick kernels (the expert, collision, contact), which
            loop over a handful of actors where numpy's per-call overhead would dominate.
        lane_positions: ``lane_pos`` as a tuple of Python floats, for the same kernels.

    Made from rows (:meth:`from_rows`) every tick, so what it costs is the number of numpy
    calls, not N: the read-only arrays are built on first use, all at once from one (9, N)
    float block, and a tick that renders no sensor usually needs none of them.
    """

    __slots__ = ("ids", "type_ids", "lane_ids", "lane_positions", "boxes", "_rows", "_arrays")

    def __init__(self, rows: tuple[tuple, ...] = ()):
        """``rows``: per actor (id, type_id, kind, x, y, z, yaw, speed, length, width, height, lane_id,
        lane_pos, signals), in the units of the attributes."""
        put = object.__setattr__
        put(self, "_rows", rows)
        put(self, "_arrays", None)
        ids, type_ids, kind, x, y, z, yaw, speed, length, width, height, lane_ids, lane_pos, _ = _columns(rows)
        radius = [0.5 * math.hypot(a, b) for a, b in zip(length, width)]
        put(self, "ids", ids)
        put(self, "type_ids", type_ids)
        put(self, "lane_ids", lane_ids)
        put(self, "lane_positions", lane_pos)
        put(self, "boxes", list(zip(x, y, yaw, length, width, z, height, radius, speed, kind)))

    @classmethod
    def from_rows(cls, rows) -> "Actors":
        """Build from a sequence of rows (see ``__init__``); no rows give the shared empty instance."""
        return cls(tuple(rows)) if rows else _NO_ACTORS

    @classmethod
    def empty(cls) -> "Actors":
        return _NO_ACTORS

    def __len__(self) -> int:
        return len(self._rows)

    @property
    def rows(self) -> tuple[tuple, ...]:
        """The rows the actors were made from (see ``__init__``), in order: for code that stores
        them (scene logs) without building the per-column arrays."""
        return self._rows

    def __repr__(self) -> str:
        return f"Actors({', '.join(self.ids)})"

    def __setattr__(self, name, value):
        raise AttributeError(f"Actors is immutable (cannot set {name!r})")

    __delattr__ = __setattr__

    def __reduce__(self):
        return Actors, (self._rows,)

    def _column(self, name: str) -> np.ndarray:
        if self._arrays is None:
            _, _, kind, x, y, z, yaw, speed, length, width, height, _, lane_pos, signals = _columns(self._rows)
            f = frozen_array([*x, *y, *z, *yaw, *speed, *length, *width, *height, *lane_pos], np.float64).reshape(9, -1)
            object.__setattr__(self, "_arrays", {
                "kind": frozen_array(kind, np.int8), "xy": f[:2].T, "z": f[2], "yaw": f[3], "speed": f[4],
                "length": f[5], "width": f[6], "height": f[7], "lane_pos": f[8],
                "signals": frozen_array(signals, np.int32)})
        return self._arrays[name]

    kind = property(lambda self: self._column("kind"))
    xy = property(lambda self: self._column("xy"))
    z = property(lambda self: self._column("z"))
    yaw = property(lambda self: self._column("yaw"))
    speed = property(lambda self: self._column("speed"))
    length = property(lambda self: self._column("length"))
    width = property(lambda self: self._column("width"))
    height = property(lambda self: self._column("height"))
    lane_pos = property(lambda self: self._column("lane_pos"))
    signals = property(lambda self: self._column("signals"))

    @property
    def is_pedestrian(self) -> np.ndarray:
        return self.kind == ActorKind.PEDESTRIAN


_NO_ACTORS = Actors()


@dataclass(frozen=True, eq=False)
class EgoState:
    """The ego vehicle after the last dynamics update.

    Attributes:
        x, y: box centre, world frame, m (plain floats; ``xy`` is the same point as a read-only
            (2,) float64 array).  z: elevation, m.
        yaw: rad CCW from east.  speed_mps: signed speed along the heading (negative when reversing).
        accel_mps2: longitudinal acceleration of the last tick.
        steer_rad: road-wheel steering angle of the bicycle model (positive = left).
        length, width, height: box size, m.
        lane_id / lane_pos: where SUMO mapped the ego ('' when off the network).
        control: the Control applied during the last tick.
    """

    x: float
    y: float
    z: float
    yaw: float
    speed_mps: float
    accel_mps2: float
    steer_rad: float
    length: float
    width: float
    height: float
    lane_id: str
    lane_pos: float
    control: Control = field(default_factory=Control)

    @cached_property
    def xy(self) -> np.ndarray:
        """(2,) float64 box centre, built on first use: the per-tick kernels read ``x`` and ``y``,
        since indexing a numpy array costs more than their arithmetic."""
        return frozen_array((self.x, self.y), np.float64)


@dataclass(frozen=True, eq=False)
class WorldSnapshot:
    """The world at integer tick ``tick`` (time = tick * step_length_s).

    Attributes:
        tick: integer tick index since the route started (0 at the ego's start).
        step_length_s: seconds per tick (0.05).
        ego: the ego state.
        actors: vehicles, bicycles and persons near the ego (within the context radius).
        tls_states: traffic-light id -> SUMO link-state string, for the lights near the ego (at least
            those with a stop line within ``SessionConfig.light_radius_m``).  One char per link
            index: 'r' red, 'y' yellow, 'G'/'g' green, 's' stop sign, 'o'/'O' off, 'u' red-yellow.
    """

    tick: int
    step_length_s: float
    ego: EgoState
    actors: Actors
    tls_states: Mapping[str, str]

    @property
    def time_s(self) -> float:
        return self.tick * self.step_length_s
