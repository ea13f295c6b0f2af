"""Hazard events along routes: the ``<stem>.events.json`` file and its attachment to route plans.

The file, in the spirit of the Leaderboard's scenario JSON (one list of trigger positions per
town, each with an event type and its parameters), in the SUMO network frame::

    {"format": "ctxdrive-events/1", "town": "town05",
     "events": [{"id": "e0003", "type": "FollowLeadingVehicle",
                 "x": 120.5, "y": 33.2, "z": 0.0, "yaw_deg": 90.0, "params": {}}]}

``yaw_deg`` is the direction of travel at the trigger, degrees counter-clockwise from east.

An event is attached to a route when its trigger lies on the route's dense plan: a plan point
within 2 m (3-D) whose lane direction is within 10 degrees of ``yaw_deg`` (the Leaderboard's
matching rule, LB1 ``route_parser.py``).  Junction events also need the junction they need ahead
of the trigger (see :func:`attach_events`).  Nothing here imports libsumo: the events are driven
by :mod:`ctxdrive_sumo.sim.events`.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np

from ctxdrive_sumo.errors import ScenarioError
from ctxdrive_sumo.routes.plan import RoutePlan
from ctxdrive_sumo.world.map import Link, WorldMap

FORMAT = "ctxdrive-events/1"

#: The event types, with the Leaderboard scenario numbers they stand for.
EVENT_TYPES = {
    "ControlLoss": (1,),
    "FollowLeadingVehicle": (2, 5),
    "DynamicObjectCrossing": (3,),
    "VehicleTurningRoute": (4,),
    "SignalJunctionCrossingRoute": (7, 8, 9),
    "NoSignalJunctionCrossingRoute": (10,),
}
JUNCTION_TYPES = ("VehicleTurningRoute", "SignalJunctionCrossingRoute", "NoSignalJunctionCrossingRoute")

MATCH_DISTANCE_M = 2.0  # LB1 route_parser.py: 2.0 m ...
MATCH_YAW_DEG = 10.0  # ... and 10 degrees
#: A junction event's junction must begin within this distance after its trigger along the plan.
JUNCTION_AHEAD_M = 45.0
#: Events on one route closer than this along the plan clash; the later one is dropped.
MIN_SPACING_M = 60.0


@dataclass(frozen=True)
class EventSpec:
    """One trigger of an events file: id, type, trigger (x, y, z) world frame m, travel
    direction ``yaw_deg`` (CCW from east), and type-specific ``params`` (name -> number)."""

    event_id: str
    type: str
    x: float
    y: float
    z: float
    yaw_deg: float
    params: tuple[tuple[str, float], ...] = ()

    def param(self, name: str, default: float) -> float:
        return float(dict(self.params).get(name, default))

    def to_dict(self) -> dict:
        return {"id": self.event_id, "type": self.type, "x": self.x, "y": self.y, "z": self.z,
                "yaw_deg": self.yaw_deg, "params": dict(self.params)}


@dataclass(frozen=True)
class RouteEvent:
    """An event attached to a route plan.

    Attributes:
        spec: the event.
        dense_index: the plan point that matched the trigger.
        s_m: its arc length along the plan, m.
        link_index: for junction events, the index into ``plan.links`` of the junction crossed (else -1).
        foe: for junction crossings, the conflicting link the event's vehicle drives (else None).
    """

    spec: EventSpec
    dense_index: int
    s_m: float
    link_index: int = -1
    foe: Link | None = None


def events_path_for(routes_path: Path) -> Path:
    """``<stem>.events.json`` beside ``<stem>.routes.xml`` (or beside any other route file)."""
    name = routes_path.name
    stem = name[: -len(".routes.xml")] if name.endswith(".routes.xml") else routes_path.stem
    return routes_path.with_name(stem + ".events.json")


def _number(path: Path, where: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ScenarioError(path, f"{where}: expected a number, got {value!r}")
    return float(value)


def _event(path: Path, i: int, d) -> EventSpec:
    where = f"event {i}"
    if not isinstance(d, Mapping):
        raise ScenarioError(path, f"{where}: expected an object")
    unknown = set(d) - {"id", "type", "x", "y", "z", "yaw_deg", "params"}
    if unknown:
        raise ScenarioError(path, f"{where}: unknown field(s) {', '.join(sorted(unknown))}")
    if d.get("type") not in EVENT_TYPES:
        raise ScenarioError(path, f"{where}: unknown type {d.get('type')!r} (one of {', '.join(EVENT_TYPES)})")
    params = d.get("params", {})
    if not isinstance(params, Mapping):
        raise ScenarioError(path, f"{where}: params must be an object")
    return EventSpec(event_id=str(d.get("id", f"e{i}")), type=d["type"],
                     x=_number(path, where + " x", d.get("x")), y=_number(path, where + " y", d.get("y")),
                     z=_number(path, where + " z", d.get("z", 0.0)),
                     yaw_deg=_number(path, where + " yaw_deg", d.get("yaw_deg")),
                     params=tuple(sorted((str(k), _number(path, f"{where} params.{k}", v)) for k, v in params.items())))


def read_events(path: Path) -> tuple[EventSpec, ...]:
    """The events of an events file; a missing, malformed or wrong file is a ScenarioError."""
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ScenarioError(path, "events file not found") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ScenarioError(path, f"malformed events file: {exc}") from None
    if not isinstance(doc, Mapping) or doc.get("format") != FORMAT or not isinstance(doc.get("events"), list):
        raise ScenarioError(path, f'not an events file (needs "format": "{FORMAT}" and an "events" list)')
    events = tuple(_event(path, i, d) for i, d in enumerate(doc["events"]))
    ids = [e.event_id for e in events]
    if len(set(ids)) != len(ids):
        raise ScenarioError(path, "duplicate event ids")
    return events


def events_text(town: str, events) -> str:
    """The JSON text of an events file (stable key order and number formatting)."""
    doc = {"format": FORMAT, "town": town, "events": [e.to_dict() for e in events]}
    return json.dumps(doc, indent=1) + "\n"


def match_trigger(plan: RoutePlan, spec: EventSpec) -> int | None:
    """The first plan point within 2 m (3-D) of the trigger heading within 10 degrees of it, or None."""
    d = np.linalg.norm(plan.xyz - np.array([spec.x, spec.y, spec.z]), axis=1)
    yaw_err = np.abs(np.angle(np.exp(1j * (plan.yaw - math.radians(spec.yaw_deg)))))
    hits = np.flatnonzero((d <= MATCH_DISTANCE_M) & (yaw_err <= math.radians(MATCH_YAW_DEG)))
    return int(hits[0]) if len(hits) else None


def _junction_ahead(plan: RoutePlan, s_m: float) -> int:
    """Index into ``plan.links`` of the first junction entered within JUNCTION_AHEAD_M after ``s_m``, or -1."""
    for k, i in enumerate(plan.link_start_index):
        ds = float(plan.s_m[int(i)]) - s_m
        if 0.0 <= ds <= JUNCTION_AHEAD_M:
            return k
        if ds > JUNCTION_AHEAD_M:
            break
    return -1


def crossing_foe(world: WorldMap, link: Link, signalised: bool) -> Link | None:
    """A link of the same junction that crosses ``link`` from another road (the red-light runner's
    or the priority violator's path), preferring a straight one; None when there is none.  For
    ``signalised`` the junction must be a traffic light's, else it must have none."""
    foes = crossing_foes(world, link, signalised)
    return foes[0] if foes else None


def crossing_foes(world: WorldMap, link: Link, signalised: bool) -> list[Link]:
    """Every link :func:`crossing_foe` may pick, in its order of preference."""
    junction = world.junctions.get(link.junction_id)
    if junction is None or link.junction_index < 0 or bool(link.tls_id) != signalised:
        return []
    from_edge = world.lanes[link.from_lane].edge_id
    foes = [other for other in world.links
            if other.junction_id == link.junction_id and world.lanes[other.from_lane].edge_id != from_edge
            and other.via_lanes and junction.conflicts(link.junction_index, other.junction_index)
            and world.lanes[other.from_lane].drivable and world.lanes[other.to_lane].drivable]
    foes.sort(key=lambda f: (f.direction != "s", f.junction_index))
    return foes


def attach_events(plan: RoutePlan, world: WorldMap, events) -> tuple[RouteEvent, ...]:
    """The events whose trigger lies on ``plan`` (see module docstring), in plan order.

    A junction event needs a junction entered within JUNCTION_AHEAD_M after the trigger:
    VehicleTurningRoute a left or right turn there; SignalJunctionCrossingRoute a traffic light
    and NoSignalJunctionCrossingRoute none, each with a crossing foe link.  Of two events closer
    than MIN_SPACING_M along the plan the later one is dropped (one event at a time).
    """
    found = []
    for spec in events:
        i = match_trigger(plan, spec)
        if i is None:
            continue
        s = float(plan.s_m[i])
        k, foe = -1, None
        if spec.type in JUNCTION_TYPES:
            k = _junction_ahead(plan, s)
            if k < 0:
                continue
            link = plan.links[k]
            if spec.type == "VehicleTurningRoute":
                if link.direction not in ("l", "L", "r", "R"):
                    continue
            else:
                foe = crossing_foe(world, link, spec.type == "SignalJunctionCrossingRoute")
                if foe is None:
                    continue
        found.append(RouteEvent(spec=spec, dense_index=i, s_m=s, link_index=k, foe=foe))
    found.sort(key=lambda e: (e.s_m, e.spec.event_id))
    kept: list[RouteEvent] = []
    for e in found:
        if not kept or e.s_m - kept[-1].s_m >= MIN_SPACING_M:
            kept.append(e)
    return tuple(kept)


def scenario_events(routes_path: Path) -> tuple[EventSpec, ...]:
    """The events of the ``<stem>.events.json`` beside a scenario's route file; none when there is
    no such file (a malformed one is a ScenarioError)."""
    path = events_path_for(Path(routes_path))
    return read_events(path) if path.is_file() else ()


def route_events(routes_path: Path, world: WorldMap, plans) -> dict[str, tuple[RouteEvent, ...]]:
    """Route id -> the events of the route file's events file attached to that route's plan
    (routes with none are left out)."""
    specs = scenario_events(routes_path)
    attached = {plan.route_id: attach_events(plan, world, specs) for plan in plans} if specs else {}
    return {rid: events for rid, events in attached.items() if events}
