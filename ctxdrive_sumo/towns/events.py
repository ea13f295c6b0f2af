"""The seeded generator of hazard events along a route set (``<stem>.events.json``).

Along each route's dense plan it walks forward in seeded strides (``EventPlacement``) and puts
one event at each stop, chosen among the types the place allows:

* before a junction the plan enters (trigger ``junction_lead_m`` before the junction):
  VehicleTurningRoute where the route turns, SignalJunctionCrossingRoute at a traffic light and
  NoSignalJunctionCrossingRoute elsewhere, where a crossing link exists (``events.spec``);
* on a stretch with no junction for ``clear_ahead_m``: FollowLeadingVehicle, ControlLoss, and
  DynamicObjectCrossing where the ego drives in the rightmost lane.  FollowLeadingVehicle only
  where the plan keeps its lane over that stretch: its leader keeps the lane it appears on, so
  where the ego's plan changes lanes the braking car would be met beside or across a lane change
  (a FollowLeadingVehicle that another route attaches across its own lane change is dropped too).

The trigger is the plan point itself (position and lane direction), so it matches its route.
Same route file, network and seed: the same file, byte for byte.
"""

from __future__ import annotations

import bisect
import math
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ctxdrive_sumo.events.spec import EventSpec, attach_events, crossing_foe, events_text
from ctxdrive_sumo.paths import atomic_write_text
from ctxdrive_sumo.routes.plan import RoutePlan
from ctxdrive_sumo.world.map import WorldMap

STRAIGHT_TYPES = ("FollowLeadingVehicle", "DynamicObjectCrossing", "ControlLoss")


@dataclass(frozen=True)
class EventPlacement:
    """Where events go (arc lengths along the plan, m)."""

    first_m: float = 60.0  # no event before this
    end_margin_m: float = 80.0  # nor this close to the route's end
    stride_min_m: float = 150.0
    stride_max_m: float = 300.0
    junction_lead_m: float = 28.0  # a junction event's trigger, before the junction
    junction_window_m: float = 40.0  # a junction this far after a stop gets the event
    clear_behind_m: float = 10.0  # a straight event needs no junction this far behind ...
    clear_ahead_m: float = 75.0  # ... and this far ahead of its trigger
    junction_weight: float = 0.6  # chance of a junction event where one is possible


def _rightmost(world: WorldMap, lane_id: str) -> bool:
    lane = world.lanes[lane_id]
    right = world.lanes.get(f"{lane.edge_id}_{lane.index - 1}")
    return right is None or not right.drivable


def _junction_event(world: WorldMap, plan: RoutePlan, k: int, rng) -> str | None:
    link = plan.links[k]
    options = []
    if link.direction in ("l", "L", "r", "R"):
        options.append("VehicleTurningRoute")
    if crossing_foe(world, link, bool(link.tls_id)) is not None:
        options.append("SignalJunctionCrossingRoute" if link.tls_id else "NoSignalJunctionCrossingRoute")
    return options[int(rng.integers(len(options)))] if options else None


def changes_lane(world: WorldMap, plan: RoutePlan, s_from: float, s_to: float) -> bool:
    """Whether the plan moves to another lane of the same edge between arc lengths ``s_from`` and
    ``s_to`` (m)."""
    lo, hi = (int(np.searchsorted(plan.s_m, s)) for s in (max(s_from, 0.0), s_to))
    lanes = [world.lanes[lid] for lid in plan.lane_ids[lo:hi + 1]]
    return any(a.edge_id == b.edge_id and a.index != b.index and not a.is_internal
               for a, b in zip(lanes, lanes[1:]))


def _route_events(world: WorldMap, plan: RoutePlan, seed: int, place: EventPlacement) -> list[EventSpec]:
    rng = np.random.default_rng([seed, zlib.crc32(plan.route_id.encode())])
    s, link_s = plan.s_m, [float(plan.s_m[int(i)]) for i in plan.link_start_index]
    events, pos = [], place.first_m
    while pos < plan.length_m - place.end_margin_m:
        k = bisect.bisect_left(link_s, pos + place.junction_lead_m)
        kind, trigger_s = None, pos
        if k < len(link_s) and link_s[k] - pos <= place.junction_window_m + place.junction_lead_m \
                and rng.random() < place.junction_weight:
            trigger_s = link_s[k] - place.junction_lead_m
            kind = _junction_event(world, plan, k, rng) if trigger_s >= place.first_m else None
        if kind is None:
            trigger_s = pos
            j = bisect.bisect_left(link_s, pos - place.clear_behind_m)
            clear = j == len(link_s) or link_s[j] > pos + place.clear_ahead_m
            i = int(np.searchsorted(s, pos))
            if clear and not world.lanes[plan.lane_ids[i]].is_internal:
                types = STRAIGHT_TYPES if _rightmost(world, plan.lane_ids[i]) else STRAIGHT_TYPES[::2]
                kind = types[int(rng.integers(len(types)))]
                if kind == "FollowLeadingVehicle" and changes_lane(world, plan, pos - place.clear_behind_m,
                                                                    pos + place.clear_ahead_m):
                    kind = types[1]  # the same draws as elsewhere: the other events stay where they are
        if kind is not None:
            i = int(np.searchsorted(s, trigger_s))
            x, y, z = (round(float(v), 2) for v in plan.xyz[i])
            events.append(EventSpec(event_id="", type=kind, x=x, y=y, z=z,
                                    yaw_deg=round(math.degrees(float(plan.yaw[i])), 1)))
            pos = trigger_s + place.stride_min_m + rng.random() * (place.stride_max_m - place.stride_min_m)
        else:
            pos += 20.0
    return events


def generate(world: WorldMap, plans, seed: int, place: EventPlacement = EventPlacement()) -> list[EventSpec]:
    """Events for every plan (in route order), numbered ``e0000``...; only those that attach to
    the route they were placed on are kept (a junction event whose crossing link is missing is not),
    and no FollowLeadingVehicle that attaches to a route where that route changes lanes."""
    out = []
    for plan in plans:
        found = _route_events(world, plan, seed, place)
        attached = {(e.spec.x, e.spec.y, e.spec.type) for e in attach_events(plan, world, found)}
        out.extend(e for e in found if (e.x, e.y, e.type) in attached)
    leaders = [e for e in out if e.type == "FollowLeadingVehicle"]
    crossed = {(a.spec.x, a.spec.y) for plan in plans for a in attach_events(plan, world, leaders)
               if changes_lane(world, plan, a.s_m - place.clear_behind_m, a.s_m + place.clear_ahead_m)}
    out = [e for e in out if e.type != "FollowLeadingVehicle" or (e.x, e.y) not in crossed]
    return [EventSpec(event_id=f"e{n:04d}", type=e.type, x=e.x, y=e.y, z=e.z, yaw_deg=e.yaw_deg)
            for n, e in enumerate(out)]


def build_events(routes_path: Path, world: WorldMap, town: str, seed: int, out_path: Path) -> int:
    """Plan every route of ``routes_path``, place its events and write ``out_path``; returns the count."""
    from ctxdrive_sumo.routes import plan_route
    from ctxdrive_sumo.routes.xml import read_routes

    plans = [plan_route(world, spec) for spec in read_routes(routes_path)]
    events = generate(world, plans, seed)
    atomic_write_text(out_path, events_text(town, events))
    return len(events)
