"""The criteria registry: importing this package registers every criterion.

``CRITERIA`` maps a name to its class; :func:`build_criteria` instantiates a
list of names and rejects unknown and repeated names.  ``DEFAULT_CRITERIA`` is
the Leaderboard 1.0 set in LB1's order (route_scenario.py ``_create_test_criteria``),
with the route timeout (LB1's separate TimeOut node) last.
"""

from ctxdrive_sumo.monitor.criteria.base import CRITERIA, Criterion, RouteContext, build_criteria, register
from ctxdrive_sumo.monitor.criteria.collision import Collision
from ctxdrive_sumo.monitor.criteria.outside_lanes import OutsideRouteLanes
from ctxdrive_sumo.monitor.criteria.route import AgentBlocked, RouteCompletion, RouteDeviation, RouteTimeout
from ctxdrive_sumo.monitor.criteria.stop_sign import StopSign
from ctxdrive_sumo.monitor.criteria.traffic_light import RedLight

DEFAULT_CRITERIA = (
    RouteCompletion.name, OutsideRouteLanes.name, Collision.name, RedLight.name, StopSign.name,
    RouteDeviation.name, AgentBlocked.name, RouteTimeout.name,
)

__all__ = [
    "CRITERIA", "DEFAULT_CRITERIA", "Criterion", "RouteContext", "build_criteria", "register",
    "AgentBlocked", "Collision", "OutsideRouteLanes", "RedLight", "RouteCompletion", "RouteDeviation",
    "RouteTimeout", "StopSign",
]
