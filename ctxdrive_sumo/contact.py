"""Rigid contact: the ego cannot drive into solid things.

The ego is moved kinematically, so without this it would drive through cars and
buildings, where CARLA's physics would stop it.  The rule is a rigid stop:

* the tick the ego's box first overlaps a vehicle or a layout obstacle, it reaches
  that pose (the impact, which the monitor then sees and judges) and its speed drops
  to zero;
* while it touches something, a move that brings its centre closer to that thing is
  refused (the ego stays put, speed zero); moves away are free, so it can back off or
  steer clear, and a SUMO car that drove into the ego never holds it.

Pedestrians do not stop it (CARLA walkers are light and are pushed aside).
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

from ctxdrive_sumo.monitor.config import protocol_config
from ctxdrive_sumo.monitor.criteria.base import RouteContext
from ctxdrive_sumo.monitor.criteria.collision import ObstacleSet, actor_contacts
from ctxdrive_sumo.routes.plan import RoutePlan
from ctxdrive_sumo.sim.dynamics import EgoDynamicsState
from ctxdrive_sumo.sim.snapshot import ActorKind, WorldSnapshot
from ctxdrive_sumo.world.map import WorldMap


class _Pose(NamedTuple):
    """The ego box at a trial pose: the fields the contact kernels read from an EgoState."""

    x: float
    y: float
    z: float
    yaw: float
    length: float
    width: float
    height: float


class ContactModel:
    """Per route: ``resolve(snapshot, proposed)`` returns the state the ego really reaches."""

    def __init__(self, world: WorldMap, plan: RoutePlan, step_length_s: float):
        ctx = RouteContext.build(world, plan, protocol_config("leaderboard-1.0"), step_length_s)
        self._obstacles = ObstacleSet(ctx)
        self._centres = [o.polygon.mean(axis=0) for o in self._obstacles.obstacles]
        self._dt = step_length_s

    def _solids(self, snap: WorldSnapshot, x: float, y: float, yaw: float) -> dict[tuple[str, object], tuple]:
        """What the ego box at (x, y, yaw) overlaps: key -> centre (x, y) of the thing."""
        e = snap.ego
        ego = _Pose(x, y, e.z, yaw, e.length, e.width, e.height)
        hits = {("layout", i): tuple(self._centres[i]) for i in self._obstacles.contacts(ego)}
        actors = snap.actors
        for i in actor_contacts(ego, actors):
            x, y, *_, kind = actors.boxes[i]
            if kind != ActorKind.PEDESTRIAN:
                hits[("actor", actors.ids[i])] = (x, y)
        return hits

    def resolve(self, snap: WorldSnapshot, proposed: EgoDynamicsState) -> EgoDynamicsState:
        new = self._solids(snap, proposed.x, proposed.y, proposed.yaw)
        if not new:
            return proposed
        ego = snap.ego
        x, y = ego.x, ego.y
        old = self._solids(snap, x, y, ego.yaw)
        stop = dict(speed_mps=0.0, accel_mps2=-ego.speed_mps / self._dt)
        if new.keys() - old.keys():  # an impact: reach it, and the crash stops the car
            return dataclasses.replace(proposed, **stop)
        for cx, cy in (new[k] for k in new.keys() & old.keys()):
            if (proposed.x - cx) ** 2 + (proposed.y - cy) ** 2 < (x - cx) ** 2 + (y - cy) ** 2:
                return dataclasses.replace(proposed, x=x, y=y, yaw=ego.yaw, **stop)  # pushing into it
        return proposed
