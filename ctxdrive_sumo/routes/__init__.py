"""Routes: the route file's key points -> a dense ~1 m plan with RoadOptions and GPS,
the sparse plan the agent receives, and the target-point planner.

Modules: ``plan`` (data types), ``planner`` (key points -> dense plan), ``gps``
(Leaderboard Mercator conversion), ``target`` (the TransFuser-style target-point
planner), ``xml`` (reading and writing Leaderboard route files).
"""

from ctxdrive_sumo.routes.gps import gps_to_world, world_to_gps
from ctxdrive_sumo.routes.plan import RoadOption, RoutePlan, RouteSpec, SparsePlan
from ctxdrive_sumo.routes.planner import plan_route

__all__ = ["RoadOption", "RoutePlan", "RouteSpec", "SparsePlan", "gps_to_world", "plan_route", "world_to_gps"]
