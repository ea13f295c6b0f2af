"""Infraction events: what a criterion reports, one frozen record per event.

Event types use the Leaderboard 1.0 record keys (LB1 ``statistics_manager.py``
``RouteRecord.infractions``) as their string values, so a results.json written
from them is read by existing Leaderboard parsers.  Messages follow the
wording of the SR1 criteria so that parsers which read numbers out of messages
(TF22 ``tools/result_parser.py`` reads the off-lane metres) keep working.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

from ctxdrive_sumo.monitor.config import ProtocolConfig


class EventType(str, Enum):
    """Infraction / failure kinds; the value is the LB1 record key."""

    COLLISION_PEDESTRIAN = "collisions_pedestrian"
    COLLISION_VEHICLE = "collisions_vehicle"
    COLLISION_LAYOUT = "collisions_layout"
    RED_LIGHT = "red_light"
    STOP_SIGN = "stop_infraction"
    OUTSIDE_ROUTE_LANES = "outside_route_lanes"
    ROUTE_DEVIATION = "route_dev"
    ROUTE_TIMEOUT = "route_timeout"
    AGENT_BLOCKED = "vehicle_blocked"


#: The order of LB1 ``RouteRecord.infractions`` keys (and of results.json values 4-12, see report.py).
LB1_KEYS = (
    EventType.COLLISION_PEDESTRIAN, EventType.COLLISION_VEHICLE, EventType.COLLISION_LAYOUT,
    EventType.RED_LIGHT, EventType.STOP_SIGN, EventType.OUTSIDE_ROUTE_LANES, EventType.ROUTE_DEVIATION,
    EventType.ROUTE_TIMEOUT, EventType.AGENT_BLOCKED,
)

#: Event types that end the route, and the failure text each gives ("Failed - <text>").
#: Listed in LB1 precedence order: a later entry overwrites an earlier one (§1.4).
FAILURES = (
    (EventType.ROUTE_TIMEOUT, "Agent timed out"),
    (EventType.ROUTE_DEVIATION, "Agent deviated from the route"),
    (EventType.AGENT_BLOCKED, "Agent got blocked"),
)
TERMINAL_TYPES = frozenset(t for t, _ in FAILURES)


def penalty_factor(config: ProtocolConfig, event_type: EventType, outside_pct: float = 0.0) -> float:
    """Multiplicative penalty of one event (LB1 §1.1); 1.0 for the failures that only end the route."""
    fixed = {
        EventType.COLLISION_PEDESTRIAN: config.penalty_pedestrian,
        EventType.COLLISION_VEHICLE: config.penalty_vehicle,
        EventType.COLLISION_LAYOUT: config.penalty_layout,
        EventType.RED_LIGHT: config.penalty_red_light,
        EventType.STOP_SIGN: config.penalty_stop,
    }
    if event_type == EventType.OUTSIDE_ROUTE_LANES:
        return 1.0 - outside_pct / 100.0
    return fixed.get(event_type, 1.0)


@dataclass(frozen=True)
class Event:
    """One infraction or failure.

    Attributes:
        type: the :class:`EventType`.
        tick / sim_time_s: when it was raised (tick of the snapshot judged).
        penalty: the factor it puts on the infraction penalty (1.0 for failures).
        x_m, y_m, z_m: where, world frame (ego centre; the stop line centre for lights and stops).
        other_actor_id / other_actor_type: the SUMO id and vType of the other party
            (obstacle id and type for layout collisions; the light or stop id for lights and stops).
        message: LB1-style text.
        value: type-specific number: the off-lane percentage for OUTSIDE_ROUTE_LANES, else 0.
        distance_m: the off-lane metres for OUTSIDE_ROUTE_LANES, else 0.
    """

    type: EventType
    tick: int
    sim_time_s: float
    penalty: float
    x_m: float
    y_m: float
    z_m: float = 0.0
    other_actor_id: str = ""
    other_actor_type: str = ""
    message: str = ""
    value: float = 0.0
    distance_m: float = 0.0

    def __post_init__(self):
        if not isinstance(self.type, EventType):
            object.__setattr__(self, "type", EventType(self.type))
        if not (math.isfinite(self.penalty) and 0.0 <= self.penalty <= 1.0):
            raise ValueError(f"Event.penalty must lie in [0, 1], got {self.penalty!r}")


def _at(x: float, y: float, z: float) -> str:
    return f"(x={round(x, 3)}, y={round(y, 3)}, z={round(z, 3)})"


def collision_message(other_type: str, other_id: str, x: float, y: float, z: float) -> str:
    return f"Agent collided against object with type={other_type} and id={other_id} at {_at(x, y, z)}"


def red_light_message(light_id: str, x: float, y: float, z: float) -> str:
    return f"Agent ran a red light {light_id} at {_at(x, y, z)}"


def stop_message(stop_id: str, x: float, y: float, z: float) -> str:
    return f"Agent ran a stop with id={stop_id} at {_at(x, y, z)}"


def outside_lanes_message(distance_m: float, pct: float) -> str:
    return (f"Agent went outside its route lanes for about {round(distance_m, 3)} meters "
            f"({round(pct, 2)}% of the completed route)")


def deviation_message(x: float, y: float, z: float) -> str:
    return f"Agent deviated from the route at {_at(x, y, z)}"


def blocked_message(x: float, y: float, z: float) -> str:
    return f"Agent got blocked at {_at(x, y, z)}"


TIMEOUT_MESSAGE = "Route timeout."
