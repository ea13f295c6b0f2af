"""What a planned route contains: length, junctions, turns, lane changes (``sumo-eval --check``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ctxdrive_sumo.routes.plan import RoadOption, RoutePlan
from ctxdrive_sumo.world.map import WorldMap


@dataclass(frozen=True)
class RouteSummary:
    route_id: str
    length_m: float
    keypoints: int
    junctions: int
    signalized: int
    stop_controlled: int
    left_turns: int
    right_turns: int
    lane_changes: int


def summarize(plan: RoutePlan, world: WorldMap) -> RouteSummary:
    """Count what a route passes: every crossed link is one junction."""
    del world  # the plan's links carry all that is needed; kept for a stable signature
    dirs = [link.direction for link in plan.links]
    opts = np.asarray(plan.options)
    change = np.isin(opts, (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT))
    starts = int(np.sum(change[1:] & ~change[:-1]) + (1 if len(change) and change[0] else 0))
    return RouteSummary(
        route_id=plan.route_id, length_m=plan.length_m, keypoints=len(plan.keypoints), junctions=len(plan.links),
        signalized=sum(1 for link in plan.links if link.tls_id),
        stop_controlled=sum(1 for link in plan.links if link.is_stop),
        left_turns=sum(d in ("l", "L", "t") for d in dirs), right_turns=sum(d in ("r", "R") for d in dirs),
        lane_changes=starts)
