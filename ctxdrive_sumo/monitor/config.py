"""Protocol configuration: the Leaderboard 1.0 constants, frozen, with presets.

Every number cites /work/shared/reference/leaderboard_protocol.md (sections 1-2):
penalties from LB1 ``statistics_manager.py``; criterion constants from SR1
``atomic_criteria.py``; the timeout from LB1 ``route_scenario.py``.  The CLI
parses ``--protocol`` into one of :data:`PROTOCOLS` with :func:`protocol_config`;
nothing below it sees a string.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from ctxdrive_sumo.errors import UserError

#: Protocol names accepted by ``--protocol``.
PROTOCOLS = ("leaderboard-1.0", "longest6")


@dataclass(frozen=True)
class ProtocolConfig:
    """Scoring penalties and criterion thresholds of one evaluation protocol.

    Penalties are multiplicative factors per event (LB1 §1.1).  Distances in m,
    times in s, speeds in m/s, angles in degrees.
    """

    name: str = "leaderboard-1.0"
    # -- penalties (LB1 statistics_manager.py; longest6: stop 1.0, TF22 statistics_manager_local.py)
    penalty_pedestrian: float = 0.50
    penalty_vehicle: float = 0.60
    penalty_layout: float = 0.65
    penalty_red_light: float = 0.70
    penalty_stop: float = 0.80
    # -- CollisionTest (§2.1)
    collision_min_area_m: float = 3.0  # no new collision within this of a stored location
    collision_max_area_m: float = 5.0  # a stored location is forgotten beyond this
    collision_max_id_time_s: float = 5.0  # the last other-actor id is remembered this long
    # -- RunningRedLightTest (§2.2)
    red_light_distance_m: float = 15.0  # only stop lines this close to the ego centre are checked
    red_light_line_half_width_frac: float = 0.4  # stop line runs 0.4 * lane width to each side
    red_light_tail_near_frac: float = 0.8  # tail segment starts 0.8 * half-length behind the centre
    red_light_tail_far_m: float = 1.0  # ... and ends half-length + 1 m behind the centre
    red_states: str = "rRu"  # SUMO link states that count as red ('u' red-yellow: see README-notes)
    # -- RunningStopTest (§2.3), SUMO-ised approach zone
    stop_speed_mps: float = 0.1
    stop_approach_m: float = 20.0  # the stop zone: the last 20 m of a stop-controlled lane
    # -- OutsideRouteLanesTest (§2.4)
    outside_allowed_m: float = 1.3
    wrong_lane_angle_deg: float = 120.0
    outside_window: int = 3
    lane_dz_max_m: float = 3.0  # lanes further than this in z are ignored (bridges)
    # -- InRouteTest (§2.5)
    deviation_max_m: float = 30.0
    deviation_min_m: float = 15.0
    deviation_max_route_pct: float = 30.0
    deviation_window: int = 5
    # -- AgentBlockedTest (§2.6)
    blocked_speed_mps: float = 0.1
    blocked_time_s: float = 180.0
    # -- RouteCompletionTest (§2.7)
    completion_window: int = 2
    completion_pct: float = 99.0
    completion_distance_m: float = 10.0
    # -- route timeout (§2.8)
    timeout_s_per_m: float = 0.8
    timeout_initial_s: float = 5.0

    def __post_init__(self):
        if self.name not in PROTOCOLS:
            raise UserError(f"unknown protocol {self.name!r}; choose one of {', '.join(PROTOCOLS)}")
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float) and not math.isfinite(value):
                raise ValueError(f"ProtocolConfig.{f.name} must be finite, got {value!r}")
            if f.name.startswith("penalty_") and not 0.0 <= value <= 1.0:
                raise ValueError(f"ProtocolConfig.{f.name} must lie in [0, 1], got {value!r}")
        for name in ("outside_window", "deviation_window", "completion_window"):
            if getattr(self, name) < 1:
                raise ValueError(f"ProtocolConfig.{name} must be >= 1")
        if not 0 < self.collision_min_area_m <= self.collision_max_area_m:
            raise ValueError("need 0 < collision_min_area_m <= collision_max_area_m")
        if not 0 < self.deviation_min_m <= self.deviation_max_m:
            raise ValueError("need 0 < deviation_min_m <= deviation_max_m")
        if not 90.0 < self.wrong_lane_angle_deg <= 180.0:  # the outside-lanes fast path relies on > 90
            raise ValueError("wrong_lane_angle_deg must lie in (90, 180]")
        if not 0 < self.completion_pct <= 100:
            raise ValueError("completion_pct must lie in (0, 100]")
        if self.blocked_time_s <= 0 or self.stop_approach_m <= 0 or self.red_light_distance_m <= 0:
            raise ValueError("blocked_time_s, stop_approach_m and red_light_distance_m must be > 0")

    def route_timeout_s(self, dense_route_length_m: float) -> int:
        """int(0.8 s/m x dense route length + 5 s), as LB1 ``_estimate_route_timeout``."""
        return int(self.timeout_s_per_m * dense_route_length_m + self.timeout_initial_s)


def protocol_config(name: str) -> ProtocolConfig:
    """The preset for ``--protocol NAME``: 'leaderboard-1.0' or 'longest6' (stop penalty 1.0)."""
    if name == "longest6":
        return ProtocolConfig(name="longest6", penalty_stop=1.0)
    return ProtocolConfig(name=name)
