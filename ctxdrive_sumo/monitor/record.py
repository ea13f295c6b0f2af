"""The per-route record: scores, events and run fields of one route x repetition.

``Monitor.finish`` returns a :class:`RouteRecord` with the route-level fields;
the runner adds the run-level ones with :meth:`RouteRecord.with_run_info`.
``to_dict`` / ``from_dict`` are a lossless JSON round trip (report.py stores
them inside results.json so that ``--resume`` can reload finished routes).
"""

from __future__ import annotations

import dataclasses
import math
from collections import Counter
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Mapping

from ctxdrive_sumo.monitor.events import Event, EventType

if TYPE_CHECKING:
    from ctxdrive_sumo.hooks import RouteStart

COMPLETED = "Completed"
FAILED = "Failed"


def check_status(status: str) -> str:
    """A Leaderboard 1.0 status: 'Completed', 'Failed' or 'Failed - <reason>'."""
    if status == COMPLETED or status == FAILED or (status.startswith(FAILED + " - ") and len(status) > 9):
        return status
    raise ValueError(f"not a Leaderboard route status: {status!r}")


@dataclass(frozen=True)
class RouteRecord:
    """One finished route x repetition.

    Attributes:
        route_id: the route file's id (results.json writes "RouteScenario_<id>").
        status: LB1 status string.
        route_completion_pct: RC, 0-100.  infraction_penalty: IP, 0-1.  driving_score: RC x IP, 0-100.
        events: every event raised, in order (infractions and failures).
        protocol: the protocol name it was scored under.
        route_length_m: 3-D polyline length of the route file's key points (LB1 ``meta.route_length``;
            the per-km rates use it).
        dense_route_length_m: length of the dense plan (RC and the timeout use it).
        timeout_s: the route's time budget.  sim_time_s: simulated seconds driven.  ticks: snapshots judged.
        outside_lanes_m / outside_lanes_pct: off-lane distance and its share of the driven route.
        town, repetition, index, scenario, seed, agent, wall_time_s: run-level fields (runner).
        metrics: route metric name -> value (``success`` 0/1, ``efficiency_pct``, ``comfort_pct``; NaN
            where undefined, see ``monitor/metrics``).  A record saved before a metric existed lacks it.
    """

    route_id: str
    status: str
    route_completion_pct: float
    infraction_penalty: float
    driving_score: float
    events: tuple[Event, ...]
    protocol: str
    route_length_m: float
    dense_route_length_m: float
    timeout_s: float
    sim_time_s: float
    ticks: int
    outside_lanes_m: float = 0.0
    outside_lanes_pct: float = 0.0
    town: str = ""
    repetition: int = 0
    index: int = 0
    scenario: str = ""
    seed: int | None = None
    agent: str = ""
    wall_time_s: float = float("nan")
    metrics: Mapping[str, float] = field(default_factory=dict)
    extra: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self):
        check_status(self.status)
        object.__setattr__(self, "events", tuple(self.events))
        object.__setattr__(self, "metrics", {str(k): float("nan") if v is None else float(v)
                                             for k, v in self.metrics.items()})
        if not 0.0 <= self.route_completion_pct <= 100.0:
            raise ValueError(f"route_completion_pct must lie in [0, 100], got {self.route_completion_pct!r}")
        if not 0.0 <= self.infraction_penalty <= 1.0:
            raise ValueError(f"infraction_penalty must lie in [0, 1], got {self.infraction_penalty!r}")
        if not math.isfinite(self.driving_score):
            raise ValueError("driving_score must be finite")

    @property
    def key(self) -> tuple[str, int]:
        """(route_id, repetition): what resume and the report writer identify a record by."""
        return self.route_id, self.repetition

    @property
    def counts(self) -> dict[EventType, int]:
        """Number of events of every type (all types present, zeros included)."""
        c = Counter(e.type for e in self.events)
        return {t: c.get(t, 0) for t in EventType}

    @property
    def driven_km(self) -> float:
        """RC / 100 x key-point route length, km (the Leaderboard's km driven)."""
        return self.route_completion_pct / 100.0 * self.route_length_m / 1000.0

    def with_run_info(self, route: "RouteStart", wall_time_s: float, **extra) -> "RouteRecord":
        """This record with the run-level fields taken from the runner's ``RouteStart``."""
        return dataclasses.replace(
            self, route_id=route.route_id, repetition=route.repetition, index=route.index,
            scenario=route.run.scenario, town=route.plan.town or self.town,
            seed=route.run.seed + route.repetition,  # the SUMO seed this repetition ran with
            agent=route.run.agent, wall_time_s=float(wall_time_s), extra={**self.extra, **extra})

    # -- lossless JSON form ------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
             if f.name not in ("events", "metrics", "extra")}
        d["events"] = [event_to_dict(e) for e in self.events]
        d["metrics"] = dict(self.metrics)
        d["extra"] = dict(self.extra)
        return d

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "RouteRecord":
        """Inverse of :meth:`to_dict`; raises KeyError/TypeError/ValueError on a malformed dict."""
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = set(d) - names
        if unknown:
            raise ValueError(f"unknown record fields {sorted(unknown)}")
        kwargs = dict(d)
        kwargs["events"] = tuple(event_from_dict(e) for e in d["events"])
        for name in ("route_completion_pct", "infraction_penalty", "driving_score", "route_length_m",
                     "dense_route_length_m", "timeout_s", "sim_time_s", "outside_lanes_m", "outside_lanes_pct",
                     "wall_time_s"):
            if name in kwargs:
                kwargs[name] = float(kwargs[name]) if kwargs[name] is not None else float("nan")
        return cls(**kwargs)


def event_to_dict(e: Event) -> dict[str, Any]:
    d = dataclasses.asdict(e)
    d["type"] = e.type.value
    return d


def event_from_dict(d: Mapping[str, Any]) -> Event:
    return Event(**{**d, "type": EventType(d["type"])})
