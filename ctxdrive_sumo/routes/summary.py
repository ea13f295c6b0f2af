"""What a planned route contains: length, junctions, turns, lane changes, and how its length
compares with its key points (``sumo-eval --check``).

A segment between key points k and k+1 is a *detour* when its planned length exceeds
``DETOUR_FACTOR`` times their straight distance plus ``DETOUR_SLACK_M``: on a dense
Leaderboard route that is a loop around a block, on a sparse one a key point on the wrong
lane or side of the road.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ctxdrive_sumo.routes.plan import RoadOption, RoutePlan
from ctxdrive_sumo.world.map import WorldMap

DETOUR_FACTOR = 2.0
DETOUR_SLACK_M = 30.0


@dataclass(frozen=True)
class RouteSummary:
    """Counts of what a route passes; lengths in metres; ``detours`` are the k of each detour
    between key points k and k+1; ``length_ratio`` is length_m / keypoint_length_m."""

    route_id: str
    length_m: float
    keypoints: int
    junctions: int
    signalized: int
    stop_controlled: int
    left_turns: int
    right_turns: int
    lane_changes: int
    keypoint_length_m: float = 0.0
    length_ratio: float = 1.0
    detours: tuple[int, ...] = ()


def detours(plan: RoutePlan) -> tuple[int, ...]:
    """The k of every segment (key point k to k+1) planned longer than 2x straight + 30 m."""
    if plan.keypoint_index is None:
        return ()
    s = plan.s_m[plan.keypoint_index]
    straight = np.linalg.norm(np.diff(plan.keypoints[:, :2], axis=0), axis=1)
    return tuple(int(k) for k in np.flatnonzero(np.diff(s) > DETOUR_FACTOR * straight + DETOUR_SLACK_M))


def summarize(plan: RoutePlan, world: WorldMap) -> RouteSummary:
    """Count what a route passes: every crossed link is one junction."""
    del world  # the plan's links carry all that is needed; kept for a stable signature
    dirs = [link.direction for link in plan.links]
    opts = np.asarray(plan.options)
    change = np.isin(opts, (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT))
    starts = int(np.sum(change[1:] & ~change[:-1]) + (1 if len(change) and change[0] else 0))
    kp_len = float(np.linalg.norm(np.diff(plan.keypoints[:, :2], axis=0), axis=1).sum())
    return RouteSummary(
        route_id=plan.route_id, length_m=plan.length_m, keypoints=len(plan.keypoints), junctions=len(plan.links),
        signalized=sum(1 for link in plan.links if link.tls_id),
        stop_controlled=sum(1 for link in plan.links if link.is_stop),
        left_turns=sum(d in ("l", "L", "t") for d in dirs), right_turns=sum(d in ("r", "R") for d in dirs),
        lane_changes=starts, keypoint_length_m=kp_len, length_ratio=plan.length_m / max(kp_len, 1e-9),
        detours=detours(plan))
