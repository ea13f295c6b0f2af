"""CollisionTest (LB1 §2.1), with SUMO boxes instead of a CARLA collision sensor.

A contact is a positive-area overlap of the ego's oriented box with another
actor's box, or with an obstacle polygon of the static layout, where the
vertical extents [z, z + height] overlap too.  Sidewalks are lanes, not
obstacles, so driving onto one is never a collision.

Classification (SUMO-ised): pedestrians -> pedestrian (0.50); every other actor
kind (car, truck, motorcycle, bicycle: CARLA's 'vehicle.*') -> vehicle (0.60);
obstacles -> layout (0.65).  The parked car of a DynamicObjectCrossing event stands for
CARLA's static prop ('static.prop.*'), so it is layout too (``sim.events.is_static_prop``),
and like an obstacle it never becomes the "last id".

Deduplication as LB1: a contact with the last counted other actor is ignored
until 5 s have passed since the last counted collision; a contact within 3 m of
a stored collision location (the ego centre when it was counted) is ignored; a
stored location is forgotten once the ego is > 5 m from it.  Obstacles behave
like CARLA statics (id 0): they never become the "last id".  Contacts found at
the same tick are taken in order pedestrians, vehicles, layout, each by
distance, so the location rule keeps the most severe one.
"""

from __future__ import annotations

import math

import numpy as np

from ctxdrive_sumo.monitor.criteria.base import Criterion, RouteContext, register
from ctxdrive_sumo.monitor.events import Event, EventType, collision_message
from ctxdrive_sumo.monitor.geometry import box_corners_one, box_polygon_overlap, boxes_overlap
from ctxdrive_sumo.monitor.lane_index import BoxGrid
from ctxdrive_sumo.sim.events import is_static_prop
from ctxdrive_sumo.sim.snapshot import ActorKind, Actors, EgoState, WorldSnapshot


#: Obstacles are found by a grid query this far around the ego centre: more than any ego's half diagonal.
OBSTACLE_QUERY_MARGIN_M = 8.0


def actor_contacts(ego: EgoState, actors: Actors) -> list[int]:
    """Indices of actors whose boxes overlap the ego's (2-D box and vertical extent), nearest first.

    ``ego`` is anything with ``x, y, z, yaw, length, width, height`` (an EgoState or a
    proposed pose).  A bounding-circle test per actor leaves the exact separating-axis
    test to the few actors that can touch the ego.
    """
    if len(actors) == 0:
        return []
    ex, ey, z0, z1 = ego.x, ego.y, ego.z, ego.z + ego.height
    r_ego = 0.5 * math.hypot(ego.length, ego.width)
    box, hits = None, []
    for i, (x, y, yaw, length, width, z, height, radius, _, _) in enumerate(actors.boxes):
        dx, dy, reach = x - ex, y - ey, r_ego + radius
        d2 = dx * dx + dy * dy
        if d2 >= reach * reach or z > z1 or z0 > z + height:
            continue
        box = box or (ex, ey, float(ego.yaw), float(ego.length), float(ego.width))
        if boxes_overlap(box, (x, y, yaw, length, width)):
            hits.append((d2, i))
    hits.sort()
    return [i for _, i in hits]


