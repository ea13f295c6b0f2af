"""The frozen world snapshot: everything downstream of ``sim/`` reads only this.

All poses are in the world frame of :mod:`ctxdrive_sumo.frames`: SUMO network
x/y in metres, the *box centre* of each actor, yaw in radians counter-clockwise
from east.  Time is the integer ``tick``; seconds are derived.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import IntEnum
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


@dataclass(frozen=True, eq=False)
class Actors:
    """N actors other than the ego, struct of arrays (row i is actor ``ids[i]``).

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
    """

    ids: tuple[str, ...]
    type_ids: tuple[str, ...]
    kind: np.ndarray
    xy: np.ndarray
    z: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray
    length: np.ndarray
    width: np.ndarray
    height: np.ndarray
    lane_ids: tuple[str, ...]
    lane_pos: np.ndarray
    signals: np.ndarray

    def __len__(self) -> int:
        return len(self.ids)

    @classmethod
    def empty(cls) -> "Actors":
        z = frozen_array([], np.float64)
        return cls((), (), frozen_array([], np.int8), frozen_array(np.zeros((0, 2)), np.float64), z, z, z, z, z, z, (), z,
                   frozen_array([], np.int32))

    @classmethod
    def from_rows(cls, rows: list[tuple]) -> "Actors":
        """Build from rows (id, type_id, kind, x, y, z, yaw, speed, length, width, height, lane_id, lane_pos, signals)."""
        if not rows:
            return cls.empty()
        cols = list(zip(*rows))
        return cls(
            ids=tuple(cols[0]),
            type_ids=tuple(cols[1]),
            kind=frozen_array(cols[2], np.int8),
            xy=frozen_array(np.stack([cols[3], cols[4]], axis=-1), np.float64),
            z=frozen_array(cols[5], np.float64),
            yaw=frozen_array(cols[6], np.float64),
            speed=frozen_array(cols[7], np.float64),
            length=frozen_array(cols[8], np.float64),
            width=frozen_array(cols[9], np.float64),
            height=frozen_array(cols[10], np.float64),
            lane_ids=tuple(cols[11]),
            lane_pos=frozen_array(cols[12], np.float64),
            signals=frozen_array(cols[13], np.int32),
        )

    @property
    def is_pedestrian(self) -> np.ndarray:
        return self.kind == ActorKind.PEDESTRIAN


@dataclass(frozen=True, eq=False)
class EgoState:
    """The ego vehicle after the last dynamics update.

    Attributes:
        xy: (2,) float64 box centre, world frame, m.  z: elevation, m.
        yaw: rad CCW from east.  speed_mps: signed speed along the heading (negative when reversing).
        accel_mps2: longitudinal acceleration of the last tick.
        steer_rad: road-wheel steering angle of the bicycle model (positive = left).
        length, width, height: box size, m.
        lane_id / lane_pos: where SUMO mapped the ego ('' when off the network).
        control: the Control applied during the last tick.
    """

    xy: np.ndarray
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


@dataclass(frozen=True, eq=False)
class WorldSnapshot:
    """The world at integer tick ``tick`` (time = tick * step_length_s).

    Attributes:
        tick: integer tick index since the route started (0 at the ego's start).
        step_length_s: seconds per tick (0.05).
        ego: the ego state.
        actors: vehicles, bicycles and persons near the ego (within the context radius).
        tls_states: traffic-light id -> SUMO link-state string (one char per link index:
            'r' red, 'y' yellow, 'G'/'g' green, 's' stop sign, 'o'/'O' off, 'u' red-yellow).
    """

    tick: int
    step_length_s: float
    ego: EgoState
    actors: Actors
    tls_states: Mapping[str, str]

    @property
    def time_s(self) -> float:
        return self.tick * self.step_length_s