class ObstacleSet:
    """The layout obstacles near a route, with axis-aligned bounds for a vectorised prefilter."""

    def __init__(self, ctx: RouteContext):
        obstacles = [o for o in ctx.world.obstacles if len(o.polygon) >= 3]
        lo = np.array([o.polygon.min(axis=0) for o in obstacles]).reshape(-1, 2)
        hi = np.array([o.polygon.max(axis=0) for o in obstacles]).reshape(-1, 2)
        xmin, ymin, xmax, ymax = ctx.region
        keep = np.flatnonzero((hi[:, 0] >= xmin) & (lo[:, 0] <= xmax) & (hi[:, 1] >= ymin) & (lo[:, 1] <= ymax))
        self.obstacles = [obstacles[i] for i in keep]
        self.lo, self.hi = lo[keep], hi[keep]
        self.z = np.array([o.z_m for o in self.obstacles], dtype=np.float64)
        self.height = np.array([o.height_m for o in self.obstacles], dtype=np.float64)
        self.grid = BoxGrid(self.lo, self.hi, OBSTACLE_QUERY_MARGIN_M)
        self._bounds = [(lo[0], lo[1], hi[0], hi[1], z, z + h) for lo, hi, z, h in
                        zip(self.lo.tolist(), self.hi.tolist(), self.z.tolist(), self.height.tolist())]

    def contacts(self, ego: EgoState) -> list[int]:
        """Indices of obstacles the ego box overlaps (exact polygon test after a bounds prefilter)."""
        x, y = ego.x, ego.y
        cand = self.grid.query((x, y))
        if not cand:
            return []
        r = 0.5 * math.hypot(ego.length, ego.width)
        if r > OBSTACLE_QUERY_MARGIN_M:
            raise ValueError(f"ego half diagonal {r:.1f} m exceeds the obstacle grid margin")
        z0, z1 = ego.z, ego.z + ego.height
        # the ego box's own axis-aligned bounds: much tighter than the circle for poles beside it
        c, s = abs(math.cos(ego.yaw)), abs(math.sin(ego.yaw))
        ex = 0.5 * (ego.length * c + ego.width * s)
        ey = 0.5 * (ego.length * s + ego.width * c)
        hits, corners = [], None
        for i in cand:
            lox, loy, hix, hiy, zlo, zhi = self._bounds[i]
            if hix <= x - ex or lox >= x + ex or hiy <= y - ey or loy >= y + ey or zhi < z0 or zlo > z1:
                continue
            if corners is None:
                corners = box_corners_one(x, y, ego.yaw, ego.length, ego.width)
            if box_polygon_overlap(corners, self.obstacles[i].polygon):
                hits.append(i)
        return hits


@register
class Collision(Criterion):
    """Ego collisions with actors and the static layout (see module docstring)."""

    name = "collision"

    def __init__(self, ctx: RouteContext):
        super().__init__(ctx)
        self.obstacles = ObstacleSet(ctx)
        self.last_id: str | None = None
        self.last_tick = 0
        self.locations: list[tuple[float, float]] = []

    def _forget(self, snap: WorldSnapshot) -> None:
        cfg, x, y = self.ctx.config, snap.ego.x, snap.ego.y
        if self.locations:
            self.locations = [p for p in self.locations
                              if (p[0] - x) ** 2 + (p[1] - y) ** 2 <= cfg.collision_max_area_m ** 2]
        if self.last_id is not None and self.ctx.seconds(snap.tick - self.last_tick) > cfg.collision_max_id_time_s:
            self.last_id = None

    def _contacts(self, snap: WorldSnapshot) -> list[tuple[EventType, str, str, bool]]:
        """(event type, other id, other type, is static) of every contact, most severe first."""
        ego, actors = snap.ego, snap.actors
        found = []
        for i in actor_contacts(ego, actors):
            if is_static_prop(actors.ids[i]):
                found.append((EventType.COLLISION_LAYOUT, actors.ids[i], actors.type_ids[i], True))
                continue
            kind = ActorKind(actors.boxes[i][9])
            etype = EventType.COLLISION_PEDESTRIAN if kind == ActorKind.PEDESTRIAN else EventType.COLLISION_VEHICLE
            found.append((etype, actors.ids[i], actors.type_ids[i], False))
        order = (EventType.COLLISION_PEDESTRIAN, EventType.COLLISION_VEHICLE, EventType.COLLISION_LAYOUT)
        found.sort(key=lambda c: order.index(c[0]))  # stable: nearest first within a kind
        for i in self.obstacles.contacts(ego):
            ob = self.obstacles.obstacles[i]
            found.append((EventType.COLLISION_LAYOUT, ob.id, ob.type, True))
        return found

    def update(self, snap: WorldSnapshot) -> list[Event]:
        self._forget(snap)
        contacts = self._contacts(snap)
        if not contacts:
            return []
        cfg = self.ctx.config
        x, y, z = snap.ego.x, snap.ego.y, snap.ego.z
        events = []
        for etype, other_id, other_type, static in contacts:
            if not static and other_id == self.last_id:
                continue
            if any((p[0] - x) ** 2 + (p[1] - y) ** 2 <= cfg.collision_min_area_m ** 2 for p in self.locations):
                continue
            events.append(self.event(etype, snap, x, y, z, other_actor_id=other_id, other_actor_type=other_type,
                                     message=collision_message(other_type, other_id, x, y, z)))
            self.last_tick = snap.tick
            self.locations.append((x, y))
            if not static:
                self.last_id = other_id
        return events
